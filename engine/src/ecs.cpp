// The sparse-set registry's non-template half: entity slots (index + version) and the
// component type counter. See ecs.h for the layout and the iteration rules.
#include "meshtext/ecs.h"

#include <atomic>

namespace meshtext {

uint32_t nextComponentTypeId() {
  static std::atomic<uint32_t> next{0};
  return next++;
}

Entity createEntity(Registry& r) {
  uint32_t index;
  if (!r.freeIndices.empty()) {
    index = r.freeIndices.back();
    r.freeIndices.pop_back();
  } else {
    index = static_cast<uint32_t>(r.versions.size());
    assert(index < kMaxEntities && "more live entities than a 20-bit index holds");
    if (index >= kMaxEntities) return kNullEntity;
    r.versions.push_back(0);
    r.alive.push_back(0);
  }
  r.alive[index] = 1;
  r.liveCount++;
  return makeEntity(index, r.versions[index]);
}

bool isAlive(const Registry& r, Entity e) {
  const uint32_t i = entityIndex(e);
  return e != kNullEntity && i < r.versions.size() && r.alive[i] && r.versions[i] == entityVersion(e);
}

void destroyEntity(Registry& r, Entity e) {
  if (!isAlive(r, e)) return;
  for (auto& p : r.pools)
    if (p) p->remove(e);
  const uint32_t i = entityIndex(e);
  // The version wraps after 4096 reuses of one slot; a handle kept that long would alias a
  // new entity (the price of 32-bit handles, as in EnTT).
  r.versions[i] = (r.versions[i] + 1) & kEntityVersionMask;
  r.alive[i] = 0;
  r.freeIndices.push_back(i);
  r.liveCount--;
}

void clearRegistry(Registry& r) {
  for (uint32_t i = 0; i < r.versions.size(); ++i)
    if (r.alive[i]) destroyEntity(r, makeEntity(i, r.versions[i]));
}

}  // namespace meshtext
