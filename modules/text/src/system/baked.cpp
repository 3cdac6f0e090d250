// Baked glyph files in the text system (meshtext/baked_glyphs.h, loadBakedGlyphs): the file is
// checked against the font's identity and build options, then its glyphs go into the font's
// slot as if built now; prepareText uploads them with the next new glyphs.
#include <algorithm>
#include <iterator>

#include "meshtext/baked_glyphs.h"
#include "text_system_state.h"

namespace meshtext {

Expected<uint32_t> loadBakedGlyphs(TextSystem& sys, FontId font, const std::string& path) {
  if (!fontExists(sys, font))
    return Error{"loadBakedGlyphs: " + path + ": font " + std::to_string(font.index) + ": not one of the system's " +
                 std::to_string(sys.fonts.size()) + " fonts"};
  Expected<std::vector<uint8_t>> bytes = readFileBytes(path, "baked glyph file");
  if (!bytes) return Error{bytes.error()};
  FontSlot& slot = sys.fonts[font.index]->slot;
  Expected<BakedGlyphs> baked = readBakedGlyphs(*bytes, path, &slot.font, &slot.options);
  if (!baked) return Error{baked.error()};
  const uint32_t installed = installBakedGlyphs(sys.tables, slot, *baked);
  BakedGlyphs& kept = sys.baked[&slot];
  if (kept.glyphs.empty()) {
    kept = std::move(*baked);
  } else {  // a second file for the font: its glyphs join the first's (the first's kept on a tie)
    kept.glyphs.insert(kept.glyphs.end(), std::make_move_iterator(baked->glyphs.begin()),
                       std::make_move_iterator(baked->glyphs.end()));
    std::stable_sort(kept.glyphs.begin(), kept.glyphs.end(),
                     [](const BakedGlyph& a, const BakedGlyph& b) { return a.id < b.id; });
    kept.glyphs.erase(std::unique(kept.glyphs.begin(), kept.glyphs.end(),
                                  [](const BakedGlyph& a, const BakedGlyph& b) { return a.id == b.id; }),
                      kept.glyphs.end());
  }
  return installed;
}

bool installBakedGlyph(TextSystem& sys, FontSlot& slot, uint32_t id) {
  const auto it = sys.baked.find(&slot);
  if (it == sys.baked.end()) return false;
  const std::vector<BakedGlyph>& glyphs = it->second.glyphs;
  const auto g =
      std::lower_bound(glyphs.begin(), glyphs.end(), id, [](const BakedGlyph& b, uint32_t i) { return b.id < i; });
  return g != glyphs.end() && g->id == id && installGlyph(sys.tables, slot, id, g->mesh, nullptr);
}

std::span<const GlyphBuildError> glyphBuildErrors(const TextSystem& sys) { return sys.glyphErrors; }

}  // namespace meshtext
