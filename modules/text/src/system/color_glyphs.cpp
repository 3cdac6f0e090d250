// Colour glyphs in the text system (docs/DESIGN.md §2 "Colour glyphs"): a COLRv0 base glyph is
// drawn as its layers (meshtext/glyph.h ColorGlyphs), each layer glyph an ordinary glyph of the
// font, as vector-art shapes are drawn: a run per colour, in order, in the frame's one draw.
//
//   base glyph record -> layers 0..n-1, bottom first         runs of an item, nearer downwards:
//     layer 0: glyph 36, palette 2                              its own runs (layer 0..m-1)
//     layer 1: glyph 37, 0xFFFF (the text colour)               layer 0 of its colour glyphs
//                                                               layer 1 ...
//
// A layout's colour glyph keeps its place (advance, pen) and draws the empty entry in the run
// it belongs to; its layers go into runs after the item's own, one per (layer index, colour,
// source run), each a layer step nearer (RichRun::layer), so layer k + 1 blends over layer k
// through the depth test and every run is still blended once where its glyphs overlap (the
// strict depth test of a run's slice, and join variants on analytic pipelines). Characters are
// appended run by run in layer order: draw order is character order, and a nearer layer drawn
// first would hide the one under it. Layer runs take their source run's transform (span scale,
// slant) and, for palette index 0xFFFF, its colour.
//
// What an item's colour glyphs append (runs, characters, glyphlets) is made once and kept
// (ColorScratch::cache), as effect runs are (EffectState::runs): keyed by the cached layout, the
// item's run count and first layer, its effects and the pipeline's anti-aliasing, and checked
// against the placements (pens, colour glyphs, source runs) and each source run's outline
// growth, once every glyph it draws is settled; a warm frame copies the characters (runs
// relative to the item's first) and makes each run again from its source run, so a change of
// the item's colour or transform needs nothing made anew. Dropped with the layouts and whenever
// glyphs are evicted (TextSystem::cacheGeneration); a layer glyph the glyph-table budget dropped
// while its layout stayed is asked for again when the layers are made.
#include <algorithm>

#include "text_system_state.h"

namespace meshtext {

namespace {

uint32_t emptyGlyph(TextSystem& sys) {
  if (sys.color.emptyGlyph == UINT32_MAX) {
    gpu::GpuGlyphEntry e{};
    e.invUnitsPerEm = 1;  // glyphletCount 0: launches nothing, no bounds, no ink
    sys.color.emptyGlyph = uint32_t(sys.tables.entries.size());
    sys.tables.entries.push_back(e);
  }
  return sys.color.emptyGlyph;
}

// The index of the layer run of (layer, colour, source, font) among this item's, made on first use.
uint32_t layerRun(ColorScratch& c, uint32_t layer, uint16_t colorIndex, uint32_t source, uint32_t font) {
  for (uint32_t k = 0; k < c.runs.size(); ++k) {
    const ColorScratch::LayerRun& r = c.runs[k];
    if (r.layer == layer && r.colorIndex == colorIndex && r.source == source && r.font == font) return k;
  }
  c.runs.push_back({layer, source, colorIndex, font});
  return uint32_t(c.runs.size() - 1);
}

// The scale of a source run (run space em of its span's size per layout em).
float runScale(const RichRun& r) { return r.local[0][0]; }

// A layer glyph of a colour glyph as drawn: asked for again when the glyph-table budget dropped
// it since its layout was made (findColorGlyphs asked for it then); `settled` cleared while it
// is not built yet.
uint32_t layerGlyph(TextSystem& sys, SystemFont& f, uint32_t id, bool& settled) {
  if (f.slot.state[id] == kGlyphNotBuilt) requestGlyphs(sys, f.slot, std::span(&id, 1));
  settled &= glyphSettled(f.slot.state[id]);
  return f.slot.base + id;
}

// With text effects, the colour glyphs' shadow and outline: per source run a shadow run and an
// outline run (RichRun::pass, so they lie in those passes' slices), of every layer glyph of its
// colour glyphs, grown by the outline width (in em of the run's size, as its glyphs are) when
// outlined, joined on analytic pipelines: the union of the layers, blended once (the run's
// depth test). Their characters go before all of the item's and their runs half a layer step
// farther than its other runs of the pass (RichRun::underPass): drawn after a fill, a shadow was
// kept out of the pixels the fill's analytic quad had reached at its nearer depth (measured: the
// heart's shadow lost a triangle under the next glyph's quad), and drawn nearer than the glyphs'
// own shadow, it would keep that one out where its quad reaches.
//
//   colour glyph:  layers 0..n-1        shadow run: layers' union       outline run: the grown
//                  in palette colours   (grown when outlined), offset   union, under the layers
void makeColorEffects(TextSystem& sys, const CachedLayout& cl, const TextEffects& fx, ColorLayers& out) {
  const ColorScratch& c = sys.color;
  for (uint32_t source = 0; source < out.steps.size(); ++source) {
    if (std::none_of(c.placed.begin(), c.placed.end(), [&](const ColorPlacement& p) { return p.sourceRun == source; }))
      continue;
    const uint32_t steps = out.steps[source];
    for (EffectPass pass : {EffectPass::Shadow, EffectPass::Outline}) {
      if ((pass == EffectPass::Shadow && !hasShadow(fx)) || (pass == EffectPass::Outline && steps == 0)) continue;
      const uint32_t run = uint32_t(out.steps.size() + out.runs.size());  // relative to the item's first run
      out.runs.push_back({source, 0, 0, kForegroundColor, pass});
      const size_t start = out.effectCharacters.size();
      for (const ColorPlacement& p : c.placed) {
        if (p.sourceRun != source) continue;
        const ColorGlyphRef& ref = cl.colorGlyphs[p.ref];
        for (const ColorLayer& l : sys.fonts[ref.font]->colors.layersOf(ref.id)) {
          bool ready = false;
          out.effectCharacters.push_back({p.pen, grownGlyph(sys, ref.font, l.glyph, steps, &ready), run});
          out.settled &= ready;
        }
      }
      joinCharacters(sys, std::span(out.effectCharacters).subspan(start));
    }
  }
}

// The layer runs of the colour glyphs placed: per (layer index, colour, source run, font) in
// layer order (then first use; an insertion sort, stable, of a handful of runs), their
// characters grouped by run in that order (counting sort) and joined within each run. Scratch
// reused.
void makeLayerRuns(TextSystem& sys, const CachedLayout& cl, uint32_t baseLayer, ColorLayers& out) {
  ColorScratch& c = sys.color;
  c.runs.clear();
  c.pending.clear();
  for (const ColorPlacement& p : c.placed) {
    const ColorGlyphRef& ref = cl.colorGlyphs[p.ref];
    SystemFont& f = *sys.fonts[ref.font];
    const std::span<const ColorLayer> layers = f.colors.layersOf(ref.id);
    for (uint32_t k = 0; k < layers.size(); ++k) {
      const uint32_t run = layerRun(c, k, layers[k].colorIndex, p.sourceRun, ref.font);
      c.pending.push_back({run, {p.pen, layerGlyph(sys, f, layers[k].glyph, out.settled), 0}});
    }
  }
  std::vector<uint32_t>& order = c.order;
  std::vector<uint32_t>& start = c.rank;  // per rank: where its characters begin in layerCharacters
  order.clear();
  for (uint32_t k = 0; k < c.runs.size(); ++k) {
    order.push_back(k);
    for (size_t j = order.size() - 1; j > 0 && c.runs[order[j - 1]].layer > c.runs[k].layer; --j)
      std::swap(order[j - 1], order[j]);
  }
  // Run indices relative to the item's first run: the layer runs after its own and the effect runs.
  const uint32_t firstLayerRun = uint32_t(out.steps.size() + out.runs.size());
  std::vector<uint32_t>& rankOf = c.rankOf;  // per layer run: its place in `order`
  rankOf.assign(c.runs.size(), 0);
  for (uint32_t k = 0; k < order.size(); ++k) rankOf[order[k]] = k;
  start.assign(c.runs.size() + 1, 0);
  for (const auto& [run, ch] : c.pending) start[rankOf[run] + 1]++;
  for (size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
  std::vector<gpu::GpuCharacter>& sorted = out.layerCharacters;
  sorted.resize(c.pending.size());
  for (const auto& [run, ch] : c.pending) {
    gpu::GpuCharacter placed = ch;
    placed.run = firstLayerRun + rankOf[run];
    sorted[start[rankOf[run]]++] = placed;
  }
  for (uint32_t k : order) {
    const ColorScratch::LayerRun& lr = c.runs[k];
    out.runs.push_back({lr.source, baseLayer + lr.layer, lr.font, lr.colorIndex, EffectPass::Fill});
  }
  // Join variants within each run: the runs' characters are contiguous in rank order.
  for (size_t k = 0; k + 1 < start.size(); ++k) {
    const size_t from = k == 0 ? 0 : start[k - 1];
    joinCharacters(sys, std::span(sorted).subspan(from, start[k] - from));
  }
}
}  // namespace

void findColorGlyphs(TextSystem& sys, CachedLayout& entry, const std::vector<std::vector<uint32_t>>& chainIds) {
  entry.colorGlyphs.clear();
  for (uint32_t i = 0; i < entry.layout.glyphs.size(); ++i) {
    const GlyphPlacement& g = entry.layout.glyphs[i];
    if (g.icon) continue;
    const uint32_t font = chainIds[g.chain][g.font];
    SystemFont& f = *sys.fonts[font];
    const std::span<const ColorLayer> layers = f.colors.layersOf(g.glyphId);
    if (layers.empty()) continue;
    entry.colorGlyphs.push_back({i, font, g.glyphId});
    entry.globalGlyphs[i] = emptyGlyph(sys);
    sys.color.ids.clear();
    for (const ColorLayer& l : layers)
      if (!glyphSettled(f.slot.state[l.glyph])) sys.color.ids.push_back(l.glyph);
    if (!sys.color.ids.empty()) requestGlyphs(sys, f.slot, sys.color.ids);
  }
}

void placeColorGlyph(TextSystem& sys, uint32_t ref, gpu::vec2 pen, uint32_t sourceRun) {
  sys.color.placed.push_back({pen, ref, sourceRun});
}

size_t ColorLayersKeyHash::operator()(const ColorLayersKey& k) const {
  uint64_t h = uint64_t(reinterpret_cast<uintptr_t>(k.layout));
  h = hashMix(h, uint64_t(k.sources) << 32 | k.baseLayer);
  return size_t(hashMix(h, k.flags));
}

namespace {

// Per source run of the item, the outline growth of its colour glyphs' effect runs (in em of
// the run's size, as its glyphs are); 0 for runs without colour glyphs or without effect runs.
void sourceSteps(ColorScratch& c, const std::vector<RichRun>& runs, const TextEffects& fx) {
  c.steps.assign(runs.size(), 0);
  if (!effectRuns(fx)) return;
  for (const ColorPlacement& p : c.placed)
    if (c.steps[p.sourceRun] == 0) c.steps[p.sourceRun] = effectSteps(fx.outlineEm / runScale(runs[p.sourceRun]));
}

bool samePlacements(const std::vector<ColorPlacement>& a, const std::vector<ColorPlacement>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const ColorPlacement& p, const ColorPlacement& q) {
    return p.pen.x == q.pen.x && p.pen.y == q.pen.y && p.ref == q.ref && p.sourceRun == q.sourceRun;
  });
}

// The item's colour layers made anew (sys.color.made), and kept in the cache when settled.
const ColorLayers& makeColorLayers(TextSystem& sys, const CachedLayout& cl, const TextEffects& fx,
                                   const ColorLayersKey& key) {
  ColorScratch& c = sys.color;
  ColorLayers& out = c.made;
  out.placed = c.placed;
  out.steps = c.steps;
  out.runs.clear();
  out.effectCharacters.clear();
  out.settled = true;
  if (effectRuns(fx)) makeColorEffects(sys, cl, fx, out);
  makeLayerRuns(sys, cl, key.baseLayer, out);
  out.glyphlets = 0;
  for (const auto* chars : {&out.effectCharacters, &out.layerCharacters})
    for (const gpu::GpuCharacter& ch : *chars) out.glyphlets += sys.tables.entries[ch.glyph].glyphletCount;
  if (!out.settled) return out;  // a layer or grown glyph still waits: made again next frame
  return c.cache[key] = out;
}

// The RichRun of `spec`, made from the item's source run (its transform, colour, pass).
RichRun colorRun(const TextSystem& sys, const std::vector<RichRun>& runs, const ColorRunSpec& spec) {
  RichRun r = runs[spec.source];
  if (spec.pass != EffectPass::Fill) {
    r.pass = spec.pass;
    r.layer = 0;
    r.underPass = true;
    r.hasColor = false;
    return r;
  }
  r.layer = spec.layer;
  if (spec.colorIndex != kForegroundColor) {
    const std::array<float, 4>& color = sys.fonts[spec.font]->colors.palette[spec.colorIndex];
    std::copy(color.begin(), color.end(), r.color);
    r.hasColor = true;
  }
  return r;
}

// Inserts `chars` at `at` of sys.characters, their runs moved by `firstRun`.
void insertCharacters(TextSystem& sys, size_t at, const std::vector<gpu::GpuCharacter>& chars, uint32_t firstRun) {
  sys.characters.insert(sys.characters.begin() + ptrdiff_t(at), chars.begin(), chars.end());
  for (size_t i = at; i < at + chars.size(); ++i) sys.characters[i].run += firstRun;
}

}  // namespace

uint64_t appendColorLayers(TextSystem& sys, const CachedLayout& cl, uint32_t firstRun, std::vector<RichRun>& runs,
                           const TextEffects& fx, size_t insertAt) {
  ColorScratch& c = sys.color;
  if (c.placed.empty()) return 0;
  if (c.cacheGeneration != sys.cacheGeneration) {
    c.cache.clear();  // layouts or glyphs were evicted: keys may name freed layouts, characters freed entries
    c.cacheGeneration = sys.cacheGeneration;
  }
  uint32_t baseLayer = 0;
  for (const RichRun& r : runs) baseLayer = std::max(baseLayer, r.layer + 1);
  sourceSteps(c, runs, fx);
  const bool analytic = sys.pipeline.desc.antiAliasing == AntiAliasing::Analytic;
  const ColorLayersKey key{&cl, uint32_t(runs.size()), baseLayer,
                           uint8_t(uint8_t(hasShadow(fx)) | uint8_t(effectRuns(fx) > 0) << 1 | uint8_t(analytic) << 2)};
  auto it = c.cache.find(key);
  const bool kept = it != c.cache.end() && it->second.steps == c.steps && samePlacements(it->second.placed, c.placed);
  const ColorLayers& made = kept ? it->second : makeColorLayers(sys, cl, fx, key);
  insertCharacters(sys, insertAt, made.effectCharacters, firstRun);
  insertCharacters(sys, sys.characters.size(), made.layerCharacters, firstRun);
  uint32_t layerRuns = 0;
  for (const ColorRunSpec& spec : made.runs) {
    runs.push_back(colorRun(sys, runs, spec));
    layerRuns += spec.pass == EffectPass::Fill;
  }
  sys.stats.colorGlyphs += uint32_t(c.placed.size());
  sys.stats.colorLayerRuns += layerRuns;
  c.placed.clear();
  return made.glyphlets;
}

uint64_t appendPlainColorLayers(TextSystem& sys, const CachedLayout& cl, const float color[4], const TextEffects& fx,
                                float fade, float step, float& layerStep) {
  std::vector<RichRun>& layers = sys.color.layers;
  layers.assign(1, RichRun{});  // the fill run itself: layer 0, the component's colour
  layers[0].slant = fx.slant;   // and its shear, which the layers copy (views.cpp places them again)
  layerStep = 0;
  if (cl.colorGlyphs.empty()) return 0;
  const size_t fillFirst = sys.characters.size() - cl.layout.glyphs.size();
  const size_t itemFirst = sys.characters.size() - (1 + effectRuns(fx)) * cl.layout.glyphs.size();
  for (uint32_t r = 0; r < cl.colorGlyphs.size(); ++r)
    placeColorGlyph(sys, r, sys.characters[fillFirst + cl.colorGlyphs[r].glyph].pen, 0);
  const uint32_t fillRun = uint32_t(sys.runs.size() - 1);
  const uint64_t glyphlets = appendColorLayers(sys, cl, fillRun, layers, fx, itemFirst);
  layerStep = richLayerStep(layers, step);
  for (size_t k = 1; k < layers.size(); ++k) {
    // A shadow or outline run over the component's run of that pass (its colour, offset, slice).
    gpu::GpuRun run = sys.runs[fillRun - passesAfter(fx, layers[k].pass)];
    applyRichRun(run, layers[k], color, fade, sys.linearColor, layerStep);
    sys.runs.push_back(run);
  }
  return glyphlets;
}

}  // namespace meshtext
