// The GPU structs of shaders/shared.h as the compiled SPIR-V sees them: spirv-cross
// --reflect on the built shaders, offsets and strides compared with offsetof/sizeof.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>
#include <string>

#include "shared.h"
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

TEST(ShaderLayout, GlyphletStructMatchesSharedHeader) {
  const auto j = reflect("glyph_preview_mesh.spv");
  const nlohmann::json* t = findType(j, "GpuGlyphlet");
  ASSERT_NE(t, nullptr) << j.dump(1);
  EXPECT_EQ(memberOffset(*t, "vertexBase"), offsetof(gpu::GpuGlyphlet, vertexBase));
  EXPECT_EQ(memberOffset(*t, "triangleBase"), offsetof(gpu::GpuGlyphlet, triangleBase));
  EXPECT_EQ(memberOffset(*t, "vertexCount"), offsetof(gpu::GpuGlyphlet, vertexCount));
  EXPECT_EQ(memberOffset(*t, "triangleCount"), offsetof(gpu::GpuGlyphlet, triangleCount));
  // The array of glyphlets in the buffer reference block has the C++ stride.
  const nlohmann::json* block = findType(j, "GlyphletRef");
  ASSERT_NE(block, nullptr);
  EXPECT_EQ((*block)["members"][0]["array_stride"].get<uint32_t>(), sizeof(gpu::GpuGlyphlet));
}

TEST(ShaderLayout, PreviewPushConstantsMatch) {
  const auto j = reflect("glyph_preview_mesh.spv");
  const nlohmann::json* push = findType(j, "Push");
  ASSERT_NE(push, nullptr);
  EXPECT_EQ(memberOffset(*push, "transform"), 0u);
  EXPECT_EQ(memberOffset(*push, "color"), 64u);
  EXPECT_EQ(memberOffset(*push, "vertices"), 80u);
  EXPECT_EQ(memberOffset(*push, "triangles"), 88u);
  EXPECT_EQ(memberOffset(*push, "glyphlets"), 96u);
}

}  // namespace
}  // namespace meshtext
