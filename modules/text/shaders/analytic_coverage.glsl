// Exact box-filter coverage of a pixel by a glyph's resolved boundary (docs/DESIGN.md §1,
// "Analytic anti-aliasing"). Needs text_common.glsl (buffer references, push constants).
//
// The pixel frame: q = Ji (local - p), where p is the glyph-local position (font units) at
// the pixel centre and J = [dFdx(p), dFdy(p)]; the pixel is the box [-1/2, 1/2]^2 in q. By
// Green's theorem over the boundary (fill on the left), the area of the fill inside the box is
//   sign(det J) * sum over curves of  ∫ clamp(x(t) + 1/2, 0, 1) d clampY(y(t)),
// clampY = clamp to [-1/2, 1/2]: every crossing of a horizontal line right of a point adds
// its direction to the point's winding number, so a curve contributes the part of the box row
// left of it. A curve left of the box contributes nothing; one right of it contributes the
// clamped change of y. The rest is cut at its x and y extrema into pieces monotone in both and
// integrated in closed form between the parameters where x or y crosses the box's sides.
#ifndef MESHTEXT_ANALYTIC_COVERAGE_GLSL
#define MESHTEXT_ANALYTIC_COVERAGE_GLSL

layout(buffer_reference, std430, buffer_reference_align = 8) readonly buffer BandRef { GpuBand b[]; };
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer CurveRef { GpuCurve c[]; };

vec2 quadAt(vec2 a, vec2 c, vec2 b, float t) {
  float s = 1.0 - t;
  return s * s * a + 2.0 * s * t * c + t * t * b;
}

// The control point of the piece [t0, t1] of the quadratic (a, c, b) (blossom); its ends are
// quadAt(t0) and quadAt(t1).
vec2 pieceControl(vec2 a, vec2 c, vec2 b, float t0, float t1) {
  return (1.0 - t0) * (1.0 - t1) * a + ((1.0 - t0) * t1 + t0 * (1.0 - t1)) * c + t0 * t1 * b;
}

// ∫_0^1 (x(s) + 1/2) y'(s) ds of the quadratic (a, c, b), in the power basis.
float rowIntegral(vec2 a, vec2 c, vec2 b) {
  float x0 = a.x + 0.5, x1 = 2.0 * (c.x - a.x), x2 = a.x - 2.0 * c.x + b.x;
  float y1 = 2.0 * (c.y - a.y), y2 = a.y - 2.0 * c.y + b.y;
  return x0 * y1 + 0.5 * (2.0 * x0 * y2 + x1 * y1) + (2.0 * x1 * y2 + x2 * y1) / 3.0 + 0.5 * x2 * y2;
}

// The parameter where a monotone quadratic coordinate (p0, p1, p2) takes the value v, clamped to
// [0, 1] when v lies beyond an end (a constant one counts as growing) (the cancellation-free quadratic formula; of its two roots
// the one in [0, 1]).
float monotoneRoot(float p0, float p1, float p2, float v) {
  if (p2 == p0) return v <= p0 ? 0.0 : 1.0;     // constant: taken as growing
  if ((v - p0) * (p2 - p0) <= 0.0) return 0.0;  // at or before the start
  if ((v - p2) * (p2 - p0) >= 0.0) return 1.0;  // at or past the end
  float a = p0 - 2.0 * p1 + p2, b = 2.0 * (p1 - p0), c = p0 - v;
  if (abs(a) <= 1e-7 * abs(b)) return clamp(-c / b, 0.0, 1.0);
  float q = -0.5 * (b + (b >= 0.0 ? 1.0 : -1.0) * sqrt(max(b * b - 4.0 * a * c, 0.0)));
  float r0 = q / a, r1 = q != 0.0 ? c / q : -1.0;
  return clamp(r0 >= 0.0 && r0 <= 1.0 ? r0 : r1, 0.0, 1.0);
}

// A piece monotone in x and in y, in the pixel frame: clipped to the row |y| <= 1/2, then cut
// where x crosses -1/2 and 1/2 (at most 3 parts: left of the box, inside it, right of it).
float monotoneCoverage(vec2 a, vec2 c, vec2 b) {
  if (max(a.y, b.y) <= -0.5 || min(a.y, b.y) >= 0.5 || max(a.x, b.x) <= -0.5) return 0.0;
  if (min(a.x, b.x) >= 0.5) return clamp(b.y, -0.5, 0.5) - clamp(a.y, -0.5, 0.5);
  float t0 = monotoneRoot(a.y, c.y, b.y, a.y < b.y ? -0.5 : 0.5);
  float t1 = monotoneRoot(a.y, c.y, b.y, a.y < b.y ? 0.5 : -0.5);
  vec2 s0 = quadAt(a, c, b, t0), s1 = quadAt(a, c, b, t1), sc = pieceControl(a, c, b, t0, t1);
  float u0 = monotoneRoot(s0.x, sc.x, s1.x, -0.5), u1 = monotoneRoot(s0.x, sc.x, s1.x, 0.5);
  float ua = min(u0, u1), ub = max(u0, u1);
  vec2 pa = quadAt(s0, sc, s1, ua), pb = quadAt(s0, sc, s1, ub);
  float inside = ub > ua ? rowIntegral(pa, pieceControl(s0, sc, s1, ua, ub), pb) : 0.0;
  // The part right of the box adds its change of y: after ub where x grows, before ua else.
  float right = s1.x >= s0.x ? s1.y - pb.y : pa.y - s0.y;
  return inside + right;
}

// The parameter of a quadratic coordinate's extremum in (0, 1), else 1.
float extremum(float p0, float p1, float p2) {
  float d = p0 - 2.0 * p1 + p2;
  float t = d != 0.0 ? (p0 - p1) / d : 1.0;
  return t > 0.0 && t < 1.0 ? t : 1.0;
}

// One curve's contribution in the pixel frame (see the top of the file): cut at its x and y
// extrema into at most 3 pieces monotone in both, each done in closed form. No arrays: a
// dynamically indexed local array would live in slow local memory on GPUs.
float curveCoverage(vec2 a, vec2 c, vec2 b) {
  float minX = min(a.x, min(b.x, c.x)), maxX = max(a.x, max(b.x, c.x));
  float minY = min(a.y, min(b.y, c.y)), maxY = max(a.y, max(b.y, c.y));
  if (maxX <= -0.5 || minY >= 0.5 || maxY <= -0.5) return 0.0;
  if (minX >= 0.5) return clamp(b.y, -0.5, 0.5) - clamp(a.y, -0.5, 0.5);
  float tx = extremum(a.x, c.x, b.x), ty = extremum(a.y, c.y, b.y);
  float t1 = min(tx, ty), t2 = max(tx, ty);
  vec2 p1 = quadAt(a, c, b, t1);
  float sum = monotoneCoverage(a, pieceControl(a, c, b, 0.0, t1), p1);
  if (t1 < 1.0) {
    vec2 p2 = quadAt(a, c, b, t2);
    sum += monotoneCoverage(p1, pieceControl(a, c, b, t1, t2), p2);
    if (t2 < 1.0) sum += monotoneCoverage(p2, pieceControl(a, c, b, t2, 1.0), b);
  }
  return sum;
}

// ---- Blurred coverage (soft shadows): the Gaussian-weighted area of the fill, in the pixel
// frame (pixels, centre at 0). The pixel's own box filter convolved with the Gaussian of sigma
// s is taken as the Gaussian of sigma sqrt(s^2 + 1/12) (the same variance; the box adds no
// more than 1e-3 of the edge's contrast beyond it at s >= 1/2). The Gaussian is separable:
//   ∫∫ inside(x, y) g(x) g(y) dx dy = ∫ g(y) Σ_crossings dir · Φ(x_c(y)) dy,
// since along a row the fill-on-the-left boundary crossing at x_c going up (dir +1) puts the
// fill left of x_c (Green's theorem again, clamp(x + 1/2) replaced by the normal CDF Φ). The
// y integral of a piece monotone in y over [lo, hi] is its exact mass Φ(hi) - Φ(lo) times
// the mean of Φ(x) over the rows at the normal quantiles (k + 1/2) / kBlurRows inside it (each
// row the same share of g's mass; a piece between two rows, at its middle): exact for a
// vertical edge, and continuous in the pixel's position. (The plain mean over rows, each row in
// or out, put an edge across the rows to 1/32 of the mass: a blurred horizontal edge came out
// in 16 visible steps.) Each row costs one root and one Φ per curve it crosses.
const uint kBlurRows = 16u;
const float kBlurRowZ[16] = float[](-1.8627319, -1.3180109, -1.0099902, -0.7764218, -0.5791322, -0.4022501,
                                    -0.2372021, -0.0784124, 0.0784124, 0.2372021, 0.4022501, 0.5791322,
                                    0.7764218, 1.0099902, 1.3180109, 1.8627319);

// The standard normal CDF; erfc by Abramowitz & Stegun 7.1.26 (absolute error below 1.5e-7).
float normalCdf(float x) {
  float z = abs(x) * 0.70710678;
  float t = 1.0 / (1.0 + 0.3275911 * z);
  float tail = 0.5 * t * (0.254829592 + t * (-0.284496736 + t * (1.421413741 + t * (-1.453152027 + t * 1.061405429)))) *
               exp(-z * z);
  return x >= 0.0 ? 1.0 - tail : tail;
}

// The first row at or above a height whose CDF is `cdf`: rows k with z_k < y are those with
// (k + 1/2) / kBlurRows < Φ(y).
uint blurRowAt(float cdf) { return uint(clamp(ceil(float(kBlurRows) * cdf - 0.5), 0.0, float(kBlurRows))); }

// A piece monotone in y, in sigmas: its direction times its mass times the mean Φ(x) of its
// rows, times kBlurRows. The masses of pieces that meet add up exactly at the shared point.
float blurMonotone(vec2 a, vec2 c, vec2 b) {
  float dir = b.y > a.y ? 1.0 : -1.0;
  float lo = min(a.y, b.y), hi = max(a.y, b.y), cdfLo = normalCdf(lo), cdfHi = normalCdf(hi);
  float mass = cdfHi - cdfLo;
  if (!(mass > 0.0)) return 0.0;
  float weight = dir * float(kBlurRows) * mass;
  if (min(a.x, min(c.x, b.x)) >= 4.5) return weight;  // wholly right: Φ = 1
  uint k0 = blurRowAt(cdfLo), k1 = blurRowAt(cdfHi);
  if (k0 >= k1) return weight * normalCdf(quadAt(a, c, b, monotoneRoot(a.y, c.y, b.y, 0.5 * (lo + hi))).x);
  float sum = 0.0;
  for (uint k = k0; k < k1; ++k) sum += normalCdf(quadAt(a, c, b, monotoneRoot(a.y, c.y, b.y, kBlurRowZ[k])).x);
  return weight * sum / float(k1 - k0);
}

// One curve's blurred contribution times kBlurRows (in sigmas): cut at its y extremum.
float blurCurve(vec2 a, vec2 c, vec2 b) {
  if (max(a.x, max(b.x, c.x)) <= -4.5) return 0.0;  // wholly left: Φ < 4e-6
  float ty = extremum(a.y, c.y, b.y);
  if (ty >= 1.0) return blurMonotone(a, c, b);
  vec2 m = quadAt(a, c, b, ty);
  return blurMonotone(a, pieceControl(a, c, b, 0.0, ty), m) + blurMonotone(m, pieceControl(a, c, b, ty, 1.0), b);
}

// ---- Cells wholly inside or outside (docs/DESIGN.md §1): the glyph's MT_CELL_GRID rows of
// 2-bit cells follow its bands in the band table (GpuGlyphEntry::grids), two rows a GpuBand.
// Specialization constant 6 (TextPipelineDesc::analyticCellGrid, off by default: slower on
// lavapipe): false walks every pixel's curves; the images are the same.
layout(constant_id = 6) const bool kCellGrid = false;

// The 2-bit cells [c0, c1] of grid row j.
uint cellRow(uint grid, uint j, uint c0, uint c1) {
  GpuBand pair = BandRef(pc.bands).b[grid + j / 2u];
  return bitfieldExtract((j & 1u) == 0u ? pair.firstCurve : pair.curveCount, int(2u * c0), int(2u * (c1 - c0 + 1u)));
}

// MT_CELL_FULL where every cell that the box p ± r (glyph-local) meets is full, MT_CELL_EMPTY
// where every one is empty, the box's part outside the bounds (no curve, no fill there) counted
// empty; else MT_CELL_PARTIAL, and also where the box is wider or taller than a cell (small
// glyphs: few cells would settle, and the test would cost every pixel), so it meets at most
// 2 x 2 cells.
uint footprintCells(GpuGlyphEntry e, vec2 p, vec2 r) {
  vec4 b = e.bounds;
  vec2 scale = float(MT_CELL_GRID) / (b.zw - b.xy);
  vec2 lo = (p - r - b.xy) * scale, hi = (p + r - b.xy) * scale;
  if (!all(lessThanEqual(hi - lo, vec2(1.0)))) return MT_CELL_PARTIAL;  // NaN too
  if (any(lessThan(hi, vec2(0.0))) || any(greaterThanEqual(lo, vec2(float(MT_CELL_GRID))))) return MT_CELL_EMPTY;
  bool inside = all(greaterThanEqual(lo, vec2(0.0))) && all(lessThan(hi, vec2(float(MT_CELL_GRID))));
  uvec2 c0 = uvec2(max(lo, vec2(0.0))), c1 = uvec2(min(hi, vec2(float(MT_CELL_GRID) - 0.5)));
  uint grid = e.firstBand + e.bandCount;
  uint row = cellRow(grid, c0.y, c0.x, c1.x), cls = row & 3u;
  uint want = (cls == MT_CELL_FULL ? 0xaaaaaaaau : 0x55555555u) & ((c1.x > c0.x ? 16u : 4u) - 1u);
  if (cls == MT_CELL_PARTIAL || row != want || (c1.y != c0.y && cellRow(grid, c1.y, c0.x, c1.x) != want))
    return MT_CELL_PARTIAL;
  return inside || cls == MT_CELL_EMPTY ? cls : MT_CELL_PARTIAL;
}

// ---- The area grid of soft shadows (docs/DESIGN.md §2 "Soft shadow"): the glyph's fill share
// of each of its MT_CELL_GRID x MT_CELL_GRID cells, a byte each, after its cell grid in the
// band table (GpuGlyphEntry::grids, MT_GRID_AREAS). Where the pixel's Gaussian, taken into
// glyph-local units by the Jacobian, is separable along the glyph's axes (no correlation of x
// and y: a similarity, or a scale along those axes) and at least two cells wide on either,
// the blurred coverage is taken from the cells as if each were filled evenly:
//   sum over rows j, columns i of  area_ij * mx_i * my_j,
// mx_i the Gaussian's mass over column i (a difference of normal CDFs), my_j over row j: 33
// CDFs and 256 products a glyph, where the curves' walk costs a root and a CDF per crossing of
// each of 16 rows. Spreading a partial cell's fill evenly over it moves the fill's centre by
// up to half a cell (a first moment off by f (1 - f) h^2 / 2 for a share f): at most about
// 0.05 (h / sigma)^2 of an edge's contrast, 1.25% at sigma = 2h; at sigma = h the grid was less
// exact than the walk on lavapipe's tests (docs/DESIGN.md), so it waits for 2h.
// Specialization constant 7 (TextPipelineDesc::blurAreaGrid, on by default): false walks the
// curves of every blurred pixel.
layout(constant_id = 7) const bool kBlurGrid = true;

vec4 normalCdf4(vec4 x) { return vec4(normalCdf(x.x), normalCdf(x.y), normalCdf(x.z), normalCdf(x.w)); }

// The blurred coverage of the glyph of entry e at glyph-local p, for a Gaussian of standard
// deviations s (glyph-local units) along local x and y, from its area grid.
float blurredCellAreas(GpuGlyphEntry e, vec2 p, vec2 s) {
  uint grid = e.firstBand + e.bandCount + ((e.grids & MT_GRID_CELLS) != 0u ? MT_CELL_GRID / 2u : 0u);
  vec4 b = e.bounds;
  vec2 origin = (b.xy - p) / s, step = (b.zw - b.xy) / (float(MT_CELL_GRID) * s);  // cell edges in sigmas
  vec4 k = vec4(0.0, 1.0, 2.0, 3.0) * step.x + origin.x;
  vec4 c0 = normalCdf4(k), c1 = normalCdf4(k + 4.0 * step.x), c2 = normalCdf4(k + 8.0 * step.x),
       c3 = normalCdf4(k + 12.0 * step.x);
  float c16 = normalCdf(origin.x + 16.0 * step.x);
  vec4 m0 = vec4(c0.yzw, c1.x) - c0, m1 = vec4(c1.yzw, c2.x) - c1, m2 = vec4(c2.yzw, c3.x) - c2,
       m3 = vec4(c3.yzw, c16) - c3;  // the mass over columns 0-3, 4-7, 8-11, 12-15
  BandRef bands = BandRef(pc.bands);
  float sum = 0.0, below = normalCdf(origin.y);
  for (uint j = 0u; j < MT_CELL_GRID; ++j) {
    float top = origin.y + float(j + 1u) * step.y;
    if (top < -4.5) continue;  // rows wholly below the Gaussian's reach (Φ < 4e-6)
    float above = normalCdf(top), mass = above - below;
    below = above;
    GpuBand r0 = bands.b[grid + 2u * j], r1 = bands.b[grid + 2u * j + 1u];
    sum += mass * (dot(unpackUnorm4x8(r0.firstCurve), m0) + dot(unpackUnorm4x8(r0.curveCount), m1) +
                   dot(unpackUnorm4x8(r1.firstCurve), m2) + dot(unpackUnorm4x8(r1.curveCount), m3));
    if (top > 4.5) break;  // the rows above are out of reach
  }
  return clamp(sum, 0.0, 1.0);
}

// The Gaussian of a blurred pixel in glyph-local units, its standard deviations along local x
// and y, where the area grid may stand for the curves (above): e has the grid, the Gaussian of
// sigma px (with the pixel's box, sigma^2 + 1/12) mapped by J = [dpx, dpy] has covariance
// sigma^2 J J^T with x and y uncorrelated (|correlation| <= 0.03) and both deviations at least
// two cells. Else (0, 0).
vec2 blurGridSigma(GpuGlyphEntry e, vec2 dpx, vec2 dpy, float sigma) {
  if (!kBlurGrid || sigma <= 0.0 || (e.grids & MT_GRID_AREAS) == 0u) return vec2(0.0);
  float vx = dpx.x * dpx.x + dpy.x * dpy.x, vy = dpx.y * dpx.y + dpy.y * dpy.y, cxy = dpx.x * dpx.y + dpy.x * dpy.y;
  vec2 s = sqrt((sigma * sigma + 1.0 / 12.0) * vec2(vx, vy));
  vec2 cell = (e.bounds.zw - e.bounds.xy) / float(MT_CELL_GRID);
  return cxy * cxy <= 1e-3 * vx * vy && all(lessThanEqual(cell, 0.5 * s)) ? s : vec2(0.0);
}

// Coverage (0..1) of the pixel whose centre is at glyph-local p, with dpx, dpy the local
// position's change per pixel in x and y, by the glyph of entry e; blurred by a Gaussian of
// `sigma` pixels where sigma > 0 (the fill's Gaussian-weighted area, above).
//
// The row integral may look right or left: clamp(x + 1/2) = 1 - clamp(1/2 - x), and over the
// closed boundary the clamped changes of y sum to 0, so the area is also minus the sum of the
// mirrored curves' contributions. A pixel in the right half of the glyph looks right, one in
// the left half left: the band lists (each stored in both orders) end at the first curve
// wholly behind it, so a pixel reads about the curves between it and the nearer side.
float glyphCoverage(GpuGlyphEntry e, vec2 p, vec2 dpx, vec2 dpy, float sigma) {
  if (e.bandCount == 0u) return 0.0;
  float det = dpx.x * dpy.y - dpx.y * dpy.x;
  if (abs(det) <= 1e-12 * (dot(dpx, dpx) + dot(dpy, dpy))) return 0.0;  // seen edge-on
  vec2 gridSigma = blurGridSigma(e, dpx, dpy, sigma);
  if (gridSigma.x > 0.0) return blurredCellAreas(e, p, gridSigma);
  // A footprint (the box around the pixel's parallelogram) in full or empty cells: 1 or 0
  // without reading a curve. Not for a blurred pixel, whose Gaussian reaches farther.
  if (kCellGrid && sigma == 0.0 && (e.grids & MT_GRID_CELLS) != 0u) {
    uint cells = footprintCells(e, p, 0.5 * (abs(dpx) + abs(dpy)));
    if (cells != MT_CELL_PARTIAL) return cells == MT_CELL_FULL ? 1.0 : 0.0;
  }
  vec4 bounds = e.bounds;
  // Looking along +local x or -local x: the pixel frame's x is mirrored where +q.x would point
  // the other way, so that "right" in the frame is the way the pixel looks.
  bool lookRight = p.x >= 0.5 * (bounds.x + bounds.z);
  bool mirror = lookRight != (dpx.x > 0.0);
  vec2 ray = mirror ? -dpx : dpx;  // local
  mat2 Ji = mat2(dpy.y, -dpx.y, -dpy.x, dpx.x) / det;
  if (mirror) Ji = mat2(-Ji[0][0], Ji[0][1], -Ji[1][0], Ji[1][1]);  // q.x negated
  // The local y range the pixel's row reaches the way it looks: the footprint, swept along
  // the ray until it leaves the glyph's bounds.
  // A blurred pixel reads as far as its Gaussian reaches; its frame is then in sigmas.
  float reach = 0.5 + blurReachPx(sigma);
  if (sigma > 0.0) Ji *= inversesqrt(sigma * sigma + 1.0 / 12.0);
  float rx = reach * (abs(dpx.x) + abs(dpy.x)), ry = reach * (abs(dpx.y) + abs(dpy.y));
  float y0 = p.y - ry, y1 = p.y + ry;
  if (ray.y != 0.0) {
    float t = ray.x > 0.0 ? (bounds.z - (p.x - rx)) / ray.x : ray.x < 0.0 ? ((p.x + rx) - bounds.x) / -ray.x : 1e30;
    float dy = ray.y * max(t, 0.0);
    y0 = min(y0, y0 + dy);
    y1 = max(y1, y1 + dy);
  }
  y0 = max(y0, bounds.y);
  y1 = min(y1, bounds.w);
  if (y0 > y1) return 0.0;
  int last = int(e.bandCount) - 1;
  uint first = uint(clamp(int((y0 - bounds.y) * e.bandScale), 0, last));
  uint end = uint(clamp(int((y1 - bounds.y) * e.bandScale), 0, last)) + 1u;
  BandRef bands = BandRef(pc.bands);
  CurveRef curves = CurveRef(pc.curves);
  // Along local x (HUD text, world text seen upright) the band's list ends at the first curve
  // wholly behind the footprint.
  bool alongX = ray.y == 0.0;
  float behind = lookRight ? p.x - rx : -(p.x + rx);  // in the list's order: x, or -x looking left
  float sum = 0.0;
  for (uint band = first; band < end; ++band) {
    GpuBand bd = bands.b[e.firstBand + band];
    uint base = bd.firstCurve + (lookRight ? 0u : bd.curveCount);
    for (uint i = 0u; i < bd.curveCount; ++i) {
      GpuCurve c = curves.c[base + i];
      float ahead = lookRight ? max(c.a.x, max(c.b.x, c.c.x)) : -min(c.a.x, min(c.b.x, c.c.x));
      if (alongX && ahead <= behind) break;
      if (max(c.firstBand, first) != band) continue;  // read in an earlier band of this pixel
      vec2 qa = Ji * (c.a - p), qc = Ji * (c.c - p), qb = Ji * (c.b - p);
      sum += sigma > 0.0 ? blurCurve(qa, qc, qb) : curveCoverage(qa, qc, qb);
    }
  }
  if (sigma > 0.0) sum /= float(kBlurRows);
  // The orientation's sign (det), negated once more where the frame is mirrored.
  return clamp((det < 0.0) != mirror ? -sum : sum, 0.0, 1.0);
}

// Whether a pixel sums the run's later characters (analytic_quad.glsl: false without a depth
// attachment, which would let their own fragments add them again). Specialization constant 5.
layout(constant_id = 5) const bool kSumNeighbours = true;

// The coverage (0..1) at the pixel (or sample) whose centre is at glyph-local p of character
// `index`, dpx and dpy its change per pixel, blurred by `sigma` pixels where sigma > 0: its
// glyph's, plus that of each character index + j of `neighbours` (bit j - 1) that is in the
// same run and whose bounds, widened by the pixel's (and the blur's) reach, hold the pixel.
// The first fragment of a run at a pixel, the only one its depth slice lets through, so
// carries all of them (text_analytic.frag.glsl, and text.frag.glsl for blurred quads).
float runCoverage(uint index, uint neighbours, vec2 p, vec2 dpx, vec2 dpy, float sigma) {
  CharacterRef chars = CharacterRef(pc.characters);
  EntryRef entries = EntryRef(pc.entries);
  GpuCharacter ch = chars.c[index];
  GpuGlyphEntry e = entries.e[ch.glyph];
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
  return min(coverage, 1.0);
}

// A blurred run's neighbours: its fragment looks at the next MT_BLUR_NEIGHBOURS characters
// (where it may sum them at all).
uint blurNeighbours() { return kSumNeighbours ? (1u << MT_BLUR_NEIGHBOURS) - 1u : 0u; }

#endif
