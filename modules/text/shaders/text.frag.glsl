// Text pipeline, fragment stage: the Loop-Blinn test f = u^2 - v (docs/DESIGN.md §1) in either
// anti-aliasing mode (curve_test.glsl), and the run's clip rectangle per sample.
// MT_BARYCENTRIC takes (u,v) from VK_KHR_fragment_shader_barycentric instead of the
// per-primitive matrix; both paths share the vertices and must give the same image.
// MT_VERTEX_PATH: after the indirect renderer's vertex shader (text_indirect.vert.glsl), whose
// (u,v) is interpolated from the corners and whose per-primitive word is a flat vertex output.
#version 460
#ifdef MT_VERTEX_PATH
#define MT_PER_PRIMITIVE
#else
#extension GL_EXT_mesh_shader : require
#define MT_PER_PRIMITIVE perprimitiveEXT
#endif
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#extension GL_GOOGLE_include_directive : require
#ifdef MT_BARYCENTRIC
#extension GL_EXT_fragment_shader_barycentric : require
#endif
#include "meshtext/gpu_types.h"
#include "text_common.glsl"
#include "curve_test.glsl"
#include "paint.glsl"

// Layout of text.mesh.glsl's outputs (why so few: see there).
layout(location = 0) flat in vec4 inColor;
layout(location = 1) MT_PER_PRIMITIVE flat in uint inWord;  // MT_PRIM_* fields
#if defined(MT_VERTEX_PATH)
layout(location = 2) MT_SAMPLE_INPUT in vec3 inUV;  // (canonical (u,v), 1) / w (slicedPosition)
layout(location = 3) MT_SAMPLE_INPUT in vec3 inLocal;  // (glyph-local, font units; 1) / w (paint)
#else
layout(location = 2) MT_SAMPLE_INPUT in vec3 inLocal;  // (glyph-local, font units; 1) / w ((u,v), paint)
#ifndef MT_BARYCENTRIC
layout(location = 3) perprimitiveEXT flat in vec3 inU;
layout(location = 4) perprimitiveEXT flat in vec3 inV;
#endif
#endif

layout(location = 0) out vec4 outColor;

// The glyph-local position (font units): the vertex stage divided the vertex by w where it could
// (slicedPosition), and the attribute with it.
vec2 localPosition() { return inLocal.xy / inLocal.z; }

vec2 interpolatedUV() {
#if defined(MT_VERTEX_PATH)
  return inUV.xy / inUV.z;
#elif defined(MT_BARYCENTRIC)
  return uvFromBarycentrics(gl_BaryCoordEXT);
#else
  vec2 local = localPosition();
  return vec2(dot(inU.xy, local) + inU.z, dot(inV.xy, local) + inV.z);
#endif
}

void main() {
  const uint type = inWord & 3u;
  const bool clipped = (inWord & MT_PRIM_CLIP) != 0u;
  vec4 clip = vec4(0.0);
  if (clipped) clip = RunRef(pc.runs).r[inWord >> MT_PRIM_RUN_SHIFT].clip;  // pixels (x0, y0, x1, y1)
  vec2 uv = interpolatedUV();
#ifdef MT_SAMPLE_MASK
  vec2 dx = dFdx(uv), dy = dFdy(uv);  // before any discard: helpers still run here
  uint mask = curveSampleMask(type, uv, dx, dy);
  if (clipped) {
    for (uint i = 0u; i < kSamples; ++i) {
      vec2 p = gl_FragCoord.xy + sampleOffset(i);
      if (any(lessThan(p, clip.xy)) || any(greaterThanEqual(p, clip.zw))) mask &= ~(1u << i);
    }
  }
  writeSampleMask(mask);
#else
  // Per-sample invocation: gl_FragCoord is this invocation's sample position.
#ifdef MT_BARYCENTRIC
  uv = uvAtThisSample(uv);
#endif
  if (!curveKeeps(type, uv)) discard;
  if (clipped && (any(lessThan(gl_FragCoord.xy, clip.xy)) || any(greaterThanEqual(gl_FragCoord.xy, clip.zw)))) discard;
#endif
  outColor = inColor;
  if ((inWord & MT_PRIM_PAINT) != 0u) {  // a gradient: per sample (per pixel under SampleMask)
    uint run = inWord >> MT_PRIM_RUN_SHIFT;
    bool linearize = (RunRef(pc.runs).r[run].flags & MT_RUN_LINEAR_PAINT) != 0u;
    outColor = paintColor(RunRef(pc.runs).r[run].paint, localPosition(), inColor, linearize);
  }
}
