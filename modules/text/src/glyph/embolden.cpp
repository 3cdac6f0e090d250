// Emboldening of outlines and stem darkening (docs/DESIGN.md §1, "Stem darkening").
//
// Emboldening follows the description of FT_Outline_EmboldenXY in FreeType's ftoutln.h: the
// outline becomes strengthX wider and strengthY higher without changing its number of points,
// each point moved so that the edges next to it move outward by strength / 2. Written from that
// description and from the geometry below, not from FreeType's code.
//
//   A point P with incoming edge direction i and outgoing o (unit vectors), and the outward unit
//   normals n_i, n_o of the two edges. Moving both edges out by h, their offset lines meet at
//
//        P + h m,   m = (n_i + n_o) / (1 + i . o)         (|m| = 1 / cos(turn / 2))
//
//                 n_o ^                                    the miter point: m . n_i = m . n_o = 1
//          P + h m .  |
//                   \ |  o                                 strengthX, strengthY scale the x and y
//     ---------------\P--->                                 of h m separately (h = strength / 2)
//           i        |
//                    v n_i
//
// Limits (FreeType's header warns that "acute angles or intersections are sometimes handled
// incorrectly"; these are this file's own choices): at a concave corner the offset edges get
// shorter by h tan(turn / 2) = h |i x o| / (1 + i . o); where that exceeds the shorter edge the
// shift is scaled down to it, so no edge turns back on itself. At a convex corner the miter is
// at most kMiterLimit h long (SVG's default stroke-miterlimit, 4). A point where the contour
// reverses (1 + i . o below kReversal) does not move.
//
// Stem darkening: FreeType's documentation of the CFF driver's `darkening-parameters` property
// (ftdriver.h): "stem width <= 0.5px: darkening amount = 0.4px; stem width = 1px: 0.275px;
// stem width = 1.667px: 0.275px; stem width >= 2.333px: 0px, and piecewise linear in-between";
// "The x values give the stem width, and the y values the darkening amount. The unit is 1000th
// of pixels." The amount is what a stem grows by, half on each side (emboldenOutline's strength).
#include <algorithm>
#include <cmath>

#include "glyph/stages.h"

namespace meshtext {

namespace {

constexpr double kMiterLimit = 4;   // longest miter, in half strengths (SVG stroke-miterlimit)
constexpr double kReversal = 1e-9;  // 1 + cos(turn) below this: the contour turns back, no shift
constexpr double kImplied = 1e-9;   // relative to the controls' distance: "at their midpoint"

// The points of one contour in order: every segment's start, then its control points.
struct ContourPoints {
  std::vector<Vec2> p;
  std::vector<uint8_t> control;  // 1: a control point (quadratic or cubic), else on-curve
  std::vector<uint8_t> implied;  // on-curve between two quadratic controls, at their midpoint
};

ContourPoints contourPoints(const Contour& c) {
  ContourPoints cp;
  for (const Segment& s : c.segments) {
    const int controls = s.kind == Segment::Line ? 0 : s.kind == Segment::Quadratic ? 1 : 2;
    for (int k = 0; k <= controls; ++k) {
      cp.p.push_back(s.p[k]);
      cp.control.push_back(k > 0);
    }
  }
  // TrueType's implied on-curve points (made explicit when FreeType decomposes an outline) move
  // with the two controls they are the midpoint of, as they do when FreeType moves its points.
  // Only exact midpoints: fonts also store explicit on-curve points within rounding of the
  // midpoint, which FreeType moves as points of their own. (FreeType's decomposition of integer
  // coordinates truncates odd midpoints; those then move as points of their own, a difference of
  // a few percent of the strength.)
  const size_t n = cp.p.size();
  cp.implied.assign(n, 0);
  for (size_t i = 0, seg = 0; i < n; seg++) {
    const Segment& s = c.segments[seg];
    const Segment& prev = c.segments[(seg + c.segments.size() - 1) % c.segments.size()];
    if (s.kind == Segment::Quadratic && prev.kind == Segment::Quadratic && n > 2) {
      const Vec2 mid = 0.5 * (cp.p[(i + n - 1) % n] + cp.p[(i + 1) % n]);
      const double spread = length(cp.p[(i + 1) % n] - cp.p[(i + n - 1) % n]);
      cp.implied[i] = length(cp.p[i] - mid) <= kImplied * spread;
    }
    i += s.kind == Segment::Line ? 1 : s.kind == Segment::Quadratic ? 2 : 3;
  }
  return cp;
}

// The nearest point before (step -1) or after (step +1) point i that is not implied and not at
// P[i]'s position; n when there is none.
size_t neighbour(const ContourPoints& cp, size_t i, int step) {
  const size_t n = cp.p.size();
  for (size_t k = 1; k < n; ++k) {
    const size_t j = (i + n + step * k) % n;  // k < n: i + n - k does not wrap below 0
    if (!cp.implied[j] && (cp.p[j].x != cp.p[i].x || cp.p[j].y != cp.p[i].y)) return j;
  }
  return n;
}

// The shift of a point for unit strength in x and y: m of the picture above, limited. `h` is
// the larger half strength (the limit on concave corners is in font units). `orientation` is
// +1 for counter-clockwise outer contours (fill on the left, y up), -1 for clockwise.
Vec2 unitShift(Vec2 prev, Vec2 p, Vec2 next, double orientation, double h) {
  const Vec2 dIn = p - prev, dOut = next - p;
  const double lIn = length(dIn), lOut = length(dOut);
  const Vec2 i = (1 / lIn) * dIn, o = (1 / lOut) * dOut;
  const double onePlusCos = 1 + dot(i, o);
  if (onePlusCos < kReversal) return {};
  // Outward normals: right of the direction for counter-clockwise contours.
  const Vec2 nIn = orientation * Vec2{i.y, -i.x}, nOut = orientation * Vec2{o.y, -o.x};
  Vec2 m = (1 / onePlusCos) * (nIn + nOut);
  const double turn = orientation * cross(i, o);  // > 0: convex corner (for a positive strength)
  if (turn * h < 0) {
    const double pullBack = std::abs(h * turn) / onePlusCos, shortest = std::min(lIn, lOut);
    if (pullBack > shortest) m = (shortest / pullBack) * m;
  } else {
    const double miter = length(m);
    if (miter > kMiterLimit) m = (kMiterLimit / miter) * m;
  }
  return m;
}

}  // namespace

Outline emboldenOutline(const Outline& outline, double strengthX, double strengthY) {
  const double area = outlineArea(outline);
  if (area == 0 || !(std::isfinite(strengthX) && std::isfinite(strengthY))) return outline;
  const double orientation = area > 0 ? 1 : -1;
  const double hx = strengthX / 2, hy = strengthY / 2;
  const double h = std::abs(hx) > std::abs(hy) ? hx : hy;
  Outline out = outline;
  for (Contour& c : out.contours) {
    if (c.segments.empty()) continue;
    const ContourPoints cp = contourPoints(c);
    const size_t n = cp.p.size();
    std::vector<Vec2> shift(n);
    for (size_t i = 0; i < n; ++i) {
      if (cp.implied[i]) continue;
      const size_t a = neighbour(cp, i, -1), b = neighbour(cp, i, +1);
      if (a == n || b == n) continue;
      const Vec2 m = unitShift(cp.p[a], cp.p[i], cp.p[b], orientation, h);
      shift[i] = {m.x * hx, m.y * hy};
    }
    for (size_t i = 0; i < n; ++i)
      if (cp.implied[i]) shift[i] = 0.5 * (shift[(i + n - 1) % n] + shift[(i + 1) % n]);
    // The same points in the same order: starts and controls; each end is the next start.
    size_t k = 0;
    for (Segment& s : c.segments) {
      const int controls = s.kind == Segment::Line ? 0 : s.kind == Segment::Quadratic ? 1 : 2;
      for (int j = 0; j <= controls; ++j, ++k) s.p[j] = s.p[j] + shift[k];
    }
    for (size_t si = 0; si < c.segments.size(); ++si) {
      Segment& s = c.segments[si];
      s.p[s.kind == Segment::Line        ? 1
          : s.kind == Segment::Quadratic ? 2
                                         : 3] = c.segments[(si + 1) % c.segments.size()].p[0];
    }
  }
  return out;
}

double darkeningAmountPx(double stemWidthPx, const DarkeningCurve& curve) {
  // Control points in 1/1000 px; constant before the first and after the last.
  const double x = stemWidthPx * 1000;
  const auto& p = curve.points;
  if (!(x > p[0][0])) return p[0][1] / 1000;
  for (size_t k = 1; k < p.size(); ++k)
    if (x <= p[k][0]) {
      const double t = (x - p[k - 1][0]) / (p[k][0] - p[k - 1][0]);
      return ((1 - t) * p[k - 1][1] + t * p[k][1]) / 1000;
    }
  return p.back()[1] / 1000;
}

double stemDarkeningAmount(double stemWidthUnits, double unitsPerEm, double pixelsPerEm, const DarkeningCurve& curve) {
  if (!(unitsPerEm > 0 && pixelsPerEm > 0)) return 0;
  const double unitsPerPixel = unitsPerEm / pixelsPerEm;
  return darkeningAmountPx(stemWidthUnits / unitsPerPixel, curve) * unitsPerPixel;
}

}  // namespace meshtext

namespace meshtext {

namespace {

// The x where a line or quadratic crosses the height y, appended to `xs` (each crossing once:
// an end point counts for the segment it starts, not the one it ends).
void crossingsAt(const Segment& s, double y, std::vector<double>& xs) {
  const Vec2 a = s.p[0], b = s.end();
  if (s.kind == Segment::Line) {
    if ((a.y <= y) != (b.y <= y)) xs.push_back(a.x + (y - a.y) / (b.y - a.y) * (b.x - a.x));
    return;
  }
  // y(t) = (a - 2c + b) t^2 + 2 (c - a) t + a, for t in [0, 1).
  const Vec2 c = s.p[1];
  const double qa = a.y - 2 * c.y + b.y, qb = 2 * (c.y - a.y), qc = a.y - y;
  double ts[2];
  int n = 0;
  if (std::abs(qa) < 1e-12 * (std::abs(qb) + 1)) {
    if (qb != 0) ts[n++] = -qc / qb;
  } else {
    const double disc = qb * qb - 4 * qa * qc;
    if (disc < 0) return;
    const double r = std::sqrt(disc);
    ts[n++] = (-qb - r) / (2 * qa);
    ts[n++] = (-qb + r) / (2 * qa);
  }
  for (int k = 0; k < n; ++k)
    if (ts[k] >= 0 && ts[k] < 1) xs.push_back(segmentAt(s, ts[k]).x);
}

// The width of the leftmost filled span of a glyph at half its height: the stem of 'l' or 'I'.
double leftStemWidth(const Font& font, uint32_t glyph) {
  Expected<GlyphOutline> g = loadGlyphOutline(font, glyph);
  if (!g || g->outline.contours.empty()) return 0;
  const Outline quads = cubicsToQuadratics(g->outline, curveToleranceUnits(font.unitsPerEm));
  const double y = 0.5 * (g->metrics.yMin + g->metrics.yMax);
  std::vector<double> xs;
  for (const Contour& c : quads.contours)
    for (const Segment& s : c.segments) crossingsAt(s, y, xs);
  if (xs.size() < 2) return 0;
  std::sort(xs.begin(), xs.end());
  return xs[1] - xs[0];
}

}  // namespace

StemWidth fontStemWidth(const Font& font) {
  for (char32_t cp : {U'l', U'I'}) {
    const uint32_t glyph = glyphForCodepoint(font, cp);
    const double w = glyph ? leftStemWidth(font, glyph) : 0;
    if (w > 0) return {w, cp == U'l' ? StemWidth::LowercaseL : StemWidth::CapitalI};
  }
  return {kDefaultStemEm * font.unitsPerEm, StemWidth::Default};
}

}  // namespace meshtext
