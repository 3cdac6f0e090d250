// Text pipeline, mesh stage (docs/DESIGN.md §2): one workgroup per segment of the task payload —
// a pack of one-glyphlet characters, or one glyphlet of a many-glyphlet character. Finds its
// segment by binary search, places its glyphlets' vertices with their runs' transforms, and
// emits the triangles with a per-primitive word (type, clip flag, run) and, for the
// emulated-barycentric path, the 2x3 matrices taking glyph-local position to (u,v).
// MT_ANALYTIC (analytic anti-aliasing, docs/DESIGN.md §1): instead of its triangles, each
// character is one quad, its bounds widened by a pixel in screen space, whose fragments
// integrate the glyph's coverage (text_analytic.frag.glsl).
// Without it (the per-sample modes) a character of a blurred run (soft shadow) is the same quad,
// its per-primitive word of type MT_PRIM_BLUR_QUAD holding the character's index, and
// text.frag.glsl computes its blurred coverage; every other character is its triangles.
#version 460
#extension GL_EXT_mesh_shader : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#extension GL_GOOGLE_include_directive : require
#include "meshtext/gpu_types.h"
#include "text_common.glsl"

#if MT_MESH_WORKGROUP_SIZE < MT_TASK_WORKGROUP_SIZE
#error "one mesh invocation per character of the task workgroup loads the segment's items"
#endif
layout(local_size_x = MT_MESH_WORKGROUP_SIZE) in;
#ifdef MT_ANALYTIC
// 4 vertices and 2 triangles a character: 16 a workgroup (the task shader packs by 4 / 2).
layout(triangles, max_vertices = MT_GLYPHLET_MAX_VERTICES, max_primitives = MT_GLYPHLET_MAX_VERTICES / 2) out;
#else
layout(triangles, max_vertices = MT_GLYPHLET_MAX_VERTICES, max_primitives = MT_GLYPHLET_MAX_TRIANGLES) out;
#endif

taskPayloadSharedEXT TextPayload payload;

// Outputs are kept few: an implementation reserves the declared maxima for every workgroup
// (lavapipe allocates and clears them per draw; NVIDIA fits fewer workgroups on chip), and a
// per-primitive slot costs 124 entries where a per-vertex one costs 64. The run's colour is
// the same on every vertex of a glyphlet: a flat per-vertex output (any provoking vertex
// gives the same value). The clip rectangle, rarely used, is read by the fragment shader from
// the run table, by the run index in the per-primitive word. The barycentric path needs
// nothing else but the glyph-local position (gradient runs evaluate their paint there); the
// emulated one adds the (u,v) matrix.
layout(location = 0) flat out vec4 outColor[];                  // premultiplied linear RGBA
layout(location = 1) perprimitiveEXT flat out uint outWord[];   // MT_PRIM_* fields
#if defined(MT_ANALYTIC)
layout(location = 2) out vec3 outLocal[];  // (glyph-local position, font units; 1) / w (slicedPosition)
layout(location = 3) perprimitiveEXT flat out uint outCharacter[];   // index into the frame's characters
#else
// Glyph-local position, font units: the emulated (u,v) and the paint of gradient runs; as
// (local, 1) / w where the vertex was divided by w (slicedPosition).
layout(location = 2) out vec3 outLocal[];
#ifndef MT_BARYCENTRIC
layout(location = 3) perprimitiveEXT out vec3 outU[];           // u = dot(xy, local) + z
layout(location = 4) perprimitiveEXT out vec3 outV[];           // v = dot(xy, local) + z
#endif
#endif

// The segment's glyphlets ("items", at most one per character of the task workgroup), in
// character order, and the exclusive prefix sums of their vertex and triangle counts.
shared uint itemVertexStart[MT_TASK_WORKGROUP_SIZE + 1];
shared uint itemTriangleStart[MT_TASK_WORKGROUP_SIZE + 1];
shared uint itemVertexBase[MT_TASK_WORKGROUP_SIZE];
shared uint itemTriangleBase[MT_TASK_WORKGROUP_SIZE];
shared uint itemRun[MT_TASK_WORKGROUP_SIZE];
shared uint itemWord[MT_TASK_WORKGROUP_SIZE];  // the per-primitive word without the type
shared vec4 itemPlacement[MT_TASK_WORKGROUP_SIZE];  // pen.xy, invUnitsPerEm
shared vec4 itemBounds[MT_TASK_WORKGROUP_SIZE];     // the glyph's bounds, font units (quads)
#ifdef MT_ANALYTIC
shared uint itemCharacter[MT_TASK_WORKGROUP_SIZE];  // MT_ANALYTIC_* fields
#endif

#include "analytic_quad.glsl"

// Largest item k in [0, n) with start[k] <= i.
#define FIND_ITEM(start, i, n, k)          \
  {                                        \
    uint lo_ = 0u, hi_ = (n) - 1u;         \
    while (lo_ < hi_) {                    \
      uint mid_ = (lo_ + hi_ + 1u) >> 1;   \
      if (start[mid_] <= (i)) lo_ = mid_;  \
      else hi_ = mid_ - 1u;                \
    }                                      \
    k = lo_;                               \
  }

void main() {
  uint meshIndex = gl_WorkGroupID.x + gl_WorkGroupID.y * gl_NumWorkGroups.x;
  uint segments = payload.segments;
  if (meshIndex >= payload.segmentStart[segments]) {  // padding of a 2D launch
    SetMeshOutputsEXT(0u, 0u);
    return;
  }
  uint s;
  FIND_ITEM(payload.segmentStart, meshIndex, segments, s)
  uint mask = payload.segmentMask[s];
  uint glyphletInGlyph = meshIndex - payload.segmentStart[s];  // 0 for a pack
  uint items = bitCount(mask);

  // Invocation i loads character i of the task workgroup if the segment holds it.
  uint lane = gl_LocalInvocationIndex;
  if (lane < MT_TASK_WORKGROUP_SIZE && ((mask >> lane) & 1u) != 0u) {
    uint k = bitCount(mask & ((1u << lane) - 1u));
    GpuCharacter c = CharacterRef(pc.characters).c[payload.firstCharacter + lane];
    GpuGlyphEntry e = EntryRef(pc.entries).e[c.glyph];
    GpuRun run = RunRef(pc.runs).r[c.run];
    uint index = payload.firstCharacter + lane;
    bool clipped = (run.flags & MT_RUN_CLIP) != 0u;
    bool painted = run.paint != 0u;
    itemWord[k] = (clipped ? MT_PRIM_CLIP : 0u) | (painted ? MT_PRIM_PAINT : 0u) | (c.run << MT_PRIM_RUN_SHIFT);
#ifdef MT_ANALYTIC
    const bool quad = true;
    itemCharacter[k] = index | (reachingNeighbours(index, c, e) << MT_ANALYTIC_NEIGHBOUR_SHIFT);
    if (run.blurSigma > 0.0) itemWord[k] |= MT_PRIM_BLUR;
#else
    const bool quad = blurQuad(run, index);  // as the task shader decided
    if (quad) itemWord[k] = (itemWord[k] & (MT_PRIM_CLIP | MT_PRIM_PAINT)) | MT_PRIM_BLUR_QUAD | (index << MT_PRIM_RUN_SHIFT);
#endif
    if (quad) {
      itemVertexStart[k + 1u] = 4u;
      itemTriangleStart[k + 1u] = 2u;
      itemBounds[k] = e.bounds;
    } else {
      GpuGlyphlet g = GlyphletRef(pc.glyphlets).g[e.firstGlyphlet + glyphletInGlyph];
      itemVertexStart[k + 1u] = g.vertexCount;  // counts first; summed below
      itemTriangleStart[k + 1u] = g.triangleCount;
      itemVertexBase[k] = g.vertexBase;
      itemTriangleBase[k] = g.triangleBase;
    }
    itemRun[k] = c.run;
    // w: 1 where the glyph's vertices are divided through by w here (slicedPosition).
#if defined(MT_BARYCENTRIC)
    // Triangles keep w: gl_BaryCoordEXT is perspective-correct by the vertices' own w. A
    // blurred quad reads only the local position.
    bool divide = quad && quadFrontOfEye(run, vec4(c.pen, e.invUnitsPerEm, 0.0), e.bounds);
#else
    bool divide = quad ? quadFrontOfEye(run, vec4(c.pen, e.invUnitsPerEm, 0.0), e.bounds)
                       : frontOfEye(run.transform, vec3(c.pen, e.invUnitsPerEm), e.bounds);
#endif
    itemPlacement[k] = vec4(c.pen, e.invUnitsPerEm, divide ? 1.0 : 0.0);
  }
  barrier();
  if (lane == 0u) {
    uint v = 0u, t = 0u;
    for (uint k = 0u; k < items; ++k) {
      v += itemVertexStart[k + 1u];
      t += itemTriangleStart[k + 1u];
      itemVertexStart[k + 1u] = v;
      itemTriangleStart[k + 1u] = t;
    }
    itemVertexStart[0] = 0u;
    itemTriangleStart[0] = 0u;
  }
  barrier();
  uint vertexCount = itemVertexStart[items], triangleCount = itemTriangleStart[items];
  SetMeshOutputsEXT(vertexCount, triangleCount);
  RunRef runs = RunRef(pc.runs);
#ifdef MT_ANALYTIC
  for (uint i = lane; i < vertexCount; i += MT_MESH_WORKGROUP_SIZE) {
    // Corner i & 3 of character i / 4's quad: bit 0 right, bit 1 top.
    uint k = i >> 2u;
    vec4 place = itemPlacement[k];
    GpuRun run = runs.r[itemRun[k]];
    vec2 local = quadCorner(run, place, itemBounds[k], i & 3u);
    float scale;
    gl_MeshVerticesEXT[i].gl_Position =
        slicedPosition(run, run.transform * vec4(place.xy + local * place.z, 0.0, 1.0), place.w != 0.0, scale);
    outColor[i] = run.color;
    outLocal[i] = vec3(local, 1.0) * scale;
  }
  for (uint i = lane; i < triangleCount; i += MT_MESH_WORKGROUP_SIZE) {
    uint k = i >> 1u;
    gl_PrimitiveTriangleIndicesEXT[i] = quadTriangle(4u * k, i & 1u);
    outWord[i] = itemWord[k];
    outCharacter[i] = itemCharacter[k];
  }
#else
  VertexRef verts = VertexRef(pc.vertices);

  for (uint i = lane; i < vertexCount; i += MT_MESH_WORKGROUP_SIZE) {
    uint k;
    FIND_ITEM(itemVertexStart, i, items, k)
    vec4 place = itemPlacement[k];
    GpuRun run = runs.r[itemRun[k]];
    vec2 local = (itemWord[k] & 3u) == MT_PRIM_BLUR_QUAD ? quadCorner(run, place, itemBounds[k], i - itemVertexStart[k])
                                                         : verts.v[itemVertexBase[k] + i - itemVertexStart[k]];
    float scale;
    gl_MeshVerticesEXT[i].gl_Position =
        slicedPosition(run, run.transform * vec4(place.xy + local * place.z, 0.0, 1.0), place.w != 0.0, scale);
    outColor[i] = run.color;
    outLocal[i] = vec3(local, 1.0) * scale;
  }
  for (uint i = lane; i < triangleCount; i += MT_MESH_WORKGROUP_SIZE) {
    uint k;
    FIND_ITEM(itemTriangleStart, i, items, k)
    if ((itemWord[k] & 3u) == MT_PRIM_BLUR_QUAD) {  // no (u,v): text.frag.glsl reads neither
      gl_PrimitiveTriangleIndicesEXT[i] = quadTriangle(itemVertexStart[k], i - itemTriangleStart[k]);
      outWord[i] = itemWord[k];
#ifndef MT_BARYCENTRIC
      outU[i] = vec3(0.0);
      outV[i] = vec3(0.0);
#endif
      continue;
    }
    uint w = TriangleRef(pc.triangles).t[itemTriangleBase[k] + i - itemTriangleStart[k]];
    uvec3 idx = uvec3(bitfieldExtract(w, 0, 8), bitfieldExtract(w, 8, 8), bitfieldExtract(w, 16, 8));
    uint type = bitfieldExtract(w, MT_TRI_TYPE_SHIFT, MT_TRI_TYPE_BITS);
    gl_PrimitiveTriangleIndicesEXT[i] = idx + itemVertexStart[k];
    outWord[i] = type | itemWord[k];
#ifndef MT_BARYCENTRIC
    vec3 U = vec3(0.0), V = vec3(0.0);
    if (type != MT_TRI_SOLID) {
      // Solve K [c-a, b-a] = [(1/2,0), (1,1)] for the 2x2 K; then (u,v) = K (p - a).
      uint base = itemVertexBase[k];
      vec2 a = verts.v[base + idx.x];
      vec2 e1 = verts.v[base + idx.y] - a;
      vec2 e2 = verts.v[base + idx.z] - a;
      float invDet = 1.0 / (e1.x * e2.y - e1.y * e2.x);
      mat2 K = mat2(0.5, 0.0, 1.0, 1.0) * (mat2(e2.y, -e1.y, -e2.x, e1.x) * invDet);
      vec2 ku = vec2(K[0][0], K[1][0]), kv = vec2(K[0][1], K[1][1]);
      U = vec3(ku, -dot(ku, a));
      V = vec3(kv, -dot(kv, a));
    }
    outU[i] = U;
    outV[i] = V;
#endif
  }
#endif
}
