// Font files as bytes, for tests that take them apart: reading a file, the table directory
// (OpenType spec, "Organization of an OpenType Font"), and edits of single fields.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace meshtext::test {

std::vector<uint8_t> readFile(const std::string& path);

// Big-endian unsigned integer of `bytes` (1-4) at `at`; bytes past the end read as 0.
uint32_t readBigEndian(const std::vector<uint8_t>& b, size_t at, int bytes);

struct ByteSpan {
  size_t begin = 0, end = 0;  // [begin, end) in the file
};
// Where the parts of a font file lie: the directory (for a collection, its header and face 0's
// table directory) and face 0's tables by tag ("glyf", "CFF ", ...).
struct FontMap {
  ByteSpan directory;
  std::map<std::string, ByteSpan> tables;
};
FontMap mapFont(const std::vector<uint8_t>& bytes);

// The outline data of glyphs [0, count) of face 0: the start of glyf up to loca[count]
// (TrueType), or the CharStrings INDEX up to the end of glyph count - 1 (CFF). Empty when
// neither is found.
ByteSpan firstGlyphData(const std::vector<uint8_t>& bytes, const FontMap& map, uint32_t count);

// The font with maxp.numGlyphs set to `count`: cmap and GSUB then name glyphs past the count.
std::vector<uint8_t> withGlyphCount(std::vector<uint8_t> bytes, uint16_t count);

}  // namespace meshtext::test
