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
void appendColorEffects(TextSystem& sys, const CachedLayout& cl, uint32_t firstRun, std::vector<RichRun>& runs,
                        const TextEffects& fx) {
  ColorScratch& c = sys.color;
  const uint32_t sources = uint32_t(runs.size());
  for (uint32_t source = 0; source < sources; ++source) {
    if (std::none_of(c.placed.begin(), c.placed.end(), [&](const ColorPlacement& p) { return p.sourceRun == source; }))
      continue;
    const uint32_t steps = effectSteps(fx.outlineEm / runScale(runs[source]));
    for (EffectPass pass : {EffectPass::Shadow, EffectPass::Outline}) {
      if ((pass == EffectPass::Shadow && !hasShadow(fx)) || (pass == EffectPass::Outline && steps == 0)) continue;
      RichRun r = runs[source];
      r.pass = pass;
      r.layer = 0;
      r.underPass = true;
      r.hasColor = false;
      const uint32_t run = firstRun + uint32_t(runs.size());
      runs.push_back(r);
      const size_t start = sys.characters.size();
      for (const ColorPlacement& p : c.placed) {
        if (p.sourceRun != source) continue;
        const ColorGlyphRef& ref = cl.colorGlyphs[p.ref];
        for (const ColorLayer& l : sys.fonts[ref.font]->colors.layersOf(ref.id))
          sys.characters.push_back({p.pen, grownGlyph(sys, ref.font, l.glyph, steps), run});
      }
      joinRunCharacters(sys, start);
    }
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
      if (f.slot.state[l.glyph] == kGlyphNotBuilt || f.slot.state[l.glyph] == kGlyphWaiting)
        sys.color.ids.push_back(l.glyph);
    if (!sys.color.ids.empty()) requestGlyphs(sys, f.slot, sys.color.ids);
  }
}

void placeColorGlyph(TextSystem& sys, uint32_t ref, gpu::vec2 pen, uint32_t sourceRun) {
  sys.color.placed.push_back({pen, ref, sourceRun});
}

uint64_t appendColorLayers(TextSystem& sys, const CachedLayout& cl, uint32_t firstRun, std::vector<RichRun>& runs,
                           const TextEffects& fx, size_t insertAt) {
  ColorScratch& c = sys.color;
  if (c.placed.empty()) return 0;
  c.runs.clear();
  c.pending.clear();
  uint32_t baseLayer = 0;
  for (const RichRun& r : runs) baseLayer = std::max(baseLayer, r.layer + 1);
  const size_t effectCharacters = sys.characters.size();
  if (effectRuns(fx)) {
    appendColorEffects(sys, cl, firstRun, runs, fx);
    std::rotate(sys.characters.begin() + insertAt, sys.characters.begin() + effectCharacters, sys.characters.end());
  }
  for (const ColorPlacement& p : c.placed) {
    const ColorGlyphRef& ref = cl.colorGlyphs[p.ref];
    const SystemFont& f = *sys.fonts[ref.font];
    const std::span<const ColorLayer> layers = f.colors.layersOf(ref.id);
    for (uint32_t k = 0; k < layers.size(); ++k) {
      const uint32_t run = layerRun(c, k, layers[k].colorIndex, p.sourceRun, ref.font);
      c.pending.push_back({run, {p.pen, f.slot.base + layers[k].glyph, 0}});
    }
  }
  // Runs in layer order (then first use; an insertion sort, stable, of a handful of runs), and
  // the characters grouped by run in that order (counting sort). Scratch reused: no allocation
  // once warm.
  std::vector<uint32_t>& order = c.order;
  std::vector<uint32_t>& start = c.rank;  // per rank: where its characters begin in c.sorted
  order.clear();
  for (uint32_t k = 0; k < c.runs.size(); ++k) {
    order.push_back(k);
    for (size_t j = order.size() - 1; j > 0 && c.runs[order[j - 1]].layer > c.runs[k].layer; --j)
      std::swap(order[j - 1], order[j]);
  }
  const uint32_t firstLayerRun = firstRun + uint32_t(runs.size());
  std::vector<uint32_t>& rankOf = c.rankOf;  // per layer run: its place in `order`
  rankOf.assign(c.runs.size(), 0);
  for (uint32_t k = 0; k < order.size(); ++k) rankOf[order[k]] = k;
  start.assign(c.runs.size() + 1, 0);
  for (const auto& [run, ch] : c.pending) start[rankOf[run] + 1]++;
  for (size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
  c.sorted.resize(c.pending.size());
  for (const auto& [run, ch] : c.pending) {
    gpu::GpuCharacter placed = ch;
    placed.run = firstLayerRun + rankOf[run];
    c.sorted[start[rankOf[run]]++] = placed;
  }
  for (uint32_t k : order) {
    const ColorScratch::LayerRun& lr = c.runs[k];
    RichRun r = runs[lr.source];
    r.layer = baseLayer + lr.layer;
    if (lr.colorIndex != kForegroundColor) {
      const std::array<float, 4>& color = sys.fonts[lr.font]->colors.palette[lr.colorIndex];
      std::copy(color.begin(), color.end(), r.color);
      r.hasColor = true;
    }
    runs.push_back(r);
  }
  uint64_t glyphlets = 0;
  size_t runStart = sys.characters.size();
  for (size_t i = 0; i < c.sorted.size(); ++i) {
    if (i > 0 && c.sorted[i].run != c.sorted[i - 1].run) {
      joinRunCharacters(sys, runStart);
      runStart = sys.characters.size();
    }
    sys.characters.push_back(c.sorted[i]);
  }
  joinRunCharacters(sys, runStart);
  const size_t effectCount = sys.characters.size() - effectCharacters - c.sorted.size();
  for (size_t i = insertAt; i < insertAt + effectCount; ++i)
    glyphlets += sys.tables.entries[sys.characters[i].glyph].glyphletCount;
  for (size_t i = sys.characters.size() - c.sorted.size(); i < sys.characters.size(); ++i)
    glyphlets += sys.tables.entries[sys.characters[i].glyph].glyphletCount;
  sys.stats.colorGlyphs += uint32_t(c.placed.size());
  sys.stats.colorLayerRuns += uint32_t(c.runs.size());
  c.placed.clear();
  return glyphlets;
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
