// Recording a prepared frame (text_system.h): the uploads before the engine's rendering pass,
// then one draw per view inside it. recordTextSystem, the convenient path, is the two in a row.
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
    if (sys.characters.empty()) return;
    a.characters = putFrameData(ctx, upload, sys.characters.data(), sys.characters.size() * sizeof(gpu::GpuCharacter));
    a.runs.push_back(putFrameData(ctx, upload, sys.runs.data(), sys.runs.size() * sizeof(gpu::GpuRun)));
    for (const std::vector<gpu::GpuRun>& runs : sys.viewRuns)
      a.runs.push_back(putFrameData(ctx, upload, runs.data(), runs.size() * sizeof(gpu::GpuRun)));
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
  const TextDrawInfo info = recordTextMeshDraw(ctx, cmd, sys.pipeline, sys.gpu, sys.uploaded.characters,
                                               uint32_t(sys.characters.size()), sys.uploaded.runs[view],
                                               sys.runs.size(), v.width, v.height);
  sys.stats.draws += info.characters ? 1 : 0;
}

void recordTextSystem(const Context& ctx, Frame& frame, TextSystem& sys, const TextView& view) {
  // Inside the pass: no commands may be recorded for the glyph tables here (VK_NULL_HANDLE).
  recordTextUploads(ctx, VK_NULL_HANDLE, FrameUpload{&frame.upload}, sys);
  sys.stats.draws = 0;
  if (sys.characters.empty()) return;
  const TextDrawInfo info = recordTextMeshDraw(ctx, frame.cmd, sys.pipeline, sys.gpu, sys.uploaded.characters,
                                               uint32_t(sys.characters.size()), sys.uploaded.runs[0], sys.runs.size(),
                                               view.width, view.height);
  sys.stats.draws = info.characters ? 1 : 0;
}

}  // namespace meshtext
