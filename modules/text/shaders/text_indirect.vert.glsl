// The indirect renderer's vertex stage (docs/DESIGN.md §2 "Indirect renderer"): the mesh
// shader's work, one vertex at a time, pulled from the same glyph tables. One draw command per
// character (text_cull.comp.glsl), firstInstance = the character's index.
//  - Loop-Blinn (default): vertex gl_VertexIndex is corner gl_VertexIndex % 3 of triangle word
//    gl_VertexIndex / 3 (firstVertex = 3 x the glyph's first triangle), its local index read
//    from the word and its position from the glyphlet's vertices; curve triangles are (a, c, b),
//    so the corner gives the canonical (u,v) (0,0), (1/2,0), (1,1) (Loop & Blinn 2005, §4)
//    and the word the type, the same on all three corners (flat, from the provoking vertex).
//  - MT_ANALYTIC: six vertices, the two triangles of text.mesh.glsl's quad, corners moved out
//    by pixelReach; firstVertex / 6 is the neighbour bits of the culling pass.
//  - a blurred run's character without MT_ANALYTIC (soft shadows in the per-sample modes): the
//    same six vertices, its word of type MT_PRIM_BLUR_QUAD holding the character's index, as
//    text.mesh.glsl emits it.
// Outputs are text.mesh.glsl's with the per-primitive words flat per vertex, read by
// text.frag.glsl / text_analytic.frag.glsl compiled with MT_VERTEX_PATH.
#version 460
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#extension GL_GOOGLE_include_directive : require
#include "meshtext/gpu_types.h"
#include "text_common.glsl"

layout(location = 0) flat out vec4 outColor;  // premultiplied linear RGBA
layout(location = 1) flat out uint outWord;   // MT_PRIM_* fields
#include "analytic_quad.glsl"
#ifdef MT_ANALYTIC
layout(location = 2) out vec3 outLocal;           // (glyph-local position, font units; 1) / w
layout(location = 3) flat out uint outCharacter;  // MT_ANALYTIC_* fields
#else
// (canonical (u,v), 1) / w; text.frag.glsl declares it `sample` under SampleShading.
layout(location = 2) out vec3 outUV;
layout(location = 3) out vec3 outLocal;  // (glyph-local position, font units; 1) / w (gradient runs' paint)
#endif

// The glyphlet of `entry` whose triangle range holds triangle word t (ranges are consecutive).
uint glyphletOf(GpuGlyphEntry e, uint t) {
  GlyphletRef glyphlets = GlyphletRef(pc.glyphlets);
  uint lo = 0u, hi = e.glyphletCount - 1u;
  while (lo < hi) {
    uint mid = (lo + hi + 1u) >> 1;
    if (glyphlets.g[e.firstGlyphlet + mid].triangleBase <= t) lo = mid;
    else hi = mid - 1u;
  }
  return e.firstGlyphlet + lo;
}

void main() {
  uint index = uint(gl_InstanceIndex);
  GpuCharacter c = CharacterRef(pc.characters).c[index];
  GpuGlyphEntry e = EntryRef(pc.entries).e[c.glyph];
  GpuRun run = RunRef(pc.runs).r[c.run];
  outWord = ((run.flags & MT_RUN_CLIP) != 0u ? MT_PRIM_CLIP : 0u) | (run.paint != 0u ? MT_PRIM_PAINT : 0u) |
            (c.run << MT_PRIM_RUN_SHIFT);
  outColor = run.color;
  // A quad's corner (text.mesh.glsl's two triangles, quadTriangle): bit 0 right, bit 1 top.
  uint vertex = uint(gl_VertexIndex);
  uint quadCornerIndex = quadTriangle(0u, (vertex % 6u) / 3u)[vertex % 3u];
  vec4 place = vec4(c.pen, e.invUnitsPerEm, 0.0);
#ifdef MT_ANALYTIC
  vec2 local = quadCorner(run, place, e.bounds, quadCornerIndex);
  if (run.blurSigma > 0.0) outWord |= MT_PRIM_BLUR;
  outCharacter = index | ((vertex / 6u) << MT_ANALYTIC_NEIGHBOUR_SHIFT);
  // The same divide for every vertex of the quad (slicedPosition, text_common.glsl).
  bool divide = quadFrontOfEye(run, place, e.bounds);
#else
  vec2 local, uv = vec2(0.0);
  bool divide;  // the same for every vertex of the quad or glyph (slicedPosition, text_common.glsl)
  if (blurQuad(run, index)) {
    local = quadCorner(run, place, e.bounds, quadCornerIndex);
    outWord = (outWord & (MT_PRIM_CLIP | MT_PRIM_PAINT)) | MT_PRIM_BLUR_QUAD | (index << MT_PRIM_RUN_SHIFT);
    divide = quadFrontOfEye(run, place, e.bounds);
  } else {
    uint t = vertex / 3u, corner = vertex % 3u;
    uint w = TriangleRef(pc.triangles).t[t];
    GpuGlyphlet g = GlyphletRef(pc.glyphlets).g[e.glyphletCount == 1u ? e.firstGlyphlet : glyphletOf(e, t)];
    local = VertexRef(pc.vertices).v[g.vertexBase + bitfieldExtract(w, int(8u * corner), 8)];
    outWord |= bitfieldExtract(w, MT_TRI_TYPE_SHIFT, MT_TRI_TYPE_BITS);
    uv = corner == 0u ? vec2(0.0) : corner == 1u ? vec2(0.5, 0.0) : vec2(1.0);
    divide = frontOfEye(run.transform, vec3(c.pen, e.invUnitsPerEm), e.bounds);
  }
#endif
  float scale;
  gl_Position = slicedPosition(run, run.transform * vec4(c.pen + local * e.invUnitsPerEm, 0.0, 1.0), divide, scale);
  outLocal = vec3(local, 1.0) * scale;
#ifndef MT_ANALYTIC
  outUV = vec3(uv, 1.0) * scale;
#endif
}
