// The classic vertex-pipeline baseline: Loop-Blinn with (u,v) as vertex attributes, three
// indexed draws per character (solid, convex, concave). See text.h.
#include <cstdint>
#include <cstring>

#include "baseline_frag.h"
#include "baseline_frag_mask.h"
#include "baseline_vert.h"
#include "baselines.h"
#include "gpu/pipeline_state.h"
#include "meshtext/renderer.h"

namespace meshtext {

namespace {
struct BaselinePush {
  float transform[16];  // run space (em) -> clip
  float color[4];       // premultiplied linear
  float pen[2];         // em
  float invUnitsPerEm;
  uint32_t type;   // MT_TRI_*
  float depth;     // the run's NDC depth slice
  uint32_t flags;  // the run's MT_RUN_* flags
};
static_assert(sizeof(BaselinePush) == 104);
}  // namespace

uint32_t appendBaselineGlyph(BaselineTables& t, const GlyphMesh& mesh, float invUnitsPerEm) {
  const uint32_t index = uint32_t(t.glyphs.size());
  setBaselineGlyph(t, index, mesh, invUnitsPerEm);
  return index;
}

void setBaselineGlyph(BaselineTables& t, uint32_t index, const GlyphMesh& mesh, float invUnitsPerEm) {
  BaselineGlyph g;
  g.invUnitsPerEm = invUnitsPerEm;
  g.firstVertex = uint32_t(t.vertices.size());
  // Solid triangles share their vertices (u,v unused); each curve triangle gets its own
  // three vertices carrying the canonical (0,0), (1/2,0), (1,1) at a, c, b.
  for (const gpu::vec2& v : mesh.vertices) t.vertices.push_back({v.x, v.y, 0, 0});
  const float canon[3][2] = {{0, 0}, {0.5f, 0}, {1, 1}};
  for (uint32_t type = 0; type < 3; ++type) {
    g.firstIndex[type] = uint32_t(t.indices.size());
    for (const MeshTriangle& tri : mesh.triangles) {
      if (uint32_t(tri.type) != type) continue;
      for (int k = 0; k < 3; ++k) {
        if (type == MT_TRI_SOLID) {
          t.indices.push_back(tri.v[k]);
        } else {
          const gpu::vec2 p = mesh.vertices[tri.v[k]];
          t.indices.push_back(uint32_t(t.vertices.size()) - g.firstVertex);
          t.vertices.push_back({p.x, p.y, canon[k][0], canon[k][1]});
        }
      }
    }
    g.indexCount[type] = uint32_t(t.indices.size()) - g.firstIndex[type];
  }
  if (t.glyphs.size() <= index) t.glyphs.resize(index + 1);
  t.glyphs[index] = g;
}

Expected<VertexBaseline> createVertexBaseline(const Context& ctx, const TextPipelineDesc& desc,
                                              const BaselineTables& tables) {
  if (!(ctx.limits.colorSampleCounts & desc.samples))
    return Error{"MSAA " + std::to_string(desc.samples) + "x is not offered by " + ctx.properties.deviceName};
  if (desc.antiAliasing == AntiAliasing::Analytic)
    return Error{"analytic anti-aliasing is drawn by the mesh-shader text pipeline only, not the vertex baseline"};
  VertexBaseline b;
  b.desc = desc;
  b.glyphs = tables.glyphs;
  b.layout = createPipelineLayout(ctx, sizeof(BaselinePush), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT);
  const PipelineDesc pd = detail::textPipelineState(desc, b.layout);
  VertexInput input;
  input.bindings = {{0, sizeof(BaselineVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  input.attributes = {{0, 0, VK_FORMAT_R32G32_SFLOAT, 0}, {1, 0, VK_FORMAT_R32G32_SFLOAT, 8}};
  b.pipeline = createVertexPipeline(ctx, pd, input, shaderCode(baseline_vert),
                                    desc.antiAliasing == AntiAliasing::SampleMask ? shaderCode(baseline_frag_mask)
                                                                                  : shaderCode(baseline_frag));
  const VkDeviceSize vbytes = tables.vertices.size() * sizeof(BaselineVertex);
  const VkDeviceSize ibytes = tables.indices.size() * sizeof(uint32_t);
  b.vertices = createBufferWithData(ctx, tables.vertices.data(), vbytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  b.indices = createBufferWithData(ctx, tables.indices.data(), ibytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  return b;
}

void destroyVertexBaseline(const Context& ctx, VertexBaseline& b) {
  destroyBuffer(ctx, b.vertices);
  destroyBuffer(ctx, b.indices);
  destroyPipeline(ctx, b.pipeline, b.layout);
  b = VertexBaseline{};
}

uint32_t recordVertexBaseline(const Context& ctx, VkCommandBuffer cmd, const VertexBaseline& b,
                              std::span<const gpu::GpuCharacter> characters, std::span<const gpu::GpuRun> runs) {
  const VulkanFunctions& vk = ctx.vk;
  vk.CmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, b.pipeline);
  vk.CmdBindIndexBuffer(cmd, b.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
  uint32_t draws = 0;
  BaselinePush push{};
  for (const gpu::GpuCharacter& c : characters) {
    const BaselineGlyph& g = b.glyphs[c.glyph];
    const gpu::GpuRun& run = runs[c.run];
    std::memcpy(push.transform, run.transform.m, sizeof(push.transform));
    std::memcpy(push.color, &run.color, sizeof(push.color));
    push.pen[0] = c.pen.x;
    push.pen[1] = c.pen.y;
    push.invUnitsPerEm = g.invUnitsPerEm;
    push.depth = run.depth;
    push.flags = run.flags;
    // The glyph's own vertex buffer: a binding at its offset, as a per-glyph buffer would be.
    const VkDeviceSize offset = VkDeviceSize(g.firstVertex) * sizeof(BaselineVertex);
    vk.CmdBindVertexBuffers(cmd, 0, 1, &b.vertices.buffer, &offset);
    for (uint32_t type = 0; type < 3; ++type) {
      if (!g.indexCount[type]) continue;
      push.type = type;
      vk.CmdPushConstants(cmd, b.layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(push),
                          &push);
      vk.CmdDrawIndexed(cmd, g.indexCount[type], 1, g.firstIndex[type], 0, 0);
      draws++;
    }
  }
  return draws;
}

}  // namespace meshtext
