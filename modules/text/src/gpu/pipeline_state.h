// Internal (not installed): the pipeline state every text path shares.
#pragma once

#include <cstring>

#include "meshtext/text.h"

namespace meshtext::detail {

// The target's formats and samples, premultiplied-alpha blending, and a strict compare (LESS,
// or GREATER for reversed Z) with depth writes: within a run (one depth slice) the first write wins, so overlapping glyphs of
// translucent text are blended once (docs/DESIGN.md §2). The anti-aliasing mode of
// curve_test.glsl: sample-rate shading (minSampleShading 1) or once per pixel with
// gl_SampleMask (minSampleShading 0; the sample count is specialization constant 0); analytic
// coverage once per pixel.
inline PipelineDesc textPipelineState(const TextPipelineDesc& desc, VkPipelineLayout layout) {
  // Only SampleShading runs per sample; SampleMask and Analytic run once per pixel.
  const float minSampleShading = desc.antiAliasing == AntiAliasing::SampleShading ? 1.0f : 0.0f;
  PipelineDesc pd;
  pd.layout = layout;
  pd.colorFormat = desc.colorFormat;
  pd.depthFormat = desc.depthFormat;
  pd.samples = desc.samples;
  pd.minSampleShading = minSampleShading;
  pd.blend = BlendMode::PremultipliedAlpha;
  pd.depthTest = desc.depthFormat != VK_FORMAT_UNDEFINED;
  pd.depthWrite = pd.depthTest;
  pd.depthCompare = desc.depthCompare;
  pd.renderPass = desc.renderPass;
  pd.subpass = desc.subpass;
  pd.cache = desc.pipelineCache;
  const uint32_t samples = uint32_t(desc.samples);
  pd.specialization = {{0, 0, sizeof(uint32_t)}};
  pd.specializationData.resize(sizeof(uint32_t));
  std::memcpy(pd.specializationData.data(), &samples, sizeof(uint32_t));
  return pd;
}

// The specialization constants of the text shaders (both renderers): 1 packing (task), 3
// analytic (task, culling pass), 4 coverage correction (analytic fragment), 5 summing touching
// glyphs (mesh, culling pass), 6 the cell grid's fast path (analytic fragment), 7 the area
// grid of soft shadows (both fragment shaders), after
// textPipelineState's 0 (samples).
inline void specializeText(PipelineDesc& pd, const TextPipelineDesc& desc) {
  auto specialize = [&](uint32_t id, VkBool32 value) {
    pd.specialization.push_back({id, uint32_t(pd.specializationData.size()), sizeof(VkBool32)});
    pd.specializationData.resize(pd.specializationData.size() + sizeof(VkBool32));
    std::memcpy(pd.specializationData.data() + pd.specializationData.size() - sizeof(VkBool32), &value,
                sizeof(VkBool32));
  };
  specialize(1, desc.packGlyphlets);
  specialize(3, desc.antiAliasing == AntiAliasing::Analytic);
  specialize(4, desc.compositing == Compositing::Srgb && blendsInLinearLight(desc.colorFormat));
  specialize(5, desc.depthFormat != VK_FORMAT_UNDEFINED);
  specialize(6, desc.analyticCellGrid);
  specialize(7, desc.blurAreaGrid);
}

// The push constants of both renderers' draws (TextPush; taskGroupsX is the mesh path's).
inline gpu::TextPush textPush(const GpuGlyphTables& tables, VkDeviceAddress characters, uint32_t characterCount,
                              VkDeviceAddress runs, uint32_t viewportWidth, uint32_t viewportHeight) {
  gpu::TextPush push{};
  push.characters = characters;
  push.runs = runs;
  push.entries = tables.entries.address;
  push.glyphlets = tables.glyphlets.address;
  push.vertices = tables.vertices.address;
  push.triangles = tables.triangles.address;
  push.bands = tables.bands.address;
  push.curves = tables.curves.address;
  push.paints = tables.paints.address;
  push.paintStops = tables.paintStops.address;
  push.characterCount = characterCount;
  push.viewport = {float(viewportWidth), float(viewportHeight)};
  return push;
}

// Renderer::Indirect's pipelines for a checked, resolved desc (gpu/indirect_text.cpp).
TextPipeline createIndirectTextPipeline(const Context& ctx, const TextPipelineDesc& desc);

}  // namespace meshtext::detail
