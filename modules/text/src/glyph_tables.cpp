// GPU glyph tables on the CPU (DESIGN.md §2): four append-only byte buffers in the std430
// layouts of shaders/shared.h. Appending a font writes its glyph entries and its glyphlets,
// vertices and triangle words after everything already there, with glyphlet bases made
// absolute, so bytes once uploaded never change and an upload copies only what is new.
#include <algorithm>
#include <cassert>
#include <cstring>

#include "meshtext/text.h"

namespace meshtext {

namespace {

template <class T>
void append(std::vector<uint8_t>& buffer, const T* data, size_t count) {
  const size_t at = buffer.size();
  buffer.resize(at + sizeof(T) * count);
  if (count) std::memcpy(buffer.data() + at, data, sizeof(T) * count);
}

}  // namespace

GlyphTablesSize glyphTablesSize(const GlyphTables& t) {
  return {t.entries.size(), t.glyphlets.size(), t.vertices.size(), t.triangles.size()};
}

GlyphTablesUpload newSince(const GlyphTables& t, const GlyphTablesSize& s) {
  auto range = [](size_t now, size_t before) { return ByteRange{before, now - before}; };
  return {range(t.entries.size(), s.entries), range(t.glyphlets.size(), s.glyphlets),
          range(t.vertices.size(), s.vertices), range(t.triangles.size(), s.triangles)};
}

gpu::GpuGlyphEntry appendGlyphData(GlyphTables& tables, const GlyphletMesh& g, double unitsPerEm) {
  gpu::GpuGlyphEntry e{0, 0, float(1.0 / unitsPerEm), 0, {0, 0, 0, 0}};
  e.firstGlyphlet = uint32_t(tables.glyphlets.size() / sizeof(gpu::GpuGlyphlet));
  e.glyphletCount = uint32_t(g.glyphlets.size());
  if (!g.glyphlets.empty()) e.firstGlyphletSize = gpu::packGlyphletSize(g.glyphlets[0].vertexCount, g.glyphlets[0].triangleCount);
  const uint32_t vertexBase = uint32_t(tables.vertices.size() / sizeof(gpu::vec2));
  const uint32_t triangleBase = uint32_t(tables.triangles.size() / sizeof(uint32_t));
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
    append(tables.glyphlets, &gl, 1);
  }
  append(tables.vertices, g.vertices.data(), g.vertices.size());
  append(tables.triangles, g.triangles.data(), g.triangles.size());
  return e;
}

void setGlyphEntry(GlyphTables& tables, uint32_t globalIndex, const gpu::GpuGlyphEntry& entry) {
  const size_t at = size_t(globalIndex) * sizeof(gpu::GpuGlyphEntry);
  assert(at + sizeof(entry) <= tables.entries.size());
  std::memcpy(tables.entries.data() + at, &entry, sizeof(entry));
  tables.dirtyBegin = std::min(tables.dirtyBegin, at);
  tables.dirtyEnd = std::max(tables.dirtyEnd, at + sizeof(entry));
}

uint32_t appendFont(GlyphTables& tables, std::span<const GlyphletMesh> glyphs, uint32_t glyphCount, double unitsPerEm) {
  assert(glyphs.size() <= glyphCount && unitsPerEm > 0);
  const uint32_t base = uint32_t(tables.entries.size() / sizeof(gpu::GpuGlyphEntry));
  std::vector<gpu::GpuGlyphEntry> entries(glyphCount, gpu::GpuGlyphEntry{0, 0, float(1.0 / unitsPerEm), 0, {0, 0, 0, 0}});
  for (size_t id = 0; id < glyphs.size(); ++id) entries[id] = appendGlyphData(tables, glyphs[id], unitsPerEm);
  append(tables.entries, entries.data(), entries.size());
  return base;
}

}  // namespace meshtext
