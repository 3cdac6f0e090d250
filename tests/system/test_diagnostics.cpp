// Bad input in components (meshtext/text_system.h, "Bad input in components"): invalid font
// and art ids, sizes, NaN / infinite positions and colours, and invalid UTF-8 give one
// diagnostic per component and change naming the entity, the component, the field and the
// value; the component is skipped (or, for UTF-8, drawn with U+FFFD) and nothing else of the
// frame is lost. Font files that cannot be read carry the operating system's reason.
#include <gtest/gtest.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>

#include "meshtext/text.h"
#include "support/fonts.h"
#include "support/vk_test.h"

namespace meshtext::test {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

class DiagnosticsTest : public VulkanTest {
 protected:
  void SetUp() override {
    VulkanTest::SetUp();
    auto s = createTextSystem(*ctx, TextPipelineDesc{});
    ASSERT_TRUE(s) << s.error();
    sys = std::move(*s);
    auto f = addSystemFont(*sys, fonts::kDejaVuSans);
    ASSERT_TRUE(f) << f.error();
    font = *f;
    view.width = view.height = 256;
    view.view = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
    view.projection = perspectiveVulkan(0.9f, 1.0f, 0.1f, 100.0f);
    view.cameraPosition = glm::vec3(0, 0, 5);
  }
  void TearDown() override {
    if (sys) destroyTextSystem(*ctx, *sys);
    sys.reset();
    VulkanTest::TearDown();
  }
  // Components are reached through their entity: adding one may move the others.
  Entity text(const std::string& s) {
    const Entity e = createEntity(registry);
    Text& t = add<Text>(registry, e);
    t.utf8 = s;
    t.font = font;
    return e;
  }
  Text& textOf(Entity e) { return get<Text>(registry, e); }
  Entity label(const std::string& s) {
    const Entity e = createEntity(registry);
    add<Transform>(registry, e);
    Label3D& l = add<Label3D>(registry, e);
    l.utf8 = s;
    l.font = font;
    return e;
  }
  std::vector<TextDiagnostic> frame() {
    prepareText(*ctx, *sys, registry, view);
    const auto d = textDiagnostics(*sys);
    EXPECT_EQ(textStats(*sys).diagnostics, d.size());
    return {d.begin(), d.end()};
  }
  // The one diagnostic of `d` for `e`, or a failure.
  static const TextDiagnostic* about(const std::vector<TextDiagnostic>& d, Entity e) {
    const TextDiagnostic* found = nullptr;
    for (const TextDiagnostic& x : d)
      if (x.entity == e) {
        EXPECT_EQ(found, nullptr) << "a second diagnostic: " << x.message;
        found = &x;
      }
    EXPECT_NE(found, nullptr) << "no diagnostic for entity " << entityIndex(e);
    return found;
  }
  static void expectNames(const TextDiagnostic& d, Entity e, TextComponent c, const std::string& field,
                          const std::string& value) {
    EXPECT_EQ(d.entity, e);
    EXPECT_EQ(d.component, c);
    EXPECT_EQ(d.field, field);
    EXPECT_EQ(d.value, value);
    for (const std::string& part :
         {std::string(componentName(c)), "entity " + std::to_string(entityIndex(e)), field, value})
      EXPECT_NE(d.message.find(part), std::string::npos) << d.message << " lacks " << part;
  }
  TextSystemPtr sys;
  FontId font;
  Registry registry;
  TextView view;
};

TEST_F(DiagnosticsTest, InvalidFontIsReportedOnceAndSkipped) {
  text("good");
  const Entity badEntity = text("bad font");
  textOf(badEntity).font = FontId{7};
  const Entity unset = label("no font");
  get<Label3D>(registry, unset).font = FontId{};
  auto d = frame();
  ASSERT_EQ(d.size(), 2u);
  expectNames(*about(d, badEntity), badEntity, TextComponent::Text, "font", "7 (the system has 1 fonts)");
  expectNames(*about(d, unset), unset, TextComponent::Label3D, "font", "not set (the system has 1 fonts)");
  EXPECT_TRUE(d[0].skipped && d[1].skipped);
  EXPECT_EQ(textStats(*sys).characters, 4u) << "only \"good\" is drawn";
  EXPECT_EQ(textStats(*sys).invalidComponents, 2u);
  // Unchanged: nothing new, still counted as invalid every frame.
  EXPECT_TRUE(frame().empty());
  EXPECT_EQ(textStats(*sys).invalidComponents, 2u);
  // Changed: reported again; fixed: drawn; broken again: reported again.
  get<Text>(registry, badEntity).font = FontId{9};
  d = frame();
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].value, "9 (the system has 1 fonts)");
  get<Text>(registry, badEntity).font = font;
  EXPECT_TRUE(frame().empty());
  EXPECT_EQ(textStats(*sys).characters, 4u + 8u);
  get<Text>(registry, badEntity).font = FontId{9};
  EXPECT_EQ(frame().size(), 1u);
  // measureText of a font the system lacks: an empty layout, no crash.
  EXPECT_TRUE(measureText(*sys, FontId{42}, "x", 16).glyphs.empty());
}

TEST_F(DiagnosticsTest, BadSizesAreReportedAndSkipped) {
  const float sizes[] = {0.0f, -16.0f, kNaN, kInf};
  const char* values[] = {"0", "-16", "NaN", "inf"};
  std::vector<Entity> entities;
  for (float s : sizes) {
    entities.push_back(text("size"));
    textOf(entities.back()).sizePx = s;
  }
  const Entity l = label("label");
  get<Label3D>(registry, l).size = -1;
  const Entity w = text("wrap");
  textOf(w).wrapWidthPx = -5;
  text("ok");
  const auto d = frame();
  ASSERT_EQ(d.size(), 6u);
  for (size_t i = 0; i < 4; ++i)
    expectNames(*about(d, entities[i]), entities[i], TextComponent::Text, "sizePx", values[i]);
  expectNames(*about(d, l), l, TextComponent::Label3D, "size", "-1");
  expectNames(*about(d, w), w, TextComponent::Text, "wrapWidthPx", "-5");
  EXPECT_EQ(textStats(*sys).characters, 2u) << "only \"ok\"";
  EXPECT_EQ(textStats(*sys).runs, 1u);
}

TEST_F(DiagnosticsTest, NanAndInfinitePositionsAndColoursAreReportedAndSkipped) {
  std::vector<std::string> warnings;
  auto art = addSystemSvg(*sys, std::string(MESHTEXT_SOURCE_DIR) + "/tests/svg/shapes.svg", &warnings);
  ASSERT_TRUE(art) << art.error();
  const Entity e1 = text("position"), e2 = text("colour");
  textOf(e1).positionPx[1] = kNaN;
  textOf(e2).color[2] = kInf;
  const Entity l1 = label("offset"), l2 = label("transform");
  get<Label3D>(registry, l1).offsetWorld.x = -kInf;
  get<Transform>(registry, l2).world[3][2] = kNaN;
  const Entity a1 = createEntity(registry), a2 = createEntity(registry), a3 = createEntity(registry);
  add<VectorArt>(registry, a1).art = *art;
  get<VectorArt>(registry, a1).positionPx[0] = kInf;
  add<VectorArt>(registry, a3).art = ArtId{5};
  add<Transform>(registry, a2);
  add<VectorArt3D>(registry, a2).art = *art;
  get<VectorArt3D>(registry, a2).metresPerUnit = kNaN;
  const auto d = frame();
  ASSERT_EQ(d.size(), 7u);
  expectNames(*about(d, e1), e1, TextComponent::Text, "positionPx[1]", "NaN");
  expectNames(*about(d, e2), e2, TextComponent::Text, "color[2]", "inf");
  expectNames(*about(d, l1), l1, TextComponent::Label3D, "offsetWorld[0]", "-inf");
  expectNames(*about(d, l2), l2, TextComponent::Label3D, "Transform::world[3][2]", "NaN");
  expectNames(*about(d, a1), a1, TextComponent::VectorArt, "positionPx[0]", "inf");
  expectNames(*about(d, a2), a2, TextComponent::VectorArt3D, "metresPerUnit", "NaN");
  expectNames(*about(d, a3), a3, TextComponent::VectorArt, "art", "5 (the system has 1 drawings)");
  EXPECT_EQ(textStats(*sys).characters, 0u);
  EXPECT_EQ(textStats(*sys).runs, 0u);
  EXPECT_EQ(textStats(*sys).invalidComponents, 7u);
}

TEST_F(DiagnosticsTest, InvalidUtf8IsReportedWithItsOffsetAndDrawnAsReplacement) {
  const Entity e = text("ab\xFF"
                        "cd");
  const Entity l = label("x\xC3");  // a truncated two-byte sequence at the end
  text("ab\xEF\xBF\xBD"
       "cd");
  auto d = frame();
  ASSERT_EQ(d.size(), 2u);
  const TextDiagnostic& t = *about(d, e);
  expectNames(t, e, TextComponent::Text, "utf8", "invalid UTF-8 at byte 2 (0xFF)");
  EXPECT_EQ(t.byteOffset, 2u);
  EXPECT_FALSE(t.skipped);
  expectNames(*about(d, l), l, TextComponent::Label3D, "utf8", "invalid UTF-8 at byte 1 (0xC3)");
  // Drawn: the bad text's characters are those of the string with U+FFFD in its place.
  const auto chars = frameCharacters(*sys);
  ASSERT_EQ(chars.size(), 2u + 5u + 5u);
  uint32_t badRun = chars[2].run, goodRun = chars[chars.size() - 1].run;
  std::vector<uint32_t> badGlyphs, goodGlyphs;
  for (const auto& c : chars) {
    if (c.run == badRun) badGlyphs.push_back(c.glyph);
    if (c.run == goodRun) goodGlyphs.push_back(c.glyph);
  }
  EXPECT_EQ(badGlyphs, goodGlyphs);
  EXPECT_EQ(textStats(*sys).invalidComponents, 2u);
  EXPECT_TRUE(frame().empty()) << "reported once";
  get<Text>(registry, e).utf8 = "ab\xFE";
  d = frame();
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].byteOffset, 2u);
  EXPECT_EQ(d[0].value, "invalid UTF-8 at byte 2 (0xFE)");
}

// A world component without a Transform was never visited (views named both types): now it is
// reported and skipped. A bad clip rectangle or tint is reported like any other field.
TEST_F(DiagnosticsTest, MissingTransformBadClipAndTintAreReportedAndSkipped) {
  std::vector<std::string> warnings;
  auto art = addSystemSvg(*sys, std::string(MESHTEXT_SOURCE_DIR) + "/tests/svg/shapes.svg", &warnings);
  ASSERT_TRUE(art) << art.error();
  const Entity bare = createEntity(registry);
  Label3D& l = add<Label3D>(registry, bare);
  l.utf8 = "no transform";
  l.font = font;
  const Entity bareArt = createEntity(registry);
  add<VectorArt3D>(registry, bareArt).art = *art;
  const Entity clipped = text("clip"), inverted = text("inverted");
  textOf(clipped).clipPx = ClipRectPx{0, kNaN, 10, 10};
  textOf(inverted).clipPx = ClipRectPx{20, 0, 10, 10};
  const Entity tinted = createEntity(registry);
  add<VectorArt>(registry, tinted).art = *art;
  get<VectorArt>(registry, tinted).tint[3] = kInf;
  label("placed");
  const auto d = frame();
  ASSERT_EQ(d.size(), 5u);
  struct Want {
    Entity entity;
    TextComponent component;
    const char *field, *value;
  };
  for (const Want& x :
       {Want{bare, TextComponent::Label3D, "Transform", "missing"},
        Want{bareArt, TextComponent::VectorArt3D, "Transform", "missing"},
        Want{clipped, TextComponent::Text, "clipPx.y0", "NaN"}, Want{inverted, TextComponent::Text, "clipPx.x1", "10"},
        Want{tinted, TextComponent::VectorArt, "tint[3]", "inf"}})
    expectNames(*about(d, x.entity), x.entity, x.component, x.field, x.value);
  for (const TextDiagnostic& x : d) EXPECT_TRUE(x.skipped) << x.message;
  EXPECT_NE(about(d, bare)->message.find("updateTransforms"), std::string::npos) << about(d, bare)->message;
  EXPECT_NE(about(d, inverted)->message.find("clipPx.x0 = 20"), std::string::npos) << about(d, inverted)->message;
  EXPECT_EQ(textStats(*sys).runs, 1u) << "only the placed label";
  EXPECT_TRUE(frame().empty()) << "reported once";
  add<Transform>(registry, bare);
  updateTransforms(registry);
  EXPECT_TRUE(frame().empty());
  EXPECT_EQ(textStats(*sys).runs, 2u) << "drawn once it has a Transform";
}

// The message names the file and the operating system's reason (strerror of errno).
TEST_F(DiagnosticsTest, FontFileErrorsCarryTheSystemsReason) {
  auto missing = addSystemFont(*sys, "/nonexistent/font.ttf");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().find("/nonexistent/font.ttf"), std::string::npos) << missing.error();
  EXPECT_NE(missing.error().find(std::strerror(ENOENT)), std::string::npos) << missing.error();
  auto directory = addSystemFont(*sys, MESHTEXT_SOURCE_DIR);
  ASSERT_FALSE(directory);
  EXPECT_NE(directory.error().find(std::strerror(EISDIR)), std::string::npos) << directory.error();
}

}  // namespace
}  // namespace meshtext::test
