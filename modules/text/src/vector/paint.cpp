// Gradients (vector.h): their colour at a point on the CPU, and the GPU paint record the
// fragment shaders evaluate (shaders/paint.glsl, docs/DESIGN.md §3 "Paints").
//
// SVG 1.1 §13.2.2 (linear: t is the point's projection on the vector from (x1, y1) to (x2, y2),
// 0 at the start, 1 at the end), §13.2.3 and SVG 2 §14.4.4 (radial: circles interpolated from
// the focal circle (fx, fy, fr) at t = 0 to (cx, cy, r) at t = 1; t is the largest value whose
// circle, of radius >= 0, passes through the point), §13.2.4 spreadMethod, §13.2.4 stops.
#include <algorithm>
#include <cmath>

#include "vector/svg.h"

namespace meshtext {

namespace {

// The radial parameter of gradient-space point p; false where no circle passes through it.
bool radialParameter(const Gradient& g, double px, double py, double& t) {
  const double qx = px - g.fx, qy = py - g.fy, cdx = g.cx - g.fx, cdy = g.cy - g.fy, dr = g.r - g.fr;
  // |q - s cd|^2 = (fr + s dr)^2, a quadratic a s^2 - 2 b s + c = 0.
  const double a = cdx * cdx + cdy * cdy - dr * dr, b = qx * cdx + qy * cdy + g.fr * dr,
               c = qx * qx + qy * qy - g.fr * g.fr;
  auto ok = [&](double s) { return g.fr + s * dr >= 0; };
  if (std::abs(a) < 1e-12) {
    t = std::abs(b) < 1e-300 ? 0 : c / (2 * b);
    return std::abs(b) >= 1e-300 && ok(t);
  }
  const double disc = b * b - a * c;
  if (disc < 0) return false;
  const double s0 = (b - std::sqrt(disc)) / a, s1 = (b + std::sqrt(disc)) / a;
  t = std::max(s0, s1);
  if (ok(t)) return true;
  t = std::min(s0, s1);
  return ok(t);
}

double spread(double t, Gradient::Spread s) {
  if (s == Gradient::Spread::Repeat) return t - std::floor(t);
  if (s == Gradient::Spread::Reflect) {
    const double m = t - 2 * std::floor(t / 2);
    return m > 1 ? 2 - m : m;
  }
  return std::clamp(t, 0.0, 1.0);
}

}  // namespace

std::array<double, 4> evaluateGradient(const Gradient& g, Vec2 p) {
  const auto& m = g.toGradient;
  const double gx = m[0] * p.x + m[2] * p.y + m[4], gy = m[1] * p.x + m[3] * p.y + m[5];
  std::array<double, 4> c{0, 0, 0, 0};
  double t = 0;
  bool painted = true;
  if (g.kind == Gradient::Kind::Linear) {
    const double dx = g.x2 - g.x1, dy = g.y2 - g.y1;
    t = ((gx - g.x1) * dx + (gy - g.y1) * dy) / (dx * dx + dy * dy);
  } else {
    painted = radialParameter(g, gx, gy, t);
  }
  if (painted && !g.stops.empty()) {
    t = spread(t, g.spread);
    size_t lo = 0;
    while (lo + 1 < g.stops.size() && g.stops[lo + 1].offset <= t) ++lo;
    const size_t hi = std::min(lo + 1, g.stops.size() - 1);
    const double span = g.stops[hi].offset - g.stops[lo].offset;
    const double f = span > 0 ? std::clamp((t - g.stops[lo].offset) / span, 0.0, 1.0) : 0;
    double straight[4];
    for (int k = 0; k < 4; ++k) straight[k] = g.stops[lo].color[k] + f * (g.stops[hi].color[k] - g.stops[lo].color[k]);
    const double a = straight[3] * g.opacity;
    c = {straight[0] * a, straight[1] * a, straight[2] * a, a};
  }
  for (int k = 0; k < 4; ++k) c[k] += (1 - c[3]) * g.under[k];  // (alpha last: it is read above)
  std::array<double, 4> out;
  for (int k = 0; k < 4; ++k) out[k] = g.over[k] + (1 - g.over[3]) * c[k];
  return out;
}

namespace svg {

gpu::GpuPaint gradientPaint(const Gradient& g, std::vector<gpu::GpuPaintStop>& stops) {
  // Glyph-local (x, y up) is root (x, -y): the gradient-space point is M (x, -y).
  const auto& m = g.toGradient;
  const double ax = m[0], bx = -m[2], ex = m[4], ay = m[1], by = -m[3], ey = m[5];
  gpu::GpuPaint p{};
  if (g.kind == Gradient::Kind::Linear) {
    const double dx = g.x2 - g.x1, dy = g.y2 - g.y1, l2 = dx * dx + dy * dy;
    p.kind = MT_PAINT_LINEAR;
    p.mapX = {float((dx * ax + dy * ay) / l2), float((dx * bx + dy * by) / l2),
              float((dx * (ex - g.x1) + dy * (ey - g.y1)) / l2), float(g.opacity)};
  } else {
    p.kind = MT_PAINT_RADIAL;
    p.mapX = {float(ax), float(bx), float(ex - g.fx), float(g.opacity)};
    p.mapY = {float(ay), float(by), float(ey - g.fy), 0};
    p.focal = {float(g.cx - g.fx), float(g.cy - g.fy), float(g.fr), float(g.r - g.fr)};
  }
  p.spread = g.spread == Gradient::Spread::Pad       ? MT_SPREAD_PAD
             : g.spread == Gradient::Spread::Reflect ? MT_SPREAD_REFLECT
                                                     : MT_SPREAD_REPEAT;
  p.under = {float(g.under[0]), float(g.under[1]), float(g.under[2]), float(g.under[3])};
  p.over = {float(g.over[0]), float(g.over[1]), float(g.over[2]), float(g.over[3])};
  stops.clear();
  for (const GradientStop& s : g.stops)
    stops.push_back({{s.color[0], s.color[1], s.color[2], s.color[3]}, float(s.offset), 0, 0, 0});
  return p;
}

}  // namespace svg
}  // namespace meshtext
