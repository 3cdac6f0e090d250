// Pieces from outline segments: the directed boundary pieces that fill-region resolution
// (resolve.cpp) works on (docs/DESIGN.md §1). Zero-length segments bound nothing and are
// dropped; a quadratic whose control point lies within eps of its chord is a line.
#include <algorithm>
#include <cassert>
#include <cmath>

#include "glyph/stages.h"

namespace meshtext::detail {

double outlineExtent(const Outline& outline) {
  double extent = 0;
  for (const Contour& c : outline.contours)
    for (const Segment& s : c.segments)
      for (int k = 0; k < s.pointCount(); ++k) extent = std::max({extent, std::abs(s.p[k].x), std::abs(s.p[k].y)});
  return extent;
}

std::vector<Piece> piecesFromOutline(const Outline& outline, double eps) {
  std::vector<Piece> out;
  for (const Contour& c : outline.contours) {
    for (const Segment& s : c.segments) {
      assert(s.kind != Segment::Cubic && "convert cubics first (cubicsToQuadratics)");
      Piece p;
      p.a = s.p[0];
      p.b = s.end();
      if (s.kind == Segment::Quadratic) {
        p.c = s.p[1];
        p.line = false;
      }
      // A zero-length segment (or a quadratic that goes out and comes back) bounds nothing.
      if (length(p.b - p.a) <= eps) continue;
      if (!p.line && chordDistance(p) <= eps) p.line = true;
      if (p.line) p.c = 0.5 * (p.a + p.b);
      out.push_back(p);
    }
  }
  return out;
}

}  // namespace meshtext::detail
