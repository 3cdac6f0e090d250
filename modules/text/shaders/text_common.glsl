// Declarations shared by the text pipeline's shaders (task, mesh, fragment; the indirect
// renderer's culling pass and vertex shader): the buffers reached by
// device address (docs/DESIGN.md §2: per-frame buffers exceed descriptor ranges such as
// lavapipe's maxStorageBufferRange) and the push constants.
#ifndef MESHTEXT_TEXT_COMMON_GLSL
#define MESHTEXT_TEXT_COMMON_GLSL

layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer CharacterRef { GpuCharacter c[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer RunRef { GpuRun r[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer EntryRef { GpuGlyphEntry e[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer GlyphletRef { GpuGlyphlet g[]; };
layout(buffer_reference, std430, buffer_reference_align = 8) readonly buffer VertexRef { vec2 v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer TriangleRef { uint t[]; };

// The culling pass of the indirect renderer declares its own (CullPush).
#ifndef MT_PUSH_TYPE
#define MT_PUSH_TYPE TextPush
#endif
layout(push_constant) uniform PushBlock { MT_PUSH_TYPE pc; };

// Payload from a task workgroup to its mesh workgroups (text.task.glsl): the workgroup's
// first character and its segments in character order. Segment s starts at mesh workgroup
// segmentStart[s] (segmentStart[segments] = the total launched) and holds the characters
// whose bits are set in segmentMask[s] (bit i = character firstCharacter + i): either a pack
// of one-glyphlet characters drawn by one mesh workgroup, or one character of several
// glyphlets, one mesh workgroup each.
struct TextPayload {
  uint firstCharacter;
  uint segments;
  uint segmentStart[MT_TASK_WORKGROUP_SIZE + 1];
  uint segmentMask[MT_TASK_WORKGROUP_SIZE];
};

// How far a blurred run's glyph reaches beyond its outline, pixels: 4.5 of the Gaussian's
// sigma widened by the pixel's box (analytic_coverage.glsl), where the normal CDF is
// within 4e-6 of 0 and 1; 0 for a sharp run.
float blurReachPx(float sigma) { return sigma > 0.0 ? 4.5 * sqrt(sigma * sigma + 1.0 / 12.0) : 0.0; }

// A glyph's vertex with its run's depth slice (docs/DESIGN.md §2 "Depth slices"). Written as
// z = depth * w, the slice reaches the rasterizer as (depth * w) / w, an ulp apart from vertex
// to vertex, so that where two glyphs of a run overlap under perspective the later one can be
// nearer by an ulp and pass the LESS test the earlier one set: a translucent label would blend
// twice there. So where the glyph lies wholly in front of the eye the vertex is divided by w
// here (z is then exactly the slice, w = 1) and its attributes travel as (a / w, 1 / w) for the
// fragment shader to divide (perspective-correct interpolation by hand); `scale` gets 1 / w,
// or 1 where nothing was divided (HUD runs, w = 1: the same vertex as before).
// `divide`: frontOfEye below (a glyph's triangles) or quadFrontOfEye (analytic_quad.glsl), the
// same for every vertex of a primitive.
vec4 slicedPosition(GpuRun run, vec4 p, bool divide, out float scale) {
  scale = 1.0;
  if ((run.flags & MT_RUN_DEPTH_FROM_TRANSFORM) != 0u) return p;
  if (!divide) return vec4(p.xy, run.depth * p.w, p.w);
  scale = 1.0 / p.w;
  return vec4(p.xy * scale, run.depth, 1.0);
}

// Whether every point of the glyph box b (font units) at placement (pen.xy, invUnitsPerEm) is in
// front of the eye: w > 0 at its corners (w is affine in the position, so its least value is at
// a corner).
bool frontOfEye(mat4 transform, vec3 place, vec4 b) {
  vec2 lo = place.xy + b.xy * place.z, hi = place.xy + b.zw * place.z;
  vec2 wx = transform[0].w * vec2(lo.x, hi.x), wy = transform[1].w * vec2(lo.y, hi.y);
  return transform[3].w + min(wx.x, wx.y) + min(wy.x, wy.y) > 0.0;
}

// Per-sample pipelines: whether character `index` of `run` is drawn as a blurred quad
// (MT_PRIM_BLUR_QUAD), whose per-primitive word holds its index; past the word's range a
// blurred run's glyph keeps its triangles (drawn hard: docs/DESIGN.md §7).
bool blurQuad(GpuRun run, uint index) { return run.blurSigma > 0.0 && index < MT_ANALYTIC_MAX_CHARACTERS; }

// True when the glyph's bounds, placed by the run, lie wholly outside one plane of the view
// volume (x, y in [-w, w]) or of the run's clip rectangle, both widened by a blurred run's
// reach. Homogeneous half-space tests, so
// correct under perspective as long as the bounds are tested as a convex quad.
bool culled(GpuCharacter c, GpuGlyphEntry e, GpuRun run) {
  vec4 b = e.bounds * e.invUnitsPerEm;
  vec4 p[4];
  p[0] = run.transform * vec4(c.pen + b.xy, 0.0, 1.0);
  p[1] = run.transform * vec4(c.pen + b.zy, 0.0, 1.0);
  p[2] = run.transform * vec4(c.pen + b.xw, 0.0, 1.0);
  p[3] = run.transform * vec4(c.pen + b.zw, 0.0, 1.0);
  // Planes as (a, b, d): a*x + b*y + d*w >= 0 inside.
  vec4 x0 = vec4(-1.0), x1 = vec4(1.0), y0 = vec4(-1.0), y1 = vec4(1.0);  // NDC of the box
  if ((run.flags & MT_RUN_CLIP) != 0u) {
    vec4 ndc = run.clip / vec4(pc.viewport, pc.viewport) * 2.0 - 1.0;
    x0 = vec4(max(-1.0, ndc.x)); y0 = vec4(max(-1.0, ndc.y));
    x1 = vec4(min(1.0, ndc.z));  y1 = vec4(min(1.0, ndc.w));
  }
  // A blurred glyph reaches its reach beyond its bounds, in pixels on screen.
  vec2 m = 2.0 * blurReachPx(run.blurSigma) / pc.viewport;
  x0 -= m.x, x1 += m.x, y0 -= m.y, y1 += m.y;
  vec4 px = vec4(p[0].x, p[1].x, p[2].x, p[3].x), py = vec4(p[0].y, p[1].y, p[2].y, p[3].y);
  vec4 pw = vec4(p[0].w, p[1].w, p[2].w, p[3].w);
  return all(lessThan(px - x0 * pw, vec4(0.0))) || all(greaterThan(px - x1 * pw, vec4(0.0))) ||
         all(lessThan(py - y0 * pw, vec4(0.0))) || all(greaterThan(py - y1 * pw, vec4(0.0))) ||
         all(lessThanEqual(pw, vec4(0.0)));
}

#endif
