// Stem darkening drawn by the text system (setStemDarkening) on the GPU: the ink of 10 px
// DejaVu Sans grows by what FreeType's darkening of the same amount gives, the ink of
// FreeType's exact-area coverage (reference areaCoverage) of its FT_Outline_EmboldenXY outlines
// against that of the plain ones.
#include <map>
#include <string>

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "meshtext/reference.h"
#include "meshtext/text.h"
#include "meshtext/text_items.h"
#include "support/fonts.h"
#include "support/freetype_embolden.h"
#include "support/systems_test.h"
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

// Rich text is darkened as plain text is: a span at the text's size gets the glyphs plain text
// of that size gets (the same image, byte for byte), a span of another size those of plain text
// at that size, and a rich label of constant screen size those of its pixel size.
class RichDarkeningTest : public TextSystemsTest {};

TEST_F(RichDarkeningTest, EachSpanDarkensAtItsOwnSize) {
  TextPipelineDesc pd;
  pd.samples = VK_SAMPLE_COUNT_1_BIT;
  pd.antiAliasing = AntiAliasing::Analytic;
  TextSystem* sys = makeSystem(pd);
  ASSERT_TRUE(sys);
  auto target = createRenderTarget(*ctx, RenderTargetDesc{W, H, VK_SAMPLE_COUNT_1_BIT});
  ASSERT_TRUE(target) << target.error();
  auto targetGuard = atScopeExit([&] { destroyRenderTarget(*ctx, *target); });
  TextView view;
  view.width = W, view.height = H;

  const std::string text = kText;
  const uint32_t word = uint32_t(text.find("brown")), wordEnd = word + 5;
  TextSpan black;  // spans in the text's own colour (white): rich, yet nothing changes
  black.begin = 0, black.end = uint32_t(text.size()), black.hasColor = true;
  TextSpan larger = black, after = black;  // "brown" at 20 px between two spans at 10 px
  black.end = word, larger.begin = word, larger.end = wordEnd, larger.size = 20, after.begin = wordEnd;
  const TextSpan whole[1] = {[&] {
    TextSpan s = black;
    s.end = uint32_t(text.size());
    return s;
  }()};
  auto item = [&](std::span<const TextSpan> spans, float sizePx) {
    TextItem t;
    t.key = 1, t.utf8 = text, t.spans = spans, t.font = font, t.sizePx = sizePx;
    t.positionPx[0] = 8, t.positionPx[1] = 8;
    return t;
  };
  // The frame's glyphs and image of one item, darkened or not.
  auto frame = [&](const TextItem& t, bool darken, std::vector<uint8_t>* image = nullptr) {
    setStemDarkening(*sys, darken);
    prepareText(*ctx, *sys, TextFrameItems{.texts = std::span(&t, 1)}, view);
    for (const TextDiagnostic& d : textDiagnostics(*sys)) ADD_FAILURE() << d.message;
    std::vector<uint32_t> glyphs;
    for (const gpu::GpuCharacter& c : frameCharacters(*sys)) glyphs.push_back(c.glyph);
    if (image) *image = drawTextSystem(*ctx, *sys, view, *target);
    return glyphs;
  };

  // One span that changes nothing: the plain text's darkened glyphs and image.
  std::vector<uint8_t> plainImage, richImage, undarkened;
  const std::vector<uint32_t> plain10 = frame(item({}, kSizePx), false);
  const std::vector<uint32_t> dark10 = frame(item({}, kSizePx), true, &plainImage);
  const std::vector<uint32_t> rich = frame(item(whole, kSizePx), true, &richImage);
  frame(item(whole, kSizePx), false, &undarkened);
  ASSERT_EQ(plain10.size(), dark10.size());
  EXPECT_NE(plain10, dark10) << "darkened glyphs of their own";
  EXPECT_EQ(rich, dark10) << "a rich text at 10 px: the glyphs of plain text darkened at 10 px";
  EXPECT_TRUE(richImage == plainImage) << "the same image as the darkened plain text";
  auto light = [](const std::vector<uint8_t>& rgba) {  // white on black: the sum of red / 255
    double sum = 0;
    for (size_t i = 0; i < rgba.size(); i += 4) sum += rgba[i] / 255.0;
    return sum;
  };
  EXPECT_GT(light(richImage), 1.1 * light(undarkened)) << "darkening at 10 px adds ink to rich text";

  // "brown" at 20 px: the glyphs plain text gets at 20 px, the rest those of 10 px.
  const std::vector<uint32_t> plain20 = frame(item({}, 20), false), dark20 = frame(item({}, 20), true);
  std::map<uint32_t, uint32_t> at10, at20;  // plain glyph -> darkened
  for (size_t i = 0; i < plain10.size(); ++i) at10[plain10[i]] = dark10[i], at20[plain20[i]] = dark20[i];
  const TextSpan sized[3] = {black, larger, after};
  const std::vector<uint32_t> mixedPlain = frame(item(sized, kSizePx), false);
  const std::vector<uint32_t> mixedDark = frame(item(sized, kSizePx), true);
  ASSERT_EQ(mixedPlain.size(), plain10.size()) << "one character per glyph of the string";
  const size_t wordGlyph = text.substr(0, word).size();  // one glyph per byte: ASCII, no ligature
  for (size_t i = 0; i < mixedPlain.size(); ++i) {
    const bool inWord = i >= wordGlyph && i < wordGlyph + 5;
    EXPECT_EQ(mixedPlain[i], plain10[i]) << "undarkened: the plain glyph " << i;
    EXPECT_EQ(mixedDark[i], (inWord ? at20 : at10)[mixedPlain[i]]) << "glyph " << i << (inWord ? " (20 px)" : "");
  }
  EXPECT_NE(at10[mixedPlain[wordGlyph]], at20[mixedPlain[wordGlyph]]) << "10 and 20 px darken apart";

  // A rich label of constant screen size (10 px per em): the glyphs of 10 px.
  const glm::mat4 world(1.0f);
  TextView camera = view;
  camera.cameraPosition = {0, 0, 5};
  camera.view = glm::lookAt(camera.cameraPosition, glm::vec3(0), glm::vec3(0, 1, 0));
  camera.projection = glm::perspective(glm::radians(60.0f), float(W) / float(H), 0.1f, 100.0f);
  LabelItem label;
  label.key = 1, label.font = font, label.size = kSizePx, label.utf8 = text, label.world = &world;
  label.spans = whole;
  for (bool darken : {false, true}) {
    setStemDarkening(*sys, darken);
    prepareText(*ctx, *sys, TextFrameItems{.labels = std::span(&label, 1)}, camera);
    for (const TextDiagnostic& d : textDiagnostics(*sys)) ADD_FAILURE() << d.message;
    std::vector<uint32_t> glyphs;
    for (const gpu::GpuCharacter& c : frameCharacters(*sys)) glyphs.push_back(c.glyph);
    EXPECT_EQ(glyphs, darken ? dark10 : plain10) << "rich label, darken " << darken;
  }
}

}  // namespace
}  // namespace meshtext::test
