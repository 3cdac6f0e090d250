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

// The fonts a layout's glyphs can come from (its font and the fallbacks), with their slots.
void runFonts(TextSystem& sys, const CachedLayout& cl, float sizePx) {
  Darkening& d = sys.darkening;
  d.runFonts.clear();
  d.runSlots.clear();
  d.runFonts.push_back(cl.font.index);
  for (FontId fb : sys.fonts[cl.font.index]->fallbacks)
    if (fb.valid() && fb.index < sys.fonts.size()) d.runFonts.push_back(fb.index);
  for (uint32_t f : d.runFonts) d.runSlots.push_back(darkenedSlot(sys, f, sizePx));
}

// Which of the run's fonts holds a global glyph index (layouts name only those fonts' glyphs).
size_t fontOfGlyph(const TextSystem& sys, uint32_t global) {
  const Darkening& d = sys.darkening;
  for (size_t k = 0; k < d.runFonts.size(); ++k) {
    const FontSlot& s = sys.fonts[d.runFonts[k]]->slot;
    if (global >= s.base && global - s.base < s.state.size()) return k;
  }
  return d.runFonts.size();
}

}  // namespace

void setStemDarkening(TextSystem& sys, bool on) { sys.darkening.on = on; }
bool stemDarkening(const TextSystem& sys) { return sys.darkening.on; }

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
  Darkening& d = sys.darkening;
  runFonts(sys, cl, sizePx);
  // Build what is new, one batch per darkened slot (buildGlyphs shows .notdef for failures).
  for (size_t k = 0; k < d.runFonts.size(); ++k) {
    FontSlot* dark = d.runSlots[k];
    if (!dark) continue;
    const uint32_t base = sys.fonts[d.runFonts[k]]->slot.base;
    d.pending.clear();
    for (uint32_t g : cl.globalGlyphs)
      if (fontOfGlyph(sys, g) == k && !glyphSettled(dark->state[g - base])) d.pending.push_back(g - base);
    if (!d.pending.empty()) requestGlyphs(sys, *dark, d.pending);
  }
  uint64_t glyphlets = 0;
  for (size_t i = 0; i < glyphs.size(); ++i) {
    uint32_t global = cl.globalGlyphs[i];
    const size_t k = fontOfGlyph(sys, global);
    if (k < d.runFonts.size() && d.runSlots[k])
      global = d.runSlots[k]->base + (global - sys.fonts[d.runFonts[k]]->slot.base);
    sys.characters.push_back({{float(glyphs[i].x), float(glyphs[i].y)}, global, run});
  }
  // The darkened glyphs overlap as the plain ones do: their variants, found per frame (cached).
  joinRunCharacters(sys, first);
  for (size_t i = first; i < sys.characters.size(); ++i)
    glyphlets += sys.tables.entries[sys.characters[i].glyph].glyphletCount;
  return glyphlets;
}

}  // namespace meshtext
