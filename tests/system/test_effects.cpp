// Text effects (meshtext/text_effects.h) drawn by the text system, against FreeType:
//  - outline and faux bold: each glyph grown by FT_Outline_EmboldenXY (FreeType's own
//    emboldening, moved back by half its strength: FreeType grows up and right), rasterised by
//    FreeType's exact-area coverage (areaCoverage, 16x: the union of overlapping glyphs);
//  - slant: each glyph sheared by FT_Outline_Transform, rasterised the same way;
//  - an opaque outline in another colour than the fill: the fill's channel is FreeType's
//    coverage of the plain glyphs, the outline's that of the grown ones (no seam at the edge);
//  - a translucent outlined text is never brighter than the grown union blended once;
//  - a hard shadow: FreeType's coverage of the glyphs at the offset, under the fill;
//  - a soft shadow: that coverage convolved with a CPU Gaussian, in every anti-aliasing mode
//    (the per-sample ones at 4x), HUD text, rich text and a label under perspective; a
//    translucent one of overlapping glyphs blended once;
//  - the runs, their order and depths, one draw, and bad effect values reported.
// Images go to build/test-output/effects_*.png.
#include <gtest/gtest.h>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_TRUETYPE_TABLES_H

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>

#include <glm/gtc/matrix_transform.hpp>

#include "meshtext/reference.h"
#include "meshtext/text.h"
#include "support/angled_view.h"
#include "support/coverage.h"
#include "support/fonts.h"
#include "support/freetype_embolden.h"
#include "support/text_scene.h"
#include "support/vk_test.h"

namespace meshtext::test {
namespace {

constexpr uint32_t kW = 420, kH = 90;
constexpr float kSize = 40;  // px per em
const char* kString = "Hamburgefonstiv";

// A glyph's outline for the reference, font units (false: the glyph has no contours).
using GlyphOutlineFn = std::function<bool(uint32_t glyphId, Outline& out)>;

Outline moved(const Outline& o, double dx, double dy) {
  Outline r = o;
  for (Contour& c : r.contours)
    for (Segment& s : c.segments)
      for (Vec2& p : s.p) p.x += dx, p.y += dy;
  return r;
}

std::vector<uint8_t> channel(const std::vector<uint8_t>& rgba, int c);

class EffectsTest : public VulkanTest {
 protected:
  void TearDown() override {
    if (sys) destroyTextSystem(*ctx, *sys);
    sys.reset();
    VulkanTest::TearDown();
  }
  void make(AntiAliasing aa, VkSampleCountFlagBits samples, bool blurGrid = true) {
    if (sys) destroyTextSystem(*ctx, *sys);
    desc = TextPipelineDesc{};
    desc.antiAliasing = aa;
    desc.samples = samples;
    desc.blurAreaGrid = blurGrid;
    sys = createTestTextSystem(*ctx, font, desc);
    ASSERT_TRUE(sys);
  }
  TextItem item(const float color[4]) const {
    TextItem t;
    t.key = 1;
    t.font = font;
    t.sizePx = kSize;
    t.positionPx[0] = 16, t.positionPx[1] = 14;
    std::copy(color, color + 4, t.color);
    t.utf8 = kString;
    return t;
  }
  // One frame of `t` on opaque black, RGBA8.
  std::vector<uint8_t> draw(const TextItem& t) {
    TextView view;
    view.width = kW, view.height = kH;
    prepareText(*ctx, *sys, TextFrameItems{.texts = std::span(&t, 1)}, view);
    RenderTargetDesc rd{kW, kH, desc.samples, VK_FORMAT_R8G8B8A8_UNORM};
    auto target = createRenderTarget(*ctx, rd);
    EXPECT_TRUE(target) << target.error();
    if (!target) return {};
    auto guard = atScopeExit([&] { destroyRenderTarget(*ctx, *target); });
    return drawTextSystem(*ctx, *sys, view, *target);
  }
  // One frame of `label` through `view` on opaque black, its red channel.
  std::vector<uint8_t> drawLabel(const LabelItem& label, const TextView& view) {
    prepareText(*ctx, *sys, TextFrameItems{.labels = std::span(&label, 1)}, view);
    RenderTargetDesc rd{view.width, view.height, desc.samples, VK_FORMAT_R8G8B8A8_UNORM};
    auto target = createRenderTarget(*ctx, rd);
    EXPECT_TRUE(target) << target.error();
    if (!target) return {};
    auto guard = atScopeExit([&] { destroyRenderTarget(*ctx, *target); });
    return channel(drawTextSystem(*ctx, *sys, view, *target), 0);
  }
  // The reference scene `s` (loaded with the label's text) placed as the system drew it: the
  // pens of the first run's characters (every run has the same), drawn by `run`, w x h.
  void placeScene(TextScene& s, const gpu::GpuRun& run, uint32_t w, uint32_t h) {
    const auto chars = frameCharacters(*sys);
    ASSERT_EQ(chars.size(), frameRuns(*sys).size() * s.text.characters.size());
    for (size_t i = 0; i < s.text.characters.size(); ++i) s.text.characters[i].pen = chars[i].pen;
    s.runs = {run};
    s.width = w, s.height = h;
  }
  // FreeType's coverage of the text's layout (the fill run's origin), each glyph by `outlineOf`.
  CoverageImage reference(const GlyphOutlineFn& outlineOf, double dxEm = 0, double dyEm = 0, float sizePx = kSize) {
    const TextLayout& layout = measureText(*sys, font, kString, sizePx);
    const gpu::GpuRun& fill = frameRuns(*sys).back();
    const double ox = (fill.transform.m[12] + 1) * kW / 2, oy = (fill.transform.m[13] + 1) * kH / 2;
    const double upem = fontSlot(*sys, font).font.unitsPerEm;
    std::vector<Outline> outlines(layout.glyphs.size());
    std::vector<OutlinePlacement> placed;
    for (size_t i = 0; i < layout.glyphs.size(); ++i) {
      const GlyphPlacement& g = layout.glyphs[i];
      if (!outlineOf(g.glyphId, outlines[i])) continue;
      placed.push_back({&outlines[i],
                        glyphPlacement(sizePx / upem, ox + sizePx * (g.x + dxEm), oy - sizePx * (g.y - dyEm))});
    }
    Expected<CoverageImage> cov = areaCoverage(placed, kW, kH);
    EXPECT_TRUE(cov) << cov.error();
    return cov ? *cov : CoverageImage{};
  }
  // FT_Outline_EmboldenXY of every glyph by `growthEm` on each side.
  CoverageImage grownReference(double growthEm) {
    const double strength = 2 * growthEm * fontSlot(*sys, font).font.unitsPerEm;
    return reference([&](uint32_t id, Outline& out) {
      Pair pair;
      if (!freetypePair(ft, id, strength, pair)) return false;
      out = moved(pair.after, -strength / 2, -strength / 2);
      return true;
    });
  }
  CoverageImage plainReference(double dxEm = 0, double dyEm = 0, float sizePx = kSize) {
    return reference(
        [&](uint32_t id, Outline& out) {
          Pair pair;
          if (!freetypePair(ft, id, 0, pair)) return false;
          out = pair.before;
          return true;
        },
        dxEm, dyEm, sizePx);
  }
  // A label of `text` at `world`'s origin with a black outline 1/20 em wide and a red shadow.
  LabelItem effectLabel(const char* text, const glm::mat4& world) const {
    LabelItem label;
    label.key = 1;
    label.font = font;
    label.utf8 = text;
    label.world = &world;
    label.effects.outlineEm = 1.0f / 20;
    label.effects.shadowColor[0] = label.effects.shadowColor[3] = 1;
    return label;
  }
  // `label` prepared in two views through the same camera: `runs` runs in each, the later
  // view's placed again (views.cpp) as the first's, colour, depth and transform.
  void prepareInTwoViews(const LabelItem& label, size_t runs) {
    TextView views[2];
    for (TextView& v : views) {
      v.width = 320, v.height = 200;
      v.cameraPosition = {0.0f, -3.0f, 1.0f};
      v.view = glm::lookAt(v.cameraPosition, glm::vec3(0, 0, 0.5f), glm::vec3(0, 0, 1));
      v.projection = glm::perspective(glm::radians(45.0f), 1.6f, 0.1f, 50.0f);
    }
    prepareText(*ctx, *sys, TextFrameItems{.labels = std::span(&label, 1)}, std::span<const TextView>(views));
    const auto first = frameRuns(*sys, 0), second = frameRuns(*sys, 1);
    ASSERT_EQ(first.size(), runs);
    ASSERT_EQ(second.size(), runs);
    for (size_t r = 0; r < runs; ++r) {
      for (int k = 0; k < 16; ++k) EXPECT_FLOAT_EQ(second[r].transform.m[k], first[r].transform.m[k]) << r << " " << k;
      EXPECT_EQ(second[r].depth, first[r].depth) << r;
      EXPECT_EQ(std::memcmp(&second[r].color, &first[r].color, sizeof(gpu::vec4)), 0) << r;
    }
  }
  TextSystemPtr sys;
  FontId font;
  TextPipelineDesc desc;
  FreetypeFont ft{fonts::kDejaVuSans};
};

const float kWhite[4] = {1, 1, 1, 1};

// One channel of an RGBA8 image.
std::vector<uint8_t> channel(const std::vector<uint8_t>& rgba, int c) {
  std::vector<uint8_t> out(rgba.size() / 4);
  for (size_t i = 0; i < out.size(); ++i) out[i] = rgba[4 * i + c];
  return out;
}

// Edge error of one channel (white on black) against a coverage image; writes both PNGs.
EdgeError compare(const std::vector<uint8_t>& ours, const CoverageImage& cov, const std::string& name) {
  const TextColors colors{{255, 255, 255, 255}, {0, 0, 0, 255}};
  const std::vector<uint8_t> ref = compositeCoverage(cov, colors, 1);
  writeGray(outputDir() + "/effects_" + name + "_ours.png", ours, kW, kH);
  writeGray(outputDir() + "/effects_" + name + "_freetype.png", ref, kW, kH);
  Expected<EdgeError> e = edgeError({ours, kW, kH, 1}, {ref, kW, kH, 1}, colors);
  EXPECT_TRUE(e) << e.error();
  if (!e) return {};
  std::printf("[effects %s] vs FreeType: %s\n", name.c_str(), formatEdgeError(*e).c_str());
  return *e;
}

// Limits per mode: analytic is FreeType's box-filter area itself; 4x MSAA is ~7% from it at edge
// pixels for plain text (docs/DESIGN.md §1 "Reference for correctness"), so its limits are those
// of plain text.
struct Mode {
  const char* name;
  AntiAliasing aa;
  VkSampleCountFlagBits samples;
  double maxMae, maxP99;
};
const Mode kModes[] = {{"analytic", AntiAliasing::Analytic, VK_SAMPLE_COUNT_1_BIT, 0.01, 0.05},
                       {"msaa4", AntiAliasing::SampleShading, VK_SAMPLE_COUNT_4_BIT, 0.09, 0.25}};

// The modes that draw soft shadows, 4 samples but for the first: analytic coverage, and the two
// per-sample modes, whose blurred runs are analytic quads too while every other run keeps its
// Loop-Blinn triangles (the blur per sample under SampleShading, per pixel under SampleMask).
const Mode kSoftModes[] = {{"analytic_1x", AntiAliasing::Analytic, VK_SAMPLE_COUNT_1_BIT, 0, 0},
                           {"analytic_4x", AntiAliasing::Analytic, VK_SAMPLE_COUNT_4_BIT, 0, 0},
                           {"shading_4x", AntiAliasing::SampleShading, VK_SAMPLE_COUNT_4_BIT, 0, 0},
                           {"mask_4x", AntiAliasing::SampleMask, VK_SAMPLE_COUNT_4_BIT, 0, 0}};

void expectWithin(const EdgeError& e, const Mode& m, const std::string& name) {
  EXPECT_LE(e.maeEdge, m.maxMae) << name;
  EXPECT_LE(e.p99, m.maxP99) << name;
  EXPECT_NEAR(e.inkRatio, 1.0, 0.01) << name;
}

// The hard shadow the shadow tests draw: opaque red, moved by (0.1, 0.075) em.
void redShadow(TextEffects& fx) {
  const float red[4] = {1, 0, 0, 1};
  std::copy(red, red + 4, fx.shadowColor);
  fx.shadowOffsetEm[0] = 0.1f, fx.shadowOffsetEm[1] = 0.075f;
}

// A fill over its shadow, both white-on-black channels of `img`: green the fill alone (`fill`),
// red the fill over the shadow (fill + (1 - fill) shadow), each against its coverage.
void expectFillOverShadow(const std::vector<uint8_t>& img, const CoverageImage& fill, const CoverageImage& shadow,
                          const Mode& m, const std::string& name) {
  CoverageImage over = fill;
  for (size_t i = 0; i < over.coverage.size(); ++i)
    over.coverage[i] = fill.coverage[i] + (1 - fill.coverage[i]) * shadow.coverage[i];
  expectWithin(compare(channel(img, 1), fill, name + "_fill"), m, name + " fill");
  expectWithin(compare(channel(img, 0), over, name + "_over"), m, name + " over");
}

// The outlined text in one colour is the grown glyphs' union: FreeType's emboldening.
TEST_F(EffectsTest, OutlineMatchesFreetypeEmbolden) {
  for (const Mode& m : kModes)
    for (float width : {1.0f / 32, 1.0f / 12}) {
      make(m.aa, m.samples);
      TextItem t = item(kWhite);
      t.effects.outlineEm = width;
      std::copy(kWhite, kWhite + 4, t.effects.outlineColor);
      const auto img = draw(t);
      ASSERT_EQ(frameRuns(*sys).size(), 2u);
      const double w = effectSteps(width) * kEffectStepEm;
      const std::string name = std::string("outline_") + m.name + "_" + std::to_string(int(std::lround(w * 256)));
      const EdgeError e = compare(channel(img, 0), grownReference(w), name);
      expectWithin(e, m, name);
    }
}

// Faux bold grows the fill itself, by FreeType's emboldening of the same strength; slant is a
// shear of the run: FreeType's FT_Outline_Transform of each glyph (the text has one line, whose
// baseline is the shear's axis). One run each.
TEST_F(EffectsTest, FauxBoldAndSlantMatchFreetype) {
  for (const Mode& m : kModes)
    for (const char* what : {"bold", "slant"}) {
      make(m.aa, m.samples);
      TextItem t = item(kWhite);
      const bool bold = what[0] == 'b';
      (bold ? t.effects.boldEm : t.effects.slant) = bold ? 1.0f / 32 : 0.25f;
      const auto img = draw(t);
      ASSERT_EQ(frameRuns(*sys).size(), 1u);
      const std::string name = std::string(what) + "_" + m.name;
      const CoverageImage ref = bold ? grownReference(1.0 / 32) : reference([&](uint32_t id, Outline& out) {
        return freetypeSheared(ft, id, 0.25, out);
      });
      expectWithin(compare(channel(img, 0), ref, name), m, name);
    }
}

// A red outline under a white fill: green is the fill alone (FreeType's plain coverage), red
// the grown union (FreeType's emboldening): no seam darkens red at the fill's edge.
TEST_F(EffectsTest, OpaqueOutlineLeavesNoSeam) {
  for (const Mode& m : kModes) {
    make(m.aa, m.samples);
    TextItem t = item(kWhite);
    t.effects.outlineEm = 1.0f / 16;
    const float red[4] = {1, 0, 0, 1};
    std::copy(red, red + 4, t.effects.outlineColor);
    const auto img = draw(t);
    const std::string name = std::string("seam_") + m.name;
    const EdgeError fill = compare(channel(img, 1), plainReference(), name + "_fill");
    const EdgeError grown = compare(channel(img, 0), grownReference(1.0 / 16), name + "_grown");
    expectWithin(fill, m, name + " fill");
    expectWithin(grown, m, name + " grown");
  }
}

// Fill and outline in one colour at 50%: no pixel may get more than half of what the opaque
// outlined text gets there (the union, blended once; the opaque image is checked against
// FreeType above); a grown glyph under the fill would give 75% inside. The ring's seam (fill
// over ring at the fill's edge) makes edge pixels lighter, never brighter: measured against
// FreeType's union at 50% and printed.
TEST_F(EffectsTest, TranslucentOutlineBlendsOnce) {
  for (const Mode& m : kModes) {
    make(m.aa, m.samples);
    TextItem t = item(kWhite);
    t.effects.outlineEm = 1.0f / 16;
    std::copy(kWhite, kWhite + 4, t.effects.outlineColor);
    const auto opaque = channel(draw(t), 0);
    t.color[3] = t.effects.outlineColor[3] = 0.5f;
    const auto img = channel(draw(t), 0);
    const CoverageImage grown = grownReference(1.0 / 16), plain = plainReference();
    int over = 0, seam = 0, inside = 0, insideOff = 0;
    double seamSum = 0;
    uint32_t edge = 0;
    for (size_t i = 0; i < img.size(); ++i) {
      over = std::max(over, int(img[i]) - int(std::ceil(opaque[i] / 2.0)));
      const double ref = 127.5 * grown.coverage[i];
      if (plain.coverage[i] > 0 && plain.coverage[i] < 1)
        seam = std::max(seam, int(std::lround(ref - img[i]))), seamSum += (ref - img[i]) / 127.5, edge++;
      if (plain.coverage[i] >= 1 && grown.coverage[i] >= 1) inside++, insideOff += std::abs(int(img[i]) - 128) > 2;
    }
    std::printf("[effects translucent %s] most above half the opaque image %d/255; at the fill's edge pixels (%u) "
                "below FreeType's union at 50%%: mean %.2f%%, most %d/255; %d of %d inside pixels off\n",
                m.name, over, edge, 100 * seamSum / std::max(edge, 1u), seam, insideOff, inside);
    writeGray(outputDir() + "/effects_translucent_" + m.name + ".png", img, kW, kH);
    EXPECT_LE(over, 1) << m.name << ": a pixel blended twice";
    EXPECT_GT(inside, 1000);
    EXPECT_EQ(insideOff, 0) << m.name;
  }
}

// A red hard shadow under a white fill: green is the fill, red the fill over the shadow
// (FreeType's coverages of the glyphs and of the glyphs at the offset).
TEST_F(EffectsTest, HardShadowIsTheTextAtItsOffset) {
  for (const Mode& m : kModes) {
    make(m.aa, m.samples);
    TextItem t = item(kWhite);
    redShadow(t.effects);
    const auto img = draw(t);
    ASSERT_EQ(frameRuns(*sys).size(), 2u);
    const CoverageImage fill = plainReference(), shadow = plainReference(0.1, 0.075);
    expectFillOverShadow(img, fill, shadow, m, std::string("shadow_") + m.name);
  }
}

// `image` convolved with the Gaussian of standard deviation `sigma` px, sampled at whole pixel
// offsets out to 5 sigma and normalised (separable: rows, then columns; zero outside).
std::vector<double> gaussianBlur(const CoverageImage& image, double sigma) {
  const int r = int(std::ceil(5 * sigma)), w = int(image.width), h = int(image.height);
  std::vector<double> k(2 * r + 1);
  double total = 0;
  for (int d = -r; d <= r; ++d) total += k[d + r] = std::exp(-0.5 * d * d / (sigma * sigma));
  for (double& v : k) v /= total;
  std::vector<double> rows(size_t(w) * h, 0.0), out(size_t(w) * h, 0.0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int d = -r; d <= r; ++d)
        if (x + d >= 0 && x + d < w) rows[y * w + x] += k[d + r] * image.coverage[y * w + x + d];
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int d = -r; d <= r; ++d)
        if (y + d >= 0 && y + d < h) out[y * w + x] += k[d + r] * rows[(y + d) * w + x];
  return out;
}

// A soft shadow against its reference (coverage 0..1): the mean error over the shadow's pixels
// (the reference above 1/255), the largest, and ours' ink over the reference's; writes both PNGs
// and prints the figures under `name`.
struct SoftError {
  double mean = 0, most = 0, inkRatio = 0;
  uint32_t pixels = 0;
};
SoftError softError(const std::vector<uint8_t>& ours, const std::vector<double>& ref, uint32_t w, uint32_t h,
                    const std::string& name) {
  SoftError e;
  double sum = 0, ink = 0, refInk = 0;
  std::vector<uint8_t> refImage(ref.size()), diff(ref.size());  // diff: 128 + 4 x (ours - reference)
  for (size_t i = 0; i < ref.size(); ++i) {
    refImage[i] = uint8_t(std::lround(255 * std::clamp(ref[i], 0.0, 1.0)));
    diff[i] = uint8_t(std::clamp(128 + 4 * (ours[i] - 255 * ref[i]), 0.0, 255.0));
    ink += ours[i] / 255.0, refInk += ref[i];
    if (ref[i] < 1 / 255.0) continue;
    const double err = std::abs(ours[i] / 255.0 - ref[i]);
    sum += err, e.most = std::max(e.most, err), e.pixels++;
  }
  e.mean = sum / std::max(e.pixels, 1u), e.inkRatio = ink / refInk;
  writeGray(outputDir() + "/effects_" + name + "_ours.png", ours, w, h);
  writeGray(outputDir() + "/effects_" + name + "_reference.png", refImage, w, h);
  writeGray(outputDir() + "/effects_" + name + "_diff.png", diff, w, h);
  std::printf("[effects %s] %u shadow pixels: mean error %.3f%%, most %.1f%%, ink ratio %.4f\n", name.c_str(), e.pixels,
              100 * e.mean, 100 * e.most, e.inkRatio);
  return e;
}

// A soft shadow of at least 1000 pixels (kW x kH) within 2% mean error of its reference, its ink
// within 2%; returns the figures.
SoftError expectSoftShadow(const std::vector<uint8_t>& ours, const std::vector<double>& ref, const std::string& name) {
  const SoftError e = softError(ours, ref, kW, kH, name);
  EXPECT_GT(e.pixels, 1000u) << name;
  EXPECT_LE(e.mean, 0.02) << name;
  EXPECT_NEAR(e.inkRatio, 1.0, 0.02) << name;
  return e;
}

// A label in the world's XY plane at `world`'s origin, 0.5 m per em, centred, and the oblique
// perspective view of it that the label tests look through.
LabelItem planeLabel(FontId font, const char* text, const glm::mat4& world) {
  LabelItem label;
  label.key = 1;
  label.font = font;
  label.billboard = false;
  label.constantScreenSize = false;
  label.size = 0.5f;  // metres per em
  label.anchor = TextAnchor::Center;
  label.utf8 = text;
  label.world = &world;
  return label;
}

// A soft shadow is the hard shadow's exact coverage (FreeType's area of the union of the
// glyphs at the offset) convolved with a Gaussian of sigma = blur / 2 (CSS text-shadow): the
// CPU convolution above. The fill is transparent, so the image is the shadow alone (white on
// black); the mean error over the shadow's pixels (the reference above 1/255) is at most 2%
// of full coverage and the ink within 2%, at 3 radii, 2 sizes, in every mode of kSoftModes (the
// per-sample ones at 4x MSAA: the same quads, the blur computed by their fragment shader), in
// one draw and with no diagnostic.
TEST_F(EffectsTest, SoftShadowIsTheGaussianOfTheExactCoverage) {
  const float clear[4] = {1, 1, 1, 0};
  for (const Mode& m : kSoftModes) {
    make(m.aa, m.samples);
    for (float sizePx : {20.0f, 40.0f})
      for (float blurPx : {2.0f, 5.0f, 12.0f}) {
        TextItem t = item(clear);
        t.sizePx = sizePx;
        t.positionPx[1] = 24;
        std::copy(kWhite, kWhite + 4, t.effects.shadowColor);
        t.effects.shadowOffsetEm[0] = 0.1f, t.effects.shadowOffsetEm[1] = 0.1f;
        t.effects.shadowBlurPx = blurPx;
        const auto ours = channel(draw(t), 0);
        ASSERT_EQ(frameRuns(*sys).size(), 2u);
        EXPECT_FLOAT_EQ(frameRuns(*sys)[0].blurSigma, blurPx / 2);
        EXPECT_EQ(textStats(*sys).draws, 1u);
        EXPECT_TRUE(textDiagnostics(*sys).empty()) << m.name;
        const std::vector<double> ref = gaussianBlur(plainReference(0.1, 0.1, sizePx), blurPx / 2);
        const std::string name = std::string("soft_") + m.name + "_" + std::to_string(int(sizePx)) + "px_blur" +
                                 std::to_string(int(blurPx));
        expectSoftShadow(ours, ref, name);
      }
  }
}

// Soft shadows from the glyphs' area grids (TextPipelineDesc::blurAreaGrid, the default) against
// the same shadows with every blurred pixel walking its curves, both against the CPU Gaussian of
// the exact coverage. Where a glyph's cells are at most half the blur's sigma (blur 12 px: sigma
// 6 px, cells of at most 3 px; at 20 px blur 5, sigma 2.5 px, the smaller glyphs) the grid is
// used: the image differs from the walk's and is within 0.3% mean and 1.5% at any pixel of the
// reference, where the walk's 16 rows at the Gaussian's quantiles are within 2% (measured on
// lavapipe: grid 0.10-0.17% mean, 0.2-0.9% most; walk 0.40-0.73%, 2.7-4.9%). Where no glyph's
// cells are (40 px, blur 2: sigma 1 px, every glyph's cells over 0.5 px tall) the two are the
// same byte for byte.
TEST_F(EffectsTest, SoftShadowFromTheAreaGridsMatchesTheWalk) {
  const float clear[4] = {1, 1, 1, 0};
  struct Case {
    float sizePx, blurPx;
    bool gridUsed;
  };
  for (const Mode& m : kSoftModes) {
    if (m.aa == AntiAliasing::Analytic && m.samples != VK_SAMPLE_COUNT_1_BIT) continue;
    for (const Case& c : {Case{20, 5, true}, Case{20, 12, true}, Case{40, 12, true}, Case{40, 2, false}}) {
      TextItem t = item(clear);
      t.sizePx = c.sizePx;
      t.positionPx[1] = 24;
      std::copy(kWhite, kWhite + 4, t.effects.shadowColor);
      t.effects.shadowOffsetEm[0] = 0.1f, t.effects.shadowOffsetEm[1] = 0.1f;
      t.effects.shadowBlurPx = c.blurPx;
      std::vector<uint8_t> images[2];
      for (bool grid : {false, true}) {
        make(m.aa, m.samples, grid);
        t.font = font;  // this system's
        images[grid] = channel(draw(t), 0);
        EXPECT_TRUE(textDiagnostics(*sys).empty()) << m.name;
      }
      const std::string name = std::string("grid_") + m.name + "_" + std::to_string(int(c.sizePx)) + "px_blur" +
                               std::to_string(int(c.blurPx));
      const std::vector<double> ref = gaussianBlur(plainReference(0.1, 0.1, c.sizePx), c.blurPx / 2);
      expectSoftShadow(images[0], ref, name + "_walk");
      const SoftError e = expectSoftShadow(images[1], ref, name);
      double sum = 0, most = 0;
      uint32_t differing = 0, pixels = 0;
      for (size_t i = 0; i < ref.size(); ++i) {
        const double d = std::abs(double(images[1][i]) - images[0][i]) / 255;
        differing += d > 0;
        if (ref[i] < 1 / 255.0) continue;
        sum += d, most = std::max(most, d), ++pixels;
      }
      std::printf("[effects %s] grid against walk: mean %.3f%%, most %.1f%%, %u pixels differ\n", name.c_str(),
                  100 * sum / std::max(pixels, 1u), 100 * most, differing);
      if (c.gridUsed) {
        EXPECT_GT(differing, 0u) << name << ": the grid was not used";
        EXPECT_LE(e.mean, 0.003) << name;
        EXPECT_LE(e.most, 0.015) << name;
      } else {
        EXPECT_EQ(differing, 0u) << name << ": cells wider than sigma / 2 must walk";
      }
    }
  }
}

// A soft shadow of a Label3D seen at an angle under perspective, its blur in pixels on screen:
// against the exact winding coverage of the shadow run's glyphs (16 samples) blurred on the
// CPU by the Gaussian of sigma = blur / 2 in screen pixels; the fill is transparent.
// Measured on lavapipe: mean error 0.53%, ink 1.0008 (analytic 1x, SampleMask 4x), 0.43% and
// 1.0014 (SampleShading 4x). (Before the vertices of quads in front of the eye were divided by w,
// docs/DESIGN.md §2 "Depth slices", a second fragment of the run passed its depth test where the
// quads of 'S' and 'h' overlap: 2.07% and 7.7% more ink analytic, 1.0% and 3.1% at 4x.)
TEST_F(EffectsTest, SoftShadowOfALabelUnderPerspective) {
  for (const Mode& m : kSoftModes) {
    if (m.aa == AntiAliasing::Analytic && m.samples != VK_SAMPLE_COUNT_1_BIT) continue;
    constexpr uint32_t w = 320, h = 200;
    const char* text = "Shadow";
    make(m.aa, m.samples);
    const glm::mat4 world(1.0f);
    LabelItem label = planeLabel(font, text, world);
    label.color[3] = 0;
    std::copy(kWhite, kWhite + 4, label.effects.shadowColor);
    label.effects.shadowBlurPx = 6;
    TextScene s;  // the reference: the plain glyphs at the shadow run's pens
    ASSERT_TRUE(loadTextScene(*ctx, s, fonts::kDejaVuSans, text));
    auto sceneGuard = atScopeExit([&] { destroyTextScene(s); });
    const auto img = drawLabel(label, angledView(w, h));
    ASSERT_FALSE(img.empty());
    ASSERT_EQ(frameRuns(*sys).size(), 2u);
    placeScene(s, frameRuns(*sys).front(), w, h);                      // the shadow's run: its offset in the transform
    const auto exact = exactSceneCoverage(s, VK_SAMPLE_COUNT_16_BIT);  // 255 = background
    CoverageImage hard{w, h, std::vector<float>(exact.size())};
    for (size_t i = 0; i < exact.size(); ++i) hard.coverage[i] = float(255 - exact[i]) / 255.0f;
    const std::string name = std::string("soft_label_") + m.name;
    const SoftError e = softError(img, gaussianBlur(hard, label.effects.shadowBlurPx / 2), w, h, name);
    ASSERT_GT(e.pixels, 2000u) << name;
    EXPECT_LE(e.mean, 0.01) << name;
    EXPECT_NEAR(e.inkRatio, 1.0, 0.02) << name;
    EXPECT_TRUE(textDiagnostics(*sys).empty()) << name;
  }
}

// Shadow (blurred), outline and fill in every mode: three runs in one draw, no diagnostic, and the
// fill's interior drawn over the shadow (the blurred quads take no other run's samples).
TEST_F(EffectsTest, BlurredRunsDrawInTheOneDrawInEveryMode) {
  for (const Mode& m : kSoftModes) {
    make(m.aa, m.samples);
    TextItem t = item(kWhite);
    t.effects.shadowColor[0] = t.effects.shadowColor[3] = 1, t.effects.shadowBlurPx = 6;  // red, soft
    t.effects.outlineEm = 1.0f / 20;
    const auto img = draw(t);
    EXPECT_EQ(frameRuns(*sys).size(), 3u) << m.name;
    EXPECT_EQ(textStats(*sys).draws, 1u) << m.name;
    EXPECT_TRUE(textDiagnostics(*sys).empty()) << m.name;
    const CoverageImage fill = plainReference();
    uint32_t inside = 0, off = 0;
    for (size_t i = 0; i < fill.coverage.size(); ++i)
      if (fill.coverage[i] >= 1) inside++, off += img[4 * i + 1] != 255;  // green: the fill alone
    EXPECT_GT(inside, 1000u) << m.name;
    EXPECT_EQ(off, 0u) << m.name;
  }
}

// Per-sample pipelines keep the band and curve tables off the GPU (GpuGlyphTables::analytic)
// until a blurred run needs them; then they go up whole, and the soft shadow is drawn as by a
// system that had them from its first frame. Analytic pipelines have them from the start.
TEST_F(EffectsTest, CurvesReachTheGpuWithTheFirstBlurredRun) {
  for (const Mode& m : kSoftModes) {
    make(m.aa, m.samples);
    const bool analytic = m.aa == AntiAliasing::Analytic;
    const std::vector<uint8_t> plain = draw(item(kWhite));
    const GlyphTablesSize cpu = glyphTablesSize(glyphTables(*sys));
    EXPECT_GT(cpu.curves, cpu.vertices + cpu.triangles) << m.name << ": most of the tables' bytes";
    EXPECT_EQ(gpuGlyphTables(*sys).analytic, analytic) << m.name;
    EXPECT_EQ(gpuGlyphTables(*sys).uploaded.curves, analytic ? cpu.curves : 0u) << m.name;
    EXPECT_EQ(gpuGlyphTables(*sys).uploaded.bands, analytic ? cpu.bands : 0u) << m.name;
    EXPECT_EQ(gpuGlyphTables(*sys).curves.size == 0, !analytic) << m.name << ": no curve buffer";
    const size_t held = cpu.entries + cpu.glyphlets + cpu.vertices + cpu.triangles + cpu.paints + cpu.paintStops +
                        (analytic ? cpu.bands + cpu.curves : 0);
    EXPECT_EQ(gpuGlyphTables(*sys).usedBytes(), held) << m.name << ": what the buffers hold";
    EXPECT_LE(gpuGlyphTables(*sys).usedBytes(), gpuGlyphTables(*sys).bytes()) << m.name;
    TextItem soft = item(kWhite);
    soft.effects.shadowColor[0] = soft.effects.shadowColor[3] = 1, soft.effects.shadowBlurPx = 6;
    const std::vector<uint8_t> late = draw(soft);
    EXPECT_TRUE(gpuGlyphTables(*sys).analytic) << m.name;
    EXPECT_EQ(gpuGlyphTables(*sys).uploaded.curves, glyphTablesSize(glyphTables(*sys)).curves) << m.name;
    EXPECT_EQ(gpuGlyphTables(*sys).uploaded.bands, glyphTablesSize(glyphTables(*sys)).bands) << m.name;
    make(m.aa, m.samples);
    const std::vector<uint8_t> fresh = draw(soft);
    EXPECT_TRUE(late == fresh) << m.name << ": the shadow as from the first frame";
    EXPECT_FALSE(late == plain) << m.name << ": a shadow was drawn";
    std::printf("[tables] %s: curves %zu B, bands %zu B, vertices %zu B, triangles %zu B\n", m.name, cpu.curves,
                cpu.bands, cpu.vertices, cpu.triangles);
  }
}

// The same for a soft-shadowed label drawn only in a later view (behind the first view's
// camera, a culled run there): its blurred runs exist only in that view's runs.
TEST_F(EffectsTest, CurvesReachTheGpuForABlurredRunOfALaterViewOnly) {
  make(AntiAliasing::SampleMask, VK_SAMPLE_COUNT_4_BIT);
  const glm::mat4 world(1.0f);
  LabelItem label = planeLabel(font, "Shade", world);
  label.effects.shadowColor[0] = label.effects.shadowColor[3] = 1, label.effects.shadowBlurPx = 4;
  TextView views[2];
  for (int v = 0; v < 2; ++v) {
    views[v].width = 320, views[v].height = 200;
    views[v].cameraPosition = {0.0f, v == 0 ? 3.0f : -3.0f, 1.0f};
    // Both look along +y: the first from beyond the label (it is behind), the second at it.
    const glm::vec3 ahead = views[v].cameraPosition + glm::vec3(0, 1, -0.1f);
    views[v].view = glm::lookAt(views[v].cameraPosition, ahead, glm::vec3(0, 0, 1));
    views[v].projection = glm::perspective(glm::radians(45.0f), 1.6f, 0.1f, 50.0f);
  }
  prepareText(*ctx, *sys, TextFrameItems{.labels = std::span(&label, 1)}, std::span<const TextView>(views));
  for (const TextDiagnostic& d : textDiagnostics(*sys)) ADD_FAILURE() << d.message;
  ASSERT_FALSE(frameRuns(*sys, 1).empty());
  float blurFirst = 0, blurLater = 0;
  for (const gpu::GpuRun& r : frameRuns(*sys, 0)) blurFirst = std::max(blurFirst, r.blurSigma);
  for (const gpu::GpuRun& r : frameRuns(*sys, 1)) blurLater = std::max(blurLater, r.blurSigma);
  EXPECT_EQ(blurFirst, 0.0f) << "culled in the first view";
  EXPECT_EQ(blurLater, 2.0f) << "blurred in the later one";
  EXPECT_TRUE(gpuGlyphTables(*sys).analytic);
  EXPECT_EQ(gpuGlyphTables(*sys).uploaded.curves, glyphTablesSize(glyphTables(*sys)).curves);
}

// Shadow, outline and fill: three runs in that order, each nearer, in one draw.
TEST_F(EffectsTest, RunsInOrderInOneDraw) {
  make(AntiAliasing::Analytic, VK_SAMPLE_COUNT_1_BIT);
  TextItem t = item(kWhite);
  t.effects.outlineEm = 1.0f / 20;
  t.effects.shadowColor[3] = 1;
  t.effects.slant = 0.2f;
  draw(t);
  const auto runs = frameRuns(*sys);
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(textStats(*sys).draws, 1u);
  for (size_t r = 1; r < runs.size(); ++r) EXPECT_LT(runs[r].depth, runs[r - 1].depth) << r;
  const auto chars = frameCharacters(*sys);
  const size_t n = chars.size() / 3;
  for (size_t i = 0; i < chars.size(); ++i) EXPECT_EQ(chars[i].run, i / n) << i;
  EXPECT_EQ(runs[0].color.w, 1.0f);                                        // the shadow's colour
  EXPECT_NE(runs[0].transform.m[12], runs[2].transform.m[12]);             // moved by its offset
  EXPECT_FLOAT_EQ(runs[2].transform.m[4], runs[2].transform.m[0] * 0.2f);  // slant: x += 0.2 y
}

// An outlined Label3D in its entity's plane, seen at an angle under perspective: against the
// exact winding test of FreeType's emboldened glyphs through the inverse of the label's run
// transform (16 standard sample positions a pixel; 4x MSAA at its own 4 positions).
TEST_F(EffectsTest, OutlinedLabelUnderPerspective) {
  constexpr uint32_t w = 320, h = 200;
  const char* text = "Outlined";
  const float outline = 1.0f / 16;
  for (const Mode& m : kModes) {
    make(m.aa, m.samples);
    const glm::mat4 world(1.0f);  // the label in the world's XY plane at the origin
    LabelItem label = planeLabel(font, text, world);
    label.effects.outlineEm = outline;
    std::copy(kWhite, kWhite + 4, label.effects.outlineColor);
    const auto img = drawLabel(label, angledView(w, h));
    ASSERT_EQ(frameRuns(*sys).size(), 2u);
    ASSERT_FALSE(img.empty());
    // The reference scene: the same glyphs and pens, FreeType's grown outlines, the fill run.
    TextScene s;
    ASSERT_TRUE(loadTextScene(*ctx, s, fonts::kDejaVuSans, text));
    auto sceneGuard = atScopeExit([&] { destroyTextScene(s); });
    const double strength = 2 * effectSteps(outline) * kEffectStepEm * s.font.unitsPerEm;
    for (uint32_t id : s.text.glyphIds) {
      Pair pair;
      if (!freetypePair(ft, id, strength, pair)) continue;
      s.outlines[id].outline = moved(pair.after, -strength / 2, -strength / 2);
      GlyphMetrics& gm = s.outlines[id].metrics;
      gm.xMin -= strength, gm.yMin -= strength, gm.xMax += strength, gm.yMax += strength;
    }
    placeScene(s, frameRuns(*sys).back(), w, h);
    const auto exact = exactSceneCoverage(s, m.aa == AntiAliasing::Analytic ? VK_SAMPLE_COUNT_16_BIT : m.samples);
    // exactSceneCoverage: 255 = background, the image white on black: compare ink.
    std::vector<uint8_t> ref(exact.size());
    for (size_t i = 0; i < ref.size(); ++i) ref[i] = uint8_t(255 - exact[i]);
    const auto [err, edges] = meanEdgeError(img, ref);
    std::printf("[effects label %s] outlined label under perspective vs exact winding of FreeType's emboldening: "
                "mean edge error %.2f%% over %u px\n",
                m.name, 100 * err, edges);
    writeGray(outputDir() + "/effects_label_" + m.name + "_ours.png", img, w, h);
    writeGray(outputDir() + "/effects_label_" + m.name + "_exact.png", ref, w, h);
    EXPECT_GT(edges, 500u);
    // 16 samples quantise the reference's area to 1/16 (~3% at an edge pixel on their own); the
    // MSAA image has the reference's own sample positions.
    EXPECT_LE(err, m.aa == AntiAliasing::Analytic ? 0.05 : 0.02) << m.name;
  }
}

// A label with shadow and outline in two views: each later view places every run of the label
// again (views.cpp), with its pass's colour, offset and depth; the same camera gives the same runs.
TEST_F(EffectsTest, LabelEffectRunsInLaterViews) {
  make(AntiAliasing::Analytic, VK_SAMPLE_COUNT_1_BIT);
  const glm::mat4 world = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 0.5f));
  LabelItem label = effectLabel("Both", world);
  label.effects.slant = 0.1f;
  prepareInTwoViews(label, 3);
  const auto first = frameRuns(*sys, 0);
  ASSERT_EQ(first.size(), 3u);
  EXPECT_LT(first[1].depth, first[0].depth);  // shadow, outline, fill: each nearer
  EXPECT_LT(first[2].depth, first[1].depth);
  EXPECT_EQ(first[0].color.x, 1.0f);  // the shadow's red
  EXPECT_EQ(first[1].color.x, 0.0f);  // the outline's black
}

// Under a glyph budget the grown glyphs wait like any glyph: frames draw what is built, and
// once everything is, the image is the one drawn without a budget (no ring was cached while a
// glyph it is cut by was still waiting).
TEST_F(EffectsTest, GrownGlyphsWaitForTheBudget) {
  make(AntiAliasing::Analytic, VK_SAMPLE_COUNT_1_BIT);
  const float half[4] = {1, 1, 1, 0.5f};
  TextItem t = item(half);
  t.effects.outlineEm = 1.0f / 16;
  t.effects.outlineColor[3] = 0.5f;
  const auto unbudgeted = draw(t);
  make(AntiAliasing::Analytic, VK_SAMPLE_COUNT_1_BIT);
  setGlyphBuildBudget(*sys, 3);
  std::vector<uint8_t> img;
  int frames = 0;
  do {
    img = draw(t);
    ASSERT_LT(++frames, 40);
  } while (textStats(*sys).glyphsWaiting > 0);
  img = draw(t);  // the frame after the last glyph was built
  EXPECT_GT(frames, 3);
  uint32_t differ = 0;
  for (size_t i = 0; i < img.size(); ++i) differ += img[i] != unbudgeted[i];
  EXPECT_EQ(differ, 0u) << "after " << frames << " frames";
}

// Slant leans each glyph about its own baseline: on every line the pens move by -slant * y, so
// that the run's shear (x += slant * y) puts each glyph's origin back where the layout has it.
TEST_F(EffectsTest, SlantKeepsEveryLineInPlace) {
  make(AntiAliasing::Analytic, VK_SAMPLE_COUNT_1_BIT);
  TextItem t = item(kWhite);
  t.utf8 = "Line one\nLine two\nthree";
  t.effects.slant = 0.3f;
  draw(t);
  const TextLayout& layout = measureText(*sys, font, t.utf8, kSize);
  const auto chars = frameCharacters(*sys);
  ASSERT_EQ(chars.size(), layout.glyphs.size());
  ASSERT_LT(layout.glyphs.back().y, -1.0);  // the third line's baseline, em below the first
  for (size_t i = 0; i < chars.size(); ++i) {
    EXPECT_NEAR(chars[i].pen.x + 0.3f * chars[i].pen.y, layout.glyphs[i].x, 1e-5) << i;
    EXPECT_NEAR(chars[i].pen.y, layout.glyphs[i].y, 1e-6) << i;
  }
}

// Bad effect values are reported with their field and the component skipped.
TEST_F(EffectsTest, BadValuesAreReported) {
  make(AntiAliasing::Analytic, VK_SAMPLE_COUNT_1_BIT);
  struct Case {
    const char* field;
    std::function<void(TextEffects&)> set;
  };
  const Case cases[] = {
      {"effects.outlineEm", [](TextEffects& fx) { fx.outlineEm = -0.1f; }},
      {"effects.outlineEm", [](TextEffects& fx) { fx.outlineEm = 0.2f, fx.boldEm = 0.1f; }},
      {"effects.boldEm", [](TextEffects& fx) { fx.boldEm = NAN; }},
      {"effects.slant", [](TextEffects& fx) { fx.slant = 3; }},
      {"effects.shadowColor[3]", [](TextEffects& fx) { fx.shadowColor[3] = INFINITY; }},
      {"effects.shadowOffsetEm[1]", [](TextEffects& fx) { fx.shadowOffsetEm[1] = NAN; }},
      {"effects.shadowBlurPx", [](TextEffects& fx) { fx.shadowBlurPx = -1; }},
      {"effects.shadowBlurPx", [](TextEffects& fx) { fx.shadowBlurPx = NAN; }},
      {"effects.shadowBlurPx", [](TextEffects& fx) { fx.shadowBlurPx = 1000; }},
  };
  uint64_t key = 10;
  for (const Case& c : cases) {
    TextItem t = item(kWhite);
    t.key = key++;
    c.set(t.effects);
    draw(t);
    const auto d = textDiagnostics(*sys);
    ASSERT_EQ(d.size(), 1u) << c.field;
    EXPECT_EQ(d[0].field, c.field);
    EXPECT_TRUE(d[0].skipped);
    EXPECT_NE(d[0].message.find(c.field), std::string::npos) << d[0].message;
    EXPECT_EQ(frameRuns(*sys).size(), 0u);
  }
}

// ---- Rich text ---------------------------------------------------------------------------------
//
// Spans of several colours, sizes and fonts, a faux bold span and a faux italic one, against
// FreeType: each glyph of the rich layout (measureRichText) at its pen, its size and in its
// span's font, emboldened by FT_Outline_EmboldenXY in em of its own size (so that the outline
// is as wide on every span) and sheared (x += slant y about its baseline) for faux italic.

// `o` sheared about y = 0: x += slant * y for every point (an affine map: exact for curves).
Outline sheared(const Outline& o, double slant) {
  Outline r = o;
  for (Contour& c : r.contours)
    for (Segment& seg : c.segments)
      for (Vec2& p : seg.p) p.x += slant * p.y;
  return r;
}

// An axis-aligned rectangle in pixels, y down.
struct PixelRect {
  double x0, y0, x1, y1;
};
double overlap(double a0, double a1, double b0, double b1) {
  return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
}
double overlapArea(const PixelRect& a, const PixelRect& b) {
  return overlap(a.x0, a.x1, b.x0, b.x1) * overlap(a.y0, a.y1, b.y0, b.y1);
}
// The exact box-filter coverage of the union of `rects` (no three of them overlapping): per pixel
// the rectangles' areas in it minus the pairwise overlaps' (inclusion-exclusion).
CoverageImage rectCoverage(std::span<const PixelRect> rects, uint32_t w, uint32_t h) {
  CoverageImage c{w, h, std::vector<float>(size_t(w) * h, 0.0f)};
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      const PixelRect px{double(x), double(y), x + 1.0, y + 1.0};
      double area = 0;
      for (size_t i = 0; i < rects.size(); ++i) {
        area += overlapArea(rects[i], px);
        for (size_t j = i + 1; j < rects.size(); ++j) {
          const PixelRect both{std::max(rects[i].x0, rects[j].x0), std::max(rects[i].y0, rects[j].y0),
                               std::min(rects[i].x1, rects[j].x1), std::min(rects[i].y1, rects[j].y1)};
          if (both.x0 < both.x1 && both.y0 < both.y1) area -= overlapArea(both, px);
        }
      }
      c.coverage[size_t(y) * w + x] = float(area);
    }
  return c;
}
// A rectangle as an outline in pixels (for areaCoverage with the identity placement).
Outline rectOutline(const PixelRect& r) {
  Outline o;
  Contour& c = o.contours.emplace_back();
  const Vec2 p[4] = {{r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}};
  for (int k = 0; k < 4; ++k) c.segments.push_back({Segment::Line, {p[k], p[(k + 1) % 4]}});
  return o;
}

const char* kSpaces = "          ";  // ten spaces: a decoration with no glyph ink

class RichEffectsTest : public EffectsTest {
 protected:
  // kSpaces underlined in `color`: the image is the line's alone.
  TextItem underlinedSpaces(const float color[4]) {
    TextItem t = item(color);
    t.utf8 = kSpaces;
    spans = {{.begin = 0, .end = 10, .decorations = kUnderline}};
    t.spans = spans;
    return t;
  }
  void makeRich(AntiAliasing aa, VkSampleCountFlagBits samples) {
    make(aa, samples);
    Expected<FontId> f = addSystemFont(*sys, fonts::kDejaVuSerif);
    ASSERT_TRUE(f) << f.error();
    serif = *f;
  }
  // "Ham" plain, "burg" yellow at 1.25 x, "efo" magenta in the serif, "ns" faux bold, "tiv"
  // faux italic (every colour's red 1, so the red channel is the coverage of all of it).
  TextItem richItem(const float color[4]) {
    TextItem t = item(color);
    spans.assign(4, TextSpan{});
    spans[0] = {.begin = 3, .end = 7, .sizeScale = 1.25f, .hasColor = true, .color = {1, 1, 0, color[3]}};
    spans[1] = {.begin = 7, .end = 10, .font = serif, .hasColor = true, .color = {1, 0, 1, color[3]}};
    spans[2] = {.begin = 10, .end = 12, .fauxBold = true};
    spans[3] = {.begin = 12, .end = 15, .fauxItalic = true};
    t.spans = spans;
    return t;
  }
  // FreeType's coverage of the rich layout of `t`, each glyph grown by `growthEm` (em of the
  // item's size) besides its span's faux bold, moved by (dxEm, dyEm) of the item's size.
  // `extra`: more outlines (pixels) in the union; `originRun`: a glyph run without offset (the
  // last run by default) whose transform gives the item's origin.
  CoverageImage richReference(const TextItem& t, double growthEm, double dxEm = 0, double dyEm = 0,
                              std::span<const OutlinePlacement> extra = {}, int originRun = -1) {
    const TextLayout& layout = measureRichText(*sys, t, t.utf8, t.spans);
    const auto [ox, oy] = origin(originRun);
    std::vector<Outline> outlines(layout.glyphs.size());
    std::vector<OutlinePlacement> placed;
    for (size_t i = 0; i < layout.glyphs.size(); ++i) {
      const GlyphPlacement& g = layout.glyphs[i];
      EXPECT_EQ(g.font, 0u);  // no fallback glyphs in this string
      const TextSpan* span = g.span < t.spans.size() ? &t.spans[g.span] : nullptr;
      FreetypeFont& face = g.chain == 1 ? ftSerif : ft;
      const double upem = face.unitsPerEm();
      const uint32_t steps = effectSteps((t.effects.boldEm + (span && span->fauxBold ? kFauxBoldEm : 0)) / g.scale) +
                             effectSteps(growthEm / g.scale);
      const double strength = 2 * steps * kEffectStepEm * upem;
      Pair pair;
      if (!freetypePair(face, g.glyphId, strength, pair)) continue;
      outlines[i] = steps ? moved(pair.after, -strength / 2, -strength / 2) : pair.before;
      if (span && span->fauxItalic) {
        if (steps) outlines[i] = sheared(outlines[i], kFauxItalicSlant);
        else if (!freetypeSheared(face, g.glyphId, kFauxItalicSlant, outlines[i])) continue;
      }
      placed.push_back({&outlines[i],
                        glyphPlacement(kSize * g.scale / upem, ox + kSize * (g.x + dxEm), oy - kSize * (g.y - dyEm))});
    }
    placed.insert(placed.end(), extra.begin(), extra.end());
    Expected<CoverageImage> cov = areaCoverage(placed, kW, kH);
    EXPECT_TRUE(cov) << cov.error();
    return cov ? *cov : CoverageImage{};
  }
  // The item's origin in pixels: the translation of frame run `run` (-1: the last), a glyph run.
  std::pair<double, double> origin(int run) {
    const auto runs = frameRuns(*sys);
    const gpu::GpuRun& r = runs[run < 0 ? runs.size() - 1 : size_t(run)];
    return {(r.transform.m[12] + 1) * kW / 2, (r.transform.m[13] + 1) * kH / 2};
  }
  // The underline of t's bytes [begin, end) (one line, DejaVu Sans at scale 1) from FreeType's post
  // table (its top and thickness) and the layout's advances, grown by `growthEm` on every side and
  // moved by (dxEm, dyEm) (y down), pixels; the origin from frame run `originRun`.
  PixelRect underline(const TextItem& t, uint32_t begin, uint32_t end, double growthEm, int originRun, double dxEm = 0,
                      double dyEm = 0) {
    const auto* post = static_cast<const TT_Postscript*>(FT_Get_Sfnt_Table(ft.face, FT_SFNT_POST));
    EXPECT_NE(post, nullptr);
    const double upem = ft.unitsPerEm();
    const double top = post->underlinePosition / upem;
    const double bottom = top - std::max<int>(1, post->underlineThickness) / upem;
    const TextLayout& layout = measureRichText(*sys, t, t.utf8, t.spans);
    double x0 = INFINITY, x1 = -INFINITY;
    for (const GlyphPlacement& g : layout.glyphs)
      if (g.byte >= begin && g.byte < end) x0 = std::min(x0, g.x), x1 = std::max(x1, g.x + g.advance);
    const auto [ox, oy] = origin(originRun);
    return {ox + kSize * (x0 - growthEm + dxEm), oy - kSize * (top + growthEm - dyEm),
            ox + kSize * (x1 + growthEm + dxEm), oy - kSize * (bottom - growthEm - dyEm)};
  }
  FontId serif;
  std::vector<TextSpan> spans;
  FreetypeFont ftSerif{fonts::kDejaVuSerif};
};

// The span flags drawn: the faux bold span's glyphs grown by kFauxBoldEm (FreeType's
// emboldening), the faux italic span's sheared about the baseline (FT_Outline_Transform), the
// other spans as they are; one run per span.
TEST_F(RichEffectsTest, FauxBoldAndItalicSpansMatchFreetype) {
  for (const Mode& m : kModes) {
    makeRich(m.aa, m.samples);
    const TextItem t = richItem(kWhite);
    const auto img = draw(t);
    EXPECT_EQ(frameRuns(*sys).size(), 5u);
    const std::string name = std::string("rich_faux_") + m.name;
    expectWithin(compare(channel(img, 0), richReference(t, 0), name), m, name);
    EXPECT_TRUE(textDiagnostics(*sys).empty());
  }
}

// An outline on rich text: every span's glyphs grown by the same width in pixels (on top of a
// faux bold span's growth), the union of all of them in the red channel.
TEST_F(RichEffectsTest, OutlineMatchesFreetypeEmbolden) {
  for (const Mode& m : kModes) {
    const std::string name = std::string("rich_outline_") + m.name;
    makeRich(m.aa, m.samples);
    TextItem t = richItem(kWhite);
    t.effects.outlineEm = 1.0f / 16;
    std::fill(t.effects.outlineColor, t.effects.outlineColor + 4, 1.0f);  // white: red 1, as the fills'
    const auto img = draw(t);
    EXPECT_EQ(frameRuns(*sys).size(), 10u);  // outline and fill of each span's run
    expectWithin(compare(channel(img, 0), richReference(t, 1.0 / 16), name), m, name);
  }
}

// A hard shadow on rich text: every span's shadow at the same offset (em of the item's size),
// the fill over it: green the fill alone, red the fill over the shadow.
TEST_F(RichEffectsTest, HardShadowIsTheTextAtItsOffset) {
  for (const Mode& m : kModes) {
    makeRich(m.aa, m.samples);
    TextItem t = richItem(kWhite);
    spans[1].color[1] = 1;  // green in every span: the fill's coverage
    redShadow(t.effects);
    const auto img = draw(t);
    EXPECT_EQ(frameRuns(*sys).size(), 10u);
    const CoverageImage fill = richReference(t, 0), shadow = richReference(t, 0, 0.1, 0.075);
    expectFillOverShadow(img, fill, shadow, m, std::string("rich_shadow_") + m.name);
  }
}

// A soft shadow on rich text with a transparent fill: the Gaussian (sigma = blur / 2) of the
// exact coverage of every span's glyphs at the offset.
TEST_F(RichEffectsTest, SoftShadowIsTheGaussianOfTheExactCoverage) {
  const float clear[4] = {1, 1, 1, 0};
  for (const Mode& m : kSoftModes) {
    makeRich(m.aa, m.samples);
    TextItem t = richItem(clear);
    std::copy(kWhite, kWhite + 4, t.effects.shadowColor);
    t.effects.shadowOffsetEm[0] = 0.1f, t.effects.shadowOffsetEm[1] = 0.1f;
    t.effects.shadowBlurPx = 4;
    const auto ours = channel(draw(t), 0);
    const std::vector<double> ref = gaussianBlur(richReference(t, 0, 0.1, 0.1), 2);
    expectSoftShadow(ours, ref, std::string("rich_soft_") + m.name);
  }
}

// A translucent soft shadow (white at 50% on black, the fill transparent) of text whose glyphs
// overlap (letter spacing -0.25 em), in every mode: where several quads of the run reach a pixel
// or a sample only the first is blended, and the glyphs it sums are join variants (disjoint;
// made for blurred runs on per-sample pipelines too). So the opaque shadow is the Gaussian of the
// union (FreeType's coverage of the overlapping layout; a sum of the glyphs would hold more ink):
// mean error at most 2%, ink within 2%; and the translucent one is half of it at every pixel,
// within 1/255 either way (blended twice it would be up to 3/4 of it), and nowhere more than
// 8/255 below half the reference.
TEST_F(RichEffectsTest, TranslucentSoftShadowOfOverlappingGlyphsBlendsOnce) {
  const float clear[4] = {1, 1, 1, 0};
  for (const Mode& m : kSoftModes) {
    make(m.aa, m.samples);
    TextItem t = item(clear);
    t.paragraph.letterSpacingEm = -0.25f;
    std::copy(kWhite, kWhite + 4, t.effects.shadowColor);
    t.effects.shadowOffsetEm[0] = 0.1f, t.effects.shadowOffsetEm[1] = 0.1f;
    t.effects.shadowBlurPx = 5;
    const auto opaque = channel(draw(t), 0);
    const std::string name = std::string("soft_overlap_") + m.name;
    const std::vector<double> ref = gaussianBlur(richReference(t, 0, 0.1, 0.1), 2.5);
    const SoftError e = softError(opaque, ref, kW, kH, name);
    ASSERT_GT(e.pixels, 1000u) << name;
    EXPECT_LE(e.mean, 0.02) << name;
    EXPECT_NEAR(e.inkRatio, 1.0, 0.02) << name;
    t.effects.shadowColor[3] = 0.5f;
    const auto half = channel(draw(t), 0);
    int over = 0, under = 0;
    double belowRef = 0;  // the most the translucent shadow falls short of half the reference
    for (size_t i = 0; i < half.size(); ++i) {
      over = std::max(over, int(half[i]) - int(std::ceil(opaque[i] / 2.0)));
      under = std::max(under, int(std::floor(opaque[i] / 2.0)) - int(half[i]));
      belowRef = std::max(belowRef, 127.5 * ref[i] - half[i]);
    }
    std::printf("[effects %s] at 50%%: most %d/255 above half the opaque shadow, %d/255 below; at most %.1f/255 "
                "below half the reference\n",
                name.c_str(), over, under, belowRef);
    EXPECT_LE(over, 1) << name << ": a pixel blended twice";
    EXPECT_LE(under, 1) << name;
    EXPECT_LE(belowRef, 8.0) << name;  // the opaque shadow's largest error is 5.9% (15/255)
  }
}

// A rich label with shadow and outline in two views: "two" green and " " in the label's colour
// (a colour change) share one shadow and one outline run, "colours" (1.5 x, faux italic) has its
// own; every shadow run lies farther than every outline run, every outline run farther than every
// fill, and a later view places every run again as the first did.
TEST_F(RichEffectsTest, RichLabelEffectRunsInLaterViews) {
  makeRich(AntiAliasing::Analytic, VK_SAMPLE_COUNT_1_BIT);
  const glm::mat4 world = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 0.5f));
  LabelItem label = effectLabel("two colours", world);
  const TextSpan labelSpans[] = {{.begin = 0, .end = 3, .hasColor = true, .color = {0, 1, 0, 1}},
                                 {.begin = 4, .end = 11, .sizeScale = 1.5f, .fauxItalic = true}};
  label.spans = labelSpans;
  // "two" + " ": shadow, outline, the green fill and the label's; "colours": shadow, outline, fill.
  prepareInTwoViews(label, 7);
  const auto first = frameRuns(*sys, 0);
  ASSERT_EQ(first.size(), 7u);
  const size_t shadows[] = {0, 4}, outlines[] = {1, 5}, fills[] = {2, 3, 6};
  for (size_t a : shadows) {
    EXPECT_EQ(first[a].color.x, 1.0f) << a;  // the shadow's red
    for (size_t b : outlines) EXPECT_LT(first[b].depth, first[a].depth) << a << " " << b;
  }
  for (size_t a : outlines) {
    EXPECT_EQ(first[a].color.y, 0.0f) << a;  // the outline's black
    for (size_t b : fills) EXPECT_LT(first[b].depth, first[a].depth) << a << " " << b;
  }
  EXPECT_EQ(first[2].color.y, 1.0f);  // the first span's green fill
  EXPECT_EQ(first[2].color.x, 0.0f);
  EXPECT_EQ(first[3].color.x, 1.0f);  // the space in the label's white
  EXPECT_TRUE(textDiagnostics(*sys).empty());
}

// A translucent outline on translucent rich text (every colour at 50%, runs of two colours,
// sizes and fonts apart by a space): each run's outline is its rings, so no pixel gets more than
// half of what the opaque outlined text gets there (a grown glyph under its fill: 75% inside).
TEST_F(RichEffectsTest, TranslucentOutlineBlendsOnce) {
  for (const Mode& m : kModes) {
    makeRich(m.aa, m.samples);
    std::vector<uint8_t> img[2];
    for (int translucent = 0; translucent < 2; ++translucent) {
      const float a = translucent ? 0.5f : 1.0f, white[4] = {1, 1, 1, a};
      TextItem t = item(white);
      t.utf8 = "Ham burg efon";
      spans = {{.begin = 4, .end = 8, .sizeScale = 1.25f, .hasColor = true, .color = {1, 1, 0, a}},
               {.begin = 9, .end = 13, .font = serif, .hasColor = true, .color = {1, 0, 1, a}}};
      t.spans = spans;
      t.effects.outlineEm = 1.0f / 16;
      std::fill(t.effects.outlineColor, t.effects.outlineColor + 4, a);
      t.effects.outlineColor[0] = t.effects.outlineColor[1] = t.effects.outlineColor[2] = 1;
      img[translucent] = channel(draw(t), 0);
      ASSERT_EQ(frameRuns(*sys).size(), 7u);  // "Ham ", "burg": outline and fill; " efon": outline, 2 fills
    }
    int over = 0, inked = 0;
    for (size_t i = 0; i < img[0].size(); ++i) {
      over += img[1][i] > img[0][i] / 2 + 2;
      inked += img[0][i] > 0;
    }
    std::printf("[effects rich_translucent_%s] %d of %d inked pixels above half the opaque\n", m.name, over, inked);
    EXPECT_GT(inked, 3000) << m.name;
    EXPECT_EQ(over, 0) << m.name;
  }
}

// A colour change is not an effect boundary: "Hamburgefonstiv" with "burg" and "tiv" in spans of
// the item's own colour (fill runs of their own) draws as the plain text, outline and shadow
// included, opaque and at 50%, with the shadow moved back over the previous glyphs: the spans
// share one shadow and one outline run (joined across the change: blended once where the
// neighbours' effects overlap, rings cut by the fills of either span), drawn before every fill
// (else the earlier fill's analytic quads keep the later shadow out of their pixels). Only the
// fill's own seam may differ: where two glyphs of different runs share an edge pixel they are
// blended one over the other instead of summed (at most c a b).
TEST_F(RichEffectsTest, ColourChangeDrawsEffectsAsThePlainText) {
  for (const Mode& m : kModes) {
    makeRich(m.aa, m.samples);
    for (const float a : {1.0f, 0.5f}) {
      const float white[4] = {1, 1, 1, a};
      TextItem plain = item(white);
      plain.paragraph.letterSpacingEm = -0.06f;  // the outlines of neighbours overlap
      plain.effects.outlineEm = 1.0f / 12;
      const float outline[4] = {1, 0, 0, a}, shadow[4] = {0, 0.5f, 1, a};
      std::copy(outline, outline + 4, plain.effects.outlineColor);
      std::copy(shadow, shadow + 4, plain.effects.shadowColor);
      plain.effects.shadowOffsetEm[0] = -0.14f, plain.effects.shadowOffsetEm[1] = 0.06f;
      const auto want = draw(plain);
      ASSERT_EQ(frameRuns(*sys).size(), 3u);
      TextItem rich = plain;
      spans = {{.begin = 3, .end = 7, .hasColor = true, .color = {1, 1, 1, a}},
               {.begin = 12, .end = 15, .hasColor = true, .color = {1, 1, 1, a}}};
      rich.spans = spans;
      const auto got = draw(rich);
      ASSERT_EQ(frameRuns(*sys).size(), 6u);  // shadow, outline, fills of "Ham", "burg", "efons", "tiv"
      int most = 0, off = 0, inked = 0;
      for (size_t i = 0; i < want.size(); ++i) {
        const int d = std::abs(int(got[i]) - int(want[i]));
        most = std::max(most, d);
        off += d > 2;
        inked += i % 4 != 3 && want[i] > 0;
      }
      const std::string name = std::string("rich_colour_change_") + m.name + (a < 1 ? "_50" : "");
      std::printf("[effects %s] %d of %d inked channels more than 2/255 off the plain text, most %d/255\n",
                  name.c_str(), off, inked, most);
      EXPECT_GT(inked, 3000) << name;
      EXPECT_LE(off, inked / 500) << name;
      EXPECT_LE(most, 16) << name;
      if (off > inked / 500) {
        (void)writePng(outputDir() + "/effects_" + name + "_plain.png", ImageRGBA8{kW, kH, want});
        (void)writePng(outputDir() + "/effects_" + name + "_rich.png", ImageRGBA8{kW, kH, got});
      }
    }
  }
}

// ---- Decorations ------------------------------------------------------------------------------
//
// An underline under text effects: its rectangle (FreeType's post table, the layout's advances)
// grown by the outline width on every side, exact analytically; a string of spaces has no ink, so
// the image is the decoration alone.

// Outline: the rectangle grown by w, in the outline's colour, under the fill.
TEST_F(RichEffectsTest, DecorationOutlineIsTheGrownRectangle) {
  for (const Mode& m : kModes) {
    makeRich(m.aa, m.samples);
    TextItem t = underlinedSpaces(kWhite);
    t.effects.outlineEm = 1.0f / 16;
    const float red[4] = {1, 0, 0, 1};
    std::copy(red, red + 4, t.effects.outlineColor);
    const auto img = draw(t);
    ASSERT_EQ(frameRuns(*sys).size(), 4u);  // the line's outline; the spaces' outline and fill; the line
    EXPECT_EQ(textStats(*sys).draws, 1u);
    const PixelRect fill = underline(t, 0, 10, 0, 2), grown = underline(t, 0, 10, 1.0 / 16, 2);
    const std::string name = std::string("deco_outline_") + m.name;
    expectWithin(compare(channel(img, 1), rectCoverage(std::span(&fill, 1), kW, kH), name + "_fill"), m, name);
    expectWithin(compare(channel(img, 0), rectCoverage(std::span(&grown, 1), kW, kH), name + "_grown"), m, name);
  }
}

// Fill and outline at 50%: the outline is a ring (the grown rectangle minus the line), so no
// pixel gets more than half of what the opaque image gets there, and the line's and the ring's
// inside pixels are 50% (a grown rectangle under the fill would give 75%); where the line's edge
// cuts a pixel the fill is blended over the ring (the seam of two coverages, printed).
TEST_F(RichEffectsTest, TranslucentDecorationOutlineBlendsOnce) {
  for (const Mode& m : kModes) {
    makeRich(m.aa, m.samples);
    std::vector<uint8_t> img[2];
    PixelRect grown{};
    for (int translucent = 0; translucent < 2; ++translucent) {
      const float a = translucent ? 0.5f : 1.0f, white[4] = {1, 1, 1, a};
      TextItem t = underlinedSpaces(white);
      t.effects.outlineEm = 1.0f / 16;
      std::copy(white, white + 4, t.effects.outlineColor);
      img[translucent] = channel(draw(t), 0);
      ASSERT_EQ(frameRuns(*sys).size(), translucent ? 7u : 4u) << m.name;  // the ring: 4 rectangles
      if (!translucent) grown = underline(t, 0, 10, 1.0 / 16, 2);
    }
    const PixelRect line{grown.x0 + kSize / 16, grown.y0 + kSize / 16, grown.x1 - kSize / 16, grown.y1 - kSize / 16};
    const CoverageImage ref = rectCoverage(std::span(&grown, 1), kW, kH);
    int over = 0, inside = 0, off = 0, seam = 0;
    for (size_t i = 0; i < img[0].size(); ++i) {
      over = std::max(over, int(img[1][i]) - int(std::ceil(img[0][i] / 2.0)));
      if (ref.coverage[i] < 1) continue;
      // Pixels the line's edges (or the ring pieces' edges, on their lines) cut: the fill blended
      // over the ring, or two pieces one over another (lighter than the union, never darker).
      const double x = double(i % kW), y = double(i / kW);
      auto cuts = [](double e, double p) { return e > p && e < p + 1; };
      if (cuts(line.x0, x) || cuts(line.x1, x) || cuts(line.y0, y) || cuts(line.y1, y))
        seam = std::max(seam, 128 - int(img[1][i]));
      else inside++, off += std::abs(int(img[1][i]) - 128) > 2;
    }
    std::printf("[effects deco_translucent_%s] most above half the opaque %d/255; %d of %d inside pixels off; "
                "the line's edge pixels at most %d/255 below 50%%\n",
                m.name, over, off, inside, seam);
    writeGray(outputDir() + "/effects_deco_translucent_" + m.name + ".png", img[1], kW, kH);
    EXPECT_LE(over, 1) << m.name;
    EXPECT_GT(inside, 300) << m.name;
    EXPECT_EQ(off, 0) << m.name;
  }
}

// A hard shadow under a white line: green the line, red the line over its shadow (the rectangle
// at the offset), one draw.
TEST_F(RichEffectsTest, DecorationShadowIsTheRectangleAtItsOffset) {
  for (const Mode& m : kModes) {
    makeRich(m.aa, m.samples);
    TextItem t = underlinedSpaces(kWhite);
    redShadow(t.effects);
    const auto img = draw(t);
    ASSERT_EQ(frameRuns(*sys).size(), 4u);  // the line's shadow, the spaces' shadow and fill, the line
    EXPECT_EQ(textStats(*sys).draws, 1u);
    const PixelRect line = underline(t, 0, 10, 0, 2), moved = underline(t, 0, 10, 0, 2, 0.1, 0.075);
    const CoverageImage fill = rectCoverage(std::span(&line, 1), kW, kH);
    const CoverageImage shadow = rectCoverage(std::span(&moved, 1), kW, kH);
    expectFillOverShadow(img, fill, shadow, m, std::string("deco_shadow_") + m.name);
  }
}

// A soft shadow of an outlined line with transparent fill and outline: the CPU Gaussian (sigma =
// blur / 2) of the exact coverage of the grown rectangle at the offset, 1 and 4 samples.
TEST_F(RichEffectsTest, DecorationSoftShadowIsTheGaussianOfTheGrownRectangle) {
  const float clear[4] = {1, 1, 1, 0};
  for (VkSampleCountFlagBits samples : {VK_SAMPLE_COUNT_1_BIT, VK_SAMPLE_COUNT_4_BIT}) {
    makeRich(AntiAliasing::Analytic, samples);
    TextItem t = underlinedSpaces(clear);
    t.effects.outlineEm = 1.0f / 16;
    std::copy(clear, clear + 4, t.effects.outlineColor);
    std::copy(kWhite, kWhite + 4, t.effects.shadowColor);
    t.effects.shadowOffsetEm[0] = 0.1f, t.effects.shadowOffsetEm[1] = 0.1f;
    t.effects.shadowBlurPx = 4;
    const auto ours = channel(draw(t), 0);
    const auto runs = frameRuns(*sys);
    EXPECT_FLOAT_EQ(runs[0].blurSigma, 2.0f);  // the line's shadow
    ASSERT_EQ(runs.size(), 9u);  // the line's shadow and ring (4); the spaces' shadow, outline and fill; the line
    const PixelRect grown = underline(t, 0, 10, 1.0 / 16, 7, 0.1, 0.1);
    const std::vector<double> ref = gaussianBlur(rectCoverage(std::span(&grown, 1), kW, kH), 2);
    const std::string name = "deco_soft_" + std::to_string(samples) + "x";
    expectSoftShadow(ours, ref, name);
  }
}

// Underlined text with an outline in the fill's colour: the union of the grown glyphs (FreeType's
// emboldening) and the grown line; a skip-ink underline's pieces are outlined one by one (each
// outline run the piece's fill run grown by w on every side).
TEST_F(RichEffectsTest, OutlinedUnderlinedTextIsTheGrownUnion) {
  for (const Mode& m : kModes) {
    makeRich(m.aa, m.samples);
    TextItem t = item(kWhite);
    spans = {{.begin = 0, .end = 15, .decorations = kUnderline}};
    t.spans = spans;
    t.effects.outlineEm = 1.0f / 16;
    std::copy(kWhite, kWhite + 4, t.effects.outlineColor);
    const auto img = draw(t);
    ASSERT_EQ(frameRuns(*sys).size(), 4u);
    const Outline line = rectOutline(underline(t, 0, 15, 1.0 / 16, 2));
    const OutlinePlacement extra{&line, {}};
    const std::string name = std::string("deco_union_") + m.name;
    expectWithin(compare(channel(img, 0), richReference(t, 1.0 / 16, 0, 0, std::span(&extra, 1), 2), name), m, name);
    spans[0].skipInk = true;
    draw(t);
    const auto runs = frameRuns(*sys);
    const size_t pieces = (runs.size() - 2) / 2;  // per piece outline and fill; the glyphs' outline and fill
    ASSERT_GE(pieces, 2u) << m.name;              // 'g' cuts the line
    for (size_t k = 0; k < pieces; ++k) {
      const gpu::GpuRun &o = runs[k], &f = runs[pieces + 2 + k];
      const double w = kSize / 16 * 2.0 / kW, h = kSize / 16 * 2.0 / kH;  // NDC
      EXPECT_NEAR(o.transform.m[12], f.transform.m[12] - w, 1e-5) << k;   // x0 - w
      EXPECT_NEAR(o.transform.m[0], f.transform.m[0] + 2 * w, 1e-5) << k;
      EXPECT_NEAR(std::abs(o.transform.m[5]), std::abs(f.transform.m[5]) + 2 * h, 1e-5) << k;
      EXPECT_GT(o.depth, f.depth) << k;  // under the fill
    }
  }
}

// ---- Inline icons -----------------------------------------------------------------------------
//
// An icon of two overlapping squares (viewBox 20 x 10: [0, 10] and [5, 20], 1 em tall, so 2 em
// wide), its shapes transparent (the span's alpha 0): the image is its shadow alone, white at 50%.
// The shadow is the union of the squares at the offset, blended once where they overlap: half the
// exact area of the two rectangles (inclusion-exclusion), the overlap's inside at 50%, not 75%.

class IconEffectsTest : public RichEffectsTest {
 protected:
  TextItem iconItem() {
    const char* svg = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 20 10'><path d='M0 0H10V10H0Z'/>"
                      "<path d='M5 0H20V10H5Z' fill='#ff8000'/></svg>";
    auto drawing = parseSvg(svg, "squares.svg");
    EXPECT_TRUE(drawing) << drawing.error();
    const ArtId icon = addSystemArt(*sys, *drawing, "squares.svg");
    TextItem t = item(kWhite);
    t.utf8 = "\xEF\xBF\xBC";  // U+FFFC
    spans = {{.begin = 0, .end = 3, .hasColor = true, .color = {1, 1, 1, 0}, .icon = icon}};
    t.spans = spans;
    const float shadow[4] = {1, 1, 1, 0.5f};
    std::copy(shadow, shadow + 4, t.effects.shadowColor);
    t.effects.shadowOffsetEm[0] = 0.1f, t.effects.shadowOffsetEm[1] = 0.075f;
    return t;
  }
  // Half the exact coverage of the squares at the shadow's offset (pixels; the origin from run 1,
  // the first shape's run).
  CoverageImage iconShadow(const TextItem& t) {
    const TextLayout& layout = measureRichText(*sys, t, t.utf8, t.spans);
    EXPECT_EQ(layout.glyphs.size(), 1u);
    const auto [ox, oy] = origin(1);
    const double x = ox + kSize * (layout.glyphs[0].x + 0.1), bottom = oy + kSize * 0.075;
    const PixelRect squares[2] = {{x, bottom - kSize, x + kSize, bottom},
                                  {x + kSize / 2, bottom - kSize, x + 2 * kSize, bottom}};
    CoverageImage c = rectCoverage(squares, kW, kH);
    for (float& v : c.coverage) v *= 0.5f;
    return c;
  }
};

TEST_F(IconEffectsTest, ShadowIsTheSilhouetteBlendedOnce) {
  for (const Mode& m : kModes) {
    makeRich(m.aa, m.samples);
    const TextItem t = iconItem();
    const auto img = channel(draw(t), 0);
    ASSERT_EQ(frameRuns(*sys).size(), 3u);  // the shadow, the two squares
    EXPECT_EQ(textStats(*sys).draws, 1u);
    const CoverageImage ref = iconShadow(t);
    const std::string name = std::string("icon_shadow_") + m.name;
    int inside = 0, off = 0;
    for (size_t i = 0; i < img.size(); ++i)
      if (ref.coverage[i] >= 0.5f) inside++, off += std::abs(int(img[i]) - 128) > 2;
    EXPECT_GT(inside, 2000) << name;
    EXPECT_EQ(off, 0) << name << ": pixels blended twice";
    const EdgeError e = compare(img, ref, name);
    EXPECT_LE(e.maeEdge, m.maxMae) << name;
    EXPECT_NEAR(e.inkRatio, 1.0, 0.01) << name;
  }
}

// Blurred: the CPU Gaussian (sigma = blur / 2) of the union's exact coverage at 50%, 1 and 4
// samples (join variants make the squares disjoint, so the blurred sum is the union's).
TEST_F(IconEffectsTest, SoftShadowIsTheGaussianOfTheSilhouette) {
  for (VkSampleCountFlagBits samples : {VK_SAMPLE_COUNT_1_BIT, VK_SAMPLE_COUNT_4_BIT}) {
    makeRich(AntiAliasing::Analytic, samples);
    TextItem t = iconItem();
    t.effects.shadowBlurPx = 4;
    const auto ours = channel(draw(t), 0);
    EXPECT_FLOAT_EQ(frameRuns(*sys)[0].blurSigma, 2.0f);
    expectSoftShadow(ours, gaussianBlur(iconShadow(t), 2), "icon_soft_" + std::to_string(samples) + "x");
  }
}

}  // namespace
}  // namespace meshtext::test
