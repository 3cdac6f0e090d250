// FreeType's own emboldening for the tests (freetype_embolden.h).
#include "support/freetype_embolden.h"

#include <gtest/gtest.h>

#include <cmath>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

namespace meshtext::test {

namespace {

constexpr double kSub = 64;

struct Decomposed {
  Outline* out;
  Vec2 pen;
};
Vec2 at(const FT_Vector* v) { return {double(v->x) / kSub, double(v->y) / kSub}; }
void add(void* user, Segment s, const FT_Vector* to) {
  Decomposed* d = static_cast<Decomposed*>(user);
  s.p[0] = d->pen;
  d->out->contours.back().segments.push_back(s);
  d->pen = at(to);
}
int moveTo(const FT_Vector* to, void* user) {
  Decomposed* d = static_cast<Decomposed*>(user);
  d->out->contours.push_back({});
  d->pen = at(to);
  return 0;
}
int lineTo(const FT_Vector* to, void* user) {
  add(user, {Segment::Line, {{}, at(to), {}, {}}}, to);
  return 0;
}
int conicTo(const FT_Vector* c, const FT_Vector* to, void* user) {
  add(user, {Segment::Quadratic, {{}, at(c), at(to), {}}}, to);
  return 0;
}
int cubicTo(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
  add(user, {Segment::Cubic, {{}, at(c1), at(c2), at(to)}}, to);
  return 0;
}

Outline decompose(FT_Outline& o) {
  Outline out;
  Decomposed d{&out, {}};
  FT_Outline_Funcs funcs{moveTo, lineTo, conicTo, cubicTo, 0, 0};
  EXPECT_EQ(FT_Outline_Decompose(&o, &funcs, &d), 0);
  std::erase_if(out.contours, [](const Contour& c) { return c.segments.empty(); });
  for (Contour& c : out.contours) {
    const Vec2 first = c.segments.front().p[0], last = c.segments.back().end();
    if (first.x != last.x || first.y != last.y) c.segments.push_back({Segment::Line, {last, first, {}, {}}});
  }
  return out;
}

}  // namespace

FreetypeFont::FreetypeFont(const char* path) {
  EXPECT_EQ(FT_Init_FreeType(&library), 0);
  if (FT_New_Face(library, path, 0, &face)) {
    ADD_FAILURE() << path << ": FreeType cannot open it";
    face = nullptr;
  }
}
FreetypeFont::~FreetypeFont() {
  if (face) FT_Done_Face(face);
  FT_Done_FreeType(library);
}
uint32_t FreetypeFont::unitsPerEm() const { return face ? face->units_per_EM : 0; }
uint32_t FreetypeFont::glyphCount() const { return face ? uint32_t(face->num_glyphs) : 0; }

namespace {
// The glyph's outline, its points scaled by kSub; null as freetypePair's false.
FT_Outline* loadScaled(FreetypeFont& f, uint32_t glyph) {
  if (!f.face || FT_Load_Glyph(f.face, glyph, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP))
    return nullptr;
  FT_Outline& o = f.face->glyph->outline;
  if (f.face->glyph->format != FT_GLYPH_FORMAT_OUTLINE || o.n_contours == 0) return nullptr;
  for (int i = 0; i < o.n_points; ++i) o.points[i].x *= FT_Pos(kSub), o.points[i].y *= FT_Pos(kSub);
  return &o;
}
}  // namespace

bool freetypeSheared(FreetypeFont& f, uint32_t glyph, double slant, Outline& out) {
  FT_Outline* o = loadScaled(f, glyph);
  if (!o) return false;
  FT_Matrix shear{0x10000, FT_Fixed(std::lround(slant * 0x10000)), 0, 0x10000};  // xx, xy, yx, yy (16.16)
  FT_Outline_Transform(o, &shear);
  out = decompose(*o);
  return true;
}

bool freetypePair(FreetypeFont& f, uint32_t glyph, double strength, Pair& pair) {
  FT_Outline* p = loadScaled(f, glyph);
  if (!p) return false;
  FT_Outline& o = *p;
  pair.before = decompose(o);
  const FT_Pos s = FT_Pos(std::lround(strength * kSub));
  EXPECT_EQ(FT_Outline_EmboldenXY(&o, s, s), 0);
  pair.after = decompose(o);
  return true;
}

}  // namespace meshtext::test
