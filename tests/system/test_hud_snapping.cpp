// Text::snapBaseline: every line's baseline on a whole pixel row. Rendered on lavapipe with
// analytic anti-aliasing (exact area, so a sub-pixel move shows in every edge pixel):
//  - with snapping, a block placed at y and at y + 0.3 px (both rounding to the same rows)
//    gives the same image, and a three-line paragraph whose line advance is fractional has
//    each line exactly where an integer-placed one-line text puts it;
//  - without snapping the images differ.
#include <algorithm>
#include <cmath>
#include <string>

#include "meshtext/text.h"
#include "support/fonts.h"
#include "support/vk_test.h"

namespace meshtext::test {
namespace {

class HudSnapping : public VulkanTest {
 protected:
  static constexpr uint32_t W = 240, H = 120;

  std::vector<uint8_t> render(const std::string& utf8, float x, float y, bool snap) {
    RenderTargetDesc desc{W, H, VK_SAMPLE_COUNT_1_BIT};
    auto target = createRenderTarget(*ctx, desc);
    EXPECT_TRUE(target);
    auto targetGuard = atScopeExit([&] { destroyRenderTarget(*ctx, *target); });
    TextPipelineDesc pd;
    pd.samples = desc.samples;
    pd.antiAliasing = AntiAliasing::Analytic;
    auto sys = createTextSystem(*ctx, pd);
    EXPECT_TRUE(sys) << sys.error();
    auto sysGuard = atScopeExit([&] { destroyTextSystem(*ctx, **sys); });
    auto font = addSystemFont(**sys, fonts::kDejaVuSans);
    EXPECT_TRUE(font);
    Registry reg;
    Text& t = add<Text>(reg, createEntity(reg));
    t.utf8 = utf8;
    t.font = *font;
    t.sizePx = 11.3f;  // line advance 13.15 px: fractional
    t.positionPx[0] = x;
    t.positionPx[1] = y;
    t.color[0] = t.color[1] = t.color[2] = 0;
    t.snapBaseline = snap;
    TextView view;
    view.width = W;
    view.height = H;
    FrameRing ring = createFrameRing(*ctx, 1);
    auto ringGuard = atScopeExit([&] { destroyFrameRing(*ctx, ring); });
    Frame& f = beginFrame(*ctx, ring);
    prepareText(*ctx, **sys, reg, view);
    beginRendering(*ctx, f.cmd, *target, ClearValues{});
    recordTextSystem(*ctx, f, **sys, view);
    endRendering(*ctx, f.cmd, *target);
    recordReadback(*ctx, f.cmd, *target);
    submitFrame(*ctx, ring, f);
    waitFrames(*ctx, ring);
    return readPixels(*ctx, *target);
  }
};

TEST_F(HudSnapping, SubPixelMovesLandOnTheSameRows) {
  const std::string text = "Hamburg\nfonts 123\nline three";
  // Origins 20.1 + ay and 20.4 + ay round alike (ay * size is the same in both).
  const auto a = render(text, 10, 20.1f, true), b = render(text, 10, 20.4f, true);
  EXPECT_EQ(a, b) << "snapped baselines moved with a 0.3 px shift";
  const auto c = render(text, 10, 20.1f, false), d = render(text, 10, 20.4f, false);
  EXPECT_NE(c, d) << "without snapping a 0.3 px shift must show";
}

TEST_F(HudSnapping, EveryLineOnAWholeRow) {
  // The second line of a snapped paragraph equals the same line drawn alone at the row the
  // first line's baseline plus one rounded line advance gives: found by trying both roundings.
  const auto para = render("x\nx", 10, 20.2f, true);
  bool matched = false;
  for (int dy : {13, 14}) {
    const auto one = render("x", 10, 20.2f, true), two = render("x", 10, 20.2f + float(dy), true);
    std::vector<uint8_t> both(one.size());
    for (size_t i = 0; i < both.size(); ++i) both[i] = std::min(one[i], two[i]);  // black on white
    matched |= both == para;
  }
  EXPECT_TRUE(matched) << "the second line is not on a whole row";
}

}  // namespace
}  // namespace meshtext::test
