// Strokes -> filled outlines of lines and quadratics (SVG 1.1 §11.4; vector.h strokePath).
//
// The stroke is a union of simple closed pieces, each oriented counter-clockwise (positive
// area), so the nonzero rule fills exactly their union and the builder's fill-region
// resolution merges the overlaps:
//
//   band of a segment piece          join at a vertex V (outer side)     cap at an end S
//      a'L ---- L ---- b'L             A ____ M (miter tip)               round:  __
//       |              |               |    /                                   /   S'
//       a ---- P ----- b               V---B     bevel: V A B             S ---+    (half disc)
//       |              |                         round: V A (arc) B             \__
//      a'R ---- R ---- b'R                                                square: S + h d box
//
// P is the centre line, L and R its offsets by h = width / 2 along the left and right normals.
// Bands pass through a and b so that neighbouring pieces share their end edges exactly (the
// resolution then sees coincident edges, not T-junctions). Offsets of a quadratic are
// approximated by quadratics with the offset end points and the curve's end tangents; the
// piece is halved (de Casteljau) while the approximation is more than `tolerance` from the
// true offset P(t) + h n(t) at t = 1/4, 1/2, 3/4 (a parametric distance, so an upper bound of
// the distance between the curves there), or while it turns by more than 45 degrees.
//
// Where an offset side folds (the radius of curvature is smaller than h, so the offset runs
// backwards), the band of that side is not simple. Its swept region is then the two sectors
// around X, the point where the end normals cross: (X, a, P, b) and (X, a', offset, b'). X
// must lie on that side within h of both ends; where it does not (the curvature is high only
// in part of the piece, as next to a handle on an end point), the piece is halved until it
// does, and at the deepest cut it stays a band.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "glyph/stages.h"
#include "meshtext/vector.h"

namespace meshtext {

using namespace detail;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kMaxDepth = 14;               // halvings of one segment (16,384 pieces at most)
constexpr double kMaxTurnCos = 0.70710678;  // pieces turn by at most 45 degrees

Vec2 unit(Vec2 v) {
  const double l = length(v);
  return l > 0 ? (1 / l) * v : Vec2{0, 0};
}
Vec2 leftNormal(Vec2 unitTangent) { return perp(unitTangent); }

Vec2 startTangent(const Quadratic& q) { return unit(length(q.c - q.a) > 0 ? q.c - q.a : q.b - q.a); }
Vec2 endTangent(const Quadratic& q) { return unit(length(q.b - q.c) > 0 ? q.b - q.c : q.b - q.a); }

// Where the lines p + s d and q + t e meet; false when (nearly) parallel.
bool intersectLines(Vec2 p, Vec2 d, Vec2 q, Vec2 e, Vec2& out) {
  const double den = cross(d, e);
  if (std::abs(den) < 1e-12 * length(d) * length(e)) return false;
  out = p + (cross(q - p, e) / den) * d;
  return true;
}

// A closed contour under construction.
struct Builder {
  std::vector<Segment> segs;
  Vec2 pen;
  void move(Vec2 p) {
    segs.clear();
    pen = p;
  }
  void line(Vec2 p) {
    if (p.x != pen.x || p.y != pen.y) segs.push_back({Segment::Line, {pen, p, {}, {}}});
    pen = p;
  }
  void quad(Vec2 c, Vec2 p) {
    segs.push_back({Segment::Quadratic, {pen, c, p, {}}});
    pen = p;
  }
};

struct Stroker {
  double h, tol;
  StrokeStyle style;
  Outline out;

  // Closes `b` and adds it with positive area (reversed when it came out clockwise).
  void emit(Builder& b) {
    if (!b.segs.empty()) b.line(b.segs.front().p[0]);
    if (b.segs.size() < 2) return;
    Outline one;
    one.contours.push_back({b.segs});
    const double area = outlineArea(one);
    if (std::abs(area) < 1e-18) return;
    Contour& c = one.contours.front();
    if (area < 0) {
      std::reverse(c.segments.begin(), c.segments.end());
      for (Segment& s : c.segments) std::swap(s.p[0], s.p[s.kind == Segment::Line ? 1 : 2]);
    }
    out.contours.push_back(std::move(c));
  }

  // Offset of q by s * h along the left normal, as one quadratic (end tangents kept).
  Quadratic offset(const Quadratic& q, Vec2 n0, Vec2 n1, double s) const {
    const Vec2 a = q.a + (s * h) * n0, b = q.b + (s * h) * n1;
    Vec2 c;
    if (!intersectLines(a, startTangent(q), b, endTangent(q), c)) c = 0.5 * (a + b);
    return {a, c, b};
  }
  double offsetError(const Quadratic& q, const Quadratic& o, double s) const {
    double e = 0;
    for (double t : {0.25, 0.5, 0.75}) {
      const Vec2 p = quadAt(q.a, q.c, q.b, t) + (s * h) * leftNormal(unit(quadDerivative(q, t)));
      e = std::max(e, length(quadAt(o.a, o.c, o.b, t) - p));
    }
    return e;
  }
  // The side s (+1 left, -1 right) folds where 1 - s h k(t) < 0 (k: signed curvature).
  bool folds(const Quadratic& q, double s) const {
    const Vec2 d2 = 2 * (q.a - 2 * q.c + q.b);
    for (double t : {0.0, 0.5, 1.0}) {
      const Vec2 d = quadDerivative(q, t);
      const double l = length(d);
      if (l == 0) return true;
      if (1 - s * h * cross(d, d2) / (l * l * l) < 0) return true;
    }
    return false;
  }

  // Where the end normals of a piece that folds on side s cross: X, within h of both ends on
  // that side (so the two sectors around it hold the swept normals). False where they cross
  // farther or behind: the curvature is high only in a part of the piece (near a handle on an
  // end point: the speed goes to 0 there while the piece barely turns), and the sectors around
  // so far a point would fill far past the stroke.
  bool foldCentre(const Quadratic& q, Vec2 n0, Vec2 n1, double s, Vec2& x) const {
    if (!intersectLines(q.a, n0, q.b, n1, x)) return false;
    const double reach = h * (1 + 1e-9), along0 = s * dot(x - q.a, n0), along1 = s * dot(x - q.b, n1);
    return along0 > 0 && along0 <= reach && along1 > 0 && along1 <= reach;
  }

  // One piece of the centre line with its offsets, n0/n1 the unit left normals at its ends.
  void piece(const Quadratic& q, Vec2 n0, Vec2 n1, int depth) {
    const Quadratic L = offset(q, n0, n1, 1), R = offset(q, n0, n1, -1);
    const bool turnsTooMuch = dot(startTangent(q), endTangent(q)) < kMaxTurnCos;
    const bool foldL = folds(q, 1), foldR = folds(q, -1);
    Vec2 xL{}, xR{};
    const bool centreL = foldL && foldCentre(q, n0, n1, 1, xL), centreR = foldR && foldCentre(q, n0, n1, -1, xR);
    // A fold without its centre is cut until its part that folds has one.
    const bool foldApart = (foldL && !centreL) || (foldR && !centreR);
    if (depth < kMaxDepth &&
        (turnsTooMuch || foldApart || std::max(offsetError(q, L, 1), offsetError(q, R, -1)) > tol)) {
      const Quadratic first = splitQuadratic(q, 0, 0.5), second = splitQuadratic(q, 0.5, 1);
      const Vec2 nm = leftNormal(unit(second.c - first.c));  // the tangent at t = 1/2, shared by both halves
      piece(first, n0, nm, depth + 1);
      piece(second, nm, n1, depth + 1);
      return;
    }
    Builder b;
    // Each side as a half band a -> b along P, out to the offset's end, back along it; where it
    // folds, the two sectors around the centre (at the deepest cut without a centre: the band,
    // its fold no wider than the piece's turn allows).
    for (double s : {1.0, -1.0}) {
      const Quadratic& o = s > 0 ? L : R;
      const Vec2 x = s > 0 ? xL : xR;
      if (s > 0 ? centreL : centreR) {
        b.move(x);
        b.line(q.a);
        b.quad(q.c, q.b);
        emit(b);
        b.move(x);
        b.line(o.a);
        b.quad(o.c, o.b);
        emit(b);
        continue;
      }
      b.move(q.a);
      b.quad(q.c, q.b);
      b.line(o.b);
      b.quad(o.c, o.a);
      emit(b);
    }
  }

  void lineBand(Vec2 a, Vec2 b, Vec2 n) {
    Builder r;
    r.move(a);
    r.line(a + h * n);
    r.line(b + h * n);
    r.line(b);
    r.line(b - h * n);
    r.line(a - h * n);
    emit(r);
  }

  // Circular arc around `centre` from `from` (radius h) through `sweep` radians.
  void arc(Builder& b, Vec2 centre, Vec2 from, double sweep) {
    const Vec2 d = from - centre;
    std::vector<Segment> segs;
    appendEllipseArc(segs, centre, h, h, 0, std::atan2(d.y, d.x), sweep, tol);
    for (Segment& s : segs) b.quad(s.p[1], s.p[2]);
  }

  // Join at V from incoming direction d0 to outgoing d1 (unit tangents).
  void join(Vec2 v, Vec2 d0, Vec2 d1) {
    const double turn = std::atan2(cross(d0, d1), dot(d0, d1));  // signed, (-pi, pi]
    if (std::abs(turn) < 1e-9) return;
    const double s = turn > 0 ? -1 : 1;  // the outer side: away from the turn
    const Vec2 a = v + (s * h) * leftNormal(d0), b = v + (s * h) * leftNormal(d1);
    Builder w;
    w.move(v);
    w.line(a);
    if (style.join == LineJoin::Round) {
      arc(w, v, a, turn);  // the outer normal turns with the tangent: a to b around the outside
    } else if (style.join == LineJoin::Miter && std::abs(turn) < kPi - 1e-9 &&
               1 / std::cos(turn / 2) <= style.miterLimit) {
      // Miter length / width = 1 / sin(theta / 2) with theta = pi - |turn| the angle between
      // the segments (SVG 1.1 §11.4 stroke-miterlimit).
      Vec2 tip;
      if (intersectLines(a, d0, b, d1, tip)) w.line(tip);
    } else if (style.join == LineJoin::MiterClip) {
      // SVG 2 §13.5.4 miter-clip: the miter cut by the line perpendicular to the bisector at
      // miterlimit * width / 2 from the vertex (the whole miter when it is shorter than that).
      const Vec2 out = a + b - 2.0 * v;
      const Vec2 m = length(out) > 1e-12 * h ? (1 / length(out)) * out : d0;  // a full reversal: straight on
      const double limit = style.miterLimit * h, along0 = dot(d0, m), along1 = -dot(d1, m);
      Vec2 tip;
      if (std::abs(turn) < kPi - 1e-9 && intersectLines(a, d0, b, d1, tip) && dot(tip - v, m) <= limit) {
        w.line(tip);
      } else if (along0 > 1e-12 && along1 > 1e-12) {
        w.line(a + ((limit - dot(a - v, m)) / along0) * d0);
        w.line(b - ((limit - dot(b - v, m)) / along1) * d1);
      }
    }
    w.line(b);
    emit(w);
  }

  // Cap at end point p where the stroke leaves in direction `out` (unit, pointing away).
  void cap(Vec2 p, Vec2 outward) {
    const Vec2 n = leftNormal(outward);
    Builder c;
    if (style.cap == LineCap::Square) {
      c.move(p);
      c.line(p + h * n);
      c.line(p + h * n + h * outward);
      c.line(p - h * n + h * outward);
      c.line(p - h * n);
      emit(c);
    } else if (style.cap == LineCap::Round) {
      c.move(p);
      c.line(p + h * n);
      arc(c, p, p + h * n, -kPi);
      emit(c);
    }
  }

  // A subpath without length: round caps give a disc, square caps a square along the x axis.
  void zeroLength(Vec2 p) {
    if (style.cap == LineCap::Butt) return;
    Builder c;
    if (style.cap == LineCap::Round) {
      c.move(p + Vec2{h, 0});
      arc(c, p, p + Vec2{h, 0}, 2 * kPi);
    } else {
      c.move(p + Vec2{-h, -h});
      c.line(p + Vec2{h, -h});
      c.line(p + Vec2{h, h});
      c.line(p + Vec2{-h, h});
    }
    emit(c);
  }
};

// Lines and quadratics of one subpath, zero-length pieces dropped; a collinear quadratic
// whose control point lies beyond an end becomes two lines (it turns back there).
std::vector<Quadratic> centreLine(const Subpath& sp, double tolerance, std::vector<bool>& isLine) {
  Outline o;
  o.contours.push_back({sp.segments});
  const Outline q = cubicsToQuadratics(o, tolerance);
  std::vector<Quadratic> out;
  auto add = [&](Vec2 a, Vec2 c, Vec2 b, bool line) {
    if (a.x == b.x && a.y == b.y && (line || (c.x == a.x && c.y == a.y))) return;
    out.push_back({a, c, b});
    isLine.push_back(line);
  };
  for (const Segment& s : q.contours.front().segments) {
    if (s.kind == Segment::Line) {
      add(s.p[0], lerp(s.p[0], s.p[1], 0.5), s.p[1], true);
      continue;
    }
    const Vec2 a = s.p[0], c = s.p[1], b = s.p[2];
    const double chord = length(b - a);
    if (std::abs(cross(c - a, b - a)) > 1e-9 * std::max(chord * chord, dot(c - a, c - a))) {
      add(a, c, b, false);
      continue;
    }
    // Collinear: the curve runs from a to its extreme point (derivative zero) and back to b.
    const Vec2 d = a - 2 * c + b;
    const double dd = dot(d, d), t = dd > 0 ? dot(a - c, d) / dd : -1;
    if (t > 0 && t < 1) {
      const Vec2 e = quadAt(a, c, b, t);
      add(a, lerp(a, e, 0.5), e, true);
      add(e, lerp(e, b, 0.5), b, true);
    } else {
      add(a, lerp(a, b, 0.5), b, true);
    }
  }
  return out;
}

}  // namespace

Outline strokePath(const Path& path, const StrokeStyle& style, double tolerance) {
  Stroker st{style.width / 2, tolerance, style, {}};
  st.out.fill = FillRule::NonZero;
  if (!(style.width > 0)) return st.out;
  for (const Subpath& sp : path) {
    std::vector<bool> isLine;
    const std::vector<Quadratic> qs = centreLine(sp, tolerance / 2, isLine);
    if (qs.empty()) {
      // SVG 1.1 §11.4: a lone moveto is not stroked; a zero-length subpath gets its caps.
      if (!sp.segments.empty() || sp.closed) st.zeroLength(sp.start);
      continue;
    }
    for (size_t i = 0; i < qs.size(); ++i) {
      const Quadratic& q = qs[i];
      if (isLine[i]) st.lineBand(q.a, q.b, leftNormal(unit(q.b - q.a)));
      else st.piece(q, leftNormal(startTangent(q)), leftNormal(endTangent(q)), 0);
      if (i + 1 < qs.size()) st.join(q.b, endTangent(q), startTangent(qs[i + 1]));
    }
    if (sp.closed) {
      st.join(qs.back().b, endTangent(qs.back()), startTangent(qs.front()));
    } else {
      st.cap(qs.front().a, -1 * startTangent(qs.front()));
      st.cap(qs.back().b, endTangent(qs.back()));
    }
  }
  return st.out;
}

}  // namespace meshtext
