// GlyphMesh -> glyphlets of <= MT_GLYPHLET_MAX_VERTICES vertices / MT_GLYPHLET_MAX_TRIANGLES
// triangles (DESIGN.md §2: one mesh workgroup per glyphlet).
//
// Greedy growth over triangle adjacency, in the spirit of meshoptimizer's meshlet builder
// (zeux/meshoptimizer, clusterizer.cpp) without its cost function: a glyphlet starts at the
// first unassigned triangle and grows breadth first across shared edges (curve triangles share
// their a-b or a-c/c-b edges with the solid triangles beside them), taking every neighbour that
// still fits. Neighbours stay together, so a glyphlet's vertices are mostly its own and few are
// repeated in the next glyphlet. When a connected piece is done and room is left, the glyphlet
// goes on with the next unassigned triangle. Most Latin glyphs fit one glyphlet.
#include <algorithm>

#include "meshtext/text.h"

namespace meshtext {

GlyphletMesh buildGlyphlets(const GlyphMesh& mesh) {
  GlyphletMesh out;
  const size_t nt = mesh.triangles.size();
  if (nt == 0) return out;
  if (mesh.vertices.size() <= MT_GLYPHLET_MAX_VERTICES && nt <= MT_GLYPHLET_MAX_TRIANGLES) {
    // The common case (most Latin glyphs): the whole mesh is one glyphlet.
    out.vertices = mesh.vertices;
    for (const MeshTriangle& t : mesh.triangles) out.triangles.push_back(gpu::packTriangle(t.v[0], t.v[1], t.v[2], uint32_t(t.type)));
    out.glyphlets.push_back({0, 0, uint32_t(mesh.vertices.size()), uint32_t(nt)});
    return out;
  }

  // Triangle adjacency through shared edges (undirected vertex pairs): sort the 3 nt edges by
  // key; triangles in a run of equal keys are neighbours (compressed rows in adjStart/adj).
  struct EdgeRef {
    uint64_t key;
    uint32_t tri;
  };
  std::vector<EdgeRef> edges;
  edges.reserve(nt * 3);
  for (uint32_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = mesh.triangles[t].v[k], b = mesh.triangles[t].v[(k + 1) % 3];
      edges.push_back({(uint64_t(std::min(a, b)) << 32) | std::max(a, b), t});
    }
  std::sort(edges.begin(), edges.end(), [](const EdgeRef& x, const EdgeRef& y) { return x.key < y.key; });
  std::vector<uint32_t> adjStart(nt + 1, 0), adj;
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<uint32_t> fill(adjStart.begin(), adjStart.end() - 1);
    for (size_t i = 0; i < edges.size();) {
      size_t j = i;
      while (j < edges.size() && edges[j].key == edges[i].key) ++j;
      for (size_t x = i; x < j; ++x)
        for (size_t y = i; y < j; ++y)
          if (x != y) {
            if (pass == 0) ++adjStart[edges[x].tri + 1];
            else adj[fill[edges[x].tri]++] = edges[y].tri;
          }
      i = j;
    }
    if (pass == 0) {
      for (size_t t = 0; t < nt; ++t) adjStart[t + 1] += adjStart[t];
      adj.resize(adjStart[nt]);
    }
  }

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
      for (uint32_t k = adjStart[t]; k < adjStart[t + 1]; ++k)
        if (!assigned[adj[k]]) queue.push_back(adj[k]);
    }
    g.vertexCount = uint32_t(locals.size());
    for (uint32_t v : locals) localOf[v] = UINT32_MAX;
    out.glyphlets.push_back(g);
  }
  return out;
}

}  // namespace meshtext
