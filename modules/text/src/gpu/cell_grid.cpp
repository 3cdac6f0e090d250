// The coarse cell grid of analytic anti-aliasing (docs/DESIGN.md §1, "Cells wholly inside or
// outside"): MT_CELL_GRID x MT_CELL_GRID cells over a glyph's bounds, each empty, full or
// partial, so that a pixel whose footprint lies in full cells takes coverage 1 (and in empty
// ones 0) without walking the glyph's curves.
#include <algorithm>
#include <cmath>

#include "meshtext/glyph_tables.h"

namespace meshtext {

namespace {

// The parameter of a coordinate's extremum in (0, 1), else 1.
double extremum(double p0, double p1, double p2) {
  const double d = p0 - 2 * p1 + p2;
  const double t = d != 0 ? (p0 - p1) / d : 1.0;
  return t > 0 && t < 1 ? t : 1.0;
}

double quadratic(double a, double c, double b, double t) {
  const double s = 1.0 - t;
  return s * s * a + 2.0 * s * t * c + t * t * b;
}

// Crossings of the ray from (px, py) towards +x with the part [t0, t1] of the quadratic, on
// which y is monotone: its direction (+1 going up) where it crosses right of px. Half-open in
// y (the lower end counts, the upper does not), so a ray through a shared end point counts
// one of the two pieces that meet there.
int monotoneCrossing(const BoundaryCurve& q, double t0, double t1, double px, double py) {
  const double y0 = quadratic(q.a.y, q.c.y, q.b.y, t0), y1 = quadratic(q.a.y, q.c.y, q.b.y, t1);
  if (y0 == y1 || py < std::min(y0, y1) || py >= std::max(y0, y1)) return 0;
  const int dir = y1 > y0 ? 1 : -1;
  if (std::min({double(q.a.x), double(q.c.x), double(q.b.x)}) > px) return dir;
  if (std::max({double(q.a.x), double(q.c.x), double(q.b.x)}) <= px) return 0;
  double lo = t0, hi = t1;  // bisection: y(lo) on the side of py that y0 is on
  for (int i = 0; i < 64 && lo < hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    if ((quadratic(q.a.y, q.c.y, q.b.y, mid) < py) == (dir > 0)) lo = mid;
    else hi = mid;
  }
  return quadratic(q.a.x, q.c.x, q.b.x, 0.5 * (lo + hi)) > px ? dir : 0;
}

// The winding number of the boundary around (px, py), which no curve passes through.
int windingAt(std::span<const BoundaryCurve> boundary, double px, double py) {
  int w = 0;
  for (const BoundaryCurve& q : boundary) {
    const double t = extremum(q.a.y, q.c.y, q.b.y);
    if (t < 1) w += monotoneCrossing(q, 0, t, px, py) + monotoneCrossing(q, t, 1, px, py);
    else w += monotoneCrossing(q, 0, 1, px, py);
  }
  return w;
}

// Whether the triangle (a, c, b), the curve's control hull, meets the box [x0, x1] x [y0, y1]:
// not separated along a triangle edge's normal (the box's own axes are the caller's cell range).
// A degenerate edge (a line's two halves) gives no axis, which only keeps more cells partial.
bool hullMeetsBox(const BoundaryCurve& q, double x0, double y0, double x1, double y1) {
  const double px[3] = {q.a.x, q.c.x, q.b.x}, py[3] = {q.a.y, q.c.y, q.b.y};
  for (int k = 0; k < 3; ++k) {
    const double nx = py[(k + 1) % 3] - py[k], ny = px[k] - px[(k + 1) % 3];  // edge k's normal
    if (nx == 0 && ny == 0) continue;
    double lo = INFINITY, hi = -INFINITY;  // the triangle along the normal
    for (int v = 0; v < 3; ++v) lo = std::min(lo, nx * px[v] + ny * py[v]), hi = std::max(hi, nx * px[v] + ny * py[v]);
    const double centre = nx * 0.5 * (x0 + x1) + ny * 0.5 * (y0 + y1);
    const double half = 0.5 * (std::abs(nx) * (x1 - x0) + std::abs(ny) * (y1 - y0));
    if (centre + half < lo || centre - half > hi) return false;
  }
  return true;
}

}  // namespace

std::array<uint32_t, MT_CELL_GRID> classifyCells(std::span<const BoundaryCurve> boundary, gpu::vec4 bounds) {
  std::array<uint32_t, MT_CELL_GRID> rows{};  // every cell partial
  const double x0 = bounds.x, y0 = bounds.y, w = (double(bounds.z) - x0) / MT_CELL_GRID,
               h = (double(bounds.w) - y0) / MT_CELL_GRID;
  if (!(w > 0) || !(h > 0) || !std::isfinite(w) || !std::isfinite(h)) return rows;
  bool partial[MT_CELL_GRID][MT_CELL_GRID] = {};
  // The cells a curve's control hull meets, each widened by a thousandth of a cell (the shader
  // finds a footprint's cells in float), clamped to the grid (a curve past the bounds marks
  // the edge cells): partial.
  auto cell = [](double v) { return int(std::clamp(std::floor(v), 0.0, double(MT_CELL_GRID - 1))); };
  const double mx = 1e-3 * w, my = 1e-3 * h;
  for (const BoundaryCurve& q : boundary) {
    const double lx = std::min({q.a.x, q.c.x, q.b.x}), hx = std::max({q.a.x, q.c.x, q.b.x});
    const double ly = std::min({q.a.y, q.c.y, q.b.y}), hy = std::max({q.a.y, q.c.y, q.b.y});
    if (!std::isfinite(double(q.a.x) + q.a.y + q.c.x + q.c.y + q.b.x + q.b.y)) return {};  // all partial
    const int i0 = cell((lx - x0) / w - 1e-3), i1 = cell((hx - x0) / w + 1e-3);
    const int j0 = cell((ly - y0) / h - 1e-3), j1 = cell((hy - y0) / h + 1e-3);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        partial[j][i] = partial[j][i] ||
                        hullMeetsBox(q, x0 + i * w - mx, y0 + j * h - my, x0 + (i + 1) * w + mx, y0 + (j + 1) * h + my);
  }
  for (uint32_t j = 0; j < MT_CELL_GRID; ++j)
    for (uint32_t i = 0; i < MT_CELL_GRID; ++i) {
      if (partial[j][i]) continue;
      const bool full = windingAt(boundary, x0 + (i + 0.5) * w, y0 + (j + 0.5) * h) > 0;
      rows[j] |= (full ? MT_CELL_FULL : MT_CELL_EMPTY) << (2 * i);
    }
  return rows;
}

namespace {

// The exact area of a quadratic's fill within cells, in the cells' own units (the shader's
// closed form of analytic_coverage.glsl, in double): in the frame of a cell centred at 0, a
// piece monotone in x and y adds the part of the cell's row left of it,
// ∫ clamp(x + 1/2, 0, 1) d clamp(y, -1/2, 1/2) (Green's theorem, fill on the left).
struct P2 {
  double x, y;
};
P2 at(P2 a, P2 c, P2 b, double t) {
  const double s = 1 - t;
  return {s * s * a.x + 2 * s * t * c.x + t * t * b.x, s * s * a.y + 2 * s * t * c.y + t * t * b.y};
}
// The control point of the piece [t0, t1] (blossom).
P2 control(P2 a, P2 c, P2 b, double t0, double t1) {
  const double k0 = (1 - t0) * (1 - t1), k1 = (1 - t0) * t1 + t0 * (1 - t1), k2 = t0 * t1;
  return {k0 * a.x + k1 * c.x + k2 * b.x, k0 * a.y + k1 * c.y + k2 * b.y};
}
// ∫_0^1 (x(s) + 1/2) y'(s) ds of the quadratic (a, c, b).
double rowIntegral(P2 a, P2 c, P2 b) {
  const double x0 = a.x + 0.5, x1 = 2 * (c.x - a.x), x2 = a.x - 2 * c.x + b.x;
  const double y1 = 2 * (c.y - a.y), y2 = a.y - 2 * c.y + b.y;
  return x0 * y1 + 0.5 * (2 * x0 * y2 + x1 * y1) + (2 * x1 * y2 + x2 * y1) / 3 + 0.5 * x2 * y2;
}
// Where a monotone quadratic coordinate (p0, p1, p2) takes the value v, clamped to [0, 1].
double monotoneRoot(double p0, double p1, double p2, double v) {
  if (p2 == p0) return v <= p0 ? 0.0 : 1.0;
  if ((v - p0) * (p2 - p0) <= 0) return 0;
  if ((v - p2) * (p2 - p0) >= 0) return 1;
  const double a = p0 - 2 * p1 + p2, b = 2 * (p1 - p0), c = p0 - v;
  if (std::abs(a) <= 1e-12 * std::abs(b)) return std::clamp(-c / b, 0.0, 1.0);
  const double q = -0.5 * (b + (b >= 0 ? 1 : -1) * std::sqrt(std::max(b * b - 4 * a * c, 0.0)));
  const double r0 = q / a, r1 = q != 0 ? c / q : -1;
  return std::clamp(r0 >= 0 && r0 <= 1 ? r0 : r1, 0.0, 1.0);
}

// Adds the piece (a, c, b), monotone in both, in cell units of the grid, to the cells of the
// rows it spans: clipped to each row, then cut where x crosses a column's side, each part adds
// ∫ (x - i) dy to its column i and its dy to every column left of it (`left`: a difference
// array, summed later); columns right of it get nothing.
void addMonotone(P2 a, P2 c, P2 b, double (&area)[MT_CELL_GRID][MT_CELL_GRID],
                 double (&left)[MT_CELL_GRID][MT_CELL_GRID + 1]) {
  if (a.y == b.y) return;
  const int n = int(MT_CELL_GRID);
  // Rows and columns clamped as doubles (a baked file's curve may lie far outside the bounds):
  // column -1 stands for everything left of the grid, column n for everything right of it.
  auto index = [](double v, double lo, double hi) { return int(std::clamp(std::floor(v), lo, hi)); };
  const int j0 = index(std::min(a.y, b.y), 0, n - 1), j1 = index(std::max(a.y, b.y), 0, n - 1);
  const bool up = b.y > a.y, right = b.x >= a.x;
  for (int j = j0; j <= j1; ++j) {
    const double t0 = monotoneRoot(a.y, c.y, b.y, up ? j : j + 1), t1 = monotoneRoot(a.y, c.y, b.y, up ? j + 1 : j);
    if (t1 <= t0) continue;
    const P2 s0 = at(a, c, b, t0), s1 = at(a, c, b, t1), sc = control(a, c, b, t0, t1);
    // Its parts between the columns' sides, in the order of the piece.
    const double lo = std::min(s0.x, s1.x), hi = std::max(s0.x, s1.x);
    const int i0 = index(lo, -1, n), i1 = std::max(i0, index(std::ceil(hi) - 1, -1, n));  // the columns it reaches
    double u = 0;
    P2 p = s0;
    for (int k = 0; k <= i1 - i0; ++k) {
      const int i = right ? i0 + k : i1 - k;
      const double next = k == i1 - i0 ? 1.0 : monotoneRoot(s0.x, sc.x, s1.x, right ? i + 1 : i);
      const P2 q = at(s0, sc, s1, next);
      const double dy = q.y - p.y;
      if (i >= n) {
        left[j][0] += dy, left[j][n] -= dy;  // right of the grid: the whole row
      } else if (i >= 0) {
        const P2 o{i + 0.5, 0};  // x - i = (x - i - 1/2) + 1/2
        const P2 m = control(s0, sc, s1, u, next);
        area[j][i] += rowIntegral({p.x - o.x, p.y}, {m.x - o.x, m.y}, {q.x - o.x, q.y});
        left[j][0] += dy, left[j][i] -= dy;
      }
      u = next, p = q;
    }
  }
}

}  // namespace

std::array<uint32_t, kAreaGridWords> cellAreas(std::span<const BoundaryCurve> boundary, gpu::vec4 bounds) {
  std::array<uint32_t, kAreaGridWords> words{};
  const double x0 = bounds.x, y0 = bounds.y, w = (double(bounds.z) - x0) / MT_CELL_GRID,
               h = (double(bounds.w) - y0) / MT_CELL_GRID;
  if (!(w > 0) || !(h > 0) || !std::isfinite(w) || !std::isfinite(h)) return words;
  double area[MT_CELL_GRID][MT_CELL_GRID] = {}, left[MT_CELL_GRID][MT_CELL_GRID + 1] = {};
  for (const BoundaryCurve& q : boundary) {
    if (!std::isfinite(double(q.a.x) + q.a.y + q.c.x + q.c.y + q.b.x + q.b.y)) return {};
    // In cell units, cut at its x and y extrema into pieces monotone in both.
    const P2 a{(q.a.x - x0) / w, (q.a.y - y0) / h}, c{(q.c.x - x0) / w, (q.c.y - y0) / h},
        b{(q.b.x - x0) / w, (q.b.y - y0) / h};
    if (!std::isfinite(a.x + a.y + c.x + c.y + b.x + b.y)) return {};  // past double's range in cells
    const double tx = extremum(a.x, c.x, b.x), ty = extremum(a.y, c.y, b.y);
    const double t1 = std::min(tx, ty), t2 = std::max(tx, ty);
    const P2 p1 = at(a, c, b, t1), p2 = at(a, c, b, t2);
    addMonotone(a, control(a, c, b, 0, t1), p1, area, left);
    if (t1 < 1) addMonotone(p1, control(a, c, b, t1, t2), p2, area, left);
    if (t2 < 1) addMonotone(p2, control(a, c, b, t2, 1), b, area, left);
  }
  for (uint32_t j = 0; j < MT_CELL_GRID; ++j) {
    double full = 0;
    for (uint32_t i = 0; i < MT_CELL_GRID; ++i) {
      full += left[j][i];
      const double sum = area[j][i] + full, share = std::isfinite(sum) ? std::clamp(sum, 0.0, 1.0) : 0.0;
      words[4 * j + i / 4] |= uint32_t(std::lround(255 * share)) << (8 * (i % 4));
    }
  }
  return words;
}

uint32_t glyphCellArea(const GlyphTables& tables, uint32_t globalIndex, uint32_t i, uint32_t j) {
  const gpu::GpuGlyphEntry& e = tables.entries[globalIndex];
  if ((e.grids & MT_GRID_AREAS) == 0 || i >= MT_CELL_GRID || j >= MT_CELL_GRID) return UINT32_MAX;
  const size_t word = 4 * j + i / 4, first = e.firstBand + e.bandCount + cellGridBands(e) + word / 2;
  const gpu::GpuBand& pair = tables.bands[first];
  return ((word % 2 == 0 ? pair.firstCurve : pair.curveCount) >> (8 * (i % 4))) & 0xffu;
}

uint32_t glyphCell(const GlyphTables& tables, uint32_t globalIndex, uint32_t i, uint32_t j) {
  const gpu::GpuGlyphEntry& e = tables.entries[globalIndex];
  if ((e.grids & MT_GRID_CELLS) == 0 || i >= MT_CELL_GRID || j >= MT_CELL_GRID) return MT_CELL_PARTIAL;
  const gpu::GpuBand& pair = tables.bands[e.firstBand + e.bandCount + j / 2];
  return ((j % 2 == 0 ? pair.firstCurve : pair.curveCount) >> (2 * i)) & 3u;
}

}  // namespace meshtext
