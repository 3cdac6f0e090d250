// Pipelines in one call each (docs/CONTRIBUTING.md §5): the mesh pipeline (task/mesh/fragment)
// and the classic vertex pipeline, sharing every fixed-function struct below, and compute.
#include <cstring>
#include <string>
#include <vector>

#include "meshtext/engine.h"

namespace meshtext {

namespace {

VkShaderModule createModule(const Context& ctx, ShaderCode code) {
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = code.bytes;
  info.pCode = code.words;
  VkShaderModule m;
  VK_CHECK(ctx.vk.CreateShaderModule(ctx.device, &info, ctx.hostAllocator, &m));
  return m;
}

struct Stages {
  std::vector<VkPipelineShaderStageCreateInfo> infos;
  std::vector<VkShaderModule> modules;
  VkSpecializationInfo spec{};
};

void addStage(const Context& ctx, Stages& s, const PipelineDesc& desc, VkShaderStageFlagBits stage, ShaderCode code) {
  if (!code.words) return;
  VkShaderModule m = createModule(ctx, code);
  s.modules.push_back(m);
  VkPipelineShaderStageCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
  info.stage = stage;
  info.module = m;
  info.pName = "main";
  info.pSpecializationInfo = desc.specialization.empty() ? nullptr : &s.spec;
  s.infos.push_back(info);
}

VkPipeline build(const Context& ctx, const PipelineDesc& desc, Stages& stages,
                 const VkPipelineVertexInputStateCreateInfo* vertexInput,
                 const VkPipelineInputAssemblyStateCreateInfo* inputAssembly) {
  VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport.viewportCount = 1;
  viewport.scissorCount = 1;

  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = desc.cullMode;
  raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  raster.lineWidth = 1.0f;

  VkPipelineMultisampleStateCreateInfo ms{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  ms.rasterizationSamples = desc.samples;
  ms.sampleShadingEnable = desc.minSampleShading > 0 ? VK_TRUE : VK_FALSE;
  ms.minSampleShading = desc.minSampleShading;

  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = desc.depthTest ? VK_TRUE : VK_FALSE;
  depth.depthWriteEnable = desc.depthWrite ? VK_TRUE : VK_FALSE;
  depth.depthCompareOp = desc.depthCompare;

  VkPipelineColorBlendAttachmentState blend{};
  blend.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                         VK_COLOR_COMPONENT_A_BIT;
  if (desc.blend == BlendMode::PremultipliedAlpha) {
    // out = src + (1 - src.a) * dst, for colour and alpha alike (premultiplied "over").
    blend.blendEnable = VK_TRUE;
    blend.srcColorBlendFactor = VK_BLEND_FACTOR_ONE;
    blend.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    blend.colorBlendOp = VK_BLEND_OP_ADD;
    blend.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
    blend.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    blend.alphaBlendOp = VK_BLEND_OP_ADD;
  }
  VkPipelineColorBlendStateCreateInfo cb{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  cb.attachmentCount = 1;
  cb.pAttachments = &blend;

  VkDynamicState dyn[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
  VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dynamic.dynamicStateCount = 2;
  dynamic.pDynamicStates = dyn;

  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachmentFormats = &desc.colorFormat;
  rendering.depthAttachmentFormat = desc.depthFormat;

  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO,
                                    desc.renderPass ? nullptr : &rendering};
  info.renderPass = desc.renderPass;  // ignored (null) with dynamic rendering
  info.subpass = desc.subpass;
  info.stageCount = static_cast<uint32_t>(stages.infos.size());
  info.pStages = stages.infos.data();
  info.pVertexInputState = vertexInput;
  info.pInputAssemblyState = inputAssembly;
  info.pViewportState = &viewport;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &ms;
  info.pDepthStencilState = desc.depthFormat != VK_FORMAT_UNDEFINED ? &depth : nullptr;
  info.pColorBlendState = &cb;
  info.pDynamicState = &dynamic;
  info.layout = desc.layout;

  VkPipeline pipeline;
  VK_CHECK(ctx.vk.CreateGraphicsPipelines(ctx.device, desc.cache, 1, &info, ctx.hostAllocator, &pipeline));
  for (VkShaderModule m : stages.modules) ctx.vk.DestroyShaderModule(ctx.device, m, ctx.hostAllocator);
  return pipeline;
}

Stages makeStages(const PipelineDesc& desc) {
  Stages s;
  s.spec.mapEntryCount = static_cast<uint32_t>(desc.specialization.size());
  s.spec.pMapEntries = desc.specialization.data();
  s.spec.dataSize = desc.specializationData.size();
  s.spec.pData = desc.specializationData.data();
  return s;
}

}  // namespace

VkPipeline createMeshPipeline(const Context& ctx, const PipelineDesc& desc, ShaderCode task, ShaderCode mesh,
                              ShaderCode fragment) {
  Stages s = makeStages(desc);
  addStage(ctx, s, desc, VK_SHADER_STAGE_TASK_BIT_EXT, task);
  addStage(ctx, s, desc, VK_SHADER_STAGE_MESH_BIT_EXT, mesh);
  addStage(ctx, s, desc, VK_SHADER_STAGE_FRAGMENT_BIT, fragment);
  return build(ctx, desc, s, nullptr, nullptr);
}

VkPipeline createVertexPipeline(const Context& ctx, const PipelineDesc& desc, const VertexInput& input,
                                ShaderCode vertex, ShaderCode fragment) {
  Stages s = makeStages(desc);
  addStage(ctx, s, desc, VK_SHADER_STAGE_VERTEX_BIT, vertex);
  addStage(ctx, s, desc, VK_SHADER_STAGE_FRAGMENT_BIT, fragment);
  VkPipelineVertexInputStateCreateInfo vi{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vi.vertexBindingDescriptionCount = static_cast<uint32_t>(input.bindings.size());
  vi.pVertexBindingDescriptions = input.bindings.data();
  vi.vertexAttributeDescriptionCount = static_cast<uint32_t>(input.attributes.size());
  vi.pVertexAttributeDescriptions = input.attributes.data();
  VkPipelineInputAssemblyStateCreateInfo ia{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  ia.topology = input.topology;
  return build(ctx, desc, s, &vi, &ia);
}

VkPipeline createComputePipeline(const Context& ctx, const PipelineDesc& desc, ShaderCode compute) {
  Stages s = makeStages(desc);
  addStage(ctx, s, desc, VK_SHADER_STAGE_COMPUTE_BIT, compute);
  VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  info.stage = s.infos[0];
  info.layout = desc.layout;
  VkPipeline pipeline;
  VK_CHECK(ctx.vk.CreateComputePipelines(ctx.device, desc.cache, 1, &info, ctx.hostAllocator, &pipeline));
  for (VkShaderModule m : s.modules) ctx.vk.DestroyShaderModule(ctx.device, m, ctx.hostAllocator);
  return pipeline;
}

void destroyPipeline(const Context& ctx, VkPipeline& pipeline, VkPipelineLayout& layout) {
  if (pipeline) ctx.vk.DestroyPipeline(ctx.device, pipeline, ctx.hostAllocator);
  if (layout) ctx.vk.DestroyPipelineLayout(ctx.device, layout, ctx.hostAllocator);
  pipeline = VK_NULL_HANDLE;
  layout = VK_NULL_HANDLE;
}

namespace {

// Why `data` cannot start a cache on this device (empty: it can), from its header
// (VkPipelineCacheHeaderVersionOne: length, version, vendorID, deviceID, pipelineCacheUUID).
std::string cacheDataMismatch(const Context& ctx, std::span<const uint8_t> data) {
  auto word = [&](size_t at) {
    uint32_t v;
    std::memcpy(&v, data.data() + at, sizeof v);
    return v;
  };
  constexpr size_t headerBytes = 16 + VK_UUID_SIZE;
  if (data.size() < headerBytes)
    return "pipeline cache data of " + std::to_string(data.size()) + " bytes is shorter than its header";
  if (word(0) < headerBytes || word(0) > data.size())
    return "pipeline cache header length " + std::to_string(word(0)) + " is out of range";
  if (word(4) != VK_PIPELINE_CACHE_HEADER_VERSION_ONE)
    return "pipeline cache header version " + std::to_string(word(4)) + " is not 1";
  if (word(8) != ctx.properties.vendorID || word(12) != ctx.properties.deviceID)
    return "pipeline cache data is for another device (vendor " + std::to_string(word(8)) + ", device " +
           std::to_string(word(12)) + ")";
  if (std::memcmp(data.data() + 16, ctx.properties.pipelineCacheUUID, VK_UUID_SIZE) != 0)
    return "pipeline cache data is for another driver version (pipelineCacheUUID differs)";
  return {};
}

}  // namespace

VkPipelineCache createPipelineCache(const Context& ctx, std::span<const uint8_t> data, std::string* ignored) {
  std::string why = data.empty() ? std::string() : cacheDataMismatch(ctx, data);
  VkPipelineCacheCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
  if (!data.empty() && why.empty()) {
    info.initialDataSize = data.size();
    info.pInitialData = data.data();
  }
  if (ignored) *ignored = why;
  VkPipelineCache cache = VK_NULL_HANDLE;
  VK_CHECK_CTX(ctx, ctx.vk.CreatePipelineCache(ctx.device, &info, ctx.hostAllocator, &cache),
               "creating a pipeline cache");
  return cache;
}

std::vector<uint8_t> pipelineCacheData(const Context& ctx, VkPipelineCache cache) {
  std::vector<uint8_t> data;
  for (int attempt = 0; attempt < 4; ++attempt) {  // the cache may grow between the two calls
    size_t size = 0;
    VK_CHECK(ctx.vk.GetPipelineCacheData(ctx.device, cache, &size, nullptr));
    data.resize(size);
    VkResult r = ctx.vk.GetPipelineCacheData(ctx.device, cache, &size, data.data());
    if (r == VK_INCOMPLETE) continue;
    VK_CHECK(r);
    data.resize(size);
    return data;
  }
  vkCheckFailed("vkGetPipelineCacheData (the cache kept growing)", VK_INCOMPLETE, __FILE__, __LINE__);
}

void destroyPipelineCache(const Context& ctx, VkPipelineCache& cache) {
  if (cache) ctx.vk.DestroyPipelineCache(ctx.device, cache, ctx.hostAllocator);
  cache = VK_NULL_HANDLE;
}

VkPipelineLayout createPipelineLayout(const Context& ctx, uint32_t pushConstantBytes, VkShaderStageFlags pushStages,
                                      std::span<const VkDescriptorSetLayout> setLayouts) {
  VkPushConstantRange range{pushStages, 0, pushConstantBytes};
  VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  info.setLayoutCount = static_cast<uint32_t>(setLayouts.size());
  info.pSetLayouts = setLayouts.data();
  info.pushConstantRangeCount = pushConstantBytes ? 1 : 0;
  info.pPushConstantRanges = pushConstantBytes ? &range : nullptr;
  VkPipelineLayout layout;
  VK_CHECK(ctx.vk.CreatePipelineLayout(ctx.device, &info, ctx.hostAllocator, &layout));
  return layout;
}

}  // namespace meshtext
