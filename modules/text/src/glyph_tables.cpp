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

uint32_t appendFont(GlyphTables& tables, std::span<const GlyphletMesh> glyphs, uint32_t glyphCount, double unitsPerEm) {
  assert(glyphs.size() <= glyphCount && unitsPerEm > 0);
  const uint32_t base = uint32_t(tables.entries.size() / sizeof(gpu::GpuGlyphEntry));
  std::vector<gpu::GpuGlyphEntry> entries(glyphCount, gpu::GpuGlyphEntry{0, 0, float(1.0 / unitsPerEm), 0, {0, 0, 0, 0}});
  for (size_t id = 0; id < glyphs.size(); ++id) {
    const GlyphletMesh& g = glyphs[id];
    const uint32_t firstGlyphlet = uint32_t(tables.glyphlets.size() / sizeof(gpu::GpuGlyphlet));
    const uint32_t vertexBase = uint32_t(tables.vertices.size() / sizeof(gpu::vec2));
    const uint32_t triangleBase = uint32_t(tables.triangles.size() / sizeof(uint32_t));
    entries[id].firstGlyphlet = firstGlyphlet;
    entries[id].glyphletCount = uint32_t(g.glyphlets.size());
    // Bounds of the glyph's vertices (they contain its curves): the task shader culls by them.
    if (!g.vertices.empty()) {
      gpu::vec4& b = entries[id].bounds;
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
  }
  append(tables.entries, entries.data(), entries.size());
  return base;
}

}  // namespace meshtext
