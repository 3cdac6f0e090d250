// Path (c): the vertex pipeline at its strongest, every character of a frame in one
// vkCmdDrawIndexedIndirect (see text.h). What the mesh path must beat without the excuse of
// per-draw CPU overhead: the GPU cost left is the vertex pipeline's own (indirect command
// fetch, per-character instance setup, vertex re-use within a glyph only).
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>

#include "gpu/pipeline_state.h"
#include "indirect_frag.h"
#include "indirect_frag_mask.h"
#include "indirect_vert.h"
#include "meshtext/text.h"

namespace meshtext {

Status setIndirectGlyph(IndirectTables& t, uint32_t index, const GlyphMesh& mesh, float invUnitsPerEm) {
  IndirectGlyph g;
  g.invUnitsPerEm = invUnitsPerEm;
  g.vertexOffset = int32_t(t.vertices.size());
  g.firstIndex = uint32_t(t.indices.size());
  size_t curveTriangles = 0;
  for (const MeshTriangle& tri : mesh.triangles) curveTriangles += tri.type != TriangleType::Solid;
  if (mesh.vertices.size() + 3 * curveTriangles > 65536)
    return Error{"glyph " + std::to_string(index) + " needs " +
                 std::to_string(mesh.vertices.size() + 3 * curveTriangles) +
                 " vertices, more than 16-bit indices reach"};
  // Solid triangles share the mesh's vertices; each curve triangle gets three of its own
  // carrying (0,0), (1/2,0), (1,1) at a, c, b and its type (the flat attribute comes from
  // the provoking = first vertex, so a vertex must never serve two types).
  for (const gpu::vec2& v : mesh.vertices) t.vertices.push_back({v.x, v.y, 0, 0, MT_TRI_SOLID});
  const float canon[3][2] = {{0, 0}, {0.5f, 0}, {1, 1}};
  for (const MeshTriangle& tri : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      if (tri.type == TriangleType::Solid) {
        t.indices.push_back(uint16_t(tri.v[k]));
      } else {
        const gpu::vec2 p = mesh.vertices[tri.v[k]];
        t.indices.push_back(uint16_t(int32_t(t.vertices.size()) - g.vertexOffset));
        t.vertices.push_back({p.x, p.y, canon[k][0], canon[k][1], uint32_t(tri.type)});
      }
    }
  }
  g.indexCount = uint32_t(t.indices.size()) - g.firstIndex;
  if (t.glyphs.size() <= index) t.glyphs.resize(index + 1);
  t.glyphs[index] = g;
  return Ok{};
}

Expected<IndirectRenderer> createIndirectRenderer(const Context& ctx, const TextPipelineDesc& requested,
                                                  const IndirectTables& tables) {
  // Auto: the per-sample mode of the device (the indirect path has no analytic mode).
  TextPipelineDesc desc = requested;
  if (desc.antiAliasing == AntiAliasing::Auto) desc.antiAliasing = defaultMsaaAntiAliasing(ctx);
  if (!ctx.features.multiDrawIndirect)
    return Error{std::string(ctx.properties.deviceName) + " lacks multiDrawIndirect or drawIndirectFirstInstance"};
  if (!(ctx.limits.colorSampleCounts & desc.samples))
    return Error{"MSAA " + std::to_string(desc.samples) + "x is not offered by " + ctx.properties.deviceName};
  if (desc.antiAliasing == AntiAliasing::Analytic)
    return Error{"analytic anti-aliasing is drawn by the mesh-shader text pipeline only, not the indirect renderer"};
  IndirectRenderer b;
  b.desc = desc;
  b.glyphs = tables.glyphs;
  b.maxDrawCount = std::max(1u, ctx.limits.maxDrawIndirectCount);
  b.layout = createPipelineLayout(ctx, sizeof(gpu::IndirectPush), VK_SHADER_STAGE_VERTEX_BIT);
  const PipelineDesc pd = detail::textPipelineState(desc, b.layout);
  VertexInput input;
  input.bindings = {{0, sizeof(IndirectVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  input.attributes = {{0, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(IndirectVertex, x)},
                      {1, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(IndirectVertex, u)},
                      {2, 0, VK_FORMAT_R32_UINT, offsetof(IndirectVertex, type)}};
  b.pipeline = createVertexPipeline(ctx, pd, input, shaderCode(indirect_vert),
                                    desc.antiAliasing == AntiAliasing::SampleMask ? shaderCode(indirect_frag_mask)
                                                                                  : shaderCode(indirect_frag));
  b.vertices = createBufferWithData(ctx, tables.vertices.data(), tables.vertices.size() * sizeof(IndirectVertex),
                                    VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
  b.indices = createBufferWithData(ctx, tables.indices.data(), tables.indices.size() * sizeof(uint16_t),
                                   VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  return b;
}

void destroyIndirectRenderer(const Context& ctx, IndirectRenderer& b) {
  destroyBuffer(ctx, b.vertices);
  destroyBuffer(ctx, b.indices);
  destroyPipeline(ctx, b.pipeline, b.layout);
  b = IndirectRenderer{};
}

IndirectFrame buildIndirectFrame(const Context& ctx, Frame& frame, const IndirectRenderer& b,
                                 std::span<const gpu::GpuCharacter> characters, std::span<const gpu::GpuRun> runs) {
  IndirectFrame f;
  if (characters.empty()) return f;
  const size_t n = characters.size();
  const UploadSlice cmds = allocateUpload(ctx, frame.upload, n * sizeof(VkDrawIndexedIndirectCommand), 16);
  const UploadSlice chars = allocateUpload(ctx, frame.upload, n * sizeof(gpu::GpuIndirectCharacter), 16);
  const UploadSlice runSlice = allocateUpload(ctx, frame.upload, std::max<size_t>(runs.size_bytes(), 16), 16);
  std::memcpy(runSlice.data, runs.data(), runs.size_bytes());
  // One pass, sequential writes only (the arena is write-combined on discrete GPUs).
  auto* out = static_cast<VkDrawIndexedIndirectCommand*>(cmds.data);
  auto* ch = static_cast<gpu::GpuIndirectCharacter*>(chars.data);
  const IndirectGlyph* glyphs = b.glyphs.data();
  uint32_t count = 0;
  for (size_t i = 0; i < n; ++i) {
    const gpu::GpuCharacter& c = characters[i];
    const IndirectGlyph& g = glyphs[c.glyph];
    ch[i] = {c.pen, g.invUnitsPerEm, c.run};
    if (!g.indexCount) continue;
    out[count++] = {g.indexCount, 1, g.firstIndex, g.vertexOffset, uint32_t(i)};
  }
  f.commands = cmds.buffer;
  f.commandsOffset = cmds.offset;
  f.drawCount = count;
  f.characters = chars.address;
  f.runs = runSlice.address;
  return f;
}

uint32_t recordIndirect(const Context& ctx, VkCommandBuffer cmd, const IndirectRenderer& b, const IndirectFrame& f) {
  if (!f.drawCount) return 0;
  const VulkanFunctions& vk = ctx.vk;
  vk.CmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, b.pipeline);
  const VkDeviceSize zero = 0;
  vk.CmdBindVertexBuffers(cmd, 0, 1, &b.vertices.buffer, &zero);
  vk.CmdBindIndexBuffer(cmd, b.indices.buffer, 0, VK_INDEX_TYPE_UINT16);
  gpu::IndirectPush push{f.characters, f.runs};
  vk.CmdPushConstants(cmd, b.layout, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(push), &push);
  uint32_t draws = 0;
  for (uint32_t first = 0; first < f.drawCount; first += b.maxDrawCount) {
    const uint32_t count = std::min(b.maxDrawCount, f.drawCount - first);
    vk.CmdDrawIndexedIndirect(cmd, f.commands,
                              f.commandsOffset + VkDeviceSize(first) * sizeof(VkDrawIndexedIndirectCommand), count,
                              sizeof(VkDrawIndexedIndirectCommand));
    draws++;
  }
  return draws;
}

}  // namespace meshtext
