// Boolean operations on fill regions, for clip paths and group opacity (svg.h, docs/DESIGN.md
// "SVG import": clip paths and group opacity). Each is the glyph builder's fill-region
// resolution (glyph/resolve.cpp) run on two operands at once:
//
//   an operand made a region:  its outline resolved with its own fill rule; what is kept
//                              bounds winding 1 inside and 0 outside (fill on the left)
//   A u B   A's and B's boundaries together, kept where w >= 1   (FillRule::NonZero)
//   A n B   A's and B's boundaries together, kept where w >= 2   (FillRule::AtLeastTwo)
//   A \ B   A's boundary and B's reversed,    kept where w >= 1   (FillRule::Positive)
//
// Because both operands are 0/1 regions, the summed winding number says exactly which of them
// a point lies in: w = [in A] + [in B] (or [in A] - [in B]), so each operand keeps its own rule
// (nonzero or even-odd: inside = rule_A(w_A) and rule_B(w_B) for an intersection). The result
// is again a region: its kept pieces chained into closed contours.
#include <algorithm>
#include <cmath>
#include <map>

#include "glyph/stages.h"
#include "vector/svg.h"

namespace meshtext::svg {

using namespace detail;

namespace {

// The resolved pieces chained into closed contours. Every point of the result is balanced
// (resolveFillRegion checks it) and end points are snapped to one value per point, so a piece
// ending at p is followed by any unused piece starting at exactly p.
Outline chain(const std::vector<Piece>& pieces) {
  Outline out;
  out.fill = FillRule::NonZero;
  std::multimap<std::pair<double, double>, uint32_t> byStart;
  for (uint32_t i = 0; i < pieces.size(); ++i) byStart.emplace(std::make_pair(pieces[i].a.x, pieces[i].a.y), i);
  std::vector<uint8_t> used(pieces.size(), 0);
  auto segment = [](const Piece& p) {
    return p.line ? Segment{Segment::Line, {p.a, p.b, {}, {}}} : Segment{Segment::Quadratic, {p.a, p.c, p.b, {}}};
  };
  for (uint32_t first = 0; first < pieces.size(); ++first) {
    if (used[first]) continue;
    Contour c;
    uint32_t i = first;
    while (true) {
      used[i] = 1;
      c.segments.push_back(segment(pieces[i]));
      auto [lo, hi] = byStart.equal_range({pieces[i].b.x, pieces[i].b.y});
      auto next = std::find_if(lo, hi, [&](const auto& e) { return !used[e.second]; });
      if (next == hi) break;
      i = next->second;
    }
    out.contours.push_back(std::move(c));
  }
  return out;
}

// Resolution of quadratic outlines with `rule`, once more at 100 eps when it fails (as
// buildGlyphMesh does: curves a hair apart are then coincident).
Expected<Outline> resolveWith(const Outline& quads, FillRule rule) {
  const double eps = 1e-7 * std::max(detail::outlineExtent(quads), 1.0);
  Expected<Resolved> r = resolveFillRegion(piecesFromOutline(quads, eps), rule, eps);
  if (!r) r = resolveFillRegion(piecesFromOutline(quads, 100 * eps), rule, 100 * eps);
  if (!r) return Error{r.error()};
  return chain(r->pieces);
}

}  // namespace

Expected<Outline> resolveRegion(const Outline& outline, double tolerance) {
  return resolveWith(cubicsToQuadratics(outline, tolerance), outline.fill);
}

Expected<Outline> combineRegions(const Outline& a, const Outline& b, RegionOp op) {
  if (op == RegionOp::Union && (a.contours.empty() || b.contours.empty())) return a.contours.empty() ? b : a;
  if (a.contours.empty() || (op == RegionOp::Intersection && b.contours.empty())) return Outline{};
  if (op == RegionOp::Difference && b.contours.empty()) return a;
  const Box ba = outlineBounds(a), bb = outlineBounds(b);
  if (!boxesOverlap(ba, bb)) {  // apart: nothing to resolve
    if (op == RegionOp::Intersection) return Outline{};
    if (op == RegionOp::Difference) return a;
    Outline u = a;
    u.contours.insert(u.contours.end(), b.contours.begin(), b.contours.end());
    return u;
  }
  Outline both = a;
  for (const Contour& c : b.contours) {
    if (op != RegionOp::Difference) {
      both.contours.push_back(c);
      continue;
    }
    Contour r;  // reversed: segments in the opposite order, each from its end to its start
    for (auto it = c.segments.rbegin(); it != c.segments.rend(); ++it) {
      Segment s = *it;
      std::swap(s.p[0], s.p[s.kind == Segment::Line ? 1 : 2]);
      r.segments.push_back(s);
    }
    both.contours.push_back(std::move(r));
  }
  both.fill = op == RegionOp::Union          ? FillRule::NonZero
              : op == RegionOp::Intersection ? FillRule::AtLeastTwo
                                             : FillRule::Positive;
  return resolveWith(both, both.fill);
}

// The tight box: end points and the extremes of each curve (where a coordinate's derivative
// is 0 inside the segment).
Box outlineBounds(const Outline& o) {
  Box b{1e300, 1e300, -1e300, -1e300};
  auto add = [&](Vec2 p) { b = {std::min(b.x0, p.x), std::min(b.y0, p.y), std::max(b.x1, p.x), std::max(b.y1, p.y)}; };
  for (const Contour& c : o.contours)
    for (const Segment& s : c.segments) {
      add(s.p[0]);
      add(s.end());
      if (s.kind == Segment::Line) continue;
      for (int axis = 0; axis < 2; ++axis) {
        auto coord = [&](int k) { return axis ? s.p[k].y : s.p[k].x; };
        double roots[2];
        int n = 0;
        if (s.kind == Segment::Quadratic) {
          const double den = coord(0) - 2 * coord(1) + coord(2);
          if (den != 0) roots[n++] = (coord(0) - coord(1)) / den;
        } else {
          // B'(t)/3 = (p1 - p0)(1-t)^2 + 2 (p2 - p1)(1-t) t + (p3 - p2) t^2 = qa t^2 + qb t + qc
          const double d0 = coord(1) - coord(0), d1 = coord(2) - coord(1), d2 = coord(3) - coord(2);
          const double qa = d0 - 2 * d1 + d2, qb = 2 * (d1 - d0), qc = d0;
          if (std::abs(qa) < 1e-300) {
            if (qb != 0) roots[n++] = -qc / qb;
          } else if (const double disc = qb * qb - 4 * qa * qc; disc >= 0) {
            roots[n++] = (-qb + std::sqrt(disc)) / (2 * qa);
            roots[n++] = (-qb - std::sqrt(disc)) / (2 * qa);
          }
        }
        for (int k = 0; k < n; ++k)
          if (roots[k] > 0 && roots[k] < 1) add(segmentAt(s, roots[k]));
      }
    }
  return b;
}

}  // namespace meshtext::svg
