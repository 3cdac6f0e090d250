// The quad of a glyph under analytic anti-aliasing (docs/DESIGN.md §1 "Analytic"), and of a
// blurred run's glyph in every mode (§2 "Soft shadow"): how far its corners move out, and which
// of the next characters of its run reach it. Shared by the mesh shader (text.mesh.glsl), the
// indirect renderer's culling pass (text_cull.comp.glsl) and its vertex shader
// (text_indirect.vert.glsl), so both renderers emit the same quads. Needs
// the buffer references of text_common.glsl and a push block `pc` with characters, runs,
// entries, characterCount and viewport.
#ifndef MESHTEXT_ANALYTIC_QUAD_GLSL
#define MESHTEXT_ANALYTIC_QUAD_GLSL

// The target's sample count (specialization constant 0 of the pipeline, as in curve_test.glsl).
layout(constant_id = 0) const uint kSamples = 1u;

// How far a corner of the quad moves out (glyph-local units, per axis) so that the quad holds
// every pixel whose box the glyph reaches: at 1 sample the pixel's centre (half the local
// extent of a pixel's box at that corner, from the inverse Jacobian of pixel position by local
// position), with MSAA all its samples (the whole extent), a blurred run's glyph `blurPx`
// pixels more (blurReachPx); 20% more for the Jacobian's change across the quad under
// perspective; at most `size` times 1 + blurPx.
vec2 pixelReach(mat4 transform, vec4 place, vec2 local, float size, float blurPx) {
  vec4 c = transform * vec4(place.xy + local * place.z, 0.0, 1.0);
  if (c.w <= 0.0) return vec2(0.0);  // behind the eye: the rasterizer clips the quad there
  vec4 dx = transform[0] * place.z, dy = transform[1] * place.z;
  vec2 h = 0.5 * pc.viewport / (c.w * c.w);
  vec2 jx = h * (dx.xy * c.w - c.xy * dx.w), jy = h * (dy.xy * c.w - c.xy * dy.w);  // pixels per local unit
  float det = abs(jx.x * jy.y - jx.y * jy.x);
  // The inverse's columns are (jy.y, -jx.y) / det and (-jy.x, jx.x) / det: local per pixel.
  float px = (kSamples == 1u ? 0.5 : 1.0) + blurPx;
  vec2 reach = 1.2 * px * (abs(vec2(jy.y, jx.y)) + abs(vec2(jy.x, jx.x)));
  size *= 1.0 + blurPx;
  return all(lessThan(reach, vec2(det * size))) ? reach / det : vec2(size);
}

// Glyph-local position (font units) of corner `corner` (bit 0 right, bit 1 top) of the quad of
// a glyph of bounds `b` placed by `place` (pen.xy, invUnitsPerEm) in `run`: the bounds' corner
// moved out by pixelReach.
vec2 quadCorner(GpuRun run, vec4 place, vec4 b, uint corner) {
  vec2 side = vec2((corner & 1u) != 0u ? 1.0 : -1.0, (corner & 2u) != 0u ? 1.0 : -1.0);
  vec2 local = vec2(side.x > 0.0 ? b.z : b.x, side.y > 0.0 ? b.w : b.y);
  return local + side * pixelReach(run.transform, place, local, max(b.z - b.x, b.w - b.y), blurReachPx(run.blurSigma));
}

// Whether the whole quad is in front of the eye (w > 0 at its 4 corners: w is affine in the
// position), so that slicedPosition (text_common.glsl) may divide its vertices by w. Where w
// does not depend on the position (HUD runs, affine transforms) it is transform[3].w at every
// corner, and the corners are not worked out.
bool quadFrontOfEye(GpuRun run, vec4 place, vec4 b) {
  if (run.transform[0].w == 0.0 && run.transform[1].w == 0.0) return run.transform[3].w > 0.0;
  bool front = true;
  for (uint corner = 0u; corner < 4u; ++corner) {
    vec2 local = quadCorner(run, place, b, corner);
    front = front && dot(vec4(run.transform[0].w, run.transform[1].w, 0.0, run.transform[3].w),
                         vec4(place.xy + local * place.z, 0.0, 1.0)) > 0.0;
  }
  return front;
}

// Triangle t (0 or 1) of the quad whose corners are vertices v .. v + 3: (0, 1, 3), (0, 3, 2).
uvec3 quadTriangle(uint v, uint t) { return t == 0u ? uvec3(v, v + 1u, v + 3u) : uvec3(v, v + 3u, v + 2u); }

// Bit j - 1 set for each of the next MT_ANALYTIC_NEIGHBOURS characters j of the same run whose
// glyph's bounds, widened by a pixel's reach, meet this glyph's: the fragment shader adds
// their coverage to this glyph's (text_analytic.frag.glsl). None for a blurred run, whose
// fragments look for their neighbours themselves (MT_BLUR_NEIGHBOURS).
// Without a depth attachment nothing stops the later glyph's quad from adding the same sum
// again, so each glyph then carries only its own coverage (specialization constant 5, false:
// touching glyphs blend as 1 - (1 - a)(1 - b), as they do in most renderers).
layout(constant_id = 5) const bool kSumNeighbours = true;

uint reachingNeighbours(uint index, GpuCharacter c, GpuGlyphEntry e) {
  if (!kSumNeighbours) return 0u;
  GpuRun run = RunRef(pc.runs).r[c.run];
  if (run.blurSigma > 0.0) return 0u;
  vec2 reach = 2.0 * pixelReach(run.transform, vec4(c.pen, e.invUnitsPerEm, 0.0), e.bounds.xy,
                                max(e.bounds.z - e.bounds.x, e.bounds.w - e.bounds.y), 0.0) * e.invUnitsPerEm;
  vec4 box = vec4(c.pen, c.pen) + e.bounds * e.invUnitsPerEm + vec4(-reach, reach);  // run space, em
  uint mask = 0u;
  for (uint j = 1u; j <= MT_ANALYTIC_NEIGHBOURS && index + j < pc.characterCount; ++j) {
    GpuCharacter cj = CharacterRef(pc.characters).c[index + j];
    if (cj.run != c.run) break;
    GpuGlyphEntry ej = EntryRef(pc.entries).e[cj.glyph];
    vec4 bj = vec4(cj.pen, cj.pen) + ej.bounds * ej.invUnitsPerEm;
    if (ej.bandCount != 0u && all(lessThanEqual(box.xy, bj.zw + reach)) && all(lessThanEqual(bj.xy - reach, box.zw)))
      mask |= 1u << (j - 1u);
  }
  return mask;
}
#endif
