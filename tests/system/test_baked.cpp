// Baked glyph files (meshtext/baked_glyphs.h): what is written reads back the same; every
// truncation, every flipped bit, another version, another font or other build options is an
// Error naming the file and a byte offset; consistent files with bad contents (indices out of
// range, oversized glyphlets, ids past the font) are refused too. In the text system a baked
// file draws the image of the built glyphs, byte for byte, building nothing.
//
// BakedFileFromTheEnvironment is the check of a build without the glyph builder
// (scripts/check-no-builder.sh): MESHTEXT_BAKED_FILE names a file from meshtext-bake, the test
// draws kSceneText with it and writes the image to MESHTEXT_BAKED_IMAGE_OUT, or compares it
// byte for byte with MESHTEXT_BAKED_IMAGE (the full build's image).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "meshtext/text.h"
#include "support/fonts.h"
#include "support/system_list.h"
#include "support/vk_test.h"

namespace meshtext::test {
namespace {

constexpr const char* kSceneText = "Baked glyphs: fiery Wq 0123!";
constexpr const char* kName = "test.mtglyphs";

MeshOptions systemOptions(const Font& font) {
  MeshOptions o;
  o.tolerance = curveToleranceUnits(font.unitsPerEm);
  return o;
}

// The glyphs of `utf8` through the character map (enough for the format's checks).
std::vector<uint32_t> mappedGlyphs(const Font& font, const std::string& ascii) {
  std::vector<uint32_t> ids;
  for (char c : ascii) ids.push_back(glyphForCodepoint(font, char32_t(uint8_t(c))));
  return ids;
}

class BakedFormatTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!hasGlyphBuilder()) GTEST_SKIP() << "baking needs the glyph builder";
    Expected<Font> f = loadFont(fonts::kDejaVuSans);
    ASSERT_TRUE(f) << f.error();
    font = *f;
    std::vector<GlyphBuildError> errors;
    baked = bakeGlyphs(font, systemOptions(font), mappedGlyphs(font, "Wg!o"), &errors);
    ASSERT_TRUE(errors.empty());
    ASSERT_EQ(baked.glyphs.size(), 4u);
    bytes = writeBakedGlyphs(baked);
  }
  // The read must fail with "test.mtglyphs: byte N: ..." and `what` in it.
  void expectRefused(const std::vector<uint8_t>& file, const std::string& what, const MeshOptions* options = nullptr) {
    const MeshOptions own = systemOptions(font);
    Expected<BakedGlyphs> r = readBakedGlyphs(file, kName, &font, options ? options : &own);
    ASSERT_FALSE(r) << "accepted; expected: " << what;
    EXPECT_EQ(r.error().rfind(std::string(kName) + ": byte ", 0), 0u) << r.error();
    EXPECT_NE(r.error().find(what), std::string::npos) << r.error();
  }
  Font font;
  BakedGlyphs baked;
  std::vector<uint8_t> bytes;
};

TEST_F(BakedFormatTest, ReadsBackWhatWasWritten) {
  const MeshOptions options = systemOptions(font);
  Expected<BakedGlyphs> r = readBakedGlyphs(bytes, kName, &font, &options);
  ASSERT_TRUE(r) << r.error();
  EXPECT_EQ(r->font.family, "DejaVu Sans");
  EXPECT_EQ(r->font.fileHash, fontIdentity(font).fileHash);
  ASSERT_EQ(r->glyphs.size(), baked.glyphs.size());
  for (size_t i = 0; i < baked.glyphs.size(); ++i) {
    const GlyphletMesh &a = baked.glyphs[i].mesh, &b = r->glyphs[i].mesh;
    EXPECT_EQ(r->glyphs[i].id, baked.glyphs[i].id);
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    EXPECT_EQ(std::memcmp(a.vertices.data(), b.vertices.data(), a.vertices.size() * sizeof(gpu::vec2)), 0);
    EXPECT_EQ(a.triangles, b.triangles);
    ASSERT_EQ(a.glyphlets.size(), b.glyphlets.size());
    EXPECT_EQ(std::memcmp(a.glyphlets.data(), b.glyphlets.data(), a.glyphlets.size() * sizeof(gpu::GpuGlyphlet)), 0);
    ASSERT_EQ(a.boundary.size(), b.boundary.size());
    EXPECT_EQ(std::memcmp(a.boundary.data(), b.boundary.data(), a.boundary.size() * sizeof(BoundaryCurve)), 0);
  }
  EXPECT_EQ(writeBakedGlyphs(*r), bytes) << "written again, the same bytes";
}

TEST_F(BakedFormatTest, EveryTruncationIsRefused) {
  for (size_t n = 0; n < bytes.size(); ++n) {
    const std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + n);
    Expected<BakedGlyphs> r = readBakedGlyphs(cut, kName, &font);
    ASSERT_FALSE(r) << "truncated to " << n << " bytes, accepted";
    ASSERT_EQ(r.error().rfind(std::string(kName) + ": byte ", 0), 0u) << r.error();
  }
  expectRefused(std::vector<uint8_t>(bytes.begin(), bytes.end() - 8), "truncated or extended");
}

// Every byte is the header's, the table's, a section's (each checksummed) or zero padding.
TEST_F(BakedFormatTest, EveryFlippedBitIsRefused) {
  for (size_t i = 0; i < bytes.size(); ++i)
    for (int bit : {0, 5}) {
      std::vector<uint8_t> bad = bytes;
      bad[i] ^= uint8_t(1u << bit);
      Expected<BakedGlyphs> r = readBakedGlyphs(bad, kName, &font);
      ASSERT_FALSE(r) << "byte " << i << " bit " << bit << " flipped, accepted";
      ASSERT_EQ(r.error().rfind(std::string(kName) + ": byte ", 0), 0u) << r.error();
    }
}

TEST_F(BakedFormatTest, OtherVersionsFontsAndOptionsAreRefused) {
  std::vector<uint8_t> v2 = bytes;
  v2[8] = 2;
  expectRefused(v2, "byte 8: version 2, this meshtext reads version 1");
  std::vector<uint8_t> junk(64, 'x');
  expectRefused(junk, "no MTGLYPHS magic");
  Expected<Font> serif = loadFont(fonts::kDejaVuSerif);
  ASSERT_TRUE(serif) << serif.error();
  Expected<BakedGlyphs> r = readBakedGlyphs(bytes, kName, &*serif);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("baked for the font 'DejaVu Sans Book'"), std::string::npos) << r.error();
  EXPECT_NE(r.error().find(fonts::kDejaVuSerif), std::string::npos) << r.error();
  MeshOptions finer = systemOptions(font);
  finer.tolerance /= 2;
  expectRefused(bytes, "built with tolerance", &finer);
}

// A variable font's instance is part of its identity.
TEST_F(BakedFormatTest, AnotherInstanceIsAnotherFont) {
  Expected<Font> regular = loadFont(fonts::kInterVariable);
  Expected<Font> bold = loadFont(fonts::kInterVariable, FontOptions{0, "wght=700"});
  ASSERT_TRUE(regular && bold);
  const std::vector<uint8_t> file =
      writeBakedGlyphs(bakeGlyphs(*bold, systemOptions(*bold), mappedGlyphs(*bold, "a"), nullptr));
  EXPECT_TRUE(readBakedGlyphs(file, kName, &*bold));
  Expected<BakedGlyphs> r = readBakedGlyphs(file, kName, &*regular);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("coordinates"), std::string::npos) << r.error();
}

// Checksums that match over contents that do not: each refused, by name.
TEST_F(BakedFormatTest, ConsistentFilesWithBadContentsAreRefused) {
  auto refusedWith = [&](auto change, const std::string& what) {
    BakedGlyphs b = baked;
    change(b);
    expectRefused(writeBakedGlyphs(b), what);
  };
  refusedWith([](BakedGlyphs& b) { b.glyphs[0].mesh.triangles[0] |= 0xFF; }, "names a vertex outside it");
  refusedWith([](BakedGlyphs& b) { b.glyphs[1].mesh.triangles[0] |= 3u << 24; }, "bad type");
  refusedWith([](BakedGlyphs& b) { b.glyphs[0].mesh.glyphlets[0].vertexCount = 65; }, "vertices");
  refusedWith([](BakedGlyphs& b) { b.glyphs[0].mesh.glyphlets[0].triangleBase = 1u << 30; }, "reaches past");
  refusedWith([](BakedGlyphs& b) { b.glyphs.back().id = b.glyphCount; }, "past the font's");
  refusedWith([](BakedGlyphs& b) { std::swap(b.glyphs[0], b.glyphs[1]); }, "ids must increase");
  refusedWith([](BakedGlyphs& b) { b.glyphs[2].mesh.vertices[0].x = INFINITY; }, "vertex is not finite");
  refusedWith([](BakedGlyphs& b) { b.glyphs[2].mesh.boundary[0].c.y = NAN; }, "boundary curve is not finite");
}

// ---- In the text system ---------------------------------------------------------------------

class BakedDrawTest : public VulkanTest {
 protected:
  void TearDown() override {
    destroySystems(*ctx, systems);
    VulkanTest::TearDown();
  }
  // A system with DejaVu Sans; null (and a failure) when it cannot be made.
  TextSystem* newSystem(FontId& font) {
    Expected<TextSystemPtr> s = createTextSystem(*ctx, TextPipelineDesc{});
    EXPECT_TRUE(s) << s.error();
    if (!s) return nullptr;
    systems.push_back(std::move(*s));
    Expected<FontId> f = addSystemFont(*systems.back(), fonts::kDejaVuSans);
    EXPECT_TRUE(f) << f.error();
    font = f ? *f : FontId{};
    return f ? systems.back().get() : nullptr;
  }
  // kSceneText (or `utf8`) as HUD text into a 4x target (the default pipeline), cleared to black.
  std::vector<uint8_t> draw(TextSystem& sys, FontId font, const std::string& utf8 = kSceneText) {
    Registry registry;
    const Entity e = createEntity(registry);
    Text& t = add<Text>(registry, e);
    t.utf8 = utf8;
    t.font = font;
    t.sizePx = 21;
    t.positionPx[0] = 6.3f, t.positionPx[1] = 7.6f;
    TextView view;
    view.width = kW, view.height = kH;
    prepareText(*ctx, sys, registry, view);
    auto target = createRenderTarget(*ctx, RenderTargetDesc{kW, kH, VK_SAMPLE_COUNT_4_BIT, VK_FORMAT_R8G8B8A8_UNORM});
    EXPECT_TRUE(target) << target.error();
    if (!target) return {};
    auto guard = atScopeExit([&] { destroyRenderTarget(*ctx, *target); });
    FrameRing ring = createFrameRing(*ctx, 1);
    auto ringGuard = atScopeExit([&] { destroyFrameRing(*ctx, ring); });
    auto record = [&](Frame& f) { recordTextSystem(*ctx, f, sys, view); };
    return captureFrame(*ctx, ring, *target, record, ClearValues{{0, 0, 0, 1}}).rgba;
  }
  static constexpr uint32_t kW = 320, kH = 40;
  std::vector<TextSystemPtr> systems;
};

size_t inked(const std::vector<uint8_t>& rgba) {
  size_t n = 0;
  for (size_t i = 0; i < rgba.size(); i += 4) n += rgba[i] != 0;
  return n;
}

TEST_F(BakedDrawTest, BakedGlyphsDrawTheBuiltImage) {
  if (!hasGlyphBuilder()) GTEST_SKIP() << "baking needs the glyph builder";
  FontId builtFont, bakedFont;
  TextSystem* built = newSystem(builtFont);
  ASSERT_TRUE(built);
  const std::vector<uint8_t> reference = draw(*built, builtFont);
  EXPECT_GT(inked(reference), 500u);
  // The glyphs the text drew, baked from the built system's font.
  const FontSlot& slot = fontSlot(*built, builtFont);
  std::vector<uint32_t> ids;
  for (uint32_t id = 0; id < slot.state.size(); ++id)
    if (slot.state[id] == 1) ids.push_back(id);
  const std::string path = outputDir() + "/baked_scene.mtglyphs";
  {
    const std::vector<uint8_t> file = writeBakedGlyphs(bakeGlyphs(slot.font, slot.options, ids, nullptr));
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(file.data()), std::streamsize(file.size()));
  }
  TextSystem* loaded = newSystem(bakedFont);
  ASSERT_TRUE(loaded);
  Expected<uint32_t> n = loadBakedGlyphs(*loaded, bakedFont, path);
  ASSERT_TRUE(n) << n.error();
  EXPECT_EQ(*n, ids.size());
  const std::vector<uint8_t> image = draw(*loaded, bakedFont);
  EXPECT_EQ(textStats(*loaded).glyphsBuiltThisFrame, 0u) << "every glyph came from the file";
  EXPECT_EQ(image, reference) << "baked glyphs drew another image";
  if (image != reference) (void)writePng(outputDir() + "/baked_scene.png", ImageRGBA8{kW, kH, image});
  // A glyph the file lacks is built as before; under a glyph-table budget that drops the
  // baked glyphs (none drawn that frame) they come back from the file, not from the builder.
  setGlyphTableBudget(*loaded, glyphTables(*loaded).entries.size() * sizeof(gpu::GpuGlyphEntry) + 1024);
  draw(*loaded, bakedFont, "Z");
  EXPECT_EQ(textStats(*loaded).glyphsBuiltThisFrame, 1u);
  EXPECT_GT(textStats(*loaded).glyphsEvicted, 0u);
  EXPECT_TRUE(glyphBuildErrors(*loaded).empty());
  EXPECT_EQ(draw(*loaded, bakedFont), reference) << "after the baked glyphs were dropped";
  EXPECT_EQ(textStats(*loaded).glyphsBuiltThisFrame, 0u);
  setGlyphTableBudget(*loaded, SIZE_MAX);
  // A file that is not there, or is for another font: an Error naming it, nothing loaded.
  Expected<uint32_t> missing = loadBakedGlyphs(*loaded, bakedFont, path + ".none");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().find(path + ".none: cannot open the baked glyph file"), std::string::npos);
  Expected<FontId> serif = addSystemFont(*loaded, fonts::kDejaVuSerif);
  ASSERT_TRUE(serif) << serif.error();
  Expected<uint32_t> wrong = loadBakedGlyphs(*loaded, *serif, path);
  ASSERT_FALSE(wrong);
  EXPECT_EQ(wrong.error().rfind(path + ": byte ", 0), 0u) << wrong.error();
}

std::vector<uint8_t> readAll(const char* path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

TEST_F(BakedDrawTest, BakedFileFromTheEnvironment) {
  const char* file = std::getenv("MESHTEXT_BAKED_FILE");
  if (!file) GTEST_SKIP() << "MESHTEXT_BAKED_FILE not set (scripts/check-no-builder.sh sets it)";
  FontId font;
  TextSystem* sys = newSystem(font);
  ASSERT_TRUE(sys);
  Expected<uint32_t> n = loadBakedGlyphs(*sys, font, file);
  ASSERT_TRUE(n) << n.error();
  const std::vector<uint8_t> image = draw(*sys, font);
  EXPECT_EQ(textStats(*sys).glyphsBuiltThisFrame, 0u);
  EXPECT_TRUE(glyphBuildErrors(*sys).empty()) << glyphBuildErrors(*sys)[0].message;
  EXPECT_GT(inked(image), 500u);
  if (const char* out = std::getenv("MESHTEXT_BAKED_IMAGE_OUT"))
    std::ofstream(out, std::ios::binary)
        .write(reinterpret_cast<const char*>(image.data()), std::streamsize(image.size()));
  if (const char* ref = std::getenv("MESHTEXT_BAKED_IMAGE")) {
    EXPECT_EQ(image, readAll(ref)) << "not the image of " << ref;
    if (image != readAll(ref)) (void)writePng(outputDir() + "/baked_environment.png", ImageRGBA8{kW, kH, image});
  }
  if (hasGlyphBuilder()) return;
  // Without the builder a glyph the file lacks draws nothing and is reported once.
  const uint32_t q = glyphForCodepoint(fontSlot(*sys, font).font, U'Q');
  draw(*sys, font, "QQ");
  draw(*sys, font, "Q");
  ASSERT_EQ(glyphBuildErrors(*sys).size(), 1u);
  EXPECT_EQ(glyphBuildErrors(*sys)[0].glyphId, q);
  EXPECT_NE(glyphBuildErrors(*sys)[0].message.find("DejaVuSans.ttf: glyph " + std::to_string(q)), std::string::npos)
      << glyphBuildErrors(*sys)[0].message;
  EXPECT_NE(glyphBuildErrors(*sys)[0].message.find("MESHTEXT_GLYPH_BUILDER=OFF"), std::string::npos);
  EXPECT_EQ(inked(draw(*sys, font, "Q")), 0u) << "an unbaked glyph drew something";
  // Vector art cannot be built: every shape empty, each named in the warnings.
  Expected<Drawing> square = parseSvg("<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 4 4'>"
                                      "<rect width='4' height='4' fill='red'/></svg>",
                                      "square.svg");
  ASSERT_TRUE(square) << square.error();
  std::vector<std::string> warnings;
  const ArtId art = addSystemArt(*sys, *square, "square.svg", &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].rfind("square.svg:1: ", 0), 0u) << warnings[0];
  EXPECT_NE(warnings[0].find("MESHTEXT_GLYPH_BUILDER=OFF"), std::string::npos) << warnings[0];
  EXPECT_EQ(systemArt(*sys, art).glyphlets, std::vector<uint32_t>{0});
}

}  // namespace
}  // namespace meshtext::test
