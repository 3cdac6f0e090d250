// GPU glyph tables on the CPU (docs/DESIGN.md §3): append-only arrays of the std430
// structs of meshtext/gpu_types.h. Appending a font writes its glyph entries and its
// glyphlets, vertices and triangle words after everything already there, with glyphlet bases
// made absolute, so elements once uploaded never change and an upload copies only what is new.
#include <algorithm>
#include <cassert>

#include "meshtext/glyph_tables.h"

namespace meshtext {

GlyphTablesSize glyphTablesSize(const GlyphTables& t) {
  return {t.entries.size() * sizeof(gpu::GpuGlyphEntry), t.glyphlets.size() * sizeof(gpu::GpuGlyphlet),
          t.vertices.size() * sizeof(gpu::vec2),         t.triangles.size() * sizeof(uint32_t),
          t.bands.size() * sizeof(gpu::GpuBand),         t.curves.size() * sizeof(gpu::GpuCurve)};
}

GlyphTablesUpload newSince(const GlyphTables& t, const GlyphTablesSize& s) {
  const GlyphTablesSize now = glyphTablesSize(t);
  auto range = [](size_t n, size_t before) { return ByteRange{before, n - before}; };
  return {range(now.entries, s.entries),     range(now.glyphlets, s.glyphlets), range(now.vertices, s.vertices),
          range(now.triangles, s.triangles), range(now.bands, s.bands),         range(now.curves, s.curves)};
}

namespace {

// The number of bands for a boundary of `curves` pieces: one for every 2 curves, 1 to 32.
uint32_t bandCountFor(size_t curves) { return uint32_t(std::clamp<size_t>((curves + 1) / 2, 1, 32)); }

// The glyph's boundary in horizontal bands over the entry's bounds (docs/DESIGN.md §3): a curve
// goes into every band its control points' y range reaches, and records the lowest. Each band
// holds its curves twice: by descending right end, then by ascending left end, so a pixel
// that looks right (or left) stops at the first curve wholly behind it.
void appendBands(GlyphTables& tables, const GlyphletMesh& g, gpu::GpuGlyphEntry& e) {
  if (g.boundary.empty() || !(e.bounds.w > e.bounds.y)) return;
  const uint32_t n = bandCountFor(g.boundary.size());
  e.firstBand = uint32_t(tables.bands.size());
  e.bandCount = n;
  e.bandScale = float(n) / (e.bounds.w - e.bounds.y);
  auto band = [&](float y) { return uint32_t(std::clamp(int((y - e.bounds.y) * e.bandScale), 0, int(n) - 1)); };
  std::vector<std::vector<gpu::GpuCurve>> bands(n);
  for (const BoundaryCurve& c : g.boundary) {
    const uint32_t lo = band(std::min({c.a.y, c.b.y, c.c.y})), hi = band(std::max({c.a.y, c.b.y, c.c.y}));
    for (uint32_t b = lo; b <= hi; ++b) bands[b].push_back({c.a, c.c, c.b, lo, 0});
  }
  auto right = [](const gpu::GpuCurve& c) { return std::max({c.a.x, c.b.x, c.c.x}); };
  auto left = [](const gpu::GpuCurve& c) { return std::min({c.a.x, c.b.x, c.c.x}); };
  for (std::vector<gpu::GpuCurve>& list : bands) {
    tables.bands.push_back({uint32_t(tables.curves.size()), uint32_t(list.size())});
    std::stable_sort(list.begin(), list.end(),
                     [&](const gpu::GpuCurve& x, const gpu::GpuCurve& y) { return right(x) > right(y); });
    tables.curves.insert(tables.curves.end(), list.begin(), list.end());
    std::stable_sort(list.begin(), list.end(),
                     [&](const gpu::GpuCurve& x, const gpu::GpuCurve& y) { return left(x) < left(y); });
    tables.curves.insert(tables.curves.end(), list.begin(), list.end());
  }
}

}  // namespace

gpu::GpuGlyphEntry appendGlyphData(GlyphTables& tables, const GlyphletMesh& g, double unitsPerEm) {
  gpu::GpuGlyphEntry e{0, 0, float(1.0 / unitsPerEm), 0, {0, 0, 0, 0}};
  e.firstGlyphlet = uint32_t(tables.glyphlets.size());
  e.glyphletCount = uint32_t(g.glyphlets.size());
  if (!g.glyphlets.empty())
    e.firstGlyphletSize = gpu::packGlyphletSize(g.glyphlets[0].vertexCount, g.glyphlets[0].triangleCount);
  const uint32_t vertexBase = uint32_t(tables.vertices.size());
  const uint32_t triangleBase = uint32_t(tables.triangles.size());
  // Bounds of the glyph's vertices (they contain its curves): the task shader culls by them.
  if (!g.vertices.empty()) {
    gpu::vec4& b = e.bounds;
    b = {g.vertices[0].x, g.vertices[0].y, g.vertices[0].x, g.vertices[0].y};
    for (const gpu::vec2& v : g.vertices)
      b = {std::min(b.x, v.x), std::min(b.y, v.y), std::max(b.z, v.x), std::max(b.w, v.y)};
  }
  for (gpu::GpuGlyphlet gl : g.glyphlets) {
    gl.vertexBase += vertexBase;
    gl.triangleBase += triangleBase;
    tables.glyphlets.push_back(gl);
  }
  tables.vertices.insert(tables.vertices.end(), g.vertices.begin(), g.vertices.end());
  tables.triangles.insert(tables.triangles.end(), g.triangles.begin(), g.triangles.end());
  appendBands(tables, g, e);
  return e;
}

void setGlyphEntry(GlyphTables& tables, uint32_t globalIndex, const gpu::GpuGlyphEntry& entry) {
  assert(globalIndex < tables.entries.size());
  tables.entries[globalIndex] = entry;
  tables.dirtyBegin = std::min(tables.dirtyBegin, size_t(globalIndex));
  tables.dirtyEnd = std::max(tables.dirtyEnd, size_t(globalIndex) + 1);
}

uint32_t appendFont(GlyphTables& tables, std::span<const GlyphletMesh> glyphs, uint32_t glyphCount, double unitsPerEm) {
  assert(glyphs.size() <= glyphCount && unitsPerEm > 0);
  const uint32_t base = uint32_t(tables.entries.size());
  std::vector<gpu::GpuGlyphEntry> entries(glyphCount,
                                          gpu::GpuGlyphEntry{0, 0, float(1.0 / unitsPerEm), 0, {0, 0, 0, 0}});
  for (size_t id = 0; id < glyphs.size(); ++id) entries[id] = appendGlyphData(tables, glyphs[id], unitsPerEm);
  tables.entries.insert(tables.entries.end(), entries.begin(), entries.end());
  return base;
}

}  // namespace meshtext
