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
  const uint32_t samples = uint32_t(desc.samples);
  pd.specialization = {{0, 0, sizeof(uint32_t)}};
  pd.specializationData.resize(sizeof(uint32_t));
  std::memcpy(pd.specializationData.data(), &samples, sizeof(uint32_t));
  return pd;
}

}  // namespace meshtext::detail
