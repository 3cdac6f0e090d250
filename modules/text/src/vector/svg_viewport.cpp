// Viewports (svg.h): preserveAspectRatio (SVG 1.1 §7.8, SVG 2 §8.7), the viewBox transform
// (SVG 2 §8.2 "The equivalent transform of an SVG viewport") and the clip of a viewport whose
// `overflow` hides what lies outside it (SVG 1.1 §14.3.3: the user agent style sheet gives
// nested svg and symbol instances overflow: hidden), done on the CPU on the outlines.
//
// The clip, one half-plane n . p <= c at a time (Sutherland-Hodgman on curves):
//
//        inside        |  outside
//      ----->----------x exit            the part of the contour beyond the line is replaced
//                      |        \        by the stretch of the line from its exit to its next
//      -----<----------x entry  /        entry; that part and the stretch bound a region
//                      |                 outside, so no inside point's winding number changes.
#include <algorithm>
#include <cmath>

#include "glyph/geometry.h"
#include "vector/svg.h"

namespace meshtext::svg {

using namespace detail;

bool parseAspectRatio(std::string_view s, AspectRatio& out, std::string& why) {
  std::string_view t = trim(s);
  auto word = [&]() {
    const size_t end = std::min(t.find_first_of(" \t\r\n"), t.size());
    const std::string_view w = t.substr(0, end);
    t = trim(t.substr(end));
    return w;
  };
  std::string_view align = word();
  if (align == "defer") align = word();
  AspectRatio par;
  if (align == "none") {
    par.none = true;
  } else {
    // x{Min,Mid,Max}Y{Min,Mid,Max}, case-sensitive as SVG attribute values are.
    static constexpr std::string_view kPlaces[] = {"Min", "Mid", "Max"};
    bool ok = align.size() == 8 && align[0] == 'x' && align[4] == 'Y';
    if (ok) {
      const auto x = std::find(std::begin(kPlaces), std::end(kPlaces), align.substr(1, 3));
      const auto y = std::find(std::begin(kPlaces), std::end(kPlaces), align.substr(5, 3));
      ok = x != std::end(kPlaces) && y != std::end(kPlaces);
      if (ok) par.alignX = uint8_t(x - kPlaces), par.alignY = uint8_t(y - kPlaces);
    }
    if (!ok) {
      why = "unknown alignment '" + std::string(align) + "'";
      return false;
    }
  }
  const std::string_view mode = word();
  if (mode == "slice") par.slice = true;
  else if (!mode.empty() && mode != "meet") {
    why = "expected meet or slice, got '" + std::string(mode) + "'";
    return false;
  }
  if (!t.empty()) {
    why = "unexpected '" + std::string(t) + "'";
    return false;
  }
  out = par;
  return true;
}

Affine viewBoxTransform(const std::array<double, 4>& vb, const AspectRatio& par, double x, double y, double width,
                        double height) {
  double sx = width / vb[2], sy = height / vb[3];
  if (!par.none) sx = sy = par.slice ? std::max(sx, sy) : std::min(sx, sy);
  double tx = x - vb[0] * sx, ty = y - vb[1] * sy;
  if (!par.none) {
    tx += (width - vb[2] * sx) * par.alignX / 2;  // min: 0, mid: half the room, max: all of it
    ty += (height - vb[3] * sy) * par.alignY / 2;
  }
  return {sx, 0, 0, sy, tx, ty};
}

namespace {

Quadratic asQuadratic(const Segment& s) {
  return s.kind == Segment::Line ? Quadratic{s.p[0], 0.5 * (s.p[0] + s.p[1]), s.p[1]}
                                 : Quadratic{s.p[0], s.p[1], s.p[2]};
}

// Parameters in (0, 1) where f(t) = n . q(t) - c changes sign, ascending.
int crossings(const Quadratic& q, Vec2 n, double c, double t[2]) {
  const double f0 = dot(n, q.a) - c, f1 = dot(n, q.c) - c, f2 = dot(n, q.b) - c;
  // f(t) = (f0 - 2 f1 + f2) t^2 + 2 (f1 - f0) t + f0
  const double A = f0 - 2 * f1 + f2, B = 2 * (f1 - f0);
  int k = 0;
  auto keep = [&](double r) {
    if (r > 1e-12 && r < 1 - 1e-12) t[k++] = r;
  };
  if (std::abs(A) < 1e-12 * (std::abs(f0) + std::abs(f1) + std::abs(f2))) {
    if (B != 0) keep(-f0 / B);
  } else {
    const double disc = B * B - 4 * A * f0;
    if (disc > 0) {
      const double r = std::sqrt(disc), q1 = -0.5 * (B + std::copysign(r, B));  // stable roots
      double r0 = q1 / A, r1 = q1 != 0 ? f0 / q1 : r0;
      if (r0 > r1) std::swap(r0, r1);
      keep(r0);
      if (r1 != r0) keep(r1);
    }
  }
  return k;
}

Segment toSegment(const Quadratic& q, bool line) {
  return line ? Segment{Segment::Line, {q.a, q.b, {}, {}}} : Segment{Segment::Quadratic, {q.a, q.c, q.b, {}}};
}

// One contour against one half-plane; false when nothing of it is left.
bool clipContour(Contour& contour, Vec2 n, double c) {
  std::vector<Segment> inside;  // pieces inside, in order; a gap between two is an outside stretch
  bool cut = false;
  for (const Segment& s : contour.segments) {
    const Quadratic q = asQuadratic(s);
    double t[2];
    const int k = crossings(q, n, c, t);
    double from = 0;
    for (int i = 0; i <= k; ++i) {
      const double to = i < k ? t[i] : 1;
      const Quadratic part = splitQuadratic(q, from, to);
      if (dot(n, quadAt(q, (from + to) / 2)) - c <= 0) {
        Segment piece = toSegment(part, s.kind == Segment::Line);
        inside.push_back(piece);
      } else {
        cut = true;
      }
      from = to;
    }
  }
  if (!cut) return true;
  contour.segments.clear();
  for (size_t i = 0; i < inside.size(); ++i) {
    const Vec2 start = inside[i].p[0];
    if (!contour.segments.empty()) {
      const Vec2 pen = contour.segments.back().end();
      if (pen.x != start.x || pen.y != start.y) contour.segments.push_back({Segment::Line, {pen, start, {}, {}}});
    }
    contour.segments.push_back(inside[i]);
  }
  if (contour.segments.empty()) return false;
  const Vec2 end = contour.segments.back().end(), start = contour.segments.front().p[0];
  if (end.x != start.x || end.y != start.y) contour.segments.push_back({Segment::Line, {end, start, {}, {}}});
  return true;
}

}  // namespace

void clipContours(std::vector<Contour>& contours, const ClipQuad& clip) {
  // The quad's orientation decides which side of each edge is inside.
  const double area = cross(clip[1] - clip[0], clip[2] - clip[0]);
  if (area == 0 || !std::isfinite(area)) {
    contours.clear();  // an empty viewport shows nothing
    return;
  }
  for (int e = 0; e < 4; ++e) {
    const Vec2 a = clip[e], b = clip[(e + 1) % 4];
    const Vec2 n = area > 0 ? Vec2{b.y - a.y, a.x - b.x} : Vec2{a.y - b.y, b.x - a.x};  // outward
    const double c = dot(n, a);
    std::erase_if(contours, [&](Contour& k) { return !clipContour(k, n, c); });
  }
}

}  // namespace meshtext::svg
