// meshtext text module — outlines, glyph meshes, glyphlets, and drawing them.
//
// Coordinate spaces: outlines, GlyphMesh vertices and glyphlet vertices are in font units
// (y up, as in the font), unhinted; scale lives in the run transform (DESIGN.md §4).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "meshtext/engine.h"
#include "shared.h"

namespace meshtext {

// ---- Outlines (font units) -----------------------------------------------------------------

struct Vec2 {
  double x = 0, y = 0;
};

// One piece of a closed contour. p[0] is the start, the end is p[1] (line), p[2] (quadratic,
// control p[1]) or p[3] (cubic, controls p[1], p[2]); each segment starts where the previous
// one ends and the last ends where the first starts.
struct Segment {
  enum Kind : uint8_t { Line, Quadratic, Cubic };
  Kind kind = Line;
  Vec2 p[4];
  Vec2 end() const { return p[kind == Line ? 1 : kind == Quadratic ? 2 : 3]; }
};

struct Contour {
  std::vector<Segment> segments;
};

enum class FillRule : uint8_t { NonZero, EvenOdd };

struct Outline {
  std::vector<Contour> contours;
  FillRule fill = FillRule::NonZero;
};

// ---- Glyph meshes (DESIGN.md §1) -----------------------------------------------------------

enum class TriangleType : uint8_t {
  Solid = MT_TRI_SOLID,
  Convex = MT_TRI_CONVEX,    // curve triangle (a, c, b): keeps f = u^2 - v <= 0
  Concave = MT_TRI_CONCAVE,  // curve triangle (a, c, b): keeps f >= 0
};

struct MeshTriangle {
  uint32_t v[3];  // vertex indices; curve triangles in (a, c, b) order
  TriangleType type;
};

// Shared vertices: a vertex used by solid and curve triangles is stored once.
struct GlyphMesh {
  std::vector<gpu::vec2> vertices;  // font units
  std::vector<MeshTriangle> triangles;
};

// A glyph's glyphlets in GPU form: vertex and triangle arrays with glyphlet ranges into them
// (vertexBase/triangleBase relative to this glyph's arrays).
struct GlyphletMesh {
  std::vector<gpu::vec2> vertices;
  std::vector<uint32_t> triangles;  // gpu::packTriangle words, local indices
  std::vector<gpu::GpuGlyphlet> glyphlets;
};

// Packs a mesh that already fits one glyphlet (<= 64 vertices, <= 124 triangles). Returns an
// Error naming the counts otherwise.
Expected<GlyphletMesh> packSingleGlyphlet(const GlyphMesh& mesh);

// ---- The example of DESIGN.md §1: a right parenthesis ---------------------------------------
//
//        A1 A2            (units: font units, unitsPerEm 1000, y up)
//         \  \__ cU
//          \    \         outer side: two convex quadratics A2-cU-M, M-cL-B2
//     ciU   |    M        inner side: two concave quadratics B1-ciL-Mi, Mi-ciU-A1
//     Mi    |    |        caps: lines A1-A2 (top), B2-B1 (bottom)
//     ciL  /  __/ cL
//         /  /
//        B1 B2
Outline parenOutline();
// The same glyph triangulated by hand: 6 solid, 2 convex, 2 concave triangles.
GlyphMesh parenMesh();
constexpr float kParenUnitsPerEm = 1000.0f;

// ---- Exact point-in-outline test (CPU reference for golden images and glyph checks) ---------

// Winding number of a closed outline around p (lines, quadratics and cubics evaluated exactly
// by their crossings with the ray y = p.y to the right of p).
int windingNumber(const Outline& outline, Vec2 p);
bool insideOutline(const Outline& outline, Vec2 p);

// ---- Preview drawing (the foundation's single-glyph mesh pipeline) --------------------------
//
// Draws the glyphlets of one glyph with a mesh shader: one workgroup per glyphlet, the
// per-primitive triangle type, and (u,v) from the barycentric extension or from the
// per-primitive uv matrix. Used by the demo and the golden test until the full renderer
// (one draw for a whole frame of text) exists.
enum class BarycentricPath : uint8_t { Emulated, Extension };

struct GlyphPreview {
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  Buffer vertices, triangles, glyphlets;
  uint32_t glyphletCount = 0;
  BarycentricPath path = BarycentricPath::Emulated;
};

// Error when `path` is Extension and the device has no fragment-shader barycentrics.
Expected<GlyphPreview> createGlyphPreview(const Context& ctx, const GlyphletMesh& glyph, const RenderTargetDesc& target,
                                          BarycentricPath path);
void destroyGlyphPreview(const Context& ctx, GlyphPreview& preview);
// transform: font units -> clip space (column-major); colour: premultiplied linear RGBA.
void recordGlyphPreview(const Context& ctx, VkCommandBuffer cmd, const GlyphPreview& preview,
                        const float transform[16], const float color[4]);

}  // namespace meshtext
