// The GPU structs of meshtext/gpu_types.h as the compiled SPIR-V sees them: spirv-cross
// --reflect on the built shaders, offsets and strides compared with offsetof/sizeof.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>
#include <string>

#include "meshtext/gpu_types.h"
#include "support/vk_test.h"

namespace meshtext {
namespace {

nlohmann::json reflect(const std::string& spv) {
  const std::string cmd = "spirv-cross " + std::string(MESHTEXT_SPIRV_DIR) + "/" + spv + " --reflect 2>&1";
  const std::string out = test::runCommand(cmd);
  auto j = nlohmann::json::parse(out, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << cmd << " printed:\n" << out;
  return j;
}

// The laid-out type named `name` (spirv-cross names types after their GLSL struct/block;
// a struct also has an unlaid-out copy for function-local values, without offsets).
const nlohmann::json* findType(const nlohmann::json& j, const std::string& name) {
  for (auto& [id, t] : j["types"].items())
    if (t.value("name", "") == name && !t["members"].empty() && t["members"][0].contains("offset")) return &t;
  return nullptr;
}

uint32_t memberOffset(const nlohmann::json& type, const std::string& member) {
  for (auto& m : type["members"])
    if (m["name"] == member) return m["offset"].get<uint32_t>();
  ADD_FAILURE() << "no member " << member;
  return ~0u;
}

// Every member of `type` in the SPIR-V at the C++ offset, and every C++ member found.
void expectMembers(const nlohmann::json& j, const std::string& type,
                   std::initializer_list<std::pair<const char*, size_t>> members) {
  const nlohmann::json* t = findType(j, type);
  ASSERT_NE(t, nullptr) << "no laid-out type " << type;
  EXPECT_EQ((*t)["members"].size(), members.size()) << type;
  for (const auto& [name, offset] : members) EXPECT_EQ(memberOffset(*t, name), offset) << type << "." << name;
}

// The buffer reference block `block` holds an array whose stride is the C++ size.
void expectStride(const nlohmann::json& j, const std::string& block, size_t size) {
  const nlohmann::json* b = findType(j, block);
  ASSERT_NE(b, nullptr) << "no block " << block;
  EXPECT_EQ((*b)["members"][0]["array_stride"].get<uint32_t>(), size) << block;
}

TEST(ShaderLayout, MeshShaderTablesMatchTheSharedHeader) {
  const auto j = reflect("text_mesh.spv");
  expectMembers(j, "GpuGlyphlet",
                {{"vertexBase", offsetof(gpu::GpuGlyphlet, vertexBase)},
                 {"triangleBase", offsetof(gpu::GpuGlyphlet, triangleBase)},
                 {"vertexCount", offsetof(gpu::GpuGlyphlet, vertexCount)},
                 {"triangleCount", offsetof(gpu::GpuGlyphlet, triangleCount)}});
  expectMembers(j, "GpuRun",
                {{"transform", offsetof(gpu::GpuRun, transform)},
                 {"color", offsetof(gpu::GpuRun, color)},
                 {"clip", offsetof(gpu::GpuRun, clip)},
                 {"flags", offsetof(gpu::GpuRun, flags)},
                 {"depth", offsetof(gpu::GpuRun, depth)},
                 {"paint", offsetof(gpu::GpuRun, paint)},
                 {"blurSigma", offsetof(gpu::GpuRun, blurSigma)}});
  expectStride(j, "GlyphletRef", sizeof(gpu::GpuGlyphlet));
  expectStride(j, "RunRef", sizeof(gpu::GpuRun));
}

TEST(ShaderLayout, TaskShaderTablesAndPushConstantsMatchTheSharedHeader) {
  const auto j = reflect("text_task.spv");
  expectMembers(j, "GpuGlyphEntry",
                {{"firstGlyphlet", offsetof(gpu::GpuGlyphEntry, firstGlyphlet)},
                 {"glyphletCount", offsetof(gpu::GpuGlyphEntry, glyphletCount)},
                 {"invUnitsPerEm", offsetof(gpu::GpuGlyphEntry, invUnitsPerEm)},
                 {"firstGlyphletSize", offsetof(gpu::GpuGlyphEntry, firstGlyphletSize)},
                 {"bounds", offsetof(gpu::GpuGlyphEntry, bounds)},
                 {"firstBand", offsetof(gpu::GpuGlyphEntry, firstBand)},
                 {"bandCount", offsetof(gpu::GpuGlyphEntry, bandCount)},
                 {"bandScale", offsetof(gpu::GpuGlyphEntry, bandScale)},
                 {"grids", offsetof(gpu::GpuGlyphEntry, grids)}});
  expectMembers(j, "GpuCharacter",
                {{"pen", offsetof(gpu::GpuCharacter, pen)},
                 {"glyph", offsetof(gpu::GpuCharacter, glyph)},
                 {"run", offsetof(gpu::GpuCharacter, run)}});
  expectMembers(j, "TextPush",
                {{"characters", offsetof(gpu::TextPush, characters)},
                 {"runs", offsetof(gpu::TextPush, runs)},
                 {"entries", offsetof(gpu::TextPush, entries)},
                 {"glyphlets", offsetof(gpu::TextPush, glyphlets)},
                 {"vertices", offsetof(gpu::TextPush, vertices)},
                 {"triangles", offsetof(gpu::TextPush, triangles)},
                 {"bands", offsetof(gpu::TextPush, bands)},
                 {"curves", offsetof(gpu::TextPush, curves)},
                 {"paints", offsetof(gpu::TextPush, paints)},
                 {"paintStops", offsetof(gpu::TextPush, paintStops)},
                 {"characterCount", offsetof(gpu::TextPush, characterCount)},
                 {"taskGroupsX", offsetof(gpu::TextPush, taskGroupsX)},
                 {"viewport", offsetof(gpu::TextPush, viewport)}});
  expectStride(j, "EntryRef", sizeof(gpu::GpuGlyphEntry));
  expectStride(j, "CharacterRef", sizeof(gpu::GpuCharacter));
}

TEST(ShaderLayout, AnalyticTablesMatchTheSharedHeader) {
  const auto j = reflect("text_analytic_frag.spv");
  expectMembers(j, "GpuBand",
                {{"firstCurve", offsetof(gpu::GpuBand, firstCurve)},
                 {"curveCount", offsetof(gpu::GpuBand, curveCount)}});
  expectMembers(j, "GpuCurve",
                {{"a", offsetof(gpu::GpuCurve, a)},
                 {"c", offsetof(gpu::GpuCurve, c)},
                 {"b", offsetof(gpu::GpuCurve, b)},
                 {"firstBand", offsetof(gpu::GpuCurve, firstBand)},
                 {"pad0", offsetof(gpu::GpuCurve, pad0)}});
  expectStride(j, "BandRef", sizeof(gpu::GpuBand));
  expectStride(j, "CurveRef", sizeof(gpu::GpuCurve));
  expectStride(j, "EntryRef", sizeof(gpu::GpuGlyphEntry));
}

// The paint table (gradients) as the fragment shaders read it, in both anti-aliasing paths.
TEST(ShaderLayout, PaintTablesMatchTheSharedHeader) {
  for (const char* spv : {"text_frag.spv", "text_analytic_frag.spv"}) {
    SCOPED_TRACE(spv);
    const auto j = reflect(spv);
    expectMembers(j, "GpuPaint",
                  {{"mapX", offsetof(gpu::GpuPaint, mapX)},
                   {"mapY", offsetof(gpu::GpuPaint, mapY)},
                   {"focal", offsetof(gpu::GpuPaint, focal)},
                   {"under", offsetof(gpu::GpuPaint, under)},
                   {"over", offsetof(gpu::GpuPaint, over)},
                   {"kind", offsetof(gpu::GpuPaint, kind)},
                   {"spread", offsetof(gpu::GpuPaint, spread)},
                   {"firstStop", offsetof(gpu::GpuPaint, firstStop)},
                   {"stopCount", offsetof(gpu::GpuPaint, stopCount)}});
    expectMembers(j, "GpuPaintStop",
                  {{"color", offsetof(gpu::GpuPaintStop, color)},
                   {"offset", offsetof(gpu::GpuPaintStop, offset)},
                   {"pad0", offsetof(gpu::GpuPaintStop, pad0)},
                   {"pad1", offsetof(gpu::GpuPaintStop, pad1)},
                   {"pad2", offsetof(gpu::GpuPaintStop, pad2)}});
    expectStride(j, "PaintRef", sizeof(gpu::GpuPaint));
    expectStride(j, "PaintStopRef", sizeof(gpu::GpuPaintStop));
  }
}

}  // namespace
}  // namespace meshtext
