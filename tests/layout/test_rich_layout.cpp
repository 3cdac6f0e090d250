// Rich text layout (meshtext/layout.h "Rich text", meshtext/rich_text.h): spans of other chains
// and sizes in one paragraph, paragraph style (letter spacing, line height, maximum lines and
// ellipsis), inline objects, checked spans and ink intervals. References are independent of
// the layout: HarfBuzz shaping the whole string (or its pieces) directly, the fonts' extents
// read by HarfBuzz, FreeType's rendering of a glyph for the ink of its descender.
#include <gtest/gtest.h>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_TRUETYPE_TABLES_H
#include <hb.h>

#include <algorithm>
#include <cmath>

#include "meshtext/rich_text.h"
#include "meshtext/text.h"
#include "support/fonts.h"
#include "support/layout_fonts.h"

namespace meshtext {
namespace {

namespace fonts = test::fonts;

struct HbGlyph {
  uint32_t id;
  double x, y, advance;  // em, pen from 0
  uint32_t cluster;
};

// HarfBuzz on `text` as one buffer (direction, script guessed), positions in em.
// HarfBuzz's glyphs of `text` (its default features; without optional ligatures, liga and
// clig off, when `ligatures` is false).
std::vector<HbGlyph> harfbuzz(const ShapingFont& f, std::string_view text, double scale = 1, bool ligatures = true) {
  hb_buffer_t* buf = hb_buffer_create();
  hb_buffer_add_utf8(buf, text.data(), int(text.size()), 0, int(text.size()));
  hb_buffer_guess_segment_properties(buf);
  hb_feature_t off[2];
  hb_feature_from_string("-liga", -1, &off[0]);
  hb_feature_from_string("-clig", -1, &off[1]);
  hb_shape(f.font, buf, ligatures ? nullptr : off, ligatures ? 0 : 2);
  unsigned n = 0;
  const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buf, &n);
  const hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(buf, &n);
  std::vector<HbGlyph> out;
  double pen = 0;
  const double em = scale / f.unitsPerEm;
  for (unsigned i = 0; i < n; ++i) {
    out.push_back({info[i].codepoint, pen + pos[i].x_offset * em, pos[i].y_offset * em, pos[i].x_advance * em,
                   info[i].cluster});
    pen += pos[i].x_advance * em;
  }
  hb_buffer_destroy(buf);
  return out;
}

TextLayout rich(std::span<const std::span<const LayoutFont>> chains, std::span<const LayoutSpan> spans,
                std::string_view text, const LayoutOptions& o = {}) {
  TextLayout l;
  layoutRichParagraphs(chains, spans, text, o, l);
  return l;
}

uint32_t nominal(const ShapingFont& f, uint32_t cp) {
  hb_codepoint_t g = 0;
  hb_font_get_nominal_glyph(f.font, cp, &g);
  return g;
}

// A span on every byte of `text`, all of chain 0 at scale 1: what spans of colour alone give.
std::vector<LayoutSpan> everyByte(std::string_view text) {
  std::vector<LayoutSpan> s;
  for (uint32_t b = 0; b < text.size(); ++b) s.push_back({b, b + 1, 0, 1});
  return s;
}

TEST(RichLayout, SpansOfOneFontShapeLikeHarfBuzzOnTheWholeString) {
  test::LayoutFonts c;
  const auto chain = c.chain({fonts::kDejaVuSerif});
  ASSERT_EQ(chain.size(), 1u);
  const std::span<const LayoutFont> chains[] = {chain};
  const std::string text = "AVATAR office Wolf fjord To";
  const std::vector<HbGlyph> want = harfbuzz(*chain[0].shaping, text);
  // The test means something: HarfBuzz ligates "ffi" (fewer glyphs than characters) and kerns
  // "AV" (an advance other than the glyph's own).
  ASSERT_LT(want.size(), text.size());
  hb_position_t ownA = hb_font_get_glyph_h_advance(chain[0].shaping->font, nominal(*chain[0].shaping, 'A'));
  ASSERT_NE(want[0].advance, ownA / double(chain[0].shaping->unitsPerEm));
  const std::vector<LayoutSpan> spans = everyByte(text);
  const TextLayout got = rich(chains, spans, text);
  ASSERT_EQ(got.glyphs.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(got.glyphs[i].glyphId, want[i].id) << i;
    EXPECT_NEAR(got.glyphs[i].x, want[i].x, 1e-12) << i;
    EXPECT_NEAR(got.glyphs[i].advance, want[i].advance, 1e-12) << i;
    EXPECT_EQ(got.glyphs[i].span, want[i].cluster) << i;  // the span of the cluster's first byte
  }
}

TEST(RichLayout, AFontChangeSplitsShapingThere) {
  test::LayoutFonts c;
  const auto serif = c.chain({fonts::kDejaVuSerif});
  const auto sans = c.chain({fonts::kDejaVuSans});
  const std::span<const LayoutFont> chains[] = {serif, sans};
  const std::string text = "AVAVA";
  const LayoutSpan spans[] = {{2, 3, 1, 1}};  // the middle A in DejaVu Sans
  const TextLayout got = rich(chains, spans, text);
  std::vector<HbGlyph> want = harfbuzz(*serif[0].shaping, "AV");
  for (HbGlyph g : harfbuzz(*sans[0].shaping, "A")) want.push_back(g);
  for (HbGlyph g : harfbuzz(*serif[0].shaping, "VA")) want.push_back(g);
  ASSERT_EQ(got.glyphs.size(), 5u);
  double pen = 0;
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(got.glyphs[i].glyphId, want[i].id) << i;
    EXPECT_EQ(got.glyphs[i].chain, i == 2 ? 1u : 0u) << i;
    EXPECT_NEAR(got.glyphs[i].x, pen, 1e-12) << i;
    EXPECT_NEAR(got.glyphs[i].advance, want[i].advance, 1e-12) << i;
    pen += want[i].advance;
  }
}

TEST(RichLayout, MixedSizesShareTheBaselineAndTheLargestSetsTheLine) {
  test::LayoutFonts c;
  const auto chain = c.chain({fonts::kDejaVuSans});
  const std::span<const LayoutFont> chains[] = {chain};
  const ShapingFont& f = *chain[0].shaping;
  const std::string text = "ab big cd\nnext";
  const LayoutSpan spans[] = {{3, 6, 0, 2.5}};  // "big" at 2.5 em
  const TextLayout got = rich(chains, spans, text);
  ASSERT_EQ(got.lines.size(), 2u);
  const double em = 1.0 / f.unitsPerEm;
  for (uint32_t g = 0; g < got.lines[0].glyphCount; ++g) EXPECT_EQ(got.glyphs[g].y, 0.0) << g;
  EXPECT_NEAR(got.lines[0].ascender, 2.5 * f.ascender * em, 1e-12);
  EXPECT_NEAR(got.lines[0].descender, 2.5 * f.descender * em, 1e-12);
  EXPECT_NEAR(got.lines[1].ascender, f.ascender * em, 1e-12);
  // Baseline to baseline: the larger descender above, the gap, the next line's ascender.
  EXPECT_NEAR(got.lines[1].baselineY, -(-2.5 * f.descender + f.lineGap + f.ascender) * em, 1e-12);
  // "big" advances 2.5 times HarfBuzz's.
  const std::vector<HbGlyph> big = harfbuzz(f, "big", 2.5);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(got.glyphs[3 + k].advance, big[k].advance, 1e-12);
    EXPECT_EQ(got.glyphs[3 + k].scale, 2.5);
  }
  EXPECT_NEAR(got.height, -got.lines[1].baselineY + got.lines[0].ascender - got.lines[1].descender, 1e-12);
  EXPECT_EQ(got.ascender, got.lines[0].ascender);
}

TEST(RichLayout, LetterSpacingAndLineHeight) {
  test::LayoutFonts c;
  const auto chain = c.chain({fonts::kDejaVuSans});
  const std::span<const LayoutFont> chains[] = {chain};
  const std::string text = "office\nline";
  LayoutOptions o;
  o.letterSpacingEm = 0.1;
  o.lineHeight = 1.5;
  const LayoutSpan spans[] = {{0, 2, 0, 2}};  // "of" at 2 em: its spacing 0.2 em
  const TextLayout got = rich(chains, spans, text, o);
  std::vector<HbGlyph> want = harfbuzz(*chain[0].shaping, "of", 2, false);
  for (HbGlyph g : harfbuzz(*chain[0].shaping, "fice", 1, false)) want.push_back(g);
  ASSERT_EQ(got.lines.size(), 2u);
  ASSERT_EQ(got.lines[0].glyphCount, want.size());
  double pen = 0;
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_NEAR(got.glyphs[i].x, pen, 1e-12) << i;
    pen += want[i].advance + (i < 2 ? 0.2 : 0.1);  // one spacing per cluster
  }
  const ShapingFont& f = *chain[0].shaping;
  const double natural = (-2 * f.descender + f.lineGap + f.ascender) / double(f.unitsPerEm);
  EXPECT_NEAR(got.lines[1].baselineY, -1.5 * natural, 1e-12);
  // Without spans the plain layout's line advance, times 1.5.
  TextLayout plain;
  layoutRichParagraphs(chains, {}, "a\nb\nc", o, plain);
  EXPECT_NEAR(plain.lines[2].baselineY, -2 * 1.5 * plain.lineAdvance, 1e-12);
}

// Letter spacing turns optional ligatures off (CSS Text 3: the spacing would fall inside them):
// DejaVu Sans' "ffi" is one glyph without spacing and three with it; Arabic lam-alef, a required
// ligature, stays one glyph.
TEST(RichLayout, LetterSpacingDropsOptionalLigaturesOnly) {
  test::LayoutFonts c;
  const auto sans = c.chain({fonts::kDejaVuSans}), arabic = c.chain({fonts::kNotoSansArabic});
  const std::span<const LayoutFont> chains[] = {sans};
  LayoutOptions spaced;
  spaced.letterSpacingEm = 0.1;
  const TextLayout tight = rich(chains, {}, "office"), wide = rich(chains, {}, "office", spaced);
  EXPECT_EQ(tight.glyphs.size(), harfbuzz(*sans[0].shaping, "office").size());
  EXPECT_EQ(tight.glyphs.size(), 4u) << "o, ffi, c, e";
  const std::vector<HbGlyph> want = harfbuzz(*sans[0].shaping, "office", 1, false);
  ASSERT_EQ(wide.glyphs.size(), 6u) << "every letter a glyph of its own";
  double pen = 0;
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(wide.glyphs[i].glyphId, want[i].id) << i;
    EXPECT_NEAR(wide.glyphs[i].x, pen, 1e-12) << i;
    pen += want[i].advance + 0.1;
  }
  const std::span<const LayoutFont> arabicChains[] = {arabic};
  const std::string lamAlef = "\u0644\u0627";
  EXPECT_EQ(rich(arabicChains, {}, lamAlef).glyphs.size(), 1u);
  EXPECT_EQ(rich(arabicChains, {}, lamAlef, spaced).glyphs.size(), 1u) << "a required ligature stays";
}

// The glyphs of the last line, visual order.
std::vector<GlyphPlacement> lastLine(const TextLayout& l) {
  const LayoutLine& L = l.lines.back();
  return {l.glyphs.begin() + L.firstGlyph, l.glyphs.begin() + L.firstGlyph + L.glyphCount};
}

TEST(RichLayout, MaxLinesWithAnEllipsisAtTheParagraphsEnd) {
  test::LayoutFonts c;
  const auto sans = c.chain({fonts::kDejaVuSans});
  const std::span<const LayoutFont> chains[] = {sans};
  LayoutOptions o;
  o.wrapWidthEm = 6;
  o.maxLines = 2;
  o.ellipsis = true;
  const std::string text = "the quick brown fox jumps over the lazy dog and more";
  const TextLayout got = rich(chains, {}, text, o);
  ASSERT_EQ(got.lines.size(), 2u);
  EXPECT_TRUE(got.truncated);
  const std::vector<GlyphPlacement> last = lastLine(got);
  ASSERT_FALSE(last.empty());
  const GlyphPlacement& e = last.back();  // left to right: the ellipsis is rightmost
  EXPECT_TRUE(e.ellipsis);
  EXPECT_EQ(e.glyphId, nominal(*sans[0].shaping, 0x2026));
  EXPECT_LE(got.lines[1].width, o.wrapWidthEm + 1e-12);
  EXPECT_NEAR(e.x + e.advance, got.lines[1].width, 1e-12);
  EXPECT_EQ(e.byte, got.lines[1].byteEnd);
  EXPECT_NE(text[got.lines[1].byteEnd - 1], ' ');  // trailing spaces went before the ellipsis
  // Without the ellipsis: the lines as wrapped, cut.
  o.ellipsis = false;
  const TextLayout cut = rich(chains, {}, text, o);
  ASSERT_EQ(cut.lines.size(), 2u);
  EXPECT_TRUE(cut.truncated);
  for (const GlyphPlacement& g : cut.glyphs) EXPECT_FALSE(g.ellipsis);
  // Text that fits is not truncated.
  o.maxLines = 20;
  EXPECT_FALSE(rich(chains, {}, text, o).truncated);
}

TEST(RichLayout, EllipsisOfARightToLeftParagraphIsLeftmostAndFallsBackToDots) {
  test::LayoutFonts c;
  const auto arabic = c.chain({fonts::kNotoSansArabic});  // has '.', not U+2026
  ASSERT_EQ(nominal(*arabic[0].shaping, 0x2026), 0u);
  const std::span<const LayoutFont> chains[] = {arabic};
  const std::string word = "\xd9\x85\xd8\xb1\xd8\xad\xd8\xa8\xd8\xa7";  // marhaba
  const std::string text = word + " " + word + " " + word + " " + word;
  LayoutOptions o;
  o.wrapWidthEm = 4;
  o.maxLines = 1;
  o.ellipsis = true;
  const TextLayout got = rich(chains, {}, text, o);
  ASSERT_EQ(got.lines.size(), 1u);
  const std::vector<GlyphPlacement> line = lastLine(got);
  ASSERT_GE(line.size(), 3u);
  const uint32_t dot = nominal(*arabic[0].shaping, '.');
  for (int k = 0; k < 3; ++k) {  // "..." leftmost, the paragraph's end
    EXPECT_TRUE(line[k].ellipsis) << k;
    EXPECT_EQ(line[k].glyphId, dot) << k;
    EXPECT_TRUE(line[k].rtl) << k;
  }
  EXPECT_NEAR(line[0].x, 0, 1e-12);
  for (size_t k = 3; k < line.size(); ++k) EXPECT_FALSE(line[k].ellipsis);
}

TEST(RichLayout, InlineObjectsWrapAndFollowBidi) {
  test::LayoutFonts c;
  const auto chain = c.chain({fonts::kDejaVuSans});
  const std::span<const LayoutFont> chains[] = {chain};
  const std::string obj = "\xEF\xBF\xBC";
  // Left to right, wrapped: the object moves to the second line like a word.
  {
    const std::string text = "word word " + obj + " end";
    const LayoutSpan spans[] = {{10, 13, 0, 1, 1.5, 0.8}};
    LayoutOptions o;
    const TextLayout one = rich(chains, spans, text, o);
    ASSERT_EQ(one.lines.size(), 1u);
    const auto it = std::find_if(one.glyphs.begin(), one.glyphs.end(), [](auto& g) { return g.icon; });
    ASSERT_NE(it, one.glyphs.end());
    EXPECT_EQ(it->advance, 1.5);
    EXPECT_EQ(it->byte, 10u);
    EXPECT_NEAR(it->x,
                harfbuzz(*chain[0].shaping, "word word ").back().x +
                    harfbuzz(*chain[0].shaping, "word word ").back().advance,
                1e-12);
    EXPECT_NEAR(one.lines[0].ascender, std::max(0.8, chain[0].shaping->ascender / 2048.0), 1e-12);
    o.wrapWidthEm = it->x + 0.5;  // the object no longer fits on line one
    const TextLayout two = rich(chains, spans, text, o);
    ASSERT_EQ(two.lines.size(), 2u);
    const GlyphPlacement& first = two.glyphs[two.lines[1].firstGlyph];
    EXPECT_TRUE(first.icon);
    EXPECT_EQ(first.x, 0.0);
  }
  // Right to left: between two Hebrew words the object is right to left too, visually between them.
  {
    const std::string hebrew = "\xd7\xa9\xd7\x9c\xd7\x95\xd7\x9d";  // 8 bytes
    const std::string text = hebrew + " " + obj + " " + hebrew;
    const LayoutSpan spans[] = {{9, 12, 0, 1, 1.0, 0.7}};
    const TextLayout l = rich(chains, spans, text);
    const auto it = std::find_if(l.glyphs.begin(), l.glyphs.end(), [](auto& g) { return g.icon; });
    ASSERT_NE(it, l.glyphs.end());
    EXPECT_TRUE(it->rtl);
    double firstWordLeft = 1e9, secondWordRight = -1e9;
    for (const GlyphPlacement& g : l.glyphs) {
      if (g.icon) continue;
      if (g.byte < 8) firstWordLeft = std::min(firstWordLeft, g.x);
      if (g.byte >= 13) secondWordRight = std::max(secondWordRight, g.x + g.advance);
    }
    EXPECT_LT(secondWordRight, it->x);              // the second word is left of it
    EXPECT_LT(it->x + it->advance, firstWordLeft);  // the first word right of it
  }
}

TEST(RichLayout, PlainLayoutIsTheSameWithAndWithoutTheRichEntryPoint) {
  test::LayoutFonts c;
  const auto chain = c.chain({fonts::kDejaVuSans});
  const std::span<const LayoutFont> chains[] = {chain};
  const std::string text = "Plain text, wrapped\nover lines";
  LayoutOptions o;
  o.wrapWidthEm = 4;
  TextLayout a, b;
  layoutParagraphs(chain, text, o, a);
  layoutRichParagraphs(chains, {}, text, o, b);
  ASSERT_EQ(a.glyphs.size(), b.glyphs.size());
  for (size_t i = 0; i < a.glyphs.size(); ++i) EXPECT_EQ(a.glyphs[i].x, b.glyphs[i].x);
  for (size_t l = 0; l < a.lines.size(); ++l) EXPECT_EQ(a.lines[l].baselineY, -double(l) * a.lineAdvance);
}

// ---- Checking spans -----------------------------------------------------------------------

TEST(CheckSpans, EveryProblemWithItsByteAndARepair) {
  const std::string text = "abc \xC3\xA9t\xC3\xA9";  // "abc été": é at 4..5 and 7..8
  std::vector<TextSpan> spans(8);
  spans[0] = {.begin = 2, .end = 2};                     // no text
  spans[1] = {.begin = 1, .end = 40};                    // past the end
  spans[2] = {.begin = 5, .end = 9};                     // begins inside é
  spans[3] = {.begin = 0, .end = 2};                     // fine (first by begin)
  spans[4] = {.begin = 1, .end = 3};                     // overlaps [0, 2)
  spans[5] = {.begin = 0, .end = 1, .font = FontId{7}};  // bad font, and inside [0, 2)
  spans[6] = {.begin = 8, .end = 9, .size = -3};         // inside é; bad size
  spans[7] = {.begin = 3, .end = 4, .sizeScale = NAN};
  std::vector<CheckedSpan> out;
  std::vector<SpanProblem> problems;
  checkSpans(text, spans, 2, 0, out, problems);
  auto has = [&](uint32_t span, uint32_t byte, const char* word) {
    return std::any_of(problems.begin(), problems.end(), [&](const SpanProblem& p) {
      return p.span == span && p.byte == byte && p.what.find(word) != std::string::npos;
    });
  };
  EXPECT_TRUE(has(0, 2, "no text"));
  EXPECT_TRUE(has(1, 1, "past"));
  EXPECT_TRUE(has(2, 5, "inside a UTF-8 sequence"));
  EXPECT_TRUE(has(5, 0, "font 7"));
  EXPECT_TRUE(has(6, 8, "inside a UTF-8 sequence"));
  EXPECT_TRUE(has(7, 3, "size"));
  EXPECT_TRUE(has(4, 1, "overlap"));
  for (const SpanProblem& p : problems) EXPECT_FALSE(p.what.empty());
  // What is left: sorted, disjoint, on boundaries, inside the string.
  uint32_t end = 0;
  for (const CheckedSpan& c : out) {
    EXPECT_GE(c.span.begin, end);
    EXPECT_LT(c.span.begin, c.span.end);
    EXPECT_LE(c.span.end, text.size());
    EXPECT_NE(static_cast<unsigned char>(text[c.span.begin]) & 0xC0, 0x80);
    end = c.span.end;
  }
  EXPECT_EQ(out.front().source, 3u);  // [0, 2): the earliest begin (span 1 starts at 1)
}

// ---- Decoration metrics ----------------------------------------------------------------------

// ShapingFont's decoration metrics (HarfBuzz: post and OS/2, top edges) against FreeType's face:
// FT_FaceRec's underline_position is the stroke's centre, post.underlinePosition minus half the
// thickness (sfobjs.c, integer division); OS/2 through FT_Get_Sfnt_Table.
TEST(DecorationMetrics, MatchFreeTypesFace) {
  FT_Library lib;
  ASSERT_EQ(FT_Init_FreeType(&lib), 0);
  for (const char* path : {fonts::kDejaVuSans, fonts::kDejaVuSerif, fonts::kSourceSans3, fonts::kInterVariable}) {
    test::LayoutFonts c;
    const auto chain = c.chain({path});
    ASSERT_EQ(chain.size(), 1u);
    const ShapingFont& f = *chain[0].shaping;
    FT_Face face;
    ASSERT_EQ(FT_New_Face(lib, path, 0, &face), 0);
    EXPECT_EQ(f.underlineThickness, face->underline_thickness) << path;
    EXPECT_EQ(f.underlinePosition - f.underlineThickness / 2, face->underline_position) << path;
    const auto* os2 = static_cast<const TT_OS2*>(FT_Get_Sfnt_Table(face, FT_SFNT_OS2));
    ASSERT_NE(os2, nullptr) << path;
    EXPECT_EQ(f.strikeoutPosition, os2->yStrikeoutPosition) << path;
    EXPECT_EQ(f.strikeoutSize, os2->yStrikeoutSize) << path;
    EXPECT_LT(f.underlinePosition, 0) << path;  // below the baseline
    EXPECT_GT(f.strikeoutPosition, 0) << path;
    FT_Done_Face(face);
  }
  FT_Done_FreeType(lib);
}

// ---- Ink ------------------------------------------------------------------------------------

// The descender of 'p' crosses a band below the baseline: inkIntervals against the columns
// FreeType's rendering of the glyph covers in that band's rows.
TEST(InkIntervals, DescenderOfPMatchesFreeTypesRendering) {
  Expected<Font> font = loadFont(fonts::kDejaVuSans);
  ASSERT_TRUE(font) << font.error();
  const uint32_t gid = glyphForCodepoint(*font, 'p');
  Expected<GlyphOutline> outline = loadGlyphOutline(*font, gid);
  ASSERT_TRUE(outline) << outline.error();
  const double y0 = -300, y1 = -150;  // font units, below the baseline (DejaVu: 2048 per em)
  std::vector<std::pair<double, double>> ink;
  inkIntervals(outline->outline, y0, y1, ink);
  ASSERT_EQ(ink.size(), 1u);  // one stem

  FT_Library lib;
  ASSERT_EQ(FT_Init_FreeType(&lib), 0);
  FT_Face face;
  ASSERT_EQ(FT_New_Face(lib, fonts::kDejaVuSans, 0, &face), 0);
  ASSERT_EQ(FT_Set_Pixel_Sizes(face, 0, 512), 0);  // 4 font units a pixel
  ASSERT_EQ(FT_Load_Glyph(face, gid, FT_LOAD_NO_HINTING | FT_LOAD_RENDER), 0);
  const FT_Bitmap& bm = face->glyph->bitmap;
  const double unitsPerPx = 2048.0 / 512;
  double lo = 1e9, hi = -1e9;
  for (unsigned r = 0; r < bm.rows; ++r) {
    const double y = (face->glyph->bitmap_top - (r + 0.5)) * unitsPerPx;
    if (y < y0 + unitsPerPx || y > y1 - unitsPerPx) continue;
    for (unsigned x = 0; x < bm.width; ++x)
      if (bm.buffer[r * bm.pitch + x] >= 128) {
        lo = std::min(lo, (face->glyph->bitmap_left + x + 0.5) * unitsPerPx);
        hi = std::max(hi, (face->glyph->bitmap_left + x + 0.5) * unitsPerPx);
      }
  }
  FT_Done_Face(face);
  FT_Done_FreeType(lib);
  ASSERT_LT(lo, hi);
  EXPECT_NEAR(ink[0].first, lo, unitsPerPx);
  EXPECT_NEAR(ink[0].second, hi, unitsPerPx);
  // Above the x-height nothing of 'p' is there.
  inkIntervals(outline->outline, 1300, 1400, ink);
  EXPECT_TRUE(ink.empty());
}

}  // namespace
}  // namespace meshtext
