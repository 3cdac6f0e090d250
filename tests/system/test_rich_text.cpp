// Rich text through the text system on the GPU (meshtext/rich_text.h): spans of colour, size
// and decoration, inline icons, bad spans, labels in several views, the layout cache and
// markup families. References: FreeType's rendering of the glyphs at HarfBuzz's positions of
// the whole string (colour spans) or of each size's piece (mixed sizes); FreeType's face
// metrics for decorations (exact box-filter areas of the rectangles); exact areas of an
// icon's rectangles. White text on opaque black, 1 sample, analytic anti-aliasing (FreeType's
// box filter), so a channel of the image is the coverage of what is drawn in that channel.
#include <gtest/gtest.h>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_TRUETYPE_TABLES_H
#include <hb-ot.h>
#include <hb.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "meshtext/text.h"
#include "support/fonts.h"
#include "support/text_scene.h"
#include "support/vk_test.h"

namespace meshtext::test {
namespace {

constexpr uint32_t kW = 360, kH = 96;
using Pixels = std::vector<uint8_t>;  // RGBA8, top row first

// One channel (0 red, 1 green, 2 blue) of an RGBA image.
std::vector<uint8_t> channel(const Pixels& rgba, int c) {
  std::vector<uint8_t> out(rgba.size() / 4);
  for (size_t i = 0; i < out.size(); ++i) out[i] = rgba[4 * i + c];
  return out;
}

// 255 - v: FreeType references are dark text on white (255 = background).
std::vector<uint8_t> inverted(std::vector<uint8_t> v) {
  for (uint8_t& x : v) x = uint8_t(255 - x);
  return v;
}

double hbAdvance(const ShapingFont& f, std::string_view text) {
  hb_buffer_t* buf = hb_buffer_create();
  hb_buffer_add_utf8(buf, text.data(), int(text.size()), 0, int(text.size()));
  hb_buffer_guess_segment_properties(buf);
  hb_shape(f.font, buf, nullptr, 0);
  unsigned n = 0;
  const hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(buf, &n);
  double a = 0;
  for (unsigned i = 0; i < n; ++i) a += pos[i].x_advance;
  hb_buffer_destroy(buf);
  return a / f.unitsPerEm;
}

class RichTextTest : public VulkanTest {
 protected:
  void SetUp() override {
    VulkanTest::SetUp();
    makeSystem(VK_SAMPLE_COUNT_1_BIT, AntiAliasing::Analytic);
    view.width = kW, view.height = kH;
  }
  // A system with DejaVu Sans drawing into a kW x kH target of `samples`.
  void makeSystem(VkSampleCountFlagBits samples, AntiAliasing aa) {
    release();
    auto t = createRenderTarget(*ctx, RenderTargetDesc{kW, kH, samples});
    ASSERT_TRUE(t) << t.error();
    target = *t;
    hasTarget = true;
    auto s = createTextSystem(*ctx, TextPipelineDesc{.samples = samples, .antiAliasing = aa});
    ASSERT_TRUE(s) << s.error();
    sys = std::move(*s);
    auto f = addSystemFont(*sys, fonts::kDejaVuSans);
    ASSERT_TRUE(f) << f.error();
    font = *f;
    if (!sans.shaping.font) {  // DejaVu Sans for HarfBuzz, read apart from the system
      Expected<Font> loaded = loadFont(fonts::kDejaVuSans);
      ASSERT_TRUE(loaded) << loaded.error();
      sans.font = *loaded;
      Expected<ShapingFont> s = createShapingFont(fontBytes(sans.font), 0, "sans");
      ASSERT_TRUE(s) << s.error();
      sans.shaping = *s;
    }
  }
  void release() {
    if (sys) destroyTextSystem(*ctx, *sys);
    sys.reset();
    if (hasTarget) destroyRenderTarget(*ctx, target);
    hasTarget = false;
  }
  void TearDown() override {
    release();
    if (sans.shaping.font) destroyShapingFont(sans.shaping);
    VulkanTest::TearDown();
  }
  TextItem item(std::string_view utf8, float size = 32) {
    TextItem t;
    t.key = 1;
    t.utf8 = utf8;
    t.font = font;
    t.sizePx = size;
    t.positionPx[0] = 10, t.positionPx[1] = 10;
    return t;
  }
  Pixels draw(std::span<const TextItem> texts) {
    prepareText(*ctx, *sys, TextFrameItems{.texts = texts}, view);
    return drawTextSystem(*ctx, *sys, view, target);
  }
  // The FreeType reference of `text` in `fontPath` at `sizePx`, first baseline at (ox, oy).
  std::vector<uint8_t> freetype(const char* fontPath, const std::string& text, double sizePx, double ox, double oy) {
    TextScene s;
    EXPECT_TRUE(loadTextScene(*ctx, s, fontPath, text));
    s.width = kW, s.height = kH;
    std::vector<uint8_t> ref = inverted(freetypeCoverage(s, sizePx, ox, oy, 0));
    destroyTextScene(s);
    return ref;
  }
  RenderTarget target{};
  bool hasTarget = false;
  TextSystemPtr sys;
  FontId font;
  TextView view;
  struct {
    Font font;
    ShapingFont shaping;
  } sans;
};

// Spans that change only the colour keep every glyph: at 4x MSAA (samples of two runs never
// mix) the red channel (1 in every colour used) is the plain text's, exactly; at 1 sample
// (analytic) it matches FreeType's rendering of the whole string at HarfBuzz's positions; the
// green channel is empty under the red word; one run per change of colour.
TEST_F(RichTextTest, ColourSpansDrawThePlainStringsGlyphs) {
  makeSystem(VK_SAMPLE_COUNT_4_BIT, AntiAliasing::Auto);
  const std::string text = "AVATAR office, Wolf";
  const TextItem plain = item(text);
  const Pixels a = draw(std::span(&plain, 1));
  TextItem coloured = item(text);
  std::vector<TextSpan> spans(3);
  spans[0] = {.begin = 1, .end = 9, .hasColor = true, .color = {1, 0, 0, 1}};  // "VATAR of": through "AV", into "ffi"
  spans[1] = {.begin = 9, .end = 10, .hasColor = true, .color = {1, 1, 0, 1}};
  spans[2] = {.begin = 15, .end = 19, .hasColor = true, .color = {1, 0, 0, 1}};
  coloured.spans = spans;
  const Pixels b = draw(std::span(&coloured, 1));
  EXPECT_TRUE(textDiagnostics(*sys).empty());
  // One run per change of colour along the glyphs (a ligature takes its first byte's span).
  const TextLayout& rl = measureRichText(*sys, coloured, text, spans);
  size_t changes = 1;
  for (size_t g = 1; g < rl.glyphs.size(); ++g) {
    auto colourOf = [&](uint32_t span) { return span == UINT32_MAX ? -1 : span == 1 ? 1 : 0; };
    changes += colourOf(rl.glyphs[g].span) != colourOf(rl.glyphs[g - 1].span);
  }
  EXPECT_GE(changes, 4u);
  EXPECT_EQ(frameRuns(*sys).size(), changes);
  int worst = 0;
  for (size_t i = 0; i < a.size(); i += 4) worst = std::max(worst, std::abs(int(a[i]) - int(b[i])));
  EXPECT_LE(worst, 1) << "red channel differs from the plain text's";
  // Green is 0 where the red word "Wolf" is drawn (x of its first glyph and on).
  const TextLayout& l = measureText(*sys, font, text, 32);
  double wolfX = 0;
  for (const GlyphPlacement& g : l.glyphs)
    if (g.byte == 15) wolfX = 10 + 32 * g.x;
  uint32_t greenInWolf = 0, redInWolf = 0;
  for (uint32_t y = 0; y < kH; ++y)
    for (uint32_t x = uint32_t(std::ceil(wolfX)) + 1; x < kW; ++x) {
      greenInWolf += b[4 * (y * kW + x) + 1];
      redInWolf += b[4 * (y * kW + x)];
    }
  EXPECT_EQ(greenInWolf, 0u);
  EXPECT_GT(redInWolf, 255u * 50);
  // Against FreeType of the whole string at HarfBuzz's positions, at 1 sample (box filter).
  const double oy = 10 + 32 * l.ascender;  // before makeSystem: `l` is the old system's
  makeSystem(VK_SAMPLE_COUNT_1_BIT, AntiAliasing::Analytic);
  const Pixels c = draw(std::span(&coloured, 1));
  const auto [err, edges] = meanEdgeError(channel(c, 0), freetype(fonts::kDejaVuSans, text, 32, 10, oy));
  std::printf("[colour spans] red channel vs FreeType: mean edge error %.2f%% over %u px\n", 100 * err, edges);
  EXPECT_LE(err, 0.02);
}

// "ab" at 32 px, "CD" at 64 px, "ef" at 32 px on one baseline, against FreeType's rendering of
// each piece at HarfBuzz's advances, the baseline below the larger ascender.
TEST_F(RichTextTest, MixedSizesShareTheBaselineAgainstFreeType) {
  const std::string text = "abCDef";
  TextItem t = item(text);
  const TextSpan big{.begin = 2, .end = 4, .size = 64};
  t.spans = std::span(&big, 1);
  const Pixels got = draw(std::span(&t, 1));
  const ShapingFont* shaping = &sans.shaping;
  const double asc = shaping->ascender / double(shaping->unitsPerEm);
  const double oy = 10 + 64 * asc;  // the line's ascender: the larger span's
  const double x1 = 10 + 32 * hbAdvance(*shaping, "ab"), x2 = x1 + 64 * hbAdvance(*shaping, "CD");
  const std::vector<uint8_t> r0 = freetype(fonts::kDejaVuSans, "ab", 32, 10, oy);
  const std::vector<uint8_t> r1 = freetype(fonts::kDejaVuSans, "CD", 64, x1, oy);
  const std::vector<uint8_t> r2 = freetype(fonts::kDejaVuSans, "ef", 32, x2, oy);
  std::vector<uint8_t> ref(r0.size());
  for (size_t i = 0; i < ref.size(); ++i) ref[i] = uint8_t(std::min(255, r0[i] + r1[i] + r2[i]));
  const auto [err, edges] = meanEdgeError(channel(got, 0), ref);
  std::printf("[mixed sizes] vs FreeType: mean edge error %.2f%% over %u px\n", 100 * err, edges);
  EXPECT_LE(err, 0.02);
  EXPECT_GT(edges, 200u);
  EXPECT_EQ(frameRuns(*sys).size(), 3u);
}

// FreeType's face metrics: underline centre and thickness (FT_FaceRec), strikeout top and size
// (OS/2). The exact coverage of a rectangle's rows in a column no glyph reaches: the overlap of
// each pixel row with it.
struct Band {
  double top, bottom;  // pixels, y down
};
double rowCoverage(const Band& b, uint32_t row) {
  return std::max(0.0, std::min(b.bottom, row + 1.0) - std::max(b.top, double(row)));
}

TEST_F(RichTextTest, UnderlineAndStrikethroughAtTheFontsOwnPositions) {
  FT_Library lib;
  ASSERT_EQ(FT_Init_FreeType(&lib), 0);
  FT_Face face;
  ASSERT_EQ(FT_New_Face(lib, fonts::kDejaVuSans, 0, &face), 0);
  const double upem = face->units_per_EM, size = 40;
  const double uCentre = face->underline_position, uThick = face->underline_thickness;
  const auto* os2 = static_cast<const TT_OS2*>(FT_Get_Sfnt_Table(face, FT_SFNT_OS2));
  ASSERT_NE(os2, nullptr);
  const double sTop = os2->yStrikeoutPosition, sSize = os2->yStrikeoutSize;
  FT_Done_Face(face);
  FT_Done_FreeType(lib);

  const std::string text = "H      H";  // spaces: columns no glyph reaches
  TextItem t = item(text, float(size));
  const TextSpan spans[] = {{.begin = 0, .end = 4, .decorations = kUnderline},
                            {.begin = 4, .end = 8, .decorations = kStrikethrough}};
  t.spans = spans;
  const Pixels got = draw(std::span(&t, 1));
  const TextLayout& l = measureText(*sys, font, text, float(size));
  const double baseline = 10 + size * l.ascender;
  const Band under{baseline - size * (uCentre + uThick / 2) / upem, baseline - size * (uCentre - uThick / 2) / upem};
  const Band strike{baseline - size * sTop / upem, baseline - size * (sTop - sSize) / upem};
  // Columns in the middle of the first and of the second half of the spaces.
  double spaceX0 = 0, spaceX1 = 0;
  for (const GlyphPlacement& g : l.glyphs) {
    if (g.byte == 1) spaceX0 = 10 + size * g.x;
    if (g.byte == 7) spaceX1 = 10 + size * g.x;
  }
  const uint32_t colU = uint32_t(spaceX0 + (spaceX1 - spaceX0) * 0.2),
                 colS = uint32_t(spaceX0 + (spaceX1 - spaceX0) * 0.8);
  int worst = 0;
  for (uint32_t row = 0; row < kH; ++row) {
    const int wantU = int(std::lround(255 * rowCoverage(under, row)));
    const int wantS = int(std::lround(255 * rowCoverage(strike, row)));
    worst = std::max(worst, std::abs(int(got[4 * (row * kW + colU)]) - wantU));
    worst = std::max(worst, std::abs(int(got[4 * (row * kW + colS)]) - wantS));
  }
  std::printf("[decorations] worst pixel vs the rectangles from FreeType's metrics: %d/255\n", worst);
  EXPECT_LE(worst, 2);
  EXPECT_EQ(frameRuns(*sys).size(), 3u);  // the glyphs, the underline, the strikethrough
}

// skipInk: the underline stops short of the descender of 'p' (the columns FreeType renders
// the descender in, widened by one underline thickness) and is there without skipInk.
TEST_F(RichTextTest, UnderlineSkipsDescenders) {
  const std::string text = "a p a";
  TextItem t = item(text, 48);
  TextSpan span{.begin = 0, .end = 5, .decorations = kUnderline};
  t.spans = std::span(&span, 1);
  const Pixels solid = draw(std::span(&t, 1));
  span.skipInk = true;
  const Pixels skipped = draw(std::span(&t, 1));
  EXPECT_EQ(textStats(*sys).shapedThisFrame, 1u);  // skipInk is part of the layout key
  const TextLayout& l = measureText(*sys, font, text, 48);
  const double baseline = 10 + 48 * l.ascender;
  const ShapingFont* s = &sans.shaping;
  const double mid = baseline - 48.0 * (s->underlinePosition - s->underlineThickness / 2.0) / s->unitsPerEm;
  const uint32_t row = uint32_t(mid);
  // The row through the underline's middle: pixels lit without skipInk but dark with it, all
  // within the 'p' (x from its glyph placement to its advance).
  double px0 = 0, px1 = 0;
  for (const GlyphPlacement& g : l.glyphs)
    if (g.byte == 2) px0 = 10 + 48 * g.x, px1 = px0 + 48 * g.advance;
  uint32_t gap = 0, outside = 0;
  for (uint32_t x = 0; x < kW; ++x) {
    const uint8_t a = solid[4 * (row * kW + x)], b = skipped[4 * (row * kW + x)];
    if (a > 200 && b < 55) {
      ++gap;
      if (x < px0 - 4 || x > px1 + 4) ++outside;
    }
  }
  EXPECT_GE(gap, 3u);  // both sides of the stem, about one thickness (2 px) each
  EXPECT_EQ(outside, 0u);
  if (outside || gap < 3) {
    EXPECT_TRUE(writePng(outputDir() + "/rich_underline_solid.png", ImageRGBA8{kW, kH, solid}));
    EXPECT_TRUE(writePng(outputDir() + "/rich_underline_skipink.png", ImageRGBA8{kW, kH, skipped}));
  }
}

// An icon of two squares (white, then orange), 1 em tall, in the text flow: its box where
// HarfBuzz's advance of the text before it ends, its bottom on the baseline, its squares'
// exact areas in the image.
TEST_F(RichTextTest, InlineIconInTheFlow) {
  auto drawing = parseSvg("<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 20 10'>"
                          "<rect x='0' y='0' width='10' height='10' fill='#ffffff'/>"
                          "<rect x='5' y='0' width='15' height='10' fill='#ff8000'/></svg>",
                          "icon.svg");
  ASSERT_TRUE(drawing) << drawing.error();
  const ArtId icon = addSystemArt(*sys, *drawing, "icon.svg");
  MarkupFonts names;
  names.icons.push_back({"squares", icon, 1.0f});
  const MarkedUpText m = parseMarkup("Key <icon=squares> here", names);
  ASSERT_TRUE(m.errors.empty());
  TextItem t = item(m.utf8, 30);
  t.spans = m.spans;
  const Pixels got = draw(std::span(&t, 1));
  const ShapingFont* s = &sans.shaping;
  const double asc = s->ascender / double(s->unitsPerEm);
  const double x0 = 10 + 30 * hbAdvance(*s, "Key "), baseline = 10 + 30 * std::max(asc, 1.0);
  // Pixel centres well inside each square: white left (x0 .. x0+7.5), orange over the rest.
  auto at = [&](double x, double y) { return &got[4 * (uint32_t(y) * kW + uint32_t(x))]; };
  const uint8_t* white = at(x0 + 3.5, baseline - 15);
  EXPECT_EQ(white[0], 255);
  EXPECT_EQ(white[1], 255);
  EXPECT_EQ(white[2], 255);
  const uint8_t* orange = at(x0 + 40, baseline - 15);
  EXPECT_EQ(orange[0], 255);
  EXPECT_EQ(orange[1], 128);
  EXPECT_EQ(orange[2], 0);
  const uint8_t* over = at(x0 + 22, baseline - 15);  // where the squares overlap: the later one
  EXPECT_EQ(over[1], 128);
  // The bottom edge on the baseline: the row above it full, the row below it empty (columns of
  // the icon only: "Key" and "here" have no ink there).
  EXPECT_EQ(at(x0 + 20, baseline - 0.5)[0], 255);
  EXPECT_EQ(at(x0 + 20, baseline + 0.5)[0], 0);
  EXPECT_EQ(at(x0 + 20, baseline - 29.5)[0], 255);  // its top one em (30 px) above
  EXPECT_EQ(at(x0 + 20, baseline - 30.5)[0], 0);
  // The layout places the text after it an icon's width later: 2 em.
  const TextLayout& l = measureRichText(*sys, t, t.utf8, t.spans);
  for (const GlyphPlacement& g : l.glyphs)
    if (g.icon) {
      EXPECT_DOUBLE_EQ(g.advance, 2.0);
    }
}

TEST_F(RichTextTest, BadSpansAreReportedWithTheirBytesAndTheTextIsDrawn) {
  const std::string text = "caf\xC3\xA9 bar";  // é at bytes 3..4
  TextItem t = item(text);
  const TextSpan spans[] = {{.begin = 4, .end = 6, .hasColor = true, .color = {1, 0, 0, 1}},
                            {.begin = 5, .end = 5},
                            {.begin = 7, .end = 30, .font = FontId{9}}};
  t.spans = spans;
  draw(std::span(&t, 1));
  const auto d = textDiagnostics(*sys);
  ASSERT_EQ(d.size(), 4u);  // inside é; no text; past the end; the font
  for (const TextDiagnostic& x : d) {
    EXPECT_EQ(x.field, "spans");
    EXPECT_FALSE(x.skipped);
    EXPECT_NE(x.message.find("repaired"), std::string::npos) << x.message;
  }
  EXPECT_EQ(d[0].byteOffset, 4u);
  EXPECT_EQ(d[1].byteOffset, 5u);
  EXPECT_EQ(d[2].byteOffset, 7u);
  EXPECT_EQ(textStats(*sys).characters, 8u);  // every glyph drawn
  draw(std::span(&t, 1));
  EXPECT_TRUE(textDiagnostics(*sys).empty());  // once per change
}

TEST_F(RichTextTest, TheLayoutCacheKeyHoldsTheSpans) {
  TextItem t = item("cache me");
  TextSpan span{.begin = 0, .end = 5, .hasColor = true, .color = {1, 0, 0, 1}};
  t.spans = std::span(&span, 1);
  draw(std::span(&t, 1));
  EXPECT_EQ(textStats(*sys).shapedThisFrame, 1u);
  draw(std::span(&t, 1));
  EXPECT_EQ(textStats(*sys).shapedThisFrame, 0u);
  span.color[1] = 1;  // the same string, another colour: another layout
  draw(std::span(&t, 1));
  EXPECT_EQ(textStats(*sys).shapedThisFrame, 1u);
  EXPECT_EQ(frameRuns(*sys)[0].color.y, 1.0f);
  t.paragraph.letterSpacingEm = 0.2f;
  draw(std::span(&t, 1));
  EXPECT_EQ(textStats(*sys).shapedThisFrame, 1u);
}

// Labels: a run per span colour, the same in a second identical view.
TEST_F(RichTextTest, LabelsWithSpansInTwoViews) {
  const glm::mat4 world = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 0));
  LabelItem label;
  label.key = 7;
  label.utf8 = "two colours";
  label.font = font;
  label.world = &world;
  const TextSpan spans[] = {{.begin = 0, .end = 3, .hasColor = true, .color = {0, 1, 0, 1}},
                            {.begin = 4, .end = 11, .sizeScale = 1.5f}};
  label.spans = spans;
  TextView v = view;
  v.view = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
  v.projection = perspectiveVulkan(0.9f, float(kW) / kH, 0.1f, 100.0f);
  v.cameraPosition = glm::vec3(0, 0, 5);
  const TextView views[] = {v, v};
  prepareText(*ctx, *sys, TextFrameItems{.labels = std::span(&label, 1)}, views);
  const auto r0 = frameRuns(*sys, 0), r1 = frameRuns(*sys, 1);
  ASSERT_EQ(r0.size(), 3u);  // "two", " ", "colours" (1.5x)
  ASSERT_EQ(r1.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(std::memcmp(&r0[i], &r1[i], sizeof(gpu::GpuRun)), 0) << i;
  }
  EXPECT_EQ(r0[0].color.x, 0.0f);
  EXPECT_EQ(r0[0].color.y, 1.0f);
  EXPECT_TRUE(textDiagnostics(*sys).empty());
}

// A family from one variable font: bold is wght = 700, shaped with that instance's advances
// (HarfBuzz with the variation set, independently).
TEST_F(RichTextTest, VariableFontFamilyBoldIsTheWeightAxis) {
  Expected<MarkupFonts> family = addSystemFontFamily(*sys, fonts::kInterVariable);
  ASSERT_TRUE(family) << family.error();
  ASSERT_TRUE(family->bold.valid());
  const MarkedUpText m = parseMarkup("<b>Bold</b> regular", *family);
  ASSERT_TRUE(m.errors.empty());
  TextFields f;
  f.font = family->regular;
  f.sizePx = 20;
  const TextLayout& l = measureRichText(*sys, f, m.utf8, m.spans);
  Expected<Font> inter = loadFont(fonts::kInterVariable);
  ASSERT_TRUE(inter);
  hb_blob_t* blob = hb_blob_create(reinterpret_cast<const char*>(fontBytes(*inter).data()),
                                   unsigned(fontBytes(*inter).size()), HB_MEMORY_MODE_READONLY, nullptr, nullptr);
  hb_face_t* face = hb_face_create(blob, 0);
  hb_font_t* hf = hb_font_create(face);
  const hb_variation_t wght{HB_TAG('w', 'g', 'h', 't'), 700};
  hb_font_set_variations(hf, &wght, 1);
  hb_codepoint_t gB = 0;
  hb_font_get_nominal_glyph(hf, 'B', &gB);
  const double boldB = hb_font_get_glyph_h_advance(hf, gB) / double(hb_face_get_upem(face));
  hb_font_set_variations(hf, nullptr, 0);
  const double regularB = hb_font_get_glyph_h_advance(hf, gB) / double(hb_face_get_upem(face));
  hb_font_destroy(hf);
  hb_face_destroy(face);
  hb_blob_destroy(blob);
  ASSERT_NE(boldB, regularB);
  ASSERT_FALSE(l.glyphs.empty());
  EXPECT_NEAR(l.glyphs[0].advance, boldB, 1e-9);
  EXPECT_EQ(l.glyphs[0].chain, 1u);  // the bold face's chain
}

}  // namespace
}  // namespace meshtext::test
