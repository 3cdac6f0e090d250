// The glyph-table budget (meshtext/text_system.h, "Glyph-table budget"): past it, the glyphs
// drawn least recently are dropped from the tables (compactGlyphTables) and built again on
// their next use. The glyphs of the frame being prepared are never dropped, nor vector art;
// frames in flight keep the GPU buffers they were recorded with (gpu_tables.cpp).
#include <algorithm>
#include <cstring>

#include "text_system_state.h"

namespace meshtext {

namespace {

// A glyph that may be dropped: its entry, when it was last drawn, and who built it (a font
// slot and the glyph id, or a join variant: slot null).
struct Candidate {
  uint32_t entry;
  uint32_t lastDrawn;
  FontSlot* slot;
  uint32_t id;
};

size_t dataBytes(const GlyphTablesSize& s) { return s.glyphlets + s.vertices + s.triangles + s.bands + s.curves; }

// Built glyphs of `slot` not drawn this frame.
void slotCandidates(const TextSystem& sys, FontSlot& slot, std::vector<Candidate>& out) {
  for (uint32_t id = 0; id < slot.state.size(); ++id) {
    const uint32_t entry = slot.base + id;
    if (slot.state[id] != 1 || sys.lastDrawn[entry] == uint32_t(sys.frame)) continue;
    out.push_back({entry, sys.lastDrawn[entry], &slot, id});
  }
}

// Every entry a cached layout used this frame draws or joins from counts as drawn now: its
// plain glyphs stay, so that the layout (and textBounds' pointer to it) stays valid.
void markLayoutsOfThisFrame(TextSystem& sys) {
  const uint32_t now = uint32_t(sys.frame);
  for (const auto& [key, cl] : sys.cache) {
    if (cl.lastUsedFrame != sys.frame) continue;
    for (uint32_t g : cl.globalGlyphs) sys.lastDrawn[g] = now;
    for (uint32_t g : cl.joinedGlyphs) sys.lastDrawn[g] = now;
  }
}

std::vector<Candidate> evictionCandidates(TextSystem& sys) {
  std::vector<Candidate> out;
  for (auto& f : sys.fonts) slotCandidates(sys, f->slot, out);
  for (auto& [key, slot] : sys.darkening.slots) slotCandidates(sys, slot, out);
  // Join variants: a key starts with the glyph's own index; a value other than it is a variant.
  for (const auto& [key, entry] : sys.joins.byKey) {
    uint32_t glyph;
    std::memcpy(&glyph, key.data(), sizeof(glyph));
    if (entry != glyph && sys.lastDrawn[entry] != uint32_t(sys.frame))
      out.push_back({entry, sys.lastDrawn[entry], nullptr, 0});
  }
  return out;
}

// After a compaction: layouts naming a dropped entry leave the cache (none of them was used
// this frame), and the join variants dropped leave theirs.
void forgetDropped(TextSystem& sys, const std::vector<uint8_t>& dropped) {
  std::erase_if(sys.cache, [&](const auto& kv) {
    const CachedLayout& cl = kv.second;
    auto any = [&](const std::vector<uint32_t>& glyphs) {
      return std::any_of(glyphs.begin(), glyphs.end(), [&](uint32_t g) { return dropped[g] != 0; });
    };
    return any(cl.globalGlyphs) || any(cl.joinedGlyphs);
  });
  // Items' memos may point at erased layouts, and what is cached per layout beyond it (effect
  // runs) may name dropped entries: all are looked up again.
  sys.cacheGeneration++;
  std::erase_if(sys.joins.byKey, [&](const auto& kv) {
    if (!dropped[kv.second]) return false;
    sys.joins.freeEntries.push_back(kv.second);
    return true;
  });
}

}  // namespace

void setGlyphTableBudget(TextSystem& sys, size_t bytes) { sys.glyphTableBudget = bytes; }

void noteGlyphsDrawn(TextSystem& sys) {
  if (sys.glyphTableBudget == SIZE_MAX) return;  // no budget: nothing to rank
  sys.lastDrawn.resize(sys.tables.entries.size(), 0);
  const uint32_t now = uint32_t(sys.frame);
  for (const gpu::GpuCharacter& c : sys.characters) sys.lastDrawn[c.glyph] = now;
}

void enforceGlyphTableBudget(TextSystem& sys) {
  const GlyphTablesSize size = glyphTablesSize(sys.tables);
  const size_t total = dataBytes(size) + size.entries;
  sys.stats.glyphTableBytes = total;
  if (sys.glyphTableBudget == SIZE_MAX || total <= sys.glyphTableBudget) return;
  markLayoutsOfThisFrame(sys);
  std::vector<Candidate> candidates = evictionCandidates(sys);
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return a.lastDrawn != b.lastDrawn ? a.lastDrawn < b.lastDrawn : a.entry < b.entry;
  });
  // Down to three quarters of the budget, so that the frames after can build glyphs without a
  // compaction each.
  const size_t target = sys.glyphTableBudget / 4 * 3;
  std::vector<uint8_t> dropped(sys.tables.entries.size(), 0);
  size_t left = total;
  uint32_t count = 0;
  for (const Candidate& c : candidates) {
    if (left <= target) break;
    left -= std::min(left, glyphDataBytes(sys.tables, c.entry));
    dropped[c.entry] = 1;
    if (c.slot) c.slot->state[c.id] = kGlyphNotBuilt;
    count++;
  }
  if (count > 0) {
    compactGlyphTables(sys.tables, dropped);
    forgetDropped(sys, dropped);
  }
  const GlyphTablesSize after = glyphTablesSize(sys.tables);
  sys.stats.glyphsEvicted = count;
  sys.stats.glyphTableBytes = dataBytes(after) + after.entries;
  sys.stats.glyphTableOverBudget = sys.stats.glyphTableBytes > sys.glyphTableBudget;
}

}  // namespace meshtext
