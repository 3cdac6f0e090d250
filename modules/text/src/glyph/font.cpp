// Fonts through FreeType: files or memory, faces of collections, variable-font instances,
// unhinted glyph outlines in font units.
//
// Loading (FreeType API reference, "FT_Load_Glyph", "FT_GlyphSlotRec"): static fonts load with
// FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP, giving font units directly.
// Variable fonts do not: "[Since 2.10.1] If FT_LOAD_NO_SCALE is set, outline coordinates of
// OpenType variation fonts for a selected instance are internally handled as 26.6 fractional
// font units but returned as (rounded) integers ... To get unrounded font units, don't use
// FT_LOAD_NO_SCALE but load the glyph with FT_LOAD_NO_HINTING and scale it, using the font's
// units_per_EM value as the ppem." So a variable face gets a size of ppem = unitsPerEm, where
// FreeType's scale is exactly 64 (26.6 per font unit) and coordinate / 64 is font units,
// exactly (a 26.6 value is an integer, exact in a double divided by a power of two).
#include <cassert>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_MULTIPLE_MASTERS_H
#include FT_SFNT_NAMES_H
#include FT_OUTLINE_H
#include FT_BBOX_H
#include FT_FONT_FORMATS_H

#include "glyph/stages.h"

namespace meshtext {

struct FontFace {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  std::vector<uint8_t> bytes;  // memory fonts: FreeType reads from here for the face's life
  // reopenFont: the face whose bytes FreeType reads (kept alive by this one); bytes is empty.
  std::shared_ptr<const FontFace> bytesOwner;
  FontOptions options;  // what it was opened with
  // fontIdentity's hash of the bytes, made on first use (a CJK collection is ~20 MB).
  std::optional<uint64_t> bytesHash;
  double scale = 1;  // FreeType coordinates -> font units
  FT_Int32 loadFlags = 0;
  ~FontFace() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
};

namespace {

// FreeType's own error texts, from fterrors.h the way its comment shows: Debian's FreeType
// is built without FT_CONFIG_OPTION_ERROR_STRINGS, so FT_Error_String gives NULL, and
// "FreeType error 0x8e" alone tells a user nothing.
#undef FTERRORS_H_
#define FT_ERRORDEF(e, v, s) {e, s},
#define FT_ERROR_START_LIST {
#define FT_ERROR_END_LIST \
  { 0, nullptr }          \
  }                       \
  ;
const struct {
  int code;
  const char* message;
} kFreeTypeErrors[] =
#include FT_ERRORS_H

    std::string ftError(FT_Error e) {
  const char* s = FT_Error_String(e);
  for (size_t i = 0; !s && kFreeTypeErrors[i].message; ++i)
    if (kFreeTypeErrors[i].code == e) s = kFreeTypeErrors[i].message;
  char buf[64];
  std::snprintf(buf, sizeof buf, "FreeType error 0x%02x", unsigned(e));
  return s ? std::string(s) + " (" + buf + ")" : std::string(buf);
}

// A name-table string (Windows UTF-16BE or Mac Roman) reduced to ASCII for matching.
std::string sfntNameAscii(const FT_SfntName& n) {
  std::string s;
  if (n.platform_id == 3 || n.platform_id == 0) {
    for (FT_UInt i = 0; i + 1 < n.string_len; i += 2) {
      const unsigned c = (unsigned(n.string[i]) << 8) | n.string[i + 1];
      s.push_back(c < 128 ? char(c) : '?');
    }
  } else {
    for (FT_UInt i = 0; i < n.string_len; ++i) s.push_back(n.string[i] < 128 ? char(n.string[i]) : '?');
  }
  return s;
}

std::string nameById(FT_Face face, FT_UInt nameId) {
  const FT_UInt count = FT_Get_Sfnt_Name_Count(face);
  std::string fallback;
  for (FT_UInt i = 0; i < count; ++i) {
    FT_SfntName n;
    if (FT_Get_Sfnt_Name(face, i, &n) || n.name_id != nameId) continue;
    if (n.platform_id == 3) return sfntNameAscii(n);  // prefer Windows names
    if (fallback.empty()) fallback = sfntNameAscii(n);
  }
  return fallback;
}

bool equalsIgnoreCase(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

// Applies FontOptions::instance: a named instance, or "tag=value,..." axis values.
Status applyInstance(FontFace& f, const std::string& instance, const std::string& name) {
  FT_MM_Var* mm = nullptr;
  if (FT_Get_MM_Var(f.face, &mm))
    return Error{name + ": --instance '" + instance + "' given but the font has no variation axes"};
  struct Free {
    FT_Library lib;
    FT_MM_Var* mm;
    ~Free() { FT_Done_MM_Var(lib, mm); }
  } freeMm{f.library, mm};

  if (instance.find('=') != std::string::npos) {
    std::vector<FT_Fixed> coords(mm->num_axis);
    for (FT_UInt a = 0; a < mm->num_axis; ++a) coords[a] = mm->axis[a].def;
    size_t pos = 0;
    while (pos < instance.size()) {
      size_t end = instance.find(',', pos);
      if (end == std::string::npos) end = instance.size();
      const std::string item = instance.substr(pos, end - pos);
      const size_t eq = item.find('=');
      if (eq == std::string::npos) return Error{name + ": bad axis value '" + item + "' (want tag=value)"};
      const std::string tag = item.substr(0, eq);
      char* stop = nullptr;
      const double value = std::strtod(item.c_str() + eq + 1, &stop);
      if (stop == item.c_str() + eq + 1 || *stop) return Error{name + ": bad axis value '" + item + "'"};
      bool found = false;
      for (FT_UInt a = 0; a < mm->num_axis; ++a) {
        const FT_ULong t = mm->axis[a].tag;
        const char tagStr[5] = {char(t >> 24), char(t >> 16), char(t >> 8), char(t), 0};
        if (tag == tagStr) {
          const double lo = mm->axis[a].minimum / 65536.0, hi = mm->axis[a].maximum / 65536.0;
          if (value < lo || value > hi)
            return Error{name + ": axis " + tag + "=" + item.substr(eq + 1) + " outside [" + std::to_string(lo) + ", " +
                         std::to_string(hi) + "]"};
          coords[a] = FT_Fixed(std::lround(value * 65536.0));
          found = true;
        }
      }
      if (!found) return Error{name + ": the font has no axis '" + tag + "'"};
      pos = end + 1;
    }
    if (FT_Error e = FT_Set_Var_Design_Coordinates(f.face, mm->num_axis, coords.data()))
      return Error{name + ": setting axis values '" + instance + "' failed: " + ftError(e)};
    return Ok{};
  }
  std::string known;
  for (FT_UInt i = 0; i < mm->num_namedstyles; ++i) {
    const std::string style = nameById(f.face, mm->namedstyle[i].strid);
    if (equalsIgnoreCase(style, instance)) {
      if (FT_Error e = FT_Set_Named_Instance(f.face, i + 1))
        return Error{name + ": selecting instance '" + instance + "' failed: " + ftError(e)};
      return Ok{};
    }
    known += (known.empty() ? "" : ", ") + style;
  }
  return Error{name + ": no named instance '" + instance + "' (the font has: " + known + ")"};
}

const std::vector<uint8_t>& faceBytes(const FontFace& f) { return f.bytesOwner ? f.bytesOwner->bytes : f.bytes; }

Expected<Font> openFace(std::shared_ptr<FontFace> f, const std::string& path, const FontOptions& options,
                        const std::string& name) {
  f->options = options;
  if (FT_Error e = FT_Init_FreeType(&f->library))
    return Error{name + ": FreeType initialisation failed: " + ftError(e)};
  FT_Error e = f->bytes.empty() && !path.empty()
                   ? FT_New_Face(f->library, path.c_str(), FT_Long(options.faceIndex), &f->face)
                   : FT_New_Memory_Face(f->library, faceBytes(*f).data(), FT_Long(faceBytes(*f).size()),
                                        FT_Long(options.faceIndex), &f->face);
  if (e) {
    f->face = nullptr;
    if (e == FT_Err_Cannot_Open_Resource) return Error{name + ": cannot open the file"};
    if (e == FT_Err_Unknown_File_Format) return Error{name + ": not a font file FreeType knows"};
    if (e == FT_Err_Invalid_Argument && options.faceIndex > 0)
      return Error{name + ": no face " + std::to_string(options.faceIndex) + " in this font"};
    return Error{name + ": opening face " + std::to_string(options.faceIndex) + " failed: " + ftError(e)};
  }
  if (!FT_IS_SCALABLE(f->face)) return Error{name + ": a bitmap-only font has no outlines"};
  if (FT_Long(options.faceIndex) >= f->face->num_faces)
    return Error{name + ": no face " + std::to_string(options.faceIndex) + " (the file has " +
                 std::to_string(f->face->num_faces) + ")"};
  Font font;
  font.name = name;
  font.unitsPerEm = f->face->units_per_EM;
  font.glyphCount = uint32_t(f->face->num_glyphs);
  font.variable = FT_HAS_MULTIPLE_MASTERS(f->face);
  const char* format = FT_Get_Font_Format(f->face);
  font.cubic = format && (std::strcmp(format, "CFF") == 0 || std::strcmp(format, "Type 1") == 0 ||
                          std::strcmp(format, "CID Type 1") == 0);
  if (font.unitsPerEm == 0) return Error{name + ": unitsPerEm is 0"};
  // Not even a .notdef: nothing could be drawn, and glyph 0 (the fallback) would not exist.
  if (font.glyphCount == 0) return Error{name + ": the font has no glyphs"};
  if (!options.instance.empty()) {
    Status s = applyInstance(*f, options.instance, name);
    if (!s) return Error{s.error()};
  }
  f->loadFlags = FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP;
  if (font.variable) {
    // See the top of the file: ppem = unitsPerEm, then 26.6 / 64 = font units.
    if (FT_Error se = FT_Set_Pixel_Sizes(f->face, font.unitsPerEm, font.unitsPerEm))
      return Error{name + ": setting a size of unitsPerEm px failed: " + ftError(se)};
    f->scale = 1.0 / 64.0;
  } else {
    f->loadFlags |= FT_LOAD_NO_SCALE;
    f->scale = 1.0;
  }
  font.face = std::move(f);
  return font;
}

}  // namespace

Expected<std::vector<uint8_t>> readFileBytes(const std::string& path, const std::string& what) {
  // C stdio, not a stream: a stream's read error (a directory: EISDIR) is an exception out of
  // istreambuf_iterator, and errno says why either call failed.
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) return Error{path + ": cannot open the " + what + " (" + std::strerror(errno) + ")"};
  std::vector<uint8_t> bytes;
  uint8_t chunk[65536];
  size_t got;
  while ((got = std::fread(chunk, 1, sizeof chunk, file)) > 0) bytes.insert(bytes.end(), chunk, chunk + got);
  const int readError = std::ferror(file) ? errno : 0;
  std::fclose(file);
  if (readError) return Error{path + ": cannot read the " + what + " (" + std::strerror(readError) + ")"};
  if (bytes.empty()) return Error{path + ": the " + what + " is empty"};
  return bytes;
}

Expected<Font> loadFont(const std::string& path, const FontOptions& options) {
  // Read the file ourselves: the bytes then serve FreeType and HarfBuzz alike (fontBytes).
  Expected<std::vector<uint8_t>> bytes = readFileBytes(path, "font file");
  if (!bytes) return Error{bytes.error()};
  auto f = std::make_shared<FontFace>();
  f->bytes = std::move(*bytes);
  return openFace(std::move(f), "", options, path);
}

std::span<const uint8_t> fontBytes(const Font& font) { return faceBytes(*font.face); }

const FontOptions& detail::fontOptions(const Font& font) { return font.face->options; }

uint64_t fnv1a64(std::span<const uint8_t> bytes, uint64_t hash) {
  for (uint8_t b : bytes) hash = (hash ^ b) * 1099511628211ull;
  return hash;
}

FontIdentity fontIdentity(const Font& font) {
  FontFace& f = *font.face;
  FontIdentity id;
  id.family = f.face->family_name ? f.face->family_name : "";
  id.style = f.face->style_name ? f.face->style_name : "";
  const std::span<const uint8_t> bytes = faceBytes(f);
  id.fileSize = bytes.size();
  if (!f.bytesHash) f.bytesHash = fnv1a64(bytes);
  id.fileHash = *f.bytesHash;
  id.faceIndex = f.options.faceIndex;
  FT_MM_Var* mm = nullptr;
  if (!FT_HAS_MULTIPLE_MASTERS(f.face) || FT_Get_MM_Var(f.face, &mm)) return id;
  std::vector<FT_Fixed> coords(mm->num_axis);
  if (!FT_Get_Var_Design_Coordinates(f.face, mm->num_axis, coords.data()))
    for (FT_Fixed c : coords) id.coordinates.push_back(int32_t(c));
  FT_Done_MM_Var(f.library, mm);
  return id;
}

Expected<Font> reopenFont(const Font& font) {
  assert(font.face && "reopenFont of a Font that was not loaded");
  auto f = std::make_shared<FontFace>();
  f->bytesOwner = font.face->bytesOwner ? font.face->bytesOwner : font.face;
  return openFace(std::move(f), "", font.face->options, font.name);
}

Expected<Font> loadFontFromMemory(std::vector<uint8_t> bytes, const FontOptions& options, const std::string& name) {
  if (bytes.empty()) return Error{name + ": no font data (0 bytes)"};
  auto f = std::make_shared<FontFace>();
  f->bytes = std::move(bytes);
  return openFace(std::move(f), "", options, name);
}

uint32_t glyphForCodepoint(const Font& font, char32_t codepoint) {
  assert(font.face && "glyphForCodepoint on a Font that was not loaded");
  return FT_Get_Char_Index(font.face->face, FT_ULong(codepoint));
}

Expected<GlyphOutline> loadGlyphOutline(const Font& font, uint32_t glyphId) {
  assert(font.face && "loadGlyphOutline on a Font that was not loaded");
  FontFace& f = *font.face;
  const std::string what = font.name + ": glyph " + std::to_string(glyphId);
  if (glyphId >= font.glyphCount)
    return Error{what + " does not exist (the font has " + std::to_string(font.glyphCount) + " glyphs)"};
  if (FT_Error e = FT_Load_Glyph(f.face, glyphId, f.loadFlags)) return Error{what + ": loading failed: " + ftError(e)};
  FT_GlyphSlot slot = f.face->glyph;
  GlyphOutline g;
  g.metrics.advance = double(slot->metrics.horiAdvance) * f.scale;
  g.metrics.bearingX = double(slot->metrics.horiBearingX) * f.scale;
  g.metrics.bearingY = double(slot->metrics.horiBearingY) * f.scale;
  if (slot->format != FT_GLYPH_FORMAT_OUTLINE) {
    if (slot->format == FT_GLYPH_FORMAT_BITMAP && slot->bitmap.rows == 0) return g;
    return Error{what + ": not an outline glyph"};
  }
  if (slot->outline.n_contours == 0) return g;
  g.outline = detail::outlineFromFreeType(slot->outline, f.scale);
  FT_BBox box;
  if (FT_Outline_Get_BBox(&slot->outline, &box) == 0) {
    g.metrics.xMin = double(box.xMin) * f.scale;
    g.metrics.yMin = double(box.yMin) * f.scale;
    g.metrics.xMax = double(box.xMax) * f.scale;
    g.metrics.yMax = double(box.yMax) * f.scale;
  }
  return g;
}

}  // namespace meshtext
