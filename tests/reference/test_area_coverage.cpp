// FreeType's exact-area reference (areaCoverage) and the edge error (edgeError), each against
// something computed another way:
//  - FreeType's own 1x render of a glyph as FreeType loads it (FT_Load_Glyph,
//    FT_Outline_Get_Bitmap), placed on the 26.6 grid so both see the same points: reproduced
//    exactly at 1x; at 16x, straight-edged glyphs against their exact clipped area per pixel,
//    curved ones against the densely sampled exact inside test (FreeType's 1x render is itself
//    off the area, most on curves; the figures are printed);
//  - two overlapping squares against the analytic area of their union per pixel;
//  - a glyph's total coverage against its outline area (shoelace and Bezier area terms);
//  - the edge error on small synthetic images whose answers are worked out in the comments.
#include <gtest/gtest.h>

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_BITMAP_H
#include FT_OUTLINE_H

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "meshtext/reference.h"
#include "meshtext/text.h"
#include "support/fonts.h"

namespace meshtext {
namespace {

namespace fonts = test::fonts;

Outline glyphOf(const Font& font, char32_t codepoint) {
  Expected<GlyphOutline> g = loadGlyphOutline(font, glyphForCodepoint(font, codepoint));
  EXPECT_TRUE(g) << g.error();
  return g ? g->outline : Outline{};
}

// FreeType's plain render of glyph `id` as FreeType itself loads it (unhinted, unscaled),
// mapped by pixel = (k x + ox, oy - k y) with k, ox, oy multiples of 1/64 (exact in 26.6 and in
// 16.16 for the matrix): 0..1 coverage, top row first.
std::vector<float> freetypeRender(const char* path, char32_t codepoint, double k, double ox, double oy, uint32_t w,
                                  uint32_t h) {
  std::vector<float> out(size_t(w) * h, 0.0f);
  FT_Library lib;
  FT_Face face;
  EXPECT_EQ(FT_Init_FreeType(&lib), 0);
  EXPECT_EQ(FT_New_Face(lib, path, 0, &face), 0) << path;
  EXPECT_EQ(FT_Load_Glyph(face, FT_Get_Char_Index(face, codepoint), FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING), 0);
  FT_Outline& o = face->glyph->outline;
  FT_Matrix m{FT_Fixed(std::lround(k * 64 * 65536)), 0, 0, FT_Fixed(std::lround(k * 64 * 65536))};
  FT_Outline_Transform(&o, &m);                                                                // font units -> 26.6 px
  FT_Outline_Translate(&o, FT_Pos(std::lround(ox * 64)), FT_Pos(std::lround((h - oy) * 64)));  // y up from the bottom
  FT_Bitmap bm;
  FT_Bitmap_Init(&bm);
  std::vector<unsigned char> buf(size_t(w) * h, 0);
  bm.rows = h;
  bm.width = w;
  bm.pitch = int(w);
  bm.buffer = buf.data();
  bm.num_grays = 256;
  bm.pixel_mode = FT_PIXEL_MODE_GRAY;
  EXPECT_EQ(FT_Outline_Get_Bitmap(lib, &o, &bm), 0);
  for (size_t i = 0; i < buf.size(); ++i) out[i] = buf[i] / 255.0f;  // FreeType's bitmap rows go top to bottom
  FT_Done_Face(face);
  FT_Done_FreeType(lib);
  return out;
}

double maxDifference(const std::vector<float>& a, const std::vector<float>& b) {
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, double(std::abs(a[i] - b[i])));
  return worst;
}

struct GlyphCase {
  const char* font;
  char32_t codepoint;
  double size, ox, oy;  // px/em, origin (px)
};
// DejaVu Sans has 2048 units per em, Source Sans 3 1000: k = size / unitsPerEm is n/64 px per
// unit, exact in 26.6, for size = 32 n (DejaVu) and 15.625 n (Source Sans 3); origins on 1/64 px.
struct Rendered {
  Outline outline;
  uint32_t w = 0, h = 0;
  double k = 0;
  std::vector<float> freetype;  // FreeType's own 1x render
};
Rendered render(const GlyphCase& c) {
  Rendered r;
  Expected<Font> font = loadFont(c.font);
  EXPECT_TRUE(font) << font.error();
  if (!font) return r;
  r.outline = glyphOf(*font, c.codepoint);
  r.k = c.size / font->unitsPerEm;
  r.w = r.h = uint32_t(c.size * 1.6);
  r.freetype = freetypeRender(c.font, c.codepoint, r.k, c.ox, c.oy, r.w, r.h);
  return r;
}

// Coverage of pixel (x, y) by dense sampling (64 x 64 points) of the exact inside test.
double sampledArea(const Outline& o, const Affine2& m, uint32_t x, uint32_t y) {
  const double det = m.xx * m.yy - m.xy * m.yx;
  int inside = 0;
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 64; ++i) {
      const double px = x + (i + 0.5) / 64 - m.tx, py = y + (j + 0.5) / 64 - m.ty;
      inside += insideOutline(o, {(m.yy * px - m.xy * py) / det, (m.xx * py - m.yx * px) / det});
    }
  return inside / 4096.0;
}

// Exact area of a straight-edged outline (non-overlapping contours) within pixel (x, y): each
// contour, placed, clipped to the pixel square (Sutherland-Hodgman: a convex window keeps the
// signed area of the intersection), its signed area summed.
double clippedArea(const Outline& o, const Affine2& m, uint32_t x, uint32_t y) {
  double total = 0;
  for (const Contour& c : o.contours) {
    std::vector<Vec2> poly;
    for (const Segment& s : c.segments) poly.push_back(apply(m, s.p[0]));
    // Keep the side where k * (p[axis] - bound) >= 0, for the four sides of the square.
    const int axes[4] = {0, 0, 1, 1};
    const double bounds[4] = {double(x), x + 1.0, double(y), y + 1.0}, sides[4] = {1, -1, 1, -1};
    for (int e = 0; e < 4 && !poly.empty(); ++e) {
      auto dist = [&](Vec2 p) { return sides[e] * ((axes[e] ? p.y : p.x) - bounds[e]); };
      std::vector<Vec2> out;
      for (size_t i = 0; i < poly.size(); ++i) {
        const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
        const double da = dist(a), db = dist(b);
        if (da >= 0) out.push_back(a);
        if ((da >= 0) != (db >= 0)) out.push_back(lerp(a, b, da / (da - db)));
      }
      poly = out;
    }
    for (size_t i = 0; i < poly.size(); ++i) total += cross(poly[i], poly[(i + 1) % poly.size()]) / 2;
  }
  return std::abs(total);
}

// (a) Straight-edged glyphs: at 1x without cutting curves the reference is FreeType's render
// itself (the same points, the same rasterizer); at 16x it is the exact pixel area within 1/255.
// FreeType's 1x render is within 2/255 of it here (it stores 256 a, clamped to 255, as a
// coverage out of 255); printed, not asserted.
TEST(AreaCoverage, StraightGlyphAt16xIsTheExactArea) {
  const GlyphCase cases[] = {{fonts::kDejaVuSans, U'N', 32, 3 + 17 / 64.0, 30 + 41 / 64.0},
                             {fonts::kDejaVuSans, U'W', 64, 2 + 5 / 64.0, 55 + 3 / 64.0},
                             {fonts::kDejaVuSans, U'k', 32, 1 + 33 / 64.0, 27 + 60 / 64.0},
                             {fonts::kSourceSans3, U'E', 31.25, 2 + 9 / 64.0, 33 + 1 / 64.0},
                             {fonts::kSourceSans3, U'K', 15.625, 1 + 50 / 64.0, 17 + 22 / 64.0}};
  for (const GlyphCase& c : cases) {
    const Rendered r = render(c);
    for (const Contour& k : r.outline.contours)
      for (const Segment& s : k.segments) ASSERT_EQ(s.kind, Segment::Line) << "U+" << std::hex << unsigned(c.codepoint);
    const Affine2 m = glyphPlacement(r.k, c.ox, c.oy);
    const OutlinePlacement placed[1] = {{&r.outline, m}};
    Expected<CoverageImage> at1 = areaCoverage(placed, r.w, r.h, {1, 0});
    Expected<CoverageImage> at16 = areaCoverage(placed, r.w, r.h);
    ASSERT_TRUE(at1 && at16);
    double inked = 0, worst16 = 0, worstFt = 0;
    for (uint32_t y = 0; y < r.h; ++y)
      for (uint32_t x = 0; x < r.w; ++x) {
        const size_t i = size_t(y) * r.w + x;
        const double exact = clippedArea(r.outline, m, x, y);
        inked += exact;
        worst16 = std::max(worst16, std::abs(at16->coverage[i] - exact));
        worstFt = std::max(worstFt, std::abs(r.freetype[i] - exact));
      }
    const double d1 = maxDifference(at1->coverage, r.freetype);
    std::printf("[straight U+%04X %gpx] ink %.1f px^2; max |coverage - exact area|: 16x %.5f, FreeType 1x %.5f; "
                "max |1x - FreeType| = %.5f\n",
                unsigned(c.codepoint), c.size, inked, worst16, worstFt, d1);
    EXPECT_GT(inked, 20.0);
    EXPECT_LE(d1, 1e-6) << "the same outline through the same rasterizer";
    EXPECT_LE(worst16, 1.0 / 255) << "U+" << std::hex << unsigned(c.codepoint);
  }
}

// (a') Curved glyphs. FreeType's plain 1x render of the same points is reproduced exactly by
// {1, 0} (Source Sans 3: the cubics pass through unchanged; DejaVu's implied on-curve points are
// whole font units in meshtext's outlines, exact midpoints in FreeType's own, so not compared).
// Its flattening, though, is far from the area: the 16x reference with cut curves stays within
// 0.02 of the densely sampled area of each pixel (the sampling itself is within 1/64), where
// FreeType's 1x render is printed for comparison.
TEST(AreaCoverage, CurvedGlyphAt16xIsTheExactArea) {
  const GlyphCase cases[] = {{fonts::kDejaVuSans, U'g', 32, 3 + 17 / 64.0, 30 + 41 / 64.0},
                             {fonts::kDejaVuSans, U'&', 64, 2 + 5 / 64.0, 55 + 3 / 64.0},
                             {fonts::kSourceSans3, U'S', 31.25, 2 + 9 / 64.0, 33 + 1 / 64.0},
                             {fonts::kSourceSans3, U'@', 15.625, 1 + 50 / 64.0, 17 + 22 / 64.0}};
  for (const GlyphCase& c : cases) {
    const Rendered r = render(c);
    const Affine2 m = glyphPlacement(r.k, c.ox, c.oy);
    const OutlinePlacement placed[1] = {{&r.outline, m}};
    Expected<CoverageImage> at1 = areaCoverage(placed, r.w, r.h, {1, 0});
    Expected<CoverageImage> at16 = areaCoverage(placed, r.w, r.h);
    ASSERT_TRUE(at1 && at16);
    double worst16 = 0, worstFt = 0;
    for (uint32_t y = 0; y < r.h; ++y)
      for (uint32_t x = 0; x < r.w; ++x) {
        const size_t i = size_t(y) * r.w + x;
        if ((r.freetype[i] == 0 || r.freetype[i] == 1) && (at16->coverage[i] == 0 || at16->coverage[i] == 1)) continue;
        const double exact = sampledArea(r.outline, m, x, y);
        worst16 = std::max(worst16, std::abs(at16->coverage[i] - exact));
        worstFt = std::max(worstFt, std::abs(r.freetype[i] - exact));
      }
    const double d1 = maxDifference(at1->coverage, r.freetype);
    std::printf("[curved U+%04X %gpx] max |coverage - sampled area|: 16x %.4f, FreeType 1x %.4f; "
                "max |1x - FreeType| = %.5f\n",
                unsigned(c.codepoint), c.size, worst16, worstFt, d1);
    EXPECT_LE(worst16, 0.02) << "U+" << std::hex << unsigned(c.codepoint);
    if (std::string(c.font) == fonts::kSourceSans3) {
      EXPECT_LE(d1, 1e-6) << "the same cubics, the same rasterizer";
    }
  }
}

// Length of [a0, a1) within [b0, b1).
double overlap(double a0, double a1, double b0, double b1) {
  return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
}

Contour square(double x0, double y0, double x1, double y1) {
  Contour c;
  const Vec2 p[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  for (int i = 0; i < 4; ++i) c.segments.push_back({Segment::Line, {p[i], p[(i + 1) % 4]}});
  return c;
}

// (b) Two squares of one direction in one outline, overlapping: the union's exact area per
// pixel (identity map: pixel = unit). A 1x render overshoots where a pixel holds both
// uncovered and doubly covered parts; 16x is within 1/255 everywhere.
TEST(AreaCoverage, OverlappingSquaresGiveTheUnionsArea) {
  const double a[4] = {1.3, 1.3, 5.7, 5.7}, b[4] = {3.1, 2.2, 8.45, 6.9};
  Outline o;
  o.contours = {square(a[0], a[1], a[2], a[3]), square(b[0], b[1], b[2], b[3])};
  const uint32_t w = 10, h = 9;
  const OutlinePlacement placed[1] = {{&o, Affine2{}}};
  Expected<CoverageImage> at16 = areaCoverage(placed, w, h);
  Expected<CoverageImage> at1 = areaCoverage(placed, w, h, {1});
  ASSERT_TRUE(at16 && at1);
  double worst16 = 0, worst1 = 0;
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      auto inside = [&](const double* s) { return overlap(x, x + 1, s[0], s[2]) * overlap(y, y + 1, s[1], s[3]); };
      const double both = overlap(x, x + 1, std::max(a[0], b[0]), std::min(a[2], b[2])) *
                          overlap(y, y + 1, std::max(a[1], b[1]), std::min(a[3], b[3]));
      const double exact = inside(a) + inside(b) - both;
      worst16 = std::max(worst16, std::abs(at16->coverage[y * w + x] - exact));
      worst1 = std::max(worst1, std::abs(at1->coverage[y * w + x] - exact));
    }
  std::printf("[squares] max |coverage - union area|: 16x %.5f, 1x %.5f\n", worst16, worst1);
  EXPECT_LE(worst16, 1.0 / 255);
  EXPECT_GT(worst1, 0.05) << "a 1x render overshoots at the overlap's corners (why 16x)";
}

// (c) The sum of a glyph's coverage is its area in pixels^2 (TrueType quadratics, CFF cubics;
// turned and shifted off the pixel grid).
TEST(AreaCoverage, TotalCoverageIsTheOutlineArea) {
  struct Case {
    const char* font;
    char32_t codepoint;
  };
  const Case cases[] = {{fonts::kDejaVuSans, U'g'},
                        {fonts::kDejaVuSerif, U'&'},
                        {fonts::kSourceSans3, U'S'},
                        {fonts::kSourceSans3, U'@'}};
  for (const Case& c : cases) {
    Expected<Font> font = loadFont(c.font);
    ASSERT_TRUE(font) << font.error();
    const Outline outline = glyphOf(*font, c.codepoint);
    for (double size : {12.0, 16.0, 24.0, 57.3}) {
      const double k = size / font->unitsPerEm;
      const OutlinePlacement placed[1] = {{&outline, glyphPlacement(k, 0.37 * size, 1.13 * size, 0.122)}};
      const uint32_t side = uint32_t(std::ceil(1.8 * size));
      Expected<CoverageImage> img = areaCoverage(placed, side, side);
      ASSERT_TRUE(img) << img.error();
      double total = 0;
      for (float v : img->coverage) total += v;
      const double area = std::abs(signedOutlineArea(outline)) * k * k;
      std::printf("[area U+%04X %gpx] coverage %.3f px^2, outline %.3f px^2 (%+.4f%%)\n", unsigned(c.codepoint), size,
                  total, area, 100 * (total - area) / area);
      EXPECT_NEAR(total, area, 1e-3 * area) << c.font << " U+" << std::hex << unsigned(c.codepoint);
    }
  }
}

TEST(AreaCoverage, CubicAreaTermsAreExact) {
  // The unit circle's quarter arcs as cubics (kappa = 0.5522847498): area pi within the
  // approximation's 2.7e-4 relative radial error, i.e. within 6e-4 relative area; the square
  // made of straight cubics (controls on the chords at thirds) exactly 4.
  const double kk = 0.5522847498;
  Outline circle;
  circle.contours.push_back({{{Segment::Cubic, {{1, 0}, {1, kk}, {kk, 1}, {0, 1}}},
                              {Segment::Cubic, {{0, 1}, {-kk, 1}, {-1, kk}, {-1, 0}}},
                              {Segment::Cubic, {{-1, 0}, {-1, -kk}, {-kk, -1}, {0, -1}}},
                              {Segment::Cubic, {{0, -1}, {kk, -1}, {1, -kk}, {1, 0}}}}});
  EXPECT_NEAR(signedOutlineArea(circle), std::numbers::pi, 6e-4 * std::numbers::pi);
  Outline sq;
  Contour c;
  const Vec2 p[4] = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  for (int i = 0; i < 4; ++i) {
    const Vec2 a = p[i], b = p[(i + 1) % 4];
    c.segments.push_back({Segment::Cubic, {a, lerp(a, b, 1.0 / 3), lerp(a, b, 2.0 / 3), b}});
  }
  sq.contours = {c};
  EXPECT_DOUBLE_EQ(signedOutlineArea(sq), 4.0);
}

TEST(AreaCoverage, BadInputIsNamed) {
  Outline o;
  o.contours = {square(1, 1, 3, 3)};
  o.contours[0].segments[2].p[0] = {3, 2.5};  // a gap before segment 2
  const OutlinePlacement placed[1] = {{&o, Affine2{}}};
  Expected<CoverageImage> gap = areaCoverage(placed, 4, 4);
  ASSERT_FALSE(gap);
  EXPECT_NE(gap.error().find("placement 0, contour 0, segment 2: starts at (3, 2.5)"), std::string::npos)
      << gap.error();
  const OutlinePlacement far[1] = {{&o, glyphPlacement(1e7, 0, 0)}};
  Expected<CoverageImage> big = areaCoverage(far, 4, 4);
  ASSERT_FALSE(big);
  EXPECT_NE(big.error().find("2^20 px"), std::string::npos) << big.error();
  EXPECT_FALSE(areaCoverage({}, 0, 4));
  EXPECT_FALSE(areaCoverage({}, 4, 4, {17}));
}

// A run wider than one tile (2000 px) and taller than one band: tiles and bands join without
// seams: the same glyph placed in every tile and band gives the same coverage sum.
TEST(AreaCoverage, TilesAndBandsJoinWithoutSeams) {
  Expected<Font> font = loadFont(fonts::kDejaVuSans);
  ASSERT_TRUE(font) << font.error();
  const Outline g = glyphOf(*font, U'O');
  const double size = 40, k = size / font->unitsPerEm;
  std::vector<OutlinePlacement> placed;
  for (double x : {10.0, 1985.0, 3990.0})  // across the tile borders at 2000 and 4000
    for (double y : {45.0, 120.0}) placed.push_back({&g, glyphPlacement(k, x, y)});
  Expected<CoverageImage> img = areaCoverage(placed, 4100, 140);
  ASSERT_TRUE(img) << img.error();
  double total = 0;
  for (float v : img->coverage) total += v;
  const double area = std::abs(signedOutlineArea(g)) * k * k * placed.size();
  EXPECT_NEAR(total, area, 1e-3 * area);
}

// ---- edgeError ------------------------------------------------------------------------------

// 5 x 5 luminance, black on white. Reference: (2,2) = 128 (the one partial pixel), (1,2) = 0.
// Ours: (2,2) = 103 and (3,2) = 230 (25 off each, both in the 3 x 3 edge set), (0,0) = 200
// (outside the set: ink only).
//   maeEdge = (25 + 25) / 255 / 1 partial pixel = 0.196078; max = p99 = 25/255 (the 9th of 9);
//   ink: reference (127 + 255) / 255, ours (152 + 255 + 25 + 55) / 255: ratio 487/382.
TEST(EdgeError, HandComputedSmallImage) {
  std::vector<uint8_t> ref(25, 255), ours(25, 255);
  ref[2 * 5 + 2] = 128;
  ref[2 * 5 + 1] = 0;
  ours[2 * 5 + 2] = 103;
  ours[2 * 5 + 1] = 0;
  ours[2 * 5 + 3] = 230;
  ours[0] = 200;
  Expected<EdgeError> e = edgeError({ours, 5, 5, 1}, {ref, 5, 5, 1}, {{0}, {255}});
  ASSERT_TRUE(e) << e.error();
  EXPECT_EQ(e->partialPixels, 1u);
  EXPECT_EQ(e->edgePixels, 9u);
  EXPECT_NEAR(e->maeEdge, 50.0 / 255, 1e-12);
  EXPECT_NEAR(e->p99, 25.0 / 255, 1e-12);
  EXPECT_NEAR(e->max, 25.0 / 255, 1e-12);
  EXPECT_NEAR(e->inkRatio, 487.0 / 382, 1e-12);
  EXPECT_EQ(formatEdgeError(*e), "mae_edge=0.1961 p99=0.0980 max=0.0980 ink_ratio=1.2749 edge_pixels=9");
}

// 102 x 3, white on black (fg 255, bg 0): the middle row's x = 1..100 partial (100), so the
// edge set is all 306 pixels. Ours differs by 10, 20, 30, 40, 50 at five pixels of the middle row.
//   maeEdge = 150/255 / 100 = 0.0058824; p99: the ceil(0.99 * 306) = 303rd smallest of
//   301 zeros and 10, 20, 30, 40, 50 is 20/255; max 50/255; ink 100 * 100 + 150 over 100 * 100.
TEST(EdgeError, PercentileIsTheNearestRank) {
  std::vector<uint8_t> ref(306, 0);
  for (int x = 1; x <= 100; ++x) ref[102 + x] = 100;
  std::vector<uint8_t> ours = ref;
  for (int i = 0; i < 5; ++i) ours[102 + 10 + 7 * i] = uint8_t(100 + 10 * (i + 1));
  Expected<EdgeError> e = edgeError({ours, 102, 3, 1}, {ref, 102, 3, 1}, {{255}, {0}});
  ASSERT_TRUE(e) << e.error();
  EXPECT_EQ(e->partialPixels, 100u);
  EXPECT_EQ(e->edgePixels, 306u);
  EXPECT_NEAR(e->maeEdge, 150.0 / 255 / 100, 1e-12);
  EXPECT_NEAR(e->p99, 20.0 / 255, 1e-12);
  EXPECT_NEAR(e->max, 50.0 / 255, 1e-12);
  EXPECT_NEAR(e->inkRatio, 10150.0 / 10000, 1e-12);
}

// RGBA, red-ish text on a dark blue-grey: the metric reads R (contrast 180, the largest).
// Coverage 0.5 composites to (110, 35, 35, 255); a pixel 18 off in R is 0.1 off.
TEST(EdgeError, RgbaUsesTheChannelOfLargestContrast) {
  const TextColors colors{{200, 30, 10, 255}, {20, 40, 60, 255}};
  const CoverageImage cov{3, 1, {0.0f, 0.5f, 1.0f}};
  const std::vector<uint8_t> ref = compositeCoverage(cov, colors, 4);
  const std::vector<uint8_t> expect = {20, 40, 60, 255, 110, 35, 35, 255, 200, 30, 10, 255};
  EXPECT_EQ(ref, expect);
  std::vector<uint8_t> ours = ref;
  ours[4] = 128;  // R of the partial pixel: 18 / 180 = 0.1 off
  ours[5] = 0;    // G changes too, but is not read
  Expected<EdgeError> e = edgeError({ours, 3, 1, 4}, {ref, 3, 1, 4}, colors);
  ASSERT_TRUE(e) << e.error();
  EXPECT_EQ(e->edgePixels, 3u);
  EXPECT_NEAR(e->maeEdge, 0.1, 1e-12);
  EXPECT_NEAR(e->max, 0.1, 1e-12);
  EXPECT_NEAR(e->inkRatio, (0.6 + 1.0) / 1.5, 1e-12);
}

TEST(EdgeError, BadInputIsNamed) {
  const std::vector<uint8_t> a(16, 255), b(12, 255), inked = {0, 255, 255, 255};
  Expected<EdgeError> size = edgeError({a, 4, 4, 1}, {b, 4, 3, 1}, {});
  ASSERT_FALSE(size);
  EXPECT_NE(size.error().find("the image is 4 x 4 x 1, the reference 4 x 3 x 1"), std::string::npos) << size.error();
  EXPECT_FALSE(edgeError({a, 4, 4, 1}, {a, 4, 4, 1}, {{255}, {255}}));  // fg = bg
  EXPECT_FALSE(edgeError({a, 4, 4, 1}, {a, 4, 4, 1}, {}));              // no ink
  EXPECT_FALSE(edgeError({a, 4, 4, 2}, {a, 4, 4, 2}, {}));              // 2 channels
  EXPECT_FALSE(edgeError({a, 5, 4, 1}, {a, 5, 4, 1}, {}));              // wrong byte count
  EXPECT_TRUE(edgeError({inked, 2, 2, 1}, {inked, 2, 2, 1}, {}));       // valid: no partial pixels
}

}  // namespace
}  // namespace meshtext
