// Colour test fonts: COLR v0 and CPAL v0 tables added to an sfnt (meshtext/colr_font.h).
//
// OpenType 1.9: "The OpenType font file" (table directory, checksums), "COLR — Color Table"
// (version 0: header, base glyph records, layer records), "CPAL — Color Palette Table"
// (version 0: header, color record indices, BGRA color records).
//
//   sfnt:  offset table (12 B) | table records (16 B each, by tag) | tables, each 4-aligned
#include "meshtext/colr_font.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "meshtext/glyph.h"

namespace meshtext {

namespace {

void put16(std::vector<uint8_t>& v, uint32_t x) {
  v.push_back(uint8_t(x >> 8));
  v.push_back(uint8_t(x));
}
void put32(std::vector<uint8_t>& v, uint32_t x) {
  put16(v, x >> 16);
  put16(v, x & 0xFFFF);
}
void set32(std::vector<uint8_t>& v, size_t at, uint32_t x) {
  for (int k = 0; k < 4; ++k) v[at + k] = uint8_t(x >> (24 - 8 * k));
}
uint32_t get16(std::span<const uint8_t> d, size_t at) { return uint32_t(d[at]) << 8 | d[at + 1]; }
uint32_t get32(std::span<const uint8_t> d, size_t at) { return get16(d, at) << 16 | get16(d, at + 2); }

struct TableRecord {
  std::string tag;
  std::vector<uint8_t> bytes;
};

// The tables of `sfnt` by its directory; errors name the record that lies outside the file.
Expected<std::vector<TableRecord>> readTables(std::span<const uint8_t> sfnt) {
  if (sfnt.size() < 12) return Error{"sfnt: " + std::to_string(sfnt.size()) + " bytes, fewer than the offset table"};
  const uint32_t version = get32(sfnt, 0);
  if (version != 0x00010000 && version != 0x4F54544F && version != 0x74727565)
    return Error{"sfnt: not a single TrueType or OpenType font (sfntVersion " + std::to_string(version) + ")"};
  const uint32_t count = get16(sfnt, 4);
  if (12 + 16 * size_t(count) > sfnt.size())
    return Error{"sfnt: " + std::to_string(count) + " table records run past the file's end"};
  std::vector<TableRecord> tables;
  for (uint32_t i = 0; i < count; ++i) {
    const size_t r = 12 + 16 * size_t(i);
    const uint32_t offset = get32(sfnt, r + 8), length = get32(sfnt, r + 12);
    TableRecord t;
    t.tag.assign(reinterpret_cast<const char*>(&sfnt[r]), 4);
    if (uint64_t(offset) + length > sfnt.size())
      return Error{"sfnt: table '" + t.tag + "' (" + std::to_string(length) + " bytes at " + std::to_string(offset) +
                   ") runs past the file's end"};
    t.bytes.assign(sfnt.begin() + offset, sfnt.begin() + offset + length);
    tables.push_back(std::move(t));
  }
  return tables;
}

// The font of `tables`, sorted by tag, with checksums and head.checkSumAdjustment.
std::vector<uint8_t> writeSfnt(uint32_t sfntVersion, std::vector<TableRecord> tables) {
  std::sort(tables.begin(), tables.end(), [](const TableRecord& a, const TableRecord& b) { return a.tag < b.tag; });
  const uint32_t n = uint32_t(tables.size());
  uint32_t pow2 = 1, log2 = 0;
  while (pow2 * 2 <= n) pow2 *= 2, log2++;
  std::vector<uint8_t> out;
  put32(out, sfntVersion);
  put16(out, n);
  put16(out, pow2 * 16);           // searchRange
  put16(out, log2);                // entrySelector
  put16(out, n * 16 - pow2 * 16);  // rangeShift
  size_t offset = 12 + 16 * size_t(n), headAt = SIZE_MAX;
  for (TableRecord& t : tables) {
    if (t.tag == "head" && t.bytes.size() >= 12) std::fill(t.bytes.begin() + 8, t.bytes.begin() + 12, 0);
    out.insert(out.end(), t.tag.begin(), t.tag.end());
    put32(out, sfntChecksum(t.bytes));
    put32(out, uint32_t(offset));
    put32(out, uint32_t(t.bytes.size()));
    offset += (t.bytes.size() + 3) & ~size_t(3);
  }
  for (const TableRecord& t : tables) {
    if (t.tag == "head") headAt = out.size();
    out.insert(out.end(), t.bytes.begin(), t.bytes.end());
    out.resize((out.size() + 3) & ~size_t(3), 0);
  }
  if (headAt != SIZE_MAX) set32(out, headAt + 8, 0xB1B0AFBAu - sfntChecksum(out));
  return out;
}

}  // namespace

uint32_t sfntChecksum(std::span<const uint8_t> bytes) {
  uint32_t sum = 0;
  for (size_t i = 0; i < bytes.size(); i += 4) {
    uint32_t word = 0;
    for (size_t k = 0; k < 4; ++k) word = word << 8 | (i + k < bytes.size() ? bytes[i + k] : 0);
    sum += word;
  }
  return sum;
}

std::vector<uint8_t> colrTableV0(const ColrFontSpec& spec) {
  std::vector<ColrGlyphSpec> glyphs = spec.glyphs;
  std::sort(glyphs.begin(), glyphs.end(),
            [](const ColrGlyphSpec& a, const ColrGlyphSpec& b) { return a.baseGlyph < b.baseGlyph; });
  size_t layerCount = 0;
  for (const ColrGlyphSpec& g : glyphs) layerCount += g.layers.size();
  std::vector<uint8_t> t;
  put16(t, 0);                                 // version
  put16(t, uint32_t(glyphs.size()));           // numBaseGlyphRecords
  put32(t, 14);                                // baseGlyphRecordsOffset
  put32(t, uint32_t(14 + 6 * glyphs.size()));  // layerRecordsOffset
  put16(t, uint32_t(layerCount));              // numLayerRecords
  uint32_t first = 0;
  for (const ColrGlyphSpec& g : glyphs) {
    put16(t, g.baseGlyph);
    put16(t, first);
    put16(t, uint32_t(g.layers.size()));
    first += uint32_t(g.layers.size());
  }
  for (const ColrGlyphSpec& g : glyphs)
    for (const ColrLayerSpec& l : g.layers) {
      put16(t, l.glyph);
      put16(t, l.paletteIndex);
    }
  return t;
}

std::vector<uint8_t> cpalTableV0(const ColrFontSpec& spec) {
  const size_t entries = spec.palettes.empty() ? 0 : spec.palettes[0].size();
  std::vector<uint8_t> t;
  put16(t, 0);                                                                        // version
  put16(t, uint32_t(entries));                                                        // numPaletteEntries
  put16(t, uint32_t(spec.palettes.size()));                                           // numPalettes
  put16(t, uint32_t(entries * spec.palettes.size()));                                 // numColorRecords
  put32(t, uint32_t(12 + 2 * spec.palettes.size()));                                  // colorRecordsArrayOffset
  for (size_t p = 0; p < spec.palettes.size(); ++p) put16(t, uint32_t(p * entries));  // colorRecordIndices
  for (const auto& palette : spec.palettes)
    for (size_t e = 0; e < entries; ++e) {
      const std::array<uint8_t, 4> c = e < palette.size() ? palette[e] : std::array<uint8_t, 4>{0, 0, 0, 255};
      t.insert(t.end(), {c[2], c[1], c[0], c[3]});  // BGRA
    }
  return t;
}

Expected<std::vector<uint8_t>> withSfntTables(std::span<const uint8_t> sfnt, std::span<const SfntTable> added) {
  Expected<std::vector<TableRecord>> tables = readTables(sfnt);
  if (!tables) return Error{tables.error()};
  for (const SfntTable& a : added) {
    if (a.tag.size() != 4) return Error{"sfnt: table tag '" + a.tag + "' is not 4 characters"};
    std::erase_if(*tables, [&](const TableRecord& t) { return t.tag == a.tag; });
    tables->push_back({a.tag, a.bytes});
  }
  return writeSfnt(get32(sfnt, 0), std::move(*tables));
}

Expected<std::vector<uint8_t>> addColrTables(std::span<const uint8_t> sfnt, const ColrFontSpec& spec) {
  const SfntTable tables[] = {{"COLR", colrTableV0(spec)}, {"CPAL", cpalTableV0(spec)}};
  return withSfntTables(sfnt, tables);
}

Expected<TestColorFont> makeTestColorFont(const std::string& ttfPath) {
  Expected<Font> base = loadFont(ttfPath);
  if (!base) return Error{base.error()};
  std::string missing;
  auto glyph = [&](char32_t c) {
    const uint32_t g = glyphForCodepoint(*base, c);
    if (g == 0) missing += " U+" + std::to_string(uint32_t(c));
    return uint16_t(g);
  };
  constexpr uint16_t kRed = 0, kGold = 1, kBlue = 2, kGreen = 3, kText = 0xFFFF;
  TestColorFont font;
  font.spec.glyphs = {
      {glyph(U'\u2605'), {{glyph(U'\u25CF'), kBlue}, {glyph(U'\u2605'), kGold}, {glyph(U'\u2606'), kText}}},
      {glyph(U'\u2665'), {{glyph(U'\u2665'), kRed}, {glyph(U'\u2661'), kText}}},
      {glyph(U'A'), {{glyph(U'O'), kRed}, {glyph(U'A'), kText}}},
      {glyph(U'B'), {{glyph(U'B'), kGreen}, {glyph(U'I'), kBlue}}},
  };
  font.spec.palettes = {{{{220, 40, 40, 255}}, {{250, 200, 40, 255}}, {{40, 90, 220, 255}}, {{40, 180, 80, 128}}},
                        {{{40, 40, 40, 255}}, {{200, 200, 200, 255}}, {{250, 120, 20, 255}}, {{120, 40, 200, 128}}}};
  if (!missing.empty()) return Error{ttfPath + ": no glyph for" + missing};
  Expected<std::vector<uint8_t>> out = addColrTables(fontBytes(*base), font.spec);
  if (!out) return Error{out.error()};
  font.bytes = std::move(*out);
  return font;
}

Expected<std::vector<uint8_t>> readFileBytes(const std::string& path) {
  Expected<Font> font = loadFont(path);  // the font's own reader: it keeps the file's bytes
  if (!font) return Error{font.error()};
  const std::span<const uint8_t> bytes = fontBytes(*font);
  return std::vector<uint8_t>(bytes.begin(), bytes.end());
}

Status writeFileBytes(const std::string& path, std::span<const uint8_t> bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return Error{path + ": cannot create (" + std::strerror(errno) + ")"};
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  if (std::fclose(f) != 0 || !ok) return Error{path + ": write error"};
  return Ok{};
}

}  // namespace meshtext
