// FreeType's own emboldening, for tests of glyph/embolden.cpp: a glyph's unscaled outline
// (FT_LOAD_NO_SCALE) before and after FT_Outline_EmboldenXY, decomposed into Outlines.
#pragma once

#include <cstdint>

#include "meshtext/glyph.h"

struct FT_LibraryRec_;
struct FT_FaceRec_;

namespace meshtext::test {

// A face of its own FreeType library (not the Font's: FreeType's points are edited in place).
struct FreetypeFont {
  FT_LibraryRec_* library = nullptr;
  FT_FaceRec_* face = nullptr;
  explicit FreetypeFont(const char* path);
  ~FreetypeFont();
  FreetypeFont(const FreetypeFont&) = delete;
  FreetypeFont& operator=(const FreetypeFont&) = delete;
  uint32_t unitsPerEm() const;
  uint32_t glyphCount() const;
};

// Glyph `glyph` unscaled, and FT_Outline_EmboldenXY(strength, strength) of it (font units).
// FreeType's coordinates are 64 times font units here, so that its fixed-point shifts and its
// integer midpoints of implied on-curve points keep 1/64 of a font unit. FreeType's result is
// moved by strength / 2 up and right (its left and bottom edges stay where they were); `after`
// is kept as FreeType gives it. False for a glyph without contours or one FreeType cannot load.
struct Pair {
  Outline before, after;
};
bool freetypePair(FreetypeFont& font, uint32_t glyph, double strength, Pair& pair);

// Glyph `glyph` unscaled and sheared by FT_Outline_Transform (x' = x + slant y), font units.
// False as freetypePair.
bool freetypeSheared(FreetypeFont& font, uint32_t glyph, double slant, Outline& out);

}  // namespace meshtext::test
