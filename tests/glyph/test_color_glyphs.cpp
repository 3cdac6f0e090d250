// COLRv0 colour glyphs read from a font (meshtext/glyph.h readColorGlyphs), on a colour font the
// test builds itself (meshtext/colr_font.h: DejaVu Sans with COLR and CPAL tables added):
//  - the written sfnt follows the spec's checksums, and FreeType (an independent reader: its
//    own COLR and CPAL parsers, FT_Get_Color_Glyph_Layer, FT_Palette_Select) reads back the
//    layers and colours the spec asked for;
//  - readColorGlyphs gives the same layers and palettes (palette 0 and FontOptions::palette 1);
//  - bad data (a layer glyph or colour out of range, a truncated table, a palette the font
//    lacks) is a warning naming the font, base glyph, layer and value, and those glyphs keep
//    their outlines; random bytes over the tables never give a layer out of range; nothing
//    crashes.
#include <gtest/gtest.h>

#include <cstdio>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_COLOR_H

#include "meshtext/colr_font.h"
#include "meshtext/text.h"
#include "support/fonts.h"

namespace meshtext::test {
namespace {

TestColorFont colorFont() {
  Expected<TestColorFont> f = makeTestColorFont(fonts::kDejaVuSans);
  EXPECT_TRUE(f) << f.error();
  return f ? *f : TestColorFont{};
}

uint32_t be32(const std::vector<uint8_t>& d, size_t at) {
  return uint32_t(d[at]) << 24 | uint32_t(d[at + 1]) << 16 | uint32_t(d[at + 2]) << 8 | d[at + 3];
}

bool hasWarning(const ColorGlyphs& c, const std::string& part) {
  for (const std::string& w : c.warnings)
    if (w.find(part) != std::string::npos) return true;
  return false;
}

std::string allWarnings(const ColorGlyphs& c) {
  std::string s;
  for (const std::string& w : c.warnings) s += w + "\n";
  return s;
}

ColorGlyphs colorsOf(std::vector<uint8_t> bytes, uint32_t palette = 0) {
  Expected<Font> font = loadFontFromMemory(std::move(bytes), FontOptions{0, "", palette}, "colr-test.ttf");
  EXPECT_TRUE(font) << font.error();
  return font ? readColorGlyphs(*font) : ColorGlyphs{};
}

// Table checksums, the whole-font checksum 0xB1B0AFBA, 4-byte aligned offsets, sorted tags.
TEST(ColorFont, SfntFollowsTheSpec) {
  const TestColorFont f = colorFont();
  const std::vector<uint8_t>& d = f.bytes;
  ASSERT_GT(d.size(), 12u);
  const uint32_t n = uint32_t(d[4]) << 8 | d[5];
  EXPECT_EQ(d.size() % 4, 0u);
  std::string last;
  bool colr = false, cpal = false;
  for (uint32_t i = 0; i < n; ++i) {
    const size_t r = 12 + 16 * size_t(i);
    const std::string tag(reinterpret_cast<const char*>(&d[r]), 4);
    EXPECT_LT(last, tag);
    last = tag;
    colr |= tag == "COLR", cpal |= tag == "CPAL";
    const uint32_t offset = be32(d, r + 8), length = be32(d, r + 12);
    EXPECT_EQ(offset % 4, 0u) << tag;
    ASSERT_LE(uint64_t(offset) + length, d.size()) << tag;
    std::vector<uint8_t> table(d.begin() + offset, d.begin() + offset + length);
    if (tag == "head") std::fill(table.begin() + 8, table.begin() + 12, 0);
    EXPECT_EQ(sfntChecksum(table), be32(d, r + 4)) << tag;
  }
  EXPECT_TRUE(colr && cpal);
  EXPECT_EQ(sfntChecksum(d), 0xB1B0AFBAu);
}

// FreeType's own COLR and CPAL readers give the layers and colours of the spec.
TEST(ColorFont, FreetypeReadsTheLayersBack) {
  const TestColorFont f = colorFont();
  FT_Library lib;
  ASSERT_EQ(FT_Init_FreeType(&lib), 0);
  FT_Face face;
  ASSERT_EQ(FT_New_Memory_Face(lib, f.bytes.data(), FT_Long(f.bytes.size()), 0, &face), 0);
  FT_Palette_Data pd;
  ASSERT_EQ(FT_Palette_Data_Get(face, &pd), 0);
  EXPECT_EQ(pd.num_palettes, 2);
  EXPECT_EQ(pd.num_palette_entries, 4);
  for (FT_UShort p = 0; p < 2; ++p) {
    FT_Color* colors = nullptr;
    ASSERT_EQ(FT_Palette_Select(face, p, &colors), 0);
    for (int e = 0; e < 4; ++e) {
      const auto& c = f.spec.palettes[p][e];
      EXPECT_EQ(colors[e].red, c[0]);
      EXPECT_EQ(colors[e].green, c[1]);
      EXPECT_EQ(colors[e].blue, c[2]);
      EXPECT_EQ(colors[e].alpha, c[3]);
    }
  }
  for (const ColrGlyphSpec& g : f.spec.glyphs) {
    FT_LayerIterator it{};
    FT_UInt glyph, color;
    size_t k = 0;
    while (FT_Get_Color_Glyph_Layer(face, g.baseGlyph, &glyph, &color, &it)) {
      ASSERT_LT(k, g.layers.size());
      EXPECT_EQ(glyph, g.layers[k].glyph);
      EXPECT_EQ(color, g.layers[k].paletteIndex);
      ++k;
    }
    EXPECT_EQ(k, g.layers.size()) << "base glyph " << g.baseGlyph;
  }
  FT_Done_Face(face);
  FT_Done_FreeType(lib);
}

TEST(ColorFont, LayersAndPalettesReadBack) {
  const TestColorFont f = colorFont();
  for (uint32_t palette : {0u, 1u}) {
    const ColorGlyphs c = colorsOf(f.bytes, palette);
    EXPECT_TRUE(c.warnings.empty()) << allWarnings(c);
    EXPECT_EQ(c.paletteIndex, palette);
    ASSERT_EQ(c.palette.size(), 4u);
    for (size_t e = 0; e < 4; ++e)
      for (int ch = 0; ch < 4; ++ch) EXPECT_FLOAT_EQ(c.palette[e][ch], f.spec.palettes[palette][e][ch] / 255.0f);
    size_t layers = 0;
    for (const ColrGlyphSpec& g : f.spec.glyphs) {
      const std::span<const ColorLayer> got = c.layersOf(g.baseGlyph);
      ASSERT_EQ(got.size(), g.layers.size());
      for (size_t k = 0; k < got.size(); ++k) {
        EXPECT_EQ(got[k].glyph, g.layers[k].glyph);
        EXPECT_EQ(got[k].colorIndex, g.layers[k].paletteIndex);
      }
      layers += got.size();
    }
    EXPECT_EQ(c.layers.size(), layers);  // no other glyph has layers
  }
  EXPECT_FALSE(colorsOf(*readFileBytes(fonts::kDejaVuSans)).any());
  EXPECT_TRUE(colorsOf(*readFileBytes(fonts::kDejaVuSans)).warnings.empty());
}

TEST(ColorFont, BadLayersAreReportedAndKeepTheirOutlines) {
  TestColorFont f = colorFont();
  ColrFontSpec spec = f.spec;
  spec.glyphs[1].layers[1].glyph = 60000;     // past DejaVu Sans's glyph count
  spec.glyphs[2].layers[0].paletteIndex = 9;  // past the palette's 4 entries
  Expected<std::vector<uint8_t>> bytes = addColrTables(*readFileBytes(fonts::kDejaVuSans), spec);
  ASSERT_TRUE(bytes) << bytes.error();
  const ColorGlyphs c = colorsOf(*bytes);
  EXPECT_TRUE(hasWarning(c, "colr-test.ttf: COLR base glyph " + std::to_string(spec.glyphs[1].baseGlyph) +
                                ", layer 1 names glyph 60000"))
      << allWarnings(c);
  EXPECT_TRUE(hasWarning(c, "base glyph " + std::to_string(spec.glyphs[2].baseGlyph) + ", layer 0 names colour 9"))
      << allWarnings(c);
  EXPECT_EQ(c.warnings.size(), 2u) << allWarnings(c);
  EXPECT_TRUE(c.layersOf(spec.glyphs[1].baseGlyph).empty());
  EXPECT_TRUE(c.layersOf(spec.glyphs[2].baseGlyph).empty());
  EXPECT_EQ(c.layersOf(spec.glyphs[0].baseGlyph).size(), 3u);  // the good ones stay
  EXPECT_EQ(c.layersOf(spec.glyphs[3].baseGlyph).size(), 2u);
}

TEST(ColorFont, TruncatedTableIsReported) {
  const TestColorFont f = colorFont();
  const std::vector<uint8_t> colr = colrTableV0(f.spec);
  for (size_t keep : {size_t(10), size_t(20), colr.size() - 3}) {
    const SfntTable tables[] = {{"COLR", std::vector<uint8_t>(colr.begin(), colr.begin() + keep)},
                                {"CPAL", cpalTableV0(f.spec)}};
    Expected<std::vector<uint8_t>> bytes = withSfntTables(*readFileBytes(fonts::kDejaVuSans), tables);
    ASSERT_TRUE(bytes) << bytes.error();
    const ColorGlyphs c = colorsOf(*bytes);
    EXPECT_FALSE(c.any());
    ASSERT_EQ(c.warnings.size(), 1u) << allWarnings(c);
    EXPECT_NE(c.warnings[0].find("COLR table (" + std::to_string(keep) + " bytes) cannot be read"), std::string::npos)
        << c.warnings[0];
    EXPECT_NE(c.warnings[0].find(keep < 14 ? "fewer than its 14-byte header" : "past the table's"), std::string::npos)
        << c.warnings[0];
  }
}

// Random bytes written over the COLR and CPAL tables (a fixed seed): every layer read back still
// names a glyph of the font and a colour of the palette, and every warning names the font.
TEST(ColorFont, CorruptTablesNeverGiveLayersOutOfRange) {
  const TestColorFont f = colorFont();
  const std::vector<uint8_t> base = *readFileBytes(fonts::kDejaVuSans);
  const std::vector<uint8_t> colr = colrTableV0(f.spec), cpal = cpalTableV0(f.spec);
  uint64_t state = 12345;
  auto next = [&] {  // splitmix64
    uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  };
  uint32_t withLayers = 0, withWarnings = 0;
  for (int round = 0; round < 150; ++round) {
    std::vector<uint8_t> c = colr, p = cpal;
    for (int k = 0, n = 1 + int(next() % 4); k < n; ++k) {
      std::vector<uint8_t>& t = next() % 3 == 0 ? p : c;
      t[next() % t.size()] = uint8_t(next());
    }
    const SfntTable tables[] = {{"COLR", c}, {"CPAL", p}};
    Expected<std::vector<uint8_t>> bytes = withSfntTables(base, tables);
    ASSERT_TRUE(bytes) << bytes.error();
    Expected<Font> font = loadFontFromMemory(std::move(*bytes), {}, "colr-test.ttf");
    ASSERT_TRUE(font) << font.error();
    const ColorGlyphs got = readColorGlyphs(*font);
    for (const std::string& w : got.warnings) EXPECT_EQ(w.rfind("colr-test.ttf: ", 0), 0u) << w;
    for (const ColorLayer& l : got.layers) {
      EXPECT_LT(l.glyph, font->glyphCount) << "round " << round;
      if (l.colorIndex != kForegroundColor) {
        EXPECT_LT(l.colorIndex, got.palette.size()) << "round " << round;
      }
    }
    withLayers += got.any();
    withWarnings += !got.warnings.empty();
  }
  std::printf("[colr corrupt] 150 rounds: %u with colour glyphs, %u with warnings\n", withLayers, withWarnings);
  EXPECT_GT(withWarnings, 0u);  // some corruption was found and reported
}

TEST(ColorFont, MissingPaletteFallsBackToTheFirst) {
  const ColorGlyphs c = colorsOf(colorFont().bytes, 7);
  EXPECT_TRUE(hasWarning(c, "CPAL has 2 palettes, no palette 7; palette 0 used")) << allWarnings(c);
  EXPECT_EQ(c.paletteIndex, 0u);
  EXPECT_TRUE(c.any());
}

}  // namespace
}  // namespace meshtext::test
