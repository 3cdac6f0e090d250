// The Registry feeder (meshtext/text_items.h): meshtext's own ECS becomes the item spans of a
// frame, keyed by Entity::bits, so the Registry path and any other ECS go through the same
// code. The orders are the ones the text system has always used, so images and diagnostics do
// not change: HUD pools forward (the order components were added: creation order for those
// new in a frame), world pools backwards (the order View::each visits, which decides among
// labels at equal distances).
#include "text_system_state.h"

namespace meshtext {

namespace {

// An item of a component: its fields (the shared base, copied whole) and the entity as key;
// strings and matrices are set by the caller, by pointer.
template <class Item, class Fields>
Item itemOf(Entity e, const Fields& fields) {
  Item i;
  static_cast<Fields&>(i) = fields;
  i.key = e.bits;
  return i;
}

// Every component of the pool through `make`, forward or backwards through its dense array
// (backwards: the order of View::each). Appending made items measured faster than writing
// into a resized vector, whose defaults are written first.
template <class C, class Item, class Make>
void gatherPool(Registry& registry, bool backwards, std::vector<Item>& out, Make make) {
  out.clear();
  const Pool<C>* pool = findPool<C>(registry);
  if (!pool) return;
  const size_t n = pool->size();
  for (size_t k = 0; k < n; ++k) {
    const size_t i = backwards ? n - 1 - k : k;
    out.push_back(make(pool->dense[i], pool->data[i]));
  }
}

}  // namespace

void gatherRegistryItems(Registry& registry, TextItemVectors& out) {
  auto worldOf = [&](Entity e) {
    const Transform* t = tryGet<Transform>(registry, e);
    return t ? &t->world : nullptr;
  };
  gatherPool<Text>(registry, false, out.texts, [](Entity e, const Text& t) {
    TextItem i = itemOf<TextItem, TextFields>(e, t);
    i.utf8 = t.utf8;
    i.spans = t.spans;
    return i;
  });
  gatherPool<VectorArt>(registry, false, out.arts, itemOf<ArtItem, VectorArt>);
  gatherPool<Label3D>(registry, true, out.labels, [&](Entity e, const Label3D& l) {
    LabelItem i = itemOf<LabelItem, Label3DFields>(e, l);
    i.utf8 = l.utf8;
    i.spans = l.spans;
    i.world = worldOf(e);
    return i;
  });
  gatherPool<VectorArt3D>(registry, true, out.worldArts, [&](Entity e, const VectorArt3D& a) {
    WorldArtItem i = itemOf<WorldArtItem, VectorArt3D>(e, a);
    i.world = worldOf(e);
    return i;
  });
}

}  // namespace meshtext
