// FreeType's exact-area coverage of the union of placed outlines, and the exact area of an
// outline.
//
// Sources: FreeType API reference, "Outline Processing" (FT_Outline: points in 26.6 fixed
// point, FT_CURVE_TAG_ON / _CONIC / _CUBIC per point, contour end indices,
// FT_OUTLINE_EVEN_ODD_FILL) and "Scanline Converter" (FT_Raster_Params with FT_RASTER_FLAG_AA
// | FT_RASTER_FLAG_DIRECT | FT_RASTER_FLAG_CLIP: spans handed to a callback, rows counted
// upwards, clipped to clip_box); the header comment of FreeType's src/smooth/ftgrays.c: per
// cell the rasterizer accumulates the signed area and cover of every edge, i.e. integrates the
// winding number over the cell, and turns it into a coverage clamped to 255 (non-zero) or
// folded (even-odd).
//
// Why supersampled: two overlapping outlines of one direction have winding number 2 in the
// overlap, so a pixel crossed by the overlap's edge integrates to more than its covered area
// and clamps too late. Rendering at S x S sub-pixels confines that error to the sub-pixels the
// overlap's boundary crosses (strips 1/S px wide); area is additive, so elsewhere the box
// average of the sub-pixels is the 1x area.
//
//   image pixel (i, j), y down         sub-pixel grid, FreeType rows y up
//   +----+----+                        row S*H-1 <- image sub-row 0
//   |i,j |    |   -> S x S sub-pixels  ...
//   +----+----+                        row 0     <- image sub-row S*H-1
//
// FreeType flattens curves into chords (ftgrays.c: a conic until its second difference is
// below 1/4 px, a cubic until its controls lie within 1/6 px of the chord's trisection points),
// so at 1x a chord may lie 1/8 px off a cubic. Curves are therefore cut first, by blossoming,
// into pieces within maxChordError of their chords (the bound d (d - 1) / 8 max |second
// difference| for a Bezier of degree d), which FreeType then draws as they come.
//
// Each outline is rendered alone (one FT_Outline per placement, so no 32,767-point limit on a
// run, and outlines of either direction or fill rule never cancel); the sub-pixel coverages of
// all outlines are summed and clamped, which is what one render of all contours with one
// direction gives. The image is cut into tiles (FT_Span::x is a short) and bands of rows
// (memory), each rendered with the outlines whose bounds reach it.
#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <memory>

#include "meshtext/reference.h"

namespace meshtext {

namespace {

constexpr double kMaxPixels = 1 << 20;          // placed points within +-2^20 px (26.6 at 16x stays far from overflow)
constexpr uint32_t kTilePixels = 2000;          // tile width: 16 x 2000 sub-pixels fit FT_Span::x (a short)
constexpr size_t kBandBytes = size_t(8) << 20;  // sub-pixel buffer per band, at most (at least one row)
constexpr int kMaxPieces = 256;                 // pieces a curve is cut into, at most

std::string at(size_t placement, size_t contour, size_t segment) {
  return "placement " + std::to_string(placement) + ", contour " + std::to_string(contour) + ", segment " +
         std::to_string(segment);
}

bool finite(const Affine2& m) {
  for (double v : {m.xx, m.xy, m.yx, m.yy, m.tx, m.ty})
    if (!std::isfinite(v)) return false;
  return true;
}

int pointCount(const Segment& s) { return s.kind == Segment::Line ? 1 : s.kind == Segment::Quadratic ? 2 : 3; }

// One placed outline in sub-pixel 26.6 coordinates, FreeType's y up, and its sub-pixel bounds.
struct FtGlyph {
  std::vector<FT_Vector> points;
  std::vector<char> tags;
  std::vector<short> contourEnds;
  int flags = 0;
  long x0 = LONG_MAX, y0 = LONG_MAX, x1 = LONG_MIN, y1 = LONG_MIN;  // sub-pixels, FreeType rows
  FT_Outline outline() {
    FT_Outline o{};
    o.n_contours = short(contourEnds.size());
    o.n_points = short(points.size());
    o.points = points.data();
    o.tags = tags.data();
    o.contours = contourEnds.data();
    o.flags = flags;
    return o;
  }
};

// Appends a point, already in sub-pixels (image axes, y down), as 26.6 with FreeType's y up;
// false when it is not finite or too far.
bool addPoint(FtGlyph& g, double rowsUp, Vec2 q, char tag) {
  if (!std::isfinite(q.x) || !std::isfinite(q.y) || std::abs(q.x) > kMaxPixels * 16 || std::abs(q.y) > kMaxPixels * 16)
    return false;
  const FT_Vector v{FT_Pos(std::lround(q.x * 64)), FT_Pos(std::lround((rowsUp - q.y) * 64))};
  g.points.push_back(v);
  g.tags.push_back(tag);
  g.x0 = std::min(g.x0, long(v.x >> 6));
  g.x1 = std::max(g.x1, long((v.x + 63) >> 6));
  g.y0 = std::min(g.y0, long(v.y >> 6));
  g.y1 = std::max(g.y1, long((v.y + 63) >> 6));
  return true;
}

// The blossom of a Bezier of degree d (control points q[0..d]) at (u[0], ..., u[d-1]): de
// Casteljau with a parameter of its own per level. The piece over [t0, t1] has the controls
// blossom(t0^(d-k), t1^k), k = 0..d (Ramshaw, "Blossoms are polar forms", 1989).
Vec2 blossom(const Vec2* q, int d, const double* u) {
  Vec2 w[4];
  for (int i = 0; i <= d; ++i) w[i] = q[i];
  for (int level = 0; level < d; ++level)
    for (int i = 0; i + level < d; ++i) w[i] = lerp(w[i], w[i + 1], u[level]);
  return w[0];
}

// Pieces a curve is cut into so that each lies within `tol` of its chord: a Bezier of degree d
// deviates from its chord by at most d (d - 1) / 8 max |second difference of its controls|, and
// a piece of 1/n of the parameter range has second differences n^2 smaller.
int piecesFor(const Vec2* q, int d, double tol) {
  if (d < 2 || tol <= 0) return 1;
  double second = 0;
  for (int i = 0; i + 2 <= d; ++i) second = std::max(second, length(q[i] - 2.0 * q[i + 1] + q[i + 2]));
  return std::clamp(int(std::ceil(std::sqrt(d * (d - 1) / 8.0 * second / tol))), 1, kMaxPieces);
}

// Appends segment `q` (degree d, sub-pixels) without its start point, cut into pieces.
bool addSegment(FtGlyph& g, double rowsUp, const Vec2* q, int d, double tol, bool closing) {
  const char control = d == 3 ? FT_CURVE_TAG_CUBIC : FT_CURVE_TAG_CONIC;
  const int n = piecesFor(q, d, tol);
  for (int i = 0; i < n; ++i) {
    const double t0 = double(i) / n, t1 = i + 1 == n ? 1.0 : double(i + 1) / n;
    for (int k = 1; k <= d; ++k) {
      if (closing && i + 1 == n && k == d) break;  // the contour's end is its start: FreeType closes it
      double u[3];
      for (int j = 0; j < d; ++j) u[j] = j < d - k ? t0 : t1;
      if (!addPoint(g, rowsUp, blossom(q, d, u), k == d ? FT_CURVE_TAG_ON : control)) return false;
    }
  }
  return true;
}

// The FT_Outline of one placement in sub-pixels: each contour starts with its first on-curve
// point, then every segment's control points and end (curves cut into pieces within `tol`
// sub-pixels of their chords); the closing point is left to FreeType, which closes every contour.
Expected<FtGlyph> toFreetype(const OutlinePlacement& placed, size_t index, double scale, double rowsUp, double tol) {
  FtGlyph g;
  if (placed.outline->fill == FillRule::EvenOdd) g.flags |= FT_OUTLINE_EVEN_ODD_FILL;
  auto sub = [&](Vec2 p) { return scale * apply(placed.toPixel, p); };
  const auto& contours = placed.outline->contours;
  for (size_t c = 0; c < contours.size(); ++c) {
    const auto& segs = contours[c].segments;
    if (segs.empty()) continue;
    if (!addPoint(g, rowsUp, sub(segs[0].p[0]), FT_CURVE_TAG_ON))
      return Error{at(index, c, 0) + ": the start point is not finite or lies beyond 2^20 px"};
    for (size_t s = 0; s < segs.size(); ++s) {
      const Segment& seg = segs[s];
      const Vec2 from = s ? segs[s - 1].end() : segs.back().end();
      const double gap = 1e-6 * (1 + std::abs(from.x) + std::abs(from.y));
      if (std::abs(from.x - seg.p[0].x) > gap || std::abs(from.y - seg.p[0].y) > gap) {
        char buf[160];
        std::snprintf(buf, sizeof buf, ": starts at (%g, %g), not where the %s segment ends (%g, %g)", seg.p[0].x,
                      seg.p[0].y, s ? "previous" : "last", from.x, from.y);
        return Error{at(index, c, s) + buf};
      }
      const int d = pointCount(seg);
      Vec2 q[4];
      for (int k = 0; k <= d; ++k) q[k] = sub(seg.p[k]);
      if (!addSegment(g, rowsUp, q, d, tol, s + 1 == segs.size()))
        return Error{at(index, c, s) + ": a point is not finite or lies beyond 2^20 px"};
    }
    if (g.points.size() > size_t(SHRT_MAX))
      return Error{"placement " + std::to_string(index) + ": more than 32767 points, FreeType's outline limit"};
    g.contourEnds.push_back(short(g.points.size() - 1));
  }
  return g;
}

// A band of sub-pixel rows [row0, row0 + rows) (image rows, y down) of one tile, its coverage
// summed over outlines; FreeType hands rows counted upwards.
struct Band {
  std::vector<uint16_t> sum;
  long cols = 0, row0 = 0, rows = 0, rowsUp = 0;  // rowsUp: S * image height
};

void addSpans(int y, int count, const FT_Span* spans, void* user) {
  Band& b = *static_cast<Band*>(user);
  const long row = b.rowsUp - 1 - y - b.row0;
  if (row < 0 || row >= b.rows) return;
  uint16_t* line = b.sum.data() + row * b.cols;
  for (int i = 0; i < count; ++i)
    for (long x = std::max(0L, long(spans[i].x)); x < std::min(b.cols, long(spans[i].x) + spans[i].len); ++x)
      line[x] = uint16_t(std::min(65535, line[x] + spans[i].coverage));
}

struct Library {
  FT_Library lib = nullptr;
  ~Library() {
    if (lib) FT_Done_FreeType(lib);
  }
};

// Renders every glyph reaching the band (tile columns from x0) into it.
Status renderBand(FT_Library lib, std::vector<FtGlyph>& glyphs, long x0, Band& band) {
  std::fill(band.sum.begin(), band.sum.end(), uint16_t(0));
  const long up0 = band.rowsUp - band.row0 - band.rows, up1 = band.rowsUp - band.row0;  // FreeType rows
  for (size_t i = 0; i < glyphs.size(); ++i) {
    FtGlyph& g = glyphs[i];
    if (g.points.empty() || g.x1 <= x0 || g.x0 >= x0 + band.cols || g.y1 <= up0 || g.y0 >= up1) continue;
    FT_Outline o = g.outline();
    FT_Outline_Translate(&o, -x0 * 64, 0);
    FT_Raster_Params params{};
    params.flags = FT_RASTER_FLAG_AA | FT_RASTER_FLAG_DIRECT | FT_RASTER_FLAG_CLIP;
    params.gray_spans = addSpans;
    params.user = &band;
    params.clip_box = {0, FT_Pos(up0), FT_Pos(band.cols), FT_Pos(up1)};
    const FT_Error e = FT_Outline_Render(lib, &o, &params);
    FT_Outline_Translate(&o, x0 * 64, 0);
    if (e)
      return Error{"placement " + std::to_string(i) + ": FreeType cannot render it (error " + std::to_string(e) + ")"};
  }
  return Ok{};
}

// Box average of the band's clamped sub-pixels into the image rows it covers.
void resolveBand(const Band& band, uint32_t s, long x0, CoverageImage& out) {
  const double norm = 1.0 / (255.0 * s * s);
  for (long r = 0; r < band.rows; r += s)
    for (long c = 0; c < band.cols; c += s) {
      uint32_t total = 0;
      for (uint32_t dy = 0; dy < s; ++dy)
        for (uint32_t dx = 0; dx < s; ++dx) total += std::min<uint32_t>(255, band.sum[(r + dy) * band.cols + c + dx]);
      const size_t px = size_t(x0 + c) / s, py = size_t(band.row0 + r) / s;
      out.coverage[py * out.width + px] = float(total * norm);
    }
}

}  // namespace

Affine2 glyphPlacement(double k, double originX, double originY, double radians) {
  const double c = std::cos(radians), s = std::sin(radians);
  // Turn in y-up units, then flip y: pixel = origin + k (c x - s y, -(s x + c y)).
  return {k * c, -k * s, -k * s, -k * c, originX, originY};
}

Vec2 apply(const Affine2& m, Vec2 p) { return {m.xx * p.x + m.xy * p.y + m.tx, m.yx * p.x + m.yy * p.y + m.ty}; }

Expected<CoverageImage> areaCoverage(std::span<const OutlinePlacement> outlines, uint32_t width, uint32_t height,
                                     const AreaCoverageOptions& options) {
  const uint32_t s = options.supersample;
  if (s < 1 || s > 16) return Error{"areaCoverage: supersample " + std::to_string(s) + " is not in 1..16"};
  if (!(options.maxChordError >= 0 && options.maxChordError < 1))
    return Error{"areaCoverage: maxChordError " + std::to_string(options.maxChordError) + " px is not in [0, 1)"};
  if (width == 0 || height == 0 || width > kMaxPixels || height > kMaxPixels)
    return Error{"areaCoverage: image " + std::to_string(width) + " x " + std::to_string(height) +
                 " px is empty or larger than 2^20 px a side"};
  const double rowsUp = double(s) * height;
  std::vector<FtGlyph> glyphs;
  for (size_t i = 0; i < outlines.size(); ++i) {
    if (!outlines[i].outline) return Error{"placement " + std::to_string(i) + ": no outline"};
    if (!finite(outlines[i].toPixel)) return Error{"placement " + std::to_string(i) + ": the map is not finite"};
    Expected<FtGlyph> g = toFreetype(outlines[i], i, s, rowsUp, options.maxChordError * s);
    if (!g) return Error{g.error()};
    glyphs.push_back(std::move(*g));
  }
  Library ft;
  if (FT_Init_FreeType(&ft.lib)) return Error{"areaCoverage: FreeType cannot start"};
  CoverageImage out{width, height, std::vector<float>(size_t(width) * height, 0.0f)};
  const uint32_t tileWidth = std::min(width, kTilePixels);
  const size_t rowBytes = size_t(tileWidth) * s * s * sizeof(uint16_t);  // one image row of a tile
  const uint32_t bandHeight = uint32_t(std::clamp<size_t>(kBandBytes / rowBytes, 1, height));
  Band band;
  for (uint32_t tx = 0; tx < width; tx += tileWidth)
    for (uint32_t ty = 0; ty < height; ty += bandHeight) {
      band.cols = long(std::min(tileWidth, width - tx)) * s;
      band.rows = long(std::min(bandHeight, height - ty)) * s;
      band.row0 = long(ty) * s;
      band.rowsUp = long(rowsUp);
      band.sum.resize(size_t(band.cols * band.rows));
      Status r = renderBand(ft.lib, glyphs, long(tx) * s, band);
      if (!r) return Error{r.error()};
      resolveBand(band, s, long(tx) * s, out);
    }
  return out;
}

double signedOutlineArea(const Outline& outline) {
  // Green's theorem: area = 1/2 closed integral of (x dy - y dx); per Bezier segment in terms of
  // cross products c_ij = cross(p_i, p_j) of its control points:
  //   line 1/2 c01; quadratic 1/6 (2 c01 + 2 c12 + c02);
  //   cubic 1/20 (6 c01 + 3 c02 + c03 + 3 c12 + 3 c13 + 6 c23).
  double twice = 0;  // twice the area
  for (const Contour& contour : outline.contours)
    for (const Segment& g : contour.segments) {
      const Vec2* p = g.p;
      if (g.kind == Segment::Line) twice += cross(p[0], p[1]);
      else if (g.kind == Segment::Quadratic)
        twice += (2 * cross(p[0], p[1]) + 2 * cross(p[1], p[2]) + cross(p[0], p[2])) / 3;
      else
        twice += (6 * cross(p[0], p[1]) + 3 * cross(p[0], p[2]) + cross(p[0], p[3]) + 3 * cross(p[1], p[2]) +
                  3 * cross(p[1], p[3]) + 6 * cross(p[2], p[3])) /
                 10;
    }
  return twice / 2;
}

}  // namespace meshtext
