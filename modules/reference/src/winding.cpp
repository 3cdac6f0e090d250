// Exact point-in-outline test: the winding number of the original curves (lines,
// quadratics, cubics) around a point. The CPU reference that golden images and glyph checks
// are measured against; it shares nothing with the triangulation.
//
// Method: cast the ray y = p.y towards +x. Each segment is cut at its y-extrema into
// y-monotone pieces; a piece that spans p.y (half-open: lower end in, upper end out, so a
// ray through a vertex counts once) crosses the ray at a t found by bisection on the
// monotone piece (double precision, to within 1e-15 of the piece's t range), and counts
// +1 going up, -1 going down when the crossing lies right of p.
#include <algorithm>
#include <cmath>

#include "meshtext/reference.h"

namespace meshtext {

namespace {

double evalY(const Segment& s, double t) {
  const double u = 1 - t;
  switch (s.kind) {
    case Segment::Line: return u * s.p[0].y + t * s.p[1].y;
    case Segment::Quadratic: return u * u * s.p[0].y + 2 * u * t * s.p[1].y + t * t * s.p[2].y;
    case Segment::Cubic:
      return u * u * u * s.p[0].y + 3 * u * u * t * s.p[1].y + 3 * u * t * t * s.p[2].y + t * t * t * s.p[3].y;
  }
  return 0;
}

double evalX(const Segment& s, double t) {
  const double u = 1 - t;
  switch (s.kind) {
    case Segment::Line: return u * s.p[0].x + t * s.p[1].x;
    case Segment::Quadratic: return u * u * s.p[0].x + 2 * u * t * s.p[1].x + t * t * s.p[2].x;
    case Segment::Cubic:
      return u * u * u * s.p[0].x + 3 * u * u * t * s.p[1].x + 3 * u * t * t * s.p[2].x + t * t * t * s.p[3].x;
  }
  return 0;
}

// Parameters in (0,1) where dy/dt = 0, sorted, with 0 and 1 around them.
int monotoneBreaks(const Segment& s, double out[4]) {
  int n = 0;
  out[n++] = 0;
  if (s.kind == Segment::Quadratic) {
    const double d = s.p[0].y - 2 * s.p[1].y + s.p[2].y;
    if (d != 0) {
      const double t = (s.p[0].y - s.p[1].y) / d;
      if (t > 0 && t < 1) out[n++] = t;
    }
  } else if (s.kind == Segment::Cubic) {
    // dy/dt / 3 = a t^2 + b t + c
    const double y0 = s.p[0].y, y1 = s.p[1].y, y2 = s.p[2].y, y3 = s.p[3].y;
    const double a = -y0 + 3 * y1 - 3 * y2 + y3, b = 2 * (y0 - 2 * y1 + y2), c = y1 - y0;
    double roots[2];
    int k = 0;
    if (std::abs(a) < 1e-12 * (std::abs(b) + std::abs(c) + 1e-300)) {
      if (b != 0) roots[k++] = -c / b;
    } else {
      const double disc = b * b - 4 * a * c;
      if (disc >= 0) {
        const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
        if (q != 0) roots[k++] = c / q;
        roots[k++] = q / a;
      }
    }
    std::sort(roots, roots + k);
    for (int i = 0; i < k; ++i)
      if (roots[i] > 0 && roots[i] < 1 && roots[i] > out[n - 1]) out[n++] = roots[i];
  }
  out[n++] = 1;
  return n;
}

}  // namespace

int windingNumber(const Outline& outline, Vec2 p) {
  int winding = 0;
  for (const Contour& c : outline.contours) {
    for (const Segment& s : c.segments) {
      double breaks[4];
      const int nb = monotoneBreaks(s, breaks);
      for (int i = 0; i + 1 < nb; ++i) {
        double t0 = breaks[i], t1 = breaks[i + 1];
        const double y0 = evalY(s, t0), y1 = evalY(s, t1);
        if (y0 == y1) continue;  // horizontal piece: never crosses a horizontal ray
        const bool up = y1 > y0;
        const double lo = up ? y0 : y1, hi = up ? y1 : y0;
        if (!(p.y >= lo && p.y < hi)) continue;
        // Quick reject: the piece lies left of p (the convex hull of its control points).
        double maxX = s.p[0].x;
        for (int k = 1; k <= (s.kind == Segment::Line ? 1 : s.kind == Segment::Quadratic ? 2 : 3); ++k)
          maxX = std::max(maxX, s.p[k].x);
        if (maxX <= p.x) continue;
        // Bisection on the monotone piece for y(t) = p.y.
        for (int it = 0; it < 64 && t1 - t0 > 1e-15; ++it) {
          const double tm = 0.5 * (t0 + t1);
          const double ym = evalY(s, tm);
          if ((ym < p.y) == up) t0 = tm;
          else t1 = tm;
        }
        if (evalX(s, 0.5 * (t0 + t1)) > p.x) winding += up ? 1 : -1;
      }
    }
  }
  return winding;
}

bool insideOutline(const Outline& outline, Vec2 p) {
  const int w = windingNumber(outline, p);
  switch (outline.fill) {
    case FillRule::NonZero: return w != 0;
    case FillRule::EvenOdd: return (w & 1) != 0;
    case FillRule::Positive: return w > 0;
    case FillRule::AtLeastTwo: return w >= 2;
  }
  return false;
}

}  // namespace meshtext
