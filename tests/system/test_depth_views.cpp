// Depth conventions and several views (renderer.h, "Depth conventions"; text_system.h,
// "Several views"), checked on rendered images:
//  - reversed Z (GREATER, cleared to 0, a reversed projection) and 24- and 16-bit depth give
//    the image of the default (LESS, D32_SFLOAT): HUD slices in order, translucent runs
//    blended once, a label behind the engine's depth hidden, an always-visible one shown;
//  - without a depth attachment, HUD text is drawn in draw order and world labels are always
//    visible: the image of the default with every label always visible;
//  - one prepareText for two views (different cameras and framebuffer sizes), one upload,
//    one draw each: each image is the single-view render of that camera.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "meshtext/text.h"
#include "support/fonts.h"
#include "support/vk_test.h"

namespace meshtext::test {
namespace {

using Pixels = std::vector<uint8_t>;

// The engine's depth buffer is cleared to the depth of a wall kWallMeters in front of the
// camera: labels nearer show, labels farther hide unless always visible.
constexpr float kWallMeters = 5.0f;

// z' = w - z: NDC depth 1 - d, near at 1 (reversed Z).
glm::mat4 reversed(const glm::mat4& projection) {
  glm::mat4 flip(1.0f);
  flip[2][2] = -1.0f;
  flip[3][2] = 1.0f;
  return flip * projection;
}

TextView camera(uint32_t w, uint32_t h, glm::vec3 eye, glm::vec3 at, bool reversedZ) {
  TextView v;
  v.width = w, v.height = h;
  v.cameraPosition = eye;
  v.view = glm::lookAt(eye, at, glm::vec3(0, 1, 0));
  v.projection = perspectiveVulkan(0.9f, float(w) / float(h), 0.1f, 100.0f);
  if (reversedZ) v.projection = reversed(v.projection);
  return v;
}

float wallDepth(const TextView& v) {
  const glm::vec4 c = v.projection * glm::vec4(0, 0, -kWallMeters, 1);
  return c.z / c.w;
}

struct Scene {
  Registry registry;
  FontId font;
  Entity label(glm::vec3 at, const char* text, bool depthTested, bool billboard = true) {
    const Entity e = createEntity(registry);
    add<Transform>(registry, e).translation = at;
    Label3D& l = add<Label3D>(registry, e);
    l.utf8 = text;
    l.font = font;
    l.size = 14;
    l.depthTested = depthTested;
    l.billboard = billboard;
    if (!billboard) l.constantScreenSize = false, l.size = 1.0f;  // metres per em
    l.color[0] = 1, l.color[1] = 0.85f, l.color[2] = 0.3f;
    return e;
  }
  void hud(const char* text, float x, float y, float alpha, float r, float sizePx = 22) {
    Text& t = add<Text>(registry, createEntity(registry));
    t.utf8 = text;
    t.font = font;
    t.sizePx = sizePx;
    t.positionPx[0] = x, t.positionPx[1] = y;
    t.color[0] = r, t.color[3] = alpha;
  }
};

class DepthViewsTest : public VulkanTest {
 protected:
  void TearDown() override {
    if (sys) destroyTextSystem(*ctx, *sys);
    sys.reset();
    VulkanTest::TearDown();
  }
  bool makeSystem(const TextPipelineDesc& desc) {
    if (sys) destroyTextSystem(*ctx, *sys);
    sys.reset();
    Expected<TextSystemPtr> created = createTextSystem(*ctx, desc);
    EXPECT_TRUE(created) << created.error();
    if (!created) return false;
    sys = std::move(*created);
    Expected<FontId> f = addSystemFont(*sys, fonts::kDejaVuSans);
    EXPECT_TRUE(f) << f.error();
    scene.font = *f;
    return bool(f);
  }
  Pixels render(const TextPipelineDesc& desc, const TextView& view, float clearDepth) {
    auto target = createRenderTarget(*ctx, RenderTargetDesc{view.width, view.height, desc.samples, desc.colorFormat,
                                                            desc.depthFormat});
    EXPECT_TRUE(target) << target.error();
    if (!target) return {};
    auto targetGuard = atScopeExit([&] { destroyRenderTarget(*ctx, *target); });
    FrameRing ring = createFrameRing(*ctx, 1);
    auto ringGuard = atScopeExit([&] { destroyFrameRing(*ctx, ring); });
    updateTransforms(scene.registry);
    prepareText(*ctx, *sys, scene.registry, view);
    return captureFrame(
               *ctx, ring, *target, [&](Frame& f) { recordTextSystem(*ctx, f, *sys, view); },
               ClearValues{{0.1f, 0.1f, 0.15f, 1}, clearDepth})
        .rgba;
  }
  // Labels near, behind the wall (hidden), behind it always visible, none overlapping on
  // screen; HUD text, opaque and translucent over it (`translucent`: its string).
  void buildScene(bool depthTested, const char* translucent) {
    scene.label(glm::vec3(-1.6f, 1.2f, 2.0f), "near", depthTested);         // 4 m: in front of the wall
    scene.label(glm::vec3(0.5f, -0.8f, -2.5f), "hidden", depthTested);      // 8.5 m: behind it
    scene.label(glm::vec3(1.8f, 1.4f, -3.0f), "shown", false);              // 9 m, always visible
    scene.label(glm::vec3(-0.2f, 2.0f, 1.5f), "flat", depthTested, false);  // in its XY plane, 4.5 m
    scene.hud("\xE2\x96\x88\xE2\x96\x88", 8, 4, 1.0f, 0.2f);                // opaque blocks
    scene.hud(translucent, 14, 10, 0.6f, 1.0f);                             // translucent over them
  }
  TextSystemPtr sys;
  Scene scene;
};

size_t differingBytes(const Pixels& a, const Pixels& b) {
  if (a.size() != b.size()) return SIZE_MAX;
  size_t n = 0;
  for (size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
  return n;
}

size_t inked(const Pixels& p) {
  size_t n = 0;
  for (size_t i = 0; i < p.size(); i += 4) n += p[i] > 80;
  return n;
}

void writeOnFailure(const Pixels& image, uint32_t w, uint32_t h, const std::string& name) {
  (void)writePng(outputDir() + "/" + name + ".png", ImageRGBA8{w, h, image});
}

bool depthFormatOffered(const Context& ctx, VkFormat format) {
  VkFormatProperties props{};
  ctx.vk.GetPhysicalDeviceFormatProperties(ctx.physicalDevice, format, &props);
  return props.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT;
}

TEST_F(DepthViewsTest, ReversedZAndNarrowFormatsDrawTheDefaultImage) {
  const TextView standard = camera(160, 96, glm::vec3(0, 1, 6), glm::vec3(0, 1, 0), false);
  const TextView flipped = camera(160, 96, glm::vec3(0, 1, 6), glm::vec3(0, 1, 0), true);
  const TextPipelineDesc base{};
  ASSERT_TRUE(makeSystem(base));  // every system's one font is FontId 0
  buildScene(true, "WAVE AVAW");  // kerned pairs: glyphs of one translucent run overlap
  const Pixels expected = render(base, standard, wallDepth(standard));
  ASSERT_GT(inked(expected), 300u);
  writeOnFailure(expected, standard.width, standard.height, "depth_reference");  // for a look
  // The engine's depth decides: without the wall the hidden label shows.
  EXPECT_NE(differingBytes(render(base, standard, 1.0f), expected), 0u);
  std::vector<VkFormat> formats = {VK_FORMAT_D32_SFLOAT, VK_FORMAT_D16_UNORM};
  if (depthFormatOffered(*ctx, VK_FORMAT_X8_D24_UNORM_PACK32)) formats.push_back(VK_FORMAT_X8_D24_UNORM_PACK32);
  for (VkFormat format : formats) {
    for (bool rev : {false, true}) {
      if (format == VK_FORMAT_D32_SFLOAT && !rev) continue;  // the reference
      TextPipelineDesc desc = base;
      desc.depthFormat = format;
      desc.depthCompare = rev ? VK_COMPARE_OP_GREATER : VK_COMPARE_OP_LESS;
      ASSERT_TRUE(makeSystem(desc));
      const TextView& view = rev ? flipped : standard;
      const Pixels image = render(desc, view, wallDepth(view));
      const std::string name = "depth_" + std::to_string(int(format)) + (rev ? "_reversed" : "");
      const size_t diff = differingBytes(image, expected);
      std::printf("[depth] %s: %zu bytes differ from LESS D32_SFLOAT\n", name.c_str(), diff);
      EXPECT_EQ(diff, 0u) << name;
      if (diff) writeOnFailure(image, view.width, view.height, name);
      // The slices follow the direction: each later HUD run nearer (larger when reversed).
      std::span<const gpu::GpuRun> runs = frameRuns(*sys);
      ASSERT_GE(runs.size(), 2u);
      const float a = runs[runs.size() - 2].depth, b = runs.back().depth;
      EXPECT_TRUE(rev ? b > a && a > 0.9f : b < a && a < 0.1f) << name << ": " << a << " then " << b;
    }
  }
  TextPipelineDesc bad = base;
  bad.depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
  Expected<TextSystemPtr> refused = createTextSystem(*ctx, bad);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().find("depthCompare"), std::string::npos) << refused.error();
}

TEST_F(DepthViewsTest, WithoutDepthHudIsInDrawOrderAndLabelsAreAlwaysVisible) {
  const TextView view = camera(160, 96, glm::vec3(0, 1, 6), glm::vec3(0, 1, 0), false);
  // The definition: what the default draws with every label always visible.
  // Glyphs that do not overlap: without depth, overlapping glyphs of a translucent run would
  // blend twice (the stated limit).
  const TextPipelineDesc base{};
  ASSERT_TRUE(makeSystem(base));  // every system's one font is FontId 0
  buildScene(false, "HUD 42");
  const Pixels expected = render(base, view, 1.0f);
  scene.registry = Registry{};
  buildScene(true, "HUD 42");
  TextPipelineDesc none = base;
  none.depthFormat = VK_FORMAT_UNDEFINED;
  ASSERT_TRUE(makeSystem(none));
  const Pixels image = render(none, view, 1.0f);
  const size_t diff = differingBytes(image, expected);
  EXPECT_EQ(diff, 0u);
  if (diff) writeOnFailure(image, view.width, view.height, "depth_none");
  // Analytic anti-aliasing without depth: each glyph its own coverage (touching glyphs are not
  // summed), so only the pixels where glyphs touch may differ from the depth-tested image.
  TextPipelineDesc analytic = base;
  analytic.antiAliasing = AntiAliasing::Analytic;
  analytic.samples = VK_SAMPLE_COUNT_1_BIT;
  ASSERT_TRUE(makeSystem(analytic));
  const Pixels withDepth = render(analytic, view, 1.0f);
  analytic.depthFormat = VK_FORMAT_UNDEFINED;
  ASSERT_TRUE(makeSystem(analytic));
  const Pixels noDepth = render(analytic, view, 1.0f);
  ASSERT_EQ(withDepth.size(), noDepth.size());
  size_t far = 0;
  for (size_t i = 0; i < noDepth.size(); ++i) far += std::abs(int(noDepth[i]) - int(withDepth[i])) > 48;
  EXPECT_GT(inked(noDepth), 300u);
  EXPECT_LT(far, noDepth.size() / 200) << "bytes far from the depth-tested analytic image";
}

TEST_F(DepthViewsTest, TwoViewsMatchTheirSingleViewImages) {
  const TextView a = camera(160, 96, glm::vec3(0, 1, 6), glm::vec3(0, 1, 0), false);
  const TextView b = camera(120, 80, glm::vec3(0.5f, 1.5f, -6), glm::vec3(0, 1, 0), false);
  TextPipelineDesc desc{};
  desc.renderer = Renderer::Mesh;  // its counts (two mesh draws, the bytes uploaded); the indirect
                                   // renderer's views: test_renderers
  ASSERT_TRUE(makeSystem(desc));
  scene.label(glm::vec3(-2, 0.5f, 0), "both", true);
  scene.label(glm::vec3(0, 4.5f, -7), "A only", true);          // behind b
  scene.label(glm::vec3(-3, -4, 7), "B only", true);            // behind a
  scene.label(glm::vec3(1.5f, 1.2f, 0), "plane", true, false);  // read from behind by b (turned)
  scene.hud("P1 100", 2, 2, 1.0f, 0.9f, 12);
  updateTransforms(scene.registry);

  auto ta = createRenderTarget(*ctx, RenderTargetDesc{a.width, a.height, desc.samples, desc.colorFormat});
  auto tb = createRenderTarget(*ctx, RenderTargetDesc{b.width, b.height, desc.samples, desc.colorFormat});
  ASSERT_TRUE(ta && tb);
  auto targetGuard = atScopeExit([&] {
    destroyRenderTarget(*ctx, *ta);
    destroyRenderTarget(*ctx, *tb);
  });
  FrameRing ring = createFrameRing(*ctx, 1);
  auto ringGuard = atScopeExit([&] { destroyFrameRing(*ctx, ring); });
  const TextView views[] = {a, b};
  prepareText(*ctx, *sys, scene.registry, views);
  const TextStats stats = textStats(*sys);
  EXPECT_EQ(stats.shapedThisFrame, 5u);  // each string laid out once for both views
  Frame& f = beginFrame(*ctx, ring);
  recordTextUploads(*ctx, f.cmd, FrameUpload{&f.upload}, *sys);
  const VkDeviceSize uploaded = f.upload.peak;
  for (uint32_t v = 0; v < 2; ++v) {
    RenderTarget& t = v == 0 ? *ta : *tb;
    beginRendering(*ctx, f.cmd, t, ClearValues{{0.1f, 0.1f, 0.15f, 1}});
    recordTextDraw(*ctx, f.cmd, *sys, v);
    endRendering(*ctx, f.cmd, t);
    recordReadback(*ctx, f.cmd, t);
  }
  EXPECT_EQ(recordedCommands(f.cmd).meshDraws, 2u);
  EXPECT_EQ(f.upload.peak, uploaded) << "a draw uploaded something";
  // Characters once, runs per view.
  EXPECT_EQ(uploaded, stats.characters * sizeof(gpu::GpuCharacter) + 2 * stats.runs * sizeof(gpu::GpuRun));
  submitFrame(*ctx, ring, f);
  waitFrames(*ctx, ring);
  const Pixels both[] = {readPixels(*ctx, *ta), readPixels(*ctx, *tb)};
  writeOnFailure(both[1], b.width, b.height, "views_1_reference");  // for a look
  EXPECT_EQ(textStats(*sys).draws, 2u);
  for (uint32_t v = 0; v < 2; ++v) {
    const Pixels single = render(desc, views[v], 1.0f);
    EXPECT_GT(inked(single), 100u) << "view " << v;
    const size_t diff = differingBytes(both[v], single);
    EXPECT_EQ(diff, 0u) << "view " << v;
    if (diff) {
      writeOnFailure(both[v], views[v].width, views[v].height, "views_" + std::to_string(v));
      writeOnFailure(single, views[v].width, views[v].height, "views_" + std::to_string(v) + "_single");
    }
  }
}

}  // namespace
}  // namespace meshtext::test
