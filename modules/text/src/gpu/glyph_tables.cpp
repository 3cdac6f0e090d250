// GPU glyph tables on the CPU (docs/DESIGN.md §3): append-only arrays of the std430
// structs of meshtext/gpu_types.h. Appending a font writes its glyph entries and its
// glyphlets, vertices and triangle words after everything already there, with glyphlet bases
// made absolute, so elements once uploaded never change and an upload copies only what is new.
#include <algorithm>
#include <array>
#include <cassert>

#include "meshtext/glyph_tables.h"

namespace meshtext {

GlyphTablesSize glyphTablesSize(const GlyphTables& t) {
  return {t.entries.size() * sizeof(gpu::GpuGlyphEntry), t.glyphlets.size() * sizeof(gpu::GpuGlyphlet),
          t.vertices.size() * sizeof(gpu::vec2),         t.triangles.size() * sizeof(uint32_t),
          t.bands.size() * sizeof(gpu::GpuBand),         t.curves.size() * sizeof(gpu::GpuCurve),
          t.paints.size() * sizeof(gpu::GpuPaint),       t.paintStops.size() * sizeof(gpu::GpuPaintStop)};
}

GlyphTablesUpload newSince(const GlyphTables& t, const GlyphTablesSize& s) {
  const GlyphTablesSize now = glyphTablesSize(t);
  auto range = [](size_t n, size_t before) { return ByteRange{before, n - before}; };
  return {range(now.entries, s.entries),     range(now.glyphlets, s.glyphlets),  range(now.vertices, s.vertices),
          range(now.triangles, s.triangles), range(now.bands, s.bands),          range(now.curves, s.curves),
          range(now.paints, s.paints),       range(now.paintStops, s.paintStops)};
}

uint32_t appendPaint(GlyphTables& t, gpu::GpuPaint paint, std::span<const gpu::GpuPaintStop> stops) {
  assert(stops.size() >= 2);
  if (t.paints.empty()) t.paints.push_back({});  // index 0: no paint
  paint.firstStop = uint32_t(t.paintStops.size());
  paint.stopCount = uint32_t(stops.size());
  t.paintStops.insert(t.paintStops.end(), stops.begin(), stops.end());
  t.paints.push_back(paint);
  return uint32_t(t.paints.size() - 1);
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
  // Clamped as a float: a curve far outside the bounds (a baked file's) or a glyph a hair high
  // gives a value past int's range, or NaN (0 x inf), which go to the nearest band, or 0.
  auto band = [&](float y) {
    const float v = (y - e.bounds.y) * e.bandScale;
    return !(v > 0) ? 0u : v >= float(n - 1) ? n - 1 : uint32_t(v);
  };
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
  if (tables.cellGrids) {
    const std::array<uint32_t, MT_CELL_GRID> rows = classifyCells(g.boundary, e.bounds);
    if (!std::all_of(rows.begin(), rows.end(), [](uint32_t r) { return r == 0; })) {  // not all partial
      for (uint32_t r = 0; r < MT_CELL_GRID; r += 2) tables.bands.push_back({rows[r], rows[r + 1]});
      e.grids |= MT_GRID_CELLS;
    }
  }
  if (tables.areaGrids) {
    std::array<uint32_t, kAreaGridWords> words;
    if (g.areaGrid.size() == kAreaGridWords) std::copy(g.areaGrid.begin(), g.areaGrid.end(), words.begin());
    else words = cellAreas(g.boundary, e.bounds);
    for (size_t k = 0; k < words.size(); k += 2) tables.bands.push_back({words[k], words[k + 1]});
    e.grids |= MT_GRID_AREAS;
  }
}

}  // namespace

gpu::vec4 glyphBounds(const GlyphletMesh& g) {
  if (g.vertices.empty()) return {0, 0, 0, 0};
  gpu::vec4 b{g.vertices[0].x, g.vertices[0].y, g.vertices[0].x, g.vertices[0].y};
  for (const gpu::vec2& v : g.vertices)
    b = {std::min(b.x, v.x), std::min(b.y, v.y), std::max(b.z, v.x), std::max(b.w, v.y)};
  return b;
}

gpu::GpuGlyphEntry appendGlyphData(GlyphTables& tables, const GlyphletMesh& g, double unitsPerEm) {
  gpu::GpuGlyphEntry e{0, 0, float(1.0 / unitsPerEm), 0, {0, 0, 0, 0}};
  e.firstGlyphlet = uint32_t(tables.glyphlets.size());
  e.glyphletCount = uint32_t(g.glyphlets.size());
  if (!g.glyphlets.empty())
    e.firstGlyphletSize = gpu::packGlyphletSize(g.glyphlets[0].vertexCount, g.glyphlets[0].triangleCount);
  const uint32_t vertexBase = uint32_t(tables.vertices.size());
  const uint32_t triangleBase = uint32_t(tables.triangles.size());
  e.bounds = glyphBounds(g);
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

namespace {

// Where one entry's data lies: [vertex0, vertex1) and so on (empty spans for none).
struct GlyphSpans {
  uint32_t vertex0 = UINT32_MAX, vertex1 = 0, triangle0 = UINT32_MAX, triangle1 = 0, curve0 = UINT32_MAX, curve1 = 0;
};

GlyphSpans glyphSpans(const GlyphTables& t, const gpu::GpuGlyphEntry& e) {
  GlyphSpans s;
  for (uint32_t i = e.firstGlyphlet; i < e.firstGlyphlet + e.glyphletCount; ++i) {
    const gpu::GpuGlyphlet& g = t.glyphlets[i];
    s.vertex0 = std::min(s.vertex0, g.vertexBase), s.vertex1 = std::max(s.vertex1, g.vertexBase + g.vertexCount);
    s.triangle0 = std::min(s.triangle0, g.triangleBase);
    s.triangle1 = std::max(s.triangle1, g.triangleBase + g.triangleCount);
  }
  for (uint32_t b = e.firstBand; b < e.firstBand + e.bandCount; ++b) {
    const gpu::GpuBand& band = t.bands[b];  // each band holds its curves twice (appendBands)
    s.curve0 = std::min(s.curve0, band.firstCurve),
    s.curve1 = std::max(s.curve1, band.firstCurve + 2 * band.curveCount);
  }
  if (s.vertex0 > s.vertex1) s.vertex0 = s.vertex1 = 0;
  if (s.triangle0 > s.triangle1) s.triangle0 = s.triangle1 = 0;
  if (s.curve0 > s.curve1) s.curve0 = s.curve1 = 0;
  return s;
}

}  // namespace

size_t glyphDataBytes(const GlyphTables& t, uint32_t globalIndex) {
  const gpu::GpuGlyphEntry& e = t.entries[globalIndex];
  const GlyphSpans s = glyphSpans(t, e);
  return e.glyphletCount * sizeof(gpu::GpuGlyphlet) + (s.vertex1 - s.vertex0) * sizeof(gpu::vec2) +
         (s.triangle1 - s.triangle0) * sizeof(uint32_t) + (e.bandCount + gridBands(e)) * sizeof(gpu::GpuBand) +
         (s.curve1 - s.curve0) * sizeof(gpu::GpuCurve);
}

size_t compactGlyphTables(GlyphTables& t, std::span<const uint8_t> evict) {
  assert(evict.size() == t.entries.size());
  auto dataBytes = [](const GlyphTablesSize& s) { return s.glyphlets + s.vertices + s.triangles + s.bands + s.curves; };
  const size_t before = dataBytes(glyphTablesSize(t));
  GlyphTables n;
  n.entries = std::move(t.entries);
  n.paints = std::move(t.paints);  // vector art is never dropped, nor its paints
  n.paintStops = std::move(t.paintStops);
  // Entries that share data (a failed glyph showing its font's .notdef) keep sharing it.
  std::unordered_map<uint64_t, std::pair<uint32_t, uint32_t>> moved;  // (firstGlyphlet, firstBand) -> new
  for (size_t i = 0; i < n.entries.size(); ++i) {
    gpu::GpuGlyphEntry& e = n.entries[i];
    if (evict[i]) {
      e.glyphletCount = e.firstGlyphlet = e.firstGlyphletSize = 0;
      e.bandCount = e.firstBand = e.grids = 0;
      continue;
    }
    if (e.glyphletCount == 0 && e.bandCount == 0) continue;
    const uint64_t key = uint64_t(e.firstGlyphlet) << 32 | e.firstBand;
    if (auto it = moved.find(key); it != moved.end()) {
      e.firstGlyphlet = it->second.first, e.firstBand = it->second.second;
      continue;
    }
    const GlyphSpans s = glyphSpans(t, e);
    const uint32_t vertexShift = uint32_t(n.vertices.size()) - s.vertex0;
    const uint32_t triangleShift = uint32_t(n.triangles.size()) - s.triangle0;
    const uint32_t curveShift = uint32_t(n.curves.size()) - s.curve0;
    n.vertices.insert(n.vertices.end(), t.vertices.begin() + s.vertex0, t.vertices.begin() + s.vertex1);
    n.triangles.insert(n.triangles.end(), t.triangles.begin() + s.triangle0, t.triangles.begin() + s.triangle1);
    n.curves.insert(n.curves.end(), t.curves.begin() + s.curve0, t.curves.begin() + s.curve1);
    const uint32_t firstGlyphlet = uint32_t(n.glyphlets.size()), firstBand = uint32_t(n.bands.size());
    for (uint32_t g = e.firstGlyphlet; g < e.firstGlyphlet + e.glyphletCount; ++g) {
      gpu::GpuGlyphlet gl = t.glyphlets[g];
      gl.vertexBase += vertexShift, gl.triangleBase += triangleShift;  // unsigned: wraps back into range
      n.glyphlets.push_back(gl);
    }
    for (uint32_t b = e.firstBand; b < e.firstBand + e.bandCount; ++b) {
      gpu::GpuBand band = t.bands[b];
      band.firstCurve += curveShift;
      n.bands.push_back(band);
    }
    const uint32_t gridBegin = e.firstBand + e.bandCount;  // the grids' records, copied as they are
    n.bands.insert(n.bands.end(), t.bands.begin() + gridBegin, t.bands.begin() + gridBegin + gridBands(e));
    moved.emplace(key, std::pair{firstGlyphlet, firstBand});
    e.firstGlyphlet = firstGlyphlet, e.firstBand = firstBand;
  }
  n.generation = t.generation + 1;
  n.dirtyBegin = 0;
  n.dirtyEnd = n.entries.size();
  t = std::move(n);
  return before - dataBytes(glyphTablesSize(t));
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
