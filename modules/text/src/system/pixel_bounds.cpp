// Pixel bounds of world labels and drawings (text_system.h, labelBounds / artBounds): the
// characters a component put into the frame, each glyph's bounds (font units, the entry's)
// placed as the mesh shader places its vertices, point = run.transform * (pen + local / upem),
// then to framebuffer pixels of the view as Vulkan's viewport does: x = (ndc.x + 1) w / 2,
// y = (ndc.y + 1) h / 2 (y down). A glyph's mesh lies inside its bounds' rectangle, a convex
// quad in the run's plane, so the box of its four projected corners holds every pixel it covers
// when all four lie in front of the eye (w > 0).
#include <algorithm>
#include <cstring>

#include "text_system_state.h"

namespace meshtext {

void noteDrawn(TextSystem& sys, TextComponent component, uint32_t slot, size_t firstCharacter) {
  DrawnRange& d = sys.items[int(component)].slots[slot].drawn;
  d = {sys.frame, uint32_t(firstCharacter), uint32_t(sys.characters.size())};
}

namespace {

struct Box {
  float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
  bool empty() const { return x1 < x0; }
  void add(float x, float y) { x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y); }
};

// The box of one character in pixels of a width x height view; false when its run is culled
// there or its glyph draws nothing. `whole` is set when a corner is at or behind the eye.
bool characterBox(const gpu::GpuCharacter& c, const gpu::GpuGlyphEntry& e, const gpu::GpuRun& run, const TextView& v,
                  Box& box, bool& whole) {
  if (e.glyphletCount == 0 && e.bandCount == 0) return false;
  glm::mat4 m;
  std::memcpy(&m[0][0], run.transform.m, sizeof(run.transform.m));
  if (m == glm::mat4(0.0f)) return false;  // culledRun: not drawn in this view
  const float xs[2] = {e.bounds.x, e.bounds.z}, ys[2] = {e.bounds.y, e.bounds.w};
  for (float lx : xs)
    for (float ly : ys) {
      const glm::vec4 p = m * glm::vec4(c.pen.x + lx * e.invUnitsPerEm, c.pen.y + ly * e.invUnitsPerEm, 0.0f, 1.0f);
      if (p.w <= 0) {
        whole = true;
        continue;
      }
      box.add((p.x / p.w + 1.0f) * 0.5f * float(v.width), (p.y / p.w + 1.0f) * 0.5f * float(v.height));
    }
  return true;
}

// The clip rectangle of a run (MT_RUN_CLIP) cuts its box.
void clipBox(const gpu::GpuRun& run, Box& box) {
  if (!(run.flags & MT_RUN_CLIP)) return;
  box.x0 = std::max(box.x0, run.clip.x), box.y0 = std::max(box.y0, run.clip.y);
  box.x1 = std::min(box.x1, run.clip.z), box.y1 = std::min(box.y1, run.clip.w);
}

std::optional<PixelBoundsPx> drawnBounds(const TextSystem& sys, const DrawnRange& d, uint32_t view) {
  if (d.frame != sys.frame || view >= sys.views.size()) return std::nullopt;
  const std::span<const gpu::GpuRun> runs = frameRuns(sys, view);
  const TextView& v = sys.views[view];
  Box all;
  bool whole = false;
  for (uint32_t i = d.firstCharacter; i < d.characterEnd && i < sys.characters.size(); ++i) {
    const gpu::GpuCharacter& c = sys.characters[i];
    if (c.glyph >= sys.tables.entries.size() || c.run >= runs.size()) continue;
    Box box;
    if (!characterBox(c, sys.tables.entries[c.glyph], runs[c.run], v, box, whole)) continue;
    clipBox(runs[c.run], box);
    if (!box.empty()) all.add(box.x0, box.y0), all.add(box.x1, box.y1);
  }
  if (whole) all = {0, 0, float(v.width), float(v.height)};
  if (all.empty()) return std::nullopt;
  return PixelBoundsPx{all.x0, all.y0, all.x1, all.y1};
}

}  // namespace

std::optional<PixelBoundsPx> itemPixelBounds(const TextSystem& sys, TextComponent component, uint64_t key,
                                             uint32_t view) {
  if (component == TextComponent::Text) return std::nullopt;  // textBounds
  const ItemTable& table = sys.items[int(component)];
  const uint32_t slot = findItem(table, key);
  if (slot == kNoSlot) return std::nullopt;
  return drawnBounds(sys, table.slots[slot].drawn, view);
}

std::optional<PixelBoundsPx> labelBounds(const TextSystem& sys, Entity e, uint32_t view) {
  return itemPixelBounds(sys, TextComponent::Label3D, uint64_t(e.bits), view);
}
std::optional<PixelBoundsPx> artBounds(const TextSystem& sys, Entity e, uint32_t view) {
  return itemPixelBounds(sys, TextComponent::VectorArt, uint64_t(e.bits), view);
}
std::optional<PixelBoundsPx> worldArtBounds(const TextSystem& sys, Entity e, uint32_t view) {
  return itemPixelBounds(sys, TextComponent::VectorArt3D, uint64_t(e.bits), view);
}

}  // namespace meshtext
