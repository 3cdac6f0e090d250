// meshtext-bench: the analytic fragment shader's work counted on the CPU (analytic_census.h).
#include "analytic_census.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace meshtext::bench {

namespace {

// A HUD run's placement: pixel = origin + scale * (x, -y) for a run-space (em) point (x, y).
struct Placement {
  double ox, oy, scale;
};

bool hudPlacement(const gpu::GpuRun& r, uint32_t width, uint32_t height, Placement& p) {
  const float* m = r.transform.m;
  if (m[1] != 0 || m[4] != 0 || m[3] != 0 || m[7] != 0 || m[15] != 1) return false;
  const double sx = m[0] * width / 2.0, sy = -m[5] * height / 2.0;
  if (!(sx > 0) || std::abs(sx - sy) > 1e-3 * sx) return false;
  p = {(m[12] + 1) * width / 2.0, (m[13] + 1) * height / 2.0, sx};
  return true;
}

// Curves the shader's walk (glyphCoverage, HUD case: the ray along local x) reads for the pixel
// at glyph-local p with footprint half-size r (local units, both axes).
uint64_t curvesRead(const GlyphTables& t, const gpu::GpuGlyphEntry& e, double px, double py, double r) {
  if (e.bandCount == 0) return 0;
  const gpu::vec4 b = e.bounds;
  const double y0 = std::max(py - r, double(b.y)), y1 = std::min(py + r, double(b.w));
  if (y0 > y1) return 0;
  const int last = int(e.bandCount) - 1;
  const uint32_t first = uint32_t(std::clamp(int((y0 - b.y) * e.bandScale), 0, last));
  const uint32_t end = uint32_t(std::clamp(int((y1 - b.y) * e.bandScale), 0, last)) + 1;
  const bool lookRight = px >= 0.5 * (b.x + b.z);
  const double behind = lookRight ? px - r : -(px + r);
  uint64_t read = 0;
  for (uint32_t band = first; band < end; ++band) {
    const gpu::GpuBand& bd = t.bands[e.firstBand + band];
    const uint32_t base = bd.firstCurve + (lookRight ? 0 : bd.curveCount);
    for (uint32_t i = 0; i < bd.curveCount; ++i, ++read) {
      const gpu::GpuCurve& c = t.curves[base + i];
      const double ahead = lookRight ? std::max({c.a.x, c.b.x, c.c.x}) : -std::min({c.a.x, c.b.x, c.c.x});
      if (ahead <= behind) break;
    }
  }
  return read;
}

// The cell grid's verdict for the footprint (footprintCells in analytic_coverage.glsl).
uint32_t footprintCell(const GlyphTables& t, uint32_t glyph, double px, double py, double r) {
  const gpu::GpuGlyphEntry& e = t.entries[glyph];
  if ((e.grids & MT_GRID_CELLS) == 0) return MT_CELL_PARTIAL;
  const double sx = MT_CELL_GRID / (double(e.bounds.z) - e.bounds.x),
               sy = MT_CELL_GRID / (double(e.bounds.w) - e.bounds.y);
  const double lx = (px - r - e.bounds.x) * sx, hx = (px + r - e.bounds.x) * sx;
  const double ly = (py - r - e.bounds.y) * sy, hy = (py + r - e.bounds.y) * sy;
  if (!(hx - lx <= 1 && hy - ly <= 1)) return MT_CELL_PARTIAL;  // a box larger than a cell walks
  if (hx < 0 || hy < 0 || lx >= MT_CELL_GRID || ly >= MT_CELL_GRID) return MT_CELL_EMPTY;  // outside the bounds
  const bool inside = lx >= 0 && ly >= 0 && hx < MT_CELL_GRID && hy < MT_CELL_GRID;
  const uint32_t i0 = uint32_t(std::max(lx, 0.0)), i1 = uint32_t(std::min(hx, MT_CELL_GRID - 0.5));
  const uint32_t j0 = uint32_t(std::max(ly, 0.0)), j1 = uint32_t(std::min(hy, MT_CELL_GRID - 0.5));
  const uint32_t first = glyphCell(t, glyph, i0, j0);
  for (uint32_t j = j0; j <= j1; ++j)
    for (uint32_t i = i0; i <= i1; ++i)
      if (glyphCell(t, glyph, i, j) != first) return MT_CELL_PARTIAL;
  return inside || first == MT_CELL_EMPTY ? first : MT_CELL_PARTIAL;
}

}  // namespace

AnalyticCensus analyticCensus(const GlyphTables& t, std::span<const gpu::GpuCharacter> chars,
                              std::span<const gpu::GpuRun> runs, uint32_t width, uint32_t height, bool cells) {
  AnalyticCensus n;
  n.pixels = uint64_t(width) * height;
  std::vector<uint32_t> taken(n.pixels, UINT32_MAX);  // the run whose quad took the pixel
  std::vector<uint8_t> slow(n.pixels, 0);             // some fragment there walked its curves
  for (size_t k = 0; k < chars.size(); ++k) {
    const gpu::GpuCharacter& ch = chars[k];
    const gpu::GpuGlyphEntry& e = t.entries[ch.glyph];
    Placement pl;
    if (e.bandCount == 0) continue;
    if (!hudPlacement(runs[ch.run], width, height, pl)) {
      ++n.skipped;
      continue;
    }
    const double unit = pl.scale * e.invUnitsPerEm;                                   // pixels per font unit
    const double gx = pl.ox + pl.scale * ch.pen.x, gy = pl.oy - pl.scale * ch.pen.y;  // the glyph's origin, pixels
    const int x0 = std::max(0, int(std::floor(gx + e.bounds.x * unit - 1))),
              x1 = std::min(int(width), int(std::ceil(gx + e.bounds.z * unit + 1)));
    const int y0 = std::max(0, int(std::floor(gy - e.bounds.w * unit - 1))),
              y1 = std::min(int(height), int(std::ceil(gy - e.bounds.y * unit + 1)));
    const double r = 0.5 / unit;  // the footprint's half size, font units
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        uint32_t& owner = taken[size_t(y) * width + x];
        if (owner == ch.run) continue;  // the run's depth slice: its first quad took the pixel
        owner = ch.run;
        ++n.fragments;
        const double px = (x + 0.5 - gx) / unit, py = (gy - (y + 0.5)) / unit;
        const uint32_t cell = cells ? footprintCell(t, ch.glyph, px, py, r) : MT_CELL_PARTIAL;
        n.settledFull += cell == MT_CELL_FULL;
        n.settledEmpty += cell == MT_CELL_EMPTY;
        if (cell == MT_CELL_FULL) continue;
        if (cell == MT_CELL_PARTIAL) {
          n.curves += curvesRead(t, e, px, py, r);
          slow[size_t(y) * width + x] = 1;
        }
        for (size_t j = k + 1; j < std::min(chars.size(), k + 1 + MT_ANALYTIC_NEIGHBOURS); ++j) {
          if (chars[j].run != ch.run) break;
          const gpu::GpuGlyphEntry& ej = t.entries[chars[j].glyph];
          const double s = double(e.invUnitsPerEm) / ej.invUnitsPerEm;
          const double qx = (px * e.invUnitsPerEm + ch.pen.x - chars[j].pen.x) / ej.invUnitsPerEm;
          const double qy = (py * e.invUnitsPerEm + ch.pen.y - chars[j].pen.y) / ej.invUnitsPerEm;
          const double reach = r * s;  // the shader's reach: half a pixel times |dpx| + |dpy|
          if (qx + reach < ej.bounds.x || qy + reach < ej.bounds.y || qx - reach > ej.bounds.z ||
              qy - reach > ej.bounds.w)
            continue;
          ++n.neighbourWalks;
          const uint32_t cj = cells ? footprintCell(t, chars[j].glyph, qx, qy, r * s) : MT_CELL_PARTIAL;
          if (cj == MT_CELL_PARTIAL) n.curves += curvesRead(t, ej, qx, qy, r * s), slow[size_t(y) * width + x] = 1;
        }
      }
  }
  for (uint32_t by = 0; by + 4 <= height; by += 4)
    for (uint32_t bx = 0; bx + 4 <= width; bx += 4) {
      bool any = false, walked = false;
      for (uint32_t y = by; y < by + 4; ++y)
        for (uint32_t x = bx; x < bx + 4; ++x) {
          any = any || taken[size_t(y) * width + x] != UINT32_MAX;
          walked = walked || slow[size_t(y) * width + x] != 0;
        }
      n.blocks += any;
      n.settledBlocks += any && !walked;
    }
  return n;
}

}  // namespace meshtext::bench
