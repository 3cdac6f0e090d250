// The Loop-Blinn test (DESIGN.md §1): canonical coordinates of a curve triangle (a, c, b)
// are (0,0), (1/2,0), (1,1); with (u,v) interpolated, f = u^2 - v. CONVEX keeps f <= 0,
// CONCAVE keeps f >= 0, SOLID keeps everything. Shared by every fragment shader.
#ifndef MESHTEXT_CURVE_TEST_GLSL
#define MESHTEXT_CURVE_TEST_GLSL

bool curveKeeps(uint type, vec2 uv) {
  float f = uv.x * uv.x - uv.y;
  return type == MT_TRI_SOLID || (type == MT_TRI_CONVEX ? f <= 0.0 : f >= 0.0);
}

// (u,v) from the barycentric coordinates of the (a, c, b) triangle.
vec2 uvFromBarycentrics(vec3 bary) { return bary.y * vec2(0.5, 0.0) + bary.z * vec2(1.0, 1.0); }

#endif
