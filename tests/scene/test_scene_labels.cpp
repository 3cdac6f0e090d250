// The sample scene (samples/scene_labels) headless, 30 scripted frames, against its golden
// image. This golden is a regression image: it was rendered by meshtext itself and checked by
// eye when it was made (MESHTEXT_UPDATE_GOLDENS=1 rewrites it); the exactness of the text in
// it is proven independently by test_text_quality and test_text_renderer. Tolerance: mean
// absolute difference under 0.5/255 and at most 0.5% of pixels off by more than 8/255.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "meshtext/engine.h"
#include "support/vk_test.h"

namespace meshtext::test {
namespace {

void compareWithGolden(const std::string& out, const std::string& golden, const std::string& renderer) {
  auto a = readPng(out), b = readPng(golden);
  ASSERT_TRUE(a) << a.error();
  ASSERT_TRUE(b) << b.error();
  ASSERT_EQ(a->width, b->width);
  ASSERT_EQ(a->height, b->height);
  double sum = 0;
  size_t off = 0;
  ImageRGBA8 diff{a->width, a->height, std::vector<uint8_t>(a->pixels.size(), 255)};
  for (size_t i = 0; i < a->pixels.size(); i += 4) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(int(a->pixels[i + c]) - int(b->pixels[i + c]));
      sum += d;
      worst = std::max(worst, d);
    }
    if (worst > 8) {
      off++;
      diff.pixels[i + 1] = diff.pixels[i + 2] = 0;
    }
  }
  const double mean = sum / (a->pixels.size() / 4 * 3);
  const size_t pixels = a->pixels.size() / 4;
  std::printf("scene (--renderer %s) vs golden: mean %.3f/255, %zu of %zu pixels off by more than 8\n",
              renderer.c_str(), mean, off, pixels);
  if (mean >= 0.5 || off > pixels / 200) {
    (void)writePng(outputDir() + "/scene_labels_diff_" + renderer + ".png", diff);
    ADD_FAILURE() << "scene differs from " << golden << "; diff at " << outputDir() << "/scene_labels_diff_" << renderer
                  << ".png";
  }
}

// The golden image, drawn by the text renderer the device gets by default (the indirect one on
// lavapipe) and by the mesh renderer.
TEST(SceneLabels, MatchesItsGoldenImage) {
  for (const char* renderer : {"auto", "mesh"}) {
    SCOPED_TRACE(std::string("--renderer ") + renderer);
    const bool update = std::getenv("MESHTEXT_UPDATE_GOLDENS") && std::string(renderer) == "mesh";
    if (std::getenv("MESHTEXT_UPDATE_GOLDENS") && !update) continue;
    const std::string out = outputDir() + "/scene_labels_" + renderer + ".png";
    const std::string golden = std::string(MESHTEXT_SOURCE_DIR) + "/tests/golden/scene_labels.png";
    const std::string cmd = std::string(MESHTEXT_SCENE_LABELS_EXE) + " --frames 30 --validation --renderer " +
                            renderer + " --capture " + (update ? golden : out) + " > /dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd << " (exit 3: validation messages)";
    if (update) GTEST_SKIP() << "golden rewritten";
    compareWithGolden(out, golden, renderer);
  }
}

}  // namespace
}  // namespace meshtext::test
