// Single-glyph preview pipeline (see text.h): mesh shader + f test, no task shader.
#include <cstdint>
#include <cstring>

// SPIR-V arrays written by glslang --vn (cmake/MeshtextShaders.cmake).

#include "glyph_preview_frag.h"
#include "glyph_preview_frag_bary.h"
#include "glyph_preview_mesh.h"
#include "meshtext/text.h"

namespace meshtext {

namespace {
struct PreviewPush {
  float transform[16];
  float color[4];
  VkDeviceAddress vertices, triangles, glyphlets;
};
static_assert(sizeof(PreviewPush) == 104);

Buffer uploadArray(const Context& ctx, const void* data, size_t bytes) {
  return createBufferWithData(ctx, data, bytes,
                              VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT);
}
}  // namespace

Expected<GlyphPreview> createGlyphPreview(const Context& ctx, const GlyphletMesh& glyph, const RenderTargetDesc& target,
                                          BarycentricPath path) {
  if (path == BarycentricPath::Extension && !ctx.features.barycentrics)
    return Error{std::string(ctx.properties.deviceName) + " has no VK_KHR_fragment_shader_barycentric"};
  GlyphPreview p;
  p.path = path;
  p.layout = createPipelineLayout(ctx, sizeof(PreviewPush), VK_SHADER_STAGE_MESH_BIT_EXT);
  PipelineDesc desc;
  desc.layout = p.layout;
  desc.colorFormat = target.colorFormat;
  desc.depthFormat = target.depthFormat;
  desc.samples = target.samples;
  desc.minSampleShading = 1.0f;  // f evaluated at every sample
  desc.blend = BlendMode::PremultipliedAlpha;
  const ShaderCode frag = path == BarycentricPath::Extension ? shaderCode(glyph_preview_frag_bary)
                                                             : shaderCode(glyph_preview_frag);
  p.pipeline = createMeshPipeline(ctx, desc, ShaderCode{}, shaderCode(glyph_preview_mesh), frag);
  p.vertices = uploadArray(ctx, glyph.vertices.data(), glyph.vertices.size() * sizeof(gpu::vec2));
  p.triangles = uploadArray(ctx, glyph.triangles.data(), glyph.triangles.size() * sizeof(uint32_t));
  p.glyphlets = uploadArray(ctx, glyph.glyphlets.data(), glyph.glyphlets.size() * sizeof(gpu::GpuGlyphlet));
  p.glyphletCount = uint32_t(glyph.glyphlets.size());
  return p;
}

void destroyGlyphPreview(const Context& ctx, GlyphPreview& p) {
  destroyBuffer(ctx, p.vertices);
  destroyBuffer(ctx, p.triangles);
  destroyBuffer(ctx, p.glyphlets);
  destroyPipeline(ctx, p.pipeline, p.layout);
  p = GlyphPreview{};
}

void recordGlyphPreview(const Context& ctx, VkCommandBuffer cmd, const GlyphPreview& p, const float transform[16],
                        const float color[4]) {
  PreviewPush push;
  std::memcpy(push.transform, transform, sizeof(push.transform));
  std::memcpy(push.color, color, sizeof(push.color));
  push.vertices = p.vertices.address;
  push.triangles = p.triangles.address;
  push.glyphlets = p.glyphlets.address;
  ctx.vk.CmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.pipeline);
  ctx.vk.CmdPushConstants(cmd, p.layout, VK_SHADER_STAGE_MESH_BIT_EXT, 0, sizeof(push), &push);
  ctx.vk.CmdDrawMeshTasksEXT(cmd, p.glyphletCount, 1, 1);
}

}  // namespace meshtext
