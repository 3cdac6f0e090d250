// samples/hello_text (README.md's integration example) run as a program: it exits 0 with
// validation on, and its PNG holds the HUD text at its position, the world label where the
// camera sees its entity, and nothing elsewhere.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "meshtext/engine.h"
#include "support/vk_test.h"

namespace meshtext::test {
namespace {

// Pixels brighter than the sample's dark background in [x0, x1) x [y0, y1).
uint32_t inkIn(const ImageRGBA8& image, uint32_t x0, uint32_t y0, uint32_t x1, uint32_t y1) {
  uint32_t n = 0;
  for (uint32_t y = y0; y < y1; ++y)
    for (uint32_t x = x0; x < x1; ++x) n += image.pixels[(size_t(y) * image.width + x) * 4] > 128;
  return n;
}

TEST(HelloText, DrawsTheHudTextAndTheLabel) {
  const std::string out = outputDir() + "/hello_text.png";
  const std::string cmd = std::string(MESHTEXT_HELLO_TEXT_EXE) + " --validation -o " + out + " > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd << " (exit 3: validation messages)";
  auto image = readPng(out);
  ASSERT_TRUE(image) << image.error();
  ASSERT_EQ(image->width, 320u);
  ASSERT_EQ(image->height, 200u);
  const uint32_t all = inkIn(*image, 0, 0, 320, 200);
  // "Score: 42" at 24 px from (16, 16): one line of about 110 px.
  const uint32_t hud = inkIn(*image, 16, 16, 140, 48);
  // "Town Hall": its bottom centre at the entity, 1 m up, straight ahead of the camera (which
  // looks along -z at the same height): the middle of the image, the label just above it.
  const uint32_t label = inkIn(*image, 100, 70, 220, 101);
  EXPECT_GT(hud, 200u);
  EXPECT_GT(label, 200u);
  EXPECT_EQ(all, hud + label) << "ink outside the two texts";
}

}  // namespace
}  // namespace meshtext::test
