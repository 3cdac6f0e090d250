// meshtext — limits and GPU structs shared by C++ and GLSL (niagara's config.h idiom).
//
// Every struct here is std430 on the GLSL side; the C++ side mirrors it with
// static_asserts on size and offsets (tests/gpu/test_shader_layout.cpp also reflects the
// compiled SPIR-V with spirv-cross and compares). Layout rules kept on purpose
// (docs/DESIGN.md §5): mat4 first, strides multiples of 16 (or 8 for the vec2
// vertex array), no vec3.
#ifndef MESHTEXT_GPU_TYPES_H
#define MESHTEXT_GPU_TYPES_H

// ---- Glyphlet limits (docs/DESIGN.md §3): one mesh workgroup's outputs hold a glyphlet (or a
// pack of small ones, text.task.glsl). ---------------------------------------------------
// 64 vertices / 124 triangles: the AMD GPUOpen mesh-shader font paper's choice; 124 keeps a
// glyphlet's primitive output under 128 and its local indices in 8 bits.
#define MT_GLYPHLET_MAX_VERTICES 64
#define MT_GLYPHLET_MAX_TRIANGLES 124
// Invocations per mesh workgroup: the H100's preferred mesh workgroup size is 32.
#define MT_MESH_WORKGROUP_SIZE 32
// Characters per task workgroup (one invocation each; docs/DESIGN.md §2 asks for 32-64).
#define MT_TASK_WORKGROUP_SIZE 32
// Characters per workgroup of the indirect renderer's culling pass (text_cull.comp.glsl): the
// width of its shared-memory scan.
#define MT_CULL_WORKGROUP_SIZE 256

// ---- Triangle word: bits 0-7, 8-15, 16-23 = local vertex indices (a, c, b for curves),
// bits 24-25 = type, bits 26-31 = paint index (0 for font glyphs; vector art will index a
// per-shape palette with it, 64 paints per glyphlet).
#define MT_TRI_SOLID 0u
#define MT_TRI_CONVEX 1u   // keep f = u^2 - v <= 0 (bulge between chord and curve)
#define MT_TRI_CONCAVE 2u  // keep f >= 0 (between curve and control point)
#define MT_TRI_TYPE_SHIFT 24
#define MT_TRI_TYPE_BITS 2
#define MT_TRI_PAINT_SHIFT 26
#define MT_TRI_PAINT_BITS 6

// ---- Per-primitive word from the text mesh shader to its fragment shader: bits 0-1 the
// triangle type, bit 2 set when the run has a clip rectangle (the fragment shader reads it
// from the run table), bit 3 set when the run has a paint (GpuRun::paint: the fragment shader
// reads the run and the paint table only then), bits 4-31 the run index.
#define MT_PRIM_CLIP 4u
#define MT_PRIM_PAINT 8u
// Analytic anti-aliasing only (where bits 0-1 are 0): the run is blurred (GpuRun::blurSigma).
#define MT_PRIM_BLUR 1u
// Per-sample pipelines: type 3 (no triangle has it) marks a blurred run's quad, whose fragment
// shader computes the blurred coverage (docs/DESIGN.md §2 "Soft shadow"); its bits 4-31 are
// then the character's index in the frame (the run is the character's), not the run's.
#define MT_PRIM_BLUR_QUAD 3u
#define MT_PRIM_RUN_SHIFT 4
#define MT_MAX_RUNS (1u << (32 - MT_PRIM_RUN_SHIFT))

// ---- Per-primitive character word of analytic anti-aliasing (text.mesh.glsl to
// text_analytic.frag.glsl): bits 0-27 the character's index in the frame, bits 28-31 which of
// the next MT_ANALYTIC_NEIGHBOURS characters of its run reach its glyph (their coverage is
// summed into its pixels).
#define MT_ANALYTIC_NEIGHBOURS 4u
#define MT_ANALYTIC_NEIGHBOUR_SHIFT 28
#define MT_ANALYTIC_MAX_CHARACTERS (1u << MT_ANALYTIC_NEIGHBOUR_SHIFT)
// A blurred run's fragment finds the characters that reach it itself: the next
// MT_BLUR_NEIGHBOURS characters of its run (its footprint spans more than 4).
#define MT_BLUR_NEIGHBOURS 16u
// ---- Coarse cell grid of analytic anti-aliasing (docs/DESIGN.md §1 "Cells wholly inside or
// outside"): MT_CELL_GRID x MT_CELL_GRID cells of equal size over a glyph's bounds, 2 bits
// each, one uint per row (cell i of a row at bits 2i, 2i + 1). A cell no curve's control
// box meets is empty or full (its centre's winding number decides); every other is partial.
// 0 is partial, so a zero word walks the curves.
#define MT_CELL_GRID 16u
#define MT_CELL_PARTIAL 0u
#define MT_CELL_EMPTY 1u
#define MT_CELL_FULL 2u
#define MT_GRID_CELLS 1u
// ---- Area grid of soft shadows (docs/DESIGN.md §2 "Soft shadow"): the fill's exact share of
// each cell of the same MT_CELL_GRID x MT_CELL_GRID cells, a byte each (255 = full), cell i of
// row j in byte i % 4 (low byte first) of uint 4j + i / 4: a row in 4 uints, the grid in
// MT_AREA_GRID_BANDS GpuBand records (firstCurve, curveCount: two uints each).
#define MT_GRID_AREAS 2u
#define MT_AREA_GRID_BANDS (MT_CELL_GRID * MT_CELL_GRID / 8u)

#ifdef __cplusplus
#include <cstddef>
#include <cstdint>
namespace meshtext::gpu {
using uint = uint32_t;
struct vec2 {
  float x, y;
};
struct vec4 {
  float x, y, z, w;
};
struct mat4 {
  float m[16];
};  // column-major, as GLSL
#define MT_STRUCT(name) struct name
#define MT_ADDRESS uint64_t
#else
#define MT_STRUCT(name) struct name
#define MT_ADDRESS uvec2  // GL_EXT_buffer_reference_uvec2: low word first, as uint64_t
#endif

// One glyphlet: a piece of a glyph of at most MT_GLYPHLET_MAX_* vertices / triangles.
MT_STRUCT(GpuGlyphlet) {
  uint vertexBase;     // first vertex in the vertex table
  uint triangleBase;   // first triangle word in the triangle table
  uint vertexCount;    // <= MT_GLYPHLET_MAX_VERTICES
  uint triangleCount;  // <= MT_GLYPHLET_MAX_TRIANGLES
};

// Glyph-index offset table entry, indexed by global glyph index (font base + glyph id).
MT_STRUCT(GpuGlyphEntry) {
  uint firstGlyphlet;
  uint glyphletCount;      // 0 = empty glyph (space): the task shader launches nothing
  float invUnitsPerEm;     // 1 / the font's unitsPerEm: font units -> em
  uint firstGlyphletSize;  // the first glyphlet's vertexCount | triangleCount << 8 (task-shader packing)
  vec4 bounds;             // xMin, yMin, xMax, yMax of the glyph's vertices, font units (culling)
  // Analytic anti-aliasing (docs/DESIGN.md §1): the glyph's resolved boundary in bandCount
  // horizontal bands of equal height from bounds.y; band of y = (y - bounds.y) * bandScale.
  uint firstBand;   // into the band table
  uint bandCount;   // 0: no boundary curves (empty glyph)
  float bandScale;  // bands per font unit
  // MT_GRID_* bits: the grids that follow its bands in the band table, in this order.
  // MT_GRID_CELLS: the cell grid (MT_CELL_GRID uints, one a row from bounds.y) as
  // MT_CELL_GRID / 2 GpuBand records; without it every pixel walks curves.
  // MT_GRID_AREAS: the area grid (MT_AREA_GRID_BANDS GpuBand records); without it a soft
  // shadow's pixels walk curves.
  uint grids;
};

// Analytic anti-aliasing: one horizontal band of a glyph, the curves that reach into it.
MT_STRUCT(GpuBand) {
  uint firstCurve;  // into the curve table
  uint curveCount;
};

// One piece of a glyph's resolved boundary (fill on its left): a quadratic (a, c, b), a line
// with c its midpoint; glyph-local font units. A curve that spans several bands is stored in
// each; firstBand (the lowest, relative to the glyph) lets a pixel that reads several bands
// count it once.
MT_STRUCT(GpuCurve) {
  vec2 a;
  vec2 c;
  vec2 b;
  uint firstBand;
  uint pad0;
};

// Per-frame: one record per character (docs/DESIGN.md §2).
MT_STRUCT(GpuCharacter) {
  vec2 pen;    // pen position in em of the run's space: point = pen + local * invUnitsPerEm
  uint glyph;  // global glyph index
  uint run;    // index into the run table
};

// Per-frame: one record per run (one text component's placement).
MT_STRUCT(GpuRun) {
  mat4 transform;  // run space (em, y up) -> clip space
  vec4 color;      // premultiplied linear RGBA
  vec4 clip;       // clip rectangle in framebuffer pixels (x0, y0, x1, y1); x1 < x0 = none
  uint flags;      // MT_RUN_* bits
  float depth;     // NDC depth of the whole run (its slice; strict LESS: first write wins)
  // 0: the run is `color`. Else an index into the paint table (GpuPaint): the fragment shader
  // evaluates the paint at the glyph-local position and multiplies it by `color` (a
  // premultiplied modulator: opacity and tint).
  uint paint;
  // A soft shadow's blur: the Gaussian's sigma in framebuffer pixels (CSS blur radius / 2),
  // drawn by analytic coverage (analytic_coverage.glsl); 0: the run's glyphs are sharp.
  float blurSigma;
};
#define MT_RUN_WORLD 1u                 // a world label (else HUD); informational for the shaders
#define MT_RUN_DEPTH_FROM_TRANSFORM 2u  // depth from the transform, not the constant slice
#define MT_RUN_CLIP 4u                  // clip rectangle active
#define MT_RUN_LINEAR_PAINT 8u          // the paint's sRGB-encoded colour is linearized (sRGB targets)

// ---- Paint servers (SVG gradients, docs/DESIGN.md §3 "Paints") ------------------------------
#define MT_PAINT_LINEAR 0u
#define MT_PAINT_RADIAL 1u
#define MT_SPREAD_PAD 0u
#define MT_SPREAD_REFLECT 1u
#define MT_SPREAD_REPEAT 2u
// One gradient, in the glyph-local units of the shape that uses it (vector art: root user
// units, y up). Linear: t = dot(mapX.xy, local) + mapX.z. Radial (SVG 2's two circles, the
// focal circle at the origin of the mapped space): q = (dot(mapX.xy, local) + mapX.z,
// dot(mapY.xy, local) + mapY.z), t the largest s with |q - s * focal.xy| = focal.z + s *
// focal.w and focal.z + s * focal.w >= 0. The stops' colour at t (spread applied), straight
// sRGB interpolated then premultiplied as librsvg does, times mapX.w (an opacity), then
// over + (1 - over.a) * (g + (1 - g.a) * under): the cells of a composited group.
MT_STRUCT(GpuPaint) {
  vec4 mapX;       // w: opacity of the gradient inside its layer (1 outside composited groups)
  vec4 mapY;       // w: unused
  vec4 focal;      // radial: centre minus focus (xy), focal radius (z), radius minus focal radius (w)
  vec4 under;      // premultiplied sRGB-encoded colour under the gradient (0: none)
  vec4 over;       // premultiplied sRGB-encoded colour over it (0: none)
  uint kind;       // MT_PAINT_*
  uint spread;     // MT_SPREAD_*
  uint firstStop;  // into the stop table
  uint stopCount;  // >= 2
};
// One gradient stop: straight sRGB colour and alpha (stop-opacity multiplied in) at `offset`
// (0..1, non-decreasing within a gradient).
MT_STRUCT(GpuPaintStop) {
  vec4 color;
  float offset;
  uint pad0;
  uint pad1;
  uint pad2;
};

// Push constants of the text pipeline: per-frame and table buffers by device address.
MT_STRUCT(TextPush) {
  MT_ADDRESS characters;  // GpuCharacter[characterCount], this frame
  MT_ADDRESS runs;        // GpuRun[], this frame
  MT_ADDRESS entries;     // GpuGlyphEntry[] by global glyph index
  MT_ADDRESS glyphlets;   // GpuGlyphlet[]
  MT_ADDRESS vertices;    // vec2[] font units
  MT_ADDRESS triangles;   // uint[] packed triangle words
  MT_ADDRESS bands;       // GpuBand[] (analytic anti-aliasing)
  MT_ADDRESS curves;      // GpuCurve[] (analytic anti-aliasing)
  MT_ADDRESS paints;      // GpuPaint[] by GpuRun::paint (0 unused)
  MT_ADDRESS paintStops;  // GpuPaintStop[]
  uint characterCount;
  uint taskGroupsX;  // task grid width: workgroup id = x + y * taskGroupsX
  vec2 viewport;     // framebuffer size in pixels
};

// ---- The indirect renderer (Renderer::Indirect, docs/DESIGN.md §2 "Indirect renderer") ----

// VkDrawIndirectCommand, written by the culling pass (text_cull.comp.glsl) per character:
// firstInstance = the character's index. Loop-Blinn: firstVertex = 3 x the glyph's first
// triangle word, vertexCount = 3 x its triangles (the vertex shader pulls triangle
// gl_VertexIndex / 3, corner gl_VertexIndex % 3). Analytic: vertexCount 6 (one quad),
// firstVertex = 6 x the MT_ANALYTIC_* neighbour bits. Culled: instanceCount 0 (the full list)
// or left out (the compacted one).
MT_STRUCT(GpuDrawCommand) {
  uint vertexCount;
  uint instanceCount;
  uint firstVertex;
  uint firstInstance;
};

// Push constants of the culling pass. The names the text pipeline's shaders share with
// TextPush (characters, runs, entries, characterCount, viewport) mean the same.
MT_STRUCT(CullPush) {
  MT_ADDRESS characters;   // GpuCharacter[characterCount], this frame
  MT_ADDRESS runs;         // GpuRun[], this view
  MT_ADDRESS entries;      // GpuGlyphEntry[]
  MT_ADDRESS glyphlets;    // GpuGlyphlet[]
  MT_ADDRESS commands;     // GpuDrawCommand[characterCount]: every character, culled ones empty
  MT_ADDRESS compacted;    // GpuDrawCommand[]: the drawn ones in character order (draw count)
  MT_ADDRESS groupCounts;  // uint[groups]: drawn per workgroup, then their exclusive prefix
  MT_ADDRESS drawCount;    // uint: the compacted list's length
  uint characterCount;
  uint groupsX;   // dispatch width: workgroup id = x + y * groupsX
  vec2 viewport;  // framebuffer size in pixels
};

// ---- Vertex-pipeline comparison paths (docs/DESIGN.md §2 baselines; docs/PERFORMANCE.md) ----

// Path (c), one vkCmdDrawIndexedIndirect: per character, read by gl_InstanceIndex
// (firstInstance = character index).
MT_STRUCT(GpuIndirectCharacter) {
  vec2 pen;             // em, run space
  float invUnitsPerEm;  // the glyph's font: font units -> em
  uint run;             // index into the run table
};
MT_STRUCT(IndirectPush) {
  MT_ADDRESS characters;  // GpuIndirectCharacter[], this frame
  MT_ADDRESS runs;        // GpuRun[], this frame
};

#ifdef __cplusplus
static_assert(sizeof(GpuDrawCommand) == 16 && offsetof(GpuDrawCommand, firstInstance) == 12);
static_assert(sizeof(CullPush) == 80 && offsetof(CullPush, characterCount) == 64 && offsetof(CullPush, viewport) == 72);
static_assert(sizeof(GpuIndirectCharacter) == 16 && offsetof(GpuIndirectCharacter, run) == 12);
static_assert(sizeof(IndirectPush) == 16);
static_assert(sizeof(GpuGlyphlet) == 16);
static_assert(sizeof(GpuGlyphEntry) == 48 && offsetof(GpuGlyphEntry, invUnitsPerEm) == 8 &&
              offsetof(GpuGlyphEntry, bounds) == 16 && offsetof(GpuGlyphEntry, firstBand) == 32);
static_assert(sizeof(GpuBand) == 8 && sizeof(GpuCurve) == 32 && offsetof(GpuCurve, firstBand) == 24);
static_assert(sizeof(TextPush) == 96 && offsetof(TextPush, paints) == 64 && offsetof(TextPush, characterCount) == 80 &&
              offsetof(TextPush, viewport) == 88);
static_assert(sizeof(GpuPaint) == 96 && offsetof(GpuPaint, under) == 48 && offsetof(GpuPaint, kind) == 80);
static_assert(sizeof(GpuPaintStop) == 32 && offsetof(GpuPaintStop, offset) == 16);
static_assert(sizeof(GpuCharacter) == 16 && offsetof(GpuCharacter, glyph) == 8);
static_assert(sizeof(GpuRun) == 112 && offsetof(GpuRun, color) == 64 && offsetof(GpuRun, clip) == 80 &&
              offsetof(GpuRun, flags) == 96 && offsetof(GpuRun, depth) == 100 && offsetof(GpuRun, paint) == 104);

constexpr uint packTriangle(uint i0, uint i1, uint i2, uint type, uint paint = 0) {
  return i0 | (i1 << 8) | (i2 << 16) | (type << MT_TRI_TYPE_SHIFT) | (paint << MT_TRI_PAINT_SHIFT);
}
// GpuGlyphEntry::firstGlyphletSize and back.
constexpr uint packGlyphletSize(uint vertexCount, uint triangleCount) { return vertexCount | (triangleCount << 8); }
constexpr uint glyphletSizeVertices(uint size) { return size & 0xffu; }
constexpr uint glyphletSizeTriangles(uint size) { return (size >> 8) & 0xffu; }
constexpr uint triangleType(uint word) { return (word >> MT_TRI_TYPE_SHIFT) & 3u; }
constexpr uint trianglePaint(uint word) { return word >> MT_TRI_PAINT_SHIFT; }
}  // namespace meshtext::gpu
#endif

#endif  // MESHTEXT_GPU_TYPES_H
