// Outline -> GlyphMesh: the stages of docs/DESIGN.md §1 in order (stages.h lists the files).
//
//   cubics -> quadratics -> pieces -> resolve fill region -> classify + split overlapping
//   curve triangles -> CDT of the solid region -> shared vertices + solid/curve triangles
//
// Tolerances, in font units, all from the glyph's size (coordinates up to a few thousand units):
//   eps        1e-7 of the glyph's extent: points closer than this are one point, curves closer
//              than this touch. Far below the 1e-4 em a glyph check looks at, far above double
//              rounding (1e-16 relative). Resolution that fails is tried once more at 100 eps.
//   flat       options.tolerance / 8: a curve piece that must be flattened (see split.cpp)
//              moves the boundary by less than this, on top of the cubic approximation.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "glyph/stages.h"

namespace meshtext {

using namespace detail;

namespace {

// Vertices are shared by their float position, which is what the GPU sees.
uint64_t floatKey(Vec2 p) {
  const float fx = float(p.x) + 0.0f, fy = float(p.y) + 0.0f;  // + 0: -0 becomes +0
  uint32_t bx, by;
  std::memcpy(&bx, &fx, 4);
  std::memcpy(&by, &fy, 4);
  return (uint64_t(bx) << 32) | by;
}

// The resolved pieces as the GPU sees them (floats), for analytic anti-aliasing.
std::vector<BoundaryCurve> boundaryOf(const std::vector<Piece>& pieces) {
  std::vector<BoundaryCurve> out;
  out.reserve(pieces.size());
  auto f2 = [](Vec2 p) { return gpu::vec2{float(p.x), float(p.y)}; };
  for (const Piece& p : pieces) out.push_back({f2(p.a), f2(p.c), f2(p.b)});
  return out;
}

}  // namespace

Expected<GlyphMesh> buildGlyphMesh(const Outline& outline, const MeshOptions& options, MeshStats* stats) {
  if (!hasGlyphBuilder())
    return Error{"not built: this meshtext has no glyph builder (MESHTEXT_GLYPH_BUILDER=OFF); bake the glyph "
                 "(meshtext-bake) and load it with loadBakedGlyphs"};
  GlyphMesh mesh;
  bool hasCubic = false;
  for (const Contour& c : outline.contours)
    for (const Segment& s : c.segments) {
      hasCubic |= s.kind == Segment::Cubic;
      for (int k = 0; k < s.pointCount(); ++k)
        if (!std::isfinite(s.p[k].x) || !std::isfinite(s.p[k].y)) return Error{"outline has a non-finite coordinate"};
    }
  if (outline.contours.empty()) return mesh;
  const double eps = 1e-7 * std::max(outlineExtent(outline), 1.0);
  const Outline quads = hasCubic ? cubicsToQuadratics(outline, options.tolerance) : Outline{};
  std::vector<Piece> pieces = piecesFromOutline(hasCubic ? quads : outline, eps);

  Expected<Resolved> resolved = resolveFillRegion(pieces, outline.fill, eps);
  if (!resolved) {
    // Curves that run within a hair of each other without meeting (duplicated contours moved
    // by a rounding in a variable font, say) resolve once eps is wide enough to call them
    // coincident: one retry at 100 eps, still far below what a glyph check looks at.
    resolved = resolveFillRegion(piecesFromOutline(hasCubic ? quads : outline, 100 * eps), outline.fill, 100 * eps);
    if (!resolved) return Error{resolved.error()};
  }
  std::vector<Piece>& kept = resolved->pieces;
  mesh.boundary = boundaryOf(kept);
  Expected<int> rounds = splitOverlappingCurves(kept, options.tolerance / 8, options.maxSplitRounds);
  if (!rounds) return Error{rounds.error()};
  if (stats) {
    stats->resolvedPieces = uint32_t(kept.size());
    stats->intersections = resolved->intersections;
    stats->splitRounds = uint32_t(*rounds);
  }

  // Points of the pieces by float position: end points and concave control points go into the
  // CDT; convex control points only into curve triangles. Slot 3i, 3i+1, 3i+2 = a, b, c of
  // piece i; equal positions get one id by sorting (ids with kMeshOnly are not CDT points).
  constexpr uint32_t kMeshOnly = 0x80000000u;
  const uint32_t nk = uint32_t(kept.size());
  std::vector<CurveClass> kind(nk);
  struct Slot {
    uint64_t key;
    uint32_t slot;
  };
  std::vector<Slot> slots;
  slots.reserve(3 * nk);
  auto slotPoint = [&](uint32_t s) { return s % 3 == 0 ? kept[s / 3].a : s % 3 == 1 ? kept[s / 3].b : kept[s / 3].c; };
  for (uint32_t i = 0; i < nk; ++i) {
    kind[i] = classify(kept[i]);
    slots.push_back({floatKey(kept[i].a), 3 * i});
    slots.push_back({floatKey(kept[i].b), 3 * i + 1});
    if (kind[i] != CurveClass::Line) slots.push_back({floatKey(kept[i].c), 3 * i + 2});
  }
  std::sort(slots.begin(), slots.end(), [](const Slot& x, const Slot& y) { return x.key < y.key; });
  SolidRegion region;
  std::vector<Vec2> meshOnly;
  std::vector<uint32_t> id(3 * nk, UINT32_MAX);
  for (size_t r0 = 0; r0 < slots.size();) {
    size_t r1 = r0;
    bool inCdt = false;
    for (; r1 < slots.size() && slots[r1].key == slots[r0].key; ++r1) {
      const uint32_t s = slots[r1].slot;
      inCdt |= s % 3 != 2 || kind[s / 3] == CurveClass::Concave;
    }
    const Vec2 p = slotPoint(slots[r0].slot);
    uint32_t pid;
    if (inCdt) {
      pid = uint32_t(region.points.size());
      region.points.push_back(p);
    } else {
      pid = kMeshOnly | uint32_t(meshOnly.size());
      meshOnly.push_back(p);
    }
    for (size_t x = r0; x < r1; ++x) id[slots[x].slot] = pid;
    r0 = r1;
  }
  // Solid region: lines, chords of convex curves, a-c-b of concave ones.
  for (uint32_t i = 0; i < nk; ++i) {
    const uint32_t a = id[3 * i], b = id[3 * i + 1], c = id[3 * i + 2];
    if (kind[i] == CurveClass::Concave) {
      region.edges.push_back({a, c});
      region.edges.push_back({c, b});
    } else {
      region.edges.push_back({a, b});
    }
  }
#if MESHTEXT_GLYPH_BUILDER
  Expected<SolidTriangulation> tri = triangulateSolid(region);
#else
  Expected<SolidTriangulation> tri = Error{"no CDT without the glyph builder"};  // not reached: checked above
#endif
  if (!tri) return Error{tri.error()};

  // Shared vertices: the CDT's points (with any it added), then the convex control points.
  std::vector<Vec2> points = std::move(tri->points);
  const uint32_t meshOnlyBase = uint32_t(points.size());
  points.insert(points.end(), meshOnly.begin(), meshOnly.end());
  auto vertex = [&](uint32_t pid) { return pid & kMeshOnly ? meshOnlyBase + (pid & ~kMeshOnly) : pid; };
  mesh.triangles.reserve(tri->triangles.size() + nk);
  for (const auto& t : tri->triangles) mesh.triangles.push_back({{t[0], t[1], t[2]}, TriangleType::Solid});
  for (uint32_t i = 0; i < nk; ++i)
    if (kind[i] != CurveClass::Line)
      mesh.triangles.push_back({{vertex(id[3 * i]), vertex(id[3 * i + 2]), vertex(id[3 * i + 1])},
                                kind[i] == CurveClass::Convex ? TriangleType::Convex : TriangleType::Concave});
  // Keep only the vertices some triangle uses (CGAL may have added some outside the fill).
  std::vector<uint32_t> remap(points.size(), UINT32_MAX);
  for (MeshTriangle& t : mesh.triangles)
    for (uint32_t& v : t.v) {
      if (remap[v] == UINT32_MAX) {
        remap[v] = uint32_t(mesh.vertices.size());
        mesh.vertices.push_back({float(points[v].x), float(points[v].y)});
      }
      v = remap[v];
    }
  return mesh;
}

Expected<Glyph> buildGlyph(const Font& font, uint32_t glyphId, const CurveTolerance& tolerance, MeshStats* stats) {
  Expected<GlyphOutline> outline = loadGlyphOutline(font, glyphId);
  if (!outline) return Error{outline.error()};
  MeshOptions options;
  options.tolerance = curveToleranceUnits(font.unitsPerEm, tolerance);
  Expected<GlyphMesh> mesh = buildGlyphMesh(outline->outline, options, stats);
  if (!mesh) return Error{font.name + ": glyph " + std::to_string(glyphId) + ": " + mesh.error()};
  Glyph g;
  g.metrics = outline->metrics;
  g.glyphlets = buildGlyphlets(*mesh);
  g.mesh = std::move(*mesh);
  return g;
}

double meshArea(const GlyphMesh& mesh) {
  double area = 0;
  for (const MeshTriangle& t : mesh.triangles) {
    const gpu::vec2 a = mesh.vertices[t.v[0]], b = mesh.vertices[t.v[1]], c = mesh.vertices[t.v[2]];
    const double tri = 0.5 *
                       std::abs((double(b.x) - a.x) * (double(c.y) - a.y) - (double(b.y) - a.y) * (double(c.x) - a.x));
    // Archimedes: a parabolic segment is 2/3 of its control triangle.
    area += t.type == TriangleType::Solid ? tri : t.type == TriangleType::Convex ? tri * 2 / 3 : tri / 3;
  }
  return area;
}

}  // namespace meshtext
