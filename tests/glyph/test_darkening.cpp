// Stem darkening drawn by the text system (setStemDarkening) on the GPU: the ink of 10 px
// DejaVu Sans grows by what FreeType's darkening of the same amount gives, the ink of
// FreeType's exact-area coverage (reference areaCoverage) of its FT_Outline_EmboldenXY outlines
// against that of the plain ones.
#include <gtest/gtest.h>

#include "meshtext/reference.h"
#include "meshtext/text.h"
#include "support/fonts.h"
#include "support/freetype_embolden.h"
#include "support/vk_test.h"

namespace meshtext::test {
namespace {

class DarkeningTest : public VulkanTest {};

constexpr uint32_t W = 320, H = 32;
constexpr float kSizePx = 10;
const char* const kText = "The quick brown fox jumps over the lazy dog";

// Ink of black on white: the sum over pixels of (255 - red) / 255. With sRGB-encoded
// compositing on a UNORM target that is the sum of the coverage, so it can be compared with
// an area (the pipeline FreeType pairs darkening with, linear compositing, is not needed here).
double ink(const std::vector<uint8_t>& rgba) {
  double sum = 0;
  for (size_t i = 0; i < rgba.size(); i += 4) sum += (255.0 - rgba[i]) / 255.0;
  return sum;
}

// FreeType's ink of `characters` (a plain frame's: glyph = font base + id): each glyph's outline
// (plain, or FreeType's emboldening by `strength` font units moved back by strength / 2, to stay
// centred as ours does) at its pen, the exact-area coverage of their union.
double freetypeInk(const FontSlot& plain, std::span<const gpu::GpuCharacter> characters, double originX, double originY,
                   double strength) {
  FreetypeFont ft(fonts::kDejaVuSans);
  const double k = kSizePx / plain.font.unitsPerEm;
  std::vector<Outline> outlines;
  std::vector<gpu::vec2> pens;
  for (const gpu::GpuCharacter& c : characters) {
    Pair p;
    if (!freetypePair(ft, c.glyph - plain.base, strength, p)) continue;  // spaces
    outlines.push_back(strength > 0 ? p.after : p.before);
    pens.push_back(c.pen);
  }
  std::vector<OutlinePlacement> placed;
  for (size_t i = 0; i < outlines.size(); ++i) {
    const double ox = originX + kSizePx * pens[i].x - k * strength / 2;
    const double oy = originY - kSizePx * pens[i].y + k * strength / 2;
    placed.push_back({&outlines[i], glyphPlacement(k, ox, oy)});
  }
  Expected<CoverageImage> img = areaCoverage(placed, W, H);
  EXPECT_TRUE(img.ok()) << img.error();
  double sum = 0;
  for (float v : img->coverage) sum += v;
  return sum;
}

TEST_F(DarkeningTest, InkGrowsAsFreetypesDarkeningOfTheSameAmount) {
  RenderTargetDesc desc{W, H, VK_SAMPLE_COUNT_1_BIT};
  auto target = createRenderTarget(*ctx, desc);
  ASSERT_TRUE(target) << target.error();
  auto targetGuard = atScopeExit([&] { destroyRenderTarget(*ctx, *target); });
  TextPipelineDesc pd;
  pd.samples = desc.samples;
  pd.antiAliasing = AntiAliasing::Analytic;  // the exact area of each pixel, as areaCoverage
  auto sys = createTextSystem(*ctx, pd);
  ASSERT_TRUE(sys) << sys.error();
  auto sysGuard = atScopeExit([&] { destroyTextSystem(*ctx, **sys); });
  auto sans = addSystemFont(**sys, fonts::kDejaVuSans);
  ASSERT_TRUE(sans) << sans.error();
  EXPECT_FALSE(stemDarkening(**sys)) << "off by default";

  Registry reg;
  Text& t = add<Text>(reg, createEntity(reg));
  t.utf8 = kText;
  t.font = *sans;
  t.sizePx = kSizePx;
  t.positionPx[0] = 8, t.positionPx[1] = 8;
  t.color[0] = t.color[1] = t.color[2] = 0;
  TextView view;
  view.width = W, view.height = H;
  FrameRing ring = createFrameRing(*ctx, 1);
  auto ringGuard = atScopeExit([&] { destroyFrameRing(*ctx, ring); });
  auto render = [&] {
    CapturedFrame f = captureFrame(
        *ctx, ring, *target, [&](Frame& frame) { recordTextSystem(*ctx, frame, **sys, view); },
        ClearValues{{1, 1, 1, 1}});
    return ink(f.rgba);
  };
  prepareText(*ctx, **sys, reg, view);
  const std::vector<gpu::GpuCharacter> plainChars(frameCharacters(**sys).begin(), frameCharacters(**sys).end());
  const double plainInk = render();
  const GlyphTablesSize before = glyphTablesSize(glyphTables(**sys));
  setStemDarkening(**sys, true);
  prepareText(*ctx, **sys, reg, view);
  EXPECT_GT(textStats(**sys).glyphsBuiltThisFrame, 0u) << "darkened glyphs are built on first use";
  EXPECT_GT(glyphTablesSize(glyphTables(**sys)).entries, before.entries) << "a darkened slot of their own";
  const double darkInk = render();
  prepareText(*ctx, **sys, reg, view);
  EXPECT_EQ(textStats(**sys).glyphsBuiltThisFrame, 0u) << "built once";

  // The same amount for FreeType: the curve at DejaVu Sans' stem ('l', 184 units) at 10 px.
  const FontSlot& plain = fontSlot(**sys, *sans);
  const double stem = fontStemWidth(plain.font).units;
  const double strength = stemDarkeningAmount(stem, plain.font.unitsPerEm, kSizePx);
  // The layout origin of a TopLeft Text: its position, the first baseline an ascender lower.
  const double originX = t.positionPx[0],
               originY = t.positionPx[1] + measureText(**sys, *sans, kText, kSizePx).ascender * kSizePx;
  const double ftPlain = freetypeInk(plain, plainChars, originX, originY, 0);
  const double ftDark = freetypeInk(plain, plainChars, originX, originY, strength);
  const double ours = darkInk / plainInk, theirs = ftDark / ftPlain;
  std::printf("10 px DejaVu Sans, darkening %.2f units (%.3f px): ink %.1f -> %.1f (x%.4f); FreeType %.1f -> %.1f "
              "(x%.4f)\n",
              strength, strength * kSizePx / plain.font.unitsPerEm, plainInk, darkInk, ours, ftPlain, ftDark, theirs);
  EXPECT_NEAR(plainInk, ftPlain, 0.01 * ftPlain) << "plain text: the same ink as FreeType's";
  EXPECT_GT(ours, 1.1) << "darkening at 10 px adds ink";
  EXPECT_NEAR(ours - 1, theirs - 1, 0.05 * (theirs - 1)) << "the ink darkening adds, against FreeType's";
  setStemDarkening(**sys, false);
  prepareText(*ctx, **sys, reg, view);
  EXPECT_NEAR(render(), plainInk, 1e-9) << "off again: the plain glyphs";
}

}  // namespace
}  // namespace meshtext::test
