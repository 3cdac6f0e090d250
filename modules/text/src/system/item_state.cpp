// State per item, keyed by the engine's 64-bit key (meshtext/text_items.h): a flat table of
// slots and an open-addressing index over it (linear probing, Knuth, TAOCP vol. 3, 6.4,
// algorithm L), with no deletion in place: dropping states compacts the slots and rebuilds
// the index, so no tombstones are ever probed. A frame whose items come in last frame's order
// finds each slot with one compare and never hashes.
#include "text_system_state.h"

namespace meshtext {

namespace {

// splitmix64's finalizer (Steele, Lea, Flood, "Fast splittable pseudorandom number
// generators", OOPSLA 2014): engine keys are often small consecutive integers or pointers,
// whose low bits alone would cluster.
uint64_t mix(uint64_t x) {
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

void insertIndex(ItemTable& t, uint32_t slot) {
  const size_t mask = t.index.size() - 1;
  for (size_t i = mix(t.slots[slot].key) & mask;; i = (i + 1) & mask)
    if (t.index[i] == 0) {
      t.index[i] = slot + 1;
      return;
    }
}

// The index rebuilt for the slots, at least twice their number (load at most 1/2).
void rebuildIndex(ItemTable& t) {
  size_t size = 64;
  while (size < 2 * (t.slots.size() + 1)) size *= 2;
  t.index.assign(size, 0);
  for (uint32_t s = 0; s < t.slots.size(); ++s) insertIndex(t, s);
}

}  // namespace

uint32_t findItem(const ItemTable& t, uint64_t key) {
  if (t.index.empty()) return kNoSlot;
  const size_t mask = t.index.size() - 1;
  for (size_t i = mix(key) & mask;; i = (i + 1) & mask) {
    const uint32_t s = t.index[i];
    if (s == 0) return kNoSlot;
    if (t.slots[s - 1].key == key) return s - 1;
  }
}

uint32_t resolveItem(ItemTable& t, uint32_t position, uint64_t key, uint64_t frame, uint64_t& nextSequence) {
  uint32_t slot = kNoSlot;
  if (position < t.lastFrameSlots.size()) {
    const uint32_t hint = t.lastFrameSlots[position];
    if (hint < t.slots.size() && t.slots[hint].key == key) slot = hint;
  }
  if (slot == kNoSlot) slot = findItem(t, key);
  if (slot == kNoSlot) {
    slot = uint32_t(t.slots.size());
    ItemState fresh;
    fresh.key = key;
    t.slots.push_back(fresh);
    if (2 * (t.slots.size() + 1) > t.index.size()) rebuildIndex(t);
    else insertIndex(t, slot);
  }
  ItemState& s = t.slots[slot];
  if (s.seenFrame == frame) {  // a key given twice: reported once while it stays repeated
    if (s.duplicateFrame + 1 < frame) s.duplicateReported = false;
    s.duplicateFrame = frame;
    return kNoSlot;
  }
  // Creation order (text_system.h, "HUD draw order"): kept while the item is given every frame.
  if (s.seenFrame == 0 || s.seenFrame + 1 < frame) s.sequence = nextSequence++;
  s.seenFrame = frame;
  return slot;
}

void dropItems(ItemTable& t, uint64_t keepAfter) {
  const size_t before = t.slots.size();
  std::erase_if(t.slots, [&](const ItemState& s) { return s.seenFrame <= keepAfter; });
  if (t.slots.size() == before) return;
  rebuildIndex(t);
  // Slots moved: last frame's positions would mostly miss (a miss is only a hash lookup).
  t.frameSlots.clear();
}

}  // namespace meshtext
