// Fill-region resolution (docs/DESIGN.md §1): overlapping contours -> non-crossing loops that bound
// exactly the filled region, oriented with the fill on the left.
//
//  1. Every pair of pieces whose hulls overlap is intersected: line-line (parametric),
//     quadratic-line (the line's implicit equation on the quadratic: a quadratic in t), and
//     quadratic-quadratic (recursive subdivision until both are flat within eps/4, then the
//     chords are intersected). End points lying on another piece (T-junctions, touches) and
//     coincident stretches (collinear lines, duplicate curves) are found explicitly.
//  2. All end points and split points go into one point set in which points closer than eps
//     are the same point (snapping), so pieces that meet share exactly equal end points.
//  3. Every piece is cut at its split points (quadratic sub-curves by blossoming).
//  4. Coincident pieces (same end points, same control point within eps) form one group; the
//     group's net direction count d is the jump of winding number across it.
//  5. The winding number just beside each group comes from a ray cast from the group's
//     midpoint (+x, or +y where the piece runs nearly horizontally) counting every other
//     crossing; left = right + d. Groups whose sides are one filled, one not are kept, turned
//     so that the fill is on the left. Groups that meet only each other at a point share their
//     windings, so one ray per chain of such groups is enough.
#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <unordered_map>

#include "glyph/stages.h"

namespace meshtext::detail {

namespace {

// ---- point set with snapping ----------------------------------------------------------------

struct PointSet {
  double eps;
  std::vector<Vec2> pos;
  std::vector<uint32_t> next;   // chain of points in the same hash slot
  std::vector<uint32_t> heads;  // open hash of grid cells (size a power of two), UINT32_MAX = empty
  uint32_t mask = 0;

  PointSet(double e, size_t expected) : eps(e) {
    size_t size = 64;
    while (size < 4 * expected) size *= 2;
    heads.assign(size, UINT32_MAX);
    mask = uint32_t(size - 1);
    pos.reserve(expected);
    next.reserve(expected);
  }
  uint32_t slot(int64_t cx, int64_t cy) const {
    return uint32_t((uint64_t(cx) * 0x9E3779B97F4A7C15ull ^ uint64_t(cy) * 0xC2B2AE3D27D4EB4Full) >> 40) & mask;
  }
  uint32_t add(Vec2 p) {
    const double cell = 2 * eps;  // a point within eps lies in this cell or a neighbour
    const int64_t cx = int64_t(std::floor(p.x / cell)), cy = int64_t(std::floor(p.y / cell));
    uint32_t best = UINT32_MAX;
    double bestD = eps;
    for (int64_t dx = -1; dx <= 1; ++dx)
      for (int64_t dy = -1; dy <= 1; ++dy)
        for (uint32_t id = heads[slot(cx + dx, cy + dy)]; id != UINT32_MAX; id = next[id]) {
          const double d = length(pos[id] - p);  // slots may mix cells: compare distances only
          if (d <= bestD) bestD = d, best = id;
        }
    if (best != UINT32_MAX) return best;
    const uint32_t id = uint32_t(pos.size());
    pos.push_back(p);
    uint32_t& head = heads[slot(cx, cy)];
    next.push_back(head);
    head = id;
    return id;
  }
};

// ---- pieces as curves -----------------------------------------------------------------------

Vec2 at(const Piece& p, double t) { return p.line ? lerp(p.a, p.b, t) : quadAt(p.a, p.c, p.b, t); }
Vec2 tangent(const Piece& p, double t) { return p.line ? p.b - p.a : 2.0 * ((1 - t) * (p.c - p.a) + t * (p.b - p.c)); }
// Sub-curve on [t0, t1] (geometry.h's splitQuadratic; a line's control point stays its midpoint).
Piece subPiece(const Piece& p, double t0, double t1) {
  if (!p.line) return {splitQuadratic(p, t0, t1), false};
  const Vec2 a = lerp(p.a, p.b, t0), b = lerp(p.a, p.b, t1);
  return {{a, 0.5 * (a + b), b}, true};
}

int hull(const Piece& p, Vec2 out[3]) {
  out[0] = p.a;
  if (p.line) {
    out[1] = p.b;
    return 2;
  }
  out[1] = p.c;
  out[2] = p.b;
  return 3;
}

// Closest parameter on p to q (lines exactly; quadratics by sampling, then Newton on the
// derivative of the squared distance).
double closestParam(const Piece& p, Vec2 q) {
  if (p.line) {
    const Vec2 d = p.b - p.a;
    const double l2 = dot(d, d);
    return l2 == 0 ? 0 : std::clamp(dot(q - p.a, d) / l2, 0.0, 1.0);
  }
  double best = 0, bestD = 1e300;
  for (int i = 0; i <= 16; ++i) {
    const double t = i / 16.0;
    const double d = dot(at(p, t) - q, at(p, t) - q);
    if (d < bestD) bestD = d, best = t;
  }
  const Vec2 dd = 2.0 * (p.a - 2.0 * p.c + p.b);  // second derivative
  double t = best;
  for (int it = 0; it < 8; ++it) {
    const Vec2 r = at(p, t) - q, d1 = tangent(p, t);
    const double g = dot(r, d1), h = dot(d1, d1) + dot(r, dd);
    if (h <= 0) break;
    t = std::clamp(t - g / h, 0.0, 1.0);
  }
  const double dt = dot(at(p, t) - q, at(p, t) - q);
  return dt <= bestD ? t : best;
}

// ---- intersections --------------------------------------------------------------------------

struct Hit {
  double t, u;  // parameters on the first and second piece
  Vec2 p;
};

void lineLine(const Piece& A, const Piece& B, double eps, std::vector<Hit>& out) {
  const Vec2 d1 = A.b - A.a, d2 = B.b - B.a;
  const double den = cross(d1, d2);
  const double l1 = length(d1), l2 = length(d2);
  if (std::abs(den) <= 1e-12 * l1 * l2) return;  // parallel: only end point touches (found apart)
  const Vec2 w = B.a - A.a;
  const double t = cross(w, d2) / den, u = cross(w, d1) / den;
  const double m1 = eps / l1, m2 = eps / l2;
  if (t < -m1 || t > 1 + m1 || u < -m2 || u > 1 + m2) return;
  out.push_back({std::clamp(t, 0.0, 1.0), std::clamp(u, 0.0, 1.0), at(A, std::clamp(t, 0.0, 1.0))});
}

// Roots in [0, 1] (with a margin) of a t^2 + b t + c, with the tangency (double root) case.
int quadRoots(double a, double b, double c, double margin, double tangentTol, double out[2]) {
  int n = 0;
  auto push = [&](double t) {
    if (t >= -margin && t <= 1 + margin) out[n++] = std::clamp(t, 0.0, 1.0);
  };
  const double scale = std::abs(a) + std::abs(b);
  if (std::abs(a) <= 1e-12 * scale) {
    if (b != 0) push(-c / b);
    return n;
  }
  const double disc = b * b - 4 * a * c;
  if (disc < 0) {
    const double tv = -b / (2 * a);  // the extremum: a touch if it comes within tangentTol
    const double fv = (a * tv + b) * tv + c;
    if (std::abs(fv) <= tangentTol) push(tv);
    return n;
  }
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  push(q / a);
  if (q != 0) push(c / q);
  return n;
}

void quadLine(const Piece& Q, const Piece& L, double eps, std::vector<Hit>& out) {
  const Vec2 d = L.b - L.a;
  const double len = length(d);
  const Vec2 n = (1.0 / len) * perp(d);
  const double a = dot(n, Q.a - 2.0 * Q.c + Q.b), b = 2 * dot(n, Q.c - Q.a), c = dot(n, Q.a - L.a);
  double roots[2];
  const double qlen = length(Q.c - Q.a) + length(Q.b - Q.c);
  const int k = quadRoots(a, b, c, eps / qlen, eps, roots);
  for (int i = 0; i < k; ++i) {
    const Vec2 p = at(Q, roots[i]);
    const double s = dot(p - L.a, d) / (len * len);
    if (s < -eps / len || s > 1 + eps / len) continue;
    out.push_back({roots[i], std::clamp(s, 0.0, 1.0), p});
  }
}

struct QQ {
  const Piece* A;
  const Piece* B;
  double eps;
  int budget;  // subdivision steps left: nearly coincident curves would never stop
  std::vector<Hit>* out;

  void run(double a0, double a1, double b0, double b1) {
    if (--budget < 0) return;
    const Piece sa = subPiece(*A, a0, a1), sb = subPiece(*B, b0, b1);
    Vec2 ha[3], hb[3];
    hull(sa, ha);
    hull(sb, hb);
    if (!convexOverlap(ha, 3, hb, 3, -eps)) return;
    const double fa = std::abs(cross(sa.b - sa.a, sa.c - sa.a)) / std::max(length(sa.b - sa.a), 1e-300);
    const double fb = std::abs(cross(sb.b - sb.a, sb.c - sb.a)) / std::max(length(sb.b - sb.a), 1e-300);
    const double sizeA = length(sa.b - sa.a) + fa, sizeB = length(sb.b - sb.a) + fb;
    if ((fa <= eps * 0.25 && fb <= eps * 0.25) || (sizeA <= eps && sizeB <= eps)) {
      // Both flat: intersect the chords; a near miss (parallel chords closer than eps) is a touch.
      Piece ca{{sa.a, {}, sa.b}, true}, cb{{sb.a, {}, sb.b}, true};
      std::vector<Hit> h;
      if (length(ca.b - ca.a) > 0 && length(cb.b - cb.a) > 0) lineLine(ca, cb, eps, h);
      if (h.empty()) {
        // Closest approach between the chords, from their end points.
        double best = eps;
        Hit hit{};
        bool found = false;
        for (int e = 0; e < 2; ++e) {
          const Vec2 pa = e ? ca.b : ca.a;
          const double u = closestParam(cb, pa);
          const double dd = length(at(cb, u) - pa);
          if (dd < best) best = dd, hit = {double(e), u, pa}, found = true;
          const Vec2 pb = e ? cb.b : cb.a;
          const double t = closestParam(ca, pb);
          const double de = length(at(ca, t) - pb);
          if (de < best) best = de, hit = {t, double(e), pb}, found = true;
        }
        if (found) h.push_back(hit);
      }
      for (Hit& x : h) out->push_back({a0 + x.t * (a1 - a0), b0 + x.u * (b1 - b0), x.p});
      return;
    }
    const double am = 0.5 * (a0 + a1), bm = 0.5 * (b0 + b1);
    if (sizeA >= sizeB) {
      run(a0, am, b0, b1);
      run(am, a1, b0, b1);
    } else {
      run(a0, a1, b0, bm);
      run(a0, a1, bm, b1);
    }
  }
};

// ---- ray crossings for winding numbers ------------------------------------------------------

// Crossings of the ray from o towards +x with piece p (coordinates swapped x <-> y when
// `swap`), signed +1 upwards, half-open in y so a vertex on the ray counts once. With
// `skipMid`, the y-monotone part holding t = 1/2 is left out (the ray starts on it).
int rayCrossings(const Piece& p0, Vec2 o, bool swap, bool skipMid) {
  auto sw = [&](Vec2 v) { return swap ? Vec2{v.y, v.x} : v; };
  const Piece p{{sw(p0.a), sw(p0.c), sw(p0.b)}, p0.line};
  const double ymin = std::min({p.a.y, p.b.y, p.line ? p.a.y : p.c.y}),
               ymax = std::max({p.a.y, p.b.y, p.line ? p.a.y : p.c.y});
  if (o.y < ymin || o.y > ymax) return 0;
  if (std::max({p.a.x, p.b.x, p.line ? p.a.x : p.c.x}) <= o.x) return 0;
  double breaks[3] = {0, 1, 1};
  int nb = 2;
  if (!p.line) {
    const double d = p.a.y - 2 * p.c.y + p.b.y;
    if (d != 0) {
      const double t = (p.a.y - p.c.y) / d;
      if (t > 0 && t < 1) breaks[1] = t, nb = 3;
    }
  }
  int w = 0;
  for (int i = 0; i + 1 < nb; ++i) {
    const double t0 = breaks[i], t1 = breaks[i + 1];
    if (skipMid && t0 <= 0.5 && 0.5 <= t1) continue;
    // End points exactly (a + 1 (b - a) need not round to b): pieces that meet must agree on
    // their shared point's y, or the half-open rule counts a vertex twice or never.
    const double y0 = t0 == 0 ? p.a.y : at(p, t0).y, y1 = t1 == 1 ? p.b.y : at(p, t1).y;
    if (y0 == y1) continue;
    const bool up = y1 > y0;
    if (!(o.y >= std::min(y0, y1) && o.y < std::max(y0, y1))) continue;
    double t;
    if (p.line) {
      t = (o.y - p.a.y) / (p.b.y - p.a.y);
    } else {
      // y(t) = (a - 2c + b) t^2 + 2 (c - a) t + a = o.y; the root inside [t0, t1].
      double r[2];
      const int k = quadRoots(p.a.y - 2 * p.c.y + p.b.y, 2 * (p.c.y - p.a.y), p.a.y - o.y, 1e-9, 0, r);
      t = 0.5 * (t0 + t1);
      double bestD = 1e300;
      for (int j = 0; j < k; ++j) {
        const double dd = r[j] < t0 ? t0 - r[j] : r[j] > t1 ? r[j] - t1 : 0;
        if (dd < bestD) bestD = dd, t = std::clamp(r[j], t0, t1);
      }
    }
    if (at(p, t).x > o.x) w += up ? 1 : -1;
  }
  return w;
}

bool filled(int w, FillRule rule) {
  switch (rule) {
    case FillRule::NonZero: return w != 0;
    case FillRule::EvenOdd: return (w & 1) != 0;
    case FillRule::Positive: return w > 0;
    case FillRule::AtLeastTwo: return w >= 2;
  }
  return false;
}

// Step 1: every pair of pieces whose boxes (widened by eps) overlap is intersected; the points
// found go into `points`, and each piece gets a Split per point in its interior. An Error when
// two curves run within eps of each other without meeting (subdivision would never stop).
struct Split {
  uint32_t piece;
  uint32_t id;  // point id in the PointSet
  double t;     // parameter on the piece
};
Expected<std::vector<Split>> findSplits(const std::vector<Piece>& input, double eps, PointSet& points,
                                        const std::vector<uint32_t>& startId, const std::vector<uint32_t>& endId) {
  const size_t n = input.size();
  std::vector<Split> splits;
  std::vector<Box> box(n);
  for (size_t i = 0; i < n; ++i) {
    Vec2 h[3];
    box[i] = widened(boxOf(h, hull(input[i], h)), eps);
  }
  std::vector<uint32_t> order;
  std::vector<Hit> hits;
  auto record = [&](uint32_t i, uint32_t j, const Hit& h) {
    const uint32_t id = points.add(h.p);
    if (id != startId[i] && id != endId[i]) splits.push_back({i, id, h.t});
    if (id != startId[j] && id != endId[j]) splits.push_back({j, id, h.u});
  };
  bool tooClose = false;
  sweepBoxes(box, 0.0, order, [&](uint32_t i, uint32_t j) {
    if (tooClose || box[j].y0 > box[i].y1 || box[i].y0 > box[j].y1) return;
    const Piece &A = input[i], &B = input[j];
    Vec2 ha[3], hb[3];
    const int na = hull(A, ha), nb = hull(B, hb);
    if (!convexOverlap(ha, na, hb, nb, -eps)) return;  // farther apart than eps
    // End points on the other piece (T-junctions, touches, coincident stretches).
    // An end point shared with the other piece's end needs no split; one outside the other's
    // box (widened by eps) cannot lie on it.
    const uint32_t ea[2] = {startId[i], endId[i]}, eb[2] = {startId[j], endId[j]};
    double onA[4];  // parameters on A of the end points (of either piece) that lie on the other
    int ends = 0;
    for (int e = 0; e < 2; ++e) {
      const Vec2 pa = e ? A.b : A.a;
      if (ea[e] == eb[0] || ea[e] == eb[1]) onA[ends++] = double(e);
      else if (inBox(box[j], pa)) {
        const double u = closestParam(B, pa);
        if (length(at(B, u) - pa) <= eps) record(i, j, {double(e), u, pa}), onA[ends++] = double(e);
      }
      const Vec2 pb = e ? B.b : B.a;
      if (eb[e] != ea[0] && eb[e] != ea[1] && inBox(box[i], pb)) {
        const double t = closestParam(A, pb);
        if (length(at(A, t) - pb) <= eps) record(i, j, {t, double(e), pb}), onA[ends++] = t;
      }
    }
    // Hulls that only touch: the pieces can meet only at those end points.
    if (!convexOverlap(ha, na, hb, nb, 1e-12 * (std::abs(A.a.x) + std::abs(A.a.y) + 1))) return;
    hits.clear();
    if (A.line && B.line) {
      lineLine(A, B, eps, hits);
    } else if (!A.line && B.line) {
      quadLine(A, B, eps, hits);
    } else if (A.line && !B.line) {
      quadLine(B, A, eps, hits);
      for (Hit& h : hits) std::swap(h.t, h.u);
    } else {
      // Coincident curves (same parabola stretch): the end point checks found their overlap
      // ends; subdividing them would never stop.
      const double tm = 0.5, um = closestParam(B, at(A, tm));
      auto onB = [&](double t) { return length(at(B, closestParam(B, at(A, t))) - at(A, t)) <= eps; };
      bool coincident = length(at(B, um) - at(A, tm)) <= eps &&
                        length(at(A, closestParam(A, at(B, 0.5))) - at(B, 0.5)) <= eps && onB(0.25) && onB(0.75);
      // Pieces of one curve cut at different points (two regions resolved from the same
      // outline) share a stretch between end points that lie on the other piece: the same
      // parabola there, and so nowhere else do they meet.
      if (!coincident && ends >= 2) {
        const double t0 = *std::min_element(onA, onA + ends), t1 = *std::max_element(onA, onA + ends);
        coincident = t1 - t0 > 1e-6 && onB(t0 + 0.25 * (t1 - t0)) && onB(0.5 * (t0 + t1)) && onB(t0 + 0.75 * (t1 - t0));
      }
      if (!coincident) {
        QQ qq{&A, &B, eps, 4096, &hits};
        qq.run(0, 1, 0, 1);
        if (qq.budget < 0) {
          tooClose = true;
          return;
        }
      }
    }
    for (const Hit& h : hits) record(i, j, h);
  });
  if (tooClose)
    return Error{"two curves run within " + std::to_string(eps) + " font units of each other without meeting"};
  return splits;
}

// A piece between two points of the point set.
struct Cut {
  Piece p;
  uint32_t a, b;  // point ids
};

// Steps 2-3: every piece cut at its split points (sorted along it), the pieces' ends snapped
// to the point set; a cut whose control point lies within eps of its chord is a line.
// `intersections` counts the points that split some piece in its interior.
std::vector<Cut> cutPieces(const std::vector<Piece>& input, double eps, const PointSet& points,
                           const std::vector<uint32_t>& startId, const std::vector<uint32_t>& endId,
                           std::vector<Split>& splits, uint32_t& intersections) {
  const size_t n = input.size();
  std::vector<Cut> cuts;
  cuts.reserve(n * 2);
  std::sort(splits.begin(), splits.end(),
            [](const Split& x, const Split& y) { return x.piece != y.piece ? x.piece < y.piece : x.t < y.t; });
  std::vector<uint8_t> splitsSomething(points.pos.size(), 0);
  for (const Split& x : splits) intersections += !splitsSomething[x.id], splitsSomething[x.id] = 1;
  size_t next = 0;
  for (uint32_t i = 0; i < n; ++i) {
    double t0 = 0;
    uint32_t id0 = startId[i];
    auto emit = [&](double t1, uint32_t id1) {
      if (id1 == id0) return;
      Piece p = subPiece(input[i], t0, t1);
      p.a = points.pos[id0];
      p.b = points.pos[id1];
      if (p.line) p.c = 0.5 * (p.a + p.b);
      else if (std::abs(cross(p.b - p.a, p.c - p.a)) <= eps * length(p.b - p.a)) p.line = true, p.c = 0.5 * (p.a + p.b);
      cuts.push_back({p, id0, id1});
      t0 = t1;
      id0 = id1;
    };
    for (; next < splits.size() && splits[next].piece == i; ++next) emit(splits[next].t, splits[next].id);
    emit(1, endId[i]);
  }
  return cuts;
}

// Step 4: groups of coincident cuts (same end points, same control point within 4 eps), each
// with a representative and the net number of cuts running along it.
struct Groups {
  std::vector<uint32_t> groupOf;  // per cut
  std::vector<int> netCount;      // per group: cuts along the representative minus those against it
  std::vector<uint32_t> rep;      // per group: the representative cut
};
// The group among rep[first..] that cut c belongs to (same kind, control points within
// 4 eps), or UINT32_MAX.
uint32_t matchingGroup(const std::vector<Cut>& cuts, const std::vector<uint32_t>& rep, size_t first, const Cut& c,
                       double eps) {
  for (size_t cand = first; cand < rep.size(); ++cand) {
    const Cut& r = cuts[rep[cand]];
    if (r.p.line == c.p.line && (c.p.line || length(r.p.c - c.p.c) <= 4 * eps)) return uint32_t(cand);
  }
  return UINT32_MAX;
}

Groups groupCoincident(const std::vector<Cut>& cuts, double eps) {
  const size_t m = cuts.size();
  Groups out;
  out.groupOf.resize(m);
  // Cuts sorted by their (unordered) end points; coincident ones are neighbours in the order.
  auto endsKey = [&](uint32_t k) {
    return (uint64_t(std::min(cuts[k].a, cuts[k].b)) << 32) | std::max(cuts[k].a, cuts[k].b);
  };
  std::vector<uint32_t> byEnds(m);
  for (uint32_t k = 0; k < m; ++k) byEnds[k] = k;
  std::sort(byEnds.begin(), byEnds.end(), [&](uint32_t x, uint32_t y) { return endsKey(x) < endsKey(y); });
  for (size_t r0 = 0; r0 < m;) {
    size_t r1 = r0;
    while (r1 < m && endsKey(byEnds[r1]) == endsKey(byEnds[r0])) ++r1;
    const size_t firstGroup = out.rep.size();
    for (size_t x = r0; x < r1; ++x) {
      const uint32_t k = byEnds[x];
      const Cut& c = cuts[k];
      uint32_t g = matchingGroup(cuts, out.rep, firstGroup, c, eps);
      if (g == UINT32_MAX) {
        g = uint32_t(out.rep.size());
        out.rep.push_back(k);
        out.netCount.push_back(0);
      }
      out.groupOf[k] = g;
      out.netCount[g] += cuts[out.rep[g]].a == c.a ? 1 : -1;
    }
    r0 = r1;
  }
  return out;
}

// The cuts by the band of the ray axis they span (y, or x for the swapped rays): a ray at
// height h meets only cuts whose extent holds h, and all of those are in h's band. Bands are
// even slices of the cuts' range; the band of a value is monotonic in it, so a cut listed in
// the bands from its minimum's to its maximum's is in every band it could be asked for.
class BandIndex {
 public:
  BandIndex(const std::vector<Cut>& cuts, bool swap) : swap_(swap) {
    const size_t m = cuts.size();
    std::vector<std::array<double, 2>> extent(m);
    double lo = 1e300, hi = -1e300;
    for (size_t k = 0; k < m; ++k) {
      const Piece& p = cuts[k].p;
      const double a = axis(p.a), b = axis(p.b), c = p.line ? a : axis(p.c);
      extent[k] = {std::min({a, b, c}), std::max({a, b, c})};
      lo = std::min(lo, extent[k][0]), hi = std::max(hi, extent[k][1]);
    }
    lo_ = lo;
    // About two cuts a band; fewer bands while long cuts would be listed too many times.
    for (bands_ = int(std::clamp<size_t>(m / 2, 1, 1 << 16));; bands_ = std::max(1, bands_ / 2)) {
      scale_ = hi > lo ? bands_ / (hi - lo) : 0;
      start_.assign(size_t(bands_) + 1, 0);
      size_t total = 0;
      for (const auto& e : extent) total += size_t(band(e[1]) - band(e[0]) + 1);
      if (bands_ == 1 || total <= 8 * m) break;
    }
    for (const auto& e : extent)
      for (int b = band(e[0]); b <= band(e[1]); ++b) ++start_[size_t(b) + 1];
    for (size_t b = 0; b < size_t(bands_); ++b) start_[b + 1] += start_[b];
    ids_.resize(start_.back());
    std::vector<uint32_t> fill(start_.begin(), start_.end() - 1);
    for (uint32_t k = 0; k < m; ++k)
      for (int b = band(extent[k][0]); b <= band(extent[k][1]); ++b) ids_[fill[size_t(b)]++] = k;
  }
  // The cuts a ray at height h (in the ray's frame) may cross.
  std::span<const uint32_t> near(double h) const {
    const int b = band(h);
    return {ids_.data() + start_[size_t(b)], ids_.data() + start_[size_t(b) + 1]};
  }

 private:
  double axis(Vec2 v) const { return swap_ ? v.x : v.y; }
  int band(double v) const {
    const double x = (v - lo_) * scale_;
    return x >= 0 ? int(std::min(x, double(bands_ - 1))) : 0;
  }
  bool swap_;
  double lo_ = 0, scale_ = 0;
  int bands_ = 1;
  std::vector<uint32_t> start_, ids_;
};

// Step 5: the winding numbers left and right of each group's representative: one ray cast per
// chain of groups (points of degree 2), the windings carried along the chain from there.
struct Windings {
  std::vector<int> left, right;  // per group
};
Windings sideWindings(const std::vector<Cut>& cuts, const Groups& groups, size_t pointCount) {
  const size_t ng = groups.rep.size();
  // Degree of each point over groups, for chains.
  std::vector<uint32_t> degree(pointCount, 0);
  std::vector<std::array<uint32_t, 2>> groupsAt(pointCount);  // the first two groups
  for (uint32_t g = 0; g < ng; ++g) {
    const Cut& r = cuts[groups.rep[g]];
    for (uint32_t v : {r.a, r.b})
      if (degree[v]++ < 2) groupsAt[v][degree[v] - 1] = g;
  }

  const BandIndex byY(cuts, false), byX(cuts, true);
  Windings out{std::vector<int>(ng), std::vector<int>(ng)};
  std::vector<int>&wl = out.left, &wr = out.right;
  std::vector<uint8_t> known(ng, 0);
  std::vector<uint32_t> stack;
  for (uint32_t g0 = 0; g0 < ng; ++g0) {
    if (known[g0]) continue;
    const Piece& rp = cuts[groups.rep[g0]].p;
    const Vec2 mid = at(rp, 0.5), tan = tangent(rp, 0.5);
    const bool swap = std::abs(tan.x) > std::abs(tan.y);
    const Vec2 o = swap ? Vec2{mid.y, mid.x} : mid;
    int w = 0;
    for (const uint32_t k : (swap ? byX : byY).near(o.y))
      w += rayCrossings(cuts[k].p, o, swap, groups.groupOf[k] == g0);
    const double ty = swap ? tan.x : tan.y;
    int left, right;  // in the (possibly swapped) frame
    if (ty > 0) right = w, left = w + groups.netCount[g0];
    else left = w, right = w - groups.netCount[g0];
    if (swap) {
      const int l = -right, r = -left;  // mirroring swaps sides and negates windings
      left = l, right = r;
    }
    wl[g0] = left, wr[g0] = right, known[g0] = 1;
    // Along a chain (points of degree 2), the sides keep their windings.
    stack.assign(1, g0);
    while (!stack.empty()) {
      const uint32_t g = stack.back();
      stack.pop_back();
      const Cut& r = cuts[groups.rep[g]];
      for (uint32_t v : {r.a, r.b}) {
        if (degree[v] != 2) continue;
        const uint32_t h = groupsAt[v][0] == g ? groupsAt[v][1] : groupsAt[v][0];
        if (h == g || known[h]) continue;
        const Cut& s = cuts[groups.rep[h]];
        const bool sameWay = (v == r.b && s.a == v) || (v == r.a && s.b == v);
        wl[h] = sameWay ? wl[g] : wr[g];
        wr[h] = sameWay ? wr[g] : wl[g];
        known[h] = 1;
        stack.push_back(h);
      }
    }
  }
  return out;
}

// The kept boundary: groups with exactly one filled side, oriented with the fill on the
// left. An Error when some point is left unbalanced (more boundary in than out).
Expected<std::vector<Piece>> keepOneSided(const std::vector<Cut>& cuts, const Groups& groups, const Windings& w,
                                          FillRule fill, const PointSet& points) {
  std::vector<Piece> out;
  // Keep one-sided groups, fill on the left; check that every point stays balanced.
  std::vector<int> balance(points.pos.size(), 0);
  for (uint32_t g = 0; g < groups.rep.size(); ++g) {
    const bool fl = filled(w.left[g], fill), fr = filled(w.right[g], fill);
    if (fl == fr) continue;
    const Cut& c = cuts[groups.rep[g]];
    Piece p = c.p;
    if (fr) std::swap(p.a, p.b);
    out.push_back(p);
    ++balance[fr ? c.b : c.a];
    --balance[fr ? c.a : c.b];
  }
  for (size_t v = 0; v < balance.size(); ++v)
    if (balance[v] != 0)
      return Error{"fill-region resolution left an open boundary at (" + std::to_string(points.pos[v].x) + ", " +
                   std::to_string(points.pos[v].y) + ")"};
  return out;
}

}  // namespace

Expected<Resolved> resolveFillRegion(const std::vector<Piece>& input, FillRule fill, double eps) {
  const size_t n = input.size();
  Resolved result;
  if (n == 0) return result;
  PointSet points(eps, 2 * n + 16);
  std::vector<uint32_t> startId(n), endId(n);
  for (size_t i = 0; i < n; ++i) {
    startId[i] = points.add(input[i].a);
    endId[i] = points.add(input[i].b);
  }
  // 1. Pairwise intersections, with a box sweep over x.
  Expected<std::vector<Split>> splits = findSplits(input, eps, points, startId, endId);
  if (!splits) return Error{splits.error()};
  // 2-3. Every piece cut at its split points.
  const std::vector<Cut> cuts = cutPieces(input, eps, points, startId, endId, *splits, result.intersections);
  // 4. Groups of coincident cuts; 5. the windings beside them; the one-sided ones kept.
  const Groups groups = groupCoincident(cuts, eps);
  const Windings windings = sideWindings(cuts, groups, points.pos.size());
  Expected<std::vector<Piece>> kept = keepOneSided(cuts, groups, windings, fill, points);
  if (!kept) return Error{kept.error()};
  result.pieces = std::move(*kept);
  return result;
}

}  // namespace meshtext::detail
