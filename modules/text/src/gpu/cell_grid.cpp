// The coarse cell grid of analytic anti-aliasing (docs/DESIGN.md §1, "Cells wholly inside or
// outside"): MT_CELL_GRID x MT_CELL_GRID cells over a glyph's bounds, each empty, full or
// partial, so that a pixel whose footprint lies in full cells takes coverage 1 (and in empty
// ones 0) without walking the glyph's curves.
#include <algorithm>
#include <cmath>

#include "meshtext/glyph_tables.h"

namespace meshtext {

namespace {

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
    const double d = double(q.a.y) - 2.0 * q.c.y + q.b.y;
    const double t = d != 0 ? (double(q.a.y) - q.c.y) / d : 1.0;  // the y extremum
    if (t > 0 && t < 1) w += monotoneCrossing(q, 0, t, px, py) + monotoneCrossing(q, t, 1, px, py);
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

uint32_t glyphCell(const GlyphTables& tables, uint32_t globalIndex, uint32_t i, uint32_t j) {
  const gpu::GpuGlyphEntry& e = tables.entries[globalIndex];
  if (e.cellGrid == 0 || i >= MT_CELL_GRID || j >= MT_CELL_GRID) return MT_CELL_PARTIAL;
  const gpu::GpuBand& pair = tables.bands[e.firstBand + e.bandCount + j / 2];
  return ((j % 2 == 0 ? pair.firstCurve : pair.curveCount) >> (2 * i)) & 3u;
}

}  // namespace meshtext
