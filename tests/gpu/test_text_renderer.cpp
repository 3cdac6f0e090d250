// The text pipeline on the ')' glyph of docs/DESIGN.md §1 (glyphs of real fonts come with the
// glyph builder): exact samples against the CPU winding test, one draw and nothing lost by
// the GPU's own counts, culling, clip rectangles, translucent overlap, depth slices, and the
// vertex baseline's image.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "baselines.h"
#include "meshtext/reference.h"
#include "meshtext/text.h"
#include "support/coverage.h"
#include "support/vk_test.h"

namespace meshtext::test {
namespace {

const float kBlack[4] = {0, 0, 0, 1};

// One glyph in the tables (the ')' as glyph 1; glyph 0 is an empty space) and a target.
struct Scene {
  Context& ctx;
  GlyphTables tables;
  GpuGlyphTables gpu;
  BaselineTables baselineTables;
  RenderTarget target;
  FrameRing ring;
  uint32_t space = 0, paren = 0;

  Scene(Context& c, uint32_t width, uint32_t height, VkSampleCountFlagBits samples) : ctx(c) {
    const GlyphletMesh glyphs[2] = {GlyphletMesh{}, *packSingleGlyphlet(parenMesh())};
    const uint32_t base = appendFont(tables, glyphs, 2, kParenUnitsPerEm);
    space = base;
    paren = base + 1;
    appendBaselineGlyph(baselineTables, GlyphMesh{}, 1.0f / kParenUnitsPerEm);
    appendBaselineGlyph(baselineTables, parenMesh(), 1.0f / kParenUnitsPerEm);
    syncGlyphTables(ctx, gpu, tables);
    RenderTargetDesc desc{width, height, samples};
    auto t = createRenderTarget(ctx, desc);
    EXPECT_TRUE(t) << t.error();
    target = *t;
    ring = createFrameRing(ctx, 2);
  }
  ~Scene() {
    destroyFrameRing(ctx, ring);
    destroyRenderTarget(ctx, target);
    destroyGpuGlyphTables(ctx, gpu);
  }

  TextPipelineDesc pipelineDesc(BarycentricPath path, AntiAliasing aa) const {
    TextPipelineDesc d;
    d.colorFormat = target.desc.colorFormat;
    d.depthFormat = target.desc.depthFormat;
    d.samples = target.desc.samples;
    d.path = path;
    d.antiAliasing = aa;
    d.renderer = Renderer::Mesh;  // the mesh path's counts; test_renderers compares the other
    return d;
  }

  struct Result {
    std::vector<uint8_t> rgba;
    CommandCounts counts;
    PipelineStats stats;
    TextDrawInfo info;
  };

  // Renders one frame of the mesh path (or the vertex baseline) and reads it back.
  Result render(const TextPipelineDesc& desc, std::span<const gpu::GpuCharacter> chars,
                std::span<const gpu::GpuRun> runs, bool baseline = false) {
    Result r;
    TextPipeline pipeline;
    VertexBaseline vb;
    if (baseline) {
      auto b = createVertexBaseline(ctx, desc, baselineTables);
      EXPECT_TRUE(b) << b.error();
      vb = *b;
    } else {
      auto p = createTextPipeline(ctx, desc);
      EXPECT_TRUE(p) << p.error();
      pipeline = *p;
    }
    auto pipelineGuard = atScopeExit([&] {
      if (baseline) destroyVertexBaseline(ctx, vb);
      else destroyTextPipeline(ctx, pipeline);
    });
    CapturedFrame frame = captureFrame(ctx, ring, target, [&](Frame& f) {
      if (baseline) recordVertexBaseline(ctx, f.cmd, vb, chars, runs);
      else r.info = recordText(ctx, f, pipeline, gpu, chars, runs, target.desc.width, target.desc.height);
    });
    r.rgba = std::move(frame.rgba);
    r.counts = frame.counts;
    r.stats = frame.stats;
    return r;
  }
};

// Where a run places a character's glyph, for the CPU reference (see hudRun).
PlacedOutline place(const Outline& o, const gpu::GpuRun& run, const gpu::GpuCharacter& c, uint32_t w, uint32_t h) {
  // hudRun's transform: clip = (2 s x / W + 2 ox / W - 1, -2 s y / H + 2 oy / H - 1).
  const double s = run.transform.m[0] * w / 2.0, ox = (run.transform.m[12] + 1.0) * w / 2.0;
  const double oy = (run.transform.m[13] + 1.0) * h / 2.0;
  const double k = s / kParenUnitsPerEm;
  return {&o, k, ox + s * c.pen.x, oy - s * c.pen.y};
}

// A page of ')' glyphs at many sizes (12 to 128 px/em) and sub-pixel offsets, one run each
// size; the space glyph between them launches nothing.
struct Page {
  std::vector<gpu::GpuCharacter> chars;
  std::vector<gpu::GpuRun> runs;
};
Page makePage(const Scene& s, uint32_t w, uint32_t h) {
  Page p;
  const float sizes[] = {12, 17.5f, 24, 33.3f, 48, 71, 128};
  float y = 8;
  for (float size : sizes) {
    const uint32_t run = uint32_t(p.runs.size());
    p.runs.push_back(hudRun(3.37f, y + 0.8f * size, size, w, h, kBlack, 0.5f - 0.01f * run));
    const int count = std::max(1, int((w - 8) / (0.5f * size)));
    for (int i = 0; i < count; ++i) {
      p.chars.push_back({{i * 0.5f + 0.013f * i, 0}, (i % 5 == 4) ? s.space : s.paren, run});
    }
    y += size * 1.05f;
  }
  return p;
}

class TextRendererModes : public VulkanTest,
                          public ::testing::WithParamInterface<std::tuple<BarycentricPath, AntiAliasing, int>> {};

TEST_P(TextRendererModes, SamplesMatchTheExactOutlineTest) {
  auto [path, aa, samples] = GetParam();
  if (path == BarycentricPath::Extension && !ctx->features.barycentrics) GTEST_SKIP() << "no barycentrics";
  if (!(ctx->limits.colorSampleCounts & samples)) GTEST_SKIP() << samples << "x MSAA not offered";
  constexpr uint32_t W = 400, H = 400;
  Scene s(*ctx, W, H, VkSampleCountFlagBits(samples));
  Page page = makePage(s, W, H);
  auto r = s.render(s.pipelineDesc(path, aa), page.chars, page.runs);
  const Outline o = parenOutline();
  std::vector<PlacedOutline> placed;
  for (const auto& c : page.chars)
    if (c.glyph == s.paren) placed.push_back(place(o, page.runs[c.run], c, W, H));
  const auto ref = exactCoverage(W, H, VkSampleCountFlagBits(samples), placed);
  const auto got = redChannel(r.rgba);
  const std::string name = std::string("text_") + (path == BarycentricPath::Extension ? "bary" : "emulated") +
                           (aa == AntiAliasing::SampleMask ? "_mask_" : "_shading_") + std::to_string(samples) + "x";
  const auto near = samplesNearOutline(W, H, VkSampleCountFlagBits(samples), ref, placed);
  CoverageDiff d = compareCoverage(got, ref, W, H, VkSampleCountFlagBits(samples), name, false, &near);
  const double rate = 100.0 * d.oneSample / std::max(1u, d.edgePixels);
  std::printf("[%s] glyphs %zu, edge pixels %u, one-sample differences %u (%.3f%%), worse %u, not on the outline %u\n",
              name.c_str(), placed.size(), d.edgePixels, d.oneSample, rate, d.worse, d.unexplained);
  EXPECT_GT(d.edgePixels + d.inkPixels, 5000u);
  // Per-sample evaluation from (u,v) derivatives is a first-order expansion: under affine
  // (HUD) transforms it is exact up to rounding, so both modes share one bound: 99.9% of
  // samples agree, every disagreement within 1/64 px of the outline.
  const bool pass = samplesExact(d, W, H, VkSampleCountFlagBits(samples));
  if (!pass) compareCoverage(got, ref, W, H, VkSampleCountFlagBits(samples), name, true);
  EXPECT_TRUE(pass) << "images at " << outputDir() << "/" << name << "_*.png";
  EXPECT_EQ(r.counts.meshDraws, 1u);
  EXPECT_EQ(r.counts.total(), 1u);
}

INSTANTIATE_TEST_SUITE_P(
    AllPaths, TextRendererModes,
    ::testing::Combine(::testing::Values(BarycentricPath::Emulated, BarycentricPath::Extension),
                       ::testing::Values(AntiAliasing::SampleShading, AntiAliasing::SampleMask),
                       ::testing::Values(1, 4, 8)),
    [](const auto& info) {
      return std::string(std::get<0>(info.param) == BarycentricPath::Extension ? "Barycentric" : "Emulated") +
             (std::get<1>(info.param) == AntiAliasing::SampleMask ? "SampleMask" : "SampleShading") +
             std::to_string(std::get<2>(info.param)) + "x";
    });

using TextRenderer = VulkanTest;

// 1, 100 and 100,000 characters: one draw, and the GPU launched every glyphlet.
TEST_F(TextRenderer, OneDrawAndNothingLost) {
  Scene s(*ctx, 256, 256, VK_SAMPLE_COUNT_4_BIT);
  const gpu::GpuRun run = hudRun(2, 10, 6, 256, 256, kBlack, 0.5f);
  for (uint32_t n : {1u, 100u, 100000u}) {
    std::vector<gpu::GpuCharacter> chars(n);
    for (uint32_t i = 0; i < n; ++i)  // inside the view: a 80 x 40 grid, repeated
      chars[i] = {{(i % 80) * 0.5f, -float((i / 80) % 40)}, i % 7 == 3 ? s.space : s.paren, 0};
    // Packed (the default) and one workgroup per glyphlet: the same triangles either way.
    for (bool pack : {true, false}) {
      TextPipelineDesc desc = s.pipelineDesc(BarycentricPath::Emulated, AntiAliasing::SampleShading);
      desc.packGlyphlets = pack;
      auto r = s.render(desc, chars, {&run, 1});
      const uint64_t workgroups = expectedMeshWorkgroups(s.tables, chars, pack);
      std::printf("n=%u pack=%d draws=%u task=%llu mesh=%llu workgroups=%llu glyphlets=%llu primitives=%llu\n", n,
                  int(pack), r.counts.total(), (unsigned long long)r.stats.taskInvocations,
                  (unsigned long long)r.stats.meshInvocations, (unsigned long long)workgroups,
                  (unsigned long long)expectedGlyphlets(s.tables, chars),
                  (unsigned long long)r.stats.clippingPrimitives);
      EXPECT_EQ(r.counts.meshDraws, 1u);
      EXPECT_EQ(r.counts.total(), 1u);
      const uint64_t groups = (n + MT_TASK_WORKGROUP_SIZE - 1) / MT_TASK_WORKGROUP_SIZE;
      EXPECT_EQ(r.stats.taskInvocations, groups * MT_TASK_WORKGROUP_SIZE);
      EXPECT_EQ(r.stats.meshInvocations, workgroups * MT_MESH_WORKGROUP_SIZE) << "n=" << n << " pack=" << pack;
      EXPECT_EQ(r.stats.clippingPrimitives, expectedTriangles(s.tables, chars)) << "n=" << n << " pack=" << pack;
      if (!pack) {
        EXPECT_EQ(workgroups, expectedGlyphlets(s.tables, chars));
      }
      if (pack && n > 1) {
        EXPECT_LT(workgroups, expectedGlyphlets(s.tables, chars)) << "small glyphs share workgroups";
      }
    }
  }
}

TEST_F(TextRenderer, MillionCharactersNothingLost) {
  Scene s(*ctx, 64, 64, VK_SAMPLE_COUNT_4_BIT);
  const gpu::GpuRun run = hudRun(1, 4, 2, 64, 64, kBlack, 0.5f);
  const uint32_t n = 1000000;
  std::vector<gpu::GpuCharacter> chars(n);
  for (uint32_t i = 0; i < n; ++i) chars[i] = {{(i % 60) * 0.5f, -float((i / 60) % 30)}, s.paren, 0};
  auto r = s.render(s.pipelineDesc(BarycentricPath::Emulated, AntiAliasing::SampleMask), chars, {&run, 1});
  EXPECT_EQ(r.counts.total(), 1u);
  EXPECT_EQ(r.stats.meshInvocations, expectedMeshWorkgroups(s.tables, chars) * MT_MESH_WORKGROUP_SIZE);
  EXPECT_EQ(r.stats.clippingPrimitives, expectedTriangles(s.tables, chars));
}

TEST_F(TextRenderer, GlyphsOutsideTheViewOrClipLaunchNothing) {
  constexpr uint32_t W = 200, H = 100;
  Scene s(*ctx, W, H, VK_SAMPLE_COUNT_4_BIT);
  gpu::GpuRun runs[2] = {hudRun(10, 60, 40, W, H, kBlack, 0.5f), hudRun(10, 60, 40, W, H, kBlack, 0.4f)};
  runs[1].flags |= MT_RUN_CLIP;
  runs[1].clip = {0, 0, 60, float(H)};  // keeps x < 60 px
  std::vector<gpu::GpuCharacter> chars;
  uint32_t visible = 0;
  for (int i = -10; i < 20; ++i) {  // glyph i spans x = 10 + 40 (0.5 i + [0.1, 0.4]) px
    const float px0 = 10 + 40 * (0.5f * i + 0.1f), px1 = 10 + 40 * (0.5f * i + 0.4f);
    chars.push_back({{0.5f * i, 0}, s.paren, 0});
    visible += px1 > 0 && px0 < W;
    chars.push_back({{0.5f * i, 0}, s.paren, 1});
    visible += px1 > 0 && px0 < 60;
  }
  TextPipelineDesc desc = s.pipelineDesc(BarycentricPath::Emulated, AntiAliasing::SampleShading);
  desc.packGlyphlets = false;  // one workgroup per visible glyph
  auto r = s.render(desc, chars, runs);
  EXPECT_EQ(r.stats.meshInvocations, uint64_t(visible) * MT_MESH_WORKGROUP_SIZE);
  EXPECT_LT(visible, chars.size());
  // The CPU replica of the culling agrees, and packed the visible ones share workgroups.
  const std::vector<uint8_t> drawn = expectedDrawn(s.tables, chars, runs, W, H);
  EXPECT_EQ(uint64_t(std::count(drawn.begin(), drawn.end(), 1)), uint64_t(visible));
  auto packed = s.render(s.pipelineDesc(BarycentricPath::Emulated, AntiAliasing::SampleShading), chars, runs);
  EXPECT_EQ(packed.stats.meshInvocations,
            expectedMeshWorkgroups(s.tables, chars, true, drawn) * MT_MESH_WORKGROUP_SIZE);
  EXPECT_EQ(packed.rgba, r.rgba);
}

TEST_F(TextRenderer, ClipRectangleCutsExactly) {
  constexpr uint32_t W = 160, H = 120;
  Scene s(*ctx, W, H, VK_SAMPLE_COUNT_4_BIT);
  gpu::GpuRun run = hudRun(10, 100, 100, W, H, kBlack, 0.5f);
  std::vector<gpu::GpuCharacter> chars;
  for (int i = 0; i < 3; ++i) chars.push_back({{0.4f * i, 0}, s.paren, 0});
  const auto desc = s.pipelineDesc(BarycentricPath::Emulated, AntiAliasing::SampleShading);
  const auto full = redChannel(s.render(desc, chars, {&run, 1}).rgba);
  run.flags |= MT_RUN_CLIP;
  run.clip = {40, 30, 100, 90};
  const auto clipped = redChannel(s.render(desc, chars, {&run, 1}).rgba);
  uint32_t inkInside = 0, wrong = 0;
  for (uint32_t y = 0; y < H; ++y)
    for (uint32_t x = 0; x < W; ++x) {
      const size_t i = size_t(y) * W + x;
      const bool inside = x >= 40 && x < 100 && y >= 30 && y < 90;
      if (inside) {
        inkInside += full[i] < 128;
        wrong += std::abs(int(full[i]) - int(clipped[i])) > 1;
      } else {
        wrong += clipped[i] != 255;
      }
    }

  EXPECT_GT(inkInside, 300u);
  EXPECT_EQ(wrong, 0u);
}

// Two ')' of one translucent run overlap: the overlap is blended once (first write wins in
// the run's depth slice), so no pixel is darker than a singly covered one.
TEST_F(TextRenderer, TranslucentOverlapIsBlendedOnce) {
  constexpr uint32_t W = 120, H = 120;
  Scene s(*ctx, W, H, VK_SAMPLE_COUNT_4_BIT);
  const float half[4] = {0, 0, 0, 0.5f};  // premultiplied black at 50%
  const gpu::GpuRun run = hudRun(10, 100, 100, W, H, half, 0.5f);
  const gpu::GpuCharacter chars[2] = {{{0, 0}, s.paren, 0}, {{0.06f, 0}, s.paren, 0}};
  const auto img = redChannel(
      s.render(s.pipelineDesc(BarycentricPath::Emulated, AntiAliasing::SampleShading), chars, {&run, 1}).rgba);
  const uint8_t darkest = *std::min_element(img.begin(), img.end());
  EXPECT_GE(darkest, 126) << "a pixel was blended twice";
  EXPECT_LE(darkest, 129) << "fully covered pixels are 50% grey";
}

// Runs drawn later with a larger depth stay behind: a HUD run (small depth) covers a world run.
TEST_F(TextRenderer, DepthSlicesOrderRuns) {
  constexpr uint32_t W = 100, H = 100;
  Scene s(*ctx, W, H, VK_SAMPLE_COUNT_4_BIT);
  const float red[4] = {1, 0, 0, 1}, blue[4] = {0, 0, 1, 1};
  const gpu::GpuRun runs[2] = {hudRun(0, 90, 90, W, H, red, 0.2f), hudRun(0, 90, 90, W, H, blue, 0.7f)};
  const gpu::GpuCharacter chars[2] = {{{0, 0}, s.paren, 0}, {{0, 0}, s.paren, 1}};
  const auto rgba = s.render(s.pipelineDesc(BarycentricPath::Emulated, AntiAliasing::SampleShading), chars, runs).rgba;
  uint32_t red_ = 0, blue_ = 0;
  for (size_t i = 0; i < rgba.size(); i += 4) {
    red_ += rgba[i] == 255 && rgba[i + 1] == 0 && rgba[i + 2] == 0;
    blue_ += rgba[i + 2] == 255 && rgba[i] == 0;
  }
  EXPECT_GT(red_, 500u);
  EXPECT_EQ(blue_, 0u) << "the deeper run drawn second must stay hidden";
}

TEST_F(TextRenderer, VertexBaselineGivesTheSameImage) {
  constexpr uint32_t W = 400, H = 400;
  Scene s(*ctx, W, H, VK_SAMPLE_COUNT_4_BIT);
  Page page = makePage(s, W, H);
  const auto desc = s.pipelineDesc(BarycentricPath::Emulated, AntiAliasing::SampleShading);
  auto mesh = s.render(desc, page.chars, page.runs);
  auto base = s.render(desc, page.chars, page.runs, true);
  uint32_t parens = 0;
  for (const auto& c : page.chars) parens += c.glyph == s.paren;
  EXPECT_EQ(base.counts.draws, parens * 3u) << "three draws per character";
  uint32_t differ = 0;
  for (size_t i = 0; i < mesh.rgba.size(); i += 4) differ += std::abs(int(mesh.rgba[i]) - int(base.rgba[i])) > 1;
  std::printf("mesh vs vertex baseline: %u of %zu pixels differ\n", differ, mesh.rgba.size() / 4);
  EXPECT_LE(differ, mesh.rgba.size() / 4 / 1000);
}

TEST_F(TextRenderer, TablesGrowAndAppendWithoutReupload) {
  GlyphTables t;
  GpuGlyphTables g;
  const GlyphletMesh paren = *packSingleGlyphlet(parenMesh());
  appendFont(t, {&paren, 1}, 1, kParenUnitsPerEm);
  syncGlyphTables(*ctx, g, t);
  auto tablesGuard = atScopeExit([&] { destroyGpuGlyphTables(*ctx, g); });
  const VkBuffer first = g.vertices.buffer;
  EXPECT_EQ(g.uploaded.vertices, t.vertices.size() * sizeof(gpu::vec2));
  const std::vector<GlyphletMesh> many(1000, paren);
  appendFont(t, many, 1000, kParenUnitsPerEm);  // outgrows the first buffers
  syncGlyphTables(*ctx, g, t);
  EXPECT_NE(g.vertices.buffer, first);
  EXPECT_EQ(g.uploaded.entries, t.entries.size() * sizeof(gpu::GpuGlyphEntry));
  const gpu::GpuGlyphEntry& last = t.entries.back();
  EXPECT_EQ(last.firstGlyphlet, 1000u);
  EXPECT_FLOAT_EQ(last.bounds.z, 400.0f) << "bounds of the ')' vertices";
  // The grown buffer holds the old contents: copy it back and compare.
  Buffer rb = createBuffer(*ctx, g.vertices.size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
  auto readbackGuard = atScopeExit([&] { destroyBuffer(*ctx, rb); });
  submitOneShot(*ctx, [&](VkCommandBuffer cmd) {
    VkBufferCopy copy{0, 0, t.vertices.size() * sizeof(gpu::vec2)};
    ctx->vk.CmdCopyBuffer(cmd, g.vertices.buffer, rb.buffer, 1, &copy);
  });
  invalidateBuffer(*ctx, rb);
  EXPECT_EQ(std::memcmp(rb.mapped, t.vertices.data(), t.vertices.size() * sizeof(gpu::vec2)), 0);
}

}  // namespace
}  // namespace meshtext::test
