// The text pipeline: GPU glyph tables, per-frame character and run buffers, one mesh-shader
// draw for all text of a frame (DESIGN.md §2).
#include <algorithm>
#include <cassert>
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

namespace {
constexpr VkShaderStageFlags kTextPushStages =
    VK_SHADER_STAGE_TASK_BIT_EXT | VK_SHADER_STAGE_MESH_BIT_EXT | VK_SHADER_STAGE_FRAGMENT_BIT;
}  // namespace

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
  // The fragment shader reads clip rectangles from the run table.
  p.layout = createPipelineLayout(ctx, sizeof(gpu::TextPush), kTextPushStages);
  PipelineDesc pd = detail::textPipelineState(desc, p.layout);
  const VkBool32 pack = desc.packGlyphlets;  // text.task.glsl constant_id 1
  pd.specialization.push_back({1, uint32_t(pd.specializationData.size()), sizeof(VkBool32)});
  pd.specializationData.resize(pd.specializationData.size() + sizeof(VkBool32));
  std::memcpy(pd.specializationData.data() + pd.specializationData.size() - sizeof(VkBool32), &pack, sizeof(VkBool32));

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
  if (runs.size() > MT_MAX_RUNS)  // the run index must fit the per-primitive word
    vkCheckFailed("recordText: more runs than the per-primitive word can index", VK_ERROR_TOO_MANY_OBJECTS, __FILE__,
                  __LINE__);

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
  ctx.vk.CmdPushConstants(frame.cmd, pipeline.layout, kTextPushStages, 0, sizeof(push), &push);
  ctx.vk.CmdDrawMeshTasksEXT(frame.cmd, info.taskGroupsX, info.taskGroupsY, 1);
  return info;
}

uint64_t expectedGlyphlets(const GlyphTables& tables, std::span<const gpu::GpuCharacter> characters) {
  uint64_t n = 0;
  const auto* entries = reinterpret_cast<const gpu::GpuGlyphEntry*>(tables.entries.data());
  for (const gpu::GpuCharacter& c : characters) n += entries[c.glyph].glyphletCount;
  return n;
}

uint64_t expectedTriangles(const GlyphTables& tables, std::span<const gpu::GpuCharacter> characters,
                           std::span<const uint8_t> drawn) {
  assert(drawn.empty() || drawn.size() == characters.size());
  const auto* entries = reinterpret_cast<const gpu::GpuGlyphEntry*>(tables.entries.data());
  const auto* glyphlets = reinterpret_cast<const gpu::GpuGlyphlet*>(tables.glyphlets.data());
  uint64_t n = 0;
  for (size_t i = 0; i < characters.size(); ++i) {
    if (!drawn.empty() && !drawn[i]) continue;
    const gpu::GpuGlyphEntry& e = entries[characters[i].glyph];
    for (uint32_t g = e.firstGlyphlet; g < e.firstGlyphlet + e.glyphletCount; ++g) n += glyphlets[g].triangleCount;
  }
  return n;
}

std::vector<uint8_t> expectedDrawn(const GlyphTables& tables, std::span<const gpu::GpuCharacter> characters,
                                   std::span<const gpu::GpuRun> runs, uint32_t viewportWidth, uint32_t viewportHeight) {
  const auto* entries = reinterpret_cast<const gpu::GpuGlyphEntry*>(tables.entries.data());
  std::vector<uint8_t> drawn(characters.size());
  for (size_t i = 0; i < characters.size(); ++i) {
    const gpu::GpuCharacter& c = characters[i];
    const gpu::GpuGlyphEntry& e = entries[c.glyph];
    if (e.glyphletCount == 0) continue;
    const gpu::GpuRun& run = runs[c.run];
    const float* m = run.transform.m;  // column-major
    const gpu::vec4 b = {e.bounds.x * e.invUnitsPerEm, e.bounds.y * e.invUnitsPerEm, e.bounds.z * e.invUnitsPerEm,
                         e.bounds.w * e.invUnitsPerEm};
    float x0 = -1, x1 = 1, y0 = -1, y1 = 1;  // NDC of the box
    if (run.flags & MT_RUN_CLIP) {
      x0 = std::max(-1.0f, run.clip.x / float(viewportWidth) * 2 - 1);
      y0 = std::max(-1.0f, run.clip.y / float(viewportHeight) * 2 - 1);
      x1 = std::min(1.0f, run.clip.z / float(viewportWidth) * 2 - 1);
      y1 = std::min(1.0f, run.clip.w / float(viewportHeight) * 2 - 1);
    }
    // Corners outside each plane, counted; culled when all four are outside one of them.
    int left = 0, right = 0, below = 0, above = 0, behind = 0;
    for (int k = 0; k < 4; ++k) {
      const float px = c.pen.x + (k & 1 ? b.z : b.x), py = c.pen.y + (k & 2 ? b.w : b.y);
      const float x = m[0] * px + m[4] * py + m[12], y = m[1] * px + m[5] * py + m[13];
      const float w = m[3] * px + m[7] * py + m[15];
      left += x - x0 * w < 0;
      right += x - x1 * w > 0;
      below += y - y0 * w < 0;
      above += y - y1 * w > 0;
      behind += w <= 0;
    }
    drawn[i] = left < 4 && right < 4 && below < 4 && above < 4 && behind < 4;
  }
  return drawn;
}

uint64_t expectedMeshWorkgroups(const GlyphTables& tables, std::span<const gpu::GpuCharacter> characters, bool pack,
                                std::span<const uint8_t> drawn) {
  assert(drawn.empty() || drawn.size() == characters.size());
  const auto* entries = reinterpret_cast<const gpu::GpuGlyphEntry*>(tables.entries.data());
  uint64_t total = 0;
  for (size_t first = 0; first < characters.size(); first += MT_TASK_WORKGROUP_SIZE) {
    const size_t end = std::min(characters.size(), first + MT_TASK_WORKGROUP_SIZE);
    bool open = false;
    uint32_t packVertices = 0, packTriangles = 0;
    for (size_t i = first; i < end; ++i) {
      const gpu::GpuGlyphEntry& e = entries[characters[i].glyph];
      const uint32_t n = drawn.empty() || drawn[i] ? e.glyphletCount : 0;
      if (n == 0) continue;
      const uint32_t v = gpu::glyphletSizeVertices(e.firstGlyphletSize), t = gpu::glyphletSizeTriangles(e.firstGlyphletSize);
      if (pack && n == 1 && open && packVertices + v <= MT_GLYPHLET_MAX_VERTICES &&
          packTriangles + t <= MT_GLYPHLET_MAX_TRIANGLES) {
        packVertices += v;
        packTriangles += t;
        continue;
      }
      total += n;
      open = pack && n == 1;
      packVertices = v;
      packTriangles = t;
    }
  }
  return total;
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
