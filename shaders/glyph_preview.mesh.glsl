// Single-glyph preview: one mesh workgroup per glyphlet of one glyph (no task shader).
// Emits the per-primitive triangle type and, for the emulated-barycentric path, the
// per-primitive 2x3 matrix that maps glyph-local position to (u,v) (DESIGN.md §1).
#version 460
#extension GL_EXT_mesh_shader : require
#extension GL_EXT_buffer_reference : require
#extension GL_GOOGLE_include_directive : require
#include "shared.h"

layout(local_size_x = MT_MESH_WORKGROUP_SIZE) in;
layout(triangles, max_vertices = MT_GLYPHLET_MAX_VERTICES, max_primitives = MT_GLYPHLET_MAX_TRIANGLES) out;

layout(buffer_reference, std430, buffer_reference_align = 8) readonly buffer VertexRef { vec2 v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer TriangleRef { uint t[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer GlyphletRef { GpuGlyphlet g[]; };

layout(push_constant) uniform Push {
  mat4 transform;  // font units -> clip space
  vec4 color;      // premultiplied linear RGBA
  VertexRef vertices;
  TriangleRef triangles;
  GlyphletRef glyphlets;
} pc;

layout(location = 0) out vec2 outLocal[];                         // glyph-local, font units
layout(location = 1) perprimitiveEXT out uint outType[];
layout(location = 2) perprimitiveEXT out vec4 outU[];             // u = dot(xy, p) + z
layout(location = 3) perprimitiveEXT out vec4 outV[];             // v = dot(xy, p) + z
layout(location = 4) perprimitiveEXT out vec4 outColor[];

void main() {
  GpuGlyphlet g = pc.glyphlets.g[gl_WorkGroupID.x];
  SetMeshOutputsEXT(g.vertexCount, g.triangleCount);
  for (uint i = gl_LocalInvocationIndex; i < g.vertexCount; i += MT_MESH_WORKGROUP_SIZE) {
    vec2 p = pc.vertices.v[g.vertexBase + i];
    gl_MeshVerticesEXT[i].gl_Position = pc.transform * vec4(p, 0.0, 1.0);
    outLocal[i] = p;
  }
  for (uint i = gl_LocalInvocationIndex; i < g.triangleCount; i += MT_MESH_WORKGROUP_SIZE) {
    uint w = pc.triangles.t[g.triangleBase + i];
    uvec3 idx = uvec3(bitfieldExtract(w, 0, 8), bitfieldExtract(w, 8, 8), bitfieldExtract(w, 16, 8));
    uint type = bitfieldExtract(w, MT_TRI_TYPE_SHIFT, MT_TRI_TYPE_BITS);
    gl_PrimitiveTriangleIndicesEXT[i] = idx;
    outType[i] = type;
    outColor[i] = pc.color;
    vec4 U = vec4(0.0), V = vec4(0.0);
    if (type != MT_TRI_SOLID) {
      // Solve K [c-a, b-a] = [(1/2,0), (1,1)] for the 2x2 K, then (u,v) = K (p - a).
      vec2 a = pc.vertices.v[g.vertexBase + idx.x];
      vec2 e1 = pc.vertices.v[g.vertexBase + idx.y] - a;
      vec2 e2 = pc.vertices.v[g.vertexBase + idx.z] - a;
      float invDet = 1.0 / (e1.x * e2.y - e1.y * e2.x);
      mat2 inv = mat2(e2.y, -e1.y, -e2.x, e1.x) * invDet;  // columns
      mat2 K = mat2(0.5, 0.0, 1.0, 1.0) * inv;
      vec2 ku = vec2(K[0][0], K[1][0]), kv = vec2(K[0][1], K[1][1]);
      U = vec4(ku, -dot(ku, a), 0.0);
      V = vec4(kv, -dot(kv, a), 0.0);
    }
    outU[i] = U;
    outV[i] = V;
  }
}
