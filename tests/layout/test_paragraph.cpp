// Paragraph layout, field by field: every field of TextLayout (lines, glyphs, metrics) for
// varied paragraphs (wrapping, alignment, bidi, fallback fonts, several paragraphs, a long
// one) against text goldens in tests/golden/layout/, written by the layout as it stood before
// line breaking was made linear and kept since (MESHTEXT_UPDATE_GOLDENS=1 rewrites them).
// Independent of the goldens: each wrapped line of a Latin paragraph equals that line's text
// laid out alone, and every line holds exactly the glyphs of its byte range.
#include <gtest/gtest.h>

#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "meshtext/text.h"
#include "support/fonts.h"
#include "support/layout_fonts.h"

namespace meshtext {
namespace {

namespace fonts = test::fonts;

using Chains = test::LayoutFonts;

// %.17g: a double printed so that it reads back as the same double.
std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// Every field of the layout, one line per line and per glyph.
std::string describe(const TextLayout& l) {
  std::string s = "layout width=" + num(l.width) + " height=" + num(l.height) + " ascender=" + num(l.ascender) +
                  " descender=" + num(l.descender) + " lineAdvance=" + num(l.lineAdvance) + "\n";
  for (const LayoutLine& L : l.lines) {
    s += "line first=" + std::to_string(L.firstGlyph) + " count=" + std::to_string(L.glyphCount) + " x=" + num(L.x) +
         " width=" + num(L.width) + " baseline=" + num(L.baselineY) + " bytes=" + std::to_string(L.byteBegin) + ".." +
         std::to_string(L.byteEnd) + "\n";
    for (uint32_t g = L.firstGlyph; g < L.firstGlyph + L.glyphCount && g < l.glyphs.size(); ++g) {
      const GlyphPlacement& p = l.glyphs[g];
      s += " glyph font=" + std::to_string(p.font) + " id=" + std::to_string(p.glyphId) + " x=" + num(p.x) +
           " y=" + num(p.y) + " advance=" + num(p.advance) + " byte=" + std::to_string(p.byte) +
           (p.rtl ? " rtl\n" : "\n");
    }
  }
  return s;
}

// FNV-1a, 64 bits: the golden of a layout too long to keep in full.
uint64_t fnv1a(const std::string& s) {
  uint64_t h = 14695981039346656037ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

void checkGolden(const std::string& name, const std::string& got) {
  const std::string path = std::string(MESHTEXT_SOURCE_DIR) + "/tests/golden/layout/" + name + ".txt";
  if (std::getenv("MESHTEXT_UPDATE_GOLDENS")) {
    std::ofstream(path) << got;
    return;
  }
  std::ifstream in(path);
  ASSERT_TRUE(in) << "no golden " << path << " (MESHTEXT_UPDATE_GOLDENS=1 writes it)";
  std::stringstream want;
  want << in.rdbuf();
  EXPECT_EQ(got, want.str()) << "golden " << path;
}

TextLayout layout(std::span<const LayoutFont> chain, std::string_view text, double wrapEm, TextAlign align) {
  TextLayout l;
  LayoutOptions o;
  o.wrapWidthEm = wrapEm;
  o.align = align;
  layoutParagraphs(chain, text, o, l);
  return l;
}

// Prose-like text of about `bytes` bytes: words of a fixed list in a fixed pseudo-random
// order (a linear congruential generator), commas and full stops, one paragraph.
std::string prose(size_t bytes) {
  static const char* const kWords[] = {"the",   "quick", "brown",  "fox",    "jumps", "over",       "lazy",
                                       "dog",   "while", "an",     "old",    "clock", "ticks",      "quietly",
                                       "in",    "a",     "corner", "of",     "room",  "AVATAR",     "office",
                                       "fjord", "Wolf",  "1984",   "rhythm", "sky",   "wavelength", "yes"};
  std::string s;
  uint32_t x = 12345;
  while (s.size() < bytes) {
    x = x * 1664525u + 1013904223u;
    s += kWords[(x >> 8) % (sizeof kWords / sizeof *kWords)];
    s += (x >> 20) % 11 == 0 ? ". " : (x >> 20) % 7 == 0 ? ", " : " ";
  }
  s.resize(bytes);
  return s;
}

const char kHebrew[] = "\xd7\xa9\xd7\x9c\xd7\x95\xd7\x9d";                                              // shalom
const char kArabic[] = "\xd9\x85\xd8\xb1\xd8\xad\xd8\xa8\xd8\xa7";                                      // marhaba
const char kCjk[] = "\xe6\x97\xa5\xe6\x9c\xac\xe8\xaa\x9e\xe3\x81\xae\xe3\x83\x86";                     // nihongo no te
const char kDevanagari[] = "\xe0\xa4\xa8\xe0\xa4\xae\xe0\xa4\xb8\xe0\xa5\x8d\xe0\xa4\xa4\xe0\xa5\x87";  // namaste

TEST(LayoutGoldens, LatinWrappedInEveryAlignment) {
  Chains c;
  const auto chain = c.chain({fonts::kDejaVuSans});
  ASSERT_EQ(chain.size(), 1u);
  const std::string text = prose(600);
  checkGolden("latin_left", describe(layout(chain, text, 12, TextAlign::Left)));
  checkGolden("latin_center", describe(layout(chain, text, 12, TextAlign::Center)));
  checkGolden("latin_right", describe(layout(chain, text, 12, TextAlign::Right)));
  // Too narrow for some words: a word wider than the line stays whole on its own line.
  checkGolden("latin_narrow", describe(layout(chain, text.substr(0, 200), 1.5, TextAlign::Left)));
}

TEST(LayoutGoldens, BidiWithFallbackWrapped) {
  Chains c;
  const auto chain = c.chain({fonts::kDejaVuSerif, fonts::kNotoSansArabic});
  ASSERT_EQ(chain.size(), 2u);
  const std::string text = std::string("In 2024 the sign read ") + kArabic + " " + kArabic + " (" + kHebrew +
                           " 123) and then " + kHebrew + ", " + kHebrew + " " + kArabic + " 45.6% done; " + kArabic +
                           " " + kArabic + " [" + kHebrew + "] end.";
  checkGolden("bidi_left", describe(layout(chain, text, 7, TextAlign::Left)));
  checkGolden("bidi_right", describe(layout(chain, text, 9, TextAlign::Right)));
  // A paragraph that starts right to left (UAX #9 P2: its first strong character).
  checkGolden("bidi_rtl_first",
              describe(layout(chain, std::string(kArabic) + " abc " + kHebrew + " " + kArabic + " def ghi " + kArabic,
                              6, TextAlign::Center)));
}

TEST(LayoutGoldens, SeveralFontsAndParagraphs) {
  Chains c;
  const auto chain = c.chain({fonts::kDejaVuSerif, fonts::kNotoSansCjk, fonts::kNotoSansDevanagari});
  ASSERT_EQ(chain.size(), 3u);
  const std::string text = std::string("Serif ") + kCjk + kCjk + " and " + kDevanagari + " " + kDevanagari +
                           " office\n\n  indented line with trailing spaces   \n" + kCjk + kCjk + kCjk + kCjk +
                           "\nlast \xF0\x9F\x98\x80 line\xFF end\n";
  checkGolden("fonts_center", describe(layout(chain, text, 8, TextAlign::Center)));
  checkGolden("fonts_unwrapped_right", describe(layout(chain, text, 0, TextAlign::Right)));
}

// A paragraph of 20,000 bytes wrapped at 380 px in 16 px (23.75 em): a few hundred lines,
// kept as a hash of its full description and its counts.
TEST(LayoutGoldens, LongParagraph) {
  Chains c;
  const auto chain = c.chain({fonts::kDejaVuSans});
  ASSERT_EQ(chain.size(), 1u);
  const TextLayout l = layout(chain, prose(20000), 380.0 / 16.0, TextAlign::Left);
  char b[96];
  std::snprintf(b, sizeof b, "lines=%zu glyphs=%zu fnv1a=%016" PRIx64 "\n", l.lines.size(), l.glyphs.size(),
                fnv1a(describe(l)));
  checkGolden("long_paragraph", b);
}

// Not from the goldens: a wrapped Latin line is its own text laid out alone (it breaks after
// spaces, so shaping sees the same context), and each line holds the glyphs of its bytes.
TEST(LayoutLines, EachLineIsItsTextLaidOutAlone) {
  Chains c;
  const auto chain = c.chain({fonts::kDejaVuSans});
  ASSERT_EQ(chain.size(), 1u);
  const std::string text = prose(6000);
  const TextLayout l = layout(chain, text, 380.0 / 16.0, TextAlign::Left);
  ASSERT_GT(l.lines.size(), 20u);
  uint32_t glyphs = 0;
  for (size_t i = 0; i < l.lines.size(); ++i) {
    const LayoutLine& L = l.lines[i];
    EXPECT_EQ(L.firstGlyph, glyphs) << "line " << i;
    glyphs += L.glyphCount;
    EXPECT_LE(L.width, 380.0 / 16.0 + 1e-9) << "line " << i;
    EXPECT_DOUBLE_EQ(L.baselineY, -double(i) * l.lineAdvance);
    if (i + 1 < l.lines.size()) {
      EXPECT_EQ(L.byteEnd, l.lines[i + 1].byteBegin);
    }
    const TextLayout alone =
        layout(chain, std::string_view(text).substr(L.byteBegin, L.byteEnd - L.byteBegin), 0, TextAlign::Left);
    ASSERT_EQ(alone.lines.size(), 1u);
    ASSERT_EQ(alone.glyphs.size(), L.glyphCount) << "line " << i;
    EXPECT_DOUBLE_EQ(alone.lines[0].width, L.width) << "line " << i;
    for (uint32_t g = 0; g < L.glyphCount; ++g) {
      const GlyphPlacement &a = alone.glyphs[g], &p = l.glyphs[L.firstGlyph + g];
      EXPECT_EQ(a.glyphId, p.glyphId);
      EXPECT_EQ(a.byte + L.byteBegin, p.byte);
      EXPECT_NEAR(a.x, p.x, 1e-9);
      EXPECT_DOUBLE_EQ(a.y + L.baselineY, p.y);
      EXPECT_DOUBLE_EQ(a.advance, p.advance);
    }
  }
  EXPECT_EQ(glyphs, l.glyphs.size());
  EXPECT_EQ(l.lines.back().byteEnd, text.size());
}

}  // namespace
}  // namespace meshtext
