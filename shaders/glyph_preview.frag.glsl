// Single-glyph preview fragment shader: the f = u^2 - v test per sample.
// MT_BARYCENTRIC: (u,v) from VK_KHR_fragment_shader_barycentric (at the pixel centre, moved
// to this invocation's sample: curve_test.glsl); otherwise from the per-primitive uv matrix and the
// glyph-local position, declared `sample` so every MSAA sample is evaluated (lavapipe).
#version 460
#extension GL_EXT_mesh_shader : require
#extension GL_GOOGLE_include_directive : require
#ifdef MT_BARYCENTRIC
#extension GL_EXT_fragment_shader_barycentric : require
#endif
#include "shared.h"
#include "curve_test.glsl"

#ifndef MT_BARYCENTRIC
layout(location = 0) sample in vec2 inLocal;
#endif
layout(location = 1) perprimitiveEXT flat in uint inType;
layout(location = 2) perprimitiveEXT flat in vec4 inU;
layout(location = 3) perprimitiveEXT flat in vec4 inV;
layout(location = 4) perprimitiveEXT flat in vec4 inColor;

layout(location = 0) out vec4 outColor;

void main() {
#ifdef MT_BARYCENTRIC
  vec2 uv = uvAtThisSample(uvFromBarycentrics(gl_BaryCoordEXT));
#else
  vec2 uv = vec2(dot(inU.xy, inLocal) + inU.z, dot(inV.xy, inLocal) + inV.z);
#endif
  if (!curveKeeps(inType, uv)) discard;
  outColor = inColor;
}
