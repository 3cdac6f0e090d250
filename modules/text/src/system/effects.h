// Internal (not installed): text effects in the text system (meshtext/text_effects.h,
// system/effects.cpp, docs/DESIGN.md §2 "Text effects").
#pragma once

#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "meshtext/glyph_tables.h"
#include "meshtext/text_effects.h"

namespace meshtext {

struct TextSystem;
struct CachedLayout;

// The runs of one component with effects, in draw order (text_effects.h).
enum class EffectPass : uint8_t { Shadow = 0, Outline = 1, Fill = 2 };

// What a layout's glyph range with a style draws, once every glyph of it is settled: the glyph of
// each character of its runs in draw order (shadow, outline, fill), found per frame without the
// join-variant and ring lookups. Keyed by the cached layout, so dropped when layouts are evicted
// (TextSystem::cacheGeneration).
struct EffectKey {
  const CachedLayout* layout = nullptr;
  uint32_t first = 0, count = 0, boldSteps = 0, outlineSteps = 0;
  uint8_t flags = 0;  // 1 shadow, 2 ring outline
  bool operator==(const EffectKey&) const = default;
};
// One step of the hash of a small key (a value mixed into `h`).
inline uint64_t hashMix(uint64_t h, uint64_t v) { return h ^ (v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2)); }
struct EffectKeyHash {
  size_t operator()(const EffectKey& k) const;
};
struct EffectGlyphs {
  std::vector<uint32_t> glyphs;  // blocks of `count`, in draw order
  uint64_t glyphlets = 0;
};

// Grown glyphs and outline rings, made on first use and kept like darkened slots.
struct EffectState {
  // Grown slots per (system font, growth in kEffectStepEm steps): key font << 32 | steps.
  // The font's glyphs emboldened by 2 * steps * kEffectStepEm em (each edge moves out by
  // steps * kEffectStepEm), built on first use like a darkened slot's.
  std::unordered_map<uint64_t, FontSlot> slots;
  // Outline rings: a grown glyph minus the fill glyphs that reach it and the grown glyphs of
  // the next characters, by glyph and operand offsets (JoinVariants' cache, another map).
  JoinVariants rings;
  // Per run, reused.
  std::vector<gpu::GpuCharacter> fill, grown;  // the fill's and the grown glyphs, before join variants
  std::vector<uint8_t> fillReady, grownReady;  // per character: its glyph is built (or failed)
  std::vector<uint32_t> pending;
  std::unordered_map<EffectKey, EffectGlyphs, EffectKeyHash> runs;
  uint64_t runsGeneration = 0;  // the layout cache's generation `runs` was made in
};

// What a run of a layout is drawn with, per run (the hook for spans: a run-level style).
struct RunStyle {
  uint32_t boldSteps = 0;     // faux bold: effectSteps(boldEm)
  uint32_t outlineSteps = 0;  // outline: effectSteps(outlineEm), grown by boldSteps + outlineSteps; 0: none
  bool shadow = false;
  bool softShadow = false;   // the shadow is blurred: drawn as quads whose fragments sum its glyphs
  bool ringOutline = false;  // the fill is translucent: the outline run draws grown minus fill
};
RunStyle runStyle(const TextEffects& fx, float fillAlpha);

// The global index of glyph `id` of system font `font` grown by `steps` (0: the font's own),
// asked for (built on first use through the glyph budget; empty until then). `ready`, when
// given: whether that glyph is settled (built, or failed and showing .notdef).
uint32_t grownGlyph(TextSystem& sys, uint32_t font, uint32_t id, uint32_t steps, bool* ready = nullptr);

// Appends the characters of `layout`'s glyphs [first, first + count) as the runs of `style`,
// in draw order (shadow, outline, fill; effectRuns + 1 of them), the shadow's as run
// `firstRun`, the fill's last; each run's characters are `count`, in layout order. The caller
// pushes the runs (effectRun). `fillBreaks`: offsets in (0, count), ascending, where the caller
// gives the fill's characters to another run (rich text: a colour change within one shadow and
// outline run); join variants then join the fill within each piece only, while the shadow and
// the outline stay one run over the whole range. The breaks of a range are its layout's (span
// colours are part of the layout's key), so the range's cached glyphs stay valid. Returns the
// glyphlets they launch.
uint64_t appendEffectCharacters(TextSystem& sys, const CachedLayout& layout, uint32_t first, uint32_t count,
                                const RunStyle& style, uint32_t firstRun, std::span<const uint32_t> fillBreaks = {});

// The run of `pass` made from the component's own run `fill` (colour, transform, depth as
// the component draws without effects): the pass's colour (alpha times `fade`), the slant and,
// for the shadow, its offset in the transform. Depths are the caller's.
gpu::GpuRun effectRun(const gpu::GpuRun& fill, const TextEffects& fx, EffectPass pass, float fade, bool linear);

// The pass of a component's k-th run in draw order.
EffectPass passOfRun(const TextEffects& fx, uint32_t k);
// How many runs of a component with effects `fx` are drawn after the run of `pass`.
uint32_t passesAfter(const TextEffects& fx, EffectPass pass);
// effectRun with the depth moved `fartherStep` (as stored) for each run drawn after it.
gpu::GpuRun passRun(const gpu::GpuRun& fill, const TextEffects& fx, EffectPass pass, float fade, bool linear,
                    float fartherStep);
// Appends a whole layout as a component's runs (its fill run `fill`, made as without
// effects, alpha already times `fade`), in draw order, and its characters; the fill run is
// the last. Without effects but slant: appendRunCharacters (stem darkening at
// `darkenSizePx`). Returns the glyphlets launched.
uint64_t appendComponentRuns(TextSystem& sys, const CachedLayout& layout, const TextEffects& fx,
                             const gpu::GpuRun& fill, float fade, float darkenSizePx, float fartherStep);

// Whether a component with these effects takes the effect path (else appendRunCharacters).
inline bool needsEffectPath(const TextEffects& fx) { return effectSteps(fx.boldEm) > 0 || effectRuns(fx) > 0; }

}  // namespace meshtext
