// The text pipeline: GPU glyph tables, per-frame character and run buffers, one mesh-shader
// draw for all text of a frame (DESIGN.md §2).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

// SPIR-V arrays written by glslang --vn (cmake/MeshtextShaders.cmake).
#include "meshtext/text.h"
#include "pipeline_state.h"
#include "text_frag.h"
#include "text_frag_bary.h"
#include "text_frag_mask.h"
#include "text_frag_mask_bary.h"
#include "text_mesh.h"
#include "text_mesh_bary.h"
#include "text_task.h"

namespace meshtext {

// ---- glyph tables ----------------------------------------------------------------------------

namespace {

constexpr VkBufferUsageFlags kTableUsage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT |
                                           VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT |
                                           VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;

// Makes `buffer` hold at least `need` bytes: a new buffer twice as large (or more) filled by a
// GPU copy of the `uploaded` bytes already there. The new buffer is created before anything
// changes, so out of memory (VulkanError) leaves the old one, and all it held, in place.
void growTable(const Context& ctx, Buffer& buffer, size_t uploaded, size_t need, const char* name) {
  if (need <= buffer.size) return;
  Buffer grown =
      createBuffer(ctx, std::max<VkDeviceSize>({need, buffer.size * 2, 4096}), kTableUsage, MemoryUse::DeviceLocal, name);
  if (buffer.buffer) {
    try {
      // Frames in flight may read the old buffer.
      VK_CHECK_CTX(ctx, ctx.vk.QueueWaitIdle(ctx.queue), std::string("growing ") + name);
      submitOneShot(ctx, [&](VkCommandBuffer cmd) {
        VkBufferCopy copy{0, 0, VkDeviceSize(uploaded)};
        if (copy.size) ctx.vk.CmdCopyBuffer(cmd, buffer.buffer, grown.buffer, 1, &copy);
      });
    } catch (...) {
      destroyBuffer(ctx, grown);
      throw;
    }
    destroyBuffer(ctx, buffer);
  }
  buffer = grown;
}

// Uploads the bytes past `uploaded` and counts them as uploaded once they are there.
void uploadTail(const Context& ctx, const Buffer& buffer, size_t& uploaded, const std::vector<uint8_t>& bytes) {
  if (bytes.size() == uploaded) return;
  uploadToBuffer(ctx, buffer, uploaded, bytes.data() + uploaded, bytes.size() - uploaded);
  uploaded = bytes.size();
}

}  // namespace

void syncGlyphTables(const Context& ctx, GpuGlyphTables& g, GlyphTables& t) {
  // Out of memory or device loss part way leaves the GPU tables consistent: all four grow
  // first, then the glyph data goes up, and the entries last, since only an entry makes new
  // data reachable. What was not uploaded stays pending for the next call.
  growTable(ctx, g.entries, g.uploaded.entries, t.entries.size(), "the glyph entry table");
  growTable(ctx, g.glyphlets, g.uploaded.glyphlets, t.glyphlets.size(), "the glyphlet table");
  growTable(ctx, g.vertices, g.uploaded.vertices, t.vertices.size(), "the glyph vertex table");
  growTable(ctx, g.triangles, g.uploaded.triangles, t.triangles.size(), "the glyph triangle table");
  uploadTail(ctx, g.glyphlets, g.uploaded.glyphlets, t.glyphlets);
  uploadTail(ctx, g.vertices, g.uploaded.vertices, t.vertices);
  uploadTail(ctx, g.triangles, g.uploaded.triangles, t.triangles);
  // Entries rewritten in place within what the GPU already has.
  if (t.dirtyBegin < t.dirtyEnd && t.dirtyBegin < g.uploaded.entries) {
    const size_t end = std::min(t.dirtyEnd, g.uploaded.entries);
    VK_CHECK_CTX(ctx, ctx.vk.QueueWaitIdle(ctx.queue), "updating glyph entries");  // frames in flight read them
    uploadToBuffer(ctx, g.entries, t.dirtyBegin, t.entries.data() + t.dirtyBegin, end - t.dirtyBegin);
  }
  t.dirtyBegin = SIZE_MAX;
  t.dirtyEnd = 0;
  uploadTail(ctx, g.entries, g.uploaded.entries, t.entries);
}

void destroyGpuGlyphTables(const Context& ctx, GpuGlyphTables& g) {
  destroyBuffer(ctx, g.entries);
  destroyBuffer(ctx, g.glyphlets);
  destroyBuffer(ctx, g.vertices);
  destroyBuffer(ctx, g.triangles);
  g = GpuGlyphTables{};
}

// ---- pipeline --------------------------------------------------------------------------------

Expected<TextPipeline> createTextPipeline(const Context& ctx, const TextPipelineDesc& desc) {
  const bool bary = desc.path == BarycentricPath::Extension;
  if (bary && !ctx.features.barycentrics)
    return Error{std::string(ctx.properties.deviceName) + " has no VK_KHR_fragment_shader_barycentric"};
  if (!(ctx.limits.colorSampleCounts & desc.samples))
    return Error{"MSAA " + std::to_string(desc.samples) + "x is not offered by " + ctx.properties.deviceName};
  const bool mask = desc.antiAliasing == AntiAliasing::SampleMask;
  if (mask && desc.samples > VK_SAMPLE_COUNT_8_BIT) return Error{"the sample-mask path handles up to 8 samples"};

  TextPipeline p;
  p.desc = desc;
  p.layout = createPipelineLayout(ctx, sizeof(gpu::TextPush), VK_SHADER_STAGE_TASK_BIT_EXT | VK_SHADER_STAGE_MESH_BIT_EXT);
  // Sample-rate shading runs the fragment shader per sample; the mask path once per pixel.
  PipelineDesc pd = detail::textPipelineState(desc, p.layout, mask ? 0.0f : 1.0f);
  const uint32_t samples = uint32_t(desc.samples);
  pd.specialization = {{0, 0, sizeof(uint32_t)}};
  pd.specializationData.resize(sizeof(uint32_t));
  std::memcpy(pd.specializationData.data(), &samples, sizeof(uint32_t));

  const ShaderCode frag = mask ? (bary ? shaderCode(text_frag_mask_bary) : shaderCode(text_frag_mask))
                               : (bary ? shaderCode(text_frag_bary) : shaderCode(text_frag));
  p.pipeline = createMeshPipeline(ctx, pd, shaderCode(text_task), bary ? shaderCode(text_mesh_bary) : shaderCode(text_mesh),
                                  frag);
  return p;
}

void destroyTextPipeline(const Context& ctx, TextPipeline& p) {
  destroyPipeline(ctx, p.pipeline, p.layout);
  p = TextPipeline{};
}

// ---- per frame -------------------------------------------------------------------------------

TextDrawInfo recordText(const Context& ctx, Frame& frame, const TextPipeline& pipeline, const GpuGlyphTables& tables,
                        std::span<const gpu::GpuCharacter> characters, std::span<const gpu::GpuRun> runs,
                        uint32_t viewportWidth, uint32_t viewportHeight) {
  TextDrawInfo info;
  info.characters = uint32_t(characters.size());
  if (characters.empty()) return info;

  const UploadSlice chars = allocateUpload(ctx, frame.upload, characters.size_bytes(), 16);
  std::memcpy(chars.data, characters.data(), characters.size_bytes());
  const UploadSlice runSlice = allocateUpload(ctx, frame.upload, std::max<size_t>(runs.size_bytes(), 16), 16);
  std::memcpy(runSlice.data, runs.data(), runs.size_bytes());

  // Task grid: one workgroup per MT_TASK_WORKGROUP_SIZE characters, linearized over 2D
  // within maxTaskWorkGroupCount (10 million characters need 312,500 workgroups, more than
  // one dimension's 65,535 on the H100). The fewest rows, then the narrowest width that
  // holds them, so padding workgroups (which exit at once) are fewer than the rows:
  // 312,500 = 62,500 x 5 exactly, where a full-width 65,536 x 5 grid would launch 15,180 more.
  const uint64_t groups = (characters.size() + MT_TASK_WORKGROUP_SIZE - 1) / MT_TASK_WORKGROUP_SIZE;
  const uint64_t maxX = ctx.limits.maxTaskWorkGroupCount[0];
  const uint64_t rows = (groups + maxX - 1) / maxX;
  info.taskGroupsY = uint32_t(rows);
  info.taskGroupsX = uint32_t((groups + rows - 1) / rows);
  if (info.taskGroupsY > ctx.limits.maxTaskWorkGroupCount[1] ||
      uint64_t(info.taskGroupsX) * info.taskGroupsY > ctx.limits.maxTaskWorkGroupTotalCount)
    vkCheckFailed("recordText: more characters than one draw can launch on this device", VK_ERROR_TOO_MANY_OBJECTS,
                  __FILE__, __LINE__);

  gpu::TextPush push{};
  push.characters = chars.address;
  push.runs = runSlice.address;
  push.entries = tables.entries.address;
  push.glyphlets = tables.glyphlets.address;
  push.vertices = tables.vertices.address;
  push.triangles = tables.triangles.address;
  push.characterCount = info.characters;
  push.taskGroupsX = info.taskGroupsX;
  push.viewport = {float(viewportWidth), float(viewportHeight)};

  ctx.vk.CmdBindPipeline(frame.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.pipeline);
  ctx.vk.CmdPushConstants(frame.cmd, pipeline.layout, VK_SHADER_STAGE_TASK_BIT_EXT | VK_SHADER_STAGE_MESH_BIT_EXT, 0,
                          sizeof(push), &push);
  ctx.vk.CmdDrawMeshTasksEXT(frame.cmd, info.taskGroupsX, info.taskGroupsY, 1);
  return info;
}

uint64_t expectedGlyphlets(const GlyphTables& tables, std::span<const gpu::GpuCharacter> characters) {
  uint64_t n = 0;
  const auto* entries = reinterpret_cast<const gpu::GpuGlyphEntry*>(tables.entries.data());
  for (const gpu::GpuCharacter& c : characters) n += entries[c.glyph].glyphletCount;
  return n;
}

gpu::GpuRun hudRun(float x, float y, float sizePx, uint32_t width, uint32_t height, const float color[4], float depth) {
  gpu::GpuRun r{};
  float m[16];
  planeToClip(sizePx, x, y, width, height, m);
  std::memcpy(r.transform.m, m, sizeof(m));
  r.color = {color[0], color[1], color[2], color[3]};
  r.clip = {1, 1, 0, 0};
  r.flags = 0;
  r.depth = depth;
  return r;
}

float srgbToLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

}  // namespace meshtext
