// The indirect renderer's culling pass (docs/DESIGN.md §2 "Indirect renderer"): the task
// shader's work for the vertex pipeline, recorded before the rendering pass. Three dispatches,
// chosen by MT_CULL_STEP:
//   0  one invocation per character: the task shader's tests (an empty glyph, or its bounds
//      wholly outside the view or the run's clip rectangle: culled() of text_common.glsl), one
//      GpuDrawCommand per character into `commands` (instanceCount 0 when culled), and the
//      number drawn per workgroup into groupCounts;
//   1  one workgroup: groupCounts becomes its exclusive prefix sum, the total the draw count;
//   2  one invocation per character: each drawn command copied to `compacted` at its
//      workgroup's offset plus its rank within the workgroup.
// The compaction keeps character order, which is draw order: translucent runs and depth slices
// need it as the mesh path's task, mesh workgroup, primitive order gives it (an atomic counter
// would not). Devices without drawIndirectCount draw `commands` (step 0 only).
#version 460
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#extension GL_GOOGLE_include_directive : require
#include "meshtext/gpu_types.h"
#define MT_PUSH_TYPE CullPush
#include "text_common.glsl"
#include "analytic_quad.glsl"

layout(local_size_x = MT_CULL_WORKGROUP_SIZE) in;
// Analytic anti-aliasing: a visible character is one quad (6 vertices), its neighbour bits in
// firstVertex.
layout(constant_id = 3) const bool kAnalytic = false;

layout(buffer_reference, std430, buffer_reference_align = 16) buffer CommandRef { GpuDrawCommand d[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) buffer CountRef { uint n[]; };

shared uint scan[MT_CULL_WORKGROUP_SIZE];

// Inclusive prefix sum of `value` over the workgroup (Hillis-Steele in shared memory).
uint workgroupInclusiveSum(uint value) {
  uint lane = gl_LocalInvocationIndex;
  scan[lane] = value;
  barrier();
  for (uint offset = 1u; offset < MT_CULL_WORKGROUP_SIZE; offset <<= 1) {
    uint add = lane >= offset ? scan[lane - offset] : 0u;
    barrier();
    scan[lane] += add;
    barrier();
  }
  return scan[lane];
}

// The command that draws character `index`, instanceCount 0 when nothing of it is drawn.
GpuDrawCommand characterCommand(uint index) {
  GpuDrawCommand d = GpuDrawCommand(0u, 0u, 0u, index);
  GpuCharacter c = CharacterRef(pc.characters).c[index];
  GpuGlyphEntry e = EntryRef(pc.entries).e[c.glyph];
  GpuRun run = RunRef(pc.runs).r[c.run];
  if (e.glyphletCount == 0u || culled(c, e, run)) return d;
  d.instanceCount = 1u;
  if (kAnalytic || blurQuad(run, index)) {  // a blurred run's glyph is a quad in every mode
    d.vertexCount = 6u;
    d.firstVertex = kAnalytic ? 6u * reachingNeighbours(index, c, e) : 0u;
    return d;
  }
  // A glyph's glyphlets have consecutive triangle ranges (glyph_tables.cpp appends them in order).
  GlyphletRef glyphlets = GlyphletRef(pc.glyphlets);
  GpuGlyphlet first = glyphlets.g[e.firstGlyphlet];
  GpuGlyphlet last = glyphlets.g[e.firstGlyphlet + e.glyphletCount - 1u];
  d.firstVertex = 3u * first.triangleBase;
  d.vertexCount = 3u * (last.triangleBase + last.triangleCount - first.triangleBase);
  return d;
}

void main() {
  uint group = gl_WorkGroupID.x + gl_WorkGroupID.y * pc.groupsX;
  uint index = group * MT_CULL_WORKGROUP_SIZE + gl_LocalInvocationIndex;
  CommandRef commands = CommandRef(pc.commands);
  CountRef groupCounts = CountRef(pc.groupCounts);
#if MT_CULL_STEP != 1
  // Padding workgroups of a 2D dispatch (the whole workgroup leaves: no barrier is split).
  if (group * MT_CULL_WORKGROUP_SIZE >= pc.characterCount) return;
#endif
#if MT_CULL_STEP == 0
  uint drawn = 0u;
  if (index < pc.characterCount) {
    GpuDrawCommand d = characterCommand(index);
    commands.d[index] = d;
    drawn = d.instanceCount;
  }
  uint total = workgroupInclusiveSum(drawn);
  if (gl_LocalInvocationIndex == MT_CULL_WORKGROUP_SIZE - 1u) groupCounts.n[group] = total;
#elif MT_CULL_STEP == 1
  // Each invocation scans a contiguous stretch of the workgroups' counts.
  uint groups = (pc.characterCount + MT_CULL_WORKGROUP_SIZE - 1u) / MT_CULL_WORKGROUP_SIZE;
  uint per = (groups + MT_CULL_WORKGROUP_SIZE - 1u) / MT_CULL_WORKGROUP_SIZE;
  uint begin = min(gl_LocalInvocationIndex * per, groups), end = min(begin + per, groups);
  uint sum = 0u;
  for (uint g = begin; g < end; ++g) sum += groupCounts.n[g];
  uint offset = workgroupInclusiveSum(sum) - sum;
  for (uint g = begin; g < end; ++g) {
    uint n = groupCounts.n[g];
    groupCounts.n[g] = offset;
    offset += n;
  }
  if (gl_LocalInvocationIndex == MT_CULL_WORKGROUP_SIZE - 1u) CountRef(pc.drawCount).n[0] = offset;
#else
  GpuDrawCommand d = GpuDrawCommand(0u, 0u, 0u, 0u);
  if (index < pc.characterCount) d = commands.d[index];
  uint rank = workgroupInclusiveSum(d.instanceCount) - d.instanceCount;
  if (d.instanceCount != 0u) CommandRef(pc.compacted).d[groupCounts.n[group] + rank] = d;
#endif
}
