// Outlines: FreeType's outline -> Outline, cubics -> quadratics, exact outline areas.
//
// Cubic -> quadratic (CFF/CFF2 outlines, DESIGN.md §1): each cubic p0 p1 p2 p3 is split at
// t = 1/2 (de Casteljau) until one quadratic approximates each piece within the tolerance.
// The quadratic keeps the end points and, preferably, the end tangents: its control point is
// where the tangent lines at p0 (direction p1 - p0) and p3 (direction p3 - p2) meet. Its error
// is bounded exactly: degree-elevating the quadratic (p0, c, p3) gives the cubic
// (p0, p0 + 2/3 (c - p0), p3 + 2/3 (c - p3), p3); the difference of two cubics with equal end
// points has Bernstein coefficients (0, e1, e2, 0), so |C(t) - Q(t)| <= 3t(1-t)((1-t)|e1| +
// t|e2|) <= min(3/4 max(|e1|,|e2|), 4/9 (|e1| + |e2|)). Where the tangents do not meet ahead
// of both ends (an inflection in the piece), the midpoint quadratic c = (3(p1 + p2) - p0 -
// p3) / 4 is used, whose error is at most sqrt(3)/36 |p3 - 3 p2 + 3 p1 - p0| (the standard
// bound for that approximation: the difference is (t - 3t^2 + 2t^3)/4 * that third difference).
#include <cmath>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include "stages.h"

namespace meshtext {

using namespace detail;

namespace {

struct Decomposer {
  Outline* out;
  double scale;
  Vec2 pen;
  Vec2 toVec(const FT_Vector* v) const { return {double(v->x) * scale, double(v->y) * scale}; }
};

Decomposer& dec(void* user) { return *static_cast<Decomposer*>(user); }

int moveTo(const FT_Vector* to, void* user) {
  Decomposer& d = dec(user);
  d.out->contours.emplace_back();
  d.pen = d.toVec(to);
  return 0;
}
int lineTo(const FT_Vector* to, void* user) {
  Decomposer& d = dec(user);
  const Vec2 p = d.toVec(to);
  d.out->contours.back().segments.push_back({Segment::Line, {d.pen, p, {}, {}}});
  d.pen = p;
  return 0;
}
int conicTo(const FT_Vector* control, const FT_Vector* to, void* user) {
  Decomposer& d = dec(user);
  const Vec2 p = d.toVec(to);
  d.out->contours.back().segments.push_back({Segment::Quadratic, {d.pen, d.toVec(control), p, {}}});
  d.pen = p;
  return 0;
}
int cubicTo(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
  Decomposer& d = dec(user);
  const Vec2 p = d.toVec(to);
  d.out->contours.back().segments.push_back({Segment::Cubic, {d.pen, d.toVec(c1), d.toVec(c2), p}});
  d.pen = p;
  return 0;
}

void cubicToQuads(Vec2 p0, Vec2 p1, Vec2 p2, Vec2 p3, double tol, int depth, Contour& out) {
  // The tangent-preserving quadratic. Degenerate handles (p1 == p0) take the next point.
  Vec2 d0 = p1 - p0, d1 = p3 - p2;
  if (dot(d0, d0) == 0) d0 = p2 - p0;
  if (dot(d1, d1) == 0) d1 = p3 - p1;
  const double den = cross(d0, d1);
  bool tangentOk = false;
  if (den != 0) {
    // p0 + s d0 = p3 - r d1
    const Vec2 w = p3 - p0;
    const double s = cross(w, d1) / den, r = cross(d0, w) / den;
    if (s > 0 && r > 0 && std::isfinite(s) && std::isfinite(r)) {
      tangentOk = true;
      const Vec2 c = p0 + s * d0;
      const Vec2 e1 = p1 - (p0 + (2.0 / 3.0) * (c - p0));
      const Vec2 e2 = p2 - (p3 + (2.0 / 3.0) * (c - p3));
      const double l1 = length(e1), l2 = length(e2);
      const double err = std::min(0.75 * std::max(l1, l2), 4.0 / 9.0 * (l1 + l2));
      if (err <= tol) {
        out.segments.push_back({Segment::Quadratic, {p0, c, p3, {}}});
        return;
      }
    }
  }
  if (!tangentOk || depth >= 12) {
    const Vec2 third = p3 - 3.0 * p2 + 3.0 * p1 - p0;
    const double err = std::sqrt(3.0) / 36.0 * length(third);
    if (err <= tol || depth >= 16) {
      const Vec2 c = 0.25 * (3.0 * (p1 + p2) - p0 - p3);
      out.segments.push_back({Segment::Quadratic, {p0, c, p3, {}}});
      return;
    }
  }
  // de Casteljau at t = 1/2.
  const Vec2 a = 0.5 * (p0 + p1), b = 0.5 * (p1 + p2), c = 0.5 * (p2 + p3);
  const Vec2 ab = 0.5 * (a + b), bc = 0.5 * (b + c), m = 0.5 * (ab + bc);
  cubicToQuads(p0, a, ab, m, tol, depth + 1, out);
  cubicToQuads(m, bc, c, p3, tol, depth + 1, out);
}

Vec2 derivSegment(const Segment& s, double t) {
  const double u = 1 - t;
  switch (s.kind) {
    case Segment::Line: return s.p[1] - s.p[0];
    case Segment::Quadratic: return 2.0 * (u * (s.p[1] - s.p[0]) + t * (s.p[2] - s.p[1]));
    case Segment::Cubic:
      return 3.0 * (u * u * (s.p[1] - s.p[0]) + 2 * u * t * (s.p[2] - s.p[1]) + t * t * (s.p[3] - s.p[2]));
  }
  return {};
}

}  // namespace

namespace detail {

Vec2 segmentAt(const Segment& s, double t) {
  switch (s.kind) {
    case Segment::Line: return lerp(s.p[0], s.p[1], t);
    case Segment::Quadratic: return quadAt(s.p[0], s.p[1], s.p[2], t);
    case Segment::Cubic: {
      const Vec2 a = lerp(s.p[0], s.p[1], t), b = lerp(s.p[1], s.p[2], t), c = lerp(s.p[2], s.p[3], t);
      return lerp(lerp(a, b, t), lerp(b, c, t), t);
    }
  }
  return {};
}

Outline outlineFromFreeType(const FT_Outline_& outline, double scale) {
  Outline out;
  out.fill = (outline.flags & FT_OUTLINE_EVEN_ODD_FILL) ? FillRule::EvenOdd : FillRule::NonZero;
  Decomposer d{&out, scale, {}};
  FT_Outline_Funcs funcs{};
  funcs.move_to = moveTo;
  funcs.line_to = lineTo;
  funcs.conic_to = conicTo;
  funcs.cubic_to = cubicTo;
  FT_Outline copy = outline;  // FT_Outline_Decompose takes a non-const pointer
  FT_Outline_Decompose(&copy, &funcs, &d);
  // FreeType leaves the closing line implicit: add it where the contour does not end at its start.
  for (Contour& c : out.contours) {
    if (c.segments.empty()) continue;
    const Vec2 first = c.segments.front().p[0], last = c.segments.back().end();
    if (first.x != last.x || first.y != last.y) c.segments.push_back({Segment::Line, {last, first, {}, {}}});
  }
  std::erase_if(out.contours, [](const Contour& c) { return c.segments.empty(); });
  return out;
}

}  // namespace detail

double curveToleranceUnits(double unitsPerEm, const CurveTolerance& tolerance) {
  return unitsPerEm * tolerance.maxErrorPixels / tolerance.maxPixelsPerEm;
}

Outline cubicsToQuadratics(const Outline& outline, double tolerance) {
  Outline out;
  out.fill = outline.fill;
  for (const Contour& c : outline.contours) {
    Contour& oc = out.contours.emplace_back();
    for (const Segment& s : c.segments) {
      if (s.kind == Segment::Cubic) cubicToQuads(s.p[0], s.p[1], s.p[2], s.p[3], tolerance, 0, oc);
      else oc.segments.push_back(s);
    }
  }
  return out;
}

double outlineArea(const Outline& outline) {
  // Green's theorem, A = 1/2 \oint x dy - y dx. The integrand is a polynomial of degree <= 5
  // in t, so 3-point Gauss-Legendre quadrature is exact.
  const double gx[3] = {0.5 - 0.5 * std::sqrt(0.6), 0.5, 0.5 + 0.5 * std::sqrt(0.6)};
  const double gw[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
  double area = 0;
  for (const Contour& c : outline.contours)
    for (const Segment& s : c.segments)
      for (int i = 0; i < 3; ++i) area += 0.5 * gw[i] * cross(segmentAt(s, gx[i]), derivSegment(s, gx[i]));
  return area;
}

}  // namespace meshtext
