// meshtext text system — the components engines use (Text for HUD text in pixels, Label3D for
// labels in the world) and the system that turns all of a frame's components into the one
// text draw. Vector art components are in meshtext/vector.h.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "meshtext/ecs.h"
#include "meshtext/engine.h"
#include "meshtext/glyph.h"
#include "meshtext/layout.h"
#include "meshtext/renderer.h"
#include "meshtext/rich_text.h"
#include "meshtext/text_effects.h"
#include "meshtext/transforms.h"

namespace meshtext {

// ---- Text components and the text system (system/text_system.cpp) ---------------------------
//
// Every frame the text system gathers every Text (HUD) and Label3D (world) component into
// the per-frame character and run buffers and records the single text draw: world labels
// reach the GPU through the run transform (view-projection x label placement), the same path
// as HUD text. Shaping and layout are cached per (string, font, wrap width, alignment, spans,
// paragraph style): an unchanged component costs no shaping. The system remembers, per
// entity, which cached layout a component used last (checked against all of these), so
// nothing of the system lives in the components. Rich text (spans of other colours, fonts
// and sizes, the paragraph style): meshtext/rich_text.h; FontId is declared there.

enum class TextAnchor : uint8_t { TopLeft, Top, TopRight, Left, Center, Right, BottomLeft, Bottom, BottomRight };

// A clip rectangle in framebuffer pixels (y down): [x0, x1) x [y0, y1) is kept, tested per
// sample. x1 == x0 or y1 == y0 keeps nothing.
struct ClipRectPx {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};
// Sets the run's clip rectangle and MT_RUN_CLIP (a clip), or clears both (none).
void clipRun(gpu::GpuRun& run, const std::optional<ClipRectPx>& clip);
// Sets the run's paint (GpuRun::paint, 0: its flat colour) and MT_RUN_LINEAR_PAINT when the
// paint's sRGB-encoded colours are to be linearized (`linearColor`: sRGB targets).
void paintRun(gpu::GpuRun& run, uint32_t paint, bool linearColor);

// ---- HUD draw order ---------------------------------------------------------------------------
//
// HUD components (Text and VectorArt) are drawn after everything in the world, in this order,
// each one over the ones before it:
//   1. by `layer`, lower layers first (any int; 0 by default);
//   2. within a layer, every VectorArt before every Text (a panel under its caption);
//   3. then in creation order: the order in which prepareText first saw the component
//      (components added between two frames: in the order they were added). A component
//      keeps its place while its entity lives and prepareText sees it every frame; removing
//      others does not move it. A VectorArt's shapes stay together, in document order.

// HUD text, framebuffer pixels (y down): its string and the fields below, which the text
// system's items share (TextItem, meshtext/text_items.h).
struct TextFields {
  FontId font;
  float sizePx = 16;             // pixels per em
  float positionPx[2] = {0, 0};  // where the anchor point of the text block goes
  TextAnchor anchor = TextAnchor::TopLeft;
  TextAlign align = TextAlign::Left;
  float color[4] = {1, 1, 1, 1};  // sRGB, straight alpha
  float wrapWidthPx = 0;          // 0: no wrapping
  // Every line's baseline on a whole pixel row (the run's origin rounded, each line moved by
  // less than half a pixel, straight down or up also when slanted), rich text too: all of a
  // line moves with it (every span size, effect passes, colour glyphs' layers, inline icons,
  // decorations). At 9-12 px, steadier stems than sub-pixel baselines. Off by default.
  bool snapBaseline = false;
  bool visible = true;
  int32_t layer = 0;                 // HUD draw order ("HUD draw order" above)
  std::optional<ClipRectPx> clipPx;  // none: not clipped
  ParagraphStyle paragraph;          // letter spacing, line height, maximum lines (rich_text.h)
  TextEffects effects;               // outline, shadow, faux bold and slant (meshtext/text_effects.h)
};
struct Text : TextFields {
  std::string utf8;
  std::vector<TextSpan> spans;  // byte ranges of utf8 in a style of their own (rich_text.h)
};

// A label in the world, at its entity's world position (Transform::world) plus an offset: its
// string and these fields (shared with LabelItem).
struct Label3DFields {
  FontId font;
  glm::vec3 offsetWorld{0.0f};     // metres, added to the entity's world position
  bool billboard = true;           // faces the camera; else lies in the entity's XY plane
  bool constantScreenSize = true;  // size in pixels per em; else metres per em
  float size = 20;
  TextAnchor anchor = TextAnchor::Bottom;  // the point of the text block at the position
  float color[4] = {1, 1, 1, 1};           // sRGB, straight alpha
  bool depthTested = true;                 // hidden behind scene geometry; else always visible
  bool hideFromBehind = false;             // world-oriented labels seen from behind: hide, else turn
  float fadeStartMeters = 1e30f;           // fades out between these camera distances
  float fadeEndMeters = 1e30f;
  ParagraphStyle paragraph;  // rich_text.h
  TextEffects effects;       // outline, shadow, faux bold and slant (meshtext/text_effects.h)
};
struct Label3D : Label3DFields {
  std::string utf8;
  std::vector<TextSpan> spans;  // rich_text.h; sizes in the label's size units
};

struct TextStats {
  Renderer renderer = Renderer::Mesh;  // the system's renderer (TextPipeline::desc.renderer)
  uint32_t components = 0, runs = 0, characters = 0;
  uint64_t glyphlets = 0;        // launched if nothing is culled
  uint32_t draws = 0;            // text draws recorded this frame (1, or 0 without text)
  uint32_t shapedThisFrame = 0;  // layouts computed (cache misses)
  uint32_t glyphsBuiltThisFrame = 0;
  // Glyphs the frame's text needs that wait for a later frame's glyph budget (drawn as nothing
  // until built; setGlyphBuildBudget).
  uint32_t glyphsWaiting = 0;
  uint32_t glyphsFromWorker = 0;  // built by the glyph worker, installed by this frame
  // The glyph tables (setGlyphTableBudget): their bytes after this frame, glyphs dropped this
  // frame to stay under the budget, and whether the frame's own glyphs alone exceed it.
  size_t glyphTableBytes = 0;
  uint32_t glyphsEvicted = 0;
  bool glyphTableOverBudget = false;
  uint32_t shapes = 0;  // vector-art shapes drawn (one run each)
  // Colour glyphs drawn as their COLR layers, and the runs their layers took.
  uint32_t colorGlyphs = 0, colorLayerRuns = 0;
  // Bad input (textDiagnostics below): components skipped or drawn with U+FFFD this frame
  // (every frame while the input stays bad), and diagnostics first reported this frame.
  uint32_t invalidComponents = 0;
  uint32_t diagnostics = 0;
};

// ---- Bad input in components (system/validate.cpp) -----------------------------------------
//
// prepareText checks every component it would draw and never crashes on, nor silently draws,
// bad input. What it checks, and what then happens to the component:
//   font (Text, Label3D): set and one of the system's fonts        else skipped
//   art (VectorArt, VectorArt3D): one of the system's drawings     else skipped
//   sizePx, size, scale, metresPerUnit: finite and above 0         else skipped
//   wrapWidthPx: finite and not negative (0: no wrapping)          else skipped
//   positionPx, offsetWorld, the Transform's translation (world
//     components): finite                                          else skipped
//   color, opacity, fadeStartMeters, fadeEndMeters: not NaN, and
//     color finite                                                 else skipped
//   tint (VectorArt, VectorArt3D): finite                           else skipped
//   clipPx (Text, VectorArt): finite, x1 >= x0 and y1 >= y0         else skipped
//   paragraph (Text, Label3D): letterSpacingEm finite, lineHeight
//     finite and above 0                                           else skipped
//   spans (Text, Label3D): meshtext/rich_text.h, "Checking spans"  drawn, each bad span repaired
//     or left out (field "spans", byteOffset the byte concerned)
//   Label3D, VectorArt3D: a Transform on the entity                 else skipped
//   utf8: valid UTF-8 (RFC 3629)       else drawn, each invalid sequence as U+FFFD
// Text and VectorArt are checked when visible (and Text when its string is not empty), Label3D
// when its string is not empty; invalid UTF-8 is found when the string is laid out for a frame
// (a label behind the camera is not). Each problem is reported once per component and change:
// a diagnostic when a component's set of problems first appears or changes, none while it
// stays the same, again when it comes back after being fixed, or for a new entity.

enum class TextComponent : uint8_t { Text, Label3D, VectorArt, VectorArt3D };
const char* componentName(TextComponent component);  // "Text", "Label3D", ...

struct TextDiagnostic {
  Entity entity;     // the component's entity (kNullEntity for items: meshtext/text_items.h)
  uint64_t key = 0;  // the item's key (for components: Entity::bits)
  TextComponent component;
  std::string field;                 // "font", "sizePx", "positionPx[1]", "color[3]", "utf8", ...
  std::string value;                 // the offending value as text: "nan", "-16", "3 (2 fonts)", ...
  std::string message;               // one line naming all of the above and what was done
  uint32_t byteOffset = UINT32_MAX;  // utf8: the byte offset of the first invalid sequence
  bool skipped = false;              // the component was not drawn (else: drawn with U+FFFD)
};
struct TextSystem;
// The diagnostics first reported by the last prepareText (empty when nothing new was wrong).
std::span<const TextDiagnostic> textDiagnostics(const TextSystem& system);

// The text system: fonts, vector art, the glyph tables on the CPU and the GPU, the text
// pipeline, the layout cache and the per-frame buffers. Opaque (system/text_system_state.h);
// the inspection functions below read what tests and tools need.
struct TextSystem;
// Frees the state; destroyTextSystem must have released its Vulkan objects first.
struct TextSystemDeleter {
  void operator()(TextSystem* system) const;
};
using TextSystemPtr = std::unique_ptr<TextSystem, TextSystemDeleter>;

// How glyphs built by prepareText reach the GPU glyph tables.
enum class GlyphUploads : uint8_t {
  // prepareText copies them itself, in a one-shot command buffer on ctx.queue that it waits
  // for (and waits for the queue to idle before a table grows or an entry is rewritten), so
  // recordTextSystem can be called inside the rendering pass. The default.
  OneShot,
  // prepareText touches no queue; recordTextUploads records the copies (and a table's growth)
  // into the engine's command buffer, before its rendering pass, behind pipeline barriers
  // that order them after earlier frames' reads on the same queue. A table replaced by a
  // larger one is handed to the frame's memory (FrameUpload) to be freed once the frame is done.
  InCommandBuffer,
};
struct TextSystemOptions {
  GlyphUploads glyphUploads = GlyphUploads::OneShot;
  // A thread of the system's own builds the glyphs that frames leave over ("Glyph building"):
  // the glyph budget starts at 0, so frames build nothing themselves.
  bool glyphWorker = false;
};

// `pipeline` fixes the target the text is drawn into: colour and depth formats, sample count,
// depth compare (renderer.h, "Depth conventions"). Errors are createTextPipeline's.
Expected<TextSystemPtr> createTextSystem(const Context& ctx, const TextPipelineDesc& pipeline,
                                         const TextSystemOptions& options = {});
// Waits for the device first (waitIdleForTeardown: never throws, also after a device loss).
void destroyTextSystem(const Context& ctx, TextSystem& system);
// Loads a font; `fallbacks` are tried for characters it lacks. Errors name the file. A variable
// font's FontOptions::instance is applied to its outlines and to its shaping (advances).
// COLRv0 colour glyphs are drawn as their layers (docs/DESIGN.md §2 "Colour glyphs") in palette
// FontOptions::palette; what cannot be drawn in colour is appended to `warnings` (each line
// names the file; ColorGlyphs::warnings keeps them too) and drawn from its outline.
Expected<FontId> addSystemFont(TextSystem& system, const std::string& path, const FontOptions& options = {},
                               std::vector<FontId> fallbacks = {}, std::vector<std::string>* warnings = nullptr);
// The same for a font in memory (kept by the system); `name` stands for the file in errors.
Expected<FontId> addSystemFontFromMemory(TextSystem& system, std::vector<uint8_t> bytes, const std::string& name,
                                         const FontOptions& options = {}, std::vector<FontId> fallbacks = {},
                                         std::vector<std::string>* warnings = nullptr);
// The colour glyphs of a system font as read when it was added (layers, palette, warnings).
const ColorGlyphs& fontColorGlyphs(const TextSystem& system, FontId font);
// A family for markup's <b> and <i> (rich_text.h, MarkupFonts) from one font file: regular is
// the default instance; a variable font with a `wght` axis gives bold at wght=700 (clamped to
// the axis); with an `ital` axis italic at ital=1, else with a `slnt` axis at its most slanted
// end; bold-italic both. Faces the font cannot give stay unset (markup then sets fauxBold /
// fauxItalic). Families of separate files: addSystemFont each and fill MarkupFonts directly.
Expected<MarkupFonts> addSystemFontFamily(TextSystem& system, const std::string& path,
                                          std::vector<FontId> fallbacks = {});

// ---- Stem darkening (system/darkening.cpp, docs/DESIGN.md §2 "Stem darkening") ------------
//
// Off by default. On, HUD Text and constant-screen-size Label3D draw their glyphs emboldened by
// FreeType's stem darkening amount for their size (darkeningAmountPx of the font's stem width,
// meshtext/glyph.h), built on first use per font and whole pixel size (addDarkenedFont); labels
// sized in metres per em and sizes where the curve gives 0 keep the plain glyphs. Advances and
// layout do not change: each glyph grows by half the amount on every side. Meant for
// Compositing::Linear: FreeType darkens stems to make up for the thinning of linear alpha
// blending and gamma correction, and warns that without them glyphs appear heavy and fuzzy
// (ftdriver.h, no-stem-darkening).
void setStemDarkening(TextSystem& system, bool on);
bool stemDarkening(const TextSystem& system);

// ---- Threads ---------------------------------------------------------------------------------
//
// A TextSystem is used by one thread at a time: no two calls that take the same system
// (prepareText, recordTextSystem, measureText, prewarm*, addSystem*, the inspection calls) may
// overlap. Two systems share nothing but the Context, whose queue Vulkan requires to be used by
// one thread at a time (vkQueueSubmit, vkQueueWaitIdle: the glyph-table upload submits).
// Glyphs are built on the thread that calls prepareText, measureText or prewarm*, and, with
// TextSystemOptions::glyphWorker, on the system's own worker thread, which reads only the
// fonts' bytes (through FreeType faces of its own, reopenFont) and never the tables, the GPU
// or the queue: it runs while the engine's thread prepares and records frames, and
// destroyTextSystem stops it (docs/DESIGN.md §7).

// ---- Glyph building (system/glyph_budget.cpp) ---------------------------------------------
//
// Glyphs are built on first use, by the prepareText whose text first needs them (and by
// measureText). Without a budget (the default) a frame builds all it needs, so it may stall
// for a batch of new glyphs. With one, a frame builds at most `glyphsPerFrame` glyphs (0: none;
// measureText between two frames counts against the later one's): the rest wait, in the order
// they were first needed, and the next frames build them first. A waiting glyph draws nothing
// (its characters are in the frame, pointing at the empty entry its font was added with;
// TextStats::glyphsWaiting counts the glyphs) and draws itself from the frame that builds it;
// it never shows another glyph. prewarmText / prewarmFont build ahead of time (a loading
// screen), whatever the budget; the next prepareText uploads what they built.
// With the glyph worker (TextSystemOptions::glyphWorker; the budget then starts at 0) the
// glyphs past the frame's budget go to the worker instead of waiting for later frames: each
// prepareText installs those it has finished (TextStats::glyphsFromWorker) and draws them from
// that frame on; glyphsWaiting counts those still on it.
void setGlyphBuildBudget(TextSystem& system, uint32_t glyphsPerFrame);  // UINT32_MAX: no budget
// Builds every glyph `utf8` needs in `font` as the text system lays it out (fallback fonts
// included; wrapping and alignment change no glyph); returns how many were built. An Error
// names a font the system does not have.
Expected<uint32_t> prewarmText(TextSystem& system, FontId font, std::string_view utf8);
// Builds every glyph of the font not built yet; returns how many were built.
Expected<uint32_t> prewarmFont(TextSystem& system, FontId font);
// Every glyph the system could not build (a broken outline; without the glyph builder, every
// glyph not loaded from a baked file, meshtext/baked_glyphs.h), once per glyph and font slot
// (a failed glyph is not tried again), in the order they failed; each message names the font
// and the glyph. Such a glyph shows the font's .notdef, or nothing without the builder.
std::span<const GlyphBuildError> glyphBuildErrors(const TextSystem& system);

// ---- Glyph-table budget (system/glyph_eviction.cpp) ----------------------------------------
//
// The glyph tables grow as glyphs are built; with a budget (bytes of the six tables on the CPU,
// entries included; SIZE_MAX, the default, for none; a per-sample pipeline's GPU copy lacks the
// band and curve tables until a soft shadow, GpuGlyphTables::analytic) a prepareText that ends above it drops the glyphs
// drawn least recently — never one of its own frame's, nor vector art — until the tables hold
// at most 3/4 of the budget, and they are built again when next drawn (a dropped glyph's first
// frame back costs its build, as a new glyph does). Dropping compacts the tables on the CPU
// (a copy of what stays) and uploads them whole into new GPU buffers of their size; the old
// buffers stay alive until the frames in flight that read them are done (retired to the
// frame, or destroyed after the queue is idle with GlyphUploads::OneShot), so GPU memory
// briefly holds both. Entries (48 bytes per glyph of every font added) are never dropped: a
// budget below them cannot be met. TextStats::glyphTableBytes, glyphsEvicted and
// glyphTableOverBudget report it every frame (the frame's own glyphs may exceed the budget:
// they are drawn, and the flag is set).
void setGlyphTableBudget(TextSystem& system, size_t bytes);

struct TextView {
  glm::mat4 view{1.0f}, projection{1.0f};  // world -> camera, camera -> clip (Vulkan)
  glm::vec3 cameraPosition{0.0f};          // world
  uint32_t width = 0, height = 0;          // framebuffer pixels
};

// Gathers the components of `registry` (Transform::world must be up to date), lays out what
// changed, builds glyphs not built yet (all of a frame's new glyphs in one batch, or as many as
// the glyph budget allows, uploaded before the draw: a glyph built in a frame draws in it),
// and fills the per-frame buffers. Then recordTextSystem records the one draw.
// When the glyph tables cannot reach the GPU (VulkanError: out of memory, device lost) the
// frame's characters are dropped (recordTextSystem then records nothing) and the error is
// rethrown; the new glyphs stay pending and the next prepareText uploads them again.
// A feeder of the item entry point (meshtext/text_items.h): the Registry's components become
// items keyed by Entity::bits (gatherRegistryItems), then prepareText of the items.
void prepareText(const Context& ctx, TextSystem& system, Registry& registry, const TextView& view);

// ---- Several views, and recording into the engine's own command buffers ---------------------
//
// One prepareText for every view the frame draws text into (split screen, a render-to-texture
// panel, two eyes): components are gathered, laid out and their characters made once; each
// view gets only runs of its own (one GpuRun, 112 bytes, per component, or per shape of vector
// art): world labels placed for its camera (billboards face it, constant-size labels keep their
// pixel size in it, fading and "behind the camera" by it), HUD runs mapped to its framebuffer
// size (positions stay in pixels from the top left; clip rectangles too). The order of world
// components is back to front for views[0] in every view: translucent world text that overlaps
// on screen blends in that order in the other views. Every view shares one prepareText's
// glyph tables. views[v].width / height are that view's framebuffer pixels.
void prepareText(const Context& ctx, TextSystem& system, Registry& registry, std::span<const TextView> views);

// Before the rendering pass (no pass may be active on `cmd`): puts this frame's characters
// (once) and each view's runs into `upload`, with Renderer::Indirect records each view's
// culling pass (recordTextCulling: compute dispatches writing the draw commands), and, with
// GlyphUploads::InCommandBuffer, records the glyph-table uploads into `cmd` (copies and barriers). `upload` must stay valid until the
// GPU has finished `cmd`. Call once per prepareText.
// Out of memory or a lost device (VulkanError): nothing is recorded, the frame's characters
// are dropped (recordTextDraw draws nothing), and the glyphs stay pending for the next frame.
void recordTextUploads(const Context& ctx, VkCommandBuffer cmd, const FrameUpload& upload, TextSystem& system);
// Inside the engine's rendering pass (dynamic rendering whose attachments have the formats and
// sample count of the system's TextPipelineDesc, viewport and scissor set by the engine):
// exactly one draw for view `view` (an index into prepareText's views), none when the frame
// has no characters: vkCmdDrawMeshTasksEXT (Renderer::Mesh), vkCmdDrawIndirectCount or
// vkCmdDrawIndirect (Renderer::Indirect). Each view's draw costs its push constants and the one
// draw; nothing is laid out or uploaded again.
void recordTextDraw(const Context& ctx, VkCommandBuffer cmd, TextSystem& system, uint32_t view = 0);

// The convenient path: recordTextUploads into frame.upload (with GlyphUploads::InCommandBuffer
// it uploads pending glyphs with a one-shot command buffer instead, since it is called inside
// the pass; Renderer::Indirect writes the draw commands on the CPU without culling,
// writeTextDrawCommands, for the same reason) and recordTextDraw of view 0 at view's size.
void recordTextSystem(const Context& ctx, Frame& frame, TextSystem& system, const TextView& view);

// Lays out with the system's cache (as prepareText does): for UI code measuring strings.
// A font the system does not have gives an empty layout (no glyphs, no lines).
const TextLayout& measureText(TextSystem& system, FontId font, std::string_view utf8, float sizePx,
                              float wrapWidthPx = 0, TextAlign align = TextAlign::Left);
// The same for rich text: the layout a Text with these fields, string and spans is drawn with
// (em of `text.sizePx`; glyphs of other sizes carry GlyphPlacement::scale). Spans are checked
// as prepareText checks them (rich_text.h), without diagnostics; bad fields of `text` (font,
// sizes) give an empty layout.
const TextLayout& measureRichText(TextSystem& system, const TextFields& text, std::string_view utf8,
                                  std::span<const TextSpan> spans);

// measureText in pixels (meshtext/layout.h, "Pixels": block space, y down). An Error names
// the font or size when the system has no such font or sizePx / wrapWidthPx are out of range
// (the rules of Text, "Bad input in components").
Expected<TextMetricsPx> measureTextPx(TextSystem& system, FontId font, std::string_view utf8, float sizePx,
                                      float wrapWidthPx = 0, TextAlign align = TextAlign::Left);

// ---- Inspection (tests, tools, overlays) ----------------------------------------------------

// Where the last prepareText put a HUD Text: framebuffer pixels (y down), the union of its
// line boxes and each line box (with snapBaseline, each box moved with its line's baseline). Empty for an entity without a Text drawn that frame
// (hidden, empty, skipped for bad input).
struct TextBoundsPx {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  std::vector<LineBoxPx> lines;  // framebuffer pixels
};
std::optional<TextBoundsPx> textBounds(const TextSystem& system, Entity entity);

// Where the last prepareText drew a Label3D, a VectorArt or a VectorArt3D in view `view` (an
// index into prepareText's views): the box, in that view's framebuffer pixels (y down), of its
// glyphs' or shapes' meshes as the run transforms place them (each glyph's bounds, control
// points included, projected: under perspective the box of the projected corners), effects
// included, cut by the component's clip rectangle. It contains every pixel the component
// covers; a glyph with a corner at or behind the eye's plane makes it the whole view. Not cut
// to the framebuffer. Empty when the component drew nothing in that view (hidden, behind the
// camera, faded out, skipped for bad input, every glyph empty or waiting to be built).
struct PixelBoundsPx {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};
std::optional<PixelBoundsPx> labelBounds(const TextSystem& system, Entity entity, uint32_t view = 0);
std::optional<PixelBoundsPx> artBounds(const TextSystem& system, Entity entity, uint32_t view = 0);
std::optional<PixelBoundsPx> worldArtBounds(const TextSystem& system, Entity entity, uint32_t view = 0);

// This frame's counts (prepareText and recordTextSystem fill them).
const TextStats& textStats(const TextSystem& system);
// This frame's characters and runs as prepareText left them (what recordTextSystem draws);
// frameRuns of view v (an index into prepareText's views) for the views after the first.
std::span<const gpu::GpuCharacter> frameCharacters(const TextSystem& system);
std::span<const gpu::GpuRun> frameRuns(const TextSystem& system, uint32_t view = 0);
// Renderer::Indirect: view v's draw commands of the last recordTextUploads (null for the mesh
// renderer, another frame or no characters); drawnCommands of it after the frame's fence.
const TextDrawCommands* textDrawCommands(const TextSystem& system, uint32_t view = 0);
// The renderer the system draws with (TextPipelineDesc::renderer resolved; renderer.h).
Renderer textRenderer(const TextSystem& system);
// The glyph tables on the CPU and on the GPU, and the pipeline the system draws with.
const GlyphTables& glyphTables(const TextSystem& system);
const GpuGlyphTables& gpuGlyphTables(const TextSystem& system);
const TextPipeline& textPipeline(const TextSystem& system);
// A font of the system in the glyph tables (its global glyph base, the Font, what is built).
const FontSlot& fontSlot(const TextSystem& system, FontId font);

}  // namespace meshtext
