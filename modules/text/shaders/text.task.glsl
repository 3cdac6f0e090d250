// Text pipeline, task stage: one invocation per character (docs/DESIGN.md §2).
// Looks the glyph up, launches nothing for empty glyphs and for glyphs wholly outside the
// view or their run's clip rectangle, and groups the rest into mesh workgroups:
//  - a glyph of one glyphlet shares its workgroup with the next characters' one-glyphlet
//    glyphs while their vertices and triangles fit one workgroup's outputs (a Latin glyphlet
//    of DejaVu Sans has 27 vertices and 31 triangles on average, against the 64 / 124
//    every workgroup reserves): a "pack";
//  - a glyph of several glyphlets (CJK, large vector art) gets one workgroup per glyphlet;
//  - a glyph of a blurred run (soft shadow) is one quad, packed like a one-glyphlet glyph.
// Packs and many-glyphlet characters are the workgroup's segments, in character order (mesh
// output keeps task, mesh workgroup and primitive order, so characters keep theirs).
#version 460
#extension GL_EXT_mesh_shader : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#extension GL_GOOGLE_include_directive : require
#include "meshtext/gpu_types.h"
#include "text_common.glsl"

layout(local_size_x = MT_TASK_WORKGROUP_SIZE) in;
// false: every glyphlet in a workgroup of its own (meshtext-bench --pack off measures both).
layout(constant_id = 1) const bool kPack = true;
// Analytic anti-aliasing: every visible character is one quad of 4 vertices and 2 triangles
// (in the per-sample modes only those of blurred runs: blurQuad).
layout(constant_id = 3) const bool kAnalytic = false;

taskPayloadSharedEXT TextPayload payload;
shared uint counts[MT_TASK_WORKGROUP_SIZE];  // glyphlets launched per character (0: none)
shared uint sizes[MT_TASK_WORKGROUP_SIZE];   // the entry's firstGlyphletSize

void main() {
  uint group = gl_WorkGroupID.x + gl_WorkGroupID.y * pc.taskGroupsX;
  uint first = group * MT_TASK_WORKGROUP_SIZE;
  uint index = first + gl_LocalInvocationIndex;
  uint count = 0u, size = 0u;
  if (index < pc.characterCount) {
    GpuCharacter c = CharacterRef(pc.characters).c[index];
    GpuGlyphEntry e = EntryRef(pc.entries).e[c.glyph];
    GpuRun run = RunRef(pc.runs).r[c.run];
    if (e.glyphletCount != 0u && !culled(c, e, run)) {
      bool quad = kAnalytic || blurQuad(run, index);
      count = quad ? 1u : e.glyphletCount;
      size = quad ? (4u | (2u << 8)) : e.firstGlyphletSize;
    }
  }
  counts[gl_LocalInvocationIndex] = count;
  sizes[gl_LocalInvocationIndex] = size;
  barrier();
  // The segments, greedily in character order (expectedMeshWorkgroups in modules/reference/src/expected_counts.cpp
  // is the same walk on the CPU, for the tests' counts).
  if (gl_LocalInvocationIndex == 0u) {
    uint segments = 0u, total = 0u, packVertices = 0u, packTriangles = 0u;
    bool open = false;  // the last segment is a pack that may take more
    for (uint i = 0u; i < MT_TASK_WORKGROUP_SIZE; ++i) {
      uint n = counts[i];
      if (n == 0u) continue;
      uint v = bitfieldExtract(sizes[i], 0, 8), t = bitfieldExtract(sizes[i], 8, 8);
      if (kPack && n == 1u && open && packVertices + v <= MT_GLYPHLET_MAX_VERTICES &&
          packTriangles + t <= MT_GLYPHLET_MAX_TRIANGLES) {
        payload.segmentMask[segments - 1u] |= 1u << i;
        packVertices += v;
        packTriangles += t;
        continue;
      }
      payload.segmentStart[segments] = total;
      payload.segmentMask[segments] = 1u << i;
      ++segments;
      total += n;
      open = kPack && n == 1u;
      packVertices = v;
      packTriangles = t;
    }
    payload.segmentStart[segments] = total;
    payload.segments = segments;
    payload.firstCharacter = first;
  }
  barrier();
  // 32 characters of a few glyphlets each stay far below maxMeshWorkGroupCount[0] (65,535 on
  // the H100); a workgroup of very large glyphs spills into y.
  uint total = payload.segmentStart[payload.segments];
  uint width = min(total, 65535u);
  EmitMeshTasksEXT(width, width == 0u ? 0u : (total + width - 1u) / width, 1u);
}
