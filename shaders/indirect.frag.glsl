// Path (c) fragment stage: the Loop-Blinn test per sample (the pipeline runs with
// minSampleShading = 1 and the input is declared `sample`, as the mesh path's default).
#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "curve_test.glsl"

layout(location = 0) sample in vec2 inUV;
layout(location = 1) flat in uint inType;
layout(location = 2) flat in vec4 inColor;
layout(location = 0) out vec4 outColor;

void main() {
  if (!curveKeeps(inType, inUV)) discard;
  outColor = inColor;
}
