// HUD draw order, clip rectangles and tints, checked on rendered images (meshtext/text_system.h,
// "HUD draw order"): opaque components drawn over one another show the colour of the one on
// top; a clipped component leaves everything outside its rectangle untouched and everything
// inside as it was unclipped, in every anti-aliasing mode; a tinted drawing shows each shape's
// colour times the tint.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

#include "meshtext/text.h"
#include "support/fonts.h"
#include "support/vk_test.h"

namespace meshtext::test {
namespace {

constexpr uint32_t kW = 160, kH = 120;
const std::string kBlocks = "\xE2\x96\x88\xE2\x96\x88";  // two U+2588 FULL BLOCKs

// Two squares side by side: white on the left, orange (#ff8000) on the right, 10 x 10 each.
constexpr const char* kSquaresSvg = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 20 10'>"
                                    "<rect x='0' y='0' width='10' height='10' fill='#ffffff'/>"
                                    "<rect x='10' y='0' width='10' height='10' fill='#ff8000'/></svg>";

using Pixels = std::vector<uint8_t>;  // RGBA8, top row first

class HudTest : public VulkanTest {
 protected:
  void TearDown() override {
    if (sys) destroyTextSystem(*ctx, *sys);
    sys.reset();
    VulkanTest::TearDown();
  }
  // A system drawing with `aa` into 4x UNORM targets, with DejaVu Sans and the squares.
  void makeSystem(AntiAliasing aa) {
    if (sys) destroyTextSystem(*ctx, *sys);
    Expected<TextSystemPtr> created = createTextSystem(*ctx, TextPipelineDesc{.antiAliasing = aa});
    ASSERT_TRUE(created) << created.error();
    sys = std::move(*created);
    Expected<FontId> sans = addSystemFont(*sys, fonts::kDejaVuSans);
    ASSERT_TRUE(sans) << sans.error();
    font = *sans;
    auto drawing = parseSvg(kSquaresSvg, "squares.svg");
    ASSERT_TRUE(drawing) << drawing.error();
    squares = addSystemArt(*sys, *drawing, "squares.svg");
  }
  Entity text(float r, float g, float b) {
    const Entity e = createEntity(registry);
    Text& t = add<Text>(registry, e);
    t.utf8 = kBlocks;
    t.font = font;
    t.sizePx = 40;
    t.anchor = TextAnchor::Center;
    t.positionPx[0] = kW / 2.0f, t.positionPx[1] = kH / 2.0f;
    t.color[0] = r, t.color[1] = g, t.color[2] = b;
    return e;
  }
  // The squares centred, 4 px per user unit (80 x 40 px).
  Entity art() {
    const Entity e = createEntity(registry);
    VectorArt& a = add<VectorArt>(registry, e);
    a.art = squares;
    a.scale = 4;
    a.anchor = TextAnchor::Center;
    a.positionPx[0] = kW / 2.0f, a.positionPx[1] = kH / 2.0f;
    return e;
  }
  Pixels render() {
    RenderTargetDesc desc{kW, kH, VK_SAMPLE_COUNT_4_BIT, VK_FORMAT_R8G8B8A8_UNORM};
    auto target = createRenderTarget(*ctx, desc);
    EXPECT_TRUE(target) << target.error();
    if (!target) return {};
    auto targetGuard = atScopeExit([&] { destroyRenderTarget(*ctx, *target); });
    FrameRing ring = createFrameRing(*ctx, 1);
    auto ringGuard = atScopeExit([&] { destroyFrameRing(*ctx, ring); });
    TextView view;
    view.width = kW;
    view.height = kH;
    Frame& f = beginFrame(*ctx, ring);
    prepareText(*ctx, *sys, registry, view);
    beginRendering(*ctx, f.cmd, *target, ClearValues{{0, 0, 0, 1}});
    recordTextSystem(*ctx, f, *sys, view);
    endRendering(*ctx, f.cmd, *target);
    recordReadback(*ctx, f.cmd, *target);
    submitFrame(*ctx, ring, f);
    waitFrames(*ctx, ring);
    return readPixels(*ctx, *target);
  }
  static std::array<int, 3> at(const Pixels& p, uint32_t x, uint32_t y) {
    const size_t i = (size_t(y) * kW + x) * 4;
    return {p[i], p[i + 1], p[i + 2]};
  }
  // HUD runs are drawn in run order; each must be nearer than the one before (strict LESS).
  void expectDepthsDecrease() {
    const auto runs = frameRuns(*sys);
    for (size_t i = 1; i < runs.size(); ++i) EXPECT_LT(runs[i].depth, runs[i - 1].depth) << "run " << i;
  }
  TextSystemPtr sys;
  FontId font;
  ArtId squares;
  Registry registry;
};

using RGB = std::array<int, 3>;

// Creation order, then layers (art under text within a layer), and a place that survives
// removing components created before it (the registry moves the last one into the hole).
TEST_F(HudTest, CreationOrderLayersAndRemoval) {
  makeSystem(AntiAliasing::SampleShading);
  const Entity red = text(1, 0, 0), green = text(0, 1, 0);
  const uint32_t cx = kW / 2 - 10, cy = kH / 2;  // inside the blocks and the white square
  EXPECT_EQ(at(render(), cx, cy), (RGB{0, 255, 0})) << "the later text is on top";
  expectDepthsDecrease();
  get<Text>(registry, red).layer = 1;
  EXPECT_EQ(at(render(), cx, cy), (RGB{255, 0, 0})) << "a higher layer is on top";
  get<Text>(registry, red).layer = 0;
  const Entity squaresOnTop = art();  // created last, but art is under text in its layer
  EXPECT_EQ(at(render(), cx, cy), (RGB{0, 255, 0}));
  get<VectorArt>(registry, squaresOnTop).layer = 1;
  EXPECT_EQ(at(render(), cx, cy), (RGB{255, 255, 255})) << "art on a higher layer covers the text";
  expectDepthsDecrease();
  get<VectorArt>(registry, squaresOnTop).layer = -1;
  EXPECT_EQ(at(render(), cx, cy), (RGB{0, 255, 0}));
  // Blue created last; removing red moves blue into red's place in the pool: still on top.
  const Entity blue = text(0, 0, 1);
  EXPECT_EQ(at(render(), cx, cy), (RGB{0, 0, 255}));
  remove<Text>(registry, red);
  EXPECT_EQ(at(render(), cx, cy), (RGB{0, 0, 255})) << "removing another component does not move blue";
  expectDepthsDecrease();
  destroyEntity(registry, blue);
  EXPECT_EQ(at(render(), cx, cy), (RGB{0, 255, 0}));
  (void)green;
}

// Everything outside the rectangle is background; everything inside is the unclipped image,
// in each anti-aliasing mode, for text and for art. The rectangle's edges are whole pixels, so
// every pixel is wholly inside or outside.
TEST_F(HudTest, ClipRectanglesInEveryAntiAliasingMode) {
  const ClipRectPx clip{50, 45, 97, 71};
  for (AntiAliasing aa : {AntiAliasing::SampleShading, AntiAliasing::SampleMask, AntiAliasing::Analytic}) {
    makeSystem(aa);
    registry = Registry{};
    const Entity t = text(1, 1, 1);
    get<Text>(registry, t).utf8 = "Ag\xE2\x96\x88y";
    const Entity a = art();
    get<VectorArt>(registry, a).layer = -1;
    get<VectorArt>(registry, a).tint[3] = 0.5f;
    const Pixels whole = render();
    get<Text>(registry, t).clipPx = clip;
    get<VectorArt>(registry, a).clipPx = clip;
    const Pixels clipped = render();
    ASSERT_EQ(whole.size(), clipped.size());
    uint32_t inkInside = 0, inkOutside = 0, wrongInside = 0, wrongOutside = 0;
    for (uint32_t y = 0; y < kH; ++y)
      for (uint32_t x = 0; x < kW; ++x) {
        const bool inside = x >= clip.x0 && x < clip.x1 && y >= clip.y0 && y < clip.y1;
        const RGB w = at(whole, x, y), c = at(clipped, x, y);
        const bool ink = w != RGB{0, 0, 0};
        (inside ? inkInside : inkOutside) += ink;
        if (inside) wrongInside += c != w;
        else wrongOutside += c != RGB{0, 0, 0};
      }
    std::printf("clip aa=%d ink inside=%u outside=%u wrong inside=%u outside=%u\n", int(aa), inkInside, inkOutside,
                wrongInside, wrongOutside);
    EXPECT_GT(inkInside, 500u) << int(aa);
    EXPECT_GT(inkOutside, 500u) << int(aa) << ": the unclipped image reaches outside the rectangle";
    EXPECT_EQ(wrongInside, 0u) << int(aa);
    EXPECT_EQ(wrongOutside, 0u) << int(aa);
  }
}

// Joined glyphs (an Arabic word) drawn by an analytic system use their join variants (entries
// appended past the fonts' glyphs, meshtext/glyph_tables.h), darkened ones too; MSAA systems,
// whose samples cover the union anyway, draw the plain glyphs and make no variants.
TEST_F(HudTest, AnalyticSystemsDrawJoinedGlyphsAsTheirUnion) {
  const std::string word = "\xD9\x85\xD8\xB1\xD8\xAD\xD8\xA8\xD8\xA7";  // U+0645 U+0631 U+062D U+0628 U+0627
  for (bool darken : {false, true}) {
    size_t entries[2] = {};
    for (AntiAliasing aa : {AntiAliasing::SampleShading, AntiAliasing::Analytic}) {
      makeSystem(aa);
      setStemDarkening(*sys, darken);
      Expected<FontId> arabic = addSystemFont(*sys, fonts::kNotoSansArabic);
      ASSERT_TRUE(arabic) << arabic.error();
      registry = Registry{};
      Text& t = add<Text>(registry, createEntity(registry));
      t.utf8 = word;
      t.font = *arabic;
      t.sizePx = 12;
      (void)render();
      const bool analytic = aa == AntiAliasing::Analytic;
      entries[analytic] = glyphTables(*sys).entries.size();
      if (darken) continue;
      uint32_t variants = 0;
      const size_t fontEnd = fontSlot(*sys, *arabic).base + fontSlot(*sys, *arabic).state.size();
      for (const gpu::GpuCharacter& c : frameCharacters(*sys)) variants += c.glyph >= fontEnd;
      std::printf("[joins] aa=%d: %u of %zu characters drawn as join variants\n", int(aa), variants,
                  frameCharacters(*sys).size());
      EXPECT_EQ(variants > 0, analytic);
    }
    std::printf("[joins] darken=%d: %zu entries (MSAA), %zu (analytic)\n", int(darken), entries[0], entries[1]);
    EXPECT_GT(entries[1], entries[0]) << "darken " << darken;
  }
}

// Each shape's colour times the tint, component by component (sRGB, straight alpha), over
// black: white becomes the tint, orange (255, 128, 0) its product; alpha scales both.
TEST_F(HudTest, TintMultipliesEveryShapesColour) {
  makeSystem(AntiAliasing::SampleShading);
  const Entity a = art();
  const uint32_t left = kW / 2 - 20, right = kW / 2 + 20, y = kH / 2;  // centres of the squares
  Pixels p = render();
  EXPECT_EQ(at(p, left, y), (RGB{255, 255, 255}));
  EXPECT_EQ(at(p, right, y), (RGB{255, 128, 0}));
  const float tint[4] = {0.2f, 0.6f, 1.0f, 1.0f};
  std::copy(tint, tint + 4, get<VectorArt>(registry, a).tint);
  for (float alpha : {1.0f, 0.5f}) {
    get<VectorArt>(registry, a).tint[3] = alpha;
    p = render();
    const RGB l = at(p, left, y), r = at(p, right, y);
    for (int c = 0; c < 3; ++c) {
      const double white = 255.0 * tint[c] * alpha, orange = (c == 0 ? 255.0 : c == 1 ? 128.0 : 0.0) * tint[c] * alpha;
      EXPECT_NEAR(l[c], white, 1.0) << "white square, channel " << c << ", alpha " << alpha;
      EXPECT_NEAR(r[c], orange, 1.0) << "orange square, channel " << c << ", alpha " << alpha;
    }
  }
}

}  // namespace
}  // namespace meshtext::test
