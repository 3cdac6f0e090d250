// Paint servers in the fragment shaders (docs/DESIGN.md §3 "Paints"): a run whose paint is not
// 0 takes its colour per sample (per pixel in the analytic path) from a gradient of the paint
// table, evaluated at the glyph-local position. The definitions are SVG 1.1 §13.2 (linear and
// radial gradients, spreadMethod) and SVG 2 §14.4 (the focal circle, fr); the CPU twin that
// tests check against is evaluateGradient (src/vector/paint.cpp). Needs text_common.glsl and a
// push block `pc` with paints and paintStops.
#ifndef MESHTEXT_PAINT_GLSL
#define MESHTEXT_PAINT_GLSL

layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer PaintRef { GpuPaint p[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer PaintStopRef { GpuPaintStop s[]; };

// The gradient parameter at glyph-local `local`; `painted` false where no circle of a radial
// gradient passes through the point (SVG 2 §14.4.4: a focal circle that reaches outside the
// end circle leaves part of the plane unpainted).
float gradientParameter(GpuPaint g, vec2 local, out bool painted) {
  painted = true;
  float x = dot(g.mapX.xy, local) + g.mapX.z;
  if (g.kind == MT_PAINT_LINEAR) return x;
  vec2 q = vec2(x, dot(g.mapY.xy, local) + g.mapY.z);
  // |q - s cd| = fr + s dr: (cd.cd - dr^2) s^2 - 2 (q.cd + fr dr) s + (q.q - fr^2) = 0.
  vec2 cd = g.focal.xy;
  float fr = g.focal.z, dr = g.focal.w;
  float a = dot(cd, cd) - dr * dr, b = dot(q, cd) + fr * dr, c = dot(q, q) - fr * fr;
  float s;
  if (abs(a) < 1e-9) {  // the focal circle touches the end circle: one root
    s = c / (2.0 * b);
    painted = abs(b) > 1e-12 && fr + s * dr >= 0.0;
    return s;
  }
  float disc = b * b - a * c;
  painted = disc >= 0.0;
  float root = sqrt(max(disc, 0.0));
  float s0 = (b - root) / a, s1 = (b + root) / a;
  s = max(s0, s1);
  if (fr + s * dr >= 0.0) return s;
  s = min(s0, s1);
  painted = painted && fr + s * dr >= 0.0;
  return s;
}

// t after spreadMethod (SVG 1.1 §13.2.4): pad clamps, reflect mirrors, repeat wraps.
float spreadParameter(float t, uint spread) {
  if (spread == MT_SPREAD_REPEAT) return t - floor(t);
  if (spread == MT_SPREAD_REFLECT) {
    float m = t - 2.0 * floor(t * 0.5);
    return m > 1.0 ? 2.0 - m : m;
  }
  return clamp(t, 0.0, 1.0);
}

float srgbToLinear(float c) { return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4); }

// The premultiplied colour of paint `index` at `local`, times the run's premultiplied
// `modulator`; linearized (MT_RUN_LINEAR_PAINT) after the sRGB-encoded composite.
vec4 paintColor(uint index, vec2 local, vec4 modulator, bool linearize) {
  GpuPaint g = PaintRef(pc.paints).p[index];
  PaintStopRef stops = PaintStopRef(pc.paintStops);
  bool painted;
  float t = gradientParameter(g, local, painted);
  vec4 colour = vec4(0.0);
  if (painted) {
    t = spreadParameter(t, g.spread);
    // The last stop whose offset is <= t (stops are sorted), then straight interpolation.
    uint first = g.firstStop, last = g.firstStop + g.stopCount - 1u;
    GpuPaintStop lo = stops.s[first], hi = lo;
    for (uint i = first + 1u; i <= last; ++i) {
      hi = stops.s[i];
      if (hi.offset > t) break;
      lo = hi;
    }
    float span = hi.offset - lo.offset;
    vec4 straight = span > 0.0 ? mix(lo.color, hi.color, clamp((t - lo.offset) / span, 0.0, 1.0)) : lo.color;
    straight.a *= g.mapX.w;
    colour = vec4(straight.rgb * straight.a, straight.a);
  }
  colour = g.over + (1.0 - g.over.a) * (colour + (1.0 - colour.a) * g.under);
  if (linearize && colour.a > 0.0) {
    vec3 s = colour.rgb / colour.a;
    colour.rgb = vec3(srgbToLinear(s.r), srgbToLinear(s.g), srgbToLinear(s.b)) * colour.a;
  }
  return colour * modulator;
}

#endif
