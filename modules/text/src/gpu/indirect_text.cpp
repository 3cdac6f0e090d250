// Renderer::Indirect (renderer.h; docs/DESIGN.md §2 "Indirect renderer"): the text pipeline
// for devices without mesh shaders, or where the vertex pipeline is the faster (lavapipe). The
// task shader's culling becomes a compute pass recorded before the rendering pass
// (text_cull.comp.glsl), writing one VkDrawIndirectCommand per character, compacted in
// character order; the mesh shader's work becomes a vertex shader pulling the same glyph
// tables (text_indirect.vert.glsl); the fragment shaders are the mesh path's, compiled for
// flat vertex outputs (MT_VERTEX_PATH). One vkCmdDrawIndirectCount draws the frame.
#include <algorithm>
#include <cassert>
#include <cstring>
#include <string>

#include "gpu/pipeline_state.h"
#include "meshtext/renderer.h"
#include "text_analytic_frag_vertex.h"
#include "text_cull_compact.h"
#include "text_cull_count.h"
#include "text_cull_scan.h"
#include "text_frag_mask_vertex.h"
#include "text_frag_vertex.h"
#include "text_indirect_vert.h"
#include "text_indirect_vert_analytic.h"

namespace meshtext {

static_assert(sizeof(gpu::GpuDrawCommand) == sizeof(VkDrawIndirectCommand) &&
              offsetof(gpu::GpuDrawCommand, firstInstance) == offsetof(VkDrawIndirectCommand, firstInstance));

namespace {

constexpr VkShaderStageFlags kDrawPushStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

// Workgroups of the culling pass for n characters, linearized over 2D within the device's
// maxComputeWorkGroupCount (as the mesh path's task grid): (x, y).
std::pair<uint32_t, uint32_t> cullGrid(const Context& ctx, uint32_t n) {
  const uint64_t groups = (uint64_t(n) + MT_CULL_WORKGROUP_SIZE - 1) / MT_CULL_WORKGROUP_SIZE;
  const uint64_t maxX = std::max(1u, ctx.properties.limits.maxComputeWorkGroupCount[0]);
  const uint64_t rows = (groups + maxX - 1) / maxX;
  if (rows > ctx.properties.limits.maxComputeWorkGroupCount[1])
    vkCheckFailed("recordTextCulling: more characters than one culling dispatch can hold on this device",
                  VK_ERROR_TOO_MANY_OBJECTS, __FILE__, __LINE__);
  return {uint32_t((groups + rows - 1) / rows), uint32_t(rows)};
}

}  // namespace

namespace detail {

TextPipeline createIndirectTextPipeline(const Context& ctx, const TextPipelineDesc& desc) {
  const bool analytic = desc.antiAliasing == AntiAliasing::Analytic;
  const bool mask = desc.antiAliasing == AntiAliasing::SampleMask;
  TextPipeline p;
  p.desc = desc;
  p.drawIndirectCount = ctx.features.drawIndirectCount;
  p.layout = createPipelineLayout(ctx, sizeof(gpu::TextPush), kDrawPushStages);
  PipelineDesc pd = textPipelineState(desc, p.layout);
  specializeText(pd, desc);
  const VertexInput none;  // everything is pulled by address
  p.pipeline = analytic ? createVertexPipeline(ctx, pd, none, shaderCode(text_indirect_vert_analytic),
                                               shaderCode(text_analytic_frag_vertex))
                        : createVertexPipeline(ctx, pd, none, shaderCode(text_indirect_vert),
                                               mask ? shaderCode(text_frag_mask_vertex) : shaderCode(text_frag_vertex));
  p.cullLayout = createPipelineLayout(ctx, sizeof(gpu::CullPush), VK_SHADER_STAGE_COMPUTE_BIT);
  PipelineDesc cd = pd;
  cd.layout = p.cullLayout;
  p.cull[0] = createComputePipeline(ctx, cd, shaderCode(text_cull_count));
  p.cull[1] = createComputePipeline(ctx, cd, shaderCode(text_cull_scan));
  p.cull[2] = createComputePipeline(ctx, cd, shaderCode(text_cull_compact));
  return p;
}

}  // namespace detail

uint32_t drawnCommands(const TextDrawCommands& c) {
  if (c.countData) return *c.countData;
  uint32_t n = 0;
  for (uint32_t i = 0; c.commandsData && i < c.maxDraws; ++i) n += c.commandsData[i].instanceCount != 0;
  return n;
}

TextDrawCommands recordTextCulling(const Context& ctx, VkCommandBuffer cmd, const FrameUpload& upload,
                                   const TextPipeline& pipeline, const GpuGlyphTables& tables,
                                   VkDeviceAddress characters, uint32_t characterCount, VkDeviceAddress runs,
                                   uint32_t viewportWidth, uint32_t viewportHeight) {
  assert(pipeline.desc.renderer == Renderer::Indirect && "recordTextCulling: the pipeline is not Renderer::Indirect");
  TextDrawCommands out;
  out.maxDraws = characterCount;
  if (characterCount == 0) return out;
  const auto [groupsX, groupsY] = cullGrid(ctx, characterCount);
  const size_t groups = size_t(groupsX) * groupsY;
  const size_t listBytes = size_t(characterCount) * sizeof(gpu::GpuDrawCommand);
  const UploadSlice full = allocateUpload(ctx, upload, listBytes, 16);
  const bool compact = pipeline.drawIndirectCount;
  const UploadSlice compacted = compact ? allocateUpload(ctx, upload, listBytes, 16) : UploadSlice{};
  const UploadSlice groupCounts = allocateUpload(ctx, upload, groups * sizeof(uint32_t), 16);
  const UploadSlice count = compact ? allocateUpload(ctx, upload, 16, 16) : UploadSlice{};

  gpu::CullPush push{};
  push.characters = characters;
  push.runs = runs;
  push.entries = tables.entries.address;
  push.glyphlets = tables.glyphlets.address;
  push.commands = full.address;
  push.compacted = compacted.address;
  push.groupCounts = groupCounts.address;
  push.drawCount = count.address;
  push.characterCount = characterCount;
  push.groupsX = groupsX;
  push.viewport = {float(viewportWidth), float(viewportHeight)};
  const VulkanFunctions& vk = ctx.vk;
  vk.CmdPushConstants(cmd, pipeline.cullLayout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(push), &push);
  vk.CmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.cull[0]);
  vk.CmdDispatch(cmd, groupsX, groupsY, 1);
  if (compact) {
    const VkAccessFlags2 rw = VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
    memoryBarrier(ctx, cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, rw);
    vk.CmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.cull[1]);
    vk.CmdDispatch(cmd, 1, 1, 1);
    memoryBarrier(ctx, cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                  VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, rw);
    vk.CmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.cull[2]);
    vk.CmdDispatch(cmd, groupsX, groupsY, 1);
  }
  memoryBarrier(ctx, cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT, VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT);
  const UploadSlice& drawn = compact ? compacted : full;
  out.commands = drawn.buffer;
  out.commandsOffset = drawn.offset;
  out.commandsData = static_cast<const gpu::GpuDrawCommand*>(drawn.data);
  if (compact) {
    out.count = count.buffer;
    out.countOffset = count.offset;
    out.countData = static_cast<const uint32_t*>(count.data);
  }
  return out;
}

TextDrawCommands writeTextDrawCommands(const Context& ctx, const FrameUpload& upload, const TextPipeline& pipeline,
                                       const GlyphTables& tables, std::span<const gpu::GpuCharacter> characters,
                                       std::span<const gpu::GpuRun> runs) {
  TextDrawCommands out;
  out.maxDraws = uint32_t(characters.size());
  if (characters.empty()) return out;
  const UploadSlice slice = allocateUpload(ctx, upload, characters.size_bytes(), 16);
  auto* cmds = static_cast<gpu::GpuDrawCommand*>(slice.data);
  const bool analytic = pipeline.desc.antiAliasing == AntiAliasing::Analytic;
  const bool sumNeighbours = pipeline.desc.depthFormat != VK_FORMAT_UNDEFINED;
  const uint32_t n = uint32_t(characters.size());
  for (uint32_t i = 0; i < n; ++i) {
    const gpu::GpuGlyphEntry& e = tables.entries[characters[i].glyph];
    gpu::GpuDrawCommand d{0, 0, 0, i};
    // A blurred run's quad (text_indirect.vert.glsl blurQuad), no neighbour bits.
    const bool blurred = characters[i].run < runs.size() && runs[characters[i].run].blurSigma > 0 &&
                         i < MT_ANALYTIC_MAX_CHARACTERS;
    if (e.glyphletCount != 0 && blurred && !analytic) {
      d = {6, 1, 0, i};
    } else if (e.glyphletCount != 0 && analytic) {
      uint32_t mask = 0;
      for (uint32_t j = 1; sumNeighbours && j <= MT_ANALYTIC_NEIGHBOURS && i + j < n; ++j) {
        if (characters[i + j].run != characters[i].run) break;
        if (tables.entries[characters[i + j].glyph].bandCount != 0) mask |= 1u << (j - 1);
      }
      d = {6, 1, 6 * mask, i};
    } else if (e.glyphletCount != 0) {
      const gpu::GpuGlyphlet& first = tables.glyphlets[e.firstGlyphlet];
      const gpu::GpuGlyphlet& last = tables.glyphlets[e.firstGlyphlet + e.glyphletCount - 1];
      d = {3 * (last.triangleBase + last.triangleCount - first.triangleBase), 1, 3 * first.triangleBase, i};
    }
    cmds[i] = d;
  }
  out.commands = slice.buffer;
  out.commandsOffset = slice.offset;
  out.commandsData = cmds;
  return out;
}

TextDrawInfo recordTextIndirectDraw(const Context& ctx, VkCommandBuffer cmd, const TextPipeline& pipeline,
                                    const GpuGlyphTables& tables, VkDeviceAddress characters, uint32_t characterCount,
                                    VkDeviceAddress runs, size_t runCount, uint32_t viewportWidth,
                                    uint32_t viewportHeight, const TextDrawCommands& commands) {
  TextDrawInfo info;
  info.characters = characterCount;
  if (characterCount == 0) return info;
  assert(commands.maxDraws == characterCount && "recordTextIndirectDraw: commands of another frame");
  if (pipeline.desc.antiAliasing == AntiAliasing::Analytic && characterCount > MT_ANALYTIC_MAX_CHARACTERS)
    vkCheckFailed("recordText: more characters than the analytic per-primitive word can index",
                  VK_ERROR_TOO_MANY_OBJECTS, __FILE__, __LINE__);
  if (runCount > MT_MAX_RUNS || characterCount > ctx.limits.maxDrawIndirectCount)
    vkCheckFailed("recordText: more runs or characters than one indirect draw can hold on this device",
                  VK_ERROR_TOO_MANY_OBJECTS, __FILE__, __LINE__);
  const gpu::TextPush push = detail::textPush(tables, characters, characterCount, runs, viewportWidth, viewportHeight);
  const VulkanFunctions& vk = ctx.vk;
  vk.CmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.pipeline);
  vk.CmdPushConstants(cmd, pipeline.layout, kDrawPushStages, 0, sizeof(push), &push);
  if (commands.count)
    vk.CmdDrawIndirectCount(cmd, commands.commands, commands.commandsOffset, commands.count, commands.countOffset,
                            characterCount, sizeof(gpu::GpuDrawCommand));
  else vk.CmdDrawIndirect(cmd, commands.commands, commands.commandsOffset, characterCount, sizeof(gpu::GpuDrawCommand));
  return info;
}

TextFrameData prepareTextFrame(const Context& ctx, VkCommandBuffer cmd, const FrameUpload& upload,
                               const TextPipeline& pipeline, const GpuGlyphTables& tables,
                               std::span<const gpu::GpuCharacter> characters, std::span<const gpu::GpuRun> runs,
                               uint32_t viewportWidth, uint32_t viewportHeight) {
  TextFrameData f;
  f.characterCount = uint32_t(characters.size());
  f.runCount = runs.size();
  if (characters.empty()) return f;
  const UploadSlice chars = allocateUpload(ctx, upload, characters.size_bytes(), 16);
  std::memcpy(chars.data, characters.data(), characters.size_bytes());
  const UploadSlice runSlice = allocateUpload(ctx, upload, std::max<size_t>(runs.size_bytes(), 16), 16);
  std::memcpy(runSlice.data, runs.data(), runs.size_bytes());
  f.characters = chars.address;
  f.runs = runSlice.address;
  if (pipeline.desc.renderer == Renderer::Indirect)
    f.commands = recordTextCulling(ctx, cmd, upload, pipeline, tables, f.characters, f.characterCount, f.runs,
                                   viewportWidth, viewportHeight);
  return f;
}

TextDrawInfo recordTextFrame(const Context& ctx, VkCommandBuffer cmd, const TextPipeline& pipeline,
                             const GpuGlyphTables& tables, const TextFrameData& f, uint32_t viewportWidth,
                             uint32_t viewportHeight) {
  if (pipeline.desc.renderer == Renderer::Indirect)
    return recordTextIndirectDraw(ctx, cmd, pipeline, tables, f.characters, f.characterCount, f.runs, f.runCount,
                                  viewportWidth, viewportHeight, f.commands);
  return recordTextMeshDraw(ctx, cmd, pipeline, tables, f.characters, f.characterCount, f.runs, f.runCount,
                            viewportWidth, viewportHeight);
}

}  // namespace meshtext
