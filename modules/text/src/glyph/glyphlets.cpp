// GlyphMesh -> glyphlets of <= MT_GLYPHLET_MAX_VERTICES vertices / MT_GLYPHLET_MAX_TRIANGLES
// triangles (docs/DESIGN.md §2: at most one mesh workgroup's outputs; the task shader packs several
// small ones into one workgroup, text.task.glsl).
//
// Greedy growth over triangle adjacency, in the spirit of meshoptimizer's meshlet builder
// (zeux/meshoptimizer, clusterizer.cpp) without its cost function: a glyphlet starts at the
// first unassigned triangle and grows breadth first across shared edges (curve triangles share
// their a-b or a-c/c-b edges with the solid triangles beside them), taking every neighbour that
// still fits. Neighbours stay together, so a glyphlet's vertices are mostly its own and few are
// repeated in the next glyphlet. When a connected piece is done and room is left, the glyphlet
// goes on with the next unassigned triangle. Most Latin glyphs fit one glyphlet.
#include <algorithm>

#include <string>

#include "meshtext/glyph.h"

namespace meshtext {

GlyphletMesh buildGlyphlets(const GlyphMesh& mesh) {
  GlyphletMesh out;
  const size_t nt = mesh.triangles.size();
  if (nt == 0) return out;
  out.boundary = mesh.boundary;
  if (mesh.vertices.size() <= MT_GLYPHLET_MAX_VERTICES && nt <= MT_GLYPHLET_MAX_TRIANGLES) {
    // The common case (most Latin glyphs): the whole mesh is one glyphlet.
    out.vertices = mesh.vertices;
    for (const MeshTriangle& t : mesh.triangles)
      out.triangles.push_back(gpu::packTriangle(t.v[0], t.v[1], t.v[2], uint32_t(t.type)));
    out.glyphlets.push_back({0, 0, uint32_t(mesh.vertices.size()), uint32_t(nt)});
    return out;
  }

  // Triangle adjacency through shared edges: triangles by vertex (counting sort), then for each
  // edge (a, b) of t the other triangles at a that also hold b.
  const size_t nv = mesh.vertices.size();
  std::vector<uint32_t> atStart(nv + 1, 0), at(nt * 3);
  for (const MeshTriangle& t : mesh.triangles)
    for (uint32_t v : t.v) ++atStart[v + 1];
  for (size_t v = 0; v < nv; ++v) atStart[v + 1] += atStart[v];
  {
    std::vector<uint32_t> fill(atStart.begin(), atStart.end() - 1);
    for (uint32_t t = 0; t < nt; ++t)
      for (uint32_t v : mesh.triangles[t].v) at[fill[v]++] = t;
  }
  auto forNeighbours = [&](uint32_t t, auto&& f) {
    const MeshTriangle& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = tri.v[k], b = tri.v[(k + 1) % 3];
      for (uint32_t i = atStart[a]; i < atStart[a + 1]; ++i) {
        const uint32_t n = at[i];
        const MeshTriangle& o = mesh.triangles[n];
        if (n != t && (o.v[0] == b || o.v[1] == b || o.v[2] == b)) f(n);
      }
    }
  };

  std::vector<uint8_t> assigned(nt, 0);
  std::vector<uint32_t> localOf(mesh.vertices.size(), UINT32_MAX);  // global -> local, this glyphlet
  std::vector<uint32_t> locals;                                     // global ids of this glyphlet
  std::vector<uint32_t> queue;
  uint32_t nextSeed = 0;
  auto fits = [&](const gpu::GpuGlyphlet& g, uint32_t t) {
    const MeshTriangle& tri = mesh.triangles[t];
    uint32_t fresh = 0;
    for (int k = 0; k < 3; ++k)
      if (localOf[tri.v[k]] == UINT32_MAX && std::find(tri.v, tri.v + k, tri.v[k]) == tri.v + k) ++fresh;
    return locals.size() + fresh <= MT_GLYPHLET_MAX_VERTICES && g.triangleCount < MT_GLYPHLET_MAX_TRIANGLES;
  };
  while (true) {
    while (nextSeed < nt && assigned[nextSeed]) ++nextSeed;
    if (nextSeed == nt) break;
    gpu::GpuGlyphlet g{uint32_t(out.vertices.size()), uint32_t(out.triangles.size()), 0, 0};
    locals.clear();
    queue.clear();
    for (size_t qi = 0;; ++qi) {
      if (qi == queue.size()) {
        // A connected piece is done (or this is the start): with room left, go on with the
        // next unassigned triangle, so small pieces of a glyph (accents, dots) share a glyphlet.
        while (nextSeed < nt && assigned[nextSeed]) ++nextSeed;
        if (nextSeed == nt || !fits(g, nextSeed)) break;
        queue.push_back(nextSeed);
      }
      const uint32_t t = queue[qi];
      if (assigned[t] || !fits(g, t)) continue;
      const MeshTriangle& tri = mesh.triangles[t];
      uint32_t local[3];
      for (int k = 0; k < 3; ++k) {
        const uint32_t v = tri.v[k];
        if (localOf[v] == UINT32_MAX) {
          localOf[v] = uint32_t(locals.size());
          locals.push_back(v);
          out.vertices.push_back(mesh.vertices[v]);
        }
        local[k] = localOf[v];
      }
      out.triangles.push_back(gpu::packTriangle(local[0], local[1], local[2], uint32_t(tri.type)));
      ++g.triangleCount;
      assigned[t] = 1;
      forNeighbours(t, [&](uint32_t n) {
        if (!assigned[n]) queue.push_back(n);
      });
    }
    g.vertexCount = uint32_t(locals.size());
    for (uint32_t v : locals) localOf[v] = UINT32_MAX;
    out.glyphlets.push_back(g);
  }
  return out;
}

Expected<GlyphletMesh> packSingleGlyphlet(const GlyphMesh& mesh) {
  if (mesh.vertices.size() > MT_GLYPHLET_MAX_VERTICES || mesh.triangles.size() > MT_GLYPHLET_MAX_TRIANGLES)
    return Error{"mesh of " + std::to_string(mesh.vertices.size()) + " vertices and " +
                 std::to_string(mesh.triangles.size()) + " triangles does not fit one glyphlet (" +
                 std::to_string(MT_GLYPHLET_MAX_VERTICES) + " / " + std::to_string(MT_GLYPHLET_MAX_TRIANGLES) + ")"};
  GlyphletMesh g;
  g.vertices = mesh.vertices;
  g.boundary = mesh.boundary;
  for (const MeshTriangle& t : mesh.triangles)
    g.triangles.push_back(gpu::packTriangle(t.v[0], t.v[1], t.v[2], uint32_t(t.type)));
  g.glyphlets.push_back({0, 0, uint32_t(g.vertices.size()), uint32_t(g.triangles.size())});
  return g;
}

}  // namespace meshtext
