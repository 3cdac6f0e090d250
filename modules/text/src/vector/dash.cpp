// Dashes (svg.h): a path cut into the dashes of stroke-dasharray, SVG 1.1 §11.4 and SVG 2
// §13.5.7 "Dashing": the pattern (dash, gap, dash, ...) is laid along each subpath from its
// start, shifted by stroke-dashoffset, and restarts on every subpath; a dash that crosses a
// vertex keeps the join. Each dash becomes an open subpath the stroker caps; on a closed
// subpath a dash running through the start point is one dash (joined there, not capped), as
// cairo and so librsvg draw it. Curves are cut at parameters found by arc length: a table of
// chord lengths, inverted by linear interpolation (within `tolerance` of the true lengths).
#include <algorithm>
#include <cmath>
#include <numeric>

#include "vector/svg.h"

namespace meshtext::svg {

namespace {

// The blossom of a segment (de Casteljau with one parameter per level): the control points
// of the part on [t0, t1] are f(t0,t0,t0), f(t0,t0,t1), f(t0,t1,t1), f(t1,t1,t1).
Segment subSegment(const Segment& s, double t0, double t1) {
  Segment out = s;
  if (s.kind == Segment::Line) {
    out.p[0] = lerp(s.p[0], s.p[1], t0);
    out.p[1] = lerp(s.p[0], s.p[1], t1);
    return out;
  }
  const int degree = s.kind == Segment::Quadratic ? 2 : 3;
  auto blossom = [&](int ones) {  // `ones` of the `degree` parameters are t1, the rest t0
    Vec2 q[4] = {s.p[0], s.p[1], s.p[2], s.p[3]};
    for (int level = 0; level < degree; ++level) {
      const double t = level < ones ? t1 : t0;
      for (int k = 0; k < degree - level; ++k) q[k] = lerp(q[k], q[k + 1], t);
    }
    return q[0];
  };
  for (int k = 0; k <= degree; ++k) out.p[k] = blossom(k);
  return out;
}

// Cumulative chord lengths at t = k / n.
struct LengthTable {
  std::vector<double> at;
  double total() const { return at.back(); }
  // The parameter at arc length `s` along the segment.
  double param(double s) const {
    const size_t n = at.size() - 1;
    const size_t k = size_t(std::upper_bound(at.begin(), at.end(), s) - at.begin());
    if (k == 0) return 0;
    if (k > n) return 1;
    const double span = at[k] - at[k - 1];
    return (double(k - 1) + (span > 0 ? (s - at[k - 1]) / span : 0)) / double(n);
  }
};

LengthTable measure(const Segment& s, double tolerance) {
  LengthTable t;
  const int degree = s.kind == Segment::Line ? 1 : s.kind == Segment::Quadratic ? 2 : 3;
  double hull = 0;  // the control polygon's length bounds the arc's
  for (int k = 0; k < degree; ++k) hull += length(s.p[k + 1] - s.p[k]);
  // n chords of a curve of length L and curvature ~1/L are short by about L / n^2.
  const int n = degree == 1 ? 1 : std::clamp(int(std::ceil(std::sqrt(hull / std::max(tolerance, 1e-12)))), 8, 1024);
  t.at.resize(size_t(n) + 1);
  // Measured from the start point: far from the origin (a coordinate of 1e92 and a radius of
  // 16) the curve's points round by more than the curve is long, and those chords once made
  // a length of 1e77, millions of dashes, for a path the dash count check had let through.
  Segment local = s;
  for (int k = 0; k <= degree; ++k) local.p[k] = s.p[k] - s.p[0];
  Vec2 prev{0, 0};
  t.at[0] = 0;
  for (int k = 1; k <= n; ++k) {
    const Vec2 p = segmentAt(local, double(k) / n);
    t.at[size_t(k)] = t.at[size_t(k) - 1] + length(p - prev);
    prev = p;
  }
  // The arc is never longer than its control polygon (what the dash count check bounds).
  if (const double total = t.total(); total > hull)
    for (double& a : t.at) a *= hull / total;
  return t;
}

}  // namespace

Path dashPath(const Path& path, const std::vector<double>& dashes, double offset, double tolerance) {
  const double period = std::accumulate(dashes.begin(), dashes.end(), 0.0);
  // The caller bounds the dashes; this bounds the steps where rounding would stall them (a
  // dash below the precision of the length walked so far).
  constexpr size_t kMaxSteps = size_t(1) << 22;
  size_t steps = 0;
  Path out;
  for (const Subpath& sp : path) {
    // Where the pattern stands at the subpath's start.
    size_t i = 0;
    double phase = std::fmod(offset, period);
    if (phase < 0) phase += period;
    while (phase >= dashes[i] && phase > 0) phase -= dashes[i], i = (i + 1) % dashes.size();
    double left = dashes[i] - phase;
    bool on = i % 2 == 0, cutOnce = false;
    const size_t first = out.size();
    const bool startsOn = on;
    if (on) out.push_back({sp.start, {}, false});
    for (const Segment& s : sp.segments) {
      const LengthTable table = measure(s, tolerance);
      const double total = table.total();
      double along = 0, from = 0;
      while (total - along > left && ++steps < kMaxSteps) {
        along += left;
        const double t = table.param(along);
        if (on) out.back().segments.push_back(subSegment(s, from, t));
        else out.push_back({segmentAt(s, t), {}, false});
        cutOnce = true;
        from = t;
        i = (i + 1) % dashes.size();
        on = !on;
        left = dashes[i];
      }
      left -= total - along;
      if (on && from < 1) out.back().segments.push_back(subSegment(s, from, 1));
    }
    if (!cutOnce && on && sp.closed) {
      out.back().closed = true;  // one dash all the way round: the closed subpath itself
    } else if (sp.closed && on && startsOn && out.size() - first >= 2) {
      // The last dash runs into the first through the start point: one dash, joined there.
      Subpath& last = out.back();
      last.segments.insert(last.segments.end(), out[first].segments.begin(), out[first].segments.end());
      out[first] = std::move(last);
      out.pop_back();
    }
  }
  return out;
}

}  // namespace meshtext::svg
