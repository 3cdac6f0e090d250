// Outline -> GlyphMesh: the stages of DESIGN.md §1 in order (stages.h lists the files).
//
//   cubics -> quadratics -> pieces -> resolve fill region -> classify + split overlapping
//   curve triangles -> CDT of the solid region -> shared vertices + solid/curve triangles
//
// Tolerances, in font units, all from the glyph's size (coordinates up to a few thousand units):
//   eps        1e-7 of the glyph's extent: points closer than this are one point, curves closer
//              than this touch. Far below the 1e-4 em a glyph check looks at, far above double
//              rounding (1e-16 relative). Resolution that fails is tried once more at 100 eps.
//   flat       options.tolerance / 8: a curve piece that must be flattened (see classify.cpp)
//              moves the boundary by less than this, on top of the cubic approximation.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "stages.h"

namespace meshtext {

using namespace detail;

namespace {

struct PointIndex {
  std::unordered_map<uint64_t, uint32_t> map;  // key: the two coordinates' float bits
  std::vector<Vec2>* points;
  static uint64_t keyOf(Vec2 p) {
    const float fx = float(p.x) + 0.0f, fy = float(p.y) + 0.0f;  // + 0: -0 becomes +0
    uint32_t bx, by;
    std::memcpy(&bx, &fx, 4);
    std::memcpy(&by, &fy, 4);
    return (uint64_t(bx) << 32) | by;
  }
  uint32_t get(Vec2 p) {
    auto [it, inserted] = map.try_emplace(keyOf(p), uint32_t(points->size()));
    if (inserted) points->push_back(p);
    return it->second;
  }
};

}  // namespace

Expected<GlyphMesh> buildGlyphMesh(const Outline& outline, const MeshOptions& options, MeshStats* stats) {
  GlyphMesh mesh;
  bool hasCubic = false;
  double extent = 0;
  for (const Contour& c : outline.contours)
    for (const Segment& s : c.segments) {
      hasCubic |= s.kind == Segment::Cubic;
      for (int k = 0; k < 4; ++k) extent = std::max({extent, std::abs(s.p[k].x), std::abs(s.p[k].y)});
      for (int k = 0; k < 4; ++k)
        if (!std::isfinite(s.p[k].x) || !std::isfinite(s.p[k].y)) return Error{"outline has a non-finite coordinate"};
    }
  if (outline.contours.empty()) return mesh;
  const double eps = 1e-7 * std::max(extent, 1.0);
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
  Expected<int> rounds = splitOverlappingCurves(kept, options.tolerance / 8, options.maxSplitRounds);
  if (!rounds) return Error{rounds.error()};
  if (stats) {
    stats->resolvedPieces = uint32_t(kept.size());
    stats->intersections = resolved->intersections;
    stats->splitRounds = uint32_t(*rounds);
  }

  // Solid region: lines, chords of convex curves, a-c-b of concave ones.
  SolidRegion region;
  PointIndex index{{}, &region.points};
  struct Curve {
    uint32_t a, b;
    Vec2 c;
    CurveClass kind;
  };
  std::vector<Curve> curves;
  for (const Piece& p : kept) {
    const uint32_t a = index.get(p.a), b = index.get(p.b);
    const CurveClass k = classify(p);
    if (k == CurveClass::Concave) {
      const uint32_t c = index.get(p.c);
      region.edges.push_back({a, c});
      region.edges.push_back({c, b});
    } else {
      region.edges.push_back({a, b});
    }
    if (k != CurveClass::Line) curves.push_back({a, b, p.c, k});
  }
  Expected<SolidTriangulation> tri = triangulateSolid(region);
  if (!tri) return Error{tri.error()};

  // Shared vertices: the CDT's points, then convex control points (concave ones are CDT points).
  std::vector<Vec2> points = tri->points;
  PointIndex all{{}, &points};
  for (uint32_t i = 0; i < points.size(); ++i) all.map.try_emplace(all.keyOf(points[i]), i);
  for (const auto& t : tri->triangles) mesh.triangles.push_back({{t[0], t[1], t[2]}, TriangleType::Solid});
  for (const Curve& c : curves) {
    const uint32_t ci = all.get(c.c);
    mesh.triangles.push_back({{c.a, ci, c.b}, c.kind == CurveClass::Convex ? TriangleType::Convex : TriangleType::Concave});
  }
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
    const double tri = 0.5 * std::abs((double(b.x) - a.x) * (double(c.y) - a.y) - (double(b.y) - a.y) * (double(c.x) - a.x));
    // Archimedes: a parabolic segment is 2/3 of its control triangle.
    area += t.type == TriangleType::Solid ? tri : t.type == TriangleType::Convex ? tri * 2 / 3 : tri / 3;
  }
  return area;
}

}  // namespace meshtext
