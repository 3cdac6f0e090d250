#include "support/text_scene.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#define GLM_FORCE_DEPTH_ZERO_TO_ONE
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "support/coverage.h"
#include "support/fonts.h"
#include "support/vk_test.h"

namespace meshtext::test {

namespace {
const float kBlack[4] = {0, 0, 0, 1};

// Column-major run transform restricted to the plane z = 0: [X Y W] = H [x y 1].
struct Homography {
  double h[3][3];
};
Homography planeHomography(const float* m) { return {{{m[0], m[4], m[12]}, {m[1], m[5], m[13]}, {m[3], m[7], m[15]}}}; }
Homography inverse(const Homography& a) {
  const auto& h = a.h;
  const double det = h[0][0] * (h[1][1] * h[2][2] - h[1][2] * h[2][1]) -
                     h[0][1] * (h[1][0] * h[2][2] - h[1][2] * h[2][0]) +
                     h[0][2] * (h[1][0] * h[2][1] - h[1][1] * h[2][0]);
  Homography r;
  r.h[0][0] = (h[1][1] * h[2][2] - h[1][2] * h[2][1]) / det;
  r.h[0][1] = (h[0][2] * h[2][1] - h[0][1] * h[2][2]) / det;
  r.h[0][2] = (h[0][1] * h[1][2] - h[0][2] * h[1][1]) / det;
  r.h[1][0] = (h[1][2] * h[2][0] - h[1][0] * h[2][2]) / det;
  r.h[1][1] = (h[0][0] * h[2][2] - h[0][2] * h[2][0]) / det;
  r.h[1][2] = (h[0][2] * h[1][0] - h[0][0] * h[1][2]) / det;
  r.h[2][0] = (h[1][0] * h[2][1] - h[1][1] * h[2][0]) / det;
  r.h[2][1] = (h[0][1] * h[2][0] - h[0][0] * h[2][1]) / det;
  r.h[2][2] = (h[0][0] * h[1][1] - h[0][1] * h[1][0]) / det;
  return r;
}

// Run-space point (em) seen at pixel (x, y).
Vec2 pixelToRun(const TextScene& s, double x, double y) {
  const Homography inv = inverse(planeHomography(s.runs[0].transform.m));
  const double nx = 2 * x / s.width - 1, ny = 2 * y / s.height - 1;
  const double X = inv.h[0][0] * nx + inv.h[0][1] * ny + inv.h[0][2];
  const double Y = inv.h[1][0] * nx + inv.h[1][1] * ny + inv.h[1][2];
  const double W = inv.h[2][0] * nx + inv.h[2][1] * ny + inv.h[2][2];
  return {X / W, Y / W};
}

// Pixel of a run-space point.
Vec2 runToPixel(const TextScene& s, Vec2 p) {
  const Homography h = planeHomography(s.runs[0].transform.m);
  const double X = h.h[0][0] * p.x + h.h[0][1] * p.y + h.h[0][2];
  const double Y = h.h[1][0] * p.x + h.h[1][1] * p.y + h.h[1][2];
  const double W = h.h[2][0] * p.x + h.h[2][1] * p.y + h.h[2][2];
  return {(X / W + 1) * s.width / 2, (Y / W + 1) * s.height / 2};
}

double invUnitsPerEm(const TextScene& s) { return 1.0 / s.font.unitsPerEm; }

template <class F>
void forEachGlyphAt(const TextScene& s, Vec2 run, F&& f) {
  const double inv = invUnitsPerEm(s);
  for (size_t i = 0; i < s.text.characters.size(); ++i) {
    const gpu::GpuCharacter& c = s.text.characters[i];
    const GlyphOutline& g = s.outlines[s.text.glyphIds[i]];
    const Vec2 local{(run.x - c.pen.x) / inv, (run.y - c.pen.y) / inv};
    f(g, local);
  }
}
}  // namespace

bool loadTextScene(Context& ctx, TextScene& s, const std::string& fontPath, const std::string& utf8) {
  s.ctx = &ctx;
  s.tables.cellGrids = true;  // every mode's scene: analytic with and without the grid alike
  auto font = loadFont(fontPath);
  if (!font) {
    ADD_FAILURE() << font.error();
    return false;
  }
  s.font = *font;
  auto shaping = createShapingFont(fontBytes(s.font), 0, fontPath);
  if (!shaping) {
    ADD_FAILURE() << shaping.error();
    return false;
  }
  s.shaping = *shaping;
  s.slot = addFont(s.tables, s.font);
  const LayoutFont chain[1] = {{&s.shaping}};
  layoutParagraphs(chain, utf8, {}, s.text.layout);
  appendLayoutCharacters(s.text.layout, {&s.slot.base, 1}, 0, s.text.characters);
  for (const GlyphPlacement& g : s.text.layout.glyphs) s.text.glyphIds.push_back(g.glyphId);
  std::vector<GlyphBuildError> errors;
  buildGlyphs(s.tables, s.slot, s.text.glyphIds, &errors);
  for (const auto& e : errors) ADD_FAILURE() << e.message;
  syncGlyphTables(ctx, s.gpu, s.tables);
  s.outlines.resize(s.font.glyphCount);
  s.baseline.glyphs.resize(s.slot.base + s.font.glyphCount);
  for (uint32_t id : s.text.glyphIds) {
    if (!s.outlines[id].outline.contours.empty()) continue;
    auto o = loadGlyphOutline(s.font, id);
    if (!o) continue;
    s.outlines[id] = *o;
    auto m = buildGlyphMesh(o->outline, s.slot.options);
    if (m) setBaselineGlyph(s.baseline, s.slot.base + id, *m, float(invUnitsPerEm(s)));
  }
  return errors.empty();
}

void destroyTextScene(TextScene& s) {
  if (s.ctx) destroyGpuGlyphTables(*s.ctx, s.gpu);
  destroyShapingFont(s.shaping);
}

void placeHud(TextScene& s, double size) {
  const TextLayout& l = s.text.layout;
  s.width = uint32_t(std::ceil(32 + l.width * size));
  s.height = uint32_t(std::ceil(32 + l.height * size));
  s.runs = {hudRun(16.0f, float(16 + l.ascender * size), float(size), s.width, s.height, kBlack, 0.5f)};
}

void placePerspective(TextScene& s, uint32_t width, uint32_t height) {
  s.width = width;
  s.height = height;
  glm::mat4 proj = glm::perspective(glm::radians(40.0f), float(width) / float(height), 0.1f, 100.0f);
  proj[1][1] *= -1;  // Vulkan: y down in NDC
  const glm::mat4 view = glm::lookAt(glm::vec3(0.4f, -2.2f, 2.2f), glm::vec3(0, 0, 0), glm::vec3(0, 0, 1));
  const float k = 3.0f / float(std::max(1e-3, s.text.layout.width));  // the string spans 3 units
  const glm::mat4 model = glm::scale(glm::translate(glm::mat4(1), glm::vec3(-1.5f, 0, 0)), glm::vec3(k, k, k));
  const glm::mat4 m = proj * view * model;
  gpu::GpuRun r = hudRun(0, 0, 1, width, height, kBlack, 0.5f);
  std::memcpy(r.transform.m, glm::value_ptr(m), sizeof(r.transform.m));
  s.runs = {r};
}

std::vector<uint8_t> renderTextScene(TextScene& s, const RenderOptions& o) {
  if (o.antiAliasing != AntiAliasing::Analytic || !o.joinVariants || o.vertexBaseline)
    return renderText(*s.ctx, s.gpu, s.baseline, s.text.characters, s.runs, s.width, s.height, o);
  s.joined = s.text.characters;
  if (applyJoinVariants(s.tables, s.joins, s.joined) > 0) syncGlyphTables(*s.ctx, s.gpu, s.tables);
  return renderText(*s.ctx, s.gpu, s.baseline, s.joined, s.runs, s.width, s.height, o);
}

std::vector<uint8_t> renderText(Context& ctx, const GpuGlyphTables& gpu, const BaselineTables& baselineTables,
                                std::span<const gpu::GpuCharacter> characters, std::span<const gpu::GpuRun> sceneRuns,
                                uint32_t width, uint32_t height, const RenderOptions& o) {
  RenderTargetDesc desc{width, height, o.samples, o.format};
  if (!o.depth) desc.depthFormat = VK_FORMAT_UNDEFINED;
  auto target = createRenderTarget(ctx, desc);
  EXPECT_TRUE(target) << target.error();
  if (!target) return {};
  TextPipelineDesc pd;
  pd.colorFormat = desc.colorFormat;
  pd.depthFormat = desc.depthFormat;
  pd.samples = desc.samples;
  pd.path = o.path;
  pd.antiAliasing = o.antiAliasing;
  pd.packGlyphlets = o.packGlyphlets;
  pd.analyticCellGrid = o.cellGrid;
  pd.compositing = o.compositing;
  pd.renderer = o.renderer;
  std::vector<gpu::GpuRun> runs(sceneRuns.begin(), sceneRuns.end());
  for (gpu::GpuRun& r : runs) {
    std::memcpy(&r.color, o.color, sizeof(o.color));
    // Shift the image: NDC translation applied after the transform.
    const float tx = 2 * o.shiftX / width, ty = 2 * o.shiftY / height;
    for (int c = 0; c < 4; ++c) {
      r.transform.m[c * 4 + 0] += tx * r.transform.m[c * 4 + 3];
      r.transform.m[c * 4 + 1] += ty * r.transform.m[c * 4 + 3];
    }
  }
  TextPipeline pipeline;
  VertexBaseline baseline;
  if (o.vertexBaseline) {
    auto b = createVertexBaseline(ctx, pd, baselineTables);
    EXPECT_TRUE(b) << b.error();
    baseline = *b;
  } else {
    auto p = createTextPipeline(ctx, pd);
    EXPECT_TRUE(p) << p.error();
    pipeline = *p;
  }
  FrameRing ring = createFrameRing(ctx, 1);
  Frame& f = beginFrame(ctx, ring);
  // The mesh path's recordText, or the indirect renderer's culling pass before the rendering
  // pass and its draw inside.
  const bool indirect = !o.vertexBaseline && pipeline.desc.renderer == Renderer::Indirect;
  TextFrameData frame;
  if (indirect)
    frame = prepareTextFrame(ctx, f.cmd, FrameUpload{&f.upload}, pipeline, gpu, characters, runs, width, height);
  beginRendering(ctx, f.cmd, *target, ClearValues{{o.background, o.background, o.background, 1}});
  if (o.vertexBaseline) recordVertexBaseline(ctx, f.cmd, baseline, characters, runs);
  else if (indirect) recordTextFrame(ctx, f.cmd, pipeline, gpu, frame, width, height);
  else recordText(ctx, f, pipeline, gpu, characters, runs, width, height);
  endRendering(ctx, f.cmd, *target);
  recordReadback(ctx, f.cmd, *target);
  submitFrame(ctx, ring, f);
  waitFrames(ctx, ring);
  std::vector<uint8_t> red = redChannel(readPixels(ctx, *target));
  destroyFrameRing(ctx, ring);
  if (o.vertexBaseline) destroyVertexBaseline(ctx, baseline);
  else destroyTextPipeline(ctx, pipeline);
  destroyRenderTarget(ctx, *target);
  return red;
}

bool exactlyCovered(const TextScene& s, double x, double y) {
  bool covered = false;
  forEachGlyphAt(s, pixelToRun(s, x, y), [&](const GlyphOutline& g, Vec2 local) {
    if (covered || g.outline.contours.empty()) return;
    const GlyphMetrics& m = g.metrics;
    if (local.x < m.xMin || local.x > m.xMax || local.y < m.yMin || local.y > m.yMax) return;
    covered = insideOutline(g.outline, local);
  });
  return covered;
}

double distanceToOutline(const TextScene& s, double x, double y) {
  double best = 1e300;
  const double inv = invUnitsPerEm(s);
  for (size_t i = 0; i < s.text.characters.size(); ++i) {
    const gpu::GpuCharacter& c = s.text.characters[i];
    auto toPixel = [&](Vec2 l) { return runToPixel(s, {c.pen.x + l.x * inv, c.pen.y + l.y * inv}); };
    best = std::min(best, distanceToOutline(s.outlines[s.text.glyphIds[i]].outline, toPixel, x, y));
  }
  return best;
}

std::vector<uint8_t> exactSceneCoverage(const TextScene& s, VkSampleCountFlagBits samples) {
  const auto loc = standardSampleLocations(samples);
  std::vector<uint8_t> out(size_t(s.width) * s.height);
  for (uint32_t y = 0; y < s.height; ++y)
    for (uint32_t x = 0; x < s.width; ++x) {
      uint32_t inside = 0;
      for (const auto& l : loc) inside += exactlyCovered(s, x + l[0], y + l[1]);
      out[size_t(y) * s.width + x] = uint8_t(std::lround(255.0 * (loc.size() - inside) / loc.size()));
    }
  return out;
}

std::vector<uint8_t> sceneSamplesNearOutline(const TextScene& s, VkSampleCountFlagBits samples,
                                             const std::vector<uint8_t>& exact) {
  return samplesNearOutline(s.width, s.height, samples, exact,
                            [&](double x, double y) { return exactlyCovered(s, x, y); });
}

std::vector<uint8_t> freetypeCoverage(const TextScene& s) {
  // hudRun: pixel = (ox + size * em.x, oy - size * em.y).
  const float* m = s.runs[0].transform.m;
  const double size = m[0] * s.width / 2.0, ox = (m[12] + 1.0) * s.width / 2.0, oy = (m[13] + 1.0) * s.height / 2.0;
  return freetypeCoverage(s, size, ox, oy, 0);
}

std::vector<uint8_t> freetypeCoverage(const TextScene& s, double sizePx, double originX, double originY,
                                      double radians) {
  const RunPlacement run{&s.font, s.text.glyphIds, s.text.characters, sizePx, originX, originY};
  std::vector<Outline> outlines;
  Expected<std::vector<OutlinePlacement>> placed = placeRun(run, outlines, radians);
  EXPECT_TRUE(placed) << placed.error();
  if (!placed) return {};
  Expected<CoverageImage> cov = areaCoverage(*placed, s.width, s.height);
  EXPECT_TRUE(cov) << cov.error();
  if (!cov) return {};
  std::vector<uint8_t> out(cov->coverage.size());
  for (size_t i = 0; i < out.size(); ++i) out[i] = uint8_t(std::lround(255 * (1 - cov->coverage[i])));
  return out;
}

std::pair<double, uint32_t> meanEdgeError(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  double sum = 0;
  uint32_t n = 0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
    const bool edge = (a[i] != 0 && a[i] != 255) || (b[i] != 0 && b[i] != 255);
    if (!edge) continue;
    sum += std::abs(int(a[i]) - int(b[i])) / 255.0;
    n++;
  }
  return {n ? sum / n : 0.0, n};
}

TextSystemPtr createTestTextSystem(Context& ctx, FontId& font, const TextPipelineDesc& desc) {
  Expected<TextSystemPtr> s = createTextSystem(ctx, desc);
  EXPECT_TRUE(s) << s.error();
  if (!s) return nullptr;
  Expected<FontId> f = addSystemFont(**s, fonts::kDejaVuSans);
  EXPECT_TRUE(f) << f.error();
  if (!f) {
    destroyTextSystem(ctx, **s);
    return nullptr;
  }
  font = *f;
  return std::move(*s);
}

std::vector<uint8_t> drawTextSystem(Context& ctx, TextSystem& system, const TextView& view, RenderTarget& target) {
  FrameRing ring = createFrameRing(ctx, 1);
  auto ringGuard = atScopeExit([&] { destroyFrameRing(ctx, ring); });
  return captureFrame(
             ctx, ring, target, [&](Frame& f) { recordTextSystem(ctx, f, system, view); }, ClearValues{{0, 0, 0, 1}})
      .rgba;
}

}  // namespace meshtext::test
