// Internal (not installed): the state behind the opaque TextSystem of meshtext/text_system.h.
#pragma once

#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "meshtext/text_system.h"
#include "meshtext/vector.h"

namespace meshtext {

struct SystemFont {
  FontSlot slot;
  ShapingFont shaping;
  std::vector<FontId> fallbacks;  // tried in order for characters this font lacks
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
};

// What a component was last laid out with: checked against the component before use.
struct LayoutMemo {
  CachedLayout* layout = nullptr;
  uint64_t generation = 0;            // TextSystem::cacheGeneration when it was stored
  uint32_t entityBits = 0xFFFFFFFFu;  // the entity (index and version) it belongs to
};

// One problem of a component's input, found by the checks of validate.cpp.
struct InputProblem {
  const char* field;
  std::string value;
  std::string rule;            // what the value must be
  bool skip = true;            // the component is not drawn (else: drawn with U+FFFD)
  uint32_t byte = UINT32_MAX;  // utf8: first invalid byte
};

// What a component reported last (once per component and change): hash of its problems.
struct DiagnosticMemo {
  uint32_t entityBits = 0xFFFFFFFFu;
  uint64_t hash = 0;  // 0: nothing wrong last time
};

// Where a HUD Text was drawn (textBounds): its layout, size and layout origin in pixels.
struct HudPlacement {
  uint32_t entityBits = 0xFFFFFFFFu;
  uint64_t frame = 0;  // TextSystem::frame of the prepareText that drew it
  const CachedLayout* layout = nullptr;
  float sizePx = 0, originX = 0, originY = 0;  // framebuffer pixels of layout (0, 0)
};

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

// One HUD component of the frame in draw order (text_system.h, "HUD draw order").
enum HudKind : uint8_t { kHudArt = 0, kHudText = 1 };  // art before text within a layer
struct HudItem {
  int32_t layer = 0;
  HudKind kind = kHudArt;
  uint64_t sequence = 0;  // creation order (HudSequenceMemo)
  Entity entity;
};
// A HUD component's place in creation order, kept while prepareText sees it every frame.
struct HudSequenceMemo {
  uint32_t entityBits = 0xFFFFFFFFu;
  uint64_t sequence = 0;
  uint64_t frame = 0;  // TextSystem::frame of the prepareText that saw it last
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
  Entity entity;
  double ax, ay;  // the layout's anchor point, em
};
struct ArtSource {
  uint32_t firstRun, runCount;
  glm::mat4 model;  // run space -> world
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
bool labelPose(const Label3D& label, const Transform& t, const TextView& view, const ViewBasis& vb, LabelPose& pose);
// The label's run in that view, its layout anchored at (ax, ay) em.
gpu::GpuRun labelRun(const TextSystem& sys, const Label3D& label, const LabelPose& pose, const ViewBasis& vb, double ax,
                     double ay);

// Per-frame GPU addresses recordTextUploads left for recordTextDraw.
struct FrameAddresses {
  uint64_t frame = 0;  // TextSystem::frame they were uploaded for (0: none yet)
  VkDeviceAddress characters = 0;
  std::vector<VkDeviceAddress> runs;  // per view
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
  std::vector<std::pair<uint32_t, Entity>> worldOrder, worldScratch;  // (distance key, label): radix sort
  std::vector<std::pair<uint32_t, Entity>> artOrder;                  // (distance key, world vector art), likewise
  std::vector<uint32_t> pendingGlyphs;
  std::string key;
  // Per entity index: the cached layout its Text / Label3D used last (valid while the
  // entity's version and the cache generation match).
  std::vector<LayoutMemo> textMemos, labelMemos;
  // Bad input: this frame's new diagnostics, per component type and entity index what was
  // reported last, and the checks' scratch.
  std::vector<TextDiagnostic> diagnostics;
  std::vector<DiagnosticMemo> diagnosticMemos[4];
  std::vector<InputProblem> problems;
  CachedLayout emptyLayout;                 // measureText of a font the system does not have
  std::vector<HudPlacement> hudPlacements;  // per entity index
  // HUD draw order: this frame's components sorted, per kind and entity index their place in
  // creation order, and the next place to hand out.
  std::vector<HudItem> hudOrder;
  std::vector<HudSequenceMemo> hudSequences[2];
  uint64_t nextHudSequence = 0;
  TextStats stats;
  Darkening darkening;
  JoinVariants joins;                          // analytic pipelines: glyphs that overlap in a run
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

// ---- Views (views.cpp) --------------------------------------------------------------------------
// True when the label is drawn in one of the views after the first.
bool labelInLaterView(const TextSystem& sys, const Label3D& label, const Transform& t);
// The smallest distance from the label's position to a camera of the frame's views.
float nearestCameraDistance(const TextSystem& sys, glm::vec3 position);
// Starts a frame's views: their bases, and empty runs and sources for the later ones.
void beginViews(TextSystem& sys, std::span<const TextView> views);
// Fills viewRuns for views 1.. from the runs of view 0 and the sources.
void placeLaterViews(TextSystem& sys, Registry& registry);
// The transforms of a world drawing's shape runs: `clipFromRun` with shape k biased (k + 1)
// depth biases nearer, so that shapes blend in document order.
void placeWorldArt(const DepthSlices& depth, const glm::mat4& clipFromRun, std::span<gpu::GpuRun> runs);
// The run that draws nothing in a view (all of it behind the eye: the task shader culls it).
gpu::GpuRun culledRun();

// ---- Overlapping glyphs (text_system.cpp) ---------------------------------------------------
// With an analytic pipeline, the characters [first, end) of sys.characters (one run) get their
// join variants (meshtext/glyph_tables.h); otherwise nothing happens.
void joinRunCharacters(TextSystem& sys, size_t first);

// ---- Stem darkening (darkening.cpp) -----------------------------------------------------------
// Appends a cached layout's characters as run `run`, drawn at `sizePx` px/em: with darkening on
// and sizePx > 0, the glyphs of the darkened slots of that size (built here when new), else the
// layout's own. Returns the glyphlets the characters launch.
uint64_t appendRunCharacters(TextSystem& sys, const CachedLayout& layout, float sizePx, uint32_t run);

// ---- Checks of components' input (validate.cpp) --------------------------------------------
// Each appends the component's problems to `out` and returns false when it must be skipped.
bool checkText(const TextSystem& sys, const Text& text, std::vector<InputProblem>& out);
// World components: `transform` is their entity's (null: it has none, and they are skipped).
bool checkLabel(const TextSystem& sys, const Label3D& label, const Transform* transform,
                std::vector<InputProblem>& out);
bool checkArt(const TextSystem& sys, const VectorArt& art, std::vector<InputProblem>& out);
bool checkWorldArt(const TextSystem& sys, const VectorArt3D& art, const Transform* transform,
                   std::vector<InputProblem>& out);
// Invalid UTF-8 in the string a layout was made of (drawn with U+FFFD, not skipped).
void checkUtf8(const CachedLayout& layout, std::vector<InputProblem>& out);
bool fontExists(const TextSystem& sys, FontId font);
// Counts and reports `problems` of one component: a diagnostic per problem when they differ
// from what this component reported last; then clears `problems`.
void reportProblems(TextSystem& sys, Entity e, TextComponent component, std::vector<InputProblem>& problems);

}  // namespace meshtext
