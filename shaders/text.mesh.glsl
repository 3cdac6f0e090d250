// Text pipeline, mesh stage: one workgroup per glyphlet (DESIGN.md §2). Finds its
// (character, glyphlet) by binary search in the task payload, places the glyphlet's vertices
// with the run transform, and emits triangles with their per-primitive type, colour and, for
// the emulated-barycentric path, the 2x3 matrix taking glyph-local position to (u,v).
#version 460
#extension GL_EXT_mesh_shader : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "text_common.glsl"

layout(local_size_x = MT_MESH_WORKGROUP_SIZE) in;
layout(triangles, max_vertices = MT_GLYPHLET_MAX_VERTICES, max_primitives = MT_GLYPHLET_MAX_TRIANGLES) out;

taskPayloadSharedEXT TextPayload payload;

// Outputs are kept few: an implementation reserves the declared maxima for every workgroup
// (lavapipe allocates and clears them per draw), and a per-primitive slot costs 124 entries
// where a per-vertex one costs 64. Colour and clip rectangle are the run's, the same on
// every vertex of a glyphlet, so they are flat per-vertex outputs (any provoking vertex
// gives the same value); the triangle type rides in U.w. Measured on lavapipe (Mesa 25.0.7,
// meshtext-bench): 5 per-primitive slots -> 2 took 1,000 characters from 62 to 16 ms GPU.
layout(location = 0) out vec2 outLocal[];  // glyph-local position, font units: (u,v) source
layout(location = 1) flat out vec4 outColor[];  // premultiplied linear RGBA of the run
layout(location = 2) flat out vec4 outClip[];   // pixels (x0, y0, x1, y1)
layout(location = 3) perprimitiveEXT out vec4 outU[];  // u = dot(xy, local) + z; w = float(type)
layout(location = 4) perprimitiveEXT out vec4 outV[];  // v = dot(xy, local) + z

void main() {
  uint meshIndex = gl_WorkGroupID.x + gl_WorkGroupID.y * gl_NumWorkGroups.x;
  if (meshIndex >= payload.prefix[MT_TASK_WORKGROUP_SIZE]) {  // padding of a 2D launch
    SetMeshOutputsEXT(0u, 0u);
    return;
  }
  // Largest i with prefix[i] <= meshIndex (characters launching nothing have empty ranges).
  uint lo = 0u, hi = MT_TASK_WORKGROUP_SIZE - 1u;
  while (lo < hi) {
    uint mid = (lo + hi + 1u) >> 1;
    if (payload.prefix[mid] <= meshIndex) lo = mid;
    else hi = mid - 1u;
  }
  GpuCharacter c = CharacterRef(pc.characters).c[payload.firstCharacter + lo];
  GpuGlyphEntry e = EntryRef(pc.entries).e[c.glyph];
  GpuGlyphlet g = GlyphletRef(pc.glyphlets).g[e.firstGlyphlet + meshIndex - payload.prefix[lo]];
  GpuRun run = RunRef(pc.runs).r[c.run];
  VertexRef verts = VertexRef(pc.vertices);

  SetMeshOutputsEXT(g.vertexCount, g.triangleCount);

  // The clip rectangle goes to the fragment shader, which tests it per sample. (Clip
  // distances would cut geometry instead, but on lavapipe (Mesa 25.0.7) we lost every fragment of a
  // mesh shader that wrote gl_ClipDistance, not investigated further.)
  vec4 clipRect = (run.flags & MT_RUN_CLIP) != 0u ? run.clip : vec4(-1e30, -1e30, 1e30, 1e30);
  for (uint i = gl_LocalInvocationIndex; i < g.vertexCount; i += MT_MESH_WORKGROUP_SIZE) {
    vec2 local = verts.v[g.vertexBase + i];
    vec4 p = run.transform * vec4(c.pen + local * e.invUnitsPerEm, 0.0, 1.0);
    if ((run.flags & MT_RUN_DEPTH_FROM_TRANSFORM) == 0u) p.z = run.depth * p.w;
    gl_MeshVerticesEXT[i].gl_Position = p;
    outLocal[i] = local;
    outColor[i] = run.color;
    outClip[i] = clipRect;
  }
  for (uint i = gl_LocalInvocationIndex; i < g.triangleCount; i += MT_MESH_WORKGROUP_SIZE) {
    uint w = TriangleRef(pc.triangles).t[g.triangleBase + i];
    uvec3 idx = uvec3(bitfieldExtract(w, 0, 8), bitfieldExtract(w, 8, 8), bitfieldExtract(w, 16, 8));
    uint type = bitfieldExtract(w, MT_TRI_TYPE_SHIFT, MT_TRI_TYPE_BITS);
    gl_PrimitiveTriangleIndicesEXT[i] = idx;
    vec4 U = vec4(0.0), V = vec4(0.0);
#ifndef MT_BARYCENTRIC
    if (type != MT_TRI_SOLID) {
      // Solve K [c-a, b-a] = [(1/2,0), (1,1)] for the 2x2 K; then (u,v) = K (p - a).
      vec2 a = verts.v[g.vertexBase + idx.x];
      vec2 e1 = verts.v[g.vertexBase + idx.y] - a;
      vec2 e2 = verts.v[g.vertexBase + idx.z] - a;
      float invDet = 1.0 / (e1.x * e2.y - e1.y * e2.x);
      mat2 K = mat2(0.5, 0.0, 1.0, 1.0) * (mat2(e2.y, -e1.y, -e2.x, e1.x) * invDet);
      vec2 ku = vec2(K[0][0], K[1][0]), kv = vec2(K[0][1], K[1][1]);
      U = vec4(ku, -dot(ku, a), 0.0);
      V = vec4(kv, -dot(kv, a), 0.0);
    }
#endif
    U.w = float(type);  // a small whole number: exact as a float (bits could be flushed as denormals)
    outU[i] = U;
    outV[i] = V;
  }
}
