// Pixel bounds of Label3D, VectorArt and VectorArt3D (text_system.h, labelBounds / artBounds /
// worldArtBounds) against the drawn image: every pixel a component covers lies in its box (whole
// pixels), and the box is no more than a little larger than the covered pixels (glyph bounds
// include curve control points). A world drawing's tint (VectorArt3D::tint) multiplies every
// shape's colour as VectorArt's does; a tint that is not finite is reported and the drawing skipped.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "meshtext/text.h"
#include "support/text_scene.h"
#include "support/vk_test.h"

namespace meshtext::test {
namespace {

using Pixels = std::vector<uint8_t>;  // RGBA8, top row first

// Two squares side by side: white on the left, orange (#ff8000) on the right, 10 x 10 each.
constexpr const char* kSquaresSvg = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 20 10'>"
                                    "<rect x='0' y='0' width='10' height='10' fill='#ffffff'/>"
                                    "<rect x='10' y='0' width='10' height='10' fill='#ff8000'/></svg>";

TextView camera(uint32_t w, uint32_t h, glm::vec3 eye, glm::vec3 at) {
  TextView v;
  v.width = w, v.height = h;
  v.cameraPosition = eye;
  v.view = glm::lookAt(eye, at, glm::vec3(0, 1, 0));
  v.projection = perspectiveVulkan(0.9f, float(w) / float(h), 0.1f, 100.0f);
  return v;
}

// The box of the pixels that are not background (black), as [x0, x1) x [y0, y1).
struct Inked {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  bool empty() const { return x1 < 0; }
};
Inked inkedBox(const Pixels& p, uint32_t w, uint32_t h) {
  Inked b;
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      const uint8_t* q = &p[(size_t(y) * w + x) * 4];
      if (q[0] == 0 && q[1] == 0 && q[2] == 0) continue;
      b.x0 = std::min(b.x0, int(x)), b.y0 = std::min(b.y0, int(y));
      b.x1 = std::max(b.x1, int(x) + 1), b.y1 = std::max(b.y1, int(y) + 1);
    }
  return b;
}

// Every inked pixel inside the bounds (rounded out to whole pixels), and every side of the
// bounds within `slack` pixels of the inked box.
void expectBoundsMatch(const std::optional<PixelBoundsPx>& b, const Inked& ink, float slack, const std::string& what) {
  ASSERT_TRUE(b.has_value()) << what;
  ASSERT_FALSE(ink.empty()) << what;
  EXPECT_GE(ink.x0, std::floor(b->x0)) << what;
  EXPECT_GE(ink.y0, std::floor(b->y0)) << what;
  EXPECT_LE(ink.x1, std::ceil(b->x1)) << what;
  EXPECT_LE(ink.y1, std::ceil(b->y1)) << what;
  EXPECT_LE(float(ink.x0) - b->x0, slack) << what;
  EXPECT_LE(float(ink.y0) - b->y0, slack) << what;
  EXPECT_LE(b->x1 - float(ink.x1), slack) << what;
  EXPECT_LE(b->y1 - float(ink.y1), slack) << what;
}

class PixelBoundsTest : public VulkanTest {
 protected:
  void SetUp() override {
    VulkanTest::SetUp();
    if (HasFatalFailure() || IsSkipped()) return;
    sys = createTestTextSystem(*ctx, font, desc);
    ASSERT_TRUE(sys);
    auto drawing = parseSvg(kSquaresSvg, "squares.svg");
    ASSERT_TRUE(drawing) << drawing.error();
    squares = addSystemArt(*sys, *drawing, "squares.svg");
  }
  void TearDown() override {
    if (sys) destroyTextSystem(*ctx, *sys);
    sys.reset();
    VulkanTest::TearDown();
  }
  // One prepareText for `views`, one draw each into a target of its size cleared to black.
  std::vector<Pixels> render(std::span<const TextView> views) {
    std::vector<RenderTarget> targets;
    for (const TextView& v : views) {
      auto t = createRenderTarget(*ctx, RenderTargetDesc{v.width, v.height, desc.samples, desc.colorFormat});
      EXPECT_TRUE(t) << t.error();
      if (t) targets.push_back(*t);
    }
    auto targetGuard = atScopeExit([&] {
      for (RenderTarget& t : targets) destroyRenderTarget(*ctx, t);
    });
    if (targets.size() != views.size()) return {};
    FrameRing ring = createFrameRing(*ctx, 1);
    auto ringGuard = atScopeExit([&] { destroyFrameRing(*ctx, ring); });
    prepareText(*ctx, *sys, registry, views);
    Frame& f = beginFrame(*ctx, ring);
    recordTextUploads(*ctx, f.cmd, FrameUpload{&f.upload}, *sys);
    for (uint32_t v = 0; v < views.size(); ++v) {
      beginRendering(*ctx, f.cmd, targets[v], ClearValues{{0, 0, 0, 1}});
      recordTextDraw(*ctx, f.cmd, *sys, v);
      endRendering(*ctx, f.cmd, targets[v]);
      recordReadback(*ctx, f.cmd, targets[v]);
    }
    submitFrame(*ctx, ring, f);
    waitFrames(*ctx, ring);
    std::vector<Pixels> out;
    for (RenderTarget& t : targets) out.push_back(readPixels(*ctx, t));
    return out;
  }
  Entity label(glm::vec3 at, const char* text, bool billboard) {
    const Entity e = createEntity(registry);
    add<Transform>(registry, e).translation = at;
    Label3D& l = add<Label3D>(registry, e);
    l.utf8 = text;
    l.font = font;
    l.size = 28;
    l.billboard = billboard;
    l.depthTested = false;
    return e;
  }
  Entity worldArt(glm::vec3 at) {
    const Entity e = createEntity(registry);
    add<Transform>(registry, e).translation = at;
    VectorArt3D& a = add<VectorArt3D>(registry, e);
    a.art = squares;
    a.metresPerUnit = 0.1f;
    a.depthTested = false;
    return e;
  }
  TextPipelineDesc desc{};
  TextSystemPtr sys;
  FontId font;
  ArtId squares;
  Registry registry;
};

// A billboard and a label in its plane turned 50 degrees about y, each alone in two views of
// other cameras and sizes: the box of each view against that view's image.
TEST_F(PixelBoundsTest, LabelBoundsHoldTheDrawnPixelsInEveryView) {
  const TextView views[] = {camera(200, 120, glm::vec3(0, 1, 6), glm::vec3(0, 1, 0)),
                            camera(160, 150, glm::vec3(2.5f, 2, 4), glm::vec3(0, 1, 0))};
  for (bool billboard : {true, false}) {
    const Entity e = label(glm::vec3(0.3f, 1, 0), "Boxy Wg", billboard);
    if (!billboard) add<Transform>(registry, e).rotation = glm::angleAxis(glm::radians(50.0f), glm::vec3(0, 1, 0));
    updateTransforms(registry);
    const std::vector<Pixels> images = render(views);
    ASSERT_EQ(images.size(), 2u);
    for (uint32_t v = 0; v < 2; ++v) {
      const std::string what = std::string(billboard ? "billboard" : "plane") + ", view " + std::to_string(v);
      expectBoundsMatch(labelBounds(*sys, e, v), inkedBox(images[v], views[v].width, views[v].height), 2.5f, what);
    }
    EXPECT_FALSE(labelBounds(*sys, e, 2).has_value()) << "no such view";
    destroyEntity(registry, e);
  }
}

// A label behind the camera draws nothing: no bounds; one drawn in only the second view has
// bounds there only.
TEST_F(PixelBoundsTest, LabelBehindTheCameraHasNoBounds) {
  const TextView views[] = {camera(160, 96, glm::vec3(0, 1, 6), glm::vec3(0, 1, 0)),
                            camera(160, 96, glm::vec3(0, 1, -6), glm::vec3(0, 1, 0))};
  const Entity e = label(glm::vec3(0, 1, -8), "behind", true);  // behind view 1's camera, in front of view 0's
  const Entity back = label(glm::vec3(0, 1, 8), "back", true);  // behind view 0's camera
  updateTransforms(registry);
  const std::vector<Pixels> images = render(views);
  ASSERT_EQ(images.size(), 2u);
  EXPECT_TRUE(labelBounds(*sys, e, 0).has_value());
  EXPECT_FALSE(labelBounds(*sys, e, 1).has_value());
  EXPECT_FALSE(labelBounds(*sys, back, 0).has_value());
  ASSERT_TRUE(labelBounds(*sys, back, 1).has_value());
}

// HUD art: the squares at whole pixels, so the box is exactly the covered pixels; a clip
// rectangle cuts it; a hidden drawing has none.
TEST_F(PixelBoundsTest, ArtBoundsAreTheCoveredPixels) {
  const Entity e = createEntity(registry);
  VectorArt& a = add<VectorArt>(registry, e);
  a.art = squares;
  a.scale = 3;
  a.positionPx[0] = 17, a.positionPx[1] = 9;
  const TextView view = camera(120, 80, glm::vec3(0, 0, 5), glm::vec3(0));
  std::vector<Pixels> images = render(std::span(&view, 1));
  ASSERT_EQ(images.size(), 1u);
  expectBoundsMatch(artBounds(*sys, e), inkedBox(images[0], view.width, view.height), 0.0f, "unclipped");
  const std::optional<PixelBoundsPx> b = artBounds(*sys, e);
  ASSERT_TRUE(b.has_value());
  EXPECT_FLOAT_EQ(b->x0, 17);
  EXPECT_FLOAT_EQ(b->y0, 9);
  EXPECT_FLOAT_EQ(b->x1, 77);
  EXPECT_FLOAT_EQ(b->y1, 39);
  get<VectorArt>(registry, e).clipPx = ClipRectPx{30, 0, 50, 20};
  images = render(std::span(&view, 1));
  expectBoundsMatch(artBounds(*sys, e), inkedBox(images[0], view.width, view.height), 0.0f, "clipped");
  get<VectorArt>(registry, e).visible = false;
  images = render(std::span(&view, 1));
  EXPECT_FALSE(artBounds(*sys, e).has_value());
  EXPECT_FALSE(labelBounds(*sys, e).has_value()) << "not a label";
}

// World art seen head on: the squares' centres show each colour times the tint, and its box
// holds the drawn pixels. A NaN tint is reported by name and the drawing skipped.
TEST_F(PixelBoundsTest, WorldArtTintAndBounds) {
  const Entity e = worldArt(glm::vec3(0, 0, 0));
  updateTransforms(registry);
  const TextView view = camera(160, 120, glm::vec3(0, 0, 3), glm::vec3(0));
  const float tint[4] = {0.2f, 0.6f, 1.0f, 0.5f};
  std::copy(tint, tint + 4, get<VectorArt3D>(registry, e).tint);
  std::vector<Pixels> images = render(std::span(&view, 1));
  ASSERT_EQ(images.size(), 1u);
  const std::optional<PixelBoundsPx> b = worldArtBounds(*sys, e);
  expectBoundsMatch(b, inkedBox(images[0], view.width, view.height), 1.0f, "world art");
  const float cy = (b->y0 + b->y1) / 2, left = b->x0 + (b->x1 - b->x0) / 4, right = b->x1 - (b->x1 - b->x0) / 4;
  for (int c = 0; c < 3; ++c) {
    const uint8_t l = images[0][(size_t(cy) * view.width + size_t(left)) * 4 + c];
    const uint8_t r = images[0][(size_t(cy) * view.width + size_t(right)) * 4 + c];
    const double orange = c == 0 ? 255.0 : c == 1 ? 128.0 : 0.0;
    EXPECT_NEAR(l, 255.0 * tint[c] * tint[3], 1.0) << "white square, channel " << c;
    EXPECT_NEAR(r, orange * tint[c] * tint[3], 1.0) << "orange square, channel " << c;
  }
  get<VectorArt3D>(registry, e).tint[1] = std::nanf("");
  images = render(std::span(&view, 1));
  const std::span<const TextDiagnostic> d = textDiagnostics(*sys);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].component, TextComponent::VectorArt3D);
  EXPECT_EQ(d[0].field, "tint[1]");
  EXPECT_TRUE(d[0].skipped);
  EXPECT_EQ(inkedBox(images[0], view.width, view.height).empty(), true) << "skipped";
  EXPECT_FALSE(worldArtBounds(*sys, e).has_value());
}

}  // namespace
}  // namespace meshtext::test
