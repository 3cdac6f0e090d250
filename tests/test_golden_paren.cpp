// Golden image of the ')' glyph of DESIGN.md §1, drawn by the mesh shader with per-primitive
// triangle types, per-sample f evaluation and 4x MSAA (8x too where offered), against an
// independent reference: every MSAA sample classified by the exact winding number of the
// original curves (windingNumber in modules/text/src/winding.cpp, which shares nothing with
// the triangulation or the GPU path), averaged as the resolve does.
//
// Tolerance: a sample whose centre lies within the rasterizer's sub-pixel precision of an
// edge may fall either way, so up to 0.5% of the edge pixels may differ from the reference
// by one sample (1/N of full coverage), and no pixel by more than one sample. On failure the
// rendered, reference and diff images are written to the test output folder.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "meshtext/text.h"
#include "support/vk_test.h"

namespace meshtext::test {
namespace {

constexpr uint32_t kWidth = 160, kHeight = 200;

struct Placement {
  double scale, originX, originY;
};
Placement placement() {
  const double scale = (kHeight - 20.0) / kParenUnitsPerEm;
  return {scale, kWidth / 2.0 - scale * 250.0, 10.0 + scale * 800.0};
}

// Exact resolved coverage, as 0..255 of "ink" per pixel (white background, black glyph).
std::vector<uint8_t> referenceImage(VkSampleCountFlagBits samples) {
  const Outline outline = parenOutline();
  const Placement pl = placement();
  const auto locations = standardSampleLocations(samples);
  std::vector<uint8_t> out(size_t(kWidth) * kHeight);
  for (uint32_t y = 0; y < kHeight; ++y)
    for (uint32_t x = 0; x < kWidth; ++x) {
      uint32_t inside = 0;
      for (const auto& s : locations) {
        const double px = x + s[0], py = y + s[1];
        inside += insideOutline(outline, Vec2{(px - pl.originX) / pl.scale, (pl.originY - py) / pl.scale});
      }
      // The resolve averages samples of 255 (background) and 0 (ink).
      out[size_t(y) * kWidth + x] = uint8_t(std::lround(255.0 * (locations.size() - inside) / locations.size()));
    }
  return out;
}

std::vector<uint8_t> render(Context& ctx, VkSampleCountFlagBits samples, BarycentricPath path) {
  RenderTargetDesc desc;
  desc.width = kWidth;
  desc.height = kHeight;
  desc.samples = samples;
  auto target = createRenderTarget(ctx, desc);
  EXPECT_TRUE(target) << target.error();
  if (!target) return {};
  auto glyph = packSingleGlyphlet(parenMesh());
  auto preview = createGlyphPreview(ctx, *glyph, desc, path);
  EXPECT_TRUE(preview) << preview.error();
  const Placement pl = placement();
  float transform[16];
  planeToClip(pl.scale, pl.originX, pl.originY, kWidth, kHeight, transform);
  const float black[4] = {0, 0, 0, 1};
  submitOneShot(ctx, [&](VkCommandBuffer cmd) {
    beginRendering(ctx, cmd, *target, ClearValues{});
    recordGlyphPreview(ctx, cmd, *preview, transform, black);
    endRendering(ctx, cmd, *target);
    recordReadback(ctx, cmd, *target);
  });
  std::vector<uint8_t> rgba = readPixels(ctx, *target);
  destroyGlyphPreview(ctx, *preview);
  destroyRenderTarget(ctx, *target);
  std::vector<uint8_t> gray(size_t(kWidth) * kHeight);
  for (size_t i = 0; i < gray.size(); ++i) gray[i] = rgba[4 * i];
  return gray;
}

void writeGray(const std::string& path, const std::vector<uint8_t>& g) {
  ImageRGBA8 img{kWidth, kHeight, {}};
  for (uint8_t v : g) img.pixels.insert(img.pixels.end(), {v, v, v, 255});
  (void)writePng(path, img);
}

void compareWithReference(Context& ctx, VkSampleCountFlagBits samples, BarycentricPath path, const char* name) {
  const std::vector<uint8_t> ref = referenceImage(samples);
  const std::vector<uint8_t> got = render(ctx, samples, path);
  ASSERT_EQ(got.size(), ref.size());
  const int oneSample = int(std::lround(255.0 / double(samples)));
  uint32_t edge = 0, offByOne = 0, worse = 0, inkPixels = 0;
  std::vector<uint8_t> diff(ref.size(), 255);
  for (size_t i = 0; i < ref.size(); ++i) {
    if (ref[i] != 255 && ref[i] != 0) edge++;
    if (ref[i] == 0) inkPixels++;
    const int d = std::abs(int(got[i]) - int(ref[i]));
    if (d > 1) diff[i] = uint8_t(255 - std::min(255, 4 * d));
    if (d > oneSample + 1) worse++;
    else if (d > 1) offByOne++;
  }
  std::printf("[%s] %ux MSAA: edge pixels %u, full pixels %u, one-sample differences %u (%.3f%%), worse %u\n", name,
              unsigned(samples), edge, inkPixels, offByOne, 100.0 * offByOne / std::max(1u, edge), worse);
  ASSERT_GT(edge, 200u) << "the glyph should have a long anti-aliased edge";
  ASSERT_GT(inkPixels, 2000u);
  const bool pass = worse == 0 && offByOne <= edge / 200;
  if (!pass) {
    const std::string base = outputDir() + "/golden_paren_" + name;
    writeGray(base + "_rendered.png", got);
    writeGray(base + "_reference.png", ref);
    writeGray(base + "_diff.png", diff);
    ADD_FAILURE() << "rendered ')' differs from the exact reference; images at " << base << "_*.png";
  }
}

using GoldenParen = VulkanTest;

TEST_F(GoldenParen, EmulatedBarycentrics4x) {
  compareWithReference(*ctx, VK_SAMPLE_COUNT_4_BIT, BarycentricPath::Emulated, "emulated_4x");
}

TEST_F(GoldenParen, EmulatedBarycentrics8x) {
  if (!(ctx->limits.colorSampleCounts & VK_SAMPLE_COUNT_8_BIT)) GTEST_SKIP() << "device offers no 8x MSAA";
  compareWithReference(*ctx, VK_SAMPLE_COUNT_8_BIT, BarycentricPath::Emulated, "emulated_8x");
}

TEST_F(GoldenParen, ExtensionBarycentrics4x) {
  if (!ctx->features.barycentrics) GTEST_SKIP() << "device has no VK_KHR_fragment_shader_barycentric";
  compareWithReference(*ctx, VK_SAMPLE_COUNT_4_BIT, BarycentricPath::Extension, "extension_4x");
}

TEST_F(GoldenParen, ExtensionBarycentrics8x) {
  if (!ctx->features.barycentrics) GTEST_SKIP() << "device has no VK_KHR_fragment_shader_barycentric";
  if (!(ctx->limits.colorSampleCounts & VK_SAMPLE_COUNT_8_BIT)) GTEST_SKIP() << "device offers no 8x MSAA";
  compareWithReference(*ctx, VK_SAMPLE_COUNT_8_BIT, BarycentricPath::Extension, "extension_8x");
}

TEST_F(GoldenParen, BothPathsAgree) {
  if (!ctx->features.barycentrics) GTEST_SKIP() << "device has no VK_KHR_fragment_shader_barycentric";
  const auto a = render(*ctx, VK_SAMPLE_COUNT_4_BIT, BarycentricPath::Emulated);
  const auto b = render(*ctx, VK_SAMPLE_COUNT_4_BIT, BarycentricPath::Extension);
  ASSERT_EQ(a.size(), b.size());
  uint32_t differ = 0;
  for (size_t i = 0; i < a.size(); ++i) differ += std::abs(int(a[i]) - int(b[i])) > 1;
  std::printf("emulated vs extension, 4x: %u of %zu pixels differ\n", differ, a.size());
  EXPECT_LE(differ, a.size() / 1000) << "the two barycentric paths must give the same image";
}

}  // namespace
}  // namespace meshtext::test
