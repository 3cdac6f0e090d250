// The text system: one draw for any number of HUD and world components, the
// layout cache, paragraph layout (wrapping, alignment, bidi, fallback fonts, carets), and
// shaping goldens cross-checked against HarfBuzz's own hb-shape.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>

#include "meshtext/reference.h"
#include "meshtext/text.h"
#include "support/font_file.h"
#include "support/fonts.h"
#include "support/layout_fonts.h"
#include "support/vk_test.h"

namespace meshtext::test {
namespace {

using Fonts = LayoutFonts;

// ---- layout ---------------------------------------------------------------------------------

// `text` in DejaVu Sans alone, wrapped at `wrapEm`.
TextLayout layoutWrapped(Fonts& f, std::string_view text, double wrapEm) {
  TextLayout l;
  LayoutOptions o;
  o.wrapWidthEm = wrapEm;
  layoutParagraphs(f.chain({fonts::kDejaVuSans}), text, o, l);
  return l;
}

TEST(Layout, WrapsAtBreakOpportunitiesAndAligns) {
  Fonts f;
  auto chain = f.chain({fonts::kDejaVuSans});
  LayoutOptions o;
  o.wrapWidthEm = 6;
  const TextLayout l = layoutWrapped(f, "The quick brown fox jumps over the lazy dog", 6);
  ASSERT_GE(l.lines.size(), 3u);
  for (const LayoutLine& line : l.lines) EXPECT_LE(line.width, 6.0 + 1e-9);
  // Every line starts at a word (break after a space).
  for (size_t i = 1; i < l.lines.size(); ++i) EXPECT_NE(l.lines[i].byteBegin, 0u);
  o.align = TextAlign::Right;
  TextLayout r;
  layoutParagraphs(chain, "The quick brown fox jumps over the lazy dog", o, r);
  for (const LayoutLine& line : r.lines) EXPECT_NEAR(line.x + line.width, 6.0, 1e-9);
  o.align = TextAlign::Center;
  layoutParagraphs(chain, "ab\nabcdef", o, r);
  ASSERT_EQ(r.lines.size(), 2u);
  EXPECT_NEAR(r.lines[0].x, (6.0 - r.lines[0].width) / 2, 1e-9);
  EXPECT_NEAR(r.lines[1].baselineY, -r.lineAdvance, 1e-12);
}

// U+FFFF (a noncharacter, valid UTF-8) is libunibreak's end-of-string marker (EOS in
// linebreakdef.h): passed on as text it made set_linebreaks fail its assertion and abort the
// process (found by fuzz_shaping; tests/fuzz/regressions/shaping/ holds the input).
TEST(Layout, NoncharacterFFFFDoesNotEndLineBreaking) {
  Fonts f;
  const TextLayout l = layoutWrapped(f, "ab\xEF\xBF\xBF cd ef\xEF\xBF\xBF", 2);
  ASSERT_GE(l.lines.size(), 2u);
  EXPECT_EQ(l.lines.back().byteEnd, 14u);
}

TEST(Layout, CaretsAndHitTesting) {
  Fonts f;
  auto chain = f.chain({fonts::kDejaVuSans});
  TextLayout l;
  layoutParagraphs(chain, "Hello\nworld", {}, l);
  const CaretPosition c0 = caretAt(l, 0), c2 = caretAt(l, 2), c7 = caretAt(l, 7);
  EXPECT_EQ(c0.line, 0u);
  EXPECT_DOUBLE_EQ(c0.x, 0);
  EXPECT_GT(c2.x, 0);
  EXPECT_EQ(c7.line, 1u);
  // Hit-testing the middle of the third letter of line 2 gives its byte (6 + 2).
  const GlyphPlacement& g = l.glyphs[l.lines[1].firstGlyph + 2];
  EXPECT_EQ(hitTest(l, g.x + g.advance / 2, l.lines[1].baselineY + 0.2), 8u);
  EXPECT_EQ(hitTest(l, 100, 0.2), l.lines[0].byteEnd);  // right of line 1: its end
}

TEST(Layout, FallbackFontsAndNotdef) {
  Fonts f;
  auto chain = f.chain({fonts::kDejaVuSans, fonts::kNotoSansCjk});
  TextLayout l;
  layoutParagraphs(chain,
                   "A\xE6\xBC\xA2"
                   "B",
                   {}, l);  // A 漢 B
  ASSERT_EQ(l.glyphs.size(), 3u);
  EXPECT_EQ(l.glyphs[0].font, 0u);
  EXPECT_EQ(l.glyphs[1].font, 1u) << "漢 from the CJK fallback";
  EXPECT_NE(l.glyphs[1].glyphId, 0u);
  EXPECT_EQ(l.glyphs[2].font, 0u);
  TextLayout alone;
  layoutParagraphs({chain.data(), 1},
                   "A\xE6\xBC\xA2"
                   "B",
                   {}, alone);
  ASSERT_EQ(alone.glyphs.size(), 3u);
  EXPECT_EQ(alone.glyphs[1].glyphId, 0u) << "no font has it: the first font's .notdef";
}

TEST(Layout, InvalidUtf8ShowsReplacementCharacter) {
  Fonts f;
  auto chain = f.chain({fonts::kDejaVuSans});
  TextLayout bad, good;
  layoutParagraphs(chain,
                   "a\xFF"
                   "b",
                   {}, bad);
  layoutParagraphs(chain,
                   "a\xEF\xBF\xBD"
                   "b",
                   {}, good);
  ASSERT_EQ(bad.glyphs.size(), 3u);
  EXPECT_EQ(bad.glyphs[1].glyphId, good.glyphs[1].glyphId);
  EXPECT_EQ(bad.glyphs[2].byte, 2u) << "the rest keeps its byte offsets";
}

// Pixels: widths from HarfBuzz's advances (shapeLine, not the layout), line boxes from the
// font's extents, one line advance apart; carets and hit tests in block space (y down).
TEST(Layout, PixelMetricsCaretsAndHitTests) {
  Fonts f;
  auto chain = f.chain({fonts::kDejaVuSans});
  const ShapingFont& font = f.shaping.back();
  TextLayout l;
  layoutParagraphs(chain, "Hello\nworld", {}, l);
  constexpr float kSize = 32;
  TextMetricsPx m;
  measureLayoutPx(l, kSize, m);
  std::vector<ShapedGlyph> hello;
  shapeLine(font, "Hello", hello);
  double advance = 0;
  for (const ShapedGlyph& g : hello) advance += g.xAdvance;
  const double px = kSize / double(font.unitsPerEm);
  ASSERT_EQ(m.lines.size(), 2u);
  EXPECT_NEAR(m.lines[0].width, advance * px, 1e-3);
  EXPECT_NEAR(m.lines[0].height, (font.ascender - font.descender) * px, 1e-3);
  EXPECT_NEAR(m.lines[1].y, (font.ascender - font.descender + font.lineGap) * px, 1e-3);
  EXPECT_FLOAT_EQ(m.lines[0].y, 0);
  EXPECT_NEAR(m.height, m.lines[1].y + m.lines[1].height, 1e-3);
  EXPECT_EQ(m.lines[1].byteBegin, 6u);
  // The caret before "l" (byte 2) sits after the advances of "He".
  const CaretPx c = caretAtPx(l, 2, kSize);
  EXPECT_NEAR(c.x, (hello[0].xAdvance + hello[1].xAdvance) * px, 1e-3);
  EXPECT_FLOAT_EQ(c.top, 0);
  EXPECT_NEAR(c.bottom, m.lines[0].height, 1e-3);
  EXPECT_EQ(caretAtPx(l, 7, kSize).line, 1u);
  // Half way into that glyph on line 0, and into the third glyph of line 1.
  EXPECT_EQ(hitTestPx(l, c.x + 2, m.lines[0].height / 2, kSize), 2u);
  EXPECT_EQ(hitTestPx(l, c.x + 2, m.lines[1].y + m.lines[1].height / 2, kSize), 8u);
}

// ---- shaping goldens ------------------------------------------------------------------------

// hb-shape's record of a single-direction string: "gid=cluster@dx,dy+advance|...".
std::string hbShape(const char* font, const std::string& text, const char* direction) {
  return test::runCommand(std::string("hb-shape --no-glyph-names --utf8-clusters --font-size=upem --direction=") +
                          direction + " " + font + " '" + text + "'");
}

std::string record(const TextLayout& l, uint32_t upem, size_t first, size_t count, uint32_t byteBase) {
  std::string s = "[";
  double pen = l.glyphs[first].x;
  for (size_t i = first; i < first + count; ++i) {
    const GlyphPlacement& g = l.glyphs[i];
    if (i > first) s += "|";
    const long dx = std::lround((g.x - pen) * upem), dy = std::lround(g.y * upem);
    s += std::to_string(g.glyphId) + "=" + std::to_string(g.byte - byteBase);
    if (dx || dy) s += "@" + std::to_string(dx) + "," + std::to_string(dy);
    s += "+" + std::to_string(std::lround(g.advance * upem));
    pen += g.advance;
  }
  return s + "]\n";
}

struct ShapingCase {
  const char* name;
  const char* font;
  const char* text;
  const char* direction;  // of the whole string, for hb-shape
};

// Golden records live in tests/golden/shaping/NAME.txt; MESHTEXT_UPDATE_GOLDENS=1 rewrites them.
void checkGolden(const std::string& name, const std::string& got) {
  const std::string path = std::string(MESHTEXT_SOURCE_DIR) + "/tests/golden/shaping/" + name + ".txt";
  if (std::getenv("MESHTEXT_UPDATE_GOLDENS")) {
    std::ofstream(path) << got;
    return;
  }
  std::ifstream in(path);
  std::stringstream want;
  want << in.rdbuf();
  EXPECT_EQ(got, want.str()) << "golden " << path << " (MESHTEXT_UPDATE_GOLDENS=1 regenerates)";
}

TEST(ShapingGoldens, SingleDirectionScriptsMatchHbShape) {
  const ShapingCase cases[] = {
      {"latin", fonts::kDejaVuSans, "office AVAWAY fi", "ltr"},
      {"arabic", fonts::kNotoSansArabic,
       "\xd9\x85\xd8\xb1\xd8\xad\xd8\xa8\xd8\xa7 \xd8\xa8\xd8\xa7\xd9\x84\xd8\xb9\xd8\xa7\xd9\x84\xd9\x85", "rtl"},
      {"devanagari", fonts::kNotoSansDevanagari,
       "\xe0\xa4\xa8\xe0\xa4\xae\xe0\xa4\xb8\xe0\xa5\x8d\xe0\xa4\xa4\xe0\xa5\x87 \xe0\xa4\xa6\xe0\xa5\x81\xe0\xa4\xa8\xe0\xa4\xbf\xe0\xa4\xaf\xe0\xa4\xbe",
       "ltr"},
      {"cjk", fonts::kNotoSansCjk,
       "\xe6\x97\xa5\xe6\x9c\xac\xe8\xaa\x9e\xe3\x81\xae\xe3\x83\x86\xe3\x82\xad\xe3\x82\xb9\xe3\x83\x88", "ltr"},
  };
  for (const ShapingCase& c : cases) {
    Fonts f;
    auto chain = f.chain({c.font});
    TextLayout l;
    layoutParagraphs(chain, c.text, {}, l);
    ASSERT_FALSE(l.glyphs.empty()) << c.name;
    const std::string got = record(l, f.shaping.back().unitsPerEm, 0, l.glyphs.size(), 0);
    EXPECT_EQ(got, hbShape(c.font, c.text, c.direction)) << c.name;
    checkGolden(c.name, got);
  }
}

TEST(ShapingGoldens, MixedDirectionsFollowTheBidiAlgorithm) {
  // "abc <Hebrew shalom> def": visual order abc, the Hebrew run reversed, def (UAX #9).
  const std::string ltr1 = "abc ", hebrew = "\xd7\xa9\xd7\x9c\xd7\x95\xd7\x9d", ltr2 = " def";
  Fonts f;
  auto chain = f.chain({fonts::kDejaVuSans});
  TextLayout l;
  layoutParagraphs(chain, ltr1 + hebrew + ltr2, {}, l);
  const uint32_t upem = f.shaping.back().unitsPerEm;
  ASSERT_EQ(l.glyphs.size(), 12u);
  EXPECT_EQ(record(l, upem, 0, 4, 0), hbShape(fonts::kDejaVuSans, ltr1, "ltr"));
  EXPECT_EQ(record(l, upem, 4, 4, uint32_t(ltr1.size())), hbShape(fonts::kDejaVuSans, hebrew, "rtl"));
  EXPECT_EQ(record(l, upem, 8, 4, uint32_t(ltr1.size() + hebrew.size())), hbShape(fonts::kDejaVuSans, ltr2, "ltr"));
  EXPECT_TRUE(l.glyphs[4].rtl);
  checkGolden("mixed_bidi", record(l, upem, 0, l.glyphs.size(), 0));
}

// ---- the text system on the GPU -------------------------------------------------------------

class TextSystemTest : public VulkanTest {};

TEST_F(TextSystemTest, OneDrawForAnyNumberOfComponentsAndFonts) {
  RenderTargetDesc desc{320, 240, VK_SAMPLE_COUNT_4_BIT};
  auto target = createRenderTarget(*ctx, desc);
  ASSERT_TRUE(target) << target.error();
  auto targetGuard = atScopeExit([&] { destroyRenderTarget(*ctx, *target); });
  TextPipelineDesc pd;
  pd.samples = desc.samples;
  pd.renderer = Renderer::Mesh;  // the mesh path's counts (pipeline statistics)
  auto sys = createTextSystem(*ctx, pd);
  ASSERT_TRUE(sys) << sys.error();
  auto sysGuard = atScopeExit([&] { destroyTextSystem(*ctx, **sys); });
  auto sans = addSystemFont(**sys, fonts::kDejaVuSans);
  auto serif = addSystemFont(**sys, fonts::kDejaVuSerif);
  auto cjk = addSystemFont(**sys, fonts::kNotoSansCjk);
  ASSERT_TRUE(sans && serif && cjk);
  const FontId fonts[3] = {*sans, *serif, *cjk};
  auto stats = createPipelineStatsQuery(*ctx);
  ASSERT_TRUE(stats);
  auto statsGuard = atScopeExit([&] { destroyPipelineStatsQuery(*ctx, *stats); });
  FrameRing ring = createFrameRing(*ctx, 2);
  auto ringGuard = atScopeExit([&] { destroyFrameRing(*ctx, ring); });

  TextView view;
  view.width = desc.width;
  view.height = desc.height;
  view.view = glm::lookAt(glm::vec3(0, 2, 10), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
  view.projection = perspectiveVulkan(0.9f, float(desc.width) / desc.height, 0.1f, 100.0f);
  view.cameraPosition = glm::vec3(0, 2, 10);

  for (uint32_t n : {1u, 10u, 10000u}) {
    Registry registry;
    for (uint32_t i = 0; i < n; ++i) {
      const Entity e = createEntity(registry);
      const FontId font = fonts[i % 3];
      const std::string s = font.index == cjk->index ? "\xe6\xbc\xa2\xe5\xad\x97" : "Label " + std::to_string(i % 97);
      if (i % 2 == 0) {
        Text& t = add<Text>(registry, e);
        t.utf8 = s;
        t.font = font;
        t.sizePx = 10;
        t.positionPx[0] = float(8 + (i * 37) % 260);
        t.positionPx[1] = float(8 + (i * 53) % 200);
      } else {
        Transform& tr = add<Transform>(registry, e);
        tr.world = glm::translate(glm::mat4(1), glm::vec3(float(i % 7) - 3.0f, float(i % 5) - 2.0f, -float(i % 11)));
        Label3D& l = add<Label3D>(registry, e);
        l.utf8 = s;
        l.font = font;
        l.size = 9;
      }
    }
    Frame& f = beginFrame(*ctx, ring);
    prepareText(*ctx, **sys, registry, view);
    resetPipelineStats(*ctx, f.cmd, *stats);
    beginRendering(*ctx, f.cmd, *target, ClearValues{});
    beginPipelineStats(*ctx, f.cmd, *stats);
    recordTextSystem(*ctx, f, **sys, view);
    endPipelineStats(*ctx, f.cmd, *stats);
    endRendering(*ctx, f.cmd, *target);
    const CommandCounts counts = recordedCommands(f.cmd);
    submitFrame(*ctx, ring, f);
    waitFrames(*ctx, ring);
    const PipelineStats ps = readPipelineStats(*ctx, *stats);
    const TextStats& st = textStats(**sys);
    std::printf("components=%u runs=%u characters=%u glyphlets=%llu draws=%u mesh invocations=%llu\n", st.components,
                st.runs, st.characters, (unsigned long long)st.glyphlets, counts.total(),
                (unsigned long long)ps.meshInvocations);
    EXPECT_EQ(st.components, n);
    EXPECT_EQ(counts.meshDraws, 1u) << n << " components";
    EXPECT_EQ(counts.total(), 1u);
    EXPECT_GT(st.characters, 0u);
    // Culling can only take away: what is in view is all launched, never more; and exactly
    // the packs of what the task shader's culling, repeated on the CPU, keeps.
    const TextSystem& ts = **sys;
    EXPECT_EQ(expectedGlyphlets(glyphTables(ts), frameCharacters(ts)), st.glyphlets);
    EXPECT_LE(ps.meshInvocations, st.glyphlets * MT_MESH_WORKGROUP_SIZE);
    const std::vector<uint8_t> drawn =
        expectedDrawn(glyphTables(ts), frameCharacters(ts), frameRuns(ts), view.width, view.height);
    EXPECT_EQ(ps.meshInvocations,
              expectedMeshWorkgroups(glyphTables(ts), frameCharacters(ts), true, drawn) * MT_MESH_WORKGROUP_SIZE);
    // Triangles wholly outside the view leave clipping, so equal only when all is in view.
    EXPECT_LE(ps.clippingPrimitives, expectedTriangles(glyphTables(ts), frameCharacters(ts), drawn));
    if (n <= 10) {
      EXPECT_EQ(expectedMeshWorkgroups(glyphTables(ts), frameCharacters(ts), true, drawn),
                expectedMeshWorkgroups(glyphTables(ts), frameCharacters(ts)))
          << "all in view";
      EXPECT_EQ(ps.clippingPrimitives, expectedTriangles(glyphTables(ts), frameCharacters(ts)));
    }
  }
}

TEST_F(TextSystemTest, UnchangedComponentsCostNoShaping) {
  TextPipelineDesc pd;
  auto sys = createTextSystem(*ctx, pd);
  ASSERT_TRUE(sys);
  auto sysGuard = atScopeExit([&] { destroyTextSystem(*ctx, **sys); });
  auto sans = addSystemFont(**sys, fonts::kDejaVuSans);
  ASSERT_TRUE(sans);
  Registry registry;
  for (int i = 0; i < 50; ++i) {
    Text& t = add<Text>(registry, createEntity(registry));
    t.utf8 = "HUD line " + std::to_string(i);
    t.font = *sans;
  }
  TextView view;
  view.width = view.height = 256;
  prepareText(*ctx, **sys, registry, view);
  EXPECT_EQ(textStats(**sys).shapedThisFrame, 50u);
  EXPECT_GT(textStats(**sys).glyphsBuiltThisFrame, 0u);
  prepareText(*ctx, **sys, registry, view);
  EXPECT_EQ(textStats(**sys).shapedThisFrame, 0u) << "an unchanged label costs no shaping";
  EXPECT_EQ(textStats(**sys).glyphsBuiltThisFrame, 0u);
  ::meshtext::view<Text>(registry).each([](Entity, Text& t) {
    if (t.utf8 == "HUD line 7") t.utf8 = "changed";
  });
  prepareText(*ctx, **sys, registry, view);
  EXPECT_EQ(textStats(**sys).shapedThisFrame, 1u);
}

// Depth, fading and back faces, with text as the only geometry: a near world label written
// first occludes a farther one behind it (depth-tested labels), a label that ignores depth
// and HUD text stay visible over it, a label past its fade distance is gone, a world-oriented
// label seen from behind is hidden when asked.
TEST_F(TextSystemTest, DepthFadeAndBackFaces) {
  constexpr uint32_t W = 200, H = 150;
  RenderTargetDesc desc{W, H, VK_SAMPLE_COUNT_4_BIT};
  auto target = createRenderTarget(*ctx, desc);
  ASSERT_TRUE(target);
  auto targetGuard = atScopeExit([&] { destroyRenderTarget(*ctx, *target); });
  TextPipelineDesc pd;
  auto sys = createTextSystem(*ctx, pd);
  ASSERT_TRUE(sys);
  auto sysGuard = atScopeExit([&] { destroyTextSystem(*ctx, **sys); });
  auto sans = addSystemFont(**sys, fonts::kDejaVuSans);
  ASSERT_TRUE(sans);
  TextView view;
  view.width = W;
  view.height = H;
  view.cameraPosition = glm::vec3(0, 0, 10);
  view.view = glm::lookAt(view.cameraPosition, glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
  view.projection = perspectiveVulkan(0.9f, float(W) / H, 0.1f, 100.0f);
  FrameRing ring = createFrameRing(*ctx, 1);
  auto ringGuard = atScopeExit([&] { destroyFrameRing(*ctx, ring); });
  const std::string block = "\xE2\x96\x88\xE2\x96\x88\xE2\x96\x88";  // three U+2588 FULL BLOCKs

  // Renders the registry; returns how many pixels are mostly red, green, blue.
  auto render = [&](Registry& reg) {
    updateTransforms(reg);
    Frame& f = beginFrame(*ctx, ring);
    prepareText(*ctx, **sys, reg, view);
    beginRendering(*ctx, f.cmd, *target, ClearValues{{0, 0, 0, 1}});
    recordTextSystem(*ctx, f, **sys, view);
    endRendering(*ctx, f.cmd, *target);
    recordReadback(*ctx, f.cmd, *target);
    submitFrame(*ctx, ring, f);
    waitFrames(*ctx, ring);
    const auto px = readPixels(*ctx, *target);
    std::array<uint32_t, 3> n{};
    for (size_t i = 0; i < px.size(); i += 4)
      for (int c = 0; c < 3; ++c) n[c] += px[i + c] > 200 && px[i + (c + 1) % 3] < 60 && px[i + (c + 2) % 3] < 60;
    return n;
  };
  auto label = [&](Registry& reg, glm::vec3 at, float r, float g, float b, float sizePx) -> Label3D& {
    const Entity e = createEntity(reg);
    add<Transform>(reg, e).translation = at;
    Label3D& l = add<Label3D>(reg, e);
    l.utf8 = block;
    l.font = *sans;
    l.size = sizePx;
    l.anchor = TextAnchor::Center;
    l.color[0] = r, l.color[1] = g, l.color[2] = b;
    return l;
  };

  {  // near red in front of far green: green hidden
    Registry reg;
    label(reg, {0, 0, 4}, 1, 0, 0, 40);
    label(reg, {0, 0, -4}, 0, 1, 0, 20);
    const auto n = render(reg);
    EXPECT_GT(n[0], 500u);
    EXPECT_EQ(n[1], 0u) << "the far label is behind the near one";
  }
  {  // the far label ignores depth: it shows over the near one; HUD text over both
    Registry reg;
    label(reg, {0, 0, 4}, 1, 0, 0, 40);
    label(reg, {0, 0, -4}, 0, 1, 0, 20).depthTested = false;
    Text& t = add<Text>(reg, createEntity(reg));
    t.utf8 = block;
    t.font = *sans;
    t.sizePx = 30;
    t.anchor = TextAnchor::Center;
    t.positionPx[0] = W / 2.0f + 20, t.positionPx[1] = H / 2.0f;
    t.color[0] = 0, t.color[1] = 0, t.color[2] = 1;
    const auto n = render(reg);
    EXPECT_GT(n[1], 100u) << "always-visible label";
    EXPECT_GT(n[2], 300u) << "HUD on top";
  }
  {  // fading: past fadeEnd nothing, halfway half the colour
    Registry reg;
    Label3D& l = label(reg, {0, 0, 0}, 1, 0, 0, 40);
    l.fadeStartMeters = 5, l.fadeEndMeters = 8;
    EXPECT_EQ(render(reg)[0], 0u) << "10 m away, past the fade end";
    l.fadeStartMeters = 5, l.fadeEndMeters = 15;
    render(reg);
    const auto px = readPixels(*ctx, *target);
    uint8_t brightest = 0;
    for (size_t i = 0; i < px.size(); i += 4) brightest = std::max(brightest, px[i]);
    EXPECT_NEAR(int(brightest), 128, 3) << "half faded";
  }
  {  // world-oriented label facing away from the camera
    Registry reg;
    Label3D& l = label(reg, {0, 0, 0}, 1, 0, 0, 1.0f);
    l.billboard = false;
    l.constantScreenSize = false;  // 1 m per em
    Entity e = kNullEntity;
    ::meshtext::view<Label3D>(reg).each([&](Entity x, Label3D&) { e = x; });
    get<Transform>(reg, e).rotation = glm::angleAxis(3.14159265f, glm::vec3(0, 1, 0));  // faces -Z
    EXPECT_GT(render(reg)[0], 300u) << "turned to read correctly";
    get<Label3D>(reg, e).hideFromBehind = true;
    EXPECT_EQ(render(reg)[0], 0u) << "hidden from behind";
  }
}

// A font whose cmap names glyphs it does not have (maxp.numGlyphs cut to 40; 'z' is glyph 93):
// they show the .notdef, and nothing reads past the font's glyph entries (which the CPU's
// statistics and the GPU's task shader would; ASan sees it in the sanitize preset).
TEST_F(TextSystemTest, GlyphIdsPastTheFontShowNotdef) {
  const std::string path = outputDir() + "/DejaVuSans-40-glyphs.ttf";
  {
    const std::vector<uint8_t> bytes = withGlyphCount(readFile(fonts::kDejaVuSans), 40);
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  }
  TextPipelineDesc pd;
  auto sys = createTextSystem(*ctx, pd);
  ASSERT_TRUE(sys);
  auto sysGuard = atScopeExit([&] { destroyTextSystem(*ctx, **sys); });
  auto font = addSystemFont(**sys, path);
  ASSERT_TRUE(font) << font.error();
  const TextLayout& layout = measureText(**sys, *font, "Az", 16);
  ASSERT_EQ(layout.glyphs.size(), 2u);
  EXPECT_EQ(layout.glyphs[1].glyphId, 0u);
  Registry registry;
  Text& t = add<Text>(registry, createEntity(registry));
  t.utf8 = "zz Az";
  t.font = *font;
  TextView view;
  view.width = view.height = 64;
  prepareText(*ctx, **sys, registry, view);
  EXPECT_EQ(textStats(**sys).characters, 5u);
}

// measureTextPx checks its font and size; textBounds says where the last frame put a Text:
// its anchor point at its position, its lines as measureTextPx gives them.
TEST_F(TextSystemTest, PixelMeasuresAndBoundsOfDrawnText) {
  auto sys = createTextSystem(*ctx, TextPipelineDesc{});
  ASSERT_TRUE(sys);
  auto sysGuard = atScopeExit([&] { destroyTextSystem(*ctx, **sys); });
  auto sans = addSystemFont(**sys, fonts::kDejaVuSans);
  ASSERT_TRUE(sans);
  EXPECT_FALSE(measureTextPx(**sys, FontId{3}, "x", 16));
  auto zero = measureTextPx(**sys, *sans, "x", 0);
  ASSERT_FALSE(zero);
  EXPECT_NE(zero.error().find("sizePx = 0"), std::string::npos) << zero.error();
  auto m = measureTextPx(**sys, *sans, "Bounds of\nthis text", 20);
  ASSERT_TRUE(m) << m.error();
  Registry registry;
  const Entity topLeft = createEntity(registry), centered = createEntity(registry), hidden = createEntity(registry);
  for (Entity e : {topLeft, centered, hidden}) {
    Text& t = add<Text>(registry, e);
    t.utf8 = "Bounds of\nthis text";
    t.font = *sans;
    t.sizePx = 20;
    t.positionPx[0] = 30;
    t.positionPx[1] = 40;
  }
  get<Text>(registry, centered).anchor = TextAnchor::Center;
  get<Text>(registry, hidden).visible = false;
  TextView view;
  view.width = view.height = 256;
  prepareText(*ctx, **sys, registry, view);
  const auto a = textBounds(**sys, topLeft), b = textBounds(**sys, centered);
  ASSERT_TRUE(a && b);
  EXPECT_FALSE(textBounds(**sys, hidden));
  EXPECT_FLOAT_EQ(a->x0, 30);
  EXPECT_NEAR(a->y0, 40, 1e-3);
  EXPECT_NEAR(a->x1 - a->x0, m->width, 1e-3);
  EXPECT_NEAR(a->y1 - a->y0, m->height, 1e-3);
  ASSERT_EQ(a->lines.size(), 2u);
  EXPECT_NEAR(a->lines[1].y - a->lines[0].y, m->lines[1].y, 1e-3);
  EXPECT_NEAR(a->lines[1].width, m->lines[1].width, 1e-3);
  EXPECT_NEAR((b->x0 + b->x1) / 2, 30, 1e-3);
  EXPECT_NEAR((b->y0 + b->y1) / 2, 40, 1e-3);
  get<Text>(registry, topLeft).sizePx = -1;  // skipped next frame: no bounds
  prepareText(*ctx, **sys, registry, view);
  EXPECT_FALSE(textBounds(**sys, topLeft));
}

TEST_F(TextSystemTest, MissingFontIsAClearError) {
  TextPipelineDesc pd;
  auto sys = createTextSystem(*ctx, pd);
  ASSERT_TRUE(sys);
  auto sysGuard = atScopeExit([&] { destroyTextSystem(*ctx, **sys); });
  auto font = addSystemFont(**sys, "/nonexistent/font.ttf");
  ASSERT_FALSE(font);
  EXPECT_NE(font.error().find("/nonexistent/font.ttf"), std::string::npos) << font.error();
}

}  // namespace
}  // namespace meshtext::test
