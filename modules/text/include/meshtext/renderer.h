// meshtext renderer — the GPU side of the text module: glyph tables on the device, the
// one-draw text pipeline in its two renderers (Renderer: task + mesh + fragment shaders, or a
// culling compute pass and one indirect vertex draw, docs/DESIGN.md §2), and the benchmark's
// older indirect path. All record every character of a frame with one draw; colours are
// premultiplied, positions in em per run.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "meshtext/engine.h"
#include "meshtext/glyph_tables.h"
#include "meshtext/gpu_types.h"
#include "meshtext/layout.h"

namespace meshtext {

// ---- Barycentric paths (docs/DESIGN.md §1) --------------------------------------------------

// (u,v) from VK_KHR_fragment_shader_barycentric, or from a per-primitive 2x3 matrix applied to
// the glyph-local position (devices without the extension, such as lavapipe).
enum class BarycentricPath : uint8_t { Emulated, Extension };
// The extension where the device offers it (both give the same image; on NVIDIA the
// extension is the faster: docs/PERFORMANCE.md), the per-primitive matrix elsewhere.
inline BarycentricPath defaultBarycentricPath(const Context& ctx) {
  return ctx.features.barycentrics ? BarycentricPath::Extension : BarycentricPath::Emulated;
}

// ---- GPU glyph tables on the device (gpu/gpu_tables.cpp) ------------------------------------

struct GpuGlyphTables {
  Buffer entries, glyphlets, vertices, triangles, bands, curves, paints, paintStops;
  GlyphTablesSize uploaded;  // bytes already on the GPU, per table
  uint64_t generation = 0;   // GlyphTables::generation of what the GPU holds
  // Whether the band and curve tables go up. Only analytic coverage reads them (analytic
  // pipelines; blurred runs in every mode), and they are most of the tables' bytes. Off, they
  // stay on the CPU (join variants and effects are made from them there) and their GPU buffers
  // stay empty; turned on, the next upload sends them whole. The text system starts it on
  // for an analytic pipeline and turns it on at its first item drawn with a soft shadow.
  bool analytic = true;
  VkDeviceSize bytes() const {
    return entries.size + glyphlets.size + vertices.size + triangles.size + bands.size + curves.size + paints.size +
           paintStops.size;
  }
  // What the buffers hold (bytes() less the room that growth by doubling left unused).
  size_t usedBytes() const {
    return uploaded.entries + uploaded.glyphlets + uploaded.vertices + uploaded.triangles + uploaded.bands +
           uploaded.curves + uploaded.paints + uploaded.paintStops;
  }
};

// Uploads what `tables` gained since the last call (newSince(tables, gpu.uploaded)). A table that outgrows its buffer gets one
// twice as large, filled by a GPU copy of the old one (after waiting for the queue to idle,
// since frames in flight may still read the old buffer).
// Entries rewritten in place (tables.dirtyBegin/End) are uploaded too, and the range cleared.
// Tables compacted since (compactGlyphTables: another generation) go up whole into new buffers
// of their size; the old ones are destroyed once the queue is idle (here) or retired to the
// frame (recordGlyphTableUploads), so a frame in flight keeps reading what it was recorded with.
// Out of memory or device loss (VulkanError): every table grows before any data moves and
// the entries go up last, so the GPU tables stay as they were or consistent with part of the
// new data; nothing uploaded before is lost, and the rest is retried by the next call.
void syncGlyphTables(const Context& ctx, GpuGlyphTables& gpu, GlyphTables& tables);
// The same uploads recorded into `cmd` (outside a rendering pass) instead of submitted and
// waited for: staging bytes from `upload`, a table that grows copied into its new buffer on the
// GPU (the old one retired to `upload`), entries rewritten in place; a barrier before (earlier
// commands' reads and copies on the queue, in submission order) and one after (the copies, for
// the task, mesh and fragment stages). No commands when nothing is new. Out of memory
// (VulkanError) is met before anything is recorded or changed: the tables stay as they were.
// The uploaded counts advance when recording: `cmd` must then be submitted.
void recordGlyphTableUploads(const Context& ctx, VkCommandBuffer cmd, const FrameUpload& upload, GpuGlyphTables& gpu,
                             GlyphTables& tables);
void destroyGpuGlyphTables(const Context& ctx, GpuGlyphTables& gpu);

// ---- The text pipeline: all text of a frame in one mesh-shader draw (gpu/mesh_renderer.cpp) -

// Both give the same samples (tests/gpu/test_text_quality.cpp); which is faster depends on the
// device: on the H100 SampleMask is the faster in both barycentric paths; on lavapipe it is
// faster at 10^3 characters and within noise from 10^4 (docs/PERFORMANCE.md has the figures).
enum class AntiAliasing : uint8_t {
  SampleShading,  // per-sample invocations, interpolated input declared `sample`
  SampleMask,     // one invocation per pixel, f at each sample from (u,v) derivatives
  // One quad per glyph and one invocation per pixel integrating the exact box-filter area of
  // the pixel from the glyph's resolved boundary (docs/DESIGN.md §1): FreeType's coverage at
  // one sample, at any sample count (every sample gets the pixel's coverage).
  Analytic,
  // Chosen by createTextPipeline for the device and the target (defaultAntiAliasing below).
  Auto,
};
// The per-sample mode of MSAA targets: SampleMask on GPUs (the faster on the NVIDIA GPU),
// SampleShading on CPU devices (on lavapipe neither wins clearly from 10^4 characters; the
// earlier default is kept, docs/DESIGN.md §1), SampleMask where sampleRateShading is not on.
inline AntiAliasing defaultMsaaAntiAliasing(const Context& ctx) {
  return ctx.properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU && ctx.features.sampleRateShading
             ? AntiAliasing::SampleShading
             : AntiAliasing::SampleMask;
}

// How text and vector art combine with what lies under them (docs/DESIGN.md §1 "Compositing").
enum class Compositing : uint8_t {
  // In sRGB-encoded values, as FreeType-based toolkits, browsers and librsvg do (SVG's
  // color-interpolation defaults to sRGB): what users compare small text with. On a UNORM
  // target the colours are sRGB-encoded and blending does the rest; on an sRGB or float
  // target (blending in linear light) the analytic path corrects the coverage by the text
  // colour's luminance to match it; the MSAA paths cannot (their coverage is the resolve's).
  Srgb,
  // In linear light: for engines that light world labels in linear HDR. Colours are linear.
  Linear,
};
// True for formats whose blending happens in linear light (sRGB-encoded and float formats).
bool blendsInLinearLight(VkFormat format);
// Whether run colours for this pipeline are linear (else sRGB-encoded): linear compositing,
// or a target that blends in linear light.
inline bool linearRunColors(Compositing compositing, VkFormat colorFormat) {
  return compositing == Compositing::Linear || blendsInLinearLight(colorFormat);
}

// Which pipeline draws the text (docs/DESIGN.md §2 "Indirect renderer"). Both read the same
// glyph tables and per-frame characters and runs, and give the same image (tests compare them
// on lavapipe: tests/system/test_renderers.cpp).
enum class Renderer : uint8_t {
  // Mesh on GPUs with VK_EXT_mesh_shader, Indirect on the others and on CPU devices
  // (defaultRenderer below).
  Auto,
  // One vkCmdDrawMeshTasksEXT: the task shader culls and packs, the mesh shader emits triangles.
  Mesh,
  // A compute pass before the rendering pass culls the characters and writes one draw command
  // each, compacted in character order; then one vkCmdDrawIndirectCount (vkCmdDrawIndirect of
  // the uncompacted list, culled commands empty, on devices without drawIndirectCount) whose
  // vertex shader pulls the glyph tables' triangles. Needs multiDrawIndirect and
  // drawIndirectFirstInstance.
  Indirect,
};
// Renderer::Auto on this device: Indirect when the context has no mesh shaders
// (DeviceFeatures::meshShader) or is a CPU device (VK_PHYSICAL_DEVICE_TYPE_CPU: on lavapipe
// the indirect renderer measured 0.64-0.94x the mesh path's GPU time, docs/PERFORMANCE.md
// "Renderers"), else Mesh; Mesh on a context without multiDrawIndirect (the indirect renderer
// needs it). A renderer other than Auto is returned as it is.
Renderer defaultRenderer(const Context& ctx, Renderer requested = Renderer::Auto);
const char* rendererName(Renderer renderer);  // "auto", "mesh", "indirect"
// "auto", "mesh" or "indirect" (the tools' --renderer); false for anything else.
bool parseRenderer(std::string_view name, Renderer& out);

struct TextPipelineDesc;
// What AntiAliasing::Auto becomes for `desc` on this device (docs/DESIGN.md §1, "Defaults"):
//   1 sample: Analytic (the per-sample modes have one coverage level there: aliased text);
//   Compositing::Srgb on a target that blends in linear light: Analytic (the only mode that can
//     correct the coverage; the others are refused there);
//   else (MSAA): defaultMsaaAntiAliasing, Loop-Blinn triangles tested per sample (on the
//     NVIDIA GPU the faster for every scene of meshtext-bench, docs/PERFORMANCE.md).
// A mode other than Auto is returned as it is.
AntiAliasing defaultAntiAliasing(const Context& ctx, const TextPipelineDesc& desc);

// Depth conventions (docs/DESIGN.md §2 "Depth slices"). The text pipeline tests and writes
// depth with a strict compare, so that within a run (one depth slice) the first write wins:
//   depthCompare  VK_COMPARE_OP_LESS (standard Z: near 0, far 1, clear to 1) or
//                 VK_COMPARE_OP_GREATER (reversed Z: near 1, far 0, clear to 0); the text
//                 system puts its slices at the near end of whichever it is. Others: an Error.
//   depthFormat   any depth format the device offers as an attachment (D32_SFLOAT,
//                 D32_SFLOAT_S8_UINT, D24_UNORM_S8_UINT, X8_D24_UNORM_PACK32, D16_UNORM,
//                 D16_UNORM_S8_UINT), or VK_FORMAT_UNDEFINED for a pass without depth (HUD
//                 text: draw order alone decides; overlapping glyphs of one translucent run
//                 blend twice, and analytic anti-aliasing does not sum touching glyphs).
struct TextPipelineDesc {
  VkFormat colorFormat = VK_FORMAT_R8G8B8A8_UNORM;
  VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
  VkCompareOp depthCompare = VK_COMPARE_OP_LESS;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_4_BIT;
  BarycentricPath path = BarycentricPath::Emulated;  // defaultBarycentricPath(ctx): the faster
  AntiAliasing antiAliasing = AntiAliasing::Auto;    // resolved by createTextPipeline (defaultAntiAliasing)
  // Several one-glyphlet characters share a mesh workgroup while their vertices and
  // triangles fit its outputs (text.task.glsl); false gives every glyphlet its own (the
  // paths draw the same triangles; meshtext-bench --pack off measures the difference).
  bool packGlyphlets = true;
  // Analytic: a pixel whose footprint lies in cells of its glyph wholly inside or outside it
  // (MT_CELL_GRID) takes 1 or 0 without walking curves; false walks every pixel's curves. The
  // same image either way. Off by default: on lavapipe the test costs more than it saves (4-6%,
  // docs/PERFORMANCE.md "Anti-aliasing modes"); meshtext-bench --cells on|off measures it.
  bool analyticCellGrid = false;
  // Soft shadows: a blurred pixel whose Gaussian is separable along its glyph's axes and at
  // least an eighth of the glyph wide takes the blur from the glyph's area grid (each of 16 x 16
  // cells' fill share: 33 normal CDFs and 256 products a glyph) instead of walking its curves
  // (a root and a CDF per curve and row crossed): faster, and nearer the exact Gaussian
  // (docs/DESIGN.md §2 "Soft shadow"); meshtext-bench --blur-grid on|off|both measures it.
  bool blurAreaGrid = true;
  Compositing compositing = Compositing::Srgb;
  // Resolved by createTextPipeline (defaultRenderer); TextPipeline::desc holds the choice.
  Renderer renderer = Renderer::Auto;
  // Drawn inside dynamic rendering (null, the default) or inside this subpass of the engine's
  // VkRenderPass, whose colour and depth attachments have the formats and sample count above.
  VkRenderPass renderPass = VK_NULL_HANDLE;
  uint32_t subpass = 0;
  // The engine's pipeline cache (createPipelineCache in meshtext/engine.h, or its own); every
  // pipeline of the text pipeline (draw and culling passes) is created through it. Null: none.
  VkPipelineCache pipelineCache = VK_NULL_HANDLE;
};

// Reversed Z: a depth attachment compared with GREATER (near 1).
bool reversedDepth(const TextPipelineDesc& desc);

struct TextPipeline {
  TextPipelineDesc desc;  // renderer and antiAliasing resolved
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  // Renderer::Indirect: the culling pass's three steps (text_cull.comp.glsl) and whether the
  // draw is vkCmdDrawIndirectCount of the compacted list (the device has drawIndirectCount).
  VkPipelineLayout cullLayout = VK_NULL_HANDLE;
  VkPipeline cull[3] = {};
  bool drawIndirectCount = false;
};

// Error when the renderer is Mesh on a context without mesh shaders or Indirect on one without
// multiDrawIndirect, the path needs barycentrics the device lacks (the indirect renderer
// interpolates (u,v) and ignores the path), the sample count is unusable,
// SampleShading is asked of a device without sampleRateShading, no render pass is given on a
// device without dynamicRendering, the depth format is not a
// depth attachment format of the device or the compare is neither LESS nor GREATER, or sRGB
// compositing is asked of a target that blends in linear light with an MSAA mode.
Expected<TextPipeline> createTextPipeline(const Context& ctx, const TextPipelineDesc& desc);
void destroyTextPipeline(const Context& ctx, TextPipeline& pipeline);

struct TextDrawInfo {
  uint32_t characters = 0;
  // The launch grid: taskGroupsX * taskGroupsY task workgroups of MT_TASK_WORKGROUP_SIZE
  // invocations; fewer than taskGroupsY of them are padding past the last character.
  uint32_t taskGroupsX = 0, taskGroupsY = 0;
};

// Renderer::Mesh only (an Indirect pipeline aborts: its culling pass cannot be recorded inside
// rendering). Copies the characters and runs into the frame's upload arena and records exactly one
// vkCmdDrawMeshTasksEXT for all of them (none when there are no characters). Inside
// rendering; viewport = the framebuffer size in pixels. Characters in one run keep their
// order (mesh output order is task, mesh workgroup, primitive order).
TextDrawInfo recordText(const Context& ctx, Frame& frame, const TextPipeline& pipeline, const GpuGlyphTables& tables,
                        std::span<const gpu::GpuCharacter> characters, std::span<const gpu::GpuRun> runs,
                        uint32_t viewportWidth, uint32_t viewportHeight);

// recordText's draw alone, for characters and runs already in the frame's memory (device
// addresses): binds the pipeline, pushes the constants and records the one draw (none for no
// characters). Inside rendering. The limits are recordText's.
TextDrawInfo recordTextMeshDraw(const Context& ctx, VkCommandBuffer cmd, const TextPipeline& pipeline,
                                const GpuGlyphTables& tables, VkDeviceAddress characters, uint32_t characterCount,
                                VkDeviceAddress runs, size_t runCount, uint32_t viewportWidth, uint32_t viewportHeight);

// ---- The indirect renderer's frame (gpu/indirect_text.cpp, Renderer::Indirect) -------------

// One view's draw commands in the frame's memory (GpuDrawCommand, gpu_types.h).
struct TextDrawCommands {
  VkBuffer commands = VK_NULL_HANDLE;  // what the draw reads: the compacted list, or the full one
  VkDeviceSize commandsOffset = 0;
  VkBuffer count = VK_NULL_HANDLE;  // the compacted list's length; null: the full list is drawn
  VkDeviceSize countOffset = 0;
  uint32_t maxDraws = 0;  // characters: the full list's length, the compacted one's bound
  // Host pointers of the same memory (mapped upload slices), for inspection after the fence.
  const gpu::GpuDrawCommand* commandsData = nullptr;
  const uint32_t* countData = nullptr;
};
// Commands that will draw after the GPU has run the culling pass (or at once, for
// writeTextDrawCommands): the count buffer's value, else the full list's non-empty commands.
// Read after the frame's fence.
uint32_t drawnCommands(const TextDrawCommands& commands);

// Outside rendering: records the culling pass of `pipeline` (Renderer::Indirect) over the
// characters and one view's runs, already in the frame's memory, into `cmd`: the commands in
// `upload`, then a barrier making them visible to the indirect draw. Nothing for no characters.
TextDrawCommands recordTextCulling(const Context& ctx, VkCommandBuffer cmd, const FrameUpload& upload,
                                   const TextPipeline& pipeline, const GpuGlyphTables& tables,
                                   VkDeviceAddress characters, uint32_t characterCount, VkDeviceAddress runs,
                                   uint32_t viewportWidth, uint32_t viewportHeight);
// The same commands written on the CPU, for recording that is already inside the rendering
// pass (recordTextSystem): every character with a glyph drawn (the rasterizer and the fragment
// shader's clip test leave out what the culling pass would have), the full list, no count.
// Analytic: every later character of the run among the next MT_ANALYTIC_NEIGHBOURS is named a
// neighbour (the fragment shader tests each against the pixel, so the image is the same). A
// character of a blurred run of `runs` (GpuRun::blurSigma > 0) is its quad in every mode.
TextDrawCommands writeTextDrawCommands(const Context& ctx, const FrameUpload& upload, const TextPipeline& pipeline,
                                       const GlyphTables& tables, std::span<const gpu::GpuCharacter> characters,
                                       std::span<const gpu::GpuRun> runs);
// Inside rendering: binds the pipeline, pushes TextPush and records exactly one draw,
// vkCmdDrawIndirectCount or vkCmdDrawIndirect (none for no characters). At most
// maxDrawIndirectCount characters (else a programming error, as recordText's limits).
TextDrawInfo recordTextIndirectDraw(const Context& ctx, VkCommandBuffer cmd, const TextPipeline& pipeline,
                                    const GpuGlyphTables& tables, VkDeviceAddress characters, uint32_t characterCount,
                                    VkDeviceAddress runs, size_t runCount, uint32_t viewportWidth,
                                    uint32_t viewportHeight, const TextDrawCommands& commands);

// recordText for either renderer, in two halves. Before the rendering pass: copies the
// characters and runs into `upload` and, for Renderer::Indirect, records the culling pass.
struct TextFrameData {
  VkDeviceAddress characters = 0, runs = 0;
  uint32_t characterCount = 0;
  size_t runCount = 0;
  TextDrawCommands commands;  // Renderer::Indirect
};
TextFrameData prepareTextFrame(const Context& ctx, VkCommandBuffer cmd, const FrameUpload& upload,
                               const TextPipeline& pipeline, const GpuGlyphTables& tables,
                               std::span<const gpu::GpuCharacter> characters, std::span<const gpu::GpuRun> runs,
                               uint32_t viewportWidth, uint32_t viewportHeight);
// Inside rendering: the one draw of that frame by the pipeline's renderer.
TextDrawInfo recordTextFrame(const Context& ctx, VkCommandBuffer cmd, const TextPipeline& pipeline,
                             const GpuGlyphTables& tables, const TextFrameData& frame, uint32_t viewportWidth,
                             uint32_t viewportHeight);

// A run for pixel-space text (HUD): em units at `sizePx` pixels per em, the run's origin at
// pixel (x, y) (y down on screen, y up inside the run), premultiplied linear colour.
gpu::GpuRun hudRun(float x, float y, float sizePx, uint32_t width, uint32_t height, const float color[4], float depth);

// sRGB-encoded 0..1 component to linear (IEC 61966-2-1).
float srgbToLinear(float c);
// A run colour from a straight-alpha sRGB colour: alpha = srgb[3] * alphaScale, the colour
// channels times alpha (premultiplied), converted to linear first when `linear` (sRGB targets,
// whose hardware encodes the blended result).
gpu::vec4 premultipliedColor(const float srgb[4], float alphaScale, bool linear);

// The characters of a laid-out paragraph as one run: each glyph at its pen position (em, the
// layout's space), its global glyph index fontBases[glyph.font] + glyph id. Appends to `out`.
void appendLayoutCharacters(const TextLayout& layout, std::span<const uint32_t> fontBases, uint32_t run,
                            std::vector<gpu::GpuCharacter>& out);

// ---- The vertex pipeline in one indirect draw (gpu/indirect_renderer.cpp) -------------------
//
// The vertex pipeline at its strongest: every glyph's mesh once in shared vertex and index
// buffers (vertices duplicated where (u,v) differ; the triangle type per vertex, so solid,
// convex and concave triangles share one index range; 16-bit local indices with a per-glyph
// vertexOffset), and all characters of a frame in ONE vkCmdDrawIndexedIndirect: one
// VkDrawIndexedIndirectCommand per character with firstInstance = the character's index, by
// which the vertex shader reads its pen and run. Same image as the mesh path (clip rectangles
// are not supported yet). meshtext-bench measures it as path (c).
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
  std::vector<uint16_t> indices;      // local to the glyph's vertexOffset
  std::vector<IndirectGlyph> glyphs;  // by the same global glyph index as GlyphTables
};
// Appends the glyph's data and makes it glyph `index` (growing `glyphs` with empty ones).
// Error when the glyph needs more than 65,536 vertices (16-bit local indices).
Status setIndirectGlyph(IndirectTables& tables, uint32_t index, const GlyphMesh& mesh, float invUnitsPerEm);

struct IndirectRenderer {
  TextPipelineDesc desc;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  Buffer vertices, indices;
  std::vector<IndirectGlyph> glyphs;
  uint32_t maxDrawCount = 1;                                           // the device's maxDrawIndirectCount
  VkDeviceSize bytes() const { return vertices.size + indices.size; }  // GPU glyph data
};
// Error when the device lacks multiDrawIndirect / drawIndirectFirstInstance or the sample count.
Expected<IndirectRenderer> createIndirectRenderer(const Context& ctx, const TextPipelineDesc& desc,
                                                  const IndirectTables& tables);
void destroyIndirectRenderer(const Context& ctx, IndirectRenderer& renderer);

// One frame's indirect commands and character data, in the frame's upload arena.
struct IndirectFrame {
  VkBuffer commands = VK_NULL_HANDLE;
  VkDeviceSize commandsOffset = 0;  // bytes
  uint32_t drawCount = 0;           // characters with a non-empty glyph
  VkDeviceAddress characters = 0, runs = 0;
};
// Writes one VkDrawIndexedIndirectCommand per non-empty character and a GpuIndirectCharacter
// per character (CPU work: a few ns per character, measured by meshtext-bench).
IndirectFrame buildIndirectFrame(const Context& ctx, Frame& frame, const IndirectRenderer& renderer,
                                 std::span<const gpu::GpuCharacter> characters, std::span<const gpu::GpuRun> runs);
// Inside rendering. Records one vkCmdDrawIndexedIndirect (more only past maxDrawIndirectCount
// commands); returns the number of draw calls recorded.
uint32_t recordIndirect(const Context& ctx, VkCommandBuffer cmd, const IndirectRenderer& renderer,
                        const IndirectFrame& frame);

}  // namespace meshtext
