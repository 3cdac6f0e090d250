// Pieces from outline segments: the directed boundary pieces that fill-region resolution
// (resolve.cpp) works on (docs/DESIGN.md §1). Segments shorter than eps bound nothing and are
// dropped, the pieces around them kept joined; a quadratic whose control point lies within eps
// of its chord is a line.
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
    const size_t first = out.size();
    // Where the next piece starts: the end of the last piece kept, where the segment starts
    // within eps of it (else the segment's own start: a gap stays a gap). A segment that would
    // end within eps of it bounds nothing and is dropped; measuring from the kept end (not the
    // segment's own start) keeps the pieces joined where a run of short segments adds up to
    // more than eps.
    Vec2 start = c.segments.empty() ? Vec2{} : c.segments.front().p[0];
    for (const Segment& s : c.segments) {
      assert(s.kind != Segment::Cubic && "convert cubics first (cubicsToQuadratics)");
      Piece p;
      p.a = length(s.p[0] - start) <= eps ? start : s.p[0];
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
      start = p.b;
    }
    // Short segments dropped at the end leave the last piece within eps of the first's start:
    // it ends there exactly (the contour is closed); dropped if that leaves it within eps too.
    while (out.size() > first + 1) {
      Piece& last = out.back();
      const Vec2 close = out[first].a;
      if ((last.b.x == close.x && last.b.y == close.y) || length(last.b - close) > eps) break;
      last.b = close;
      if (length(last.b - last.a) > eps) {
        if (last.line || chordDistance(last) <= eps) last.line = true, last.c = 0.5 * (last.a + last.b);
        break;
      }
      out.pop_back();
    }
  }
  return out;
}

}  // namespace meshtext::detail
