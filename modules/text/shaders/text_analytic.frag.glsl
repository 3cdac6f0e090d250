// Text pipeline, fragment stage of analytic anti-aliasing (docs/DESIGN.md §1): one quad per
// glyph (text.mesh.glsl with MT_ANALYTIC), one invocation per pixel at any sample count. The
// pixel's exact box-filter coverage by its glyph, plus the glyphs of the next characters of
// the same run that reach it (MT_ANALYTIC_NEIGHBOURS, found by the mesh shader) (so glyphs that touch sum, and the first fragment of a run
// at a pixel, the only one its depth slice lets through, carries all of them), times the
// clip rectangle's share of the pixel, scales the premultiplied colour (corrected for sRGB
// compositing on targets that blend in linear light).
// MT_VERTEX_PATH: after the indirect renderer's vertex shader (text_indirect.vert.glsl), the
// per-primitive words flat vertex outputs.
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
#include "meshtext/gpu_types.h"
#include "text_common.glsl"
#include "analytic_coverage.glsl"
#include "paint.glsl"

layout(location = 0) flat in vec4 inColor;
layout(location = 1) MT_PER_PRIMITIVE flat in uint inWord;      // MT_PRIM_* fields
layout(location = 2) in vec2 inLocal;                           // glyph-local, font units
layout(location = 3) MT_PER_PRIMITIVE flat in uint inCharacter;  // MT_ANALYTIC_* fields

layout(location = 0) out vec4 outColor;

// Whether a pixel sums the run's later characters (analytic_quad.glsl: false without a depth
// attachment, which would let their own fragments add them again).
layout(constant_id = 5) const bool kSumNeighbours = true;

// Depth test and write before shading: the run's first quad at a pixel takes it (and sums the
// later characters that reach it, below), so the other quads of the run there are rejected
// without running this shader; a pixel of zero coverage writes no colour but keeps the slice.
layout(early_fragment_tests) in;

// Compositing::Srgb on a target that blends in linear light: the coverage is corrected so
// that the linear blend gives what blending the sRGB-encoded values would, against the
// background that contrasts most with the colour (white under dark text, black under light),
// as Skia's luminance-keyed gamma correction does. Exact on those backgrounds, close on others.
layout(constant_id = 4) const bool kCorrectCoverage = false;

float toSrgb(float c) { return c <= 0.0031308 ? c * 12.92 : 1.055 * pow(c, 1.0 / 2.4) - 0.055; }

// The premultiplied colour for opacity a = coverage * alpha of the straight linear colour.
vec4 correctedColor(vec4 premultiplied, float coverage) {
  float alpha = premultiplied.a, a = coverage * alpha;
  vec3 straight = premultiplied.rgb / alpha;
  float lum = dot(straight, vec3(0.2126, 0.7152, 0.0722)), lumS = toSrgb(lum);
  float bgS = lumS < 0.5 ? 1.0 : 0.0, bg = bgS;  // 0 and 1 are the same in both encodings
  float blended = srgbToLinear(a * lumS + (1.0 - a) * bgS);
  float corrected = clamp((blended - bg) / (lum - bg), 0.0, 1.0);
  return vec4(straight * corrected, corrected);
}

void main() {
  vec2 p = inLocal;
  vec2 dpx = dFdx(p), dpy = dFdy(p);
  CharacterRef chars = CharacterRef(pc.characters);
  EntryRef entries = EntryRef(pc.entries);
  uint index = bitfieldExtract(inCharacter, 0, MT_ANALYTIC_NEIGHBOUR_SHIFT);
  uint neighbours = inCharacter >> MT_ANALYTIC_NEIGHBOUR_SHIFT;
  GpuCharacter ch = chars.c[index];
  GpuGlyphEntry e = entries.e[ch.glyph];
  // A blurred run (soft shadow): each glyph's Gaussian-weighted area, summed over the next
  // MT_BLUR_NEIGHBOURS characters of the run whose reach meets the pixel.
  float sigma = (inWord & MT_PRIM_BLUR) != 0u ? RunRef(pc.runs).r[ch.run].blurSigma : 0.0;
  if (sigma > 0.0 && kSumNeighbours) neighbours = (1u << MT_BLUR_NEIGHBOURS) - 1u;
  float coverage = glyphCoverage(e, p, dpx, dpy, sigma);
  vec2 em = ch.pen + p * e.invUnitsPerEm;  // run space
  float reachPx = 0.5 + blurReachPx(sigma);
  // A full pixel stays full: the later characters only add to it, and the sum is clamped.
  if (coverage >= 1.0) neighbours = 0u;
  for (; neighbours != 0u; neighbours &= neighbours - 1u) {
    uint j = index + 1u + uint(findLSB(neighbours));
    if (j >= pc.characterCount) break;
    GpuCharacter cj = chars.c[j];
    if (cj.run != ch.run) break;
    GpuGlyphEntry ej = entries.e[cj.glyph];
    float s = e.invUnitsPerEm / ej.invUnitsPerEm;
    vec2 pj = (em - cj.pen) / ej.invUnitsPerEm;
    vec4 b = ej.bounds;
    vec2 reach = reachPx * s * (abs(dpx) + abs(dpy));
    if (any(lessThan(pj + reach, b.xy)) || any(greaterThan(pj - reach, b.zw))) continue;
    coverage += glyphCoverage(ej, pj, dpx * s, dpy * s, sigma);
  }
  coverage = min(coverage, 1.0);
  if ((inWord & MT_PRIM_CLIP) != 0u) {
    vec4 clip = RunRef(pc.runs).r[inWord >> MT_PRIM_RUN_SHIFT].clip;  // pixels (x0, y0, x1, y1)
    vec2 lo = max(gl_FragCoord.xy - 0.5, clip.xy), hi = min(gl_FragCoord.xy + 0.5, clip.zw);
    coverage *= clamp(hi.x - lo.x, 0.0, 1.0) * clamp(hi.y - lo.y, 0.0, 1.0);
  }
  vec4 colour = inColor;
  if ((inWord & MT_PRIM_PAINT) != 0u) {  // a gradient, per pixel at its centre
    uint run = inWord >> MT_PRIM_RUN_SHIFT;
    bool linearize = (RunRef(pc.runs).r[run].flags & MT_RUN_LINEAR_PAINT) != 0u;
    colour = paintColor(RunRef(pc.runs).r[run].paint, p, inColor, linearize);
  }
  if (coverage <= 0.0 || colour.a <= 0.0) discard;
  outColor = kCorrectCoverage ? correctedColor(colour, coverage) : colour * coverage;
}
