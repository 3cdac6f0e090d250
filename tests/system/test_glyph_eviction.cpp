// The glyph-table budget (meshtext/text_system.h, "Glyph-table budget"): a system with a budget
// draws every frame exactly as one without (byte for byte) while its tables stay under the
// budget; the glyphs drawn least recently are the ones dropped; frames in flight keep the
// tables they were recorded with (the validation layer reports any use of a destroyed
// buffer); join variants' entries are reused, so cycling text does not grow the entry table.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "meshtext/text.h"
#include "support/fonts.h"
#include "support/systems_test.h"

namespace meshtext::test {
namespace {

constexpr uint32_t kW = 256, kH = 40;

// Word k of a pool of distinct letters (Latin, Greek, Cyrillic): words 0..kWords-1 share no
// letter, so each new word needs glyphs of its own.
constexpr int kWords = 12;
std::string word(int k) {
  static const char32_t first[] = {U'A', U'a', U'\u0391', U'\u03B1', U'\u0410', U'\u0430'};
  std::string s;
  for (int i = 0; i < 8; ++i) {
    const char32_t cp = first[k % 6] + char32_t((k / 6) * 8 + i);
    if (cp < 0x80) s += char(cp);
    else s += {char(0xC0 | (cp >> 6)), char(0x80 | (cp & 0x3F))};
  }
  return s;
}

class GlyphEvictionTest : public TextSystemsTest {
 protected:
  // HUD items: "1234" (when `hello`: no letter of the words) and the given strings, one line each.
  // (Items keep views of the strings: the fixture holds them until the next call.)
  TextFrameItems items(std::vector<std::string> strings, bool hello) {
    held = std::move(strings);
    texts.clear();
    if (hello) texts.push_back(text(0, "1234", 0));
    for (size_t i = 0; i < held.size(); ++i) texts.push_back(text(1 + i, held[i], 1 + i));
    return TextFrameItems{texts, {}, {}, {}};
  }
  TextItem text(uint64_t key, std::string_view utf8, size_t line) const {
    TextItem t;
    t.key = key;
    t.utf8 = utf8;
    t.font = font;
    t.sizePx = 14;
    t.positionPx[0] = 4, t.positionPx[1] = 2.0f + 12.0f * float(line);
    return t;
  }
  std::vector<uint8_t> render(TextSystem& sys, const TextFrameItems& frame) {
    auto target = createRenderTarget(*ctx, RenderTargetDesc{kW, kH, textPipeline(sys).desc.samples});
    EXPECT_TRUE(target) << target.error();
    if (!target) return {};
    auto guard = atScopeExit([&] { destroyRenderTarget(*ctx, *target); });
    prepareText(*ctx, sys, frame, view());
    return drawTextSystem(*ctx, sys, view(), *target);
  }
  static TextView view() {
    TextView v;
    v.width = kW, v.height = kH;
    return v;
  }
  // The entries' bytes plus room for about `glyphs` glyphs of `sys`'s glyph data so far.
  static size_t budgetFor(const TextSystem& sys, double glyphs, uint32_t built) {
    const GlyphTablesSize s = glyphTablesSize(glyphTables(sys));
    const double perGlyph = double(s.glyphlets + s.vertices + s.triangles + s.bands + s.curves) / built;
    return s.entries + size_t(perGlyph * glyphs);
  }
  std::vector<TextItem> texts;
  std::vector<std::string> held;
};

TEST_F(GlyphEvictionTest, FramesMatchAnUnboundedSystemUnderTheBudget) {
  TextSystem* whole = makeSystem();
  TextSystem* bounded = makeSystem();
  ASSERT_TRUE(whole && bounded);
  render(*whole, items({word(0), word(1)}, true));
  // Room for about 40 glyphs: "1234" (4) and two words (16) fit, twelve words do not.
  const size_t budget = budgetFor(*whole, 40, textStats(*whole).glyphsBuiltThisFrame);
  setGlyphTableBudget(*bounded, budget);
  uint32_t evicted = 0;
  for (int f = 0; f < kWords; ++f) {
    const TextFrameItems frame = items({word(f), word((f + 5) % kWords)}, true);
    const std::vector<uint8_t> expected = render(*whole, frame);
    const std::vector<uint8_t> image = render(*bounded, frame);
    EXPECT_EQ(image, expected) << "frame " << f;
    const TextStats& s = textStats(*bounded);
    EXPECT_LE(s.glyphTableBytes, budget) << "frame " << f;
    EXPECT_FALSE(s.glyphTableOverBudget) << "frame " << f;
    evicted += s.glyphsEvicted;
  }
  EXPECT_GT(evicted, 0u) << "the words do not fit the budget together";
  EXPECT_GT(textStats(*whole).glyphTableBytes, budget) << "without a budget the tables outgrow it";
  EXPECT_EQ(textStats(*whole).glyphsEvicted, 0u);
}

TEST_F(GlyphEvictionTest, TheGlyphsDrawnLeastRecentlyGoFirst) {
  TextSystem* sys = makeSystem();
  ASSERT_TRUE(sys);
  render(*sys, items({word(0)}, true));
  const uint32_t built = textStats(*sys).glyphsBuiltThisFrame;
  ASSERT_EQ(built, 12u);  // four digits and eight letters
  setGlyphTableBudget(*sys, budgetFor(*sys, 30, built));
  uint32_t evicted = 0;
  for (int f = 1; f < kWords; ++f) {
    render(*sys, items({word(f)}, true));
    evicted += textStats(*sys).glyphsEvicted;
  }
  ASSERT_GT(evicted, 0u);
  render(*sys, items({}, true));
  EXPECT_EQ(textStats(*sys).glyphsBuiltThisFrame, 0u) << "1234 is drawn every frame: never dropped";
  render(*sys, items({word(kWords - 1)}, false));
  EXPECT_EQ(textStats(*sys).glyphsBuiltThisFrame, 0u) << "the last word was drawn two frames ago";
  render(*sys, items({word(0)}, false));
  EXPECT_EQ(textStats(*sys).glyphsBuiltThisFrame, 8u) << "the first word was dropped and is built again";
}

TEST_F(GlyphEvictionTest, AFrameLargerThanTheBudgetIsDrawnAndFlagged) {
  TextSystem* whole = makeSystem();
  TextSystem* bounded = makeSystem();
  ASSERT_TRUE(whole && bounded);
  setGlyphTableBudget(*bounded, 1);
  const TextFrameItems frame = items({word(0), word(1), word(2)}, true);
  const std::vector<uint8_t> expected = render(*whole, frame);
  EXPECT_EQ(render(*bounded, frame), expected);
  EXPECT_TRUE(textStats(*bounded).glyphTableOverBudget);
  EXPECT_EQ(textStats(*bounded).glyphsEvicted, 0u) << "nothing but the frame's own glyphs";
  const TextFrameItems other = items({word(3)}, false);
  EXPECT_EQ(render(*bounded, other), render(*whole, other));
  EXPECT_GE(textStats(*bounded).glyphsEvicted, 28u) << "every glyph of the earlier frame goes";
}

// Recorded uploads with three frames in flight: each compaction's new buffers are used by
// the next frame while the frames before still read the old ones (retired to their frame).
TEST_F(GlyphEvictionTest, FramesInFlightKeepTheTablesTheyWereRecordedWith) {
  TextSystem* whole = makeSystem();
  ASSERT_TRUE(whole);
  render(*whole, items({word(0)}, true));
  const size_t budget = budgetFor(*whole, 28, textStats(*whole).glyphsBuiltThisFrame);
  auto made =
      createTextSystem(*ctx, TextPipelineDesc{}, TextSystemOptions{.glyphUploads = GlyphUploads::InCommandBuffer});
  ASSERT_TRUE(made) << made.error();
  TextSystem& recorded = **made;
  auto systemGuard = atScopeExit([&] { destroyTextSystem(*ctx, recorded); });
  ASSERT_TRUE(addSystemFont(recorded, fonts::kDejaVuSans));
  setGlyphTableBudget(recorded, budget);
  auto target = createRenderTarget(*ctx, RenderTargetDesc{kW, kH});
  ASSERT_TRUE(target) << target.error();
  auto targetGuard = atScopeExit([&] { destroyRenderTarget(*ctx, *target); });
  FrameRing ring = createFrameRing(*ctx, 3);
  auto ringGuard = atScopeExit([&] { destroyFrameRing(*ctx, ring); });
  uint32_t evicted = 0;
  for (int f = 0; f < kWords; ++f) {
    const bool last = f == kWords - 1;
    Frame& frame = beginFrame(*ctx, ring);
    prepareText(*ctx, recorded, items({word(f)}, true), view());
    evicted += textStats(recorded).glyphsEvicted;
    recordTextUploads(*ctx, frame.cmd, FrameUpload{&frame.upload}, recorded);
    beginRendering(*ctx, frame.cmd, *target, ClearValues{{0, 0, 0, 1}});
    recordTextDraw(*ctx, frame.cmd, recorded);
    endRendering(*ctx, frame.cmd, *target);
    if (last) recordReadback(*ctx, frame.cmd, *target);
    submitFrame(*ctx, ring, frame);  // not waited for: up to three frames in flight
  }
  waitFrames(*ctx, ring);
  EXPECT_GT(evicted, 0u);
  const std::vector<uint8_t> image = readPixels(*ctx, *target);
  EXPECT_EQ(image, render(*whole, items({word(kWords - 1)}, true)));
}

// Analytic anti-aliasing with an Arabic font: every word makes join variants; with a budget
// the variants of words no longer drawn are dropped and their entries given to new ones.
TEST_F(GlyphEvictionTest, JoinVariantEntriesAreReused) {
  TextPipelineDesc desc;
  desc.samples = VK_SAMPLE_COUNT_1_BIT;
  desc.antiAliasing = AntiAliasing::Analytic;
  auto made = createTextSystem(*ctx, desc);
  ASSERT_TRUE(made) << made.error();
  TextSystem& sys = **made;
  auto guard = atScopeExit([&] { destroyTextSystem(*ctx, sys); });
  Expected<FontId> arabic = addSystemFont(sys, fonts::kNotoSansArabic);
  ASSERT_TRUE(arabic) << arabic.error();
  font = *arabic;
  const std::vector<std::string> words = {"سلام عليكم يا صديقي",  "مرحبا بكم في المدينة", "كتاب جميل جدا",
                                          "الشمس والقمر والنجوم", "بيت كبير في الجبل",    "طريق طويل إلى البحر"};
  render(sys, items({words[0]}, false));
  setGlyphTableBudget(sys, budgetFor(sys, 6, textStats(sys).glyphsBuiltThisFrame));
  std::vector<size_t> entries{glyphTables(sys).entries.size()};  // after each cycle
  uint32_t evicted = 0;
  for (int cycle = 0; cycle < 3; ++cycle) {
    for (const std::string& w : words) {
      render(sys, items({w}, false));
      evicted += textStats(sys).glyphsEvicted;
    }
    entries.push_back(glyphTables(sys).entries.size());
  }
  EXPECT_GT(evicted, 0u);
  std::printf("[eviction] entries %zu, after each cycle %zu %zu %zu; %u glyphs dropped\n", entries[0], entries[1],
              entries[2], entries[3], evicted);
  const size_t variantsPerCycle = entries[1] - entries[0];
  ASSERT_GT(variantsPerCycle, 4u) << "the words make join variants";
  EXPECT_LT(entries[3] - entries[1], variantsPerCycle / 2) << "later cycles' variants take dropped ones' entries";
}

}  // namespace
}  // namespace meshtext::test
