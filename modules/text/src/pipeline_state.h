// Internal (not installed): the pipeline state every text path shares.
#pragma once

#include "meshtext/text.h"

namespace meshtext::detail {

// The target's formats and samples, premultiplied-alpha blending, and strict LESS with depth
// writes: within a run (one depth slice) the first write wins, so overlapping glyphs of
// translucent text are blended once (DESIGN.md §2). `minSampleShading` 1 evaluates the
// fragment shader per sample, 0 once per pixel.
inline PipelineDesc textPipelineState(const TextPipelineDesc& desc, VkPipelineLayout layout, float minSampleShading) {
  PipelineDesc pd;
  pd.layout = layout;
  pd.colorFormat = desc.colorFormat;
  pd.depthFormat = desc.depthFormat;
  pd.samples = desc.samples;
  pd.minSampleShading = minSampleShading;
  pd.blend = BlendMode::PremultipliedAlpha;
  pd.depthTest = desc.depthFormat != VK_FORMAT_UNDEFINED;
  pd.depthWrite = pd.depthTest;
  pd.depthCompare = VK_COMPARE_OP_LESS;
  return pd;
}

}  // namespace meshtext::detail
