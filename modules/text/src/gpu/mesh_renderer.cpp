// The text pipeline: per-frame character and run buffers and one mesh-shader draw for all
// text of a frame (docs/DESIGN.md §2). The glyph tables it reads are gpu_tables.cpp's.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

// SPIR-V arrays written by glslang --vn (cmake/MeshtextShaders.cmake).
#include "gpu/pipeline_state.h"
#include "meshtext/renderer.h"
#include "text_analytic_frag.h"
#include "text_frag.h"
#include "text_frag_bary.h"
#include "text_frag_mask.h"
#include "text_frag_mask_bary.h"
#include "text_mesh.h"
#include "text_mesh_analytic.h"
#include "text_mesh_bary.h"
#include "text_task.h"

namespace meshtext {

// ---- pipeline -------------------------------------------------------------------------------

namespace {
constexpr VkShaderStageFlags kTextPushStages = VK_SHADER_STAGE_TASK_BIT_EXT | VK_SHADER_STAGE_MESH_BIT_EXT |
                                               VK_SHADER_STAGE_FRAGMENT_BIT;

bool hasDepth(VkFormat f) {
  switch (f) {
    case VK_FORMAT_D16_UNORM:
    case VK_FORMAT_X8_D24_UNORM_PACK32:
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_D16_UNORM_S8_UINT:
    case VK_FORMAT_D24_UNORM_S8_UINT:
    case VK_FORMAT_D32_SFLOAT_S8_UINT: return true;
    default: return false;
  }
}

// The depth settings of desc (renderer.h, "Depth conventions"): an Error naming the format or
// the compare the device or the slices cannot use.
Status checkDepth(const Context& ctx, const TextPipelineDesc& desc) {
  if (desc.depthFormat == VK_FORMAT_UNDEFINED) return Ok{};
  if (!hasDepth(desc.depthFormat))
    return Error{"depthFormat " + std::to_string(int(desc.depthFormat)) + " is not a depth format"};
  VkFormatProperties props{};
  ctx.vk.GetPhysicalDeviceFormatProperties(ctx.physicalDevice, desc.depthFormat, &props);
  if (!(props.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT))
    return Error{"depthFormat " + std::to_string(int(desc.depthFormat)) + " is not a depth attachment format of " +
                 ctx.properties.deviceName};
  if (desc.depthCompare != VK_COMPARE_OP_LESS && desc.depthCompare != VK_COMPARE_OP_GREATER)
    return Error{"depthCompare " + std::to_string(int(desc.depthCompare)) +
                 " is neither VK_COMPARE_OP_LESS (standard Z) nor VK_COMPARE_OP_GREATER (reversed Z): the text "
                 "system's depth slices need a strict compare"};
  return Ok{};
}
}  // namespace

bool reversedDepth(const TextPipelineDesc& desc) {
  return desc.depthFormat != VK_FORMAT_UNDEFINED && desc.depthCompare == VK_COMPARE_OP_GREATER;
}

AntiAliasing defaultAntiAliasing(const Context& ctx, const TextPipelineDesc& desc) {
  if (desc.antiAliasing != AntiAliasing::Auto) return desc.antiAliasing;
  if (desc.samples == VK_SAMPLE_COUNT_1_BIT) return AntiAliasing::Analytic;
  if (desc.compositing == Compositing::Srgb && blendsInLinearLight(desc.colorFormat)) return AntiAliasing::Analytic;
  return defaultMsaaAntiAliasing(ctx);
}

Renderer defaultRenderer(const Context& ctx, Renderer requested) {
  if (requested != Renderer::Auto) return requested;
  if (!ctx.features.multiDrawIndirect) return Renderer::Mesh;  // the only one the device can draw
  if (!ctx.features.meshShader) return Renderer::Indirect;
  // CPU devices: the indirect renderer measured 0.64-0.94x the mesh path's GPU time on lavapipe
  // in every scene and mode (docs/PERFORMANCE.md "Renderers").
  return ctx.properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU ? Renderer::Indirect : Renderer::Mesh;
}

const char* rendererName(Renderer r) {
  switch (r) {
    case Renderer::Mesh: return "mesh";
    case Renderer::Indirect: return "indirect";
    default: return "auto";
  }
}

bool parseRenderer(std::string_view name, Renderer& out) {
  for (Renderer r : {Renderer::Auto, Renderer::Mesh, Renderer::Indirect})
    if (name == rendererName(r)) {
      out = r;
      return true;
    }
  return false;
}

Expected<TextPipeline> createTextPipeline(const Context& ctx, const TextPipelineDesc& requested) {
  TextPipelineDesc desc = requested;
  desc.antiAliasing = defaultAntiAliasing(ctx, requested);
  desc.renderer = defaultRenderer(ctx, requested.renderer);
  if (desc.renderer == Renderer::Mesh && !ctx.features.meshShader)
    return Error{std::string(ctx.properties.deviceName) +
                 " was not created with VK_EXT_mesh_shader (meshShader, taskShader): use Renderer::Indirect or "
                 "Renderer::Auto"};
  if (desc.renderer == Renderer::Indirect && !ctx.features.multiDrawIndirect)
    return Error{"Renderer::Indirect needs multiDrawIndirect and drawIndirectFirstInstance, which " +
                 std::string(ctx.properties.deviceName) + " was not created with"};
  const bool bary = desc.path == BarycentricPath::Extension && desc.renderer == Renderer::Mesh;
  if (bary && !ctx.features.barycentrics)
    return Error{std::string(ctx.properties.deviceName) + " has no VK_KHR_fragment_shader_barycentric"};
  if (!(ctx.limits.colorSampleCounts & desc.samples))
    return Error{"MSAA " + std::to_string(desc.samples) + "x is not offered by " + ctx.properties.deviceName};
  if (Status depth = checkDepth(ctx, desc); !depth) return Error{depth.error()};
  if (!desc.renderPass && !ctx.features.dynamicRendering)
    return Error{std::string(ctx.properties.deviceName) +
                 " was not created with dynamicRendering: give TextPipelineDesc::renderPass (the engine's render "
                 "pass) or enable the feature"};
  if (desc.antiAliasing == AntiAliasing::SampleShading && !ctx.features.sampleRateShading)
    return Error{"AntiAliasing::SampleShading needs the sampleRateShading feature, which " +
                 std::string(ctx.properties.deviceName) +
                 " was not created with (use SampleMask or Analytic, or enable it)"};
  const bool mask = desc.antiAliasing == AntiAliasing::SampleMask;
  const bool analytic = desc.antiAliasing == AntiAliasing::Analytic;
  if (mask && desc.samples > VK_SAMPLE_COUNT_8_BIT) return Error{"the sample-mask path handles up to 8 samples"};
  const bool correct = desc.compositing == Compositing::Srgb && blendsInLinearLight(desc.colorFormat);
  if (correct && !analytic)
    return Error{"sRGB compositing on a target that blends in linear light (format " +
                 std::to_string(int(desc.colorFormat)) +
                 ") needs AntiAliasing::Analytic (coverage corrected by the colour's luminance); with MSAA use a "
                 "UNORM view of the target or Compositing::Linear"};

  if (desc.renderer == Renderer::Indirect) return detail::createIndirectTextPipeline(ctx, desc);
  TextPipeline p;
  p.desc = desc;
  // The fragment shader reads clip rectangles from the run table.
  p.layout = createPipelineLayout(ctx, sizeof(gpu::TextPush), kTextPushStages);
  PipelineDesc pd = detail::textPipelineState(desc, p.layout);
  detail::specializeText(pd, desc);
  if (analytic) {
    p.pipeline = createMeshPipeline(ctx, pd, shaderCode(text_task), shaderCode(text_mesh_analytic),
                                    shaderCode(text_analytic_frag));
    return p;
  }
  const ShaderCode frag = mask ? (bary ? shaderCode(text_frag_mask_bary) : shaderCode(text_frag_mask))
                               : (bary ? shaderCode(text_frag_bary) : shaderCode(text_frag));
  p.pipeline = createMeshPipeline(ctx, pd, shaderCode(text_task),
                                  bary ? shaderCode(text_mesh_bary) : shaderCode(text_mesh), frag);
  return p;
}

void destroyTextPipeline(const Context& ctx, TextPipeline& p) {
  destroyPipeline(ctx, p.pipeline, p.layout);
  VkPipelineLayout noLayout = VK_NULL_HANDLE;
  for (VkPipeline& cull : p.cull) destroyPipeline(ctx, cull, noLayout);
  VkPipeline noPipeline = VK_NULL_HANDLE;
  destroyPipeline(ctx, noPipeline, p.cullLayout);
  p = TextPipeline{};
}

// ---- per frame ------------------------------------------------------------------------------

TextDrawInfo recordText(const Context& ctx, Frame& frame, const TextPipeline& pipeline, const GpuGlyphTables& tables,
                        std::span<const gpu::GpuCharacter> characters, std::span<const gpu::GpuRun> runs,
                        uint32_t viewportWidth, uint32_t viewportHeight) {
  if (characters.empty()) return TextDrawInfo{};
  if (pipeline.desc.renderer != Renderer::Mesh)  // its culling pass must come before the rendering pass
    vkCheckFailed("recordText: the pipeline is Renderer::Indirect: record recordTextCulling before the rendering "
                  "pass and recordTextIndirectDraw inside it",
                  VK_ERROR_FEATURE_NOT_PRESENT, __FILE__, __LINE__);
  const UploadSlice chars = allocateUpload(ctx, frame.upload, characters.size_bytes(), 16);
  std::memcpy(chars.data, characters.data(), characters.size_bytes());
  const UploadSlice runSlice = allocateUpload(ctx, frame.upload, std::max<size_t>(runs.size_bytes(), 16), 16);
  std::memcpy(runSlice.data, runs.data(), runs.size_bytes());
  return recordTextMeshDraw(ctx, frame.cmd, pipeline, tables, chars.address, uint32_t(characters.size()),
                            runSlice.address, runs.size(), viewportWidth, viewportHeight);
}

TextDrawInfo recordTextMeshDraw(const Context& ctx, VkCommandBuffer cmd, const TextPipeline& pipeline,
                                const GpuGlyphTables& tables, VkDeviceAddress characters, uint32_t characterCount,
                                VkDeviceAddress runs, size_t runCount, uint32_t viewportWidth,
                                uint32_t viewportHeight) {
  TextDrawInfo info;
  info.characters = characterCount;
  if (characterCount == 0) return info;
  if (pipeline.desc.antiAliasing == AntiAliasing::Analytic && characterCount > MT_ANALYTIC_MAX_CHARACTERS)
    vkCheckFailed("recordText: more characters than the analytic per-primitive word can index",
                  VK_ERROR_TOO_MANY_OBJECTS, __FILE__, __LINE__);
  if (runCount > MT_MAX_RUNS)  // the run index must fit the per-primitive word
    vkCheckFailed("recordText: more runs than the per-primitive word can index", VK_ERROR_TOO_MANY_OBJECTS, __FILE__,
                  __LINE__);

  // Task grid: one workgroup per MT_TASK_WORKGROUP_SIZE characters, linearized over 2D
  // within maxTaskWorkGroupCount (10 million characters need 312,500 workgroups, more than
  // one dimension's 65,535 on the H100). The fewest rows, then the narrowest width that
  // holds them, so padding workgroups (which exit at once) are fewer than the rows:
  // 312,500 = 62,500 x 5 exactly, where a full-width 65,536 x 5 grid would launch 15,180 more.
  const uint64_t groups = (uint64_t(characterCount) + MT_TASK_WORKGROUP_SIZE - 1) / MT_TASK_WORKGROUP_SIZE;
  const uint64_t maxX = ctx.limits.maxTaskWorkGroupCount[0];
  const uint64_t rows = (groups + maxX - 1) / maxX;
  info.taskGroupsY = uint32_t(rows);
  info.taskGroupsX = uint32_t((groups + rows - 1) / rows);
  if (info.taskGroupsY > ctx.limits.maxTaskWorkGroupCount[1] ||
      uint64_t(info.taskGroupsX) * info.taskGroupsY > ctx.limits.maxTaskWorkGroupTotalCount)
    vkCheckFailed("recordText: more characters than one draw can launch on this device", VK_ERROR_TOO_MANY_OBJECTS,
                  __FILE__, __LINE__);

  gpu::TextPush push = detail::textPush(tables, characters, info.characters, runs, viewportWidth, viewportHeight);
  push.taskGroupsX = info.taskGroupsX;

  ctx.vk.CmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.pipeline);
  ctx.vk.CmdPushConstants(cmd, pipeline.layout, kTextPushStages, 0, sizeof(push), &push);
  ctx.vk.CmdDrawMeshTasksEXT(cmd, info.taskGroupsX, info.taskGroupsY, 1);
  return info;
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

bool blendsInLinearLight(VkFormat f) {
  switch (f) {
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_B8G8R8A8_SRGB:
    case VK_FORMAT_A8B8G8R8_SRGB_PACK32:
    case VK_FORMAT_R16G16B16A16_SFLOAT:
    case VK_FORMAT_R32G32B32A32_SFLOAT:
    case VK_FORMAT_B10G11R11_UFLOAT_PACK32: return true;
    default: return false;
  }
}

float srgbToLinear(float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); }

gpu::vec4 premultipliedColor(const float srgb[4], float alphaScale, bool linear) {
  const float a = srgb[3] * alphaScale;
  auto c = [&](float v) { return (linear ? srgbToLinear(v) : v) * a; };
  return {c(srgb[0]), c(srgb[1]), c(srgb[2]), a};
}

void appendLayoutCharacters(const TextLayout& layout, std::span<const uint32_t> fontBases, uint32_t run,
                            std::vector<gpu::GpuCharacter>& out) {
  for (const GlyphPlacement& g : layout.glyphs)
    out.push_back({{float(g.x), float(g.y)}, fontBases[g.font] + g.glyphId, run});
}

}  // namespace meshtext
