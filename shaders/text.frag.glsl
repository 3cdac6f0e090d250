// Text pipeline, fragment stage: the Loop-Blinn test f = u^2 - v (DESIGN.md §1), in one of
// two anti-aliasing modes chosen at pipeline creation:
//  - sample-rate shading (default): the pipeline runs this shader per sample
//    (minSampleShading = 1) and the interpolated input is declared `sample` (lavapipe only
//    evaluates per sample then);
//  - MT_SAMPLE_MASK: one invocation per pixel evaluates f at each sample position from (u,v)
//    and its screen-space derivatives (taken before any discard) and writes gl_SampleMask.
// MT_BARYCENTRIC takes (u,v) from VK_KHR_fragment_shader_barycentric instead of the
// per-primitive matrix; both paths share the vertices and must give the same image.
#version 460
#extension GL_EXT_mesh_shader : require
#extension GL_GOOGLE_include_directive : require
#ifdef MT_BARYCENTRIC
#extension GL_EXT_fragment_shader_barycentric : require
#endif
#include "shared.h"
#include "curve_test.glsl"

#ifndef MT_BARYCENTRIC
#ifdef MT_SAMPLE_MASK
layout(location = 0) in vec2 inLocal;
#else
layout(location = 0) sample in vec2 inLocal;
#endif
#endif
// Layout of text.mesh.glsl's outputs (why colour and clip are per-vertex: see there).
layout(location = 1) flat in vec4 inColor;
layout(location = 2) flat in vec4 inClip;  // pixels; x0 < -1e29: no clip
layout(location = 3) perprimitiveEXT flat in vec4 inU;  // w: the triangle type
layout(location = 4) perprimitiveEXT flat in vec4 inV;

layout(location = 0) out vec4 outColor;

#ifdef MT_SAMPLE_MASK
// Sample count of the target (1, 2, 4 or 8); positions are the spec's standard locations.
layout(constant_id = 0) const uint kSamples = 4u;
const vec2 kStd2[2] = vec2[](vec2(0.75, 0.75), vec2(0.25, 0.25));
const vec2 kStd4[4] = vec2[](vec2(0.375, 0.125), vec2(0.875, 0.375), vec2(0.125, 0.625), vec2(0.625, 0.875));
const vec2 kStd8[8] = vec2[](vec2(0.5625, 0.3125), vec2(0.4375, 0.6875), vec2(0.8125, 0.5625), vec2(0.3125, 0.1875),
                             vec2(0.1875, 0.8125), vec2(0.0625, 0.4375), vec2(0.6875, 0.9375), vec2(0.9375, 0.0625));
vec2 sampleOffset(uint i) {
  vec2 p = kSamples == 8u ? kStd8[i] : kSamples == 4u ? kStd4[i] : kSamples == 2u ? kStd2[i] : vec2(0.5);
  return p - vec2(0.5);  // from the pixel centre, where (u,v) is interpolated
}
#endif

bool insideClip(vec2 p) { return all(greaterThanEqual(p, inClip.xy)) && all(lessThan(p, inClip.zw)); }

vec2 interpolatedUV() {
#ifdef MT_BARYCENTRIC
  return uvFromBarycentrics(gl_BaryCoordEXT);
#else
  return vec2(dot(inU.xy, inLocal) + inU.z, dot(inV.xy, inLocal) + inV.z);
#endif
}

void main() {
  const uint inType = uint(inU.w);
  vec2 uv = interpolatedUV();
#ifdef MT_SAMPLE_MASK
  vec2 dx = dFdx(uv), dy = dFdy(uv);  // before any discard: helpers still run here
  // gl_SampleMask is written on every path: an invocation that leaves a statically written
  // gl_SampleMask unwritten has an undefined mask.
  gl_SampleMask[0] = gl_SampleMaskIn[0];
  if (inType != MT_TRI_SOLID || inClip.x > -1e29) {
    uint mask = 0u;
    for (uint i = 0u; i < kSamples; ++i) {
      vec2 o = sampleOffset(i);
      if (curveKeeps(inType, uv + dx * o.x + dy * o.y) && insideClip(gl_FragCoord.xy + o)) mask |= 1u << i;
    }
    mask &= uint(gl_SampleMaskIn[0]);
    if (mask == 0u) discard;
    gl_SampleMask[0] = int(mask);
  }
#else
  // Per-sample invocation: gl_FragCoord is this invocation's sample position.
#ifdef MT_BARYCENTRIC
  uv = uvAtThisSample(uv);
#endif
  if (!curveKeeps(inType, uv) || !insideClip(gl_FragCoord.xy)) discard;
#endif
  outColor = inColor;
}
