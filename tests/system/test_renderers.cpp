// The two renderers of the text system (renderer.h, Renderer) draw the same frames:
//  - the same scenes (HUD text with a clip rectangle, translucent runs over each other with
//    overlapping kerned glyphs, layers, soft shadows; world labels in perspective, billboarded and in their
//    plane, depth-tested against the engine's depth; a second view of another size) drawn by
//    Renderer::Mesh and Renderer::Indirect, in every anti-aliasing mode lavapipe offers
//    (Analytic at 1 sample; SampleShading, SampleMask and Analytic at 4), recorded the engine's
//    way (recordTextUploads before the pass, recordTextDraw inside: the culling pass runs) and
//    the convenient way (recordTextSystem: commands written on the CPU), agree within the
//    tolerance below;
//  - each records one draw per view (vkCmdDrawMeshTasksEXT, or one indirect draw after the
//    culling pass's dispatches), and TextStats::draws stays 1;
//  - the culling pass draws exactly the characters the task shader would (expectedDrawn of
//    modules/reference): off-screen and clipped-away text leaves the compacted list shorter;
//  - on a context made without VK_EXT_mesh_shader, Renderer::Auto falls back to Indirect and
//    draws, and Renderer::Mesh is refused with a message naming the extension.
// Tolerance: the renderers rasterize the same vertices (same arithmetic), but the mesh path's
// emulated (u,v) comes from per-primitive rows applied to the interpolated glyph-local
// position where the indirect one interpolates (u,v) itself, so a sample within rounding of a
// curve may flip: at most 0.5% of the pixels may differ, by at most 1/4 of full scale in any
// channel at 4 samples (one sample) and 1/8 at 1 sample, and the image-wide mean absolute
// difference stays under 0.1/255 per channel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <string>
#include <vector>

#include "meshtext/reference.h"
#include "meshtext/text.h"
#include "support/fonts.h"
#include "support/vk_test.h"

namespace meshtext::test {
namespace {

using Pixels = std::vector<uint8_t>;

struct Mode {
  const char* name;
  VkSampleCountFlagBits samples;
  AntiAliasing antiAliasing;
};
const Mode kModes[] = {{"analytic-1x", VK_SAMPLE_COUNT_1_BIT, AntiAliasing::Analytic},
                       {"sample-shading-4x", VK_SAMPLE_COUNT_4_BIT, AntiAliasing::SampleShading},
                       {"sample-mask-4x", VK_SAMPLE_COUNT_4_BIT, AntiAliasing::SampleMask},
                       {"analytic-4x", VK_SAMPLE_COUNT_4_BIT, AntiAliasing::Analytic}};

TextView camera(uint32_t w, uint32_t h, glm::vec3 eye) {
  TextView v;
  v.width = w, v.height = h;
  v.cameraPosition = eye;
  v.view = glm::lookAt(eye, glm::vec3(0, 1, 0), glm::vec3(0, 1, 0));
  v.projection = perspectiveVulkan(0.9f, float(w) / float(h), 0.1f, 100.0f);
  return v;
}

struct Scene {
  Registry registry;
  FontId font;
  Text& hud(const char* text, float x, float y, float sizePx, float r, float alpha) {
    Text& t = add<Text>(registry, createEntity(registry));
    t.utf8 = text;
    t.font = font;
    t.sizePx = sizePx;
    t.positionPx[0] = x, t.positionPx[1] = y;
    t.color[0] = r, t.color[1] = 0.9f, t.color[3] = alpha;
    return t;
  }
  void label(glm::vec3 at, const char* text, bool billboard, float alpha) {
    const Entity e = createEntity(registry);
    add<Transform>(registry, e).translation = at;
    Label3D& l = add<Label3D>(registry, e);
    l.utf8 = text;
    l.font = font;
    l.size = 16;
    l.billboard = billboard;
    if (!billboard) l.constantScreenSize = false, l.size = 0.8f;  // metres per em
    l.color[0] = 1, l.color[1] = 0.8f, l.color[2] = 0.3f, l.color[3] = alpha;
  }
};

// HUD: translucent kerned text over opaque blocks (overlapping glyphs of one run blend once)
// with a translucent soft shadow, a clipped line with a soft shadow (blurred runs are quads in
// every mode), a small line, a later layer over an earlier one.
void buildHud(Scene& s) {
  s.hud("\xE2\x96\x88\xE2\x96\x88\xE2\x96\x88", 6, 4, 24, 0.2f, 1.0f);
  Text& wave = s.hud("WAVE AVAW", 10, 10, 22, 1.0f, 0.6f);
  wave.effects.shadowColor[2] = 1, wave.effects.shadowColor[3] = 0.7f;  // a translucent soft shadow
  wave.effects.shadowBlurPx = 4;
  Text& clipped = s.hud("clipped line", 4, 38, 18, 0.5f, 1.0f);
  clipped.clipPx = ClipRectPx{20, 40, 90, 52};
  clipped.effects.shadowColor[3] = 1, clipped.effects.shadowBlurPx = 3;  // clipped, soft
  s.hud("small 9px text", 100, 44, 9, 0.9f, 1.0f);
  Text& top = s.hud("layer", 96, 4, 20, 0.1f, 0.7f);
  top.layer = 1;
}

// World: labels in perspective, billboarded and in their plane, translucent ones over others.
void buildWorld(Scene& s) {
  s.label(glm::vec3(-1.2f, 1.0f, 1.5f), "near label", true, 1.0f);
  s.label(glm::vec3(-1.0f, 1.1f, 1.0f), "behind it", true, 0.6f);
  s.label(glm::vec3(0.6f, 0.2f, -1.0f), "flat plane", false, 0.8f);
  s.label(glm::vec3(1.4f, 2.0f, -3.0f), "far", true, 1.0f);
  s.hud("HUD 42", 4, 4, 14, 1.0f, 0.8f);
}

struct Drawn {
  Pixels rgba;
  CommandCounts counts;
  TextStats stats;
  uint32_t drawnCommands = UINT32_MAX;  // Indirect, split recording: the culling pass's count
};

class RenderersTest : public VulkanTest {
 protected:
  void TearDown() override {
    if (sys) destroyTextSystem(*ctx, *sys);
    sys.reset();
    VulkanTest::TearDown();
  }
  bool makeSystem(const Mode& mode, Renderer renderer) {
    if (sys) destroyTextSystem(*ctx, *sys);
    sys.reset();
    desc = TextPipelineDesc{};
    desc.samples = mode.samples;
    desc.antiAliasing = mode.antiAliasing;
    desc.renderer = renderer;
    Expected<TextSystemPtr> created = createTextSystem(*ctx, desc);
    EXPECT_TRUE(created) << created.error();
    if (!created) return false;
    sys = std::move(*created);
    EXPECT_EQ(textRenderer(*sys), renderer);
    Expected<FontId> f = addSystemFont(*sys, fonts::kDejaVuSans);
    EXPECT_TRUE(f) << f.error();
    scene.font = *f;
    return bool(f);
  }
  // One frame of `views`, view `drawn` into a target of its size. split: recordTextUploads
  // before the pass and recordTextDraw inside; else recordTextSystem (view 0 only).
  Drawn draw(std::span<const TextView> views, uint32_t drawn, bool split) {
    const TextView& view = views[drawn];
    Drawn out;
    auto target = createRenderTarget(*ctx, RenderTargetDesc{view.width, view.height, desc.samples});
    EXPECT_TRUE(target) << target.error();
    if (!target) return out;
    auto targetGuard = atScopeExit([&] { destroyRenderTarget(*ctx, *target); });
    FrameRing ring = createFrameRing(*ctx, 1);
    auto ringGuard = atScopeExit([&] { destroyFrameRing(*ctx, ring); });
    updateTransforms(scene.registry);
    prepareText(*ctx, *sys, scene.registry, views);
    Frame& f = beginFrame(*ctx, ring);
    if (split) recordTextUploads(*ctx, f.cmd, FrameUpload{&f.upload}, *sys);
    beginRendering(*ctx, f.cmd, *target, ClearValues{{0.1f, 0.1f, 0.15f, 1}, 1.0f});
    if (split) recordTextDraw(*ctx, f.cmd, *sys, drawn);
    else recordTextSystem(*ctx, f, *sys, view);
    endRendering(*ctx, f.cmd, *target);
    recordReadback(*ctx, f.cmd, *target);
    out.counts = recordedCommands(f.cmd);
    submitFrame(*ctx, ring, f);
    waitFrames(*ctx, ring);
    out.rgba = readPixels(*ctx, *target);
    out.stats = textStats(*sys);
    if (const TextDrawCommands* c = textDrawCommands(*sys, drawn); c && split) out.drawnCommands = drawnCommands(*c);
    return out;
  }
  TextSystemPtr sys;
  TextPipelineDesc desc;
  Scene scene;
};

struct Difference {
  size_t pixels = 0;  // pixels with any channel different
  int maxChannel = 0;
  double meanPerChannel = 0;  // over all channels of the image, in 1/255
};

Difference compare(const Pixels& a, const Pixels& b) {
  Difference d;
  if (a.size() != b.size() || a.empty()) return {SIZE_MAX, 255, 255};
  double sum = 0;
  for (size_t p = 0; p < a.size(); p += 4) {
    bool differs = false;
    for (size_t c = 0; c < 4; ++c) {
      const int diff = std::abs(int(a[p + c]) - int(b[p + c]));
      d.maxChannel = std::max(d.maxChannel, diff);
      differs |= diff != 0;
      sum += diff;
    }
    d.pixels += differs;
  }
  d.meanPerChannel = sum / double(a.size());
  return d;
}

size_t inked(const Pixels& p) {
  size_t n = 0;
  for (size_t i = 0; i < p.size(); i += 4) n += p[i] > 100 || p[i + 1] > 100;
  return n;
}

void expectAlike(const Pixels& mesh, const Pixels& indirect, const Mode& mode, const std::string& name, uint32_t w,
                 uint32_t h) {
  const Difference d = compare(mesh, indirect);
  std::printf("[renderers] %s %s: %zu of %zu pixels differ, max %d, mean %.4f/255\n", name.c_str(), mode.name, d.pixels,
              mesh.size() / 4, d.maxChannel, d.meanPerChannel);
  const int maxChannel = mode.samples == VK_SAMPLE_COUNT_1_BIT ? 32 : 64;
  const bool ok = d.pixels * 200 <= mesh.size() / 4 && d.maxChannel <= maxChannel && d.meanPerChannel < 0.1;
  EXPECT_TRUE(ok) << name << " " << mode.name << ": " << d.pixels << " pixels differ, max " << d.maxChannel << ", mean "
                  << d.meanPerChannel;
  if (!ok) {
    (void)writePng(outputDir() + "/renderers_" + name + "_" + mode.name + "_mesh.png", ImageRGBA8{w, h, mesh});
    (void)writePng(outputDir() + "/renderers_" + name + "_" + mode.name + "_indirect.png", ImageRGBA8{w, h, indirect});
  }
}

// The documented rule (renderer.h): Indirect without mesh shaders and on CPU devices (lavapipe
// here: the faster one there), Mesh on GPUs with mesh shaders and where the device cannot draw
// indirect.
TEST_F(RenderersTest, AutoPicksIndirectWithoutMeshShadersOrOnCpusAndMeshElsewhere) {
  const bool cpu = ctx->properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
  const Renderer expected = (!ctx->features.meshShader || cpu) && ctx->features.multiDrawIndirect ? Renderer::Indirect
                                                                                                  : Renderer::Mesh;
  EXPECT_EQ(defaultRenderer(*ctx), expected);
  EXPECT_EQ(defaultRenderer(*ctx, Renderer::Mesh), Renderer::Mesh);
  Expected<TextSystemPtr> created = createTextSystem(*ctx, TextPipelineDesc{});
  ASSERT_TRUE(created) << created.error();
  EXPECT_EQ(textRenderer(**created), expected);
  EXPECT_EQ(textPipeline(**created).desc.renderer, expected);
  destroyTextSystem(*ctx, **created);
  Renderer parsed = Renderer::Mesh;
  EXPECT_TRUE(parseRenderer("indirect", parsed));
  EXPECT_EQ(parsed, Renderer::Indirect);
  EXPECT_FALSE(parseRenderer("vertex", parsed));
  EXPECT_STREQ(rendererName(Renderer::Auto), "auto");
}

// Per mode: one renderer's images of the HUD scene, of the world scene (view 0) and of the
// world scene's second view, drawn the split way, plus the HUD by recordTextSystem.
struct ModeImages {
  Drawn hud, hudConvenient, world, secondView;
};

TEST_F(RenderersTest, BothRenderersDrawTheSameScenesInEveryMode) {
  const TextView hudView = camera(160, 64, glm::vec3(0, 1, 6));
  const TextView worldViews[2] = {camera(160, 96, glm::vec3(0, 1, 6)), camera(120, 80, glm::vec3(2.5f, 2, 5))};
  for (const Mode& mode : kModes) {
    ModeImages images[2];
    for (int r = 0; r < 2; ++r) {
      const Renderer renderer = r == 0 ? Renderer::Mesh : Renderer::Indirect;
      ASSERT_TRUE(makeSystem(mode, renderer));
      scene.registry = Registry{};
      buildHud(scene);
      images[r].hud = draw(std::span(&hudView, 1), 0, true);
      images[r].hudConvenient = draw(std::span(&hudView, 1), 0, false);
      scene.registry = Registry{};
      buildWorld(scene);
      images[r].world = draw(worldViews, 0, true);
      images[r].secondView = draw(worldViews, 1, true);
      for (const Drawn* d : {&images[r].hud, &images[r].hudConvenient, &images[r].world, &images[r].secondView}) {
        EXPECT_EQ(d->stats.draws, 1u) << mode.name;
        EXPECT_EQ(d->stats.renderer, renderer);
        if (renderer == Renderer::Mesh) {
          EXPECT_EQ(d->counts.meshDraws, 1u) << mode.name;
          EXPECT_EQ(d->counts.indirectDraws + d->counts.dispatches, 0u) << mode.name;
        } else {
          EXPECT_EQ(d->counts.indirectDraws, 1u) << mode.name;
          EXPECT_EQ(d->counts.meshDraws, 0u) << mode.name;
        }
      }
      if (renderer == Renderer::Indirect) {
        // The culling pass: per view 3 dispatches with drawIndirectCount (count, scan,
        // compact), else 1; none when the commands are written on the CPU.
        const uint32_t perView = ctx->features.drawIndirectCount ? 3 : 1;
        EXPECT_EQ(images[r].hud.counts.dispatches, perView);
        EXPECT_EQ(images[r].world.counts.dispatches, 2 * perView);  // two views
        EXPECT_EQ(images[r].hudConvenient.counts.dispatches, 0u);
      }
    }
    ASSERT_GT(inked(images[0].hud.rgba), 400u) << mode.name;
    ASSERT_GT(inked(images[0].world.rgba), 300u) << mode.name;
    ASSERT_GT(inked(images[0].secondView.rgba), 200u) << mode.name;
    expectAlike(images[0].hud.rgba, images[1].hud.rgba, mode, "hud", hudView.width, hudView.height);
    expectAlike(images[0].hud.rgba, images[1].hudConvenient.rgba, mode, "hud-convenient", hudView.width,
                hudView.height);
    expectAlike(images[0].world.rgba, images[1].world.rgba, mode, "world", worldViews[0].width, worldViews[0].height);
    expectAlike(images[0].secondView.rgba, images[1].secondView.rgba, mode, "second-view", worldViews[1].width,
                worldViews[1].height);
  }
}

TEST_F(RenderersTest, CullingDrawsOnlyWhatTheTaskShaderWould) {
  const TextView view = camera(160, 64, glm::vec3(0, 1, 6));
  ASSERT_TRUE(makeSystem(kModes[1], Renderer::Indirect));
  scene.hud("on screen", 8, 8, 16, 1.0f, 1.0f);
  scene.hud("off to the right", 400, 8, 16, 1.0f, 1.0f);
  scene.hud("far below", 8, 300, 16, 1.0f, 1.0f);
  Text& hidden = scene.hud("clipped away", 8, 30, 16, 1.0f, 1.0f);
  hidden.clipPx = ClipRectPx{100, 0, 150, 10};  // nowhere near the text
  const Drawn d = draw(std::span(&view, 1), 0, true);
  const std::span<const gpu::GpuCharacter> chars = frameCharacters(*sys);
  const std::vector<uint8_t> expected =
      expectedDrawn(glyphTables(*sys), chars, frameRuns(*sys), view.width, view.height);
  const uint32_t want = uint32_t(std::accumulate(expected.begin(), expected.end(), 0u));
  std::printf("[renderers] culling: %zu characters, %u drawn (expected %u)\n", chars.size(), d.drawnCommands, want);
  EXPECT_EQ(want, 8u);  // "on screen" has 8 glyphs that are not spaces
  EXPECT_EQ(d.drawnCommands, want);
  EXPECT_LT(d.drawnCommands, chars.size());
  EXPECT_EQ(d.stats.draws, 1u);
  EXPECT_GT(inked(d.rgba), 50u);
}

// A second context, made without VK_EXT_mesh_shader (as on a GPU that lacks it), validation on.
TEST(RenderersFallback, WithoutMeshShadersAutoDrawsIndirect) {
  ContextOptions options;
  options.validation = true;
  options.enableMeshShaders = false;
  Expected<std::unique_ptr<Context>> created = createContext(options);
  ASSERT_TRUE(created) << created.error();
  Context& c = **created;
  auto contextGuard = atScopeExit([&] { destroyContext(c); });
  EXPECT_FALSE(c.features.meshShader);
  EXPECT_FALSE(c.vk.CmdDrawMeshTasksEXT) << "the extension's entry point was loaded";
  EXPECT_EQ(defaultRenderer(c), Renderer::Indirect);
  TextPipelineDesc meshDesc;
  meshDesc.renderer = Renderer::Mesh;
  Expected<TextSystemPtr> refused = createTextSystem(c, meshDesc);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().find("VK_EXT_mesh_shader"), std::string::npos) << refused.error();

  Expected<TextSystemPtr> sys = createTextSystem(c, TextPipelineDesc{});
  ASSERT_TRUE(sys) << sys.error();
  auto sysGuard = atScopeExit([&] { destroyTextSystem(c, **sys); });
  EXPECT_EQ(textRenderer(**sys), Renderer::Indirect);
  Expected<FontId> font = addSystemFont(**sys, fonts::kDejaVuSans);
  ASSERT_TRUE(font) << font.error();
  Registry registry;
  Text& t = add<Text>(registry, createEntity(registry));
  t.utf8 = "no mesh shaders";
  t.font = *font;
  t.sizePx = 16;
  t.positionPx[0] = 4, t.positionPx[1] = 4;
  const TextView view = camera(200, 32, glm::vec3(0, 1, 6));
  auto target = createRenderTarget(c, RenderTargetDesc{view.width, view.height, VK_SAMPLE_COUNT_4_BIT});
  ASSERT_TRUE(target) << target.error();
  auto targetGuard = atScopeExit([&] { destroyRenderTarget(c, *target); });
  FrameRing ring = createFrameRing(c, 1);
  auto ringGuard = atScopeExit([&] { destroyFrameRing(c, ring); });
  prepareText(c, **sys, registry, view);
  Frame& f = beginFrame(c, ring);
  recordTextUploads(c, f.cmd, FrameUpload{&f.upload}, **sys);
  beginRendering(c, f.cmd, *target, ClearValues{{0, 0, 0, 1}});
  recordTextDraw(c, f.cmd, **sys);
  endRendering(c, f.cmd, *target);
  recordReadback(c, f.cmd, *target);
  submitFrame(c, ring, f);
  waitFrames(c, ring);
  const Pixels image = readPixels(c, *target);
  EXPECT_GT(inked(image), 100u);
  EXPECT_EQ(textStats(**sys).draws, 1u);
  const TextDrawCommands* commands = textDrawCommands(**sys);
  ASSERT_TRUE(commands);
  EXPECT_EQ(drawnCommands(*commands), 13u);  // "no mesh shaders" without its two spaces
  ASSERT_TRUE(c.validation);
  EXPECT_EQ(c.validation->count, 0u) << (c.validation->messages.empty() ? "" : c.validation->messages[0]);
}

}  // namespace
}  // namespace meshtext::test
