// Text effects in the text system (meshtext/text_effects.h, docs/DESIGN.md §2 "Text effects"):
// outline, hard shadow, faux bold and slant, each drawn from the outlines in the frame's one
// draw as runs of their own before the component's fill run.
//
// Grown glyphs. An outline of width w is the glyph grown by w (every edge moved out by w:
// emboldenOutline by 2 w, glyph/embolden.cpp), a filled shape, not a ring; faux bold grows the
// fill by its strength, and an outline of bold text grows by both. Grown glyphs are the
// entries of a slot per (font, growth in 1/256 em steps), built on first use like darkened
// slots (darkening.cpp), through the glyph budget.
//
// Drawing the outline under the fill:
//
//   opaque fill: the grown glyph            translucent fill: the ring
//   +-----------+                           +-----------+
//   |  +-----+  |   the fill covers the     |  +     +  |   grown minus fill (and minus the
//   |  |fill |  |   grown glyph's middle,   |   ring    |   neighbours' fills and the next
//   |  +-----+  |   so no seam opens at     |  +     +  |   grown glyphs), so no pixel is
//   +-----------+   the fill's edge         +-----------+   covered by two runs' interiors
//
// With an opaque fill the outline run draws the grown glyphs (with join variants where they
// overlap, as any run): at the fill's edge pixels the fill is blended over a fully covered
// outline, as a coverage-exact renderer would show them. With a translucent fill the grown
// glyph under it would show through (blended twice), so the outline run draws each grown
// glyph minus the fill glyphs of the 4 characters either side and minus the grown glyphs of
// the next 4 (glyphDifference, FillRule::Positive): the rings are disjoint, disjoint from the
// fill, and with it fill the grown union. At a pixel on the fill's edge the two runs are then
// blended one over the other (fill over ring), which lets through (1 - fill) * ring of the
// background more than the union would: the seam of compositing two coverages, measured in
// docs/PERFORMANCE.md ("Text effects").
//
// The shadow is a run of the same glyphs (the grown ones when outlined) moved by its offset in
// the run transform, its blur in the run (GpuRun::blurSigma: quads whose fragments compute the
// blurred coverage, in every anti-aliasing mode); slant is a shear in every run's transform.
#include <algorithm>
#include <cstring>

#include "effects.h"
#include "text_system_state.h"

namespace meshtext {

namespace {

// The slot of a system font grown by `steps`, made on first use.
FontSlot& grownSlot(TextSystem& sys, uint32_t font, uint32_t steps) {
  const uint64_t key = uint64_t(font) << 32 | steps;
  auto it = sys.effects.slots.find(key);
  if (it == sys.effects.slots.end()) {
    const FontSlot& plain = sys.fonts[font]->slot;
    FontSlot slot = addFont(sys.tables, plain.font);
    slot.darken = 2.0 * steps * kEffectStepEm * plain.font.unitsPerEm;
    it = sys.effects.slots.emplace(key, std::move(slot)).first;
  }
  return it->second;
}

// The system font of the glyph's font chain (the layout's font, or for rich text its span's
// chain; then their fallbacks) that holds global glyph index `global`, and the glyph's id in it.
bool chainFont(const TextSystem& sys, const CachedLayout& cl, const GlyphPlacement& g, uint32_t global, uint32_t& font,
               uint32_t& id) {
  const uint32_t first = cl.rich && g.chain < cl.chainFonts.size() ? cl.chainFonts[g.chain] : cl.font.index;
  const SystemFont& main = *sys.fonts[first];
  for (size_t k = 0; k <= main.fallbacks.size(); ++k) {
    const uint32_t f = k == 0 ? first : main.fallbacks[k - 1].index;
    if (k > 0 && (!main.fallbacks[k - 1].valid() || f >= sys.fonts.size())) continue;
    const FontSlot& s = sys.fonts[f]->slot;
    if (slotHolds(s, global)) {
      font = f, id = global - s.base;
      return true;
    }
  }
  return false;
}

// A glyph's pen in its run's space: layout em over the glyph's scale (1 but in rich text,
// whose runs are in em of their own size, span_runs.cpp).
gpu::vec2 penOf(const GlyphPlacement& g) { return {float(g.x / g.scale), float(g.y / g.scale)}; }

// The layout's glyphs [first, first + count) as characters of run 0 from slots grown by
// `steps` (0: the font's own glyphs), their glyphs asked for (built within the budget), and
// per character whether its glyph is settled (built, or failed and showing .notdef).
void grownCharacters(TextSystem& sys, const CachedLayout& cl, uint32_t first, uint32_t count, uint32_t steps,
                     std::vector<gpu::GpuCharacter>& out, std::vector<uint8_t>& ready) {
  out.clear();
  ready.clear();
  for (uint32_t i = first; i < first + count; ++i) {
    const GlyphPlacement& g = cl.layout.glyphs[i];
    uint32_t global = cl.globalGlyphs[i], font = 0, id = 0;
    bool ok = true;
    if (chainFont(sys, cl, g, global, font, id)) {
      FontSlot& slot = steps ? grownSlot(sys, font, steps) : sys.fonts[font]->slot;
      if (steps) requestGlyphs(sys, slot, std::span(&id, 1));
      global = slot.base + id;
      ok = glyphSettled(slot.state[id]);
    }
    out.push_back({penOf(g), global, 0});
    ready.push_back(ok);
  }
}

bool hasInk(const gpu::GpuGlyphEntry& e) { return e.glyphletCount != 0 && e.bounds.z > e.bounds.x; }

// Operand `o` of glyph entry `a`: their bounds overlap with some area.
bool reaches(const GlyphTables& t, const gpu::GpuGlyphEntry& a, const GlyphOperand& o) {
  const gpu::GpuGlyphEntry& b = t.entries[o.glyph];
  return hasInk(b) && o.offset.x + o.scale * b.bounds.x < a.bounds.z &&
         o.offset.x + o.scale * b.bounds.z > a.bounds.x && o.offset.y + o.scale * b.bounds.y < a.bounds.w &&
         o.offset.y + o.scale * b.bounds.w > a.bounds.y;
}

// Character c placed in character a's glyph-local units.
GlyphOperand operandOf(const gpu::GpuGlyphEntry& a, const gpu::GpuCharacter& ca, const gpu::GpuCharacter& c,
                       const GlyphTables& t) {
  return {c.glyph,
          {(c.pen.x - ca.pen.x) / a.invUnitsPerEm, (c.pen.y - ca.pen.y) / a.invUnitsPerEm},
          t.entries[c.glyph].invUnitsPerEm / a.invUnitsPerEm};
}

template <class T>
void appendBits(std::string& key, const T& v) {
  key.append(reinterpret_cast<const char*>(&v), sizeof(v));
}

constexpr size_t kRingReach = MT_ANALYTIC_NEIGHBOURS;  // characters either side a ring is cut by

// The ring of character i: grown[i] minus the fills of characters i - 4 .. i + 4 and the grown
// glyphs of i + 1 .. i + 4 that reach it (cached); grown[i] itself where a glyph it depends on
// is not settled yet (waiting for the budget: drawn uncut for those frames, not cached).
uint32_t ringGlyph(TextSystem& sys, size_t i) {
  EffectState& fx = sys.effects;
  const gpu::GpuCharacter& gi = fx.grown[i];
  const gpu::GpuGlyphEntry a = sys.tables.entries[gi.glyph];
  if (!hasInk(a)) return gi.glyph;
  GlyphOperand minus[3 * kRingReach + 1];
  uint32_t count = 0;
  const size_t lo = i >= kRingReach ? i - kRingReach : 0, hi = std::min(fx.grown.size(), i + kRingReach + 1);
  bool ready = fx.grownReady[i];
  for (size_t j = lo; j < hi; ++j) {
    const GlyphOperand f = operandOf(a, gi, fx.fill[j], sys.tables);
    if (reaches(sys.tables, a, f)) minus[count++] = f, ready &= fx.fillReady[j];
    if (j <= i) continue;
    const GlyphOperand g = operandOf(a, gi, fx.grown[j], sys.tables);
    if (reaches(sys.tables, a, g)) minus[count++] = g, ready &= fx.grownReady[j];
  }
  if (!ready || count == 0) return gi.glyph;
  std::string& key = fx.rings.key;
  key.clear();
  appendBits(key, gi.glyph);
  for (uint32_t k = 0; k < count; ++k) {
    appendBits(key, minus[k].glyph);
    appendBits(key, minus[k].offset);
    appendBits(key, minus[k].scale);
  }
  auto it = fx.rings.byKey.find(key);
  if (it != fx.rings.byKey.end()) return it->second;
  bool overlapped = false;
  Expected<GlyphletMesh> ring = glyphDifference(sys.tables, gi.glyph, {minus, count}, overlapped);
  uint32_t index = gi.glyph;
  if (!ring) {
    fx.rings.failed++;  // the grown glyph: blended twice under a translucent fill, never lost
  } else if (overlapped) {
    index = uint32_t(sys.tables.entries.size());
    sys.tables.entries.push_back(appendGlyphData(sys.tables, *ring, 1.0 / double(a.invUnitsPerEm)));
    fx.rings.built++;
  }
  fx.rings.byKey.emplace(key, index);
  return index;
}

// Appends `chars` as a run's characters, with join variants (analytic pipelines; any pipeline
// with `always`); with `breaks` (offsets, ascending) each piece between them joined on its own.
void appendJoined(TextSystem& sys, const std::vector<gpu::GpuCharacter>& chars, bool always = false,
                  std::span<const uint32_t> breaks = {}) {
  size_t from = 0;
  for (size_t k = 0; k <= breaks.size(); ++k) {
    const size_t to = k < breaks.size() ? breaks[k] : chars.size(), start = sys.characters.size();
    sys.characters.insert(sys.characters.end(), chars.begin() + from, chars.begin() + to);
    joinRunCharacters(sys, start, always);
    from = to;
  }
}

}  // namespace

uint32_t grownGlyph(TextSystem& sys, uint32_t font, uint32_t id, uint32_t steps, bool* ready) {
  FontSlot& slot = steps == 0 ? sys.fonts[font]->slot : grownSlot(sys, font, steps);
  if (steps != 0 && !glyphSettled(slot.state[id])) requestGlyphs(sys, slot, std::span(&id, 1));
  if (ready) *ready = glyphSettled(slot.state[id]);
  return slot.base + id;
}

RunStyle runStyle(const TextEffects& fx, float fillAlpha) {
  RunStyle s;
  s.boldSteps = effectSteps(fx.boldEm);
  s.outlineSteps = effectSteps(fx.outlineEm);
  s.shadow = hasShadow(fx);
  s.softShadow = s.shadow && fx.shadowBlurPx > 0;
  s.ringOutline = s.outlineSteps > 0 && fillAlpha < 1;
  return s;
}

size_t EffectKeyHash::operator()(const EffectKey& k) const {
  uint64_t h = uint64_t(reinterpret_cast<uintptr_t>(k.layout));
  for (uint64_t v :
       {uint64_t(k.first) << 32 | k.count, uint64_t(k.boldSteps) << 32 | k.outlineSteps, uint64_t(k.flags)})
    h = hashMix(h, v);
  return size_t(h);
}

namespace {

// The characters of a range drawn before (EffectState::runs): the layout's pens, the stored glyphs.
uint64_t appendCachedCharacters(TextSystem& sys, const CachedLayout& cl, const EffectKey& key, const EffectGlyphs& e,
                                uint32_t firstRun) {
  for (size_t b = 0; b * key.count < e.glyphs.size(); ++b)
    for (uint32_t i = 0; i < key.count; ++i) {
      const GlyphPlacement& g = cl.layout.glyphs[key.first + i];
      sys.characters.push_back({penOf(g), e.glyphs[b * key.count + i], firstRun + uint32_t(b)});
    }
  return e.glyphlets;
}

bool allSettled(const std::vector<uint8_t>& ready) {
  return std::all_of(ready.begin(), ready.end(), [](uint8_t r) { return r != 0; });
}

}  // namespace

uint64_t appendEffectCharacters(TextSystem& sys, const CachedLayout& cl, uint32_t first, uint32_t count,
                                const RunStyle& style, uint32_t firstRun, std::span<const uint32_t> fillBreaks) {
  EffectState& fx = sys.effects;
  if (fx.runsGeneration != sys.cacheGeneration) {
    fx.runs.clear();  // layouts were evicted: keys may name freed ones
    fx.runsGeneration = sys.cacheGeneration;
  }
  const EffectKey key{
      &cl,
      first,
      count,
      style.boldSteps,
      style.outlineSteps,
      uint8_t(uint8_t(style.shadow) | uint8_t(style.ringOutline) << 1 | uint8_t(style.softShadow) << 2)};
  if (auto it = fx.runs.find(key); it != fx.runs.end())
    return appendCachedCharacters(sys, cl, key, it->second, firstRun);
  const size_t begin = sys.characters.size();
  grownCharacters(sys, cl, first, count, style.boldSteps, fx.fill, fx.fillReady);
  if (style.outlineSteps)
    grownCharacters(sys, cl, first, count, style.boldSteps + style.outlineSteps, fx.grown, fx.grownReady);
  // Blocks in the order they are made (fill, outline, shadow), reversed below into draw order.
  appendJoined(sys, fx.fill, false, fillBreaks);
  size_t blocks = 1;
  if (style.outlineSteps) {
    if (style.ringOutline) {
      for (size_t i = 0; i < fx.grown.size(); ++i) sys.characters.push_back({fx.grown[i].pen, ringGlyph(sys, i), 0});
    } else {
      appendJoined(sys, fx.grown);
    }
    blocks++;
  }
  if (style.shadow) {
    // The shadow of the outlined shape is the grown union: the outline block when it holds
    // the grown glyphs (joined, on analytic pipelines), else the grown (or the fill's) glyphs
    // joined again. A blurred shadow is joined on every pipeline: its fragments sum the run's
    // glyphs (docs/DESIGN.md §2 "Soft shadow"), which must then be disjoint.
    const bool analytic = sys.pipeline.desc.antiAliasing == AntiAliasing::Analytic;
    if (style.outlineSteps && !style.ringOutline && (analytic || !style.softShadow)) {
      const size_t from = begin + count;
      sys.characters.insert(sys.characters.end(), sys.characters.begin() + from, sys.characters.begin() + from + count);
    } else {
      appendJoined(sys, style.outlineSteps ? fx.grown : fx.fill, style.softShadow);
    }
    blocks++;
  }
  // [fill][outline][shadow] -> [shadow][outline][fill]: swap the first and last blocks.
  if (blocks > 1)
    std::swap_ranges(sys.characters.begin() + begin, sys.characters.begin() + begin + count,
                     sys.characters.begin() + begin + (blocks - 1) * count);
  uint64_t glyphlets = 0;
  for (size_t b = 0; b < blocks; ++b)
    for (size_t i = begin + b * count; i < begin + (b + 1) * count; ++i) {
      sys.characters[i].run = firstRun + uint32_t(b);
      glyphlets += sys.tables.entries[sys.characters[i].glyph].glyphletCount;
    }
  if (allSettled(fx.fillReady) && (!style.outlineSteps || allSettled(fx.grownReady))) {
    EffectGlyphs& e = fx.runs[key];
    e.glyphlets = glyphlets;
    for (size_t i = begin; i < sys.characters.size(); ++i) e.glyphs.push_back(sys.characters[i].glyph);
  }
  return glyphlets;
}

gpu::GpuRun effectRun(const gpu::GpuRun& fill, const TextEffects& fx, EffectPass pass, float fade, bool linear) {
  gpu::GpuRun run = fill;
  // Run space is em, y up: x' = x + slant y (+ the shadow's offset, y down as seen).
  glm::mat4 local(1.0f);
  local[1][0] = fx.slant;
  if (pass == EffectPass::Shadow) local[3] = glm::vec4(fx.shadowOffsetEm[0], -fx.shadowOffsetEm[1], 0, 1);
  glm::mat4 m;
  std::memcpy(&m[0][0], fill.transform.m, sizeof(run.transform.m));
  m = m * local;
  std::memcpy(run.transform.m, &m[0][0], sizeof(run.transform.m));
  if (pass == EffectPass::Outline) run.color = premultipliedColor(fx.outlineColor, fade, linear);
  if (pass == EffectPass::Shadow) {
    run.color = premultipliedColor(fx.shadowColor, fade, linear);
    run.blurSigma = fx.shadowBlurPx / 2;  // CSS: the blur radius is twice the standard deviation
  }
  return run;
}

EffectPass passOfRun(const TextEffects& fx, uint32_t k) {
  if (hasShadow(fx) && k-- == 0) return EffectPass::Shadow;
  if (hasOutline(fx) && k-- == 0) return EffectPass::Outline;
  return EffectPass::Fill;
}

uint32_t passesAfter(const TextEffects& fx, EffectPass pass) {
  return pass == EffectPass::Shadow ? 1 + uint32_t(hasOutline(fx)) : pass == EffectPass::Outline ? 1 : 0;
}

gpu::GpuRun passRun(const gpu::GpuRun& fill, const TextEffects& fx, EffectPass pass, float fade, bool linear,
                    float fartherStep) {
  gpu::GpuRun run = effectRun(fill, fx, pass, fade, linear);
  run.depth += float(passesAfter(fx, pass)) * fartherStep;
  return run;
}

gpu::GpuRun labelPassRun(const TextSystem& sys, const LabelItem& label, EffectPass pass, float fade,
                         const gpu::GpuRun& fill) {
  return passRun(fill, label.effects, pass, fade, sys.linearColor, sys.depth.nearer(sys.depth.bias / 4));
}

namespace {
// The run transform shears about the first baseline; moving each pen by -slant * pen.y makes
// every glyph lean about its own baseline instead (x = pen.x + local.x + slant * local.y), so
// the lines of a paragraph keep their places.
void slantPens(TextSystem& sys, size_t first, float slant) {
  if (slant == 0) return;
  for (size_t i = first; i < sys.characters.size(); ++i) sys.characters[i].pen.x -= slant * sys.characters[i].pen.y;
}
}  // namespace

uint64_t appendComponentRuns(TextSystem& sys, const CachedLayout& cl, const TextEffects& fx, const gpu::GpuRun& fill,
                             float fade, float darkenSizePx, float fartherStep) {
  const uint32_t firstRun = uint32_t(sys.runs.size());
  const size_t firstCharacter = sys.characters.size();
  if (!needsEffectPath(fx)) {
    const uint64_t glyphlets = appendRunCharacters(sys, cl, darkenSizePx, firstRun);
    sys.runs.push_back(effectRun(fill, fx, EffectPass::Fill, fade, sys.linearColor));
    slantPens(sys, firstCharacter, fx.slant);
    return glyphlets;
  }
  const RunStyle style = runStyle(fx, fill.color.w);
  const uint64_t glyphlets = appendEffectCharacters(sys, cl, 0, uint32_t(cl.layout.glyphs.size()), style, firstRun);
  for (EffectPass pass : {EffectPass::Shadow, EffectPass::Outline, EffectPass::Fill}) {
    if ((pass == EffectPass::Shadow && !style.shadow) || (pass == EffectPass::Outline && !style.outlineSteps)) continue;
    sys.runs.push_back(passRun(fill, fx, pass, fade, sys.linearColor, fartherStep));
  }
  slantPens(sys, firstCharacter, fx.slant);
  return glyphlets;
}

}  // namespace meshtext
