// Analytic anti-aliasing (AntiAliasing::Analytic, docs/DESIGN.md §1) against independent
// references (support/text_scene.h):
//  - the exact winding test of the original outlines (cubics included) at 256 quasi-random
//    samples per pixel, for HUD text at 8 to 24 px, rotated by 7 degrees, and in perspective:
//    mean edge error and ink;
//  - an MSAA target gives the 1x image;
//  - no cracks: pixels whose box lies wholly inside a glyph are exactly full, at random
//    offsets, scales and rotations;
//  - a translucent run with glyphs pushed into each other is blended once.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "meshtext/reference.h"
#include "support/fonts.h"
#include "support/text_scene.h"
#include "support/vk_test.h"

namespace meshtext::test {
namespace {

const TextCase kCases[] = {
    {"latin", fonts::kDejaVuSans, "Hamburgefonstiv office"},
    {"serif", fonts::kDejaVuSerif, "Wolf quickly jumps"},
    {"cff", fonts::kSourceSans3, "0123456789 Rag"},
};

// Ink (255 - value) summed over an image, 255 = background.
double ink(const std::vector<uint8_t>& img) {
  double sum = 0;
  for (uint8_t v : img) sum += 255 - v;
  return sum;
}

// The run at pixel origin (ox, oy), sizePx per em, turned `radians` counter-clockwise on screen:
// pixel = origin + sizePx (c x - s y, -(s x + c y)), as reference::placeRun places glyphs.
void placeTurned(TextScene& s, double sizePx, double ox, double oy, double radians) {
  const double c = std::cos(radians), sn = std::sin(radians), w = s.width, h = s.height;
  float* m = s.runs[0].transform.m;
  std::fill(m, m + 16, 0.0f);
  m[0] = float(2 / w * sizePx * c);  // d clip / d x
  m[1] = float(2 / h * -sizePx * sn);
  m[4] = float(2 / w * -sizePx * sn);  // d clip / d y
  m[5] = float(2 / h * -sizePx * c);
  m[10] = 1;
  m[12] = float(2 * ox / w - 1);
  m[13] = float(2 * oy / h - 1);
  m[15] = 1;
}

// placeHud's placement (sizePx) moved by (dx, dy) pixels and rotated by `degrees` (clockwise
// on screen) about the canvas centre.
void rotateHud(TextScene& s, double sizePx, double dx, double dy, double degrees) {
  const double a = degrees * 3.14159265358979 / 180, c = std::cos(a), sn = std::sin(a);
  const double w = s.width, h = s.height, cx = w / 2, cy = h / 2;
  const float* m = s.runs[0].transform.m;
  const double tx = (m[12] + 1) * w / 2 + dx - cx, ty = (m[13] + 1) * h / 2 + dy - cy;
  placeTurned(s, sizePx, cx + c * tx - sn * ty, cy + sn * tx + c * ty, -a);
}

// Exact coverage by `n` samples per pixel of the R2 low-discrepancy sequence (M. Roberts,
// "The unreasonable effectiveness of quasirandom sequences", 2018): no sample rows for axis-
// aligned stems to alias with, as a regular grid would (255 = background).
std::vector<uint8_t> supersampled(const TextScene& s, int n) {
  std::vector<uint8_t> out(size_t(s.width) * s.height);
  const double g = 1.32471795724474602596;  // the plastic number
  for (uint32_t y = 0; y < s.height; ++y)
    for (uint32_t x = 0; x < s.width; ++x) {
      int in = 0;
      for (int i = 0; i < n; ++i) {
        const double u = std::fmod(0.5 + i / g, 1.0), v = std::fmod(0.5 + i / (g * g), 1.0);
        in += exactlyCovered(s, x + u, y + v);
      }
      out[size_t(y) * s.width + x] = uint8_t(std::lround(255.0 * (1.0 - double(in) / n)));
    }
  return out;
}

// The scene at 1 sample with analytic anti-aliasing against the 256-sample exact winding test:
// mean edge error and ink within the limits.
void expectMatchesWinding(TextScene& s, const std::string& what, double maxError, double maxInk) {
  RenderOptions o;
  o.samples = VK_SAMPLE_COUNT_1_BIT;
  o.antiAliasing = AntiAliasing::Analytic;
  const auto gpu = renderTextScene(s, o);
  const auto ref = supersampled(s, 256);
  const auto [err, edges] = meanEdgeError(gpu, ref);
  const double inkRatio = ink(gpu) / ink(ref);
  std::printf("[analytic %s] vs 256-sample winding: mean edge error %.2f%% over %u px, ink %.4f\n", what.c_str(),
              100 * err, edges, inkRatio);
  EXPECT_LE(err, maxError) << what;
  EXPECT_NEAR(inkRatio, 1.0, maxInk) << what;
}

class Analytic : public VulkanTest {
 protected:
  // body(scene, "name Npx") for every case at every size, HUD placement.
  template <class F>
  void forCases(std::initializer_list<double> sizes, F&& body) {
    for (const TextCase& c : kCases)
      for (double size : sizes) {
        TextScene s;
        ASSERT_TRUE(loadTextScene(*ctx, s, c.font, c.text));
        auto guard = atScopeExit([&] { destroyTextScene(s); });
        placeHud(s, size);
        body(s, std::string(c.name) + " " + std::to_string(int(size)) + "px");
      }
  }
};

TEST_F(Analytic, HudTextMatchesSupersampledWinding) {
  forCases({8, 12, 24}, [&](TextScene& s, const std::string& name) { expectMatchesWinding(s, name, 0.015, 0.01); });
}

// On an MSAA target every sample gets the pixel's coverage: the resolve is the 1x image.
TEST_F(Analytic, MsaaTargetsGiveTheOneSampleImage) {
  forCases({9, 16, 48}, [&](TextScene& s, const std::string& name) {
    RenderOptions o;
    o.antiAliasing = AntiAliasing::Analytic;
    o.samples = VK_SAMPLE_COUNT_1_BIT;
    const auto one = renderTextScene(s, o);
    o.samples = VK_SAMPLE_COUNT_4_BIT;
    const auto four = renderTextScene(s, o);
    uint32_t differ = 0;
    for (size_t i = 0; i < one.size(); ++i) differ += std::abs(int(one[i]) - int(four[i])) > 1;
    EXPECT_EQ(differ, 0u) << name;
  });
}

TEST_F(Analytic, RotatedTextMatchesSupersampledWinding) {
  TextScene s;
  ASSERT_TRUE(loadTextScene(*ctx, s, fonts::kDejaVuSans, "Rotated gay"));
  auto guard = atScopeExit([&] { destroyTextScene(s); });
  for (double size : {12.0, 40.0}) {
    placeHud(s, size);
    rotateHud(s, size, 0, 0, 7);
    expectMatchesWinding(s, "rotated 7deg " + std::to_string(int(size)) + "px", 0.015, 0.01);
  }
}

TEST_F(Analytic, PerspectiveMatchesSupersampledWinding) {
  TextScene s;
  ASSERT_TRUE(loadTextScene(*ctx, s, fonts::kDejaVuSans, "Perspective"));
  auto guard = atScopeExit([&] { destroyTextScene(s); });
  placePerspective(s, 320, 160);
  expectMatchesWinding(s, "perspective", 0.015, 0.01);
}

// ---- Against FreeType's exact area, in the image users see --------------------------------
//
// The issue's measurement: black text on white composited in sRGB-encoded values, against
// FreeType's exact box-filter area of the union of the run's outlines (reference::areaCoverage,
// 16x16 sub-pixels) at the same HarfBuzz positions; per font and size, 16 random sub-pixel
// phases (fewer at 48 and 128 px, whose references are large) and one 7 degree rotation;
// reference::edgeError (mean edge error over the partial pixels, p99, max, ink ratio).

struct PhaseStats {
  double meanSum = 0, p99 = 0, max = 0, inkSum = 0, worstInk = 1;
  int n = 0;
  void add(const EdgeError& e) {
    meanSum += e.maeEdge;
    p99 = std::max(p99, e.p99);
    max = std::max(max, e.max);
    inkSum += e.inkRatio;
    if (std::abs(e.inkRatio - 1) > std::abs(worstInk - 1)) worstInk = e.inkRatio;
    n++;
  }
};

// The run at pixel origin (ox, oy) turned `radians` counter-clockwise: the GPU image (analytic,
// 1 sample) against FreeType's.
EdgeError compareWithFreeType(TextScene& s, double size, double ox, double oy, double radians) {
  placeTurned(s, size, ox, oy, radians);
  RenderOptions o;
  o.samples = VK_SAMPLE_COUNT_1_BIT;
  o.antiAliasing = AntiAliasing::Analytic;
  const auto gpu = renderTextScene(s, o);
  const std::vector<uint8_t> ref = freetypeCoverage(s, size, ox, oy, radians);
  const TextColors colors;  // black on white, as both images are
  Expected<EdgeError> e = edgeError({gpu, s.width, s.height, 1}, {ref, s.width, s.height, 1}, colors);
  EXPECT_TRUE(e) << e.error();
  return e ? *e : EdgeError{};
}

struct FontCase {
  const char* name;
  const char* font;
  const char* text;
  bool joins;  // a script whose glyphs join (the union matters)
};
const FontCase kFontCases[] = {
    {"DejaVuSans", fonts::kDejaVuSans, "Hamburg fonts", false},
    {"DejaVuSerif", fonts::kDejaVuSerif, "Quiet wolf", false},
    {"LiberationSerif", "/usr/share/fonts/truetype/liberation/LiberationSerif-Regular.ttf", "Rag office", false},
    {"SourceSans3", fonts::kSourceSans3, "Sable 2048", false},
    {"InterVariable", fonts::kInterVariable, "Gravity ok", false},
    {"NotoSansArabic", fonts::kNotoSansArabic, "\xD9\x85\xD8\xB1\xD8\xAD\xD8\xA8\xD8\xA7 \xD8\xA8\xD9\x83\xD9\x85",
     true},
    {"NotoSansDevanagari", fonts::kNotoSansDevanagari,
     "\xE0\xA4\xA8\xE0\xA4\xAE\xE0\xA4\xB8\xE0\xA5\x8D\xE0\xA4\xA4\xE0\xA5\x87 \xE0\xA4\xA6\xE0\xA5\x81\xE0\xA4\xA8\xE0\xA4\xBF\xE0\xA4\xAF\xE0\xA4\xBE",
     true},
};

TEST_F(Analytic, MatchesFreeTypeUnionAtEveryPhase) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> unit(0, 1);
  for (const FontCase& fc : kFontCases)
    for (double size : {6.0, 8.0, 9.0, 12.0, 16.0, 24.0, 48.0, 128.0}) {
      TextScene s;
      ASSERT_TRUE(loadTextScene(*ctx, s, fc.font, fc.text)) << fc.font;
      auto guard = atScopeExit([&] { destroyTextScene(s); });
      placeHud(s, size);
      const float* m = s.runs[0].transform.m;
      const double ox = (m[12] + 1) * s.width / 2, oy = (m[13] + 1) * s.height / 2;
      const int phases = size <= 24 ? 16 : size <= 48 ? 4 : 2;
      PhaseStats st;
      for (int k = 0; k < phases; ++k) st.add(compareWithFreeType(s, size, ox + unit(rng), oy + unit(rng), 0));
      // 7 degrees: the canvas grows by the rise of the line.
      const double rise = std::ceil(std::sin(7 * 3.14159265358979 / 180) * s.width);
      s.height += uint32_t(rise);
      st.add(compareWithFreeType(s, size, ox + unit(rng), oy + rise + unit(rng), 7 * 3.14159265358979 / 180));
      const double mean = st.meanSum / st.n, ink = st.inkSum / st.n;
      std::printf("[analytic vs FreeType] %-18s %5gpx: mean %.2f%% p99 %.2f%% max %.2f%% ink %.4f (worst %.4f)\n",
                  fc.name, size, 100 * mean, 100 * st.p99, 100 * st.max, ink, st.worstInk);
      EXPECT_LE(mean, 0.015) << fc.name << " " << size << "px";
      // Joined glyphs overlap: their join variants (applyJoinVariants) make the sum the union.
      EXPECT_LE(st.p99, 0.05) << fc.name << " " << size << "px";
      EXPECT_NEAR(st.worstInk, 1.0, 0.01) << fc.name << " " << size << "px";
    }
}

// 1000 px, the largest size of the measurement: two characters of each Latin and CFF font, one
// phase upright and one at 7 degrees (the reference alone is 2.5 * 10^8 sub-pixels a glyph).
TEST_F(Analytic, MatchesFreeTypeAt1000Px) {
  std::mt19937 rng(1000);
  std::uniform_real_distribution<double> unit(0, 1);
  const double size = 1000, seven = 7 * 3.14159265358979 / 180;
  for (const FontCase& fc : kFontCases) {
    if (fc.joins) continue;
    TextScene s;
    ASSERT_TRUE(loadTextScene(*ctx, s, fc.font, std::string(fc.text, 2))) << fc.font;
    auto guard = atScopeExit([&] { destroyTextScene(s); });
    placeHud(s, size);
    const float* m = s.runs[0].transform.m;
    const double ox = (m[12] + 1) * s.width / 2, oy = (m[13] + 1) * s.height / 2;
    PhaseStats st;
    st.add(compareWithFreeType(s, size, ox + unit(rng), oy + unit(rng), 0));
    const double rise = std::ceil(std::sin(seven) * s.width);
    s.height += uint32_t(rise);
    st.add(compareWithFreeType(s, size, ox + unit(rng), oy + rise + unit(rng), seven));
    const double mean = st.meanSum / st.n;
    std::printf("[analytic vs FreeType] %-18s %5gpx: mean %.2f%% p99 %.2f%% max %.2f%% ink %.4f (worst %.4f)\n",
                fc.name, size, 100 * mean, 100 * st.p99, 100 * st.max, st.inkSum / st.n, st.worstInk);
    EXPECT_LE(mean, 0.015) << fc.name;
    EXPECT_LE(st.p99, 0.05) << fc.name;
    EXPECT_NEAR(st.worstInk, 1.0, 0.01) << fc.name;
  }
}

// The scene at a random size in [minSize, maxSize) px, moved by a random fraction of a pixel
// and turned by a random angle, rendered at 1 sample with analytic anti-aliasing and `o`'s
// other options.
std::vector<uint8_t> renderRandomly(TextScene& s, std::mt19937& rng, double minSize, double maxSize, RenderOptions o) {
  std::uniform_real_distribution<double> unit(0, 1);
  const double size = minSize + (maxSize - minSize) * unit(rng);
  placeHud(s, size);
  rotateHud(s, size, unit(rng), unit(rng), 360 * unit(rng));
  o.samples = VK_SAMPLE_COUNT_1_BIT;
  o.antiAliasing = AntiAliasing::Analytic;
  return renderTextScene(s, o);
}

// A pixel whose box lies wholly inside the outline (its centre inside, the outline farther than
// half its diagonal) is exactly full: no crack between bands, quads or neighbours.
TEST_F(Analytic, InteriorPixelsAreExactlyFull) {
  TextScene s;
  ASSERT_TRUE(loadTextScene(*ctx, s, fonts::kDejaVuSans, "HOME"));
  auto guard = atScopeExit([&] { destroyTextScene(s); });
  std::mt19937 rng(17);
  uint64_t interior = 0, notFull = 0;
  for (int trial = 0; trial < 12; ++trial) {
    RenderOptions o;
    const auto gpu = renderRandomly(s, rng, 30, 120, o);
    for (uint32_t y = 0; y < s.height; ++y)
      for (uint32_t x = 0; x < s.width; ++x) {
        const double cx = x + 0.5, cy = y + 0.5;
        if (!exactlyCovered(s, cx, cy) || distanceToOutline(s, cx, cy) <= 0.75) continue;
        interior++;
        notFull += gpu[size_t(y) * s.width + x] != 0;
      }
  }
  std::printf("[analytic interior] %llu interior pixels over 12 placements, %llu not full\n",
              (unsigned long long)interior, (unsigned long long)notFull);
  EXPECT_GT(interior, 5000u);
  EXPECT_EQ(notFull, 0u);
}

// The cell grid's fast path (full or empty cells take 1 or 0 without walking curves) changes
// no pixel: the same scenes with it and without (TextPipelineDesc::analyticCellGrid), byte for
// byte, for TrueType, CFF and Arabic (join variants) text at sizes where cells span pixels,
// turned at random, on both renderers and in perspective.
TEST_F(Analytic, CellGridChangesNoPixel) {
  std::mt19937 rng(29);
  uint64_t compared = 0, inked = 0;
  auto expectSame = [&](TextScene& s, RenderOptions o, const std::string& what) {
    o.cellGrid = true;
    const auto fast = renderTextScene(s, o);
    o.cellGrid = false;
    const auto walked = renderTextScene(s, o);
    ASSERT_EQ(fast.size(), walked.size()) << what;
    uint32_t differ = 0;
    for (size_t i = 0; i < fast.size(); ++i) differ += fast[i] != walked[i];
    compared += fast.size();
    inked += std::count(walked.begin(), walked.end(), uint8_t(0));
    EXPECT_EQ(differ, 0u) << what;
  };
  for (const FontCase& fc : kFontCases) {
    if (fc.font != fonts::kDejaVuSans && fc.font != fonts::kSourceSans3 && fc.font != fonts::kNotoSansArabic) continue;
    TextScene s;
    ASSERT_TRUE(loadTextScene(*ctx, s, fc.font, fc.text)) << fc.font;
    auto guard = atScopeExit([&] { destroyTextScene(s); });
    RenderOptions o;
    o.samples = VK_SAMPLE_COUNT_1_BIT;
    o.antiAliasing = AntiAliasing::Analytic;
    for (double size : {24.0, 64.0, 150.0}) {
      placeHud(s, size);
      expectSame(s, o, std::string(fc.name) + " " + std::to_string(int(size)) + "px");
    }
    std::uniform_real_distribution<double> unit(0, 1);
    const double size = 40 + 80 * unit(rng);
    placeHud(s, size);
    rotateHud(s, size, unit(rng), unit(rng), 360 * unit(rng));
    expectSame(s, o, std::string(fc.name) + " turned");
    o.renderer = Renderer::Indirect;
    expectSame(s, o, std::string(fc.name) + " turned, indirect renderer");
    o.renderer = Renderer::Mesh;
    placePerspective(s, 480, 200);
    expectSame(s, o, std::string(fc.name) + " perspective");
  }
  std::printf("[analytic cell grid] %llu pixels compared, %llu of them full\n", (unsigned long long)compared,
              (unsigned long long)inked);
  EXPECT_GT(inked, 20000u);  // full pixels, where the grid can apply
}

// No pixel gets two fragments from one glyph: each glyph alone, at 50% alpha, without a depth
// attachment (so nothing but the rasterizer stands between a second fragment and the blend), at
// random offsets, scales and rotations: every pixel is background or blended once.
TEST_F(Analytic, OneFragmentPerPixelAndGlyph) {
  std::mt19937 rng(5);
  int darkest = 255;
  for (const char* glyph : {"H", "O", "g", "@", "W", "&"}) {
    TextScene s;
    ASSERT_TRUE(loadTextScene(*ctx, s, fonts::kDejaVuSerif, glyph));
    auto guard = atScopeExit([&] { destroyTextScene(s); });
    for (int trial = 0; trial < 8; ++trial) {
      RenderOptions o;
      o.depth = false;
      o.color[3] = 0.5f;
      const auto img = renderRandomly(s, rng, 8, 128, o);
      darkest = std::min<int>(darkest, *std::min_element(img.begin(), img.end()));
    }
  }
  EXPECT_GE(darkest, 126) << "a pixel got two fragments of one glyph";
  EXPECT_LE(darkest, 129) << "no pixel was fully covered";
}

// sRGB compositing on an sRGB target (blending in linear light) through the luminance-keyed
// coverage correction: black on white and white on black equal the UNORM target's
// conventional blend (lavapipe: within 1/255).
TEST_F(Analytic, SrgbCompositingOnSrgbTargetsMatchesUnorm) {
  TextScene s;
  ASSERT_TRUE(loadTextScene(*ctx, s, fonts::kDejaVuSans, "Hamburgefonstiv"));
  auto guard = atScopeExit([&] { destroyTextScene(s); });
  placeHud(s, 13);
  for (float ink : {0.0f, 1.0f}) {
    RenderOptions o;
    o.samples = VK_SAMPLE_COUNT_1_BIT;
    o.antiAliasing = AntiAliasing::Analytic;
    o.color[0] = o.color[1] = o.color[2] = ink;  // 0 and 1: the same in both encodings
    o.background = 1 - ink;
    const auto unorm = renderTextScene(s, o);
    o.format = VK_FORMAT_R8G8B8A8_SRGB;
    const auto srgb = renderTextScene(s, o);
    o.compositing = Compositing::Linear;
    const auto linear = renderTextScene(s, o);
    int worst = 0, worstLinear = 0;
    double sum = 0;
    for (size_t i = 0; i < unorm.size(); ++i) {
      worst = std::max(worst, std::abs(int(unorm[i]) - int(srgb[i])));
      worstLinear = std::max(worstLinear, std::abs(int(unorm[i]) - int(linear[i])));
      sum += std::abs(int(unorm[i]) - int(srgb[i]));
    }
    const double mean = sum / double(unorm.size());
    std::printf("[analytic %s on %s] sRGB target, corrected: mean %.3f/255, max %d/255 off the UNORM blend; linear "
                "compositing: max %d/255\n",
                ink == 0 ? "black" : "white", ink == 0 ? "white" : "black", mean, worst, worstLinear);
    // lavapipe: max 1/255; the NVIDIA driver's sRGB blending rounds differently (max 7/255 seen).
    EXPECT_LE(worst, 8);
    EXPECT_LE(mean, 0.5);
    EXPECT_GT(worstLinear, 20) << "linear compositing should look different";
  }
}

// Glyphs pushed into each other and a combining mark over its base, at 50% alpha: no pixel is
// darker than one blend of the union.
// A translucent run whose glyphs overlap (squeezed Latin, Arabic joins, the Devanagari
// headline) against FreeType's union at the same opacity: never darker (an overlap blended or
// counted twice), nor lighter, by more than 2/255; without join variants the overlaps show.
TEST_F(Analytic, TranslucentOverlapsMatchTheUnion) {
  for (const FontCase& fc : kFontCases) {
    if (!fc.joins && std::string(fc.name) != "DejaVuSerif") continue;
    TextScene s;
    ASSERT_TRUE(loadTextScene(*ctx, s, fc.font, fc.text)) << fc.font;
    auto guard = atScopeExit([&] { destroyTextScene(s); });
    if (!fc.joins)
      for (auto& c : s.text.characters) c.pen.x *= 0.8f;
    placeHud(s, 40);
    const std::vector<uint8_t> ref = freetypeCoverage(s);
    RenderOptions o;
    o.samples = VK_SAMPLE_COUNT_1_BIT;
    o.antiAliasing = AntiAliasing::Analytic;
    o.color[3] = 0.5f;
    int darker[2] = {}, lighter[2] = {};
    for (int joins = 1; joins >= 0; --joins) {
      o.joinVariants = joins == 1;
      const auto img = renderTextScene(s, o);
      for (size_t i = 0; i < img.size(); ++i) {
        const double expect = 255.0 * (1.0 - 0.5 * (1.0 - ref[i] / 255.0));  // the union at 50%
        darker[joins] = std::max(darker[joins], int(std::lround(expect - img[i])));
        lighter[joins] = std::max(lighter[joins], int(std::lround(img[i] - expect)));
      }
    }
    std::printf("[analytic translucent] %-18s darkest %d/255 under the union (%d without join variants), "
                "lightest %d/255 over\n",
                fc.name, darker[1], darker[0], lighter[1]);
    EXPECT_LE(darker[1], 2) << fc.name;
    EXPECT_LE(lighter[1], 2) << fc.name;
    EXPECT_GT(darker[0], 8) << fc.name << ": the scene has no overlap to test";
  }
}

TEST_F(Analytic, TranslucentRunBlendsOnce) {
  TextScene s;
  ASSERT_TRUE(loadTextScene(*ctx, s, fonts::kDejaVuSerif, "Wolf AVA fi a\xCC\x88\xCC\x81"));
  auto guard = atScopeExit([&] { destroyTextScene(s); });
  for (auto& c : s.text.characters) c.pen.x *= 0.75f;
  placeHud(s, 64);
  RenderOptions o;
  o.samples = VK_SAMPLE_COUNT_1_BIT;
  o.antiAliasing = AntiAliasing::Analytic;
  o.color[3] = 0.5f;
  const auto img = renderTextScene(s, o);
  const uint8_t darkest = *std::min_element(img.begin(), img.end());
  EXPECT_GE(darkest, 126) << "a pixel was blended more than once";
  EXPECT_LE(darkest, 129);
}

// The same under perspective (a world label), in both AA paths and both renderers: the run's
// glyphs overlap where the pens are squeezed, and only the first at a pixel may blend. (With
// the slice written as z = d * w the depth of the corners rounds apart: 113 pixels blended
// twice in the analytic mesh path, 10 at 4x.)
TEST_F(Analytic, TranslucentPerspectiveRunBlendsOnce) {
  TextScene s;
  ASSERT_TRUE(loadTextScene(*ctx, s, fonts::kDejaVuSerif, "Wolf AVA fi a\xCC\x88\xCC\x81"));
  auto guard = atScopeExit([&] { destroyTextScene(s); });
  for (auto& c : s.text.characters) c.pen.x *= 0.75f;
  placePerspective(s, 480, 240);
  for (int mode = 0; mode < 4; ++mode) {
    const AntiAliasing aa = mode % 2 == 0 ? AntiAliasing::Analytic : AntiAliasing::SampleShading;
    SCOPED_TRACE(std::string(aa == AntiAliasing::Analytic ? "analytic" : "4x sample shading") +
                 (mode < 2 ? ", mesh" : ", indirect"));
    RenderOptions o;
    o.samples = aa == AntiAliasing::Analytic ? VK_SAMPLE_COUNT_1_BIT : VK_SAMPLE_COUNT_4_BIT;
    o.antiAliasing = aa;
    o.renderer = mode < 2 ? Renderer::Mesh : Renderer::Indirect;
    o.color[3] = 0.5f;
    const auto img = renderTextScene(s, o);
    size_t twice = 0;
    for (uint8_t v : img) twice += v < 126;
    const uint8_t darkest = *std::min_element(img.begin(), img.end());
    EXPECT_EQ(twice, 0u) << "pixels blended more than once (darkest " << int(darkest) << ")";
    EXPECT_LE(darkest, 129);
  }
}

}  // namespace
}  // namespace meshtext::test
