// Glyphs built on first use: a font's entries go into the tables empty, and each glyph is
// loaded, resolved, triangulated and split into glyphlets the first time it is asked for.
// Darkened slots are the same font's glyphs again, emboldened before they are built.
#include <algorithm>
#include <cassert>
#include <cmath>

#include "meshtext/glyph_tables.h"

namespace meshtext {

bool hasGlyphBuilder() { return MESHTEXT_GLYPH_BUILDER != 0; }

FontSlot addFont(GlyphTables& tables, Font font) {
  FontSlot slot;
  slot.base = appendFont(tables, {}, font.glyphCount, font.unitsPerEm);
  slot.state.assign(font.glyphCount, 0);
  slot.options.tolerance = curveToleranceUnits(font.unitsPerEm);
  slot.font = std::move(font);
  return slot;
}

uint32_t darkeningPpem(double pixelsPerEm, double stemWidthUnits, double unitsPerEm) {
  if (!(pixelsPerEm > 0 && unitsPerEm > 0) || !std::isfinite(pixelsPerEm)) return 0;
  const double ppem = std::max(1.0, std::round(pixelsPerEm));
  if (ppem > 1e6 || stemDarkeningAmount(stemWidthUnits, unitsPerEm, ppem) <= 0) return 0;
  return uint32_t(ppem);
}

FontSlot addDarkenedFont(GlyphTables& tables, const FontSlot& font, double stemWidthUnits, uint32_t ppem) {
  assert(ppem > 0);
  FontSlot slot = addFont(tables, font.font);
  slot.darken = stemDarkeningAmount(stemWidthUnits, font.font.unitsPerEm, ppem);
  return slot;
}

Expected<GlyphletMesh> buildSlotGlyph(const Font& font, const MeshOptions& options, double darken, uint32_t id) {
  Expected<GlyphOutline> outline = loadGlyphOutline(font, id);
  if (!outline) return Error{outline.error()};
  if (darken != 0) outline->outline = emboldenOutline(outline->outline, darken, darken);
  Expected<GlyphMesh> mesh = buildGlyphMesh(outline->outline, options);
  if (!mesh) {
    const std::string darkened = darken != 0 ? " darkened by " + std::to_string(darken) + " units" : "";
    return Error{font.name + ": glyph " + std::to_string(id) + darkened + ": " + mesh.error()};
  }
  return buildGlyphlets(*mesh);
}

bool installGlyph(GlyphTables& tables, FontSlot& slot, uint32_t id, const Expected<GlyphletMesh>& glyph,
                  std::vector<GlyphBuildError>* errors) {
  if (id >= slot.state.size() || slot.state[id] == 1 || slot.state[id] == 2) return false;
  if (glyph) {
    setGlyphEntry(tables, slot.base + id, appendGlyphData(tables, glyph.value(), slot.font.unitsPerEm));
    slot.state[id] = 1;
    return true;
  }
  slot.state[id] = 2;
  if (errors) errors->push_back({id, glyph.error()});
  if (id != 0 && hasGlyphBuilder()) {
    // The visible fallback: the font's .notdef (glyph 0) in this glyph's place. Without the
    // builder a glyph that is not baked draws nothing (its entry stays empty).
    if (slot.state[0] != 1 && slot.state[0] != 2)
      installGlyph(tables, slot, 0, buildSlotGlyph(slot.font, slot.options, slot.darken, 0), errors);
    setGlyphEntry(tables, slot.base + id, tables.entries[slot.base]);
  }
  return false;
}

uint32_t buildGlyphs(GlyphTables& tables, FontSlot& slot, std::span<const uint32_t> glyphIds,
                     std::vector<GlyphBuildError>* errors) {
  uint32_t built = 0;
  for (uint32_t id : glyphIds) {
    if (id >= slot.state.size() || slot.state[id] == 1 || slot.state[id] == 2) continue;  // built or failed
    built += installGlyph(tables, slot, id, buildSlotGlyph(slot.font, slot.options, slot.darken, id), errors);
  }
  return built;
}

}  // namespace meshtext
