// Recording a prepared frame (text_system.h): the uploads before the engine's rendering pass
// (Renderer::Indirect: and each view's culling pass), then one draw per view inside it, by the
// pipeline's renderer. recordTextSystem, the convenient path, is the two in a row.
#include <algorithm>
#include <cassert>
#include <cstring>

#include "text_system_state.h"

namespace meshtext {

namespace {

// Copies `bytes` into a slice of the frame's memory (at least 16 bytes, so an empty table
// still has an address) and returns its device address.
VkDeviceAddress putFrameData(const Context& ctx, const FrameUpload& upload, const void* bytes, size_t size) {
  const UploadSlice slice = allocateUpload(ctx, upload, std::max<size_t>(size, 16), 16);
  if (size) std::memcpy(slice.data, bytes, size);
  return slice.address;
}

void dropFrame(TextSystem& sys) {
  sys.characters.clear();
  sys.runs.clear();
  for (auto& runs : sys.viewRuns) runs.clear();
  sys.stats.runs = sys.stats.characters = 0;
  sys.uploaded = FrameAddresses{};
}

// Renderer::Indirect: each view's draw commands, by the culling pass before the rendering pass,
// or on the CPU when called inside it (recordTextSystem: no command buffer).
void recordCommands(const Context& ctx, VkCommandBuffer cmd, const FrameUpload& upload, TextSystem& sys) {
  FrameAddresses& a = sys.uploaded;
  const uint32_t n = uint32_t(sys.characters.size());
  for (size_t v = 0; v < a.runs.size(); ++v) {
    const TextView& view = sys.views[v];
    a.commands.push_back(cmd ? recordTextCulling(ctx, cmd, upload, sys.pipeline, sys.gpu, a.characters, n, a.runs[v],
                                                 view.width, view.height)
                             : writeTextDrawCommands(ctx, upload, sys.pipeline, sys.tables, sys.characters,
                                                     frameRuns(sys, uint32_t(v))));
  }
}

// The one draw of view `view` by the system's renderer.
TextDrawInfo recordViewDraw(const Context& ctx, VkCommandBuffer cmd, const TextSystem& sys, uint32_t view,
                            uint32_t width, uint32_t height) {
  const FrameAddresses& a = sys.uploaded;
  const uint32_t n = uint32_t(sys.characters.size());
  if (sys.pipeline.desc.renderer == Renderer::Indirect)
    return recordTextIndirectDraw(ctx, cmd, sys.pipeline, sys.gpu, a.characters, n, a.runs[view], sys.runs.size(),
                                  width, height, a.commands[view]);
  return recordTextMeshDraw(ctx, cmd, sys.pipeline, sys.gpu, a.characters, n, a.runs[view], sys.runs.size(), width,
                            height);
}

}  // namespace

void recordTextUploads(const Context& ctx, VkCommandBuffer cmd, const FrameUpload& upload, TextSystem& sys) {
  try {
    if (sys.glyphUploads == GlyphUploads::InCommandBuffer) {
      if (cmd) recordGlyphTableUploads(ctx, cmd, upload, sys.gpu, sys.tables);
      else syncGlyphTables(ctx, sys.gpu, sys.tables);  // recordTextSystem, inside the pass
    }
    FrameAddresses& a = sys.uploaded;
    a.frame = 0;
    a.runs.clear();
    a.commands.clear();
    if (sys.characters.empty()) return;
    a.characters = putFrameData(ctx, upload, sys.characters.data(), sys.characters.size() * sizeof(gpu::GpuCharacter));
    a.runs.push_back(putFrameData(ctx, upload, sys.runs.data(), sys.runs.size() * sizeof(gpu::GpuRun)));
    for (const std::vector<gpu::GpuRun>& runs : sys.viewRuns)
      a.runs.push_back(putFrameData(ctx, upload, runs.data(), runs.size() * sizeof(gpu::GpuRun)));
    if (sys.pipeline.desc.renderer == Renderer::Indirect) recordCommands(ctx, cmd, upload, sys);
    a.frame = sys.frame;
  } catch (const VulkanError&) {
    dropFrame(sys);
    throw;
  }
}

void recordTextDraw(const Context& ctx, VkCommandBuffer cmd, TextSystem& sys, uint32_t view) {
  if (sys.characters.empty()) return;
  assert(view < sys.views.size() && "recordTextDraw: no such view in the last prepareText");
  assert(sys.uploaded.frame == sys.frame && "recordTextDraw: recordTextUploads must come first in the frame");
  const TextView& v = sys.views[view];
  const TextDrawInfo info = recordViewDraw(ctx, cmd, sys, view, v.width, v.height);
  sys.stats.draws += info.characters ? 1 : 0;
}

void recordTextSystem(const Context& ctx, Frame& frame, TextSystem& sys, const TextView& view) {
  // Inside the pass: no commands may be recorded for the glyph tables here (VK_NULL_HANDLE).
  recordTextUploads(ctx, VK_NULL_HANDLE, FrameUpload{&frame.upload}, sys);
  sys.stats.draws = 0;
  if (sys.characters.empty()) return;
  const TextDrawInfo info = recordViewDraw(ctx, frame.cmd, sys, 0, view.width, view.height);
  sys.stats.draws = info.characters ? 1 : 0;
}

const TextDrawCommands* textDrawCommands(const TextSystem& sys, uint32_t view) {
  const FrameAddresses& a = sys.uploaded;
  return a.frame == sys.frame && view < a.commands.size() ? &a.commands[view] : nullptr;
}

Renderer textRenderer(const TextSystem& sys) { return sys.pipeline.desc.renderer; }

}  // namespace meshtext
