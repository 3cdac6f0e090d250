// Text pipeline, fragment stage: the Loop-Blinn test f = u^2 - v (docs/DESIGN.md §1) in either
// anti-aliasing mode (curve_test.glsl), and the run's clip rectangle per sample.
// MT_BARYCENTRIC takes (u,v) from VK_KHR_fragment_shader_barycentric instead of the
// per-primitive matrix; both paths share the vertices and must give the same image.
// MT_VERTEX_PATH: after the indirect renderer's vertex shader (text_indirect.vert.glsl), whose
// (u,v) is interpolated from the corners and whose per-primitive word is a flat vertex output.
// A blurred run's quad (type MT_PRIM_BLUR_QUAD, soft shadows: docs/DESIGN.md §2) instead scales
// the colour by the run's blurred coverage at the interpolated position (the pixel centre under
// SampleMask, which then writes every covered sample; this invocation's sample under
// SampleShading), summed over the next characters of the run as the analytic shader does.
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
#include "analytic_coverage.glsl"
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

// The blurred coverage of a quad of character `index` (the word's bits 4-31) at glyph-local p.
float blurredCoverage(uint index, vec2 p, vec2 dpx, vec2 dpy) {
  float sigma = RunRef(pc.runs).r[CharacterRef(pc.characters).c[index].run].blurSigma;
  return runCoverage(index, blurNeighbours(), p, dpx, dpy, sigma);
}

void main() {
  const uint type = inWord & 3u;
  const bool blurred = type == MT_PRIM_BLUR_QUAD;
  // The run: the word's, or for a blurred quad the character's.
  const uint run = blurred ? CharacterRef(pc.characters).c[inWord >> MT_PRIM_RUN_SHIFT].run : inWord >> MT_PRIM_RUN_SHIFT;
  const bool clipped = (inWord & MT_PRIM_CLIP) != 0u;
  vec4 clip = vec4(0.0);
  if (clipped) clip = RunRef(pc.runs).r[run].clip;  // pixels (x0, y0, x1, y1)
  vec2 uv = interpolatedUV();
  vec2 local = localPosition();
  vec2 dpx = dFdx(local), dpy = dFdy(local);  // before any discard, as every derivative
#ifdef MT_SAMPLE_MASK
  vec2 dx = dFdx(uv), dy = dFdy(uv);  // before any discard: helpers still run here
  uint mask = blurred ? (1u << kSamples) - 1u : curveSampleMask(type, uv, dx, dy);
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
  if (!blurred && !curveKeeps(type, uv)) discard;
  if (clipped && (any(lessThan(gl_FragCoord.xy, clip.xy)) || any(greaterThanEqual(gl_FragCoord.xy, clip.zw)))) discard;
#endif
  outColor = inColor;
  if ((inWord & MT_PRIM_PAINT) != 0u) {  // a gradient: per sample (per pixel under SampleMask)
    bool linearize = (RunRef(pc.runs).r[run].flags & MT_RUN_LINEAR_PAINT) != 0u;
    outColor = paintColor(RunRef(pc.runs).r[run].paint, local, inColor, linearize);
  }
  if (blurred) {
    // Zero coverage writes neither colour nor depth: a later quad of the run may still add
    // its glyphs there (none of them reached this quad's sum).
    float coverage = blurredCoverage(inWord >> MT_PRIM_RUN_SHIFT, local, dpx, dpy);
    if (coverage <= 0.0) discard;
    outColor *= coverage;
  }
}
