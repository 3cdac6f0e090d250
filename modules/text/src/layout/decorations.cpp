// Where glyph ink crosses a horizontal band (meshtext/rich_text.h, inkIntervals): the gaps of
// an underline that skips descenders. Each row y is crossed exactly: a line where it spans y,
// a quadratic at the roots of y(t) = y in [0, 1); crossings sorted by x give the filled
// intervals of the row by the nonzero winding rule (the rule TrueType and CFF fill with).
//
//      y1 ─────────────────────  rows y0 + k (y1 - y0) / 8, k = 0..8
//            ██        ██
//      y0 ───██────────██───────  interval [x_in, x_out] of every row, then their union
#include <algorithm>
#include <cmath>

#include "meshtext/rich_text.h"

namespace meshtext {

namespace {

struct Crossing {
  double x;
  int dir;  // +1 upwards, -1 downwards
};

void lineCrossings(Vec2 a, Vec2 b, double y, std::vector<Crossing>& out) {
  const bool up = a.y <= y && y < b.y, down = b.y <= y && y < a.y;
  if (!up && !down) return;
  out.push_back({a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y), up ? 1 : -1});
}

// y(t) = (1-t)² a + 2t(1-t) c + t² b = y for t in [0, 1), where y(t) is not at an extremum.
void quadraticCrossings(Vec2 a, Vec2 c, Vec2 b, double y, std::vector<Crossing>& out) {
  const double qa = a.y - 2 * c.y + b.y, qb = 2 * (c.y - a.y), qc = a.y - y;
  double roots[2];
  int n = 0;
  if (std::abs(qa) < 1e-12 * (std::abs(qb) + 1)) {
    if (qb != 0) roots[n++] = -qc / qb;
  } else {
    const double disc = qb * qb - 4 * qa * qc;
    if (disc < 0) return;
    const double s = std::sqrt(disc);
    roots[n++] = (-qb - s) / (2 * qa);
    roots[n++] = (-qb + s) / (2 * qa);
  }
  for (int k = 0; k < n; ++k) {
    const double t = roots[k];
    if (!(t >= 0 && t < 1)) continue;
    const double dy = 2 * qa * t + qb;
    if (dy == 0) continue;  // touches the row without crossing it
    const double u = 1 - t;
    out.push_back({u * u * a.x + 2 * t * u * c.x + t * t * b.x, dy > 0 ? 1 : -1});
  }
}

}  // namespace

void inkIntervals(const Outline& outline, double y0, double y1, std::vector<std::pair<double, double>>& out) {
  out.clear();
  std::vector<Crossing> row;
  std::vector<std::pair<double, double>> all;
  constexpr int kRows = 9;
  for (int k = 0; k < kRows; ++k) {
    const double y = y0 + (y1 - y0) * k / (kRows - 1);
    row.clear();
    for (const Contour& c : outline.contours)
      for (const Segment& s : c.segments) {
        if (s.kind == Segment::Line) lineCrossings(s.p[0], s.p[1], y, row);
        else if (s.kind == Segment::Quadratic) quadraticCrossings(s.p[0], s.p[1], s.p[2], y, row);
        else lineCrossings(s.p[0], s.p[3], y, row);  // cubics are converted before (rich_text.h)
      }
    std::sort(row.begin(), row.end(), [](const Crossing& a, const Crossing& b) { return a.x < b.x; });
    int winding = 0;
    double start = 0;
    for (const Crossing& c : row) {
      const int before = winding;
      winding += c.dir;
      if (before == 0 && winding != 0) start = c.x;
      if (before != 0 && winding == 0) all.push_back({start, c.x});
    }
  }
  std::sort(all.begin(), all.end());
  for (auto [a, b] : all) {
    if (!out.empty() && a <= out.back().second) out.back().second = std::max(out.back().second, b);
    else out.push_back({a, b});
  }
}

}  // namespace meshtext
