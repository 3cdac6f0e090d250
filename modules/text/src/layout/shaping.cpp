// Shaping through HarfBuzz (hb-ot): glyph ids, clusters and positions in font units.
#include <hb-ot.h>
#include <hb.h>

#include <strings.h>

#include <algorithm>
#include <vector>

#include "meshtext/layout.h"

namespace meshtext {

namespace {

// Extents (hhea / OS/2), and the post and OS/2 decoration metrics (the top edge of each
// stroke), font units, of the font's current instance.
void readMetrics(ShapingFont& f) {
  hb_font_extents_t ext{};
  hb_font_get_h_extents(f.font, &ext);
  f.ascender = ext.ascender;
  f.descender = ext.descender;
  f.lineGap = ext.line_gap;
  hb_position_t v = 0;
  hb_ot_metrics_get_position_with_fallback(f.font, HB_OT_METRICS_TAG_UNDERLINE_OFFSET, &v);
  f.underlinePosition = v;
  hb_ot_metrics_get_position_with_fallback(f.font, HB_OT_METRICS_TAG_UNDERLINE_SIZE, &v);
  f.underlineThickness = v;
  hb_ot_metrics_get_position_with_fallback(f.font, HB_OT_METRICS_TAG_STRIKEOUT_OFFSET, &v);
  f.strikeoutPosition = v;
  hb_ot_metrics_get_position_with_fallback(f.font, HB_OT_METRICS_TAG_STRIKEOUT_SIZE, &v);
  f.strikeoutSize = v;
}

}  // namespace

Expected<ShapingFont> createShapingFont(std::span<const uint8_t> bytes, uint32_t faceIndex, const std::string& name) {
  ShapingFont f;
  f.blob = hb_blob_create(reinterpret_cast<const char*>(bytes.data()), unsigned(bytes.size()), HB_MEMORY_MODE_READONLY,
                          nullptr, nullptr);
  const unsigned faces = hb_face_count(f.blob);
  if (faceIndex >= faces) {
    hb_blob_destroy(f.blob);
    return Error{name + ": no face " + std::to_string(faceIndex) + " (the file has " + std::to_string(faces) +
                 (faces == 1 ? " face)" : " faces)")};
  }
  f.face = hb_face_create(f.blob, faceIndex);
  f.unitsPerEm = hb_face_get_upem(f.face);
  f.font = hb_font_create(f.face);
  // Positions in font units: scale = units per em (HarfBuzz then reports unscaled values).
  hb_font_set_scale(f.font, int(f.unitsPerEm), int(f.unitsPerEm));
  readMetrics(f);
  return f;
}

Status setShapingInstance(ShapingFont& f, const std::string& instance, const std::string& name) {
  if (instance.find('=') != std::string::npos) {
    std::vector<hb_variation_t> variations;
    size_t pos = 0;
    while (pos < instance.size()) {
      size_t end = instance.find(',', pos);
      if (end == std::string::npos) end = instance.size();
      hb_variation_t v;
      if (!hb_variation_from_string(instance.data() + pos, int(end - pos), &v))
        return Error{name + ": bad axis value '" + instance.substr(pos, end - pos) + "' (want tag=value)"};
      variations.push_back(v);
      pos = end + 1;
    }
    hb_font_set_variations(f.font, variations.data(), unsigned(variations.size()));
  } else {
    const unsigned count = hb_ot_var_get_named_instance_count(f.face);
    unsigned k = 0;
    for (; k < count; ++k) {
      char buf[128];
      unsigned size = sizeof buf;
      const hb_ot_name_id_t id = hb_ot_var_named_instance_get_subfamily_name_id(f.face, k);
      hb_ot_name_get_utf8(f.face, id, HB_LANGUAGE_INVALID, &size, buf);
      if (strcasecmp(buf, instance.c_str()) == 0) break;
    }
    if (k == count) return Error{name + ": no named instance '" + instance + "' for shaping"};
    hb_font_set_var_named_instance(f.font, k);
  }
  readMetrics(f);
  return Ok{};
}

void destroyShapingFont(ShapingFont& f) {
  if (f.font) hb_font_destroy(f.font);
  if (f.face) hb_face_destroy(f.face);
  if (f.blob) hb_blob_destroy(f.blob);
  f = ShapingFont{};
}

uint32_t faceGlyph(const ShapingFont& font, uint32_t glyphId) {
  // HarfBuzz passes on what cmap and GSUB say, even past maxp.numGlyphs in a broken font.
  return glyphId < hb_face_get_glyph_count(font.face) ? glyphId : 0;
}

void shapeLine(const ShapingFont& font, std::string_view utf8, std::vector<ShapedGlyph>& out) {
  out.clear();
  hb_buffer_t* buf = hb_buffer_create();
  hb_buffer_set_replacement_codepoint(buf, 0xFFFD);
  hb_buffer_add_utf8(buf, utf8.data(), int(utf8.size()), 0, int(utf8.size()));
  hb_buffer_guess_segment_properties(buf);
  hb_shape(font.font, buf, nullptr, 0);
  unsigned n = 0;
  const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buf, &n);
  const hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(buf, &n);
  out.reserve(n);
  for (unsigned i = 0; i < n; ++i)
    out.push_back({faceGlyph(font, info[i].codepoint), info[i].cluster, pos[i].x_advance, pos[i].y_advance,
                   pos[i].x_offset, pos[i].y_offset});
  hb_buffer_destroy(buf);
}

size_t firstInvalidUtf8(std::string_view s) {
  // RFC 3629: no overlongs, no surrogates, nothing above U+10FFFF.
  size_t i = 0;
  while (i < s.size()) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    size_t len;
    uint32_t cp;
    if (c < 0x80) {
      ++i;
      continue;
    }
    if (c >= 0xC2 && c <= 0xDF) len = 2, cp = c & 0x1F;
    else if (c >= 0xE0 && c <= 0xEF) len = 3, cp = c & 0x0F;
    else if (c >= 0xF0 && c <= 0xF4) len = 4, cp = c & 0x07;
    else return i;
    if (i + len > s.size()) return i;
    for (size_t k = 1; k < len; ++k) {
      const unsigned char d = static_cast<unsigned char>(s[i + k]);
      if ((d & 0xC0) != 0x80) return i;
      cp = (cp << 6) | (d & 0x3F);
    }
    if ((len == 3 && (cp < 0x800 || (cp >= 0xD800 && cp <= 0xDFFF))) || (len == 4 && (cp < 0x10000 || cp > 0x10FFFF)))
      return i;
    i += len;
  }
  return std::string_view::npos;
}

}  // namespace meshtext
