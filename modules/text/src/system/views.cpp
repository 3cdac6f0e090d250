// Several views per frame (text_system.h, "Several views"): the gather makes the characters
// and the runs of views[0]; every later view gets runs of its own from what the gather
// recorded (docs/DESIGN.md §2 "Views"), so nothing is laid out or uploaded twice:
//   world labels   placed again for the view's camera (labelPose / labelRun, the gather's own
//                  functions): billboard axes, constant pixel size, fading, behind the camera;
//   world art      its model matrix (run space -> world) under the view's view-projection;
//   HUD runs       pixels of views[0]'s framebuffer mapped to pixels of the view's, so that a
//                  HUD position stays the same number of pixels from the top left.
// A run a view does not draw is culled there (its transform is zero: every corner has w = 0,
// which the task shader culls).
#include <algorithm>
#include <cmath>
#include <cstring>

#include "text_system_state.h"

namespace meshtext {

namespace {

// Clip space of a w0 x h0 framebuffer to that of a w x h one, keeping pixel positions:
// ndc' = (ndc + 1) w0 / w - 1 (homogeneous: times w).
glm::mat4 pixelRemap(const TextView& from, const TextView& to) {
  const float sx = float(from.width) / float(to.width), sy = float(from.height) / float(to.height);
  glm::mat4 r(1.0f);
  r[0][0] = sx;
  r[1][1] = sy;
  r[3][0] = sx - 1.0f;
  r[3][1] = sy - 1.0f;
  return r;
}

void remapRun(gpu::GpuRun& run, const glm::mat4& remap) {
  glm::mat4 m;
  std::memcpy(&m[0][0], run.transform.m, sizeof(run.transform.m));
  m = remap * m;
  std::memcpy(run.transform.m, &m[0][0], sizeof(run.transform.m));
}

}  // namespace

gpu::GpuRun culledRun() {
  gpu::GpuRun run{};  // transform zero: w = 0 at every corner
  run.clip = {1, 1, 0, 0};
  run.flags = MT_RUN_WORLD;
  return run;
}

void beginViews(TextSystem& sys, std::span<const TextView> views) {
  sys.views.assign(views.begin(), views.end());
  sys.viewBases.clear();
  for (const TextView& v : views) sys.viewBases.push_back(viewBasis(v));
  sys.viewRuns.resize(views.size() - 1);
  sys.labelSources.clear();
  sys.labelRich.clear();
  sys.artSources.clear();
}

bool labelInLaterView(const TextSystem& sys, const LabelItem& label) {
  LabelPose pose;
  for (size_t v = 1; v < sys.views.size(); ++v)
    if (labelPose(label, sys.views[v], sys.viewBases[v], pose)) return true;
  return false;
}

float nearestCameraDistance(const TextSystem& sys, glm::vec3 position) {
  float nearest = INFINITY;
  for (const TextView& v : sys.views) nearest = std::min(nearest, glm::length(position - v.cameraPosition));
  return nearest;
}

void placeLaterViews(TextSystem& sys, const TextFrameItems& items) {
  for (size_t v = 1; v < sys.views.size(); ++v) {
    std::vector<gpu::GpuRun>& runs = sys.viewRuns[v - 1];
    runs.assign(sys.runs.begin(), sys.runs.end());
    const ViewBasis& vb = sys.viewBases[v];
    for (const LabelSource& source : sys.labelSources) {
      const LabelItem& label = items.labels[source.item];
      LabelPose pose;
      if (!labelPose(label, sys.views[v], vb, pose)) {
        runs[source.run] = culledRun();
        continue;
      }
      const gpu::GpuRun base = labelRun(sys, label, pose, vb, source.ax, source.ay);
      runs[source.run] = source.rich == UINT32_MAX
                             ? labelPassRun(sys, label, source.pass, pose.fade, base)
                             : richPassRun(sys, base, sys.labelRich[source.rich], label.effects, label.color, pose.fade,
                                           source.layerStep, sys.depth.nearer(sys.depth.bias / 4));
    }
    for (const ArtSource& source : sys.artSources) {
      const std::span<gpu::GpuRun> artRuns = std::span(runs).subspan(source.firstRun, source.runCount);
      placeWorldArt(sys.depth, vb.viewProj * source.model, artRuns);
      blurArtRuns(sys.arts[source.art], sys.tables, artRuns, sys.views[v].width, sys.views[v].height);
    }
    const glm::mat4 remap = pixelRemap(sys.views[0], sys.views[v]);
    for (size_t r = sys.firstHudRun; r < runs.size(); ++r) remapRun(runs[r], remap);
  }
}

}  // namespace meshtext
