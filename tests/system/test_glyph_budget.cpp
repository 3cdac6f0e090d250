// The per-frame glyph budget and prewarming (meshtext/text_system.h, "Glyph building"): with a
// budget of 2 glyphs a frame, six new letters take three frames; meanwhile every pixel is
// either background or what the finished frame shows there (a waiting glyph draws nothing,
// never another glyph), and the stats count the glyphs waiting. Prewarming builds ahead of any
// frame, whatever the budget.
#include <gtest/gtest.h>

#include <string>

#include "meshtext/text.h"
#include "support/systems_test.h"

namespace meshtext::test {
namespace {

constexpr uint32_t kW = 200, kH = 48;
constexpr const char* kLetters = "AgWqeS";  // one Text each, 30 px apart: no two glyphs share a pixel

class GlyphBudgetTest : public TextSystemsTest {
 protected:
  // The six letters as HUD text items, white on black.
  std::vector<uint8_t> render(TextSystem& sys) {
    std::vector<TextItem> texts(6);
    for (size_t i = 0; i < texts.size(); ++i) {
      texts[i].key = i;
      texts[i].utf8 = std::string_view(kLetters + i, 1);
      texts[i].font = font;
      texts[i].sizePx = 24;
      texts[i].positionPx[0] = 8.0f + 30.0f * float(i), texts[i].positionPx[1] = 10;
    }
    auto target = createRenderTarget(*ctx, RenderTargetDesc{kW, kH});
    EXPECT_TRUE(target) << target.error();
    if (!target) return {};
    auto targetGuard = atScopeExit([&] { destroyRenderTarget(*ctx, *target); });
    TextView view;
    view.width = kW, view.height = kH;
    prepareText(*ctx, sys, TextFrameItems{texts, {}, {}, {}}, view);
    return drawTextSystem(*ctx, sys, view, *target);
  }
};

struct Compare {
  size_t ink = 0;    // pixels not background
  size_t wrong = 0;  // pixels neither background nor the reference's
  size_t differ = 0;
};
Compare compare(const std::vector<uint8_t>& image, const std::vector<uint8_t>& reference) {
  Compare c;
  for (size_t i = 0; i + 3 < image.size() && i + 3 < reference.size(); i += 4) {
    const bool background = image[i] == 0 && image[i + 1] == 0 && image[i + 2] == 0;
    const bool same = image[i] == reference[i] && image[i + 1] == reference[i + 1] && image[i + 2] == reference[i + 2];
    c.ink += !background;
    c.wrong += !background && !same;
    c.differ += !same;
  }
  return c;
}

TEST_F(GlyphBudgetTest, WaitingGlyphsDrawNothingThenThemselves) {
  TextSystem* whole = makeSystem();
  TextSystem* budgeted = makeSystem();
  ASSERT_TRUE(whole && budgeted);
  const std::vector<uint8_t> reference = render(*whole);
  EXPECT_EQ(textStats(*whole).glyphsBuiltThisFrame, 6u);
  EXPECT_EQ(textStats(*whole).glyphsWaiting, 0u);
  setGlyphBuildBudget(*budgeted, 2);
  size_t lastInk = 0;
  for (uint32_t frame = 0; frame < 4; ++frame) {
    const std::vector<uint8_t> image = render(*budgeted);
    const TextStats& s = textStats(*budgeted);
    EXPECT_EQ(s.characters, 6u) << "every character is in the frame, built or not";
    EXPECT_EQ(s.glyphsBuiltThisFrame, frame < 3 ? 2u : 0u) << "frame " << frame;
    EXPECT_EQ(s.glyphsWaiting, frame < 3 ? 4u - 2u * frame : 0u) << "frame " << frame;
    const Compare c = compare(image, reference);
    EXPECT_EQ(c.wrong, 0u) << "frame " << frame << ": a pixel that no finished glyph has there";
    if (frame < 3) {
      EXPECT_GT(c.ink, lastInk) << "frame " << frame << ": the glyphs built so far draw";
    }
    lastInk = c.ink;
    if (frame >= 2) {
      EXPECT_EQ(c.differ, 0u) << "frame " << frame << ": all six drawn";
    } else {
      EXPECT_GT(c.differ, 0u) << "frame " << frame << ": some letters wait";
    }
  }
}

TEST_F(GlyphBudgetTest, PrewarmBuildsWhateverTheBudget) {
  TextSystem* whole = makeSystem();
  TextSystem* warm = makeSystem();
  ASSERT_TRUE(whole && warm);
  const std::vector<uint8_t> reference = render(*whole);
  setGlyphBuildBudget(*warm, 0);  // frames build nothing
  Expected<uint32_t> built = prewarmText(*warm, font, kLetters);
  ASSERT_TRUE(built) << built.error();
  EXPECT_EQ(*built, 6u);
  const std::vector<uint8_t> image = render(*warm);
  EXPECT_EQ(textStats(*warm).glyphsBuiltThisFrame, 0u);
  EXPECT_EQ(textStats(*warm).glyphsWaiting, 0u);
  EXPECT_EQ(compare(image, reference).differ, 0u);
  // A glyph left waiting by a frame is built by a later prewarm of the same string.
  const std::string more = "Zz";
  measureText(*warm, font, more, 16);  // laid out within the budget of 0: both wait
  Expected<uint32_t> again = prewarmText(*warm, font, more);
  ASSERT_TRUE(again) << again.error();
  EXPECT_EQ(*again, 2u);
  Expected<uint32_t> bad = prewarmText(*warm, FontId{3}, "x");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().find("font 3"), std::string::npos) << bad.error();
  EXPECT_FALSE(prewarmFont(*warm, FontId{}));
}

}  // namespace
}  // namespace meshtext::test
