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

// gl_BaryCoordEXT cannot be declared `sample` (GLSL reserves gl_ names), and NVIDIA's driver
// (580.159, H200, 2026-12-13) evaluates it at the pixel centre even under sample-rate shading:
// the ')' golden then had 60% of its edge pixels off. So a per-sample invocation moves (u,v)
// from the centre to its own sample along the screen-space derivatives, as the gl_SampleMask
// mode does for every sample: exact for a 2D placement, first order under perspective.
// Call before any discard (the derivatives need the whole quad).
vec2 uvAtThisSample(vec2 uvAtCentre) {
  const vec2 o = gl_SamplePosition - vec2(0.5);
  return uvAtCentre + dFdx(uvAtCentre) * o.x + dFdy(uvAtCentre) * o.y;
}

#endif
