// The text system's depth slices in the pipeline's depth convention (renderer.h, "Depth
// conventions"; docs/DESIGN.md §2 "Depth slices"): where HUD runs, always-visible world labels
// and art go, and how far depth-tested ones are biased towards the camera.
#include <cstring>

#include "text_system_state.h"

namespace meshtext {

namespace {
// Standard Z, as the pipeline was first written for: HUD runs below 1e-3, always-visible world
// labels at 2e-3, their art between 2e-3 and 1.5e-3, depth-tested ones 1e-6 nearer than
// their anchor. Distinct slices: about 8 million HUD runs in D32_SFLOAT near 0, about 16,000
// where the values lie near 1 (reversed Z: float spacing 6e-8) or in 24-bit UNORM (6e-8).
constexpr float kHudDepth = 1e-3f;
// 16-bit UNORM steps are 1.5e-5: 1e-3 would hold 65 slices. 1024 steps (1/64) hold 1024 HUD runs
// and end 1.6 mm past a 10 cm near plane.
constexpr float kHudDepth16 = 1024.0f / 65535.0f;
}  // namespace

DepthSlices depthSlices(const TextPipelineDesc& desc) {
  DepthSlices d;
  d.reversed = reversedDepth(desc);
  const bool unorm16 = desc.depthFormat == VK_FORMAT_D16_UNORM || desc.depthFormat == VK_FORMAT_D16_UNORM_S8_UINT;
  d.hud = unorm16 ? kHudDepth16 : kHudDepth;
  d.alwaysVisible = 2 * d.hud;
  d.alwaysVisibleArtNear = 1.5f * d.hud;
  // Two steps of the format at least, so the bias survives quantization.
  d.bias = unorm16 ? 2.0f / 65535.0f : 1e-6f;
  return d;
}

void placeWorldArt(const DepthSlices& depth, const glm::mat4& clipFromRun, std::span<gpu::GpuRun> runs) {
  for (size_t k = 0; k < runs.size(); ++k) {
    // z' = z -+ bias w: nearer by `bias` in NDC after the divide, for either convention.
    const float bias = depth.nearer(float(k + 1) * depth.bias);
    glm::mat4 biased = clipFromRun;
    for (int c = 0; c < 4; ++c) biased[c][2] -= bias * biased[c][3];
    std::memcpy(runs[k].transform.m, &biased[0][0], sizeof(runs[k].transform.m));
  }
}

}  // namespace meshtext
