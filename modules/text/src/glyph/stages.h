// Internal plain-data interfaces between the glyph-building stages (not installed), in the
// order mesh.cpp runs them (docs/DESIGN.md §1):
//
//   glyph/outline.cpp      FreeType outline -> Outline; cubics -> quadratics
//   glyph/pieces.cpp       segments -> directed pieces (before fill-region resolution)
//   glyph/resolve.cpp      fill-region resolution (split at intersections, keep one-sided pieces)
//   glyph/split.cpp        convex / concave; t = 1/2 splitting of overlapping curve triangles
//   glyph/triangulate.cpp  CGAL constrained Delaunay triangulation of the solid region (only CGAL user)
//   glyph/mesh.cpp         the stages in order -> GlyphMesh
//   vector/arc.cpp         elliptical arcs -> quadratics (SVG paths, strokes)
//
// All coordinates are font units (y up). Small geometry (Vec2 operations, Quadratic, boxes):
// geometry.h.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "glyph/geometry.h"
#include "meshtext/glyph.h"

struct FT_Outline_;

namespace meshtext::detail {

// ---- outline.cpp ----------------------------------------------------------------------------

// `scale` converts FreeType's coordinates to font units (1 for FT_LOAD_NO_SCALE, 1/64 for
// 26.6 coordinates loaded at ppem = unitsPerEm). Contours come out closed; FreeType's
// implied on-curve points of TrueType become explicit.
Outline outlineFromFreeType(const FT_Outline_& outline, double scale);

// What a loaded font was opened with (font.cpp).
const FontOptions& fontOptions(const Font& font);

// ---- pieces.cpp, split.cpp ------------------------------------------------------------------

// A directed boundary piece: a line a -> b (c its midpoint), or a quadratic (a, c, b).
struct Piece : Quadratic {
  bool line = true;
};

enum class CurveClass : uint8_t { Line, Convex, Concave };

// The segments of a line/quadratic outline as pieces: zero-length segments dropped, quadratics
// whose control point lies within `eps` of the chord made lines (docs/DESIGN.md §1).
std::vector<Piece> piecesFromOutline(const Outline& outline, double eps);
// The largest absolute coordinate of the points the segments use (the scale of the eps of
// resolution: 1e-7 of it, docs/DESIGN.md §1); 0 for an empty outline.
double outlineExtent(const Outline& outline);
// For a piece with the fill on its left: a control point on the fill side is concave.
CurveClass classify(const Piece& piece);
// Splits curve pieces (t = 1/2, de Casteljau) whose triangles (a, c, b) overlap another curve
// triangle or cross another piece's solid edge, or whose solid edges run along or end on
// another's, until none do; a piece already within `flatTolerance` of its chord becomes a line
// instead. Lines with a vertex of a curve's solid edge on them are cut there. Returns the
// rounds used, or an Error after `maxRounds`.
Expected<int> splitOverlappingCurves(std::vector<Piece>& pieces, double flatTolerance, int maxRounds);

// ---- resolve.cpp ----------------------------------------------------------------------------

struct Resolved {
  std::vector<Piece> pieces;   // non-crossing, fill on the left
  uint32_t intersections = 0;  // points that split a piece in its interior
};
// docs/DESIGN.md §1 "resolve the fill region". `eps` (font units): points closer than this are
// one point; curves closer than this touch.
Expected<Resolved> resolveFillRegion(const std::vector<Piece>& pieces, FillRule fill, double eps);

// ---- triangulate.cpp ------------------------------------------------------------------------

struct SolidRegion {
  std::vector<Vec2> points;                    // distinct points
  std::vector<std::array<uint32_t, 2>> edges;  // directed solid boundary, fill on the left
};
struct SolidTriangulation {
  std::vector<Vec2> points;                        // the input points, then points CGAL added where edges cross
  std::vector<std::array<uint32_t, 3>> triangles;  // counter-clockwise, inside the region only
};
// Constrained Delaunay triangulation of the region bounded by `edges`; faces are kept where
// the winding number of the directed edges at their centroid is positive.
Expected<SolidTriangulation> triangulateSolid(const SolidRegion& region);

// ---- vector/arc.cpp -------------------------------------------------------------------------

// Appends the arc of the ellipse (centre, radii rx and ry, x axis rotated by phi radians) from
// parameter angle theta1 through dtheta (radians, signed) as quadratics of at most 45 degrees
// each, within `tolerance` of the ellipse (arc.cpp says how the error is bounded).
void appendEllipseArc(std::vector<Segment>& out, Vec2 centre, double rx, double ry, double phi, double theta1,
                      double dtheta, double tolerance);

}  // namespace meshtext::detail
