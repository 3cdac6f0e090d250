// The renderer on real fonts, measured against independent references (support/text_scene.h):
//  - every sample against the exact point-in-outline test of the original outlines: strings
//    with kerning and ligatures, accents, digits, a CJK line whose glyphs span 3 or more
//    glyphlets, and a string under a 3D perspective transform, at 12, 24, 48 and 128 px/em.
//    Samples are read one at a time by rendering at 1 sample per pixel shifted to each of
//    the 4x standard sample positions. Target: >= 99.9% agree, and every disagreement lies
//    within 1/64 px of the outline.
//  - the 4x (and 8x) resolve against the exact per-sample coverage (pixels one sample off
//    count at most 0.1% of all samples, none worse) and against FreeType's exact-area anti-aliasing: mean
//    absolute coverage error over edge pixels within 1 percentage point of what a perfect
//    MSAA renderer (the exact per-sample coverage) is from FreeType.
//  - translucent overlapping glyphs blend once; the vertex baseline gives the same image.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "support/coverage.h"
#include "support/fonts.h"
#include "support/text_scene.h"
#include "support/vk_test.h"

namespace meshtext::test {
namespace {

const TextCase kCases[] = {
    {"latin", fonts::kDejaVuSans, "AVAWAY Ta office fi"},
    {"accents", fonts::kDejaVuSerif,
     "\xC3\x87\x61 \xC3\xA9t\xC3\xA9 d\xC3\xA9j\xC3\xA0 \xC3\xB1\xC3\xBC \xC3\x85\xC5\x91"},
    {"digits", fonts::kSourceSans3, "0123456789"},
    {"cjk", fonts::kNotoSansCjk, "\xE9\xAC\xB1\xE9\xA9\xAB\xE8\xAE\x80\xE6\xBC\xA2\xE5\xAD\x97"},  // 鬱驫讀漢字
};
const double kSizes[] = {12, 24, 48, 128};

struct SampleStats {
  uint64_t samples = 0, disagree = 0, far = 0;
  double worstDistance = 0;
};

// Every sample of the 4x pattern, read through 1x renders shifted to each position.
SampleStats checkSamples(TextScene& s, BarycentricPath path) {
  SampleStats st;
  const auto loc = standardSampleLocations(VK_SAMPLE_COUNT_4_BIT);
  for (const auto& l : loc) {
    RenderOptions o;
    o.samples = VK_SAMPLE_COUNT_1_BIT;
    o.path = path;
    o.shiftX = 0.5f - l[0];
    o.shiftY = 0.5f - l[1];
    const auto img = renderTextScene(s, o);
    for (uint32_t y = 0; y < s.height; ++y)
      for (uint32_t x = 0; x < s.width; ++x) {
        const bool gpu = img[size_t(y) * s.width + x] < 128;
        const double px = x + l[0], py = y + l[1];
        const bool exact = exactlyCovered(s, px, py);
        st.samples++;
        if (gpu == exact) continue;
        st.disagree++;
        const double d = distanceToOutline(s, px, py);
        st.worstDistance = std::max(st.worstDistance, d);
        if (d > 1.0 / 64) st.far++;
      }
  }
  return st;
}

class TextQuality : public VulkanTest {};

TEST_F(TextQuality, SamplesAgreeWithTheExactOutlineTest) {
  for (BarycentricPath path : {BarycentricPath::Emulated, BarycentricPath::Extension}) {
    if (path == BarycentricPath::Extension && !ctx->features.barycentrics) continue;
    for (const TextCase& c : kCases)
      for (double size : kSizes) {
        TextScene s;
        ASSERT_TRUE(loadTextScene(*ctx, s, c.font, c.text));
        auto sceneGuard = atScopeExit([&] { destroyTextScene(s); });
        placeHud(s, size);
        const SampleStats st = checkSamples(s, path);
        const double agree = 100.0 * (st.samples - st.disagree) / st.samples;
        std::printf("[samples %s %s %gpx] %llu samples, %.4f%% agree, %llu beyond 1/64 px (worst %.4f px)\n",
                    path == BarycentricPath::Extension ? "bary" : "emulated", c.name, size,
                    (unsigned long long)st.samples, agree, (unsigned long long)st.far, st.worstDistance);
        EXPECT_GE(agree, 99.9) << c.name << " " << size;
        EXPECT_EQ(st.far, 0u) << c.name << " " << size;
      }
  }
}

TEST_F(TextQuality, CjkGlyphsSpanSeveralGlyphlets) {
  TextScene s;
  ASSERT_TRUE(loadTextScene(*ctx, s, fonts::kNotoSansCjk, kCases[3].text));
  auto sceneGuard = atScopeExit([&] { destroyTextScene(s); });
  uint32_t most = 0;
  for (const auto& c : s.text.characters) {
    const gpu::GpuGlyphEntry& e = s.tables.entries[c.glyph];
    most = std::max(most, e.glyphletCount);
  }
  std::printf("most glyphlets in one glyph: %u\n", most);
  EXPECT_GE(most, 3u);
}

TEST_F(TextQuality, PerspectiveSamplesAgree) {
  TextScene s;
  ASSERT_TRUE(loadTextScene(*ctx, s, fonts::kDejaVuSans, "Perspective text: AVAWAY 0123"));
  auto sceneGuard = atScopeExit([&] { destroyTextScene(s); });
  placePerspective(s, 480, 240);
  const SampleStats st = checkSamples(s, BarycentricPath::Emulated);
  const double agree = 100.0 * (st.samples - st.disagree) / st.samples;
  std::printf("[samples perspective] %llu samples, %.4f%% agree, %llu beyond 1/64 px (worst %.4f px)\n",
              (unsigned long long)st.samples, agree, (unsigned long long)st.far, st.worstDistance);
  EXPECT_GE(agree, 99.9);
  EXPECT_EQ(st.far, 0u);
}

class TextQualityModes : public VulkanTest,
                         public ::testing::WithParamInterface<std::tuple<BarycentricPath, AntiAliasing, int>> {};

TEST_P(TextQualityModes, ResolveMatchesExactSamplesAndFreeType) {
  auto [path, aa, samples] = GetParam();
  if (path == BarycentricPath::Extension && !ctx->features.barycentrics) GTEST_SKIP() << "no barycentrics";
  if (!(ctx->limits.colorSampleCounts & samples)) GTEST_SKIP() << samples << "x MSAA not offered";
  const auto count = VkSampleCountFlagBits(samples);
  for (const TextCase& c : kCases)
    for (double size : kSizes) {
      TextScene s;
      ASSERT_TRUE(loadTextScene(*ctx, s, c.font, c.text));
      auto sceneGuard = atScopeExit([&] { destroyTextScene(s); });
      placeHud(s, size);
      RenderOptions o;
      o.samples = count;
      o.path = path;
      o.antiAliasing = aa;
      const auto gpu = renderTextScene(s, o);
      const auto exact = exactSceneCoverage(s, count);
      const auto ft = freetypeCoverage(s);
      const std::string name = std::string("quality_") + c.name + "_" + std::to_string(int(size)) + "px_" +
                               std::to_string(samples) + "x";
      const auto near = sceneSamplesNearOutline(s, count, exact);
      const CoverageDiff d = compareCoverage(gpu, exact, s.width, s.height, count, name, false, &near);
      const auto [floor, edges] = meanEdgeError(exact, ft);
      const auto [err, edges2] = meanEdgeError(gpu, ft);
      std::printf("[resolve %s%s %s %gpx %dx] vs exact: %u one-sample of %u edge px, %u worse, %u not on the "
                  "outline | vs FreeType: %.2f%% (perfect %dx MSAA: %.2f%%) over %u edge px\n",
                  path == BarycentricPath::Extension ? "bary" : "emulated",
                  aa == AntiAliasing::SampleMask ? "+mask" : "+shading", c.name, size, samples, d.oneSample,
                  d.edgePixels, d.worse, d.unexplained, 100 * err, samples, 100 * floor, edges2);
      // Samples on the outline itself may fall either way (at 128 px one font unit of a
      // 2048-unit font is 1/16 px, so straight stems run exactly through 8x sample positions,
      // and the rasterizer's tie rule decides): 99.9% of all samples agree and every
      // disagreement lies within 1/64 px of the outline.
      const bool pass = samplesExact(d, s.width, s.height, count) && err <= floor + 0.01;
      if (!pass) compareCoverage(gpu, exact, s.width, s.height, count, name, true);
      EXPECT_TRUE(pass) << name << ": images in " << outputDir();
    }
}

INSTANTIATE_TEST_SUITE_P(
    AllPaths, TextQualityModes,
    ::testing::Combine(::testing::Values(BarycentricPath::Emulated, BarycentricPath::Extension),
                       ::testing::Values(AntiAliasing::SampleShading, AntiAliasing::SampleMask),
                       ::testing::Values(4, 8)),
    [](const auto& info) {
      return std::string(std::get<0>(info.param) == BarycentricPath::Extension ? "Barycentric" : "Emulated") +
             (std::get<1>(info.param) == AntiAliasing::SampleMask ? "SampleMask" : "SampleShading") +
             std::to_string(std::get<2>(info.param)) + "x";
    });

// Glyphs pushed into each other (a run with letters closer than their advances, and a
// combining mark over its base) at 50% alpha: every pixel is either background or blended
// once, never darker.
TEST_F(TextQuality, TranslucentOverlapsHaveNoDarkerSeams) {
  TextScene s;
  ASSERT_TRUE(loadTextScene(*ctx, s, fonts::kDejaVuSerif, "Wolf AVA fi a\xCC\x88\xCC\x81"));
  auto sceneGuard = atScopeExit([&] { destroyTextScene(s); });
  for (auto& c : s.text.characters) c.pen.x *= 0.75f;  // overlap neighbours
  placeHud(s, 64);
  RenderOptions o;
  o.color[3] = 0.5f;  // premultiplied black at 50%
  const auto img = renderTextScene(s, o);
  const uint8_t darkest = *std::min_element(img.begin(), img.end());
  EXPECT_GE(darkest, 126) << "a pixel was blended more than once";
  EXPECT_LE(darkest, 129);
}

TEST_F(TextQuality, VertexBaselineGivesTheSameImage) {
  for (const TextCase& c : kCases) {
    TextScene s;
    ASSERT_TRUE(loadTextScene(*ctx, s, c.font, c.text));
    auto sceneGuard = atScopeExit([&] { destroyTextScene(s); });
    placeHud(s, 40);
    RenderOptions o;
    const auto mesh = renderTextScene(s, o);
    o.vertexBaseline = true;
    const auto base = renderTextScene(s, o);
    uint32_t differ = 0;
    for (size_t i = 0; i < mesh.size(); ++i) differ += std::abs(int(mesh[i]) - int(base[i])) > 1;
    std::printf("[baseline %s] %u of %zu pixels differ\n", c.name, differ, mesh.size());
    EXPECT_LE(differ, mesh.size() / 1000) << c.name;
  }
}

// Runs `body(c, scene, options)` on every case in both anti-aliasing modes, the scene
// placed at `sizePx` per em.
template <class F>
void forCasesAndModes(Context& ctx, float sizePx, F&& body) {
  for (const TextCase& c : kCases)
    for (AntiAliasing aa : {AntiAliasing::SampleShading, AntiAliasing::SampleMask}) {
      TextScene s;
      ASSERT_TRUE(loadTextScene(ctx, s, c.font, c.text));
      auto sceneGuard = atScopeExit([&] { destroyTextScene(s); });
      placeHud(s, sizePx);
      RenderOptions o;
      o.antiAliasing = aa;
      body(c, s, o);
    }
}

// Glyphlets packed several to a mesh workgroup or one each: the same triangles in the same
// order, so the same image, pixel for pixel (in both anti-aliasing modes).
TEST_F(TextQuality, PackedGlyphletsGiveTheSameImage) {
  forCasesAndModes(*ctx, 27, [&](const TextCase& c, TextScene& s, RenderOptions o) {
    o.path = defaultBarycentricPath(*ctx);
    const auto packed = renderTextScene(s, o);
    o.packGlyphlets = false;
    const auto single = renderTextScene(s, o);
    uint32_t differ = 0;
    for (size_t i = 0; i < packed.size(); ++i) differ += packed[i] != single[i];
    std::printf("[packed %s aa=%d] %u of %zu pixels differ\n", c.name, int(o.antiAliasing), differ, packed.size());
    EXPECT_EQ(differ, 0u) << c.name;
  });
}

}  // namespace
}  // namespace meshtext::test

namespace meshtext::test {
namespace {

// VK_KHR_fragment_shader_barycentric and the per-primitive uv matrix give the same image:
// at most one sample differs on at most 0.1% of pixels (NVIDIA only: lavapipe has no
// barycentrics).
TEST_F(TextQuality, BarycentricPathsGiveTheSameImage) {
  if (!ctx->features.barycentrics) GTEST_SKIP() << "device has no VK_KHR_fragment_shader_barycentric";
  forCasesAndModes(*ctx, 33, [&](const TextCase& c, TextScene& s, RenderOptions o) {
    const auto emulated = renderTextScene(s, o);
    o.path = BarycentricPath::Extension;
    const auto bary = renderTextScene(s, o);
    uint32_t oneSample = 0, worse = 0;
    for (size_t i = 0; i < emulated.size(); ++i) {
      const int d = std::abs(int(emulated[i]) - int(bary[i]));
      if (d > 65) worse++;
      else if (d > 1) oneSample++;
    }
    std::printf("[paths %s %s] %u pixels one sample apart, %u more, of %zu\n", c.name,
                o.antiAliasing == AntiAliasing::SampleMask ? "mask" : "shading", oneSample, worse, emulated.size());
    EXPECT_EQ(worse, 0u);
    EXPECT_LE(oneSample, emulated.size() / 1000);
  });
}

// sRGB targets: blending and the resolve happen in linear space, so 50% black over white is
// linear 0.5, stored as sRGB 188.
TEST_F(TextQuality, SrgbTargetsBlendInLinearSpace) {
  TextScene s;
  ASSERT_TRUE(loadTextScene(*ctx, s, fonts::kDejaVuSans, "\xE2\x96\x88"));  // U+2588 FULL BLOCK
  auto sceneGuard = atScopeExit([&] { destroyTextScene(s); });
  placeHud(s, 64);
  RenderTargetDesc desc{s.width, s.height, VK_SAMPLE_COUNT_4_BIT, VK_FORMAT_R8G8B8A8_SRGB};
  auto target = createRenderTarget(*ctx, desc);
  ASSERT_TRUE(target) << target.error();
  auto targetGuard = atScopeExit([&] { destroyRenderTarget(*ctx, *target); });
  TextPipelineDesc pd;
  pd.colorFormat = desc.colorFormat;
  pd.samples = desc.samples;
  pd.compositing = Compositing::Linear;
  pd.renderer = Renderer::Mesh;  // recordText below
  auto pipeline = createTextPipeline(*ctx, pd);
  ASSERT_TRUE(pipeline) << pipeline.error();
  auto pipelineGuard = atScopeExit([&] { destroyTextPipeline(*ctx, *pipeline); });
  std::vector<gpu::GpuRun> runs = s.runs;
  runs[0].color = {0, 0, 0, 0.5f};
  FrameRing ring = createFrameRing(*ctx, 1);
  auto ringGuard = atScopeExit([&] { destroyFrameRing(*ctx, ring); });
  Frame& f = beginFrame(*ctx, ring);
  beginRendering(*ctx, f.cmd, *target, ClearValues{});
  recordText(*ctx, f, *pipeline, s.gpu, s.text.characters, runs, s.width, s.height);
  endRendering(*ctx, f.cmd, *target);
  recordReadback(*ctx, f.cmd, *target);
  submitFrame(*ctx, ring, f);
  waitFrames(*ctx, ring);
  const auto red = redChannel(readPixels(*ctx, *target));
  const uint8_t darkest = *std::min_element(red.begin(), red.end());
  EXPECT_NEAR(int(darkest), 188, 2) << "linear 0.5 in sRGB";
}

}  // namespace
}  // namespace meshtext::test
