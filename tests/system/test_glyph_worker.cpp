// The glyph worker (TextSystemOptions::glyphWorker, meshtext/text_system.h "Threads"): frames
// build no glyph themselves; the system's own thread builds them while the test's thread
// prepares, records and submits frames, and each frame draws those finished by then. Every
// frame is either background or what the finished text shows at a pixel (a waiting glyph draws
// nothing); once all are in, the image is byte for byte that of a system without the worker.
// Prewarming on the system's thread while the worker builds the same glyphs, and destroying
// the system while it builds, are safe (ASan and UBSan run this test too).
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>

#include "meshtext/text.h"
#include "support/fonts.h"
#include "support/systems_test.h"

namespace meshtext::test {
namespace {

constexpr uint32_t kW = 320, kH = 96;

// About 250 distinct letters of DejaVu Sans: Latin Extended-A, Greek, Cyrillic.
std::string manyLetters() {
  std::string s;
  auto put = [&](char32_t cp) { s += {char(0xC0 | (cp >> 6)), char(0x80 | (cp & 0x3F))}; };
  for (char32_t cp = 0x100; cp < 0x180; ++cp) put(cp);
  for (char32_t cp = 0x391; cp < 0x3CA; ++cp)
    if (cp != 0x3A2) put(cp);
  for (char32_t cp = 0x410; cp < 0x450; ++cp) put(cp);
  return s;
}

class GlyphWorkerTest : public TextSystemsTest {
 protected:
  TextSystem* makeSystemOf(bool glyphWorker, const TextPipelineDesc& desc = {}, const char* font = fonts::kDejaVuSans) {
    auto made = createTextSystem(*ctx, desc, TextSystemOptions{.glyphWorker = glyphWorker});
    EXPECT_TRUE(made) << made.error();
    if (!made) return nullptr;
    systems.push_back(std::move(*made));
    EXPECT_TRUE(addSystemFont(*systems.back(), font));
    return systems.back().get();
  }
  TextSystem* makeWorkerSystem() { return makeSystemOf(true); }
  TextFrameItems frame() {
    item.key = 1;
    item.utf8 = letters;
    item.font = FontId{0};
    item.sizePx = 11;
    item.wrapWidthPx = kW - 8;
    item.positionPx[0] = 4, item.positionPx[1] = 4;
    return TextFrameItems{std::span(&item, 1), {}, {}, {}};
  }
  std::vector<uint8_t> render(TextSystem& sys) {
    auto target = createRenderTarget(*ctx, RenderTargetDesc{kW, kH, textPipeline(sys).desc.samples});
    EXPECT_TRUE(target) << target.error();
    if (!target) return {};
    auto guard = atScopeExit([&] { destroyRenderTarget(*ctx, *target); });
    TextView view;
    view.width = kW, view.height = kH;
    prepareText(*ctx, sys, frame(), view);
    return drawTextSystem(*ctx, sys, view, *target);
  }
  // Draws until the worker has nothing left (two minutes at most); the last image.
  std::vector<uint8_t> renderUntilBuilt(TextSystem& sys) {
    std::vector<uint8_t> image = render(sys);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (textStats(sys).glyphsWaiting > 0 && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      image = render(sys);
    }
    EXPECT_EQ(textStats(sys).glyphsWaiting, 0u);
    return render(sys);
  }
  std::string letters = manyLetters();
  TextItem item;
};

// Pixels neither background (black) nor the reference's.
size_t wrongPixels(const std::vector<uint8_t>& image, const std::vector<uint8_t>& reference) {
  size_t wrong = 0;
  for (size_t i = 0; i + 3 < image.size() && i + 3 < reference.size(); i += 4) {
    const bool background = image[i] == 0 && image[i + 1] == 0 && image[i + 2] == 0;
    const bool same = image[i] == reference[i] && image[i + 1] == reference[i + 1] && image[i + 2] == reference[i + 2];
    wrong += !background && !same;
  }
  return wrong;
}

TEST_F(GlyphWorkerTest, FramesRecordWhileTheWorkerBuilds) {
  TextSystem* whole = makeSystem();
  TextSystem* worker = makeWorkerSystem();
  ASSERT_TRUE(whole && worker);
  const std::vector<uint8_t> reference = render(*whole);
  const uint32_t glyphs = textStats(*whole).glyphsBuiltThisFrame;
  ASSERT_GT(glyphs, 200u);
  std::vector<uint8_t> image = render(*worker);
  EXPECT_EQ(textStats(*worker).glyphsBuiltThisFrame, 0u) << "the frame builds nothing itself";
  EXPECT_GT(textStats(*worker).glyphsWaiting, 0u);
  uint32_t fromWorker = textStats(*worker).glyphsFromWorker, frames = 1, framesWithSome = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (textStats(*worker).glyphsWaiting > 0 && std::chrono::steady_clock::now() < deadline) {
    image = render(*worker);  // recorded and drawn while the worker goes on
    const TextStats& s = textStats(*worker);
    EXPECT_EQ(s.glyphsBuiltThisFrame, 0u) << "frame " << frames;
    EXPECT_EQ(wrongPixels(image, reference), 0u) << "frame " << frames << ": a pixel no finished glyph has there";
    fromWorker += s.glyphsFromWorker;
    framesWithSome += s.glyphsFromWorker > 0 && s.glyphsWaiting > 0;
    frames++;
  }
  ASSERT_EQ(textStats(*worker).glyphsWaiting, 0u) << "the worker finished within two minutes";
  EXPECT_EQ(fromWorker, glyphs) << "every glyph came from the worker";
  image = render(*worker);
  EXPECT_EQ(image, reference);
  std::printf("[worker] %u glyphs in %u frames, %u of them drawing part of the text\n", glyphs, frames, framesWithSome);
}

TEST_F(GlyphWorkerTest, PrewarmWhileTheWorkerBuildsTheSameGlyphs) {
  TextSystem* whole = makeSystem();
  TextSystem* worker = makeWorkerSystem();
  ASSERT_TRUE(whole && worker);
  const std::vector<uint8_t> reference = render(*whole);
  measureText(*worker, FontId{0}, letters, 11);                         // every glyph to the worker
  Expected<uint32_t> built = prewarmText(*worker, FontId{0}, letters);  // and here too, at once
  ASSERT_TRUE(built) << built.error();
  EXPECT_GT(*built, 0u);
  render(*worker);
  EXPECT_EQ(textStats(*worker).glyphsBuiltThisFrame, 0u) << "prewarmed before the frame";
  const std::vector<uint8_t> image = renderUntilBuilt(*worker);
  EXPECT_EQ(image, reference) << "the glyphs prewarmed and those from the worker are the same";
}

// Analytic anti-aliasing: a layout made while its glyphs waited gets its join variants once
// they are built, so the joined Arabic text matches a system that never waited.
TEST_F(GlyphWorkerTest, LayoutsThatWaitedGetTheirJoinVariants) {
  TextPipelineDesc desc;
  desc.samples = VK_SAMPLE_COUNT_1_BIT;
  desc.antiAliasing = AntiAliasing::Analytic;
  TextSystem* whole = makeSystemOf(false, desc, fonts::kNotoSansArabic);
  TextSystem* worker = makeSystemOf(true, desc, fonts::kNotoSansArabic);
  ASSERT_TRUE(whole && worker);
  letters = "مرحبا بكم في المدينة الكبيرة، الشمس والقمر والنجوم";
  const std::vector<uint8_t> reference = render(*whole);
  EXPECT_EQ(renderUntilBuilt(*worker), reference);
}

TEST_F(GlyphWorkerTest, DestroyingTheSystemStopsTheWorker) {
  TextSystem* worker = makeWorkerSystem();
  ASSERT_TRUE(worker);
  measureText(*worker, FontId{0}, letters, 11);  // about 250 glyphs queued
  const auto start = std::chrono::steady_clock::now();
  destroyTextSystem(*ctx, *worker);
  systems.back().reset();
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::printf("[worker] destroyed with glyphs queued in %.1f ms\n", ms);
}

}  // namespace
}  // namespace meshtext::test
