// The item entry point (meshtext/text_items.h) fed by a second ECS of another layout: a
// structure of arrays with 64-bit ids of its own, as an engine with EnTT or flecs would keep
// them. The same scene through meshtext's Registry and through that ECS's spans gives the same
// characters, runs and pixels; diagnostics, creation order and textBounds follow the engine's
// keys; a warm frame allocates nothing on either path.
#include <gtest/gtest.h>

#include <cstring>

#include "alloc_count.h"
#include "meshtext/text.h"
#include "support/text_scene.h"
#include "support/vk_test.h"

namespace meshtext::test {
namespace {

constexpr uint32_t kW = 160, kH = 120;

// Two squares side by side, white and orange (test_hud.cpp's drawing).
constexpr const char* kSquaresSvg = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 20 10'>"
                                    "<rect x='0' y='0' width='10' height='10' fill='#ffffff'/>"
                                    "<rect x='10' y='0' width='10' height='10' fill='#ff8000'/></svg>";

// The second ECS: one array per field, an id per thing that is not an index (the ids are
// spread out and never reused), strings owned by the ECS. Kinds: what each thing shows.
enum Kind : uint8_t { kHud, kLabel, kPanel, kSign };
struct SoaWorld {
  std::vector<uint64_t> id;
  std::vector<Kind> kind;
  std::vector<std::string> text;
  std::vector<glm::vec2> screen;  // HUD: pixels
  std::vector<glm::mat4> world;   // world kinds: placement
  std::vector<float> size;        // HUD: px/em; labels: px/em; panels: px per user unit
  std::vector<glm::vec4> color;
  std::vector<int32_t> layer;
  std::vector<float> wrap;
};

uint64_t add(SoaWorld& w, Kind kind, std::string text, glm::vec2 screen, glm::mat4 world, float size, glm::vec4 color,
             int32_t layer = 0, float wrap = 0) {
  const uint64_t id = 0x5EED000000000000ull + 977ull * w.id.size();
  w.id.push_back(id);
  w.kind.push_back(kind);
  w.text.push_back(std::move(text));
  w.screen.push_back(screen);
  w.world.push_back(world);
  w.size.push_back(size);
  w.color.push_back(color);
  w.layer.push_back(layer);
  w.wrap.push_back(wrap);
  return id;
}

// What the engine does every frame: items pointing at its arrays (strings and matrices not
// copied), into vectors it keeps.
using Spans = TextItemVectors;
void fill(const SoaWorld& w, FontId font, ArtId art, Spans& s) {
  s.texts.clear(), s.labels.clear(), s.arts.clear(), s.worldArts.clear();
  for (size_t i = 0; i < w.id.size(); ++i) {
    const glm::vec4 c = w.color[i];
    if (w.kind[i] == kHud) {
      TextItem& t = s.texts.emplace_back();
      t.key = w.id[i], t.utf8 = w.text[i], t.font = font, t.sizePx = w.size[i];
      t.positionPx[0] = w.screen[i].x, t.positionPx[1] = w.screen[i].y;
      t.color[0] = c.r, t.color[1] = c.g, t.color[2] = c.b, t.color[3] = c.a;
      t.layer = w.layer[i], t.wrapWidthPx = w.wrap[i];
    } else if (w.kind[i] == kLabel) {
      LabelItem& l = s.labels.emplace_back();
      l.key = w.id[i], l.utf8 = w.text[i], l.world = &w.world[i], l.font = font, l.size = w.size[i];
      l.color[0] = c.r, l.color[1] = c.g, l.color[2] = c.b, l.color[3] = c.a;
    } else if (w.kind[i] == kPanel) {
      ArtItem& a = s.arts.emplace_back();
      a.key = w.id[i], a.art = art, a.scale = w.size[i], a.layer = w.layer[i];
      a.positionPx[0] = w.screen[i].x, a.positionPx[1] = w.screen[i].y;
      a.tint[3] = c.a;
    } else {
      WorldArtItem& a = s.worldArts.emplace_back();
      a.key = w.id[i], a.world = &w.world[i], a.art = art, a.metresPerUnit = w.size[i];
    }
  }
}

// Removes thing i as an ECS does: the last one moves into its place.
void removeAt(SoaWorld& w, size_t i) {
  auto pop = [&](auto& v) {
    v[i] = std::move(v.back());
    v.pop_back();
  };
  pop(w.id), pop(w.kind), pop(w.text), pop(w.screen), pop(w.world), pop(w.size), pop(w.color), pop(w.layer);
  pop(w.wrap);
}

// The same things as meshtext components, created in the same order; their entities.
std::vector<Entity> mirror(const SoaWorld& w, FontId font, ArtId art, Registry& r) {
  std::vector<Entity> entities;
  for (size_t i = 0; i < w.id.size(); ++i) {
    const Entity e = entities.emplace_back(createEntity(r));
    const glm::vec4 c = w.color[i];
    if (w.kind[i] == kHud) {
      Text& t = add<Text>(r, e);
      t.utf8 = w.text[i], t.font = font, t.sizePx = w.size[i];
      t.positionPx[0] = w.screen[i].x, t.positionPx[1] = w.screen[i].y;
      t.color[0] = c.r, t.color[1] = c.g, t.color[2] = c.b, t.color[3] = c.a;
      t.layer = w.layer[i], t.wrapWidthPx = w.wrap[i];
    } else if (w.kind[i] == kLabel) {
      add<Transform>(r, e).world = w.world[i];
      Label3D& l = add<Label3D>(r, e);
      l.utf8 = w.text[i], l.font = font, l.size = w.size[i];
      l.color[0] = c.r, l.color[1] = c.g, l.color[2] = c.b, l.color[3] = c.a;
    } else if (w.kind[i] == kPanel) {
      VectorArt& a = add<VectorArt>(r, e);
      a.art = art, a.scale = w.size[i], a.layer = w.layer[i];
      a.positionPx[0] = w.screen[i].x, a.positionPx[1] = w.screen[i].y;
      a.tint[3] = c.a;
    } else {
      add<Transform>(r, e).world = w.world[i];
      VectorArt3D& a = add<VectorArt3D>(r, e);
      a.art = art, a.metresPerUnit = w.size[i];
    }
  }
  return entities;
}

glm::mat4 at(float x, float y, float z) { return glm::translate(glm::mat4(1), glm::vec3(x, y, z)); }

// HUD text over a translucent panel, wrapped text, text on a lower layer, labels and a sign in
// the world at different distances.
SoaWorld scene() {
  SoaWorld w;
  const glm::mat4 none(1);
  add(w, kPanel, "", {10, 60}, none, 4, {1, 1, 1, 0.6f});
  add(w, kHud, "Hello", {6, 4}, none, 22, {1, 0.2f, 0.2f, 1});
  add(w, kHud, "wrapped text here", {70, 60}, none, 12, {0.2f, 1, 0.4f, 1}, 0, 70);
  add(w, kHud, "under", {20, 66}, none, 18, {0.3f, 0.5f, 1, 1}, -1);
  add(w, kLabel, "far", {}, at(-1, 0.5f, -4), 18, {1, 1, 0, 1});
  add(w, kLabel, "near", {}, at(0.8f, -0.5f, 1), 20, {0, 1, 1, 0.8f});
  add(w, kSign, "", {}, at(0.2f, 0.8f, -1), 0.05f, {1, 1, 1, 1});
  return w;
}

class ItemsTest : public VulkanTest {
 protected:
  void SetUp() override {
    VulkanTest::SetUp();
    if (!ctx) return;
    sysA = makeSystem();
    sysB = makeSystem();
    view.width = kW, view.height = kH;
    view.cameraPosition = glm::vec3(0, 0, 5);
    view.view = glm::lookAt(view.cameraPosition, glm::vec3(0), glm::vec3(0, 1, 0));
    view.projection = perspectiveVulkan(0.9f, float(kW) / float(kH), 0.1f, 100.0f);
  }
  void TearDown() override {
    for (TextSystemPtr* s : {&sysA, &sysB})
      if (*s) destroyTextSystem(*ctx, **s);
    sysA.reset(), sysB.reset();
    VulkanTest::TearDown();
  }
  TextSystemPtr makeSystem() {
    TextSystemPtr s = createTestTextSystem(*ctx, font);
    if (!s) return nullptr;
    Expected<Drawing> d = parseSvg(kSquaresSvg, "squares.svg");
    EXPECT_TRUE(d) << d.error();
    if (d) art = addSystemArt(*s, *d, "squares.svg");
    return s;
  }
  // One frame: `prepare` then the draw, read back (RGBA8).
  template <class Prepare>
  std::vector<uint8_t> render(TextSystem& sys, Prepare prepare) {
    auto target = createRenderTarget(*ctx, RenderTargetDesc{kW, kH});
    EXPECT_TRUE(target) << target.error();
    if (!target) return {};
    auto targetGuard = atScopeExit([&] { destroyRenderTarget(*ctx, *target); });
    prepare();
    return drawTextSystem(*ctx, sys, view, *target);
  }
  TextSystemPtr sysA, sysB;  // A: meshtext's Registry; B: the second ECS's spans
  FontId font;
  ArtId art;
  TextView view;
};

template <class T>
bool sameBytes(std::span<const T> a, std::span<const T> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size_bytes()) == 0;
}

// The same scene through both paths: the same per-frame data and the same pixels, frame after
// frame (the second frame runs on memos), and again after things move and one is removed.
TEST_F(ItemsTest, SecondEcsRendersTheRegistrysImage) {
  ASSERT_TRUE(sysA && sysB);
  SoaWorld w = scene();
  Registry registry;
  const std::vector<Entity> entities = mirror(w, font, art, registry);
  Spans spans;
  for (int frame = 0; frame < 3; ++frame) {
    if (frame == 2) {  // the wrapped text moves in both, "Hello" goes from both (orders now differ)
      w.screen[2].x -= 20;
      get<Text>(registry, entities[2]).positionPx[0] -= 20;
      removeAt(w, 1);
      destroyEntity(registry, entities[1]);
    }
    const auto a = render(*sysA, [&] { prepareText(*ctx, *sysA, registry, view); });
    const auto b = render(*sysB, [&] {
      fill(w, font, art, spans);
      prepareText(*ctx, *sysB, spans.items(), view);
    });
    EXPECT_TRUE(sameBytes(frameCharacters(*sysA), frameCharacters(*sysB))) << "frame " << frame;
    EXPECT_TRUE(sameBytes(frameRuns(*sysA), frameRuns(*sysB))) << "frame " << frame;
    EXPECT_EQ(textStats(*sysA).components, textStats(*sysB).components);
    EXPECT_EQ(textStats(*sysB).components, frame < 2 ? 7u : 6u);
    EXPECT_EQ(textStats(*sysB).runs, (frame < 2 ? 5u : 4u) + 2u + 2u) << "texts, labels, the squares twice";
    ASSERT_EQ(a.size(), b.size());
    size_t ink = 0, differ = 0;
    for (size_t i = 0; i < a.size(); i += 4) {
      ink += a[i] + a[i + 1] + a[i + 2] > 0;
      differ += std::memcmp(&a[i], &b[i], 4) != 0;
    }
    EXPECT_GT(ink, 1500u) << "frame " << frame << ": the scene draws";
    EXPECT_EQ(differ, 0u) << "frame " << frame;
  }
}

// Diagnostics name the engine's key (message, `key`; no entity), once per item and change;
// a key repeated within a kind skips the later item, reported once while it stays repeated;
// a new key with the same bad input is reported again.
TEST_F(ItemsTest, DiagnosticsAreKeyedByTheEnginesKey) {
  ASSERT_TRUE(sysB);
  constexpr uint64_t kBadFont = 0xABCDEF0123456789ull, kBadUtf8 = 7, kGood = 8;
  std::vector<TextItem> texts(3);
  texts[0].key = kBadFont, texts[0].utf8 = "font", texts[0].font = FontId{5};
  texts[1].key = kBadUtf8, texts[1].utf8 = "a\xFF", texts[1].font = font;
  texts[2].key = kGood, texts[2].utf8 = "ok", texts[2].font = font;
  const glm::mat4 world(1);
  std::vector<LabelItem> labels(1);
  labels[0].key = kBadFont, labels[0].utf8 = "no world", labels[0].font = font;  // the same key: another kind
  auto frame = [&] {
    prepareText(*ctx, *sysB, TextFrameItems{texts, labels, {}, {}}, view);
    const auto d = textDiagnostics(*sysB);
    return std::vector<TextDiagnostic>(d.begin(), d.end());
  };
  auto d = frame();
  ASSERT_EQ(d.size(), 3u);
  for (const TextDiagnostic& x : d) {
    EXPECT_EQ(x.entity, kNullEntity) << x.message;
    EXPECT_NE(x.message.find("of key " + std::to_string(x.key)), std::string::npos) << x.message;
  }
  EXPECT_EQ(d[0].component, TextComponent::Label3D);
  EXPECT_EQ(d[0].key, kBadFont);
  EXPECT_EQ(d[0].field, "Transform");
  EXPECT_EQ(d[1].key, kBadFont);
  EXPECT_EQ(d[1].field, "font");
  EXPECT_EQ(d[2].key, kBadUtf8);
  EXPECT_EQ(d[2].byteOffset, 1u);
  EXPECT_TRUE(frame().empty()) << "reported once";
  EXPECT_EQ(textStats(*sysB).invalidComponents, 3u);
  labels[0].world = &world;
  EXPECT_TRUE(frame().empty());
  EXPECT_EQ(textStats(*sysB).runs, 3u) << "\"a\\xFF\", \"ok\" and the label";
  // A repeated key: the later item is skipped, reported once while repeated, again later.
  texts.push_back(texts[2]);
  texts.back().utf8 = "twin";
  for (int repeat = 0; repeat < 2; ++repeat) {
    d = frame();
    ASSERT_EQ(d.size(), repeat == 0 ? 1u : 0u);
    if (repeat == 0) {
      EXPECT_EQ(d[0].key, kGood);
      EXPECT_EQ(d[0].field, "key");
      EXPECT_TRUE(d[0].skipped);
    }
    EXPECT_EQ(textStats(*sysB).runs, 3u) << "\"twin\" is not drawn";
    EXPECT_EQ(textStats(*sysB).components, 5u);
  }
  texts.pop_back();
  EXPECT_TRUE(frame().empty());
  texts.push_back(texts[2]);
  EXPECT_EQ(frame().size(), 1u) << "repeated again";
  texts.pop_back();
  // A new key for the bad font: a new item, reported.
  texts[0].key = kBadFont + 1;
  d = frame();
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].key, kBadFont + 1);
}

// HUD creation order is the order keys were first given, whatever order the span has later;
// textBounds follows the key.
TEST_F(ItemsTest, CreationOrderAndBoundsFollowKeys) {
  ASSERT_TRUE(sysB);
  const std::string block = "\xE2\x96\x88";  // U+2588 FULL BLOCK
  std::vector<TextItem> texts(2);
  for (int i = 0; i < 2; ++i) {
    texts[i].key = 100 + i, texts[i].utf8 = block, texts[i].font = font, texts[i].sizePx = 20;
    texts[i].positionPx[0] = 10.0f + 30.0f * float(i);
    texts[i].color[1] = float(i);
  }
  auto order = [&] {
    prepareText(*ctx, *sysB, TextFrameItems{texts, {}, {}, {}}, view);
    std::vector<float> green;
    for (const gpu::GpuRun& r : frameRuns(*sysB)) green.push_back(r.color.y);
    return green;
  };
  EXPECT_EQ(order(), (std::vector<float>{0, 1}));
  std::swap(texts[0], texts[1]);
  EXPECT_EQ(order(), (std::vector<float>{0, 1})) << "key 100 was given first";
  const auto bounds = textBounds(*sysB, uint64_t(101));
  ASSERT_TRUE(bounds);
  EXPECT_NEAR(bounds->x0, 40.0f, 0.01f);
  EXPECT_FALSE(textBounds(*sysB, uint64_t(102)));
  // A key absent for a frame comes back as new: last in creation order.
  const TextItem first = texts[1];
  texts.pop_back();
  order();
  texts.insert(texts.begin(), first);
  EXPECT_EQ(order(), (std::vector<float>{1, 0}));
}

// Once warm, a frame allocates nothing, through the spans and through the Registry feeder.
TEST_F(ItemsTest, WarmFramesAllocateNothing) {
  ASSERT_TRUE(sysA && sysB);
  const SoaWorld w = scene();
  Registry registry;
  mirror(w, font, art, registry);
  Spans spans;
  auto frame = [&] {
    prepareText(*ctx, *sysA, registry, view);
    fill(w, font, art, spans);
    prepareText(*ctx, *sysB, spans.items(), view);
  };
  for (int i = 0; i < 3; ++i) frame();
  resetAllocationCount();
  countAllocations(true);
  ::operator delete(::operator new(16));  // a call, not a new-expression: never elided
  countAllocations(false);
  ASSERT_EQ(allocationCount(), 1u) << "the counter counts";
  resetAllocationCount();
  countAllocations(true);
  for (int i = 0; i < 3; ++i) frame();
  countAllocations(false);
  EXPECT_EQ(allocationCount(), 0u);
  EXPECT_EQ(textStats(*sysB).runs, 9u);
}

}  // namespace
}  // namespace meshtext::test
