// meshtext text module — outlines, glyph meshes, glyphlets, and drawing them.
//
// Coordinate spaces: outlines, GlyphMesh vertices and glyphlet vertices are in font units
// (y up, as in the font), unhinted; scale lives in the run transform (DESIGN.md §4).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "meshtext/ecs.h"
#include "meshtext/engine.h"
#include "meshtext/scene.h"
#include "shared.h"

// HarfBuzz handles (hb.h declares them the same way).
struct hb_blob_t;
struct hb_face_t;
struct hb_font_t;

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

// ---- Fonts (font.cpp, FreeType) -------------------------------------------------------------

struct FontFace;  // FreeType library + face + the font bytes (font.cpp); opaque

struct FontOptions {
  uint32_t faceIndex = 0;  // face in a .ttc/.otc collection
  // Variable fonts: empty = default instance; a named instance ("Bold", "SemiBold Italic");
  // or axis values in design units, "wght=700,opsz=32" (axes not named keep their default).
  std::string instance;
};

// A loaded face. Copies share one FreeType face, which is not thread-safe: use a Font and its
// copies from one thread at a time (load the font once per thread to build in parallel).
struct Font {
  std::shared_ptr<FontFace> face;  // shared: copies of a Font use the same FreeType face
  std::string name;                // the file path, or the name given for memory fonts
  uint32_t unitsPerEm = 0;         // font units per em
  uint32_t glyphCount = 0;
  bool cubic = false;     // CFF/CFF2 outlines (cubics); else TrueType (quadratics)
  bool variable = false;  // has variation axes (then outlines come unrounded, see font.cpp)
};

// Errors name the file and what failed (not found, not a font, no such face / instance).
Expected<Font> loadFont(const std::string& path, const FontOptions& options = {});
// The bytes are kept alive by the Font. `name` is used in error messages.
Expected<Font> loadFontFromMemory(std::vector<uint8_t> bytes, const FontOptions& options = {},
                                  const std::string& name = "<memory>");

// The glyph id of a Unicode code point through the font's character map; 0 (.notdef) where
// the font has none.
uint32_t glyphForCodepoint(const Font& font, char32_t codepoint);

// Unhinted metrics in font units (y up): advance, bearings from the glyph origin, exact bounds
// of the outline (curve extrema, FT_Outline_Get_BBox). Empty glyphs have zero bounds.
struct GlyphMetrics {
  double advance = 0;
  double bearingX = 0, bearingY = 0;  // left side bearing, top side bearing (= yMax)
  double xMin = 0, yMin = 0, xMax = 0, yMax = 0;
};

struct GlyphOutline {
  Outline outline;  // lines, quadratics (TrueType) or cubics (CFF), font units
  GlyphMetrics metrics;
};

// Glyph `glyphId` (< font.glyphCount) unhinted, unscaled. A glyph without contours (space)
// gives an empty outline; a glyph FreeType cannot load gives an Error naming font and glyph.
Expected<GlyphOutline> loadGlyphOutline(const Font& font, uint32_t glyphId);

// ---- Cubics to quadratics (outline.cpp) ------------------------------------------------------

// The curve tolerance is tied to the largest size text is drawn at: an error of at most
// maxErrorPixels px at maxPixelsPerEm px/em (default 1/8 px at 1000 px/em = 1/8000 em).
struct CurveTolerance {
  double maxPixelsPerEm = 1000;
  double maxErrorPixels = 0.125;
};
// The tolerance in font units for a font of `unitsPerEm`.
double curveToleranceUnits(double unitsPerEm, const CurveTolerance& tolerance = {});

// Replaces every cubic by quadratics within `tolerance` font units, keeping end points and
// end tangents (cubics are first cut at their inflections; the fewest equal pieces that fit
// are used; outline.cpp says how the error is bounded). Lines and quadratics are copied.
Outline cubicsToQuadratics(const Outline& outline, double tolerance);

// ---- Glyph meshes from outlines (classify.cpp, resolve.cpp, triangulate.cpp, mesh.cpp) -----

struct MeshOptions {
  // Font units. Cubics are approximated within it; curve pieces whose triangles still overlap
  // after splitting become lines once within tolerance / 8 of their chord (classify.cpp). Set
  // it from the font: curveToleranceUnits(unitsPerEm).
  double tolerance = 0.125;
  int maxSplitRounds = 24;  // bound on the t = 1/2 splitting of overlapping curve triangles
};

// Counts of what was built, for tools and tests.
struct MeshStats {
  uint32_t resolvedPieces = 0;  // boundary pieces kept by fill-region resolution
  uint32_t intersections = 0;   // points where resolution split a segment (crossings, touches)
  uint32_t splitRounds = 0;     // rounds of t = 1/2 splitting that were needed
};

// The glyph's fill region as a partition: solid triangles of a CDT plus convex and concave
// curve triangles (DESIGN.md §1). The outline's fill rule is used; cubics are converted with
// options.tolerance. An outline that cannot be resolved gives an Error (never a wrong mesh).
Expected<GlyphMesh> buildGlyphMesh(const Outline& outline, const MeshOptions& options = {},
                                   MeshStats* stats = nullptr);

// Area a mesh covers, by the partition (font units squared): solid triangles in full, the
// kept part of convex curve triangles 2/3 of the triangle, of concave ones 1/3.
double meshArea(const GlyphMesh& mesh);
// Signed area enclosed by an outline (Green's theorem with exact quadratic/cubic terms),
// positive for counter-clockwise contours. Font units squared.
double outlineArea(const Outline& outline);

// ---- Glyphlets (glyphlets.cpp) --------------------------------------------------------------

// Splits a mesh into glyphlets of <= MT_GLYPHLET_MAX_VERTICES vertices and
// <= MT_GLYPHLET_MAX_TRIANGLES triangles, growing each over triangle adjacency (breadth first
// across shared edges) so neighbouring triangles stay together. Triangle words:
// gpu::packTriangle(local a, c, b, type), paint index 0 (bits 26-31, shaders/shared.h).
GlyphletMesh buildGlyphlets(const GlyphMesh& mesh);

// ---- One glyph of a font, all stages (mesh.cpp) ---------------------------------------------

struct Glyph {
  GlyphMetrics metrics;    // font units
  GlyphMesh mesh;          // font units
  GlyphletMesh glyphlets;  // what goes into the GPU glyph tables
};
// loadGlyphOutline, buildGlyphMesh with the font's tolerance (curveToleranceUnits), and
// buildGlyphlets. Errors name the font and the glyph.
Expected<Glyph> buildGlyph(const Font& font, uint32_t glyphId, const CurveTolerance& tolerance = {},
                           MeshStats* stats = nullptr);

// ---- GPU glyph tables (glyph_tables.cpp, DESIGN.md §2) --------------------------------------

// Byte buffers ready to upload, append-only: adding a font never changes bytes already there,
// so an upload only copies the ranges past a previous GlyphTablesSize.
struct GlyphTables {
  std::vector<uint8_t> entries;    // gpu::GpuGlyphEntry per global glyph index
  std::vector<uint8_t> glyphlets;  // gpu::GpuGlyphlet, absolute vertex / triangle bases
  std::vector<uint8_t> vertices;   // gpu::vec2, glyph-local font units
  std::vector<uint8_t> triangles;  // uint32 triangle words
  // Entries rewritten in place since the last GPU sync (glyphs built on first use), bytes
  // [dirtyBegin, dirtyEnd); the other three tables only ever grow.
  size_t dirtyBegin = SIZE_MAX, dirtyEnd = 0;
};

// Sizes in bytes of the four buffers at some moment (what the GPU already has).
struct GlyphTablesSize {
  size_t entries = 0, glyphlets = 0, vertices = 0, triangles = 0;
};
GlyphTablesSize glyphTablesSize(const GlyphTables& tables);

struct ByteRange {
  size_t offset = 0, size = 0;  // bytes
};
// What is new in each buffer since `since` (offset = since's size, size = what was added).
struct GlyphTablesUpload {
  ByteRange entries, glyphlets, vertices, triangles;
};
GlyphTablesUpload newSince(const GlyphTables& tables, const GlyphTablesSize& since);

// Appends one font: glyphs[id] is glyph id's glyphlets (missing ids past glyphs.size(), up to
// glyphCount, and glyphs without glyphlets are empty entries). Returns the font base: global
// glyph index = base + glyph id.
// Appends one glyph's glyphlets, vertices and triangles (not its entry) and returns the entry
// that points at them; setGlyphEntry writes it in place (marking it dirty for the GPU).
gpu::GpuGlyphEntry appendGlyphData(GlyphTables& tables, const GlyphletMesh& glyph, double unitsPerEm);
void setGlyphEntry(GlyphTables& tables, uint32_t globalIndex, const gpu::GpuGlyphEntry& entry);
uint32_t appendFont(GlyphTables& tables, std::span<const GlyphletMesh> glyphs, uint32_t glyphCount,
                    double unitsPerEm);

// ---- Glyphs built on first use (glyph_cache.cpp) ----------------------------------------------

// One font in the glyph tables: its entries are appended at once, empty; glyphs are built
// when first asked for and their entries rewritten then.
struct FontSlot {
  Font font;
  uint32_t base = 0;           // global glyph index of the font's glyph 0
  std::vector<uint8_t> state;  // per glyph id: 0 not built, 1 built, 2 failed (shows .notdef)
  MeshOptions options;         // tolerance from the font's units per em
};
FontSlot addFont(GlyphTables& tables, Font font);

struct GlyphBuildError {
  uint32_t glyphId;
  std::string message;  // names the font and the glyph
};
// Builds the listed glyphs not built yet. A glyph that cannot be loaded or resolved shows
// the font's .notdef (glyph 0) instead, and is reported once in `errors` (may be null).
// Returns how many glyphs were built by this call.
uint32_t buildGlyphs(GlyphTables& tables, FontSlot& slot, std::span<const uint32_t> glyphIds,
                     std::vector<GlyphBuildError>* errors);

// The font file's bytes (kept by the Font for its whole life), e.g. for HarfBuzz.
std::span<const uint8_t> fontBytes(const Font& font);

// ---- Glyph checks (glyph_check.cpp) ---------------------------------------------------------

// Checks glyphlets against the outline they came from: sample points, each classified exactly
// from the original outline (windingNumber, cubics included) and counted against the kept
// primitives of the glyphlets (solid triangles, curve triangles by f = u^2 - v). A point inside
// must be covered exactly once, a point outside never; covered twice is a mismatch even
// inside. Points closer to the outline than `ignoreDistance` are not counted.
struct GlyphCheckOptions {
  uint32_t samples = 1024;       // half uniform in the bounds, half within nearDistance
  double nearDistance = 0;       // font units (tools use 0.01 em)
  double ignoreDistance = 0;     // font units (tools use max(1e-4 em, the curve tolerance))
  uint32_t seed = 1;             // the samples are a deterministic function of the seed
};
struct GlyphCheck {
  uint32_t points = 0;      // points counted (not ignored)
  uint32_t mismatches = 0;
  Vec2 firstMismatch;       // font units
  int expected = 0, covered = 0;  // at firstMismatch: inside (0/1) and how often covered
};
GlyphCheck checkGlyph(const Outline& original, const GlyphletMesh& glyph, const GlyphCheckOptions& options);

// How often the kept primitives of `glyph` cover p (font units).
int coverage(const GlyphletMesh& glyph, Vec2 p);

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
// The extension where the device offers it (both give the same image; on NVIDIA the
// extension is the faster: docs/PERFORMANCE.md), the per-primitive matrix elsewhere.
inline BarycentricPath defaultBarycentricPath(const Context& ctx) {
  return ctx.features.barycentrics ? BarycentricPath::Extension : BarycentricPath::Emulated;
}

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

// ---- GPU glyph tables on the device (text_renderer.cpp) -------------------------------------

struct GpuGlyphTables {
  Buffer entries, glyphlets, vertices, triangles;
  GlyphTablesSize uploaded;  // bytes already on the GPU, per table
  VkDeviceSize bytes() const { return entries.size + glyphlets.size + vertices.size + triangles.size; }
};

// Uploads what `tables` gained since the last call (newSince(tables, gpu.uploaded)). A table that outgrows its buffer gets one
// twice as large, filled by a GPU copy of the old one (after waiting for the queue to idle,
// since frames in flight may still read the old buffer).
// Entries rewritten in place (tables.dirtyBegin/End) are uploaded too, and the range cleared.
// Out of memory or device loss (VulkanError): every table grows before any data moves and
// the entries go up last, so the GPU tables stay as they were or consistent with part of the
// new data; nothing uploaded before is lost, and the rest is retried by the next call.
void syncGlyphTables(const Context& ctx, GpuGlyphTables& gpu, GlyphTables& tables);
void destroyGpuGlyphTables(const Context& ctx, GpuGlyphTables& gpu);

// ---- The text pipeline: all text of a frame in one mesh-shader draw ---------------------------

// Both give the same samples (tests/test_text_quality.cpp); which is faster depends on the
// device (docs/PERFORMANCE.md): on the H100 (meshtext-bench, 1e5 characters, 4x) SampleMask
// took 10.8 ms where SampleShading took 12.4 (barycentrics; 14.1 vs 16.1 with the
// per-primitive matrix); on lavapipe SampleMask was the slower (16.4 vs 12.6 ms at 1e3).
enum class AntiAliasing : uint8_t {
  SampleShading,  // per-sample invocations, interpolated input declared `sample`
  SampleMask,     // one invocation per pixel, f at each sample from (u,v) derivatives
};
// The faster mode as measured: SampleMask on GPUs, SampleShading on CPU devices (lavapipe).
inline AntiAliasing defaultAntiAliasing(const Context& ctx) {
  return ctx.properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU ? AntiAliasing::SampleShading
                                                                   : AntiAliasing::SampleMask;
}

struct TextPipelineDesc {
  VkFormat colorFormat = VK_FORMAT_R8G8B8A8_UNORM;
  VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_4_BIT;
  BarycentricPath path = BarycentricPath::Emulated;       // defaultBarycentricPath(ctx): the faster
  AntiAliasing antiAliasing = AntiAliasing::SampleShading;  // defaultAntiAliasing(ctx): the faster
  // Several one-glyphlet characters share a mesh workgroup while their vertices and
  // triangles fit its outputs (text.task.glsl); false gives every glyphlet its own (the
  // paths draw the same triangles; meshtext-bench --pack off measures the difference).
  bool packGlyphlets = true;
};

struct TextPipeline {
  TextPipelineDesc desc;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
};

// Error when the path needs barycentrics the device lacks, or the sample count is unusable.
Expected<TextPipeline> createTextPipeline(const Context& ctx, const TextPipelineDesc& desc);
void destroyTextPipeline(const Context& ctx, TextPipeline& pipeline);

struct TextDrawInfo {
  uint32_t characters = 0;
  // The launch grid: taskGroupsX * taskGroupsY task workgroups of MT_TASK_WORKGROUP_SIZE
  // invocations; fewer than taskGroupsY of them are padding past the last character.
  uint32_t taskGroupsX = 0, taskGroupsY = 0;
};

// Copies the characters and runs into the frame's upload arena and records exactly one
// vkCmdDrawMeshTasksEXT for all of them (none when there are no characters). Inside
// rendering; viewport = the framebuffer size in pixels. Characters in one run keep their
// order (mesh output order is task, mesh workgroup, primitive order).
TextDrawInfo recordText(const Context& ctx, Frame& frame, const TextPipeline& pipeline, const GpuGlyphTables& tables,
                        std::span<const gpu::GpuCharacter> characters, std::span<const gpu::GpuRun> runs,
                        uint32_t viewportWidth, uint32_t viewportHeight);

// Glyphlets the frame launches when nothing is culled: the sum over characters of their
// glyph's glyphlet count (what pipeline statistics must find, at MT_MESH_WORKGROUP_SIZE
// invocations each).
uint64_t expectedGlyphlets(const GlyphTables& tables, std::span<const gpu::GpuCharacter> characters);
// Triangles the frame emits for the drawn characters (all when `drawn` is empty): what the
// clipping-primitives statistic must find when they lie inside the view.
uint64_t expectedTriangles(const GlyphTables& tables, std::span<const gpu::GpuCharacter> characters,
                           std::span<const uint8_t> drawn = {});
// Which characters the task shader draws (1) or skips (0: an empty glyph, or bounds wholly
// outside the view or the run's clip rectangle): its half-space tests repeated on the CPU,
// for the tests' expected counts (a glyph within rounding of a plane may come out otherwise).
std::vector<uint8_t> expectedDrawn(const GlyphTables& tables, std::span<const gpu::GpuCharacter> characters,
                                   std::span<const gpu::GpuRun> runs, uint32_t viewportWidth, uint32_t viewportHeight);
// Mesh workgroups the frame launches: text.task.glsl's segments (packs of one-glyphlet
// characters, one workgroup per glyphlet of the others), by the same greedy walk per task
// workgroup — what pipeline statistics must find, at MT_MESH_WORKGROUP_SIZE invocations
// each. `pack` as TextPipelineDesc::packGlyphlets; drawn[i] = 0 for a character the task
// shader culls (empty: all drawn).
uint64_t expectedMeshWorkgroups(const GlyphTables& tables, std::span<const gpu::GpuCharacter> characters,
                                bool pack = true, std::span<const uint8_t> drawn = {});

// A run for pixel-space text (HUD): em units at `sizePx` pixels per em, the run's origin at
// pixel (x, y) (y down on screen, y up inside the run), premultiplied linear colour.
gpu::GpuRun hudRun(float x, float y, float sizePx, uint32_t width, uint32_t height, const float color[4], float depth);

// sRGB-encoded 0..1 component to linear (IEC 61966-2-1).
float srgbToLinear(float c);

// ---- The vertex-pipeline baseline (three draws per character) --------------------------------
//
// What mesh-shader text is measured against: per glyph a vertex range with (position, u, v)
// attributes (vertices duplicated where (u,v) differ) and three index ranges (solid, convex,
// concave); per character three vkCmdDrawIndexed with push constants. Same image as the
// mesh path.
struct BaselineGlyph {
  float invUnitsPerEm = 0;
  uint32_t firstVertex = 0;
  uint32_t firstIndex[3] = {};
  uint32_t indexCount[3] = {};
};

struct BaselineVertex {
  float x, y;  // font units
  float u, v;
};

struct BaselineTables {
  std::vector<BaselineVertex> vertices;
  std::vector<uint32_t> indices;
  std::vector<BaselineGlyph> glyphs;  // by the same global glyph index as GlyphTables
};
uint32_t appendBaselineGlyph(BaselineTables& tables, const GlyphMesh& mesh, float invUnitsPerEm);
// Appends the glyph's data and makes it glyph `index` (growing `glyphs` with empty ones).
void setBaselineGlyph(BaselineTables& tables, uint32_t index, const GlyphMesh& mesh, float invUnitsPerEm);

struct VertexBaseline {
  TextPipelineDesc desc;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  Buffer vertices, indices;
  std::vector<BaselineGlyph> glyphs;
};
Expected<VertexBaseline> createVertexBaseline(const Context& ctx, const TextPipelineDesc& desc,
                                              const BaselineTables& tables);
void destroyVertexBaseline(const Context& ctx, VertexBaseline& baseline);
// Records 3 draws per character (empty index ranges are skipped). Returns the draws recorded.
uint32_t recordVertexBaseline(const Context& ctx, VkCommandBuffer cmd, const VertexBaseline& baseline,
                              std::span<const gpu::GpuCharacter> characters, std::span<const gpu::GpuRun> runs);

// ---- Path (c): the vertex pipeline in one indirect draw (indirect_baseline.cpp) ------------------
//
// The strongest vertex-pipeline version: every glyph's mesh once in shared vertex and index
// buffers (vertices duplicated where (u,v) differ, as in the baseline; the triangle type per
// vertex, so solid, convex and concave triangles share one index range; 16-bit local
// indices with a per-glyph vertexOffset), and all characters of a frame in ONE
// vkCmdDrawIndexedIndirect: one VkDrawIndexedIndirectCommand per character with
// firstInstance = the character's index, by which the vertex shader reads its pen and run.
// Same image as the mesh path (clip rectangles are not supported, as in the baseline).
struct IndirectVertex {
  float x, y;     // font units
  float u, v;     // canonical (u,v); (0,0) on solid-only vertices
  uint32_t type;  // MT_TRI_*
};
struct IndirectGlyph {
  uint32_t firstIndex = 0, indexCount = 0;  // 0: empty glyph, no command is written
  int32_t vertexOffset = 0;
  float invUnitsPerEm = 0;
};
struct IndirectTables {
  std::vector<IndirectVertex> vertices;
  std::vector<uint16_t> indices;       // local to the glyph's vertexOffset
  std::vector<IndirectGlyph> glyphs;   // by the same global glyph index as GlyphTables
};
// Appends the glyph's data and makes it glyph `index` (growing `glyphs` with empty ones).
// Error when the glyph needs more than 65,536 vertices (16-bit local indices).
Status setIndirectGlyph(IndirectTables& tables, uint32_t index, const GlyphMesh& mesh, float invUnitsPerEm);

struct IndirectBaseline {
  TextPipelineDesc desc;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  Buffer vertices, indices;
  std::vector<IndirectGlyph> glyphs;
  uint32_t maxDrawCount = 1;  // the device's maxDrawIndirectCount
  VkDeviceSize bytes() const { return vertices.size + indices.size; }  // GPU glyph data
};
// Error when the device lacks multiDrawIndirect / drawIndirectFirstInstance or the sample count.
Expected<IndirectBaseline> createIndirectBaseline(const Context& ctx, const TextPipelineDesc& desc,
                                                  const IndirectTables& tables);
void destroyIndirectBaseline(const Context& ctx, IndirectBaseline& baseline);

// One frame's indirect commands and character data, in the frame's upload arena.
struct IndirectFrame {
  VkBuffer commands = VK_NULL_HANDLE;
  VkDeviceSize commandsOffset = 0;  // bytes
  uint32_t drawCount = 0;           // characters with a non-empty glyph
  VkDeviceAddress characters = 0, runs = 0;
};
// Writes one VkDrawIndexedIndirectCommand per non-empty character and a GpuIndirectCharacter
// per character (CPU work: a few ns per character, measured by meshtext-bench).
IndirectFrame buildIndirectFrame(const Context& ctx, Frame& frame, const IndirectBaseline& baseline,
                                 std::span<const gpu::GpuCharacter> characters, std::span<const gpu::GpuRun> runs);
// Inside rendering. Records one vkCmdDrawIndexedIndirect (more only past maxDrawIndirectCount
// commands); returns the number of draw calls recorded.
uint32_t recordIndirect(const Context& ctx, VkCommandBuffer cmd, const IndirectBaseline& baseline,
                        const IndirectFrame& frame);

// ---- Path (d): textured quads from a FreeType coverage atlas (atlas_text.cpp) ------------------
//
// What most engines ship, and the lower bound of the comparison (not resolution independent:
// each glyph is rasterized once per size it is drawn at). FreeType FT_Render_Glyph
// (FT_RENDER_MODE_NORMAL, 8-bit exact-area coverage) of every (glyph, size) into one R8
// atlas (shelf packing, glyphs sorted by height, a blank border of `padding` texels), one
// indexed draw of quads for all characters, bilinear sampling, premultiplied "over".
struct AtlasOptions {
  bool hinting = false;    // false: FT_LOAD_NO_HINTING (the same outlines as the mesh path)
  uint32_t width = 2048;   // atlas width in texels; the height grows to fit
  uint32_t padding = 1;    // blank texels around each bitmap (bilinear footprint)
};

struct GlyphAtlas {
  TextPipelineDesc desc;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  Texture texture;                   // R8 coverage
  Buffer entries;                    // GpuAtlasEntry[], device local
  Buffer quadIndices;                // 6 per quad, grown on demand
  uint32_t quadCapacity = 0;
  uint32_t fontBase = 0, glyphCount = 0;
  std::vector<float> sizesPx;        // pixels per em, one atlas "size slot" each
  std::vector<uint32_t> entryIndex;  // [slot * glyphCount + glyph id] -> entry, UINT32_MAX: none
  uint32_t width = 0, height = 0;    // atlas texels
  uint32_t bitmaps = 0;              // non-empty glyph bitmaps in the atlas
  VkDeviceSize bytes() const { return texture.image.bytes + entries.size; }  // GPU glyph data
};
// Rasterizes every glyph of `glyphIds` (ids of `font`, whose global index base is fontBase)
// at every size of `sizesPx`. Errors: FreeType cannot open the font, a glyph cannot be
// rendered, or the atlas would exceed the device's largest image.
Expected<GlyphAtlas> createGlyphAtlas(const Context& ctx, const TextPipelineDesc& desc, const Font& font,
                                      uint32_t fontBase, std::span<const uint32_t> glyphIds,
                                      std::span<const float> sizesPx, const AtlasOptions& options = {});
void destroyGlyphAtlas(const Context& ctx, GlyphAtlas& atlas);

struct AtlasFrame {
  VkDeviceAddress quads = 0, runs = 0;
  uint32_t quadCount = 0;  // characters with a non-empty bitmap
};
// runSlots[run] is the size slot (index into atlas.sizesPx) the run is drawn at; a
// character whose (glyph, size) is not in the atlas is skipped. Grows the quad index buffer
// when needed (waiting for the queue to idle, as the glyph tables do).
AtlasFrame buildAtlasFrame(const Context& ctx, Frame& frame, GlyphAtlas& atlas,
                           std::span<const gpu::GpuCharacter> characters, std::span<const gpu::GpuRun> runs,
                           std::span<const uint32_t> runSlots);
// Inside rendering. One vkCmdDrawIndexed for all quads; returns the draws recorded (0 or 1).
uint32_t recordAtlas(const Context& ctx, VkCommandBuffer cmd, const GlyphAtlas& atlas, const AtlasFrame& frame);

// ---- Shaping (HarfBuzz) ----------------------------------------------------------------------

// A HarfBuzz face and font over font bytes the caller keeps alive, positions in font units.
struct ShapingFont {
  hb_blob_t* blob = nullptr;
  hb_face_t* face = nullptr;
  hb_font_t* font = nullptr;
  uint32_t unitsPerEm = 0;
  int32_t ascender = 0, descender = 0, lineGap = 0;  // font units (hhea / OS/2 via HarfBuzz)
};
// Error when HarfBuzz finds no face at `faceIndex` in the bytes.
Expected<ShapingFont> createShapingFont(std::span<const uint8_t> bytes, uint32_t faceIndex,
                                        const std::string& name);
void destroyShapingFont(ShapingFont& font);

struct ShapedGlyph {
  uint32_t glyphId;   // the font's glyph index
  uint32_t cluster;   // byte offset in the UTF-8 input of the cluster it belongs to
  int32_t xAdvance, yAdvance, xOffset, yOffset;  // font units
};

// `glyphId` when the face has it, else 0 (.notdef): a broken cmap or GSUB can name glyphs past
// maxp.numGlyphs, and HarfBuzz passes them on. Shaping and layout give only such ids.
uint32_t faceGlyph(const ShapingFont& font, uint32_t glyphId);

// Shapes one line (no '\n' handling) with script, direction and language guessed from the
// text, default features (kerning, ligatures, marks). Invalid UTF-8 becomes U+FFFD.
// `out` is the caller's, reused (STYLE.md §7).
void shapeLine(const ShapingFont& font, std::string_view utf8, std::vector<ShapedGlyph>& out);

// Simple layout: lines broken at '\n', each shaped with shapeLine, pen positions in em with
// the first baseline's origin at (0,0), y up, line l at y = -l * lineAdvance (ascender -
// descender + line gap). Appends to `out` (the caller's, reused).
struct LaidOutText {
  std::vector<gpu::GpuCharacter> characters;
  std::vector<uint32_t> glyphIds;  // the font's glyph id of each character (to build them)
  double width = 0;                // em, the widest line's advance
  uint32_t lines = 0;
  double ascender = 0, descender = 0, lineAdvance = 0;  // em
};
void layoutText(const ShapingFont& font, uint32_t fontBase, std::string_view utf8, uint32_t run, LaidOutText& out);

// ---- Paragraph layout (layout.cpp) ---------------------------------------------------------
//
// Script itemization, bidirectional text (UAX #9, FriBidi), font fallback per character
// (the first font of the chain that has it; the first font's .notdef when none has),
// shaping per run, line breaking (UAX #14, libunibreak) with wrapping, alignment. Units: em
// of the chain's first font, first baseline at y = 0, y up, line l at -l * lineAdvance.

struct LayoutFont {
  const ShapingFont* shaping = nullptr;
};

enum class TextAlign : uint8_t { Left, Center, Right };

struct LayoutOptions {
  double wrapWidthEm = 0;  // 0: lines break only at '\n'
  TextAlign align = TextAlign::Left;
};

struct GlyphPlacement {
  uint32_t font = 0;     // index in the chain
  uint32_t glyphId = 0;  // that font's glyph index
  double x = 0, y = 0;   // pen position, em
  double advance = 0;    // em
  uint32_t byte = 0;     // byte offset of its cluster in the UTF-8 input
  bool rtl = false;
};

struct LayoutLine {
  uint32_t firstGlyph = 0, glyphCount = 0;  // visual order
  double x = 0;          // alignment offset, em
  double width = 0;      // em, trailing spaces excluded
  double baselineY = 0;  // em
  uint32_t byteBegin = 0, byteEnd = 0;
};

struct TextLayout {
  std::vector<GlyphPlacement> glyphs;
  std::vector<LayoutLine> lines;
  double width = 0, height = 0;  // em: widest line; ascender - descender + (lines - 1) advances
  double ascender = 0, descender = 0, lineAdvance = 0;  // em, of the chain's first font
};

void layoutParagraphs(std::span<const LayoutFont> chain, std::string_view utf8, const LayoutOptions& options,
                      TextLayout& out);

// Measuring API for UI code (em, layout space).
struct CaretPosition {
  uint32_t line = 0;
  double x = 0, baselineY = 0;
};
CaretPosition caretAt(const TextLayout& layout, uint32_t byteOffset);
// The byte offset of the cluster under (x, y), or the line's start / end beside it.
uint32_t hitTest(const TextLayout& layout, double x, double y);

// Byte offset of the first invalid UTF-8 sequence, or npos when the string is valid.
size_t firstInvalidUtf8(std::string_view s);

// ---- Text components and the text system (text_system.cpp) -----------------------------------
//
// Every frame the text system gathers every Text (HUD) and Label3D (world) component into
// the per-frame character and run buffers and records the single text draw: world labels
// reach the GPU through the run transform (view-projection x label placement), the same path
// as HUD text. Shaping and layout are cached per (string, font, wrap width, alignment): an
// unchanged component costs no shaping.

struct FontId {
  uint32_t index = UINT32_MAX;  // into TextSystem::fonts
  bool valid() const { return index != UINT32_MAX; }
};

enum class TextAnchor : uint8_t { TopLeft, Top, TopRight, Left, Center, Right, BottomLeft, Bottom, BottomRight };

// HUD text, framebuffer pixels (y down).
struct Text {
  std::string utf8;
  FontId font;
  float sizePx = 16;               // pixels per em
  float positionPx[2] = {0, 0};    // where the anchor point of the text block goes
  TextAnchor anchor = TextAnchor::TopLeft;
  TextAlign align = TextAlign::Left;
  float color[4] = {1, 1, 1, 1};   // sRGB, straight alpha
  float wrapWidthPx = 0;           // 0: no wrapping
  bool visible = true;
  // The text system's memo of this component's layout (checked against the string, font,
  // wrap and alignment before use; never dereferenced by user code).
  const struct CachedLayout* cachedLayout = nullptr;
  uint64_t cachedGeneration = 0;
};

// A label in the world, at its entity's world position (Transform::world) plus an offset.
struct Label3D {
  std::string utf8;
  FontId font;
  glm::vec3 offsetWorld{0.0f};     // metres, added to the entity's world position
  bool billboard = true;           // faces the camera; else lies in the entity's XY plane
  bool constantScreenSize = true;  // size in pixels per em; else metres per em
  float size = 20;
  TextAnchor anchor = TextAnchor::Bottom;  // the point of the text block at the position
  float color[4] = {1, 1, 1, 1};   // sRGB, straight alpha
  bool depthTested = true;         // hidden behind scene geometry; else always visible
  bool hideFromBehind = false;     // world-oriented labels seen from behind: hide, else turn
  float fadeStartMeters = 1e30f;   // fades out between these camera distances
  float fadeEndMeters = 1e30f;
  const struct CachedLayout* cachedLayout = nullptr;  // the text system's memo, as in Text
  uint64_t cachedGeneration = 0;
};

struct TextStats {
  uint32_t components = 0, runs = 0, characters = 0;
  uint64_t glyphlets = 0;          // launched if nothing is culled
  uint32_t draws = 0;              // text draws recorded this frame (1, or 0 without text)
  uint32_t shapedThisFrame = 0;    // layouts computed (cache misses)
  uint32_t glyphsBuiltThisFrame = 0;
  uint32_t shapes = 0;             // vector-art shapes drawn (one run each)
};

struct SystemFont {
  FontSlot slot;
  ShapingFont shaping;
  std::vector<FontId> fallbacks;  // tried in order for characters this font lacks
};

struct CachedLayout {
  TextLayout layout;
  std::vector<uint32_t> globalGlyphs;  // per layout glyph: the global glyph index
  uint64_t glyphlets = 0;              // launched by the whole layout (statistics)
  uint64_t lastUsedFrame = 0;
  // What it was laid out for (components' memos compare against these).
  std::string utf8;
  FontId font;
  double wrapEm = 0;
  TextAlign align = TextAlign::Left;
};

// A drawing in the glyph tables (meshtext/vector.h): shape k is global glyph base + k.
struct ArtSlot {
  uint32_t base = 0;
  std::vector<std::array<float, 4>> colors;  // per shape: sRGB, straight alpha
  std::vector<uint32_t> glyphlets;           // per shape (0: empty, nothing drawn)
  std::array<double, 4> viewBox{0, 0, 0, 0}; // x, y, width, height, user units (y down)
};

struct TextSystem {
  std::vector<std::unique_ptr<SystemFont>> fonts;
  std::vector<ArtSlot> arts;  // vector art (meshtext/vector.h)
  GlyphTables tables;
  GpuGlyphTables gpu;
  TextPipeline pipeline;
  bool linearColor = false;  // the target is sRGB: colours are converted to linear
  std::unordered_map<std::string, CachedLayout> cache;
  uint64_t cacheGeneration = 1;  // bumped when entries are evicted (memos go stale)
  uint64_t frame = 0;
  // Per frame, reused (no allocation once warmed up).
  std::vector<gpu::GpuCharacter> characters;
  std::vector<gpu::GpuRun> runs;
  std::vector<std::pair<uint32_t, Entity>> worldOrder, worldScratch;  // (distance key, label): radix sort
  std::vector<std::pair<uint32_t, Entity>> artOrder;  // (distance key, world vector art), likewise
  std::vector<uint32_t> pendingGlyphs;
  std::string key;
  TextStats stats;
};

Expected<std::unique_ptr<TextSystem>> createTextSystem(const Context& ctx, const TextPipelineDesc& pipeline);
// Waits for the device first (waitIdleForTeardown: never throws, also after a device loss).
void destroyTextSystem(const Context& ctx, TextSystem& system);
// Loads a font; `fallbacks` are tried for characters it lacks. Errors name the file.
Expected<FontId> addSystemFont(TextSystem& system, const std::string& path, const FontOptions& options = {},
                               std::vector<FontId> fallbacks = {});

struct TextView {
  glm::mat4 view{1.0f}, projection{1.0f};  // world -> camera, camera -> clip (Vulkan)
  glm::vec3 cameraPosition{0.0f};          // world
  uint32_t width = 0, height = 0;          // framebuffer pixels
};

// Gathers the components of `registry` (Transform::world must be up to date), lays out what
// changed, builds glyphs not built yet (all of a frame's new glyphs in one batch, uploaded
// before the draw: a new glyph never shows late, and one frame stalls for that one batch),
// and fills the per-frame buffers. Then recordTextSystem records the one draw.
// When the glyph tables cannot reach the GPU (VulkanError: out of memory, device lost) the
// frame's characters are dropped (recordTextSystem then records nothing) and the error is
// rethrown; the new glyphs stay pending and the next prepareText uploads them again.
void prepareText(const Context& ctx, TextSystem& system, Registry& registry, const TextView& view);
void recordTextSystem(const Context& ctx, Frame& frame, TextSystem& system, const TextView& view);

// Lays out with the system's cache (as prepareText does): for UI code measuring strings.
const TextLayout& measureText(TextSystem& system, FontId font, std::string_view utf8, float sizePx,
                              float wrapWidthPx = 0, TextAlign align = TextAlign::Left);

}  // namespace meshtext
