// Internal (not installed): the state behind the opaque TextSystem of meshtext/text_system.h.
#pragma once

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <unordered_map>
#include <utility>
#include <vector>

#include "effects.h"
#include "meshtext/baked_glyphs.h"
#include "meshtext/text_items.h"
#include "meshtext/text_system.h"
#include "meshtext/vector.h"

namespace meshtext {

struct SystemFont {
  FontSlot slot;
  ShapingFont shaping;
  std::vector<FontId> fallbacks;  // tried in order for characters this font lacks
  ColorGlyphs colors;             // COLRv0 layers and palette (glyph/color.cpp)
};

// A colour glyph of a cached layout: layout glyph `glyph`, base glyph `id` of system font `font`
// (its layers in SystemFont::colors). Its entry in globalGlyphs is the empty one.
struct ColorGlyphRef {
  uint32_t glyph, font, id;
};

// A decoration of a rich layout (underline, strikethrough; a piece between two ink gaps): a
// rectangle in layout em, y up, drawn in the colour of span `span` (CachedLayout::spans), on
// layout line `line` (it moves with that line's baseline: Text::snapBaseline).
struct DecorationRect {
  double x0, y0, x1, y1;
  uint32_t span;
  uint32_t line;
};

// One run of a rich layout: run space -> layout em (a span's scale; an icon's user units; a
// decoration's unit square), and the colour when it is not the item's (sRGB, straight).
struct RichRun {
  glm::mat4 local{1.0f};
  float color[4] = {1, 1, 1, 1};
  bool hasColor = false;
  uint32_t layer = 0;  // its place among the item's runs: drawn that many layer steps nearer
  uint32_t paint = 0;  // an icon shape's gradient (GpuRun::paint; its colour is the modulator)
  // Text effects: which pass of the item's effects this run is (its colour and, for the
  // shadow, its offset from the item's effects; its depth slice that many passes farther).
  EffectPass pass = EffectPass::Fill;
  float slant = 0;  // its shear (TextEffects::slant): glyph runs of a slanted item or faux italic span
  // Drawn under every other run of its pass, half a layer step farther than layer 0: colour
  // glyphs' shadow and outline runs, whose characters come first (color_glyphs.cpp).
  bool underPass = false;
};

// Glyphs of one rich run (one scale, colour, faux bold and faux italic): layout glyphs
// [first, end) (span_runs.cpp).
struct RichSegment {
  uint32_t first = 0, end = 0;
  double scale = 1;
  const float* color = nullptr;  // the span's, else the item's
  float alpha = 1;               // the fill's alpha
  bool fauxBold = false, fauxItalic = false;
};

// What an item gives besides its string and font: spans and paragraph style (span_runs.cpp).
struct RichInput {
  std::span<const TextSpan> spans;
  ParagraphStyle paragraph;
  float baseSize = 0;  // the item's size: span sizes are relative to it
  bool plain() const;  // no spans and the default paragraph style: laid out as before spans
};

struct CachedLayout {
  TextLayout layout;
  std::vector<uint32_t> globalGlyphs;  // per layout glyph: the global glyph index
  // Analytic pipelines: globalGlyphs with join variants where glyphs overlap (applyJoinVariants);
  // empty when none changed.
  std::vector<uint32_t> joinedGlyphs;
  uint64_t glyphlets = 0;  // launched by the whole layout (statistics)
  uint64_t lastUsedFrame = 0;
  // What it was laid out for (components' memos compare against these).
  std::string utf8;
  FontId font;
  double wrapEm = 0;
  TextAlign align = TextAlign::Left;
  uint32_t invalidByte = UINT32_MAX;  // byte offset of the first invalid UTF-8 sequence of utf8
  bool complete = true;               // no glyph was left waiting (glyphlets counts every glyph)
  // Rich text (span_runs.cpp): what it was laid out with (compared field by field: colours and
  // decorations are part of the key, so a layout holds everything its runs need), the spans as
  // checked (GlyphPlacement::span indexes them), what was wrong with them, each chain's system
  // font, and the decorations.
  bool rich = false;
  std::vector<TextSpan> givenSpans;
  ParagraphStyle paragraph;
  float baseSize = 0;
  std::vector<CheckedSpan> spans;
  std::vector<SpanProblem> spanProblems;
  std::vector<uint32_t> chainFonts;
  std::vector<DecorationRect> decorations;
  std::vector<ColorGlyphRef> colorGlyphs;  // by layout glyph, ascending (color_glyphs.cpp)
};

// What an item was last laid out with: checked against the item before use.
struct LayoutMemo {
  CachedLayout* layout = nullptr;
  uint64_t generation = 0;  // TextSystem::cacheGeneration when it was stored
};

// One problem of a component's input, found by the checks of validate.cpp.
struct InputProblem {
  const char* field;
  std::string value;
  std::string rule;            // what the value must be
  bool skip = true;            // the component is not drawn (else: drawn with U+FFFD)
  uint32_t byte = UINT32_MAX;  // utf8: first invalid byte
  const char* done = nullptr;  // drawn anyway (skip false): what was done instead of U+FFFD
};

// Where a HUD Text was drawn (textBounds): its layout, size and layout origin in pixels, and
// whether its lines were snapped to whole rows (Text::snapBaseline).
struct HudPlacement {
  uint64_t frame = 0;  // TextSystem::frame of the prepareText that drew it
  const CachedLayout* layout = nullptr;
  float sizePx = 0, originX = 0, originY = 0;  // framebuffer pixels of layout (0, 0)
  bool snapped = false;
};

// What a world component or a drawing put into the frame (pixel_bounds.cpp): characters
// [firstCharacter, characterEnd) of sys.characters, drawn by runs of the frame's run lists.
struct DrawnRange {
  uint64_t frame = 0;  // TextSystem::frame of the prepareText that drew it (0: never)
  uint32_t firstCharacter = 0, characterEnd = 0;
};

// ---- State per item (item_state.cpp; meshtext/text_items.h) -----------------------------------
//
// What the system remembers of one item between frames, per kind of item and key.
struct ItemState {
  uint64_t key = 0;
  uint64_t seenFrame = 0;          // the last prepareText given the key
  uint64_t duplicateFrame = 0;     // the last prepareText given the key twice
  bool duplicateReported = false;  // since the key was last given only once
  LayoutMemo layout;               // Text, Label3D
  uint64_t problemsHash = 0;       // what it reported last (FNV-1a of its problems); 0: nothing wrong
  uint64_t sequence = 0;           // HUD creation order
  HudPlacement placement;          // Text: textBounds
  DrawnRange drawn;                // Label3D, VectorArt, VectorArt3D: pixel bounds
};

constexpr uint32_t kNoSlot = UINT32_MAX;

// The states of one kind of item: slots found by key through an open-addressing index (linear
// probing; slot + 1, 0 empty; a power of two, at least twice the slots), and per position of
// this frame's span the slot its item has (kNoSlot: a repeated key, skipped). Last frame's
// slots per position are tried first: an engine usually gives its items in the same order.
struct ItemTable {
  std::vector<ItemState> slots;
  std::vector<uint32_t> index;
  std::vector<uint32_t> frameSlots, lastFrameSlots;
};

// The slot of `key`, kNoSlot when the table has none.
uint32_t findItem(const ItemTable& table, uint64_t key);
// Gives every item of a frame's span its slot (a new one for a new key). A new slot, or one not given last frame, gets creation-order place `nextSequence++`.
// A key given twice: frameSlots is kNoSlot for the later item, and the key is appended to
// `duplicates`.
template <class Item>
void resolveItems(ItemTable& table, std::span<const Item> items, uint64_t frame, uint64_t& nextSequence,
                  std::vector<uint64_t>& duplicates);
// Drops the states not given since frame `keepAfter` (exclusive) and rebuilds the index.
void dropItems(ItemTable& table, uint64_t keepAfter);

// One step of resolveItems, for item `position` with `key` (item_state.cpp).
uint32_t resolveItem(ItemTable& table, uint32_t position, uint64_t key, uint64_t frame, uint64_t& nextSequence);

template <class Item>
void resolveItems(ItemTable& table, std::span<const Item> items, uint64_t frame, uint64_t& nextSequence,
                  std::vector<uint64_t>& duplicates) {
  table.lastFrameSlots.swap(table.frameSlots);
  table.frameSlots.resize(items.size());
  for (size_t i = 0; i < items.size(); ++i) {
    const uint32_t slot = resolveItem(table, uint32_t(i), items[i].key, frame, nextSequence);
    table.frameSlots[i] = slot;
    if (slot == kNoSlot) duplicates.push_back(items[i].key);
  }
}

// Stem darkening (darkening.cpp): darkened slots per (font, whole pixel size), made on first use.
struct Darkening {
  bool on = false;
  std::vector<double> stems;                     // per system font: fontStemWidth (units), < 0 until measured
  std::unordered_map<uint64_t, FontSlot> slots;  // key: font index << 32 | ppem (darkeningPpem)
  // Per run, reused: the fonts its glyphs can come from and their darkened slots (null: plain).
  std::vector<uint32_t> runFonts;
  std::vector<FontSlot*> runSlots;
  std::vector<uint32_t> pending;
};

// One HUD item of the frame in draw order (text_system.h, "HUD draw order").
enum HudKind : uint8_t { kHudArt = 0, kHudText = 1 };  // art before text within a layer
struct HudItem {
  int32_t layer = 0;
  HudKind kind = kHudArt;
  uint64_t sequence = 0;  // creation order (ItemState::sequence)
  uint32_t index = 0;     // the item's position in its span
};

// FontSlot::state of a glyph (meshtext/glyph_tables.h).
constexpr uint8_t kGlyphNotBuilt = 0, kGlyphWaiting = 3;
// Built, or failed and showing .notdef: neither still to build nor waiting for the budget.
inline bool glyphSettled(uint8_t state) { return state != kGlyphNotBuilt && state != kGlyphWaiting; }
// Whether global glyph index `global` is one of the slot's glyphs.
inline bool slotHolds(const FontSlot& s, uint32_t global) {
  return global >= s.base && global - s.base < s.state.size();
}

// The per-frame glyph budget (glyph_budget.cpp): glyphs left to build this frame, and the
// glyphs waiting, oldest first from `next` (slots: a system font's or a darkened one, whose
// addresses do not change).
struct WaitingGlyph {
  FontSlot* slot;
  uint32_t id;
};
struct GlyphBudget {
  uint32_t perFrame = UINT32_MAX;
  uint32_t left = UINT32_MAX;
  std::vector<WaitingGlyph> waiting;
  size_t next = 0;
};

// The glyph worker (glyph_worker.cpp): jobs and results under `mutex`; `faces` (the worker's
// own FreeType faces, by the slot font's face) only on the worker's thread.
struct GlyphJob {
  FontSlot* slot;        // read by the worker: font (bytes, options), never changed
  const FontFace* face;  // the key of the worker's own face
  MeshOptions options;
  double darken;
  uint32_t id;
  bool areaGrid;  // the tables store area grids: the worker makes the glyph's (GlyphletMesh::areaGrid)
};
struct GlyphResult {
  FontSlot* slot;
  uint32_t id;
  Expected<GlyphletMesh> glyph;
};
struct GlyphWorker {
  std::mutex mutex;
  std::condition_variable wake;
  std::deque<GlyphJob> jobs;
  std::vector<GlyphResult> done, installing;
  bool stop = false;
  uint32_t queued = 0;  // jobs not yet installed (the system's thread only)
  std::unordered_map<const FontFace*, Font> faces;
  std::thread thread;
  ~GlyphWorker();  // stops the thread (after the glyph it is building) and joins it
};

// Colour glyphs of this frame's item (color_glyphs.cpp): where each was placed, reused.
struct ColorPlacement {
  gpu::vec2 pen;       // run space of its source run
  uint32_t ref;        // CachedLayout::colorGlyphs index
  uint32_t sourceRun;  // the run it would have been drawn in, among the item's RichRuns
};
// What appendColorLayers made for one item, kept once every glyph it draws is settled (built,
// or failed and showing .notdef) so that a warm frame copies it (color_glyphs.cpp): the runs it
// appends, each made again from the item's source run, and their characters, with run indices
// relative to the item's first run.
struct ColorRunSpec {
  uint32_t source;      // the source run among the item's RichRuns it is made from
  uint32_t layer;       // a layer run's RichRun::layer
  uint32_t font;        // whose palette colorIndex names
  uint16_t colorIndex;  // a palette entry, or kForegroundColor (the source run's colour)
  EffectPass pass;      // Fill: a layer run; Shadow, Outline: an effect run of the layers (underPass)
};
struct ColorLayersKey {
  const CachedLayout* layout = nullptr;
  uint32_t sources = 0, baseLayer = 0;  // the item's RichRuns given, and the first layer of its layer runs
  uint8_t flags = 0;                    // 1 shadow, 2 effect runs, 4 analytic pipeline
  bool operator==(const ColorLayersKey&) const = default;
};
struct ColorLayersKeyHash {
  size_t operator()(const ColorLayersKey& k) const;
};
struct ColorLayers {
  // What they were made for: the placements (pens, colour glyphs, source runs) and, with
  // effect runs, each source run's outline growth (effectSteps of the outline in its em).
  std::vector<ColorPlacement> placed;
  std::vector<uint32_t> steps;
  std::vector<ColorRunSpec> runs;                                    // effect runs first, then layer runs in draw order
  std::vector<gpu::GpuCharacter> effectCharacters, layerCharacters;  // run: relative to the item's first run
  uint64_t glyphlets = 0;
  bool settled = true;  // every glyph drawn is built or failed: kept in ColorScratch::cache
};
struct ColorScratch {
  std::vector<ColorPlacement> placed;
  struct LayerRun {
    uint32_t layer, source;
    uint16_t colorIndex;
    uint32_t font;
  };
  std::vector<LayerRun> runs;                                   // this item's layer runs
  std::vector<std::pair<uint32_t, gpu::GpuCharacter>> pending;  // (layer run, character)
  std::vector<RichRun> layers;                                  // a plain item's fill and layer runs
  std::vector<uint32_t> ids;                                    // layer glyphs to build
  std::vector<uint32_t> order, rank, rankOf;                    // layer runs in draw order; counting sort
  uint32_t emptyGlyph = UINT32_MAX;                             // the entry colour glyphs draw in their run
  ColorLayers made;                                             // this item's, when not found in `cache`
  std::vector<uint32_t> steps;                                  // this item's ColorLayers::steps
  // Per layout and what else they depend on; keyed by the cached layout, so dropped when
  // layouts are evicted and when glyphs are (TextSystem::cacheGeneration), as EffectState::runs.
  std::unordered_map<ColorLayersKey, ColorLayers, ColorLayersKeyHash> cache;
  uint64_t cacheGeneration = 0;  // the layout cache's generation `cache` was made in
};

// The depth values of the text system's slices in the pipeline's convention (renderer.h,
// "Depth conventions"; docs/DESIGN.md §2 "Depth slices"). Values are written as standard-Z
// distances from the near plane (0 = near) and stored() maps them: 1 - d for reversed Z.
struct DepthSlices {
  bool reversed = false;
  float hud = 1e-3f;                     // HUD runs in (0, hud)
  float alwaysVisible = 2e-3f;           // world labels that ignore depth
  float alwaysVisibleArtNear = 1.5e-3f;  // always-visible world art: shapes in (this, alwaysVisible)
  float bias = 1e-6f;                    // depth-tested labels and art: this much nearer
  float stored(float d) const { return reversed ? 1.0f - d : d; }
  float nearer(float step) const { return reversed ? -step : step; }  // a step towards the near plane, as stored
};
DepthSlices depthSlices(const TextPipelineDesc& desc);

// What the views after the first need to place a run of their own (views.cpp).
struct LabelSource {
  uint32_t run;
  uint32_t item;  // its position in TextFrameItems::labels
  double ax, ay;  // the layout's anchor point, em
  // Rich text: one source per run, its RichRun in TextSystem::labelRich (UINT32_MAX: plain).
  uint32_t rich = UINT32_MAX;
  float layerStep = 0;
  EffectPass pass = EffectPass::Fill;  // which of the label's runs (effects.h)
};
struct ArtSource {
  uint32_t firstRun, runCount;
  glm::mat4 model;  // run space -> world
  uint32_t art;     // its ArtId's index (blurred shapes: blurArtRuns per view)
};

// What every world run needs of a view: the view-projection and the camera's axes.
struct ViewBasis {
  glm::mat4 viewProj;
  glm::vec3 cameraRight, cameraUp;  // world, unit length
  float p11;                        // |projection[1][1]|: pixels to metres at a depth
};
ViewBasis viewBasis(const TextView& view);

// A label's placement in one view: false when it is not drawn there (behind the camera, faded
// out, or seen from behind with hideFromBehind).
struct LabelPose {
  glm::vec3 position, right, up;  // world
  float metresPerEm = 0, fade = 1;
  glm::vec4 clip{0.0f};  // the position in clip space
};
bool labelPose(const LabelItem& label, const TextView& view, const ViewBasis& vb, LabelPose& pose);
// The label's run in that view, its layout anchored at (ax, ay) em.
gpu::GpuRun labelRun(const TextSystem& sys, const LabelItem& label, const LabelPose& pose, const ViewBasis& vb,
                     double ax, double ay);

// The label's run of `pass` (effects.cpp), from its fill run in that view.
gpu::GpuRun labelPassRun(const TextSystem& sys, const LabelItem& label, EffectPass pass, float fade,
                         const gpu::GpuRun& fill);

// Per-frame GPU addresses recordTextUploads left for recordTextDraw.
struct FrameAddresses {
  uint64_t frame = 0;  // TextSystem::frame they were uploaded for (0: none yet)
  VkDeviceAddress characters = 0;
  std::vector<VkDeviceAddress> runs;  // per view
  // Renderer::Indirect: per view, the draw commands (the culling pass's, or written on the CPU
  // by recordTextSystem inside the pass).
  std::vector<TextDrawCommands> commands;
};

struct TextSystem {
  std::vector<std::unique_ptr<SystemFont>> fonts;
  std::vector<ArtSlot> arts;  // vector art (meshtext/vector.h)
  GlyphTables tables;
  GpuGlyphTables gpu;
  TextPipeline pipeline;
  bool linearColor = false;  // linearRunColors: colours are converted to linear
  std::unordered_map<std::string, CachedLayout> cache;
  uint64_t cacheGeneration = 1;  // bumped when entries are evicted (memos go stale)
  uint64_t frame = 0;
  // Per frame, reused (no allocation once warmed up).
  std::vector<gpu::GpuCharacter> characters;
  std::vector<gpu::GpuRun> runs;
  std::vector<std::pair<uint32_t, uint32_t>> worldOrder, worldScratch;  // (distance key, label item): radix sort
  std::vector<std::pair<uint32_t, uint32_t>> artOrder;                  // (distance key, world art item), likewise
  std::vector<uint32_t> pendingGlyphs;
  std::string key;
  // Per kind of item (TextComponent): the items' states by key, and this frame's repeated keys.
  ItemTable items[4];
  std::vector<uint64_t> duplicates;
  // Diagnostics name items by entity (the Registry feeder: key = Entity::bits) or by key.
  bool entityKeys = false;
  TextItemVectors registryItems;  // the Registry feeder's spans, reused
  // Bad input: this frame's new diagnostics and the checks' scratch.
  std::vector<TextDiagnostic> diagnostics;
  std::vector<InputProblem> problems;
  CachedLayout emptyLayout;  // measureText of a font the system does not have
  // HUD draw order: this frame's items sorted, and the next place in creation order.
  std::vector<HudItem> hudOrder;
  uint64_t nextHudSequence = 0;
  TextStats stats;
  Darkening darkening;
  GlyphBudget glyphBudget;
  std::vector<GlyphBuildError> glyphErrors;  // glyphBuildErrors: every glyph that failed, once
  // Baked glyphs loaded per system font's slot (loadBakedGlyphs), kept so that a glyph the
  // glyph-table budget dropped goes back in from here instead of being built (baked.cpp).
  std::unordered_map<const FontSlot*, BakedGlyphs> baked;
  // The glyph-table budget (glyph_eviction.cpp): bytes (SIZE_MAX: none), and per entry the
  // frame that last drew it (kept only with a budget).
  size_t glyphTableBudget = SIZE_MAX;
  std::vector<uint32_t> lastDrawn;
  std::unique_ptr<GlyphWorker> worker;       // TextSystemOptions::glyphWorker
  JoinVariants joins;                        // analytic pipelines: glyphs that overlap in a run
  std::vector<RichRun> richRuns;             // one rich item's runs, reused
  std::vector<RichSegment> richGroup;        // segments sharing their effect runs (span_runs.cpp), reused
  std::vector<uint32_t> richBreaks;          // where a group's fill changes run, reused
  std::vector<gpu::GpuCharacter> richOrder;  // a rich item's characters while ordered by pass
  std::vector<RichRun> labelRich;            // rich labels' runs of this frame (later views)
  ArtSlot decorationSquare;                  // the unit square decorations are drawn with
  bool hasDecorationSquare = false;
  // Text::snapBaseline: per layout glyph, the move of its line's baseline (em), reused.
  std::vector<double> lineSnaps;
  EffectState effects;                         // grown glyphs and outline rings (effects.cpp)
  ColorScratch color;                          // colour glyphs' layers per frame (color_glyphs.cpp)
  std::vector<gpu::GpuCharacter> joinScratch;  // one layout's or run's characters, reused

  // Depth conventions and how glyphs reach the GPU (createTextSystem).
  DepthSlices depth;
  GlyphUploads glyphUploads = GlyphUploads::OneShot;
  // Views of this frame (prepareText): views[0] is the one runs are made for; views after it
  // get their own runs in viewRuns[v - 1], from the sources recorded by the gather.
  std::vector<TextView> views;
  std::vector<ViewBasis> viewBases;
  std::vector<std::vector<gpu::GpuRun>> viewRuns;
  std::vector<LabelSource> labelSources;
  std::vector<ArtSource> artSources;
  size_t firstHudRun = 0;
  FrameAddresses uploaded;
};

// ---- Glyph worker (glyph_worker.cpp) -----------------------------------------------------------
void startGlyphWorker(TextSystem& sys);
// Hands glyph `id` of `slot` (not built) to the worker: it waits (kGlyphWaiting) meanwhile.
void queueGlyph(TextSystem& sys, FontSlot& slot, uint32_t id);
// Installs what the worker has finished (TextStats::glyphsFromWorker).
void collectWorkerGlyphs(TextSystem& sys);

// ---- Glyph-table budget (glyph_eviction.cpp) ---------------------------------------------------
// With a budget, records that this frame's characters draw their glyphs (for least recently
// drawn first).
void noteGlyphsDrawn(TextSystem& sys);
// Past the budget, drops the glyphs drawn least recently (none of this frame's) down to 3/4 of
// it; sets TextStats::glyphTableBytes, glyphsEvicted and glyphTableOverBudget.
void enforceGlyphTableBudget(TextSystem& sys);

// ---- Baked glyphs (baked.cpp) ---------------------------------------------------------------------
// Installs glyph `id` of `slot` from the baked glyphs loaded for it; false when it has none.
bool installBakedGlyph(TextSystem& sys, FontSlot& slot, uint32_t id);

// ---- Glyph budget (glyph_budget.cpp) -----------------------------------------------------------
// Builds the glyphs of `ids` in `slot` not built yet while this frame's budget lasts; the rest
// wait (FontSlot::state kGlyphWaiting). Returns false when any was left waiting.
bool requestGlyphs(TextSystem& sys, FontSlot& slot, std::span<const uint32_t> ids);
// A frame's start: the budget renewed, spent first on the glyphs waiting longest.
void startGlyphBudget(TextSystem& sys);
// A frame's end: TextStats::glyphsWaiting.
void finishGlyphBudget(TextSystem& sys);

// ---- Pixel bounds (pixel_bounds.cpp) ------------------------------------------------------------
// Records that the item in `slot` of `component`'s table drew sys.characters from `first` on.
void noteDrawn(TextSystem& sys, TextComponent component, uint32_t slot, size_t firstCharacter);

// ---- Views (views.cpp) --------------------------------------------------------------------------
// True when the label is drawn in one of the views after the first.
bool labelInLaterView(const TextSystem& sys, const LabelItem& label);
// The smallest distance from the label's position to a camera of the frame's views.
float nearestCameraDistance(const TextSystem& sys, glm::vec3 position);
// Starts a frame's views: their bases, and empty runs and sources for the later ones.
void beginViews(TextSystem& sys, std::span<const TextView> views);
// Fills viewRuns for views 1.. from the runs of view 0 and the sources.
void placeLaterViews(TextSystem& sys, const TextFrameItems& items);
// The transforms of a world drawing's shape runs: `clipFromRun` with shape k biased (k + 1)
// depth biases nearer, so that shapes blend in document order.
void placeWorldArt(const DepthSlices& depth, const glm::mat4& clipFromRun, std::span<gpu::GpuRun> runs);
// The run that draws nothing in a view (all of it behind the eye: the task shader culls it).
gpu::GpuRun culledRun();

// ---- Rich text (span_runs.cpp) -----------------------------------------------------------------
// Lays out `utf8` in `font` with the item's spans and paragraph style into `entry` (layout,
// spans checked, decorations); chainIds gets the system fonts of every chain.
void layoutRich(TextSystem& sys, CachedLayout& entry, FontId font, std::string_view utf8, const LayoutOptions& options,
                const RichInput& input, std::vector<std::vector<uint32_t>>& chainIds);
void appendRichKey(std::string& key, const RichInput& input);
bool sameRichInput(const CachedLayout& layout, const RichInput& input);
// Appends a rich layout's characters, runs numbered from sys.runs.size() in the order of
// `out` (replaced); the caller pushes one GpuRun per RichRun. With effects `fx` every glyph
// run becomes its shadow, outline and fill runs (effects.cpp), lengths in em of the item's
// size; `itemAlpha` is the fill alpha of glyphs without a span colour, `fade` scales span
// colours' alpha (a translucent fill gets ring outlines). Glyph runs without effects or faux
// bold are stem darkened (when on) at `darkenSizePx` (the item's px per em; 0: none) times their
// span's scale. `snaps` (empty, or one per layout glyph: baselineSnaps) moves everything of each
// glyph's line by its line's move: the glyphs of every pass, the colour glyphs' layers, icons and
// decorations. Returns the glyphlets launched.
uint64_t appendRichRuns(TextSystem& sys, const CachedLayout& layout, const TextEffects& fx, float itemAlpha, float fade,
                        float darkenSizePx, std::vector<RichRun>& out, std::span<const double> snaps = {});
// A run of the item (its placement) turned into one of its rich runs: its local transform, its
// colour (else the item's; an effect pass keeps the effect's colour), times alphaScale (a
// label's fade), its layer's depth.
void applyRichRun(gpu::GpuRun& run, const RichRun& rich, const float itemColor[4], float alphaScale, bool linear,
                  float layerStep);
// The item's run `base` (placement, item colour, the fill's depth) as rich run `rich`: its
// effect pass (passRun, `fartherStep` per pass), then applyRichRun.
gpu::GpuRun richPassRun(const TextSystem& sys, const gpu::GpuRun& base, const RichRun& rich, const TextEffects& fx,
                        const float itemColor[4], float fade, float layerStep, float fartherStep);
// The depth step between layers of `runs` within `step` (the item's depth slice or bias).
float richLayerStep(const std::vector<RichRun>& runs, float step);
// The spans' problems as the item's (field "spans").
void checkSpanProblems(const CachedLayout& layout, std::vector<InputProblem>& out);

// ---- Colour glyphs (color_glyphs.cpp, docs/DESIGN.md §2 "Colour glyphs") -------------------
// A new layout's colour glyphs: each found in its system font's COLR layers gets the empty
// entry in globalGlyphs and a ColorGlyphRef, and its layer glyphs are asked for (built within
// the glyph budget). chainIds: the system fonts of each chain, as layoutGlyphs.
void findColorGlyphs(TextSystem& sys, CachedLayout& entry, const std::vector<std::vector<uint32_t>>& chainIds);
// Where colour glyph `ref` of a layout is drawn this frame: its pen in run space and its
// source run, the k-th of the runs `appendColorLayers` is given.
void placeColorGlyph(TextSystem& sys, uint32_t ref, gpu::vec2 pen, uint32_t sourceRun);
// Appends the layers of the colour glyphs placed since the last call: `runs` are the item's
// RichRuns, run firstRun + k in sys.runs (pushed by the caller); the layer runs are appended to
// `runs` (one per layer index, colour and source run, layer numbers after the largest of
// `runs`) with their characters (join variants on analytic pipelines), and the caller pushes a
// GpuRun for each. With effects `fx` (em of the item's size), first a shadow and an outline run
// per source run (RichRun::pass and underPass; the union of its colour glyphs' layers, grown
// when outlined), their characters moved to `insertAt` (the item's first character). Made once
// every glyph they draw is settled and kept per layout (ColorScratch::cache): a warm frame copies
// them. Returns the glyphlets their characters launch.
uint64_t appendColorLayers(TextSystem& sys, const CachedLayout& layout, uint32_t firstRun, std::vector<RichRun>& runs,
                           const TextEffects& fx, size_t insertAt);
// A plain component's fill run (sys.runs.back(), its characters the last layout-glyph-count
// of sys.characters): its colour glyphs' layer runs pushed after it, each made from the fill
// run by applyRichRun (`color` times `fade` for the text colour; layers within `step`, the
// step of one layer in `layerStep`); the shadow and outline runs of its effects `fx` from the
// component's run of that pass. sys.color.layers holds the fill (0) and the layer runs, each
// with the fill's slant (TextEffects::slant), so later views shear them as the fill.
uint64_t appendPlainColorLayers(TextSystem& sys, const CachedLayout& layout, const float color[4],
                                const TextEffects& fx, float fade, float step, float& layerStep);

// ---- Snapped baselines (text_system.cpp; Text::snapBaseline) ----------------------------------
// The move (layout em, y up) that puts a line's baseline, at framebuffer row originY - sizePx *
// baselineY, on the nearest whole row (less than half a pixel).
double lineSnap(double baselineY, float originY, float sizePx);
// Per glyph of `layout`, its line's lineSnap; replaces `out`.
void baselineSnaps(const TextLayout& layout, float originY, float sizePx, std::vector<double>& out);
// Characters [first, end) of sys.characters, blocks of `count` characters in the order of layout
// glyphs [glyph, glyph + count) (a run of each pass), at their lines' snapped baselines: pen.y
// = (glyph y + snap) / scale, and with `slant` pen.x leaning about the new baseline (as
// slantPens), so each line moves straight down or up.
void snapPens(TextSystem& sys, const TextLayout& layout, size_t first, uint32_t glyph, uint32_t count,
              std::span<const double> snaps, float slant = 0);

// ---- Overlapping glyphs (text_system.cpp) ---------------------------------------------------
// With an analytic pipeline, or on any pipeline with `always` (a blurred run: its quads sum
// their glyphs in every mode), the characters [first, end) of sys.characters (one run) get their
// join variants (meshtext/glyph_tables.h); otherwise nothing happens.
void joinRunCharacters(TextSystem& sys, size_t first, bool always = false);
// The same for the characters `chars` (one run) of any vector.
void joinCharacters(TextSystem& sys, std::span<gpu::GpuCharacter> chars, bool always = false);

// ---- Stem darkening (darkening.cpp) -----------------------------------------------------------
// Appends a cached layout's characters as run `run`, drawn at `sizePx` px/em: with darkening on
// and sizePx > 0, the glyphs of the darkened slots of that size (built here when new), else the
// layout's own. Returns the glyphlets the characters launch.
uint64_t appendRunCharacters(TextSystem& sys, const CachedLayout& layout, float sizePx, uint32_t run);
// The characters [first, end) of sys.characters (one run) drawn at `sizePx` px/em: with
// darkening on and sizePx > 0 the glyphs of system fonts become those of their darkened slots
// (built here when new); then their join variants (joinRunCharacters).
void darkenRunCharacters(TextSystem& sys, size_t first, float sizePx);

// ---- Checks of components' input (validate.cpp) --------------------------------------------
// Each appends the item's problems to `out` and returns false when it must be skipped.
bool checkText(const TextSystem& sys, const TextItem& text, std::vector<InputProblem>& out);
// World items: without a world matrix they are skipped.
bool checkLabel(const TextSystem& sys, const LabelItem& label, std::vector<InputProblem>& out);
bool checkArt(const TextSystem& sys, const ArtItem& art, std::vector<InputProblem>& out);
bool checkWorldArt(const TextSystem& sys, const WorldArtItem& art, std::vector<InputProblem>& out);
// Invalid UTF-8 in the string a layout was made of (drawn with U+FFFD, not skipped).
void checkUtf8(const CachedLayout& layout, std::vector<InputProblem>& out);
bool fontExists(const TextSystem& sys, FontId font);
// Counts and reports `problems` of the item in `slot` of its kind's table: a diagnostic per
// problem when they differ from what it reported last; then clears `problems`.
void reportProblems(TextSystem& sys, TextComponent component, uint32_t slot, std::vector<InputProblem>& problems);
// Counts and reports the frame's repeated keys of `component` (sys.duplicates, then cleared):
// once while a key stays repeated frame after frame.
void reportDuplicates(TextSystem& sys, TextComponent component);

}  // namespace meshtext
