// The per-frame glyph-building budget and prewarming (meshtext/text_system.h, "Glyph
// building"): a frame builds at most the budget's glyphs; the rest wait, in the order they
// were first needed, and are built first by the frames after. A waiting glyph's entry is the
// empty one its font was added with (glyphletCount 0: the task shader launches nothing for it),
// so it draws nothing until it is built and then draws itself; its characters never name
// another glyph's entry, so no frame shows a wrong glyph.
#include <algorithm>

#include "text_system_state.h"

namespace meshtext {

bool requestGlyphs(TextSystem& sys, FontSlot& slot, std::span<const uint32_t> ids) {
  GlyphBudget& b = sys.glyphBudget;
  bool all = true;
  for (uint32_t id : ids) {
    if (id >= slot.state.size()) continue;
    const uint8_t state = slot.state[id];
    if (glyphSettled(state)) continue;
    if (installBakedGlyph(sys, slot, id)) continue;  // dropped by the table budget, back from its file
    if (b.left > 0) {
      b.left -= b.left != UINT32_MAX;  // no budget: nothing to count down
      sys.stats.glyphsBuiltThisFrame += buildGlyphs(sys.tables, slot, std::span(&id, 1), &sys.glyphErrors);
      continue;
    }
    all = false;
    if (state != kGlyphNotBuilt) continue;  // waiting already
    if (sys.worker) {
      queueGlyph(sys, slot, id);
    } else {
      slot.state[id] = kGlyphWaiting;
      b.waiting.push_back({&slot, id});
    }
  }
  return all;
}

void setGlyphBuildBudget(TextSystem& sys, uint32_t glyphsPerFrame) {
  sys.glyphBudget.perFrame = glyphsPerFrame;
  sys.glyphBudget.left = std::min(sys.glyphBudget.left, glyphsPerFrame);
}

void startGlyphBudget(TextSystem& sys) {
  collectWorkerGlyphs(sys);
  GlyphBudget& b = sys.glyphBudget;
  b.left = b.perFrame;
  // The glyphs waiting longest first; those built meanwhile (prewarm) are passed over.
  size_t next = b.next;
  for (; next < b.waiting.size() && b.left > 0; ++next) {
    const WaitingGlyph w = b.waiting[next];
    if (w.slot->state[w.id] != kGlyphWaiting) continue;
    b.left -= b.left != UINT32_MAX;
    sys.stats.glyphsBuiltThisFrame += buildGlyphs(sys.tables, *w.slot, std::span(&w.id, 1), &sys.glyphErrors);
  }
  b.next = next;
  if (b.next == b.waiting.size()) b.waiting.clear(), b.next = 0;  // keeps its capacity
}

void finishGlyphBudget(TextSystem& sys) {
  const GlyphBudget& b = sys.glyphBudget;
  uint32_t waiting = 0;
  for (size_t i = b.next; i < b.waiting.size(); ++i)
    waiting += b.waiting[i].slot->state[b.waiting[i].id] == kGlyphWaiting;
  sys.stats.glyphsWaiting = waiting + (sys.worker ? sys.worker->queued : 0);
}

}  // namespace meshtext
