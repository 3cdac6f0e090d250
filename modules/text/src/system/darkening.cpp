// Stem darkening in the text system (meshtext/text_system.h, docs/DESIGN.md §2): runs drawn at
// a known pixel size get the glyphs of a darkened slot of their font and size, which are
// FreeType's darkening amount emboldened (glyph/embolden.cpp) and built on first use.
#include "text_system_state.h"

namespace meshtext {

namespace {

double stemOf(TextSystem& sys, uint32_t font) {
  Darkening& d = sys.darkening;
  if (d.stems.size() < sys.fonts.size()) d.stems.resize(sys.fonts.size(), -1);
  if (d.stems[font] < 0) d.stems[font] = fontStemWidth(sys.fonts[font]->slot.font).units;
  return d.stems[font];
}

// The darkened slot of a system font at `sizePx`, made on first use; null where that size gets
// no darkening.
FontSlot* darkenedSlot(TextSystem& sys, uint32_t font, float sizePx) {
  const FontSlot& plain = sys.fonts[font]->slot;
  const double stem = stemOf(sys, font);
  const uint32_t ppem = darkeningPpem(sizePx, stem, plain.font.unitsPerEm);
  if (ppem == 0) return nullptr;
  const uint64_t key = uint64_t(font) << 32 | ppem;
  auto it = sys.darkening.slots.find(key);
  if (it == sys.darkening.slots.end())
    it = sys.darkening.slots.emplace(key, addDarkenedFont(sys.tables, plain, stem, ppem)).first;
  return &it->second;
}

// The fonts a layout's glyphs can come from (its font and the fallbacks), with their slots:
// sys.darkening.runFonts in chain order, so that their glyphs are requested in that order.
void runFonts(TextSystem& sys, const CachedLayout& cl, float sizePx) {
  Darkening& d = sys.darkening;
  d.runFonts.clear();
  d.runSlots.clear();
  d.runFonts.push_back(cl.font.index);
  for (FontId fb : sys.fonts[cl.font.index]->fallbacks)
    if (fb.valid() && fb.index < sys.fonts.size()) d.runFonts.push_back(fb.index);
  for (uint32_t f : d.runFonts) d.runSlots.push_back(darkenedSlot(sys, f, sizePx));
}

// Which of the run's fonts holds a global glyph index, a system font added to them (with its
// darkened slot at sizePx) when none does; runFonts.size() for a glyph of no system font (a
// decoration's square, an icon's shapes).
size_t runFontOf(TextSystem& sys, uint32_t global, float sizePx) {
  Darkening& d = sys.darkening;
  for (size_t k = 0; k < d.runFonts.size(); ++k)
    if (slotHolds(sys.fonts[d.runFonts[k]]->slot, global)) return k;
  for (uint32_t f = 0; f < sys.fonts.size(); ++f)
    if (slotHolds(sys.fonts[f]->slot, global)) {
      d.runFonts.push_back(f);
      d.runSlots.push_back(darkenedSlot(sys, f, sizePx));
      return d.runFonts.size() - 1;
    }
  return d.runFonts.size();
}

// darkenRunCharacters with the run's fonts as they are in sys.darkening (runFonts, or none).
void darkenSeeded(TextSystem& sys, size_t first, float sizePx) {
  Darkening& d = sys.darkening;
  for (size_t i = first; i < sys.characters.size(); ++i) {
    uint32_t& glyph = sys.characters[i].glyph;
    const size_t k = runFontOf(sys, glyph, sizePx);
    if (k < d.runFonts.size() && d.runSlots[k])
      glyph = d.runSlots[k]->base + (glyph - sys.fonts[d.runFonts[k]]->slot.base);
  }
  // Build what is new, one batch per darkened slot (buildGlyphs shows .notdef for failures).
  for (FontSlot* dark : d.runSlots) {
    if (!dark) continue;
    d.pending.clear();
    for (size_t i = first; i < sys.characters.size(); ++i) {
      const uint32_t g = sys.characters[i].glyph;
      if (slotHolds(*dark, g) && !glyphSettled(dark->state[g - dark->base])) d.pending.push_back(g - dark->base);
    }
    if (!d.pending.empty()) requestGlyphs(sys, *dark, d.pending);
  }
  // The darkened glyphs overlap as the plain ones do: their variants, found per frame (cached).
  joinRunCharacters(sys, first);
}

}  // namespace

void setStemDarkening(TextSystem& sys, bool on) { sys.darkening.on = on; }
bool stemDarkening(const TextSystem& sys) { return sys.darkening.on; }

void darkenRunCharacters(TextSystem& sys, size_t first, float sizePx) {
  if (!sys.darkening.on || !(sizePx > 0)) return joinRunCharacters(sys, first);
  sys.darkening.runFonts.clear();
  sys.darkening.runSlots.clear();
  darkenSeeded(sys, first, sizePx);
}

uint64_t appendRunCharacters(TextSystem& sys, const CachedLayout& cl, float sizePx, uint32_t run) {
  const auto& glyphs = cl.layout.glyphs;
  if (!sys.darkening.on || !(sizePx > 0) || glyphs.empty()) {
    const std::vector<uint32_t>& ids = cl.joinedGlyphs.empty() ? cl.globalGlyphs : cl.joinedGlyphs;
    uint64_t glyphlets = 0;  // a layout with glyphs that waited: what its glyphs launch now
    for (size_t i = 0; i < glyphs.size(); ++i) {
      sys.characters.push_back({{float(glyphs[i].x), float(glyphs[i].y)}, ids[i], run});
      if (!cl.complete) glyphlets += sys.tables.entries[ids[i]].glyphletCount;
    }
    return cl.complete ? cl.glyphlets : glyphlets;
  }
  const size_t first = sys.characters.size();
  for (size_t i = 0; i < glyphs.size(); ++i)
    sys.characters.push_back({{float(glyphs[i].x), float(glyphs[i].y)}, cl.globalGlyphs[i], run});
  runFonts(sys, cl, sizePx);
  darkenSeeded(sys, first, sizePx);
  uint64_t glyphlets = 0;
  for (size_t i = first; i < sys.characters.size(); ++i)
    glyphlets += sys.tables.entries[sys.characters[i].glyph].glyphletCount;
  return glyphlets;
}

}  // namespace meshtext
