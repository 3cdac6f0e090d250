// Colour glyphs: OpenType COLR version 0 layers and CPAL palettes (OpenType 1.9, "COLR — Color
// Table" and "CPAL — Color Palette Table"), read through HarfBuzz's hb-ot-color API.
//
// COLRv0: a base glyph record names a run of layer records; each layer is (glyph id, palette
// entry index), drawn in order, bottom first, index 0xFFFF meaning the text colour. HarfBuzz
// sanitizes the table as a whole (a truncated table reads as none: hb_ot_color_has_layers is
// false) but hands layer records back as stored, so glyph ids and palette indices are checked
// here against maxp's glyph count and the palette's size. The header check below only serves
// the warning: it says which part of a table HarfBuzz refused runs past the table's end.
#include <string>

#include <hb-ot.h>
#include <hb.h>

#include "glyph/stages.h"

namespace meshtext {

namespace {

struct HbFace {
  hb_blob_t* blob = nullptr;
  hb_face_t* face = nullptr;
  ~HbFace() {
    hb_face_destroy(face);
    hb_blob_destroy(blob);
  }
};

uint32_t be16(const uint8_t* p) { return uint32_t(p[0]) << 8 | p[1]; }
uint32_t be32(const uint8_t* p) { return be16(p) << 16 | be16(p + 2); }

// Why a COLR table of `size` bytes that HarfBuzz refused is unusable, from its v0 header:
// version u16, numBaseGlyphRecords u16, baseGlyphRecordsOffset Offset32, layerRecordsOffset
// Offset32, numLayerRecords u16; base records 6 bytes, layer records 4.
std::string colrHeaderProblem(const uint8_t* d, size_t size) {
  if (size < 14) return "the table has " + std::to_string(size) + " bytes, fewer than its 14-byte header";
  const uint64_t baseEnd = uint64_t(be32(d + 4)) + 6ull * be16(d + 2);
  const uint64_t layerEnd = uint64_t(be32(d + 8)) + 4ull * be16(d + 12);
  if (baseEnd > size)
    return std::to_string(be16(d + 2)) + " base glyph records from byte " + std::to_string(be32(d + 4)) +
           " end at byte " + std::to_string(baseEnd) + ", past the table's " + std::to_string(size) + " bytes";
  if (layerEnd > size)
    return std::to_string(be16(d + 12)) + " layer records from byte " + std::to_string(be32(d + 8)) + " end at byte " +
           std::to_string(layerEnd) + ", past the table's " + std::to_string(size) + " bytes";
  return "a base glyph's layers lie outside its layer records, or a version 1 part is malformed";
}

// The table's version, or -1 when it has no COLR table (size 0 when absent).
int colrVersion(hb_face_t* face, size_t& size, std::string& problem) {
  hb_blob_t* blob = hb_face_reference_table(face, HB_TAG('C', 'O', 'L', 'R'));
  unsigned length = 0;
  const uint8_t* d = reinterpret_cast<const uint8_t*>(hb_blob_get_data(blob, &length));
  size = length;
  const int version = length >= 2 ? int(be16(d)) : length > 0 ? 0 : -1;
  if (length > 0) problem = colrHeaderProblem(d, length);
  hb_blob_destroy(blob);
  return version;
}

void readPalette(hb_face_t* face, const std::string& name, uint32_t wanted, ColorGlyphs& out) {
  const unsigned palettes = hb_ot_color_palette_get_count(face);
  out.paletteIndex = wanted;
  if (wanted >= palettes && palettes > 0) {
    out.warnings.push_back(name + ": CPAL has " + std::to_string(palettes) + " palettes, no palette " +
                           std::to_string(wanted) + "; palette 0 used");
    out.paletteIndex = 0;
  }
  unsigned count = hb_ot_color_palette_get_colors(face, out.paletteIndex, 0, nullptr, nullptr);
  std::vector<hb_color_t> colors(count);
  hb_ot_color_palette_get_colors(face, out.paletteIndex, 0, &count, colors.data());
  for (unsigned i = 0; i < count; ++i)
    out.palette.push_back({hb_color_get_red(colors[i]) / 255.0f, hb_color_get_green(colors[i]) / 255.0f,
                           hb_color_get_blue(colors[i]) / 255.0f, hb_color_get_alpha(colors[i]) / 255.0f});
}

// The layers of base glyph `g`, checked; false (and a warning) when one is out of range.
bool readLayers(hb_face_t* face, const std::string& name, uint32_t g, uint32_t glyphCount,
                std::vector<hb_ot_color_layer_t>& layers, const ColorGlyphs& out, std::vector<std::string>& warnings) {
  unsigned count = hb_ot_color_glyph_get_layers(face, g, 0, nullptr, nullptr);
  layers.resize(count);
  hb_ot_color_glyph_get_layers(face, g, 0, &count, layers.data());
  layers.resize(count);
  for (unsigned k = 0; k < count; ++k) {
    const std::string where = name + ": COLR base glyph " + std::to_string(g) + ", layer " + std::to_string(k);
    if (layers[k].glyph >= glyphCount) {
      warnings.push_back(where + " names glyph " + std::to_string(layers[k].glyph) + " (the font has " +
                         std::to_string(glyphCount) + " glyphs); the glyph is drawn from its outline");
      return false;
    }
    if (layers[k].color_index != kForegroundColor && layers[k].color_index >= out.palette.size()) {
      warnings.push_back(where + " names colour " + std::to_string(layers[k].color_index) + " (palette " +
                         std::to_string(out.paletteIndex) + " has " + std::to_string(out.palette.size()) +
                         " colours); the glyph is drawn from its outline");
      return false;
    }
  }
  return true;
}

// One warning per font for the colour formats that are not drawn.
void noteUndrawnFormats(hb_face_t* face, const std::string& name, int version, ColorGlyphs& out) {
  if (version >= 1)
    out.warnings.push_back(name + ": COLR version " + std::to_string(version) +
                           " paint graphs are not drawn (its version 0 layers are); those glyphs show their outline");
  if (hb_ot_color_has_png(face))
    out.warnings.push_back(name + ": bitmap colour glyphs (CBDT/sbix) are not drawn; those glyphs show their "
                                  "outline, or .notdef where they have none");
  if (hb_ot_color_has_svg(face))
    out.warnings.push_back(name + ": SVG colour glyphs are not drawn; those glyphs show their outline");
}

}  // namespace

ColorGlyphs readColorGlyphs(const Font& font) {
  ColorGlyphs out;
  const std::span<const uint8_t> bytes = fontBytes(font);
  HbFace hb;
  hb.blob = hb_blob_create(reinterpret_cast<const char*>(bytes.data()), unsigned(bytes.size()), HB_MEMORY_MODE_READONLY,
                           nullptr, nullptr);
  hb.face = hb_face_create(hb.blob, detail::fontOptions(font).faceIndex);
  size_t colrSize = 0;
  std::string problem;
  const int version = colrVersion(hb.face, colrSize, problem);
  noteUndrawnFormats(hb.face, font.name, version, out);
  if (version < 0) return out;
  if (!hb_ot_color_has_layers(hb.face)) {
    if (version <= 1)
      out.warnings.push_back(font.name + ": COLR table (" + std::to_string(colrSize) +
                             " bytes) cannot be read: " + problem + "; its glyphs are drawn from their outlines");
    return out;
  }
  readPalette(hb.face, font.name, detail::fontOptions(font).palette, out);
  std::vector<hb_ot_color_layer_t> layers;
  std::vector<std::string> bad;  // the first kMaxLayerWarnings are kept, the rest counted
  constexpr size_t kMaxLayerWarnings = 16;
  out.layerStart.assign(font.glyphCount + 1, 0);
  for (uint32_t g = 0; g < font.glyphCount; ++g) {
    out.layerStart[g] = uint32_t(out.layers.size());
    if (!readLayers(hb.face, font.name, g, font.glyphCount, layers, out, bad)) continue;
    for (const hb_ot_color_layer_t& l : layers) out.layers.push_back({l.glyph, uint16_t(l.color_index)});
  }
  out.layerStart[font.glyphCount] = uint32_t(out.layers.size());
  for (size_t i = 0; i < bad.size() && i < kMaxLayerWarnings; ++i) out.warnings.push_back(bad[i]);
  if (bad.size() > kMaxLayerWarnings)
    out.warnings.push_back(font.name + ": " + std::to_string(bad.size() - kMaxLayerWarnings) +
                           " more COLR base glyphs with layers out of range, drawn from their outlines");
  if (out.layers.empty()) out.layerStart.clear();
  return out;
}

}  // namespace meshtext
