#version 460
#extension GL_GOOGLE_include_directive : require
#include "shared.h"
#include "curve_test.glsl"
#include "baseline_push.glsl"

layout(location = 0) sample in vec2 inUV;
layout(location = 0) out vec4 outColor;

void main() {
  if (!curveKeeps(pc.type, inUV)) discard;
  outColor = pc.color;
}
