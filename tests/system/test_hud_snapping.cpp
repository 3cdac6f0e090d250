// Text::snapBaseline: every line's baseline on a whole pixel row. Rendered on lavapipe with
// analytic anti-aliasing (exact area, so a sub-pixel move shows in every edge pixel):
//  - with snapping, a block placed at y and at y + 0.3 px (both rounding to the same rows)
//    gives the same image, and a two-line paragraph whose line advance is fractional has
//    each line exactly where an integer-placed one-line text puts it, slanted too;
//  - without snapping the images differ.
// Rich text (spans: a colour, a second size, faux italic, an underline, an inline icon, a COLR
// glyph; a line height factor), in the analytic 1x mode and at 4x MSAA:
//  - with snapping, the second of two equal lines (a colour glyph too) is the first moved down by
//    whole rows, byte for byte (text effects: within float rounding); without snapping it is not;
//  - with snapping, a rich text whose spans change nothing visible is the plain text's image;
//  - with snapping, a sub-pixel move that rounds to the same rows changes nothing, and a size
//    drawn after another from the same cached layout gives the image a new system gives.
// textBounds' line boxes, plain and rich, lie where the snapped lines are drawn.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "meshtext/colr_font.h"
#include "meshtext/text.h"
#include "support/fonts.h"
#include "support/text_scene.h"
#include "support/vk_test.h"

namespace meshtext::test {
namespace {

class HudSnapping : public VulkanTest {
 protected:
  static constexpr uint32_t W = 240, H = 120;

  std::vector<uint8_t> render(const std::string& utf8, float x, float y, bool snap, float slant = 0) {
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
    t.effects.slant = slant;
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
  // Slanted too: each glyph leans about its own line's baseline, so the line moves straight down.
  for (float slant : {0.0f, 0.25f}) {
    SCOPED_TRACE("slant " + std::to_string(slant));
    const auto para = render("x\nx", 10, 20.2f, true, slant);
    bool matched = false;
    for (int dy : {13, 14}) {
      const auto one = render("x", 10, 20.2f, true, slant), two = render("x", 10, 20.2f + float(dy), true, slant);
      std::vector<uint8_t> both(one.size());
      for (size_t i = 0; i < both.size(); ++i) both[i] = std::min(one[i], two[i]);  // black on white
      matched |= both == para;
    }
    EXPECT_TRUE(matched) << "the second line is not on a whole row";
  }
}

// ---- Rich text ---------------------------------------------------------------------------------

using Pixels = std::vector<uint8_t>;  // RGBA8, top row first

class RichHudSnapping : public VulkanTest {
 protected:
  static constexpr uint32_t W = 256, H = 112;

  void TearDown() override {
    release();
    VulkanTest::TearDown();
  }
  void release() {
    if (sys) destroyTextSystem(*ctx, *sys);
    sys.reset();
    if (hasTarget) destroyRenderTarget(*ctx, target);
    hasTarget = false;
  }
  // A system (DejaVu Sans, the icon drawing) drawing into a W x H target.
  void makeSystem(VkSampleCountFlagBits samples) {
    release();
    auto t = createRenderTarget(*ctx, RenderTargetDesc{W, H, samples});
    ASSERT_TRUE(t) << t.error();
    target = *t;
    hasTarget = true;
    TextPipelineDesc pd;
    pd.samples = samples;
    pd.antiAliasing = samples == VK_SAMPLE_COUNT_1_BIT ? AntiAliasing::Analytic : AntiAliasing::Auto;
    sys = createTestTextSystem(*ctx, font, pd);
    ASSERT_TRUE(sys);
    auto drawing = parseSvg("<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 20 10'>"
                            "<rect x='0' y='0' width='10' height='10' fill='#ffffff'/>"
                            "<rect x='5' y='3' width='15' height='7' fill='#ff8000'/></svg>",
                            "icon.svg");
    ASSERT_TRUE(drawing) << drawing.error();
    icon = addSystemArt(*sys, *drawing, "icon.svg");
    Expected<TestColorFont> colr = makeTestColorFont(fonts::kDejaVuSans);
    ASSERT_TRUE(colr) << colr.error();
    const std::string path = outputDir() + "/snapping_color_font.ttf";
    ASSERT_TRUE(writeFileBytes(path, colr->bytes));
    Expected<FontId> id = addSystemFont(*sys, path);
    ASSERT_TRUE(id) << id.error();
    colorFont = *id;
    view.width = W, view.height = H;
  }
  // Two equal lines "Ab<size 1.5, underlined>gy</size> <red, faux italic>fox</red> <icon> <heart>"
  // (the heart a COLR glyph of the colour font: layers in red and the text colour) at a line
  // height of 1.13 (a fractional pitch in pixels) and a fractional origin.
  TextItem twoLines(float y, bool snap, float sizePx = 15) {
    const std::string line = "Abgy fox \xEF\xBF\xBC \xE2\x99\xA5";  // U+FFFC: the icon; U+2665
    TextItem t;
    t.key = 1;
    text = line + "\n" + line;
    t.utf8 = text;  // a view: the string lives in the fixture
    t.font = font;
    t.sizePx = sizePx;
    t.positionPx[0] = 10.25f, t.positionPx[1] = y;
    t.snapBaseline = snap;
    t.paragraph.lineHeight = 1.13f;
    spans.clear();
    for (uint32_t at : {0u, uint32_t(line.size() + 1)}) {
      TextSpan big;
      big.begin = at + 2, big.end = at + 4;
      big.sizeScale = 1.5f;
      big.decorations = kUnderline;
      TextSpan red;
      red.begin = at + 5, red.end = at + 8;
      red.hasColor = true;
      red.color[1] = red.color[2] = 0.0f;
      red.fauxItalic = true;
      TextSpan ic;
      ic.begin = at + 9, ic.end = at + 12;
      ic.icon = icon;
      TextSpan heart;
      heart.begin = at + 13, heart.end = at + 16;
      heart.font = colorFont;
      spans.insert(spans.end(), {big, red, ic, heart});
    }
    t.spans = spans;
    return t;
  }
  // `utf8` (a literal: the item holds a view) in plain white text, snapped.
  TextItem plainText(const char* utf8, float sizePx, float x, float y) {
    TextItem t;
    t.key = 1;
    t.utf8 = utf8;
    t.font = font;
    t.sizePx = sizePx;
    t.positionPx[0] = x, t.positionPx[1] = y;
    t.snapBaseline = true;
    return t;
  }
  Pixels draw(const TextItem& t) {
    prepareText(*ctx, *sys, TextFrameItems{.texts = std::span(&t, 1)}, view);
    for (const TextDiagnostic& d : textDiagnostics(*sys)) ADD_FAILURE() << d.message;
    return drawTextSystem(*ctx, *sys, view, target);
  }
  // The row between the two lines' boxes (textBounds of the text drawn last).
  uint32_t splitRow() {
    const std::optional<TextBoundsPx> b = textBounds(*sys, uint64_t(1));
    EXPECT_TRUE(b && b->lines.size() == 2);
    if (!b || b->lines.size() != 2) return H / 2;
    return uint32_t(std::lround((b->lines[0].y + b->lines[0].height + b->lines[1].y) / 2));
  }
  // How `img` differs from its rows above `split` (the first line) with, below it, those rows
  // moved down by `dy` (the second line where it would be, moved by whole rows): channels that
  // differ and the largest difference.
  struct Difference {
    size_t channels = 0;
    int largest = 0;
  };
  static Difference fromFirstLineMoved(const Pixels& img, uint32_t split, uint32_t dy) {
    const size_t row = 4 * size_t(W);
    Pixels expected(img.begin(), img.begin() + ptrdiff_t(split * row));
    expected.resize(img.size(), 0);
    for (uint32_t y = split; y < H; ++y) {
      uint8_t* out = expected.data() + y * row;
      if (y >= dy && y - dy < split) std::memcpy(out, img.data() + (y - dy) * row, row);
      else
        for (size_t k = 3; k < row; k += 4) out[k] = 255;  // the opaque black background
    }
    Difference d;
    for (size_t i = 0; i < img.size(); ++i) {
      const int e = std::abs(int(img[i]) - int(expected[i]));
      d.channels += e != 0;
      d.largest = std::max(d.largest, e);
    }
    return d;
  }
  // fromFirstLineMoved for the nearer of the whole-row moves the pitch can round to.
  Difference fromWholeRowMove(const Pixels& img, uint32_t split, float pitchPx) {
    const uint32_t lo = uint32_t(std::floor(pitchPx));
    const Difference a = fromFirstLineMoved(img, split, lo), b = fromFirstLineMoved(img, split, lo + 1);
    return a.channels <= b.channels ? a : b;
  }
  // The distance between the two baselines, pixels (the layout's, unrounded).
  float pitchPx(const TextItem& t) {
    const TextLayout& l = measureRichText(*sys, t, t.utf8, t.spans);
    EXPECT_EQ(l.lines.size(), 2u);
    return l.lines.size() == 2 ? float((l.lines[0].baselineY - l.lines[1].baselineY) * t.sizePx) : 0.0f;
  }
  void save(const std::string& name, const Pixels& img) {
    EXPECT_TRUE(writePng(outputDir() + "/" + name + ".png", ImageRGBA8{W, H, img}));
  }

  RenderTarget target{};
  bool hasTarget = false;
  TextSystemPtr sys;
  FontId font;
  ArtId icon;
  FontId colorFont;
  TextView view;
  std::string text;
  std::vector<TextSpan> spans;
};

// The second line lies on whole rows as the first: the same pixels, moved by whole rows, byte for
// byte. With text effects the outline's grown glyphs have vertices that use every bit of a float,
// and adding the second line's pen (about -2 em) rounds them by up to 2^-23 em (10^-6 px here):
// there one channel of a pixel may be 1/255 off. Without snapping thousands of channels differ.
TEST_F(RichHudSnapping, SecondLineIsTheFirstMovedByWholeRows) {
  for (VkSampleCountFlagBits samples : {VK_SAMPLE_COUNT_1_BIT, VK_SAMPLE_COUNT_4_BIT})
    for (bool effects : {false, true}) {
      SCOPED_TRACE(std::string(samples == VK_SAMPLE_COUNT_1_BIT ? "analytic 1x" : "4x MSAA") +
                   (effects ? ", shadow and outline" : ""));
      makeSystem(samples);
      TextItem t = twoLines(20.37f, true);
      if (effects) {
        t.effects.outlineEm = 0.06f;
        t.effects.outlineColor[2] = 1.0f;  // blue
        t.effects.shadowOffsetEm[0] = t.effects.shadowOffsetEm[1] = 0.08f;
        t.effects.shadowColor[1] = t.effects.shadowColor[3] = 1.0f;  // green
      }
      const float pitch = pitchPx(t);
      EXPECT_GT(std::abs(pitch - std::round(pitch)), 0.1f) << "the pitch must be fractional: " << pitch;
      const Pixels snapped = draw(t);
      EXPECT_EQ(textStats(*sys).colorGlyphs, 2u) << "the hearts must be drawn as their layers";
      const uint32_t split = splitRow();
      const Difference on = fromWholeRowMove(snapped, split, pitch);
      if (effects) {
        EXPECT_LE(on.largest, 1) << on.channels << " channels";
        EXPECT_LE(on.channels, 8u);
      } else {
        EXPECT_EQ(on.channels, 0u) << "the second line is not the first moved by whole rows (pitch " << pitch
                                   << " px), by up to " << on.largest;
      }
      t.snapBaseline = false;
      const Pixels free = draw(t);
      const Difference off = fromWholeRowMove(free, split, pitch);
      EXPECT_GT(off.channels, 100u) << "without snapping the second line must sit between rows";
      std::printf("%s%s: second line against the first moved by whole rows: snapped %zu channels off (largest %d), "
                  "not snapped %zu (largest %d)\n",
                  samples == VK_SAMPLE_COUNT_1_BIT ? "analytic 1x" : "4x MSAA", effects ? ", shadow and outline" : "",
                  on.channels, on.largest, off.channels, off.largest);
      if (on.channels) save("rich_snap_lines_" + std::to_string(int(samples)) + (effects ? "_fx" : ""), snapped);
    }
}

// Spans that change nothing visible (the text's own colour) over whole words: the rich text's
// image is the plain text's with snapping on, both lines (the same rounding of the same rows),
// also slanted (each line moved straight down, its glyphs leaning about the new baseline). No
// glyph of one run shares a pixel with a glyph of the other (spaces between them), so the
// analytic mode, which blends two runs' coverage at a shared pixel instead of summing it, gives
// the plain image too.
TEST_F(RichHudSnapping, InvisibleSpansDrawThePlainText) {
  for (VkSampleCountFlagBits samples : {VK_SAMPLE_COUNT_1_BIT, VK_SAMPLE_COUNT_4_BIT})
    for (float slant : {0.0f, 0.25f}) {
      SCOPED_TRACE(std::string(samples == VK_SAMPLE_COUNT_1_BIT ? "analytic 1x" : "4x MSAA") + ", slant " +
                   std::to_string(slant));
      makeSystem(samples);
      TextItem plain = plainText("Hamburg fonts 123\nline two, fonts", 11.3f, 10.25f, 20.37f);  // pitch 13.15 px
      plain.effects.slant = slant;
      const Pixels a = draw(plain);
      TextItem rich = plain;
      TextSpan same[2];
      same[0].begin = 8, same[0].end = 13;  // "fonts", both lines
      same[1].begin = 28, same[1].end = 33;
      for (TextSpan& s : same) s.hasColor = true;  // white: the text's colour
      rich.spans = same;
      const Pixels b = draw(rich);
      EXPECT_EQ(textStats(*sys).runs, 4u) << "the spans must make the text rich (a run per span and between)";
      EXPECT_TRUE(a == b) << "the rich text's lines are not where the plain text's are";
      if (a != b) save("rich_snap_plain_" + std::to_string(int(samples)) + "_" + std::to_string(int(slant * 100)), b);
    }
}

// A move of 0.3 px that rounds to the same rows changes nothing; the same cached layout drawn at
// another size is snapped anew (the image a new system draws). Without snapping the move shows.
TEST_F(RichHudSnapping, SubPixelMovesAndSizesKeepTheRows) {
  for (VkSampleCountFlagBits samples : {VK_SAMPLE_COUNT_1_BIT, VK_SAMPLE_COUNT_4_BIT}) {
    SCOPED_TRACE(samples == VK_SAMPLE_COUNT_1_BIT ? "analytic 1x" : "4x MSAA");
    makeSystem(samples);
    const Pixels a = draw(twoLines(20.1f, true)), b = draw(twoLines(20.4f, true));
    EXPECT_TRUE(a == b) << "snapped rich lines moved with a 0.3 px shift";
    const Pixels other = draw(twoLines(20.1f, true, 13.7f));  // the same cached layout (sizeScale spans)
    const Pixels c = draw(twoLines(20.1f, false)), d = draw(twoLines(20.4f, false));
    EXPECT_FALSE(c == d) << "without snapping a 0.3 px shift must show";
    makeSystem(samples);
    const Pixels fresh = draw(twoLines(20.1f, true, 13.7f));
    EXPECT_TRUE(other == fresh) << "a size drawn after another kept the other's snapping";
    EXPECT_FALSE(other == a);
  }
}

// textBounds gives each line's box where it is drawn: with snapping the second box lies a whole
// number of rows below the first (two equal lines), without it the layout's pitch below it.
TEST_F(RichHudSnapping, TextBoundsFollowTheSnappedLines) {
  makeSystem(VK_SAMPLE_COUNT_1_BIT);
  for (const TextItem& t : {plainText("Hamburg\nHamburg", 11.3f, 10, 20.37f), twoLines(20.37f, true)})
    for (bool snap : {true, false}) {
      TextItem item = t;
      item.snapBaseline = snap;
      SCOPED_TRACE(std::string(item.spans.empty() ? "plain" : "rich") + (snap ? ", snapped" : ""));
      draw(item);
      const std::optional<TextBoundsPx> b = textBounds(*sys, uint64_t(1));
      ASSERT_TRUE(b && b->lines.size() == 2);
      const float gap = b->lines[1].y - b->lines[0].y, pitch = pitchPx(item);
      EXPECT_NEAR(gap, snap ? std::round(pitch) : pitch, 1e-4f) << "pitch " << pitch;  // float rounding
    }
}

}  // namespace
}  // namespace meshtext::test
