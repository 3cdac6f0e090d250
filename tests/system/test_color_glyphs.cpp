// COLRv0 colour glyphs drawn by the text system (docs/DESIGN.md §2 "Colour glyphs"), on the
// colour font the test writes (meshtext/colr_font.h: DejaVu Sans with COLR and CPAL added):
//  - a HUD text of colour and plain glyphs in a translucent text colour against the CPU
//    reference: FreeType's exact-area coverage (areaCoverage) of each layer's outline,
//    composited in order in sRGB-encoded values (source over, as browsers and FreeType-based
//    toolkits blend), with the edge error of the text-quality tests per colour channel; in both
//    anti-aliasing paths (analytic at 1 sample, Loop-Blinn triangles at 4x MSAA), and through
//    the indirect renderer;
//  - the layer runs (one per layer index and colour), one draw, and the stats;
//  - a Label3D under perspective against the exact winding test of each layer's outline
//    through the inverse of the label's run transform, composited the same way;
//  - bad COLR data: reported through addSystemFont's warnings, the glyphs drawn from their
//    outlines, nothing lost;
//  - text effects: the shadow is the union of the layers (blended once), the outline their
//    union grown by FreeType's emboldening, under the layers;
//  - what the layers keep per layout (color_glyphs.cpp): one system's frames, warm and after
//    changes of colour, effects, palette and spans, under a glyph budget and after the glyph-table
//    budget evicted the layer glyphs, against a new system's frame for the same items.
// Images go to build/test-output/color_*.png.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include <unistd.h>  // getpid

#include "meshtext/colr_font.h"
#include "meshtext/reference.h"
#include "meshtext/text.h"
#include "support/angled_view.h"
#include "support/fonts.h"
#include "support/freetype_embolden.h"
#include "support/text_scene.h"
#include "support/vk_test.h"

namespace meshtext::test {
namespace {

const char* kString = "A\u2605B \u2665x";  // colour glyphs A, star, B, heart; plain x
constexpr float kSize = 48;

struct Mode {
  const char* name;
  AntiAliasing aa;
  VkSampleCountFlagBits samples;
  double maxMae, maxP99;  // the limits of plain text (test_effects.cpp, docs/DESIGN.md §1)
  // |ink ratio - 1|: 4x MSAA blends each sample and resolves, where the area reference blends
  // each layer's coverage: the two differ where stacked layers share an edge pixel.
  double maxInk;
  Renderer renderer = Renderer::Auto;  // the indirect one: the same runs through the vertex pipeline
};
const Mode kModes[] = {
    {"analytic", AntiAliasing::Analytic, VK_SAMPLE_COUNT_1_BIT, 0.01, 0.05, 0.01},
    {"msaa4", AntiAliasing::SampleShading, VK_SAMPLE_COUNT_4_BIT, 0.09, 0.25, 0.02},
    {"indirect-msaa4", AntiAliasing::SampleShading, VK_SAMPLE_COUNT_4_BIT, 0.09, 0.25, 0.02, Renderer::Indirect}};

// One pass of the reference: outlines of one colour, composited over what is below.
struct Pass {
  std::array<float, 4> color;               // sRGB, straight alpha
  std::vector<uint32_t> glyphs, positions;  // glyph ids, and the layout glyph each is drawn at
};

class ColorGlyphsTest : public VulkanTest {
 protected:
  void SetUp() override {
    VulkanTest::SetUp();
    Expected<TestColorFont> f = makeTestColorFont(fonts::kDejaVuSans);
    ASSERT_TRUE(f) << f.error();
    colr = *f;
    // One file per test process: ctest runs this suite's tests in parallel, and a test that
    // read the file while another rewrote it found it empty.
    path = outputDir() + "/color_test_font_" + std::to_string(getpid()) + ".ttf";
    ASSERT_TRUE(writeFileBytes(path, colr.bytes));
    Expected<Font> loaded = loadFont(path);
    ASSERT_TRUE(loaded) << loaded.error();
    ft = *loaded;
  }
  void TearDown() override {
    if (sys) destroyTextSystem(*ctx, *sys);
    sys.reset();
    if (!path.empty()) std::remove(path.c_str());
    VulkanTest::TearDown();
  }
  void make(const Mode& m) {
    if (sys) destroyTextSystem(*ctx, *sys);
    desc = TextPipelineDesc{};
    desc.antiAliasing = m.aa;
    desc.samples = m.samples;
    desc.renderer = m.renderer;
    sys = createTestTextSystem(*ctx, plain, desc);
    ASSERT_TRUE(sys);
    std::vector<std::string> warnings;
    Expected<FontId> id = addSystemFont(*sys, path, {}, {}, &warnings);
    ASSERT_TRUE(id) << id.error();
    EXPECT_TRUE(warnings.empty());
    font = *id;
  }
  std::vector<uint8_t> draw(const TextFrameItems& items, const TextView& view) { return drawOn(*sys, items, view); }
  std::vector<uint8_t> drawOn(TextSystem& on, const TextFrameItems& items, const TextView& view) {
    prepareText(*ctx, on, items, view);
    RenderTargetDesc rd{view.width, view.height, desc.samples, VK_FORMAT_R8G8B8A8_UNORM};
    auto target = createRenderTarget(*ctx, rd);
    EXPECT_TRUE(target) << target.error();
    if (!target) return {};
    auto guard = atScopeExit([&] { destroyRenderTarget(*ctx, *target); });
    return drawTextSystem(*ctx, on, view, *target);
  }
  // kString at kSize px in the colour font, at (12, 12), in `color`.
  TextItem hudItem(const float color[4]) const {
    TextItem t;
    t.key = 1, t.font = font, t.sizePx = kSize, t.utf8 = kString;
    t.positionPx[0] = 12, t.positionPx[1] = 12;
    std::copy(color, color + 4, t.color);
    return t;
  }
  const ColrGlyphSpec* spec(uint32_t glyph) const {
    for (const ColrGlyphSpec& g : colr.spec.glyphs)
      if (g.baseGlyph == glyph) return &g;
    return nullptr;
  }
  // The reference's passes from the spec (not from what the font reader gave): the plain glyphs
  // in the text colour, then layer 0 of every colour glyph, layer 1, ...
  std::vector<Pass> passes(const TextLayout& layout, const float color[4]) const {
    std::vector<Pass> out(1);
    out[0].color = {color[0], color[1], color[2], color[3]};
    for (uint32_t i = 0; i < layout.glyphs.size(); ++i) {
      const ColrGlyphSpec* s = spec(layout.glyphs[i].glyphId);
      if (!s) {
        out[0].glyphs.push_back(layout.glyphs[i].glyphId), out[0].positions.push_back(i);
        continue;
      }
      for (size_t k = 0; k < s->layers.size(); ++k) {
        const ColrLayerSpec& l = s->layers[k];
        std::array<float, 4> c = out[0].color;
        if (l.paletteIndex != 0xFFFF)
          for (int ch = 0; ch < 4; ++ch) c[ch] = colr.spec.palettes[0][l.paletteIndex][ch] / 255.0f;
        out.push_back({c, {l.glyph}, {i}});
      }
    }
    return out;
  }
  TextSystemPtr sys;
  FontId plain, font;
  TextPipelineDesc desc;
  TestColorFont colr;
  std::string path;
  Font ft;
};

// Source over in sRGB-encoded values: dst = dst (1 - a c) + colour a c, per channel (0..255).
void compositeOver(std::vector<float>& rgb, const CoverageImage& cov, const std::array<float, 4>& color) {
  for (size_t p = 0; p < cov.coverage.size(); ++p) {
    const float a = color[3] * cov.coverage[p];
    for (int ch = 0; ch < 3; ++ch) rgb[3 * p + ch] = rgb[3 * p + ch] * (1 - a) + 255.0f * color[ch] * a;
  }
}

std::vector<uint8_t> channelOf(const std::vector<uint8_t>& rgba, int ch) {
  std::vector<uint8_t> out(rgba.size() / 4);
  for (size_t i = 0; i < out.size(); ++i) out[i] = rgba[4 * i + ch];
  return out;
}

void writeRgb(const std::string& file, const std::vector<uint8_t>& rgba, uint32_t w, uint32_t h) {
  ImageRGBA8 img;
  img.width = w, img.height = h;
  img.pixels = rgba;
  EXPECT_TRUE(writePng(outputDir() + "/" + file, img));
}

// The HUD text against FreeType's coverage of each layer composited in order.
TEST_F(ColorGlyphsTest, HudTextMatchesLayersComposited) {
  constexpr uint32_t w = 300, h = 80;
  const float color[4] = {1, 1, 1, 0.6f};  // translucent: the 0xFFFF layers blend over the others
  for (const Mode& m : kModes) {
    make(m);
    const TextItem t = hudItem(color);
    TextView view;
    view.width = w, view.height = h;
    const std::vector<uint8_t> ours = draw(TextFrameItems{.texts = std::span(&t, 1)}, view);
    const TextStats& st = textStats(*sys);
    EXPECT_EQ(st.draws, 1u);
    EXPECT_EQ(st.colorGlyphs, 4u);
    // Layer 0: blue (star), red (A, heart), green (B); layer 1: gold, text colour (A, heart),
    // blue (B); layer 2: the star's text-colour outline. Plus the text's own run.
    EXPECT_EQ(st.colorLayerRuns, 7u);
    ASSERT_EQ(frameRuns(*sys).size(), 8u);
    for (size_t r = 1; r < frameRuns(*sys).size(); ++r)
      EXPECT_LE(frameRuns(*sys)[r].depth, frameRuns(*sys)[r - 1].depth) << "layer runs nearer in order";
    // The reference: every pass's outlines at the frame's pens.
    const TextLayout& layout = measureText(*sys, font, kString, kSize);
    const gpu::GpuRun& fill = frameRuns(*sys)[0];
    const double ox = (fill.transform.m[12] + 1) * w / 2, oy = (fill.transform.m[13] + 1) * h / 2;
    std::vector<float> rgb(3 * w * h, 0.0f);  // opaque black, as drawTextSystem clears
    for (const Pass& p : passes(layout, color)) {
      std::vector<Outline> outlines;
      outlines.reserve(p.glyphs.size());
      std::vector<OutlinePlacement> placed;
      for (size_t k = 0; k < p.glyphs.size(); ++k) {
        Expected<GlyphOutline> o = loadGlyphOutline(ft, p.glyphs[k]);
        ASSERT_TRUE(o) << o.error();
        outlines.push_back(o->outline);
        const GlyphPlacement& g = layout.glyphs[p.positions[k]];
        placed.push_back({&outlines.back(), glyphPlacement(kSize / ft.unitsPerEm, ox + kSize * g.x, oy - kSize * g.y)});
      }
      Expected<CoverageImage> cov = areaCoverage(placed, w, h);
      ASSERT_TRUE(cov) << cov.error();
      compositeOver(rgb, *cov, p.color);
    }
    std::vector<uint8_t> ref(4 * w * h, 255);
    for (size_t i = 0; i < size_t(w) * h; ++i)
      for (int ch = 0; ch < 3; ++ch) ref[4 * i + ch] = uint8_t(std::lround(std::clamp(rgb[3 * i + ch], 0.0f, 255.0f)));
    writeRgb(std::string("color_hud_") + m.name + "_ours.png", ours, w, h);
    writeRgb(std::string("color_hud_") + m.name + "_reference.png", ref, w, h);
    for (int ch = 0; ch < 3; ++ch) {
      const std::vector<uint8_t> a = channelOf(ours, ch), b = channelOf(ref, ch);
      Expected<EdgeError> e = edgeError({a, w, h, 1}, {b, w, h, 1}, TextColors{{255, 0, 0, 0}, {0, 0, 0, 0}});
      ASSERT_TRUE(e) << e.error();
      std::printf("[color hud %s] channel %d vs FreeType's layers composited: %s\n", m.name, ch,
                  formatEdgeError(*e).c_str());
      EXPECT_LE(e->maeEdge, m.maxMae) << m.name << " channel " << ch;
      EXPECT_LE(e->p99, m.maxP99) << m.name << " channel " << ch;
      EXPECT_NEAR(e->inkRatio, 1.0, m.maxInk) << m.name << " channel " << ch;
    }
  }
}

// The union of every layer of the colour glyphs and of the plain glyphs of `layout` (FreeType's
// area coverage), each grown by `growthEm` (FT_Outline_EmboldenXY, centred) and moved by
// (dxEm, dyEm) (y down), the origin at pixel (ox, oy).
CoverageImage unionCoverage(FreetypeFont& face, const std::vector<Pass>& passes, const TextLayout& layout, double ox,
                            double oy, double growthEm, double dxEm, double dyEm, uint32_t w, uint32_t h) {
  const double upem = face.unitsPerEm(), strength = 2 * growthEm * upem;
  std::vector<Outline> outlines;
  std::vector<std::pair<size_t, uint32_t>> at;  // (outline, layout glyph)
  for (const Pass& p : passes)
    for (size_t k = 0; k < p.glyphs.size(); ++k) {
      Pair pair;
      if (!freetypePair(face, p.glyphs[k], strength, pair)) continue;
      Outline o = growthEm > 0 ? pair.after : pair.before;
      for (Contour& c : o.contours)
        for (Segment& seg : c.segments)
          for (Vec2& q : seg.p) q.x -= growthEm > 0 ? strength / 2 : 0, q.y -= growthEm > 0 ? strength / 2 : 0;
      outlines.push_back(std::move(o));
      at.push_back({outlines.size() - 1, p.positions[k]});
    }
  std::vector<OutlinePlacement> placed;
  for (auto [o, i] : at) {
    const GlyphPlacement& g = layout.glyphs[i];
    placed.push_back({&outlines[o],
                      glyphPlacement(kSize / upem, ox + kSize * (g.x + dxEm), oy - kSize * (g.y - dyEm))});
  }
  Expected<CoverageImage> cov = areaCoverage(placed, w, h);
  EXPECT_TRUE(cov) << cov.error();
  return cov ? *cov : CoverageImage{};
}

// A HUD text of colour and plain glyphs with a hard shadow in translucent white and an opaque
// grey outline: against the shadow colour blended once over the union of every glyph's layers at
// the offset, the outline colour over their union grown by FreeType's emboldening, then each
// layer composited in order (the text opaque white). Inside the shadow and away from everything
// else a pixel is the shadow blended once (128), not once per layer.
TEST_F(ColorGlyphsTest, ShadowAndOutlineAreTheLayersUnion) {
  constexpr uint32_t w = 300, h = 90;
  const float white[4] = {1, 1, 1, 1};
  FreetypeFont face(path.c_str());
  for (const Mode& m : kModes) {
    make(m);
    TextItem t = hudItem(white);
    t.effects.outlineEm = 1.0f / 32;
    const float grey[4] = {0.5f, 0.5f, 0.5f, 1}, shadow[4] = {1, 1, 1, 0.5f};
    std::copy(grey, grey + 4, t.effects.outlineColor);
    std::copy(shadow, shadow + 4, t.effects.shadowColor);
    t.effects.shadowOffsetEm[0] = 0.25f, t.effects.shadowOffsetEm[1] = 0.2f;
    TextView view;
    view.width = w, view.height = h;
    const std::vector<uint8_t> ours = draw(TextFrameItems{.texts = std::span(&t, 1)}, view);
    EXPECT_EQ(textStats(*sys).draws, 1u);
    // The text's shadow, outline and fill, the layers' shadow and outline, 7 layer runs.
    ASSERT_EQ(frameRuns(*sys).size(), 12u);
    const TextLayout& layout = measureText(*sys, font, kString, kSize);
    const gpu::GpuRun& fill = frameRuns(*sys)[2];
    const double ox = (fill.transform.m[12] + 1) * w / 2, oy = (fill.transform.m[13] + 1) * h / 2;
    const std::vector<Pass> layers = passes(layout, white);
    std::vector<float> rgb(3 * w * h, 0.0f);
    const CoverageImage shadowCov = unionCoverage(face, layers, layout, ox, oy, 1.0 / 32, 0.25, 0.2, w, h);
    const CoverageImage grown = unionCoverage(face, layers, layout, ox, oy, 1.0 / 32, 0, 0, w, h);
    compositeOver(rgb, shadowCov, {1, 1, 1, 0.5f});
    compositeOver(rgb, grown, {0.5f, 0.5f, 0.5f, 1});
    for (const Pass& p : layers) compositeOver(rgb, unionCoverage(face, {p}, layout, ox, oy, 0, 0, 0, w, h), p.color);
    std::vector<uint8_t> ref(4 * w * h, 255);
    for (size_t i = 0; i < size_t(w) * h; ++i)
      for (int ch = 0; ch < 3; ++ch) ref[4 * i + ch] = uint8_t(std::lround(std::clamp(rgb[3 * i + ch], 0.0f, 255.0f)));
    writeRgb(std::string("color_effects_") + m.name + "_ours.png", ours, w, h);
    writeRgb(std::string("color_effects_") + m.name + "_reference.png", ref, w, h);
    int once = 0, off = 0;
    for (size_t i = 0; i < size_t(w) * h; ++i)
      if (shadowCov.coverage[i] >= 1 && grown.coverage[i] <= 0) once++, off += std::abs(int(ours[4 * i]) - 128) > 2;
    EXPECT_GT(once, 500) << m.name;
    EXPECT_EQ(off, 0) << m.name << ": shadow pixels blended twice";
    for (int ch = 0; ch < 3; ++ch) {
      const std::vector<uint8_t> a = channelOf(ours, ch), b = channelOf(ref, ch);
      Expected<EdgeError> e = edgeError({a, w, h, 1}, {b, w, h, 1}, TextColors{{255, 0, 0, 0}, {0, 0, 0, 0}});
      ASSERT_TRUE(e) << e.error();
      std::printf("[color effects %s] channel %d vs FreeType: %s\n", m.name, ch, formatEdgeError(*e).c_str());
      EXPECT_LE(e->maeEdge, m.maxMae) << m.name << " channel " << ch;
      EXPECT_NEAR(e->inkRatio, 1.0, m.maxInk) << m.name << " channel " << ch;
    }
  }
}

// The run transform of a label maps run space (em) to clip space; the pixel (x, y) back to run
// space under perspective: solve the two linear equations of ndc = clip.xy / clip.w.
bool runSpaceAt(const gpu::GpuRun& run, uint32_t w, uint32_t h, double px, double py, double& x, double& y) {
  const float* m = run.transform.m;  // column-major
  const double nx = 2 * px / w - 1, ny = 2 * py / h - 1;
  const double a = m[0] - nx * m[3], b = m[4] - nx * m[7], c = nx * m[15] - m[12];
  const double d = m[1] - ny * m[3], e = m[5] - ny * m[7], f = ny * m[15] - m[13];
  const double det = a * e - b * d;
  if (std::abs(det) < 1e-12) return false;
  x = (c * e - b * f) / det, y = (a * f - c * d) / det;
  return true;
}

// A colour label in its entity's plane seen at an angle: each layer's outline tested exactly
// (windingNumber) at the pixel's samples through the inverse of the label's run transform.
TEST_F(ColorGlyphsTest, LabelUnderPerspectiveMatchesExactLayers) {
  constexpr uint32_t w = 320, h = 200;
  for (const Mode& m : kModes) {
    make(m);
    const glm::mat4 world(1.0f);
    LabelItem label;
    label.key = 1, label.font = font, label.billboard = false, label.constantScreenSize = false;
    label.size = 0.6f, label.anchor = TextAnchor::Center, label.utf8 = kString, label.world = &world;
    const float color[4] = {1, 1, 1, 1};
    std::copy(color, color + 4, label.color);
    const TextView view = angledView(w, h);
    const std::vector<uint8_t> ours = draw(TextFrameItems{.labels = std::span(&label, 1)}, view);
    EXPECT_EQ(textStats(*sys).draws, 1u);
    ASSERT_EQ(frameRuns(*sys).size(), 8u);
    const gpu::GpuRun run = frameRuns(*sys)[0];
    // Pens of the layout glyphs: the fill run's characters, one per layout glyph.
    const TextLayout& layout = measureText(*sys, font, kString, kSize);
    const auto chars = frameCharacters(*sys);
    std::vector<Pass> ps = passes(layout, color);
    std::vector<std::vector<GlyphOutline>> outlines(ps.size());
    for (size_t p = 0; p < ps.size(); ++p)
      for (uint32_t g : ps[p].glyphs) outlines[p].push_back(*loadGlyphOutline(ft, g));
    // 16 samples on a 4x4 grid for the analytic image (its area), the standard 4 for 4x MSAA.
    std::vector<std::array<double, 2>> samples;
    if (m.samples == VK_SAMPLE_COUNT_4_BIT) samples = {{0.375, 0.125}, {0.875, 0.375}, {0.125, 0.625}, {0.625, 0.875}};
    else
      for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) samples.push_back({(i + 0.5) / 4, (j + 0.5) / 4});
    const double upem = ft.unitsPerEm;
    std::vector<uint8_t> ref(4 * w * h, 255);
    double errSum = 0;
    uint32_t edges = 0;
    for (uint32_t py = 0; py < h; ++py)
      for (uint32_t px = 0; px < w; ++px) {
        // Per pass, which samples its outlines hold; then composited as the image is: MSAA
        // blends every sample on its own and the resolve averages them; the analytic image
        // blends each pass's area coverage.
        std::vector<std::vector<uint8_t>> in(ps.size(), std::vector<uint8_t>(samples.size(), 0));
        bool partial = false;
        for (size_t p = 0; p < ps.size(); ++p) {
          uint32_t inside = 0;
          for (size_t si = 0; si < samples.size(); ++si) {
            double x, y;
            if (!runSpaceAt(run, w, h, px + samples[si][0], py + samples[si][1], x, y)) continue;
            for (size_t k = 0; k < ps[p].glyphs.size() && !in[p][si]; ++k) {
              const gpu::vec2 pen = chars[ps[p].positions[k]].pen;
              const GlyphMetrics& gm = outlines[p][k].metrics;
              const Vec2 local{(x - pen.x) * upem, (y - pen.y) * upem};
              if (local.x < gm.xMin || local.x > gm.xMax || local.y < gm.yMin || local.y > gm.yMax) continue;
              in[p][si] = windingNumber(outlines[p][k].outline, local) != 0;
            }
            inside += in[p][si];
          }
          partial |= inside > 0 && inside < samples.size();
        }
        float rgb[3] = {0, 0, 0};
        const bool perSample = m.aa != AntiAliasing::Analytic;
        for (size_t si = 0; si < (perSample ? samples.size() : 1); ++si) {
          float v[3] = {0, 0, 0};
          for (size_t p = 0; p < ps.size(); ++p) {
            float c = perSample ? in[p][si] : 0;
            if (!perSample)
              for (uint8_t b : in[p]) c += float(b) / float(samples.size());
            const float a = ps[p].color[3] * c;
            for (int ch = 0; ch < 3; ++ch) v[ch] = v[ch] * (1 - a) + 255.0f * ps[p].color[ch] * a;
          }
          for (int ch = 0; ch < 3; ++ch) rgb[ch] += v[ch] / float(perSample ? samples.size() : 1);
        }
        const size_t i = 4 * (size_t(py) * w + px);
        for (int ch = 0; ch < 3; ++ch) ref[i + ch] = uint8_t(std::lround(rgb[ch]));
        if (!partial) continue;
        edges++;
        for (int ch = 0; ch < 3; ++ch) errSum += std::abs(int(ours[i + ch]) - int(ref[i + ch])) / 255.0 / 3;
      }
    writeRgb(std::string("color_label_") + m.name + "_ours.png", ours, w, h);
    writeRgb(std::string("color_label_") + m.name + "_exact.png", ref, w, h);
    const double err = edges ? errSum / edges : 1;
    std::printf("[color label %s] colour label under perspective vs exact winding of its layers: mean edge "
                "error %.2f%% over %u px\n",
                m.name, 100 * err, edges);
    EXPECT_GT(edges, 500u);
    EXPECT_LE(err, m.aa == AntiAliasing::Analytic ? 0.05 : 0.02) << m.name;
  }
}

// A colour label with slant and an outline in two views: every layer run placed again in the
// later view (views.cpp) equals the first view's for the same camera.
TEST_F(ColorGlyphsTest, LabelLayerRunsInLaterViews) {
  make(kModes[0]);
  const glm::mat4 world(1.0f);
  LabelItem label;
  label.key = 1, label.font = font, label.billboard = false, label.constantScreenSize = false;
  label.size = 0.5f, label.utf8 = kString, label.world = &world;
  label.color[3] = 0.5f;
  label.effects.outlineEm = 1.0f / 20;
  label.effects.slant = 0.2f;
  const TextView views[2] = {angledView(320, 200), angledView(320, 200)};
  prepareText(*ctx, *sys, TextFrameItems{.labels = std::span(&label, 1)}, std::span<const TextView>(views));
  const auto first = frameRuns(*sys, 0), second = frameRuns(*sys, 1);
  ASSERT_EQ(first.size(), 10u);  // outline, fill, the layers' outline, 7 layer runs
  ASSERT_EQ(second.size(), first.size());
  for (size_t r = 0; r < first.size(); ++r) {
    for (int k = 0; k < 16; ++k) EXPECT_FLOAT_EQ(second[r].transform.m[k], first[r].transform.m[k]) << r << " " << k;
    EXPECT_EQ(second[r].depth, first[r].depth) << r;
    EXPECT_EQ(second[r].color.x, first[r].color.x) << r;
    EXPECT_EQ(second[r].color.w, first[r].color.w) << r;
    if (r > 3) {
      EXPECT_LE(first[r].depth, first[r - 1].depth) << r;
    }
  }
  EXPECT_GT(first[2].depth, first[0].depth);      // the layers' outline under the label's outline run
  EXPECT_EQ(first[2].color.x, first[0].color.x);  // in the outline's colour
  EXPECT_LT(first[3].depth, first[1].depth);      // the first layer nearer than the fill
  for (int k = 0; k < 16; ++k) EXPECT_EQ(first[3].transform.m[k], first[1].transform.m[k]) << "the fill's slant";
}

// Rich text: a colour glyph in a coloured span takes the span's colour for its 0xFFFF layers and
// its scale for every layer; markup parses to such spans.
TEST_F(ColorGlyphsTest, RichTextLayersTakeTheSpanColourAndSize) {
  make(kModes[0]);
  TextItem t;
  t.key = 1, t.font = font, t.sizePx = 32, t.utf8 = "xA";
  t.positionPx[0] = 12, t.positionPx[1] = 12;
  TextSpan span;
  span.begin = 1, span.end = 2, span.hasColor = true, span.sizeScale = 1.5f;
  span.color[0] = 0, span.color[1] = 1, span.color[2] = 0, span.color[3] = 1;
  t.spans = std::span(&span, 1);
  TextView view;
  view.width = 160, view.height = 80;
  const std::vector<uint8_t> img = draw(TextFrameItems{.texts = std::span(&t, 1)}, view);
  ASSERT_FALSE(img.empty());
  const auto runs = frameRuns(*sys);
  ASSERT_EQ(runs.size(), 4u);  // "x", "A" (its empty glyph), layer 0 red, layer 1 the span's green
  EXPECT_EQ(textStats(*sys).colorGlyphs, 1u);
  EXPECT_EQ(textStats(*sys).draws, 1u);
  EXPECT_NEAR(runs[2].color.x, 220 / 255.0f, 1e-6);  // palette red, premultiplied by 1
  EXPECT_EQ(runs[3].color.x, 0.0f);
  EXPECT_EQ(runs[3].color.y, 1.0f);
  EXPECT_FLOAT_EQ(runs[2].transform.m[0], runs[1].transform.m[0]);  // the span's scale
  EXPECT_FLOAT_EQ(runs[1].transform.m[0], 1.5f * runs[0].transform.m[0]);
  EXPECT_LT(runs[3].depth, runs[2].depth);
  EXPECT_LT(runs[2].depth, runs[1].depth);
}

// Rich text with a shadow: the colour glyph's shadow run takes its span's run (scale, offset), lies
// farther than every glyph shadow of the item and its characters come first (drawn under them).
TEST_F(ColorGlyphsTest, RichTextLayersCastTheShadowFirst) {
  make(kModes[0]);
  TextItem t;
  t.key = 1, t.font = font, t.sizePx = 32, t.utf8 = "xA";
  t.positionPx[0] = 12, t.positionPx[1] = 12;
  TextSpan span{.begin = 1, .end = 2, .sizeScale = 1.5f, .hasColor = true, .color = {0, 1, 0, 1}};
  t.spans = std::span(&span, 1);
  t.effects.shadowColor[3] = 1;
  TextView view;
  view.width = 160, view.height = 80;
  ASSERT_FALSE(draw(TextFrameItems{.texts = std::span(&t, 1)}, view).empty());
  const auto runs = frameRuns(*sys);
  ASSERT_EQ(runs.size(), 7u);  // "x" and "A": shadow and fill each; the layers' shadow; 2 layers
  EXPECT_EQ(textStats(*sys).draws, 1u);
  EXPECT_GT(runs[4].depth, runs[0].depth);
  EXPECT_GT(runs[4].depth, runs[2].depth);
  EXPECT_EQ(runs[4].color.x, runs[2].color.x);  // the shadow's colour
  for (int k = 0; k < 16; ++k) EXPECT_FLOAT_EQ(runs[4].transform.m[k], runs[2].transform.m[k]) << k;
  const auto chars = frameCharacters(*sys);
  ASSERT_GE(chars.size(), 2u);
  EXPECT_EQ(chars[0].run, 4u);  // layer 0 and layer 1 of 'A', in the layers' shadow, first
  EXPECT_EQ(chars[1].run, 4u);
}

// What a text system drew in a frame: the image, the runs, the characters and the glyph entry
// each names (entry indices differ between systems that built their glyphs in another order).
struct Frame {
  std::vector<uint8_t> image;
  std::vector<gpu::GpuRun> runs;
  std::vector<gpu::GpuCharacter> characters;
  std::vector<gpu::GpuGlyphEntry> entries;
};

// The same frame from two systems: image and runs byte for byte, characters by pen and run and
// by what their glyph entries hold (but where their data lies in the tables).
void expectSameFrame(const Frame& a, const Frame& b, const std::string& what) {
  EXPECT_EQ(a.image, b.image) << what;
  ASSERT_EQ(a.runs.size(), b.runs.size()) << what;
  for (size_t r = 0; r < a.runs.size(); ++r)
    EXPECT_EQ(std::memcmp(&a.runs[r], &b.runs[r], sizeof(gpu::GpuRun)), 0) << what << ": run " << r;
  ASSERT_EQ(a.characters.size(), b.characters.size()) << what;
  uint32_t differ = 0;
  for (size_t i = 0; i < a.characters.size(); ++i) {
    const gpu::GpuCharacter &ca = a.characters[i], &cb = b.characters[i];
    const gpu::GpuGlyphEntry &ea = a.entries[i], &eb = b.entries[i];
    const bool same = ca.pen.x == cb.pen.x && ca.pen.y == cb.pen.y && ca.run == cb.run &&
                      ea.glyphletCount == eb.glyphletCount && ea.invUnitsPerEm == eb.invUnitsPerEm &&
                      ea.bandCount == eb.bandCount && ea.bounds.x == eb.bounds.x && ea.bounds.y == eb.bounds.y &&
                      ea.bounds.z == eb.bounds.z && ea.bounds.w == eb.bounds.w;
    if (!same && differ++ < 4) ADD_FAILURE() << what << ": character " << i << " differs";
  }
  EXPECT_EQ(differ, 0u) << what;
}

class ColorLayersCacheTest : public ColorGlyphsTest {
 protected:
  // Adds the colour font in palette 1 to `to` (after `font`: the same id in every system).
  FontId addPaletteOne(TextSystem& to) {
    FontOptions options;
    options.palette = 1;
    Expected<FontId> id = addSystemFont(to, path, options);
    EXPECT_TRUE(id) << id.error();
    return id ? *id : FontId{};
  }
  Frame capture(TextSystem& on, const TextFrameItems& items, const TextView& view) {
    Frame f;
    f.image = drawOn(on, items, view);
    const auto runs = frameRuns(on);
    const auto chars = frameCharacters(on);
    f.runs.assign(runs.begin(), runs.end());
    f.characters.assign(chars.begin(), chars.end());
    for (const gpu::GpuCharacter& c : chars) f.entries.push_back(glyphTables(on).entries[c.glyph]);
    return f;
  }
  // The frame a new system of mode `m` (nothing cached, every glyph built at once) draws.
  Frame coldFrame(const Mode& m, const TextFrameItems& items, const TextView& view) {
    FontId coldPlain;
    TextSystemPtr cold = createTestTextSystem(*ctx, coldPlain, desc);
    if (!cold) return {};
    auto guard = atScopeExit([&] { destroyTextSystem(*ctx, *cold); });
    Expected<FontId> colour = addSystemFont(*cold, path);
    EXPECT_TRUE(colour && colour->index == font.index) << m.name;
    EXPECT_EQ(addPaletteOne(*cold).index, palette1.index) << m.name;
    return capture(*cold, items, view);
  }
  FontId palette1;
};

// One system drawing colour text frame after frame, as its state changes and comes back (text
// colour, effects, palette, spans, a label beside it): each frame is the one a new system draws
// for the same items, so what the layers kept per layout is what they are made anew.
TEST_F(ColorLayersCacheTest, WarmFramesMatchAColdSystem) {
  const glm::mat4 world(1.0f);
  const TextView view = angledView(320, 200);
  for (const Mode& m : {kModes[0], kModes[1]}) {
    make(m);
    palette1 = addPaletteOne(*sys);
    const float white[4] = {1, 1, 1, 0.6f}, teal[4] = {0.1f, 0.8f, 0.7f, 1};
    TextItem t = hudItem(white);
    LabelItem label;
    label.key = 2, label.font = font, label.billboard = false, label.constantScreenSize = false;
    label.size = 0.4f, label.utf8 = kString, label.world = &world;
    label.effects.outlineEm = 1.0f / 20;
    TextSpan span{.begin = 1, .end = 4, .sizeScale = 1.25f, .hasColor = true, .color = {0, 1, 0, 1}};
    struct State {
      const char* name;
      std::function<void()> apply;
    };
    const State states[] = {
        {"first", [] {}},
        {"again", [] {}},
        {"text colour", [&] { std::copy(teal, teal + 4, t.color); }},
        {"outline and shadow", [&] { t.effects.outlineEm = 1.0f / 32, t.effects.shadowColor[3] = 0.5f; }},
        {"effects again", [] {}},
        {"effects off", [&] { t.effects = TextEffects{}; }},
        {"palette 1", [&] { t.font = palette1; }},
        {"a span", [&] { t.spans = std::span(&span, 1); }},
        {"a span with a shadow", [&] { t.effects.shadowColor[3] = 1; }},
        {"the span again", [] {}},
        {"plain again", [&] { t.spans = {}, t.effects = TextEffects{}, t.font = font; }},
    };
    for (const State& st : states) {
      st.apply();
      const TextFrameItems items{.texts = std::span(&t, 1), .labels = std::span(&label, 1)};
      const Frame warm = capture(*sys, items, view);
      EXPECT_GT(textStats(*sys).colorGlyphs, 4u) << st.name;
      expectSameFrame(warm, coldFrame(m, items, view), std::string(m.name) + ", " + st.name);
    }
  }
}

// Layers made while some of their glyphs wait for the glyph budget are not kept: once none
// waits, the frames are a new system's.
TEST_F(ColorLayersCacheTest, LayersMadeWhileGlyphsWaitAreNotKept) {
  make(kModes[0]);
  palette1 = addPaletteOne(*sys);
  setGlyphBuildBudget(*sys, 2);
  const float white[4] = {1, 1, 1, 1};
  TextItem t = hudItem(white);
  t.effects.outlineEm = 1.0f / 32;
  TextView view;
  view.width = 300, view.height = 80;
  const TextFrameItems items{.texts = std::span(&t, 1)};
  uint32_t frames = 0, waited = 0;
  do {
    capture(*sys, items, view);
    waited += textStats(*sys).glyphsWaiting > 0;
  } while (textStats(*sys).glyphsWaiting > 0 && ++frames < 40);
  EXPECT_GT(waited, 1u);
  EXPECT_EQ(textStats(*sys).glyphsWaiting, 0u);
  const Frame cold = coldFrame(kModes[0], items, view);
  expectSameFrame(capture(*sys, items, view), cold, "the frame after the last glyph was built");
  expectSameFrame(capture(*sys, items, view), cold, "the frame after it");
}

// Under a glyph-table budget the layer glyphs of a colour text not drawn for a while are
// dropped; drawn again, it is built again and draws as a new system does (nothing kept from
// before the eviction names a dropped glyph).
TEST_F(ColorLayersCacheTest, LayersDrawAfterTheirGlyphsWereEvicted) {
  make(kModes[0]);
  palette1 = addPaletteOne(*sys);
  const float white[4] = {1, 1, 1, 1};
  TextItem colour = hudItem(white);
  colour.utf8 = "A\u2605B\u2665";  // colour glyphs only: the layout names no glyph but the empty one
  TextView view;
  view.width = 300, view.height = 80;
  const TextFrameItems colourItems{.texts = std::span(&colour, 1)};
  capture(*sys, colourItems, view);
  capture(*sys, colourItems, view);  // kept
  const uint32_t built = textStats(*sys).glyphsBuiltThisFrame;
  EXPECT_EQ(built, 0u);
  const GlyphTablesSize s = glyphTablesSize(glyphTables(*sys));
  setGlyphTableBudget(*sys, s.entries + (s.glyphlets + s.vertices + s.triangles + s.bands + s.curves) * 2);
  const char* words[] = {"cdefghjk", "lmnpqrst", "uvwxyzCD", "EFGHJKLM", "NPQRSTUV"};
  uint32_t evicted = 0;
  for (const char* w : words) {
    TextItem other = hudItem(white);
    other.key = 3, other.utf8 = w;
    capture(*sys, TextFrameItems{.texts = std::span(&other, 1)}, view);
    evicted += textStats(*sys).glyphsEvicted;
  }
  ASSERT_GT(evicted, 0u);
  const Frame again = capture(*sys, colourItems, view);
  EXPECT_GT(textStats(*sys).glyphsBuiltThisFrame, 0u) << "the layer glyphs were dropped";
  expectSameFrame(again, coldFrame(kModes[0], colourItems, view), "drawn again after the eviction");
  expectSameFrame(capture(*sys, colourItems, view), coldFrame(kModes[0], colourItems, view), "and the frame after");
}

// Under a glyph budget the layer glyphs wait like any glyph: frames draw what is built (a
// colour glyph never shows another glyph), and once none waits the image is the one drawn
// without a budget.
TEST_F(ColorGlyphsTest, LayerGlyphsWaitForTheBudget) {
  TextItem t;
  t.key = 1, t.sizePx = kSize, t.utf8 = kString;
  t.positionPx[0] = 12, t.positionPx[1] = 12;
  TextView view;
  view.width = 300, view.height = 80;
  make(kModes[0]);
  t.font = font;
  const std::vector<uint8_t> expected = draw(TextFrameItems{.texts = std::span(&t, 1)}, view);
  make(kModes[0]);
  t.font = font;
  setGlyphBuildBudget(*sys, 2);
  std::vector<uint8_t> img;
  uint32_t frames = 0, waitedFrames = 0;
  do {
    img = draw(TextFrameItems{.texts = std::span(&t, 1)}, view);
    waitedFrames += textStats(*sys).glyphsWaiting > 0;
    ASSERT_EQ(textStats(*sys).draws, 1u);
  } while (textStats(*sys).glyphsWaiting > 0 && ++frames < 20);
  EXPECT_GT(waitedFrames, 1u);  // 13 glyphs at 2 a frame
  EXPECT_EQ(textStats(*sys).glyphsWaiting, 0u);
  EXPECT_EQ(img, expected);
}

// Bad COLR data through the text system: reported once by addSystemFont, those glyphs drawn from
// their outlines in the text colour, the good ones still in colour, one draw.
TEST_F(ColorGlyphsTest, BadLayersAreReportedAndDrawnFromOutlines) {
  make(kModes[0]);
  ColrFontSpec bad = colr.spec;
  bad.glyphs[0].layers[2].glyph = 65000;  // the star: a layer past the glyph count
  Expected<std::vector<uint8_t>> bytes = addColrTables(*readFileBytes(fonts::kDejaVuSans), bad);
  ASSERT_TRUE(bytes) << bytes.error();
  const std::string badPath = outputDir() + "/color_bad_font.ttf";
  ASSERT_TRUE(writeFileBytes(badPath, *bytes));
  std::vector<std::string> warnings;
  Expected<FontId> id = addSystemFont(*sys, badPath, {}, {}, &warnings);
  ASSERT_TRUE(id) << id.error();
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find(badPath + ": COLR base glyph " + std::to_string(bad.glyphs[0].baseGlyph) +
                             ", layer 2 names glyph 65000"),
            std::string::npos)
      << warnings[0];
  EXPECT_EQ(fontColorGlyphs(*sys, *id).warnings, warnings);
  TextItem t;
  t.key = 1, t.font = *id, t.sizePx = kSize, t.utf8 = kString;
  t.positionPx[0] = 12, t.positionPx[1] = 12;
  TextView view;
  view.width = 300, view.height = 80;
  const std::vector<uint8_t> img = draw(TextFrameItems{.texts = std::span(&t, 1)}, view);
  const TextStats& st = textStats(*sys);
  EXPECT_EQ(st.draws, 1u);
  EXPECT_EQ(st.colorGlyphs, 3u);  // A, B, heart; the star from its outline
  EXPECT_EQ(st.characters, measureText(*sys, *id, kString, kSize).glyphs.size() + 2 + 2 + 2);
  const uint32_t star = bad.glyphs[0].baseGlyph;
  bool starDrawn = false;
  const GlyphTables& tables = glyphTables(*sys);
  for (const gpu::GpuCharacter& c : frameCharacters(*sys))
    starDrawn |= c.glyph == fontSlot(*sys, *id).base + star && tables.entries[c.glyph].glyphletCount > 0;
  EXPECT_TRUE(starDrawn);
  EXPECT_FALSE(img.empty());
}

}  // namespace
}  // namespace meshtext::test
