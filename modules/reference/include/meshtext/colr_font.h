// meshtext colour test fonts (reference/src/colr_font.cpp; not installed): an installed TrueType
// or OpenType font rewritten with COLR version 0 and CPAL tables added, so that tests and the
// sample have a colour font that no distribution ships. The sfnt is rebuilt per the OpenType
// specification ("The OpenType font file": table directory sorted by tag, searchRange /
// entrySelector / rangeShift, each table 4-byte aligned and zero-padded, table checksums, and
// head.checkSumAdjustment = 0xB1B0AFBA minus the checksum of the whole font).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "meshtext/engine.h"

namespace meshtext {

struct ColrLayerSpec {
  uint16_t glyph = 0;         // glyph id of the layer's outline
  uint16_t paletteIndex = 0;  // CPAL entry, or 0xFFFF: the text colour
};
struct ColrGlyphSpec {
  uint16_t baseGlyph = 0;
  std::vector<ColrLayerSpec> layers;  // bottom first
};
struct ColrFontSpec {
  std::vector<ColrGlyphSpec> glyphs;                          // any order; written sorted by base glyph
  std::vector<std::vector<std::array<uint8_t, 4>>> palettes;  // RGBA, sRGB; all of one size
};

// The tables' bytes (big-endian, per the spec's COLR v0 and CPAL v0 layouts).
std::vector<uint8_t> colrTableV0(const ColrFontSpec& spec);
std::vector<uint8_t> cpalTableV0(const ColrFontSpec& spec);

// `sfnt` (one font, not a collection) with the given tables added, or replacing tables of the
// same tag; 4-byte tags such as "COLR". Errors name what is malformed in `sfnt`.
struct SfntTable {
  std::string tag;
  std::vector<uint8_t> bytes;
};
Expected<std::vector<uint8_t>> withSfntTables(std::span<const uint8_t> sfnt, std::span<const SfntTable> tables);

// withSfntTables of the COLR and CPAL tables of `spec`.
Expected<std::vector<uint8_t>> addColrTables(std::span<const uint8_t> sfnt, const ColrFontSpec& spec);

// The sum of big-endian uint32 words of `bytes`, zero-padded to a multiple of 4 (the sfnt
// table checksum).
uint32_t sfntChecksum(std::span<const uint8_t> bytes);

// The colour test font of the tests and the sample: `ttfPath` (DejaVu Sans) with colour glyphs
// for the code points below, each layer an existing glyph of the font (found through its cmap):
//   U+2605 BLACK STAR: U+25CF circle in blue, U+2605 in gold, U+2606 WHITE STAR in the text colour
//   U+2665 BLACK HEART: U+2665 in red, U+2661 WHITE HEART in the text colour
//   'A': 'O' in red, 'A' in the text colour;   'B': 'B' in translucent green, 'I' in blue
// Palette 0: red, gold, blue, green at alpha 128; palette 1 the same entries in other colours.
struct TestColorFont {
  std::vector<uint8_t> bytes;
  ColrFontSpec spec;
};
Expected<TestColorFont> makeTestColorFont(const std::string& ttfPath);

// A font file's bytes, read by loadFont (errors are its own).
Expected<std::vector<uint8_t>> readFileBytes(const std::string& path);
// Writes `bytes` to `path` (errors name it).
Status writeFileBytes(const std::string& path, std::span<const uint8_t> bytes);

}  // namespace meshtext
