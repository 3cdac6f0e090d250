// Clip paths and group opacity on the CPU, from the specifications' definitions: CSS Masking 1
// §6 (clip-path, clipPathUnits, clip-rule; a clip path is the union of its children, cut by
// its own clip-path and each child by its own) and SVG 1.1 §14.5 (group opacity: the group
// drawn as one layer, faded once). Each drawing is checked by exact areas of its shapes (the
// builder's partition, meshArea) against closed forms, and by point tests: the exact winding
// number of every shape's outline (modules/reference) against the definition written out
// here (inside the shape and inside the clip). Images against rsvg-convert: test_vector's
// SvgGolden (clip-paths.svg, group-opacity.svg).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>

#include "meshtext/reference.h"
#include "meshtext/vector.h"

namespace meshtext::test {
namespace {

constexpr double kPi = std::numbers::pi;

Drawing parseOk(const std::string& body) {
  const std::string text = "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 100 100'>\n" + body + "\n</svg>\n";
  Expected<Drawing> d = parseSvg(text, "clip.svg");
  EXPECT_TRUE(d) << d.error();
  return d ? *d : Drawing{};
}

double area(const Outline& o) {
  MeshOptions mo;
  mo.tolerance = 1e-3;
  Expected<GlyphMesh> m = buildGlyphMesh(o, mo);
  EXPECT_TRUE(m) << m.error();
  return m ? meshArea(*m) : 0;
}

double totalArea(const Drawing& d) {
  double a = 0;
  for (const VectorShape& s : d.shapes) a += area(s.outline);
  return a;
}

std::string allWarnings(const Drawing& d) {
  std::string all;
  for (const std::string& w : d.warnings) all += w + "\n";
  return all;
}

// Over a grid of points (offset from the grid of the test shapes' corners), how many times the
// drawing covers each point against `expected` (how many it should: 0 or 1 for a clip, the
// number of disjoint cells of a layer is 1); returns the points that disagree. Points within
// `margin` of a curve can differ by the curve tolerance: `nearEdge` skips them.
int disagreements(
    const Drawing& d, const std::function<int(Vec2)>& expected,
    const std::function<bool(Vec2)>& nearEdge = [](Vec2) { return false; }) {
  int bad = 0;
  for (double y = 0.37; y < 100; y += 1.01)
    for (double x = 0.29; x < 100; x += 1.03) {
      const Vec2 p{x, y};
      if (nearEdge(p)) continue;
      int covered = 0;
      for (const VectorShape& s : d.shapes) covered += insideOutline(s.outline, p);
      if (covered != expected(p)) ++bad;
    }
  return bad;
}

Vec2 quadPoint(Vec2 a, Vec2 c, Vec2 b, double t) { return (1 - t) * (1 - t) * a + 2 * (1 - t) * t * c + t * t * b; }

bool inRect(Vec2 p, double x0, double y0, double x1, double y1) { return p.x > x0 && p.x < x1 && p.y > y0 && p.y < y1; }
double dist(Vec2 p, double cx, double cy) { return std::hypot(p.x - cx, p.y - cy); }

// ---- regions --------------------------------------------------------------------------------

// Two regions on either side of one quadratic, each with that curve cut at other points (what
// the cells of a layer or a clip leave: pieces of one curve split by blossoming at different
// parameters). Resolved together, the shared stretch is one coincident group: the union is the
// sum of the areas, and the curve is split only where the other side cut it, not subdivided
// down to eps along its length.
TEST(SvgRegions, PiecesOfOneCurveCutDifferentlyAreCoincident) {
  const Vec2 a{0, 0}, c{50, 80}, b{100, 0};
  auto piece = [&](double t0, double t1) {
    const Vec2 p0 = quadPoint(a, c, b, t0), p1 = quadPoint(a, c, b, t1);
    const Vec2 pc = (1 - t0) * (1 - t1) * a + ((1 - t0) * t1 + t0 * (1 - t1)) * c + t0 * t1 * b;  // blossom
    return Segment{Segment::Quadratic, {p0, pc, p1, {}}};
  };
  auto reversed = [](Segment s) {
    std::swap(s.p[0], s.p[2]);
    return s;
  };
  Outline o;
  // Below the curve (to y = -20): the curve cut at 0.3; above it (to y = 60): cut at 0.7.
  o.contours.push_back({{{Segment::Line, {{0, -20}, {100, -20}, {}, {}}},
                         {Segment::Line, {{100, -20}, b, {}, {}}},
                         reversed(piece(0.3, 1)),
                         reversed(piece(0, 0.3)),
                         {Segment::Line, {a, {0, -20}, {}, {}}}}});
  o.contours.push_back({{piece(0, 0.7),
                         piece(0.7, 1),
                         {Segment::Line, {b, {100, 60}, {}, {}}},
                         {Segment::Line, {{100, 60}, {0, 60}, {}, {}}},
                         {Segment::Line, {{0, 60}, a, {}, {}}}}});
  MeshStats stats;
  Expected<GlyphMesh> m = buildGlyphMesh(o, MeshOptions{}, &stats);
  ASSERT_TRUE(m) << m.error();
  EXPECT_NEAR(meshArea(*m), 100 * 80, 1e-6) << "the two sides fill the rectangle";
  EXPECT_LE(stats.intersections, 2u) << "the curve split where the other side cut it (t = 0.3, 0.7), nowhere else";
}

// ---- clip-path ------------------------------------------------------------------------------

TEST(SvgClip, AShapeCutToACircle) {
  // A 40 x 40 square clipped by a circle of radius 16 inside it: the circle's area.
  const Drawing d = parseOk("<clipPath id='c'><circle cx='50' cy='50' r='16'/></clipPath>"
                            "<rect x='30' y='30' width='40' height='40' fill='red' clip-path='url(#c)'/>");
  ASSERT_EQ(d.shapes.size(), 1u) << allWarnings(d);
  EXPECT_TRUE(d.warnings.empty()) << allWarnings(d);
  // Circles are quadratics within the drawing's tolerance (100 / 8000): area within the
  // perimeter times it.
  EXPECT_NEAR(area(d.shapes[0].outline), kPi * 16 * 16, 2 * kPi * 16 * d.tolerance);
  // A circle reaching out of the square: the square's part of it (a disc of radius 25 centred
  // on the square's corner (30, 30) covers a quarter of itself inside the square).
  const Drawing q = parseOk("<clipPath id='c'><circle cx='30' cy='30' r='25'/></clipPath>"
                            "<rect x='30' y='30' width='40' height='40' clip-path=\"url('#c')\"/>");
  ASSERT_EQ(q.shapes.size(), 1u);
  EXPECT_NEAR(area(q.shapes[0].outline), kPi * 25 * 25 / 4, 2 * kPi * 25 / 4 * q.tolerance);
  EXPECT_EQ(disagreements(
                q, [](Vec2 p) { return int(inRect(p, 30, 30, 70, 70) && dist(p, 30, 30) < 25); },
                [](Vec2 p) { return std::abs(dist(p, 30, 30) - 25) < 0.05; }),
            0);
}

TEST(SvgClip, SeveralShapesAreTheirUnionEachWithItsClipRule) {
  // Two overlapping squares (union: 2 * 400 - 100) and an even-odd ring (a square with a hole)
  // on a rectangle that covers all of them.
  const Drawing d = parseOk("<clipPath id='c'>"
                            "<rect x='10' y='10' width='20' height='20'/><rect x='20' y='20' width='20' height='20'/>"
                            "<path d='M50 10 H90 V50 H50 Z M60 20 H80 V40 H60 Z' clip-rule='evenodd'/>"
                            "<path d='M50 60 H90 V90 H50 Z M60 70 H80 V80 H60 Z'/>"
                            "</clipPath>"
                            "<rect width='100' height='100' fill='blue' clip-path='url(#c)'/>");
  ASSERT_EQ(d.shapes.size(), 1u) << allWarnings(d);
  EXPECT_NEAR(area(d.shapes[0].outline), 700 + (1600 - 400) + 1200, 1e-6)
      << "the last path is nonzero (the initial clip-rule): no hole";
  auto expected = [](Vec2 p) {
    return int(inRect(p, 10, 10, 30, 30) || inRect(p, 20, 20, 40, 40) ||
               (inRect(p, 50, 10, 90, 50) && !inRect(p, 60, 20, 80, 40)) || inRect(p, 50, 60, 90, 90));
  };
  EXPECT_EQ(disagreements(d, expected), 0);
  // clip-rule is inherited from the clipPath; fill-rule does not matter in a clip.
  const Drawing e = parseOk("<clipPath id='c' clip-rule='evenodd'><path d='M0 0 H40 V40 H0 Z M10 10 H30 V30 H10 Z' "
                            "fill-rule='nonzero'/></clipPath><rect width='100' height='100' clip-path='url(#c)'/>");
  ASSERT_EQ(e.shapes.size(), 1u);
  EXPECT_NEAR(area(e.shapes[0].outline), 1200, 1e-6);
}

TEST(SvgClip, UnitsAndTransforms) {
  // objectBoundingBox: the clip's unit square is the element's box (here 20..80 x 40..60).
  const Drawing b = parseOk("<clipPath id='c' clipPathUnits='objectBoundingBox'>"
                            "<rect x='0.25' y='0' width='0.5' height='0.5'/></clipPath>"
                            "<rect x='20' y='40' width='60' height='20' clip-path='url(#c)'/>");
  ASSERT_EQ(b.shapes.size(), 1u) << allWarnings(b);
  EXPECT_EQ(disagreements(b, [](Vec2 p) { return int(inRect(p, 35, 40, 65, 50)); }), 0);
  // The box of a group is that of its children's fill geometry in the group's user space
  // (strokes and fill="none" aside), here with the group's transform: (10..50) x (10..30)
  // in the group's units, then scaled by 2 into the root.
  const Drawing g = parseOk("<clipPath id='c' clipPathUnits='objectBoundingBox'>"
                            "<rect width='0.5' height='1'/></clipPath>"
                            "<g clip-path='url(#c)' transform='scale(2)'>"
                            "<rect x='10' y='10' width='20' height='20' fill='none' stroke='black' stroke-width='4'/>"
                            "<rect x='30' y='10' width='20' height='20'/></g>");
  ASSERT_EQ(g.shapes.size(), 1u) << "the filled square lies right of the clip: " << allWarnings(g);
  EXPECT_TRUE(g.shapes[0].stroke);
  EXPECT_NEAR(area(g.shapes[0].outline), 4 * (20 * 20 - 16 * 16), 1e-6)
      << "the stroke's inner half: the box is the fill geometry's, 10..30 x 10..30 in the group";
  // userSpaceOnUse: the user space of the element (its transform applied), then the clipPath's.
  const Drawing u = parseOk("<clipPath id='c' transform='translate(10 0)'><rect width='10' height='100'/></clipPath>"
                            "<rect width='100' height='100' transform='translate(20 0)' clip-path='url(#c)'/>");
  ASSERT_EQ(u.shapes.size(), 1u);
  EXPECT_EQ(disagreements(u, [](Vec2 p) { return int(inRect(p, 30, 0, 40, 100)); }), 0);
  // A clip on a stroke cuts the stroke's outline.
  const Drawing s = parseOk("<clipPath id='c'><rect x='0' y='0' width='50' height='100'/></clipPath>"
                            "<path d='M20 50 H80' stroke='black' stroke-width='10' clip-path='url(#c)'/>");
  ASSERT_EQ(s.shapes.size(), 1u);
  EXPECT_TRUE(s.shapes[0].stroke);
  EXPECT_NEAR(area(s.shapes[0].outline), 30 * 10, 1e-6);
}

TEST(SvgClip, NestedClipsIntersect) {
  // clip-path on the clipPath (CSS Masking 1 §6.2: the clip region is cut by it) and on a child
  // of it (that child's region is cut), and a clip on a group whose child has its own.
  const Drawing d = parseOk("<clipPath id='disc'><circle cx='50' cy='50' r='30'/></clipPath>"
                            "<clipPath id='low'><rect y='60' width='100' height='40'/></clipPath>"
                            "<clipPath id='a' clip-path='url(#disc)'><rect width='50' height='100'/>"
                            "<rect x='50' width='50' height='100' clip-path='url(#low)'/></clipPath>"
                            "<rect width='100' height='100' clip-path='url(#a)'/>");
  ASSERT_EQ(d.shapes.size(), 1u) << allWarnings(d);
  auto expected = [](Vec2 p) { return int(dist(p, 50, 50) < 30 && (p.x < 50 || p.y > 60)); };
  auto nearCircle = [](Vec2 p) { return std::abs(dist(p, 50, 50) - 30) < 0.05; };
  EXPECT_EQ(disagreements(d, expected, nearCircle), 0);
  const Drawing g = parseOk("<clipPath id='disc'><circle cx='50' cy='50' r='30'/></clipPath>"
                            "<clipPath id='left'><rect width='50' height='100'/></clipPath>"
                            "<g clip-path='url(#disc)'><rect width='100' height='100' clip-path='url(#left)'/>"
                            "<rect x='60' y='0' width='40' height='100'/></g>");
  ASSERT_EQ(g.shapes.size(), 2u);
  EXPECT_EQ(disagreements(
                g, [](Vec2 p) { return int(dist(p, 50, 50) < 30 && (p.x < 50 || p.x > 60)); }, nearCircle),
            0);
}

TEST(SvgClip, UseInAClipAndWhatIsLeftOut) {
  // A <use> of a shape counts with the use's x, y and transform; hidden and display: none
  // children and a <g> (not allowed in a clipPath) add nothing; fill and stroke do not matter.
  const Drawing d =
      parseOk("<defs><rect id='r' width='10' height='10'/></defs>"
              "<clipPath id='c'><use href='#r' x='10' y='10'/><use href='#r' x='30' transform='scale(1 2)'/>"
              "<rect x='60' width='10' height='10' visibility='hidden'/>"
              "<rect x='70' width='10' height='10' display='none'/>"
              "<g><rect x='80' width='10' height='10'/></g>"
              "<rect x='40' y='40' width='10' height='10' fill='none' stroke='red' stroke-width='9'/>"
              "</clipPath><rect width='100' height='100' clip-path='url(#c)'/>");
  ASSERT_EQ(d.shapes.size(), 1u);
  auto expected = [](Vec2 p) {
    return int(inRect(p, 10, 10, 20, 20) || inRect(p, 30, 0, 40, 20) || inRect(p, 40, 40, 50, 50));
  };
  EXPECT_EQ(disagreements(d, expected), 0);
  EXPECT_EQ(allWarnings(d), "clip.svg:2: <g> cannot be part of a clipPath, ignored\n");
}

TEST(SvgClip, EmptyClipsAndBadReferences) {
  // An empty clipPath clips everything away; so does objectBoundingBox on an element without
  // area (a horizontal line's box has no height).
  EXPECT_TRUE(parseOk("<clipPath id='c'/><rect width='10' height='10' clip-path='url(#c)'/>").shapes.empty());
  EXPECT_TRUE(parseOk("<clipPath id='c' clipPathUnits='objectBoundingBox'><rect width='1' height='1'/></clipPath>"
                      "<path d='M0 5 H50' stroke='black' clip-path='url(#c)'/>")
                  .shapes.empty());
  // A reference to nothing, to something that is not a clipPath, a cycle, a basic shape: drawn
  // unclipped, each with a warning (a clip path's own warnings are given once).
  Expected<Drawing> d = parseSvg("<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 100 100'>\n"
                                 "<rect id='r' width='10' height='10' clip-path='url(#none)'/>\n"
                                 "<rect width='10' height='10' clip-path='url(#r)'/>\n"
                                 "<clipPath id='a' clip-path='url(#b)'><rect width='5' height='5'/></clipPath>\n"
                                 "<clipPath id='b' clip-path='url(#a)'><rect width='5' height='5'/></clipPath>\n"
                                 "<rect width='10' height='10' clip-path='url(#a)'/>\n"
                                 "<rect width='10' height='10' clip-path='circle(5px)'/>\n"
                                 "<clipPath id='u' clipPathUnits='bogus'><rect width='5' height='5'/></clipPath>\n"
                                 "<rect width='10' height='10' clip-path='url(#u)'/>\n"
                                 "<rect width='10' height='10' clip-path='url(#u)'/>\n"
                                 "</svg>",
                                 "bad.svg");
  ASSERT_TRUE(d) << d.error();
  EXPECT_EQ(allWarnings(*d), "bad.svg:2: clip-path: '#none' names no element, not clipped\n"
                             "bad.svg:3: clip-path: '#r' is not a <clipPath>, not clipped\n"
                             "bad.svg:6: clip-path: the clip path refers to itself, not clipped\n"
                             "bad.svg:7: clip-path shapes (only url(#id) is read) not supported, skipped\n"
                             "bad.svg:8: clipPathUnits: unknown value 'bogus', userSpaceOnUse used\n");
  ASSERT_EQ(d->shapes.size(), 6u);
  EXPECT_NEAR(totalArea(*d), 4 * 100 + 2 * 25, 1e-6);
}

// ---- group opacity --------------------------------------------------------------------------

// The colours of the shapes that cover `p`, expected to be exactly one.
std::vector<std::array<float, 4>> colorsAt(const Drawing& d, Vec2 p) {
  std::vector<std::array<float, 4>> out;
  for (const VectorShape& s : d.shapes)
    if (insideOutline(s.outline, p)) out.push_back({s.color[0], s.color[1], s.color[2], s.color[3]});
  return out;
}

void expectColorAt(const Drawing& d, Vec2 p, std::array<float, 4> want) {
  const auto got = colorsAt(d, p);
  ASSERT_EQ(got.size(), 1u) << "at (" << p.x << ", " << p.y << ")";
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(got[0][i], want[i], 1e-5) << "at (" << p.x << ", " << p.y << ") " << i;
}

TEST(SvgGroupOpacity, OverlappingChildrenBlendOnce) {
  // Two opaque squares in a half-transparent group: the upper one hides the lower one inside
  // the layer, so their overlap has the upper colour at alpha 0.5 (not the two blended).
  const Drawing d = parseOk("<g opacity='0.5'><rect x='10' y='10' width='40' height='40' fill='#ff0000'/>"
                            "<rect x='30' y='30' width='40' height='40' fill='#0000ff'/></g>");
  EXPECT_TRUE(d.warnings.empty()) << allWarnings(d);
  EXPECT_NEAR(totalArea(d), 2 * 1600 - 400, 1e-6) << "the cells are disjoint and cover the union";
  EXPECT_EQ(disagreements(d, [](Vec2 p) { return int(inRect(p, 10, 10, 50, 50) || inRect(p, 30, 30, 70, 70)); }), 0);
  expectColorAt(d, {20, 20}, {1, 0, 0, 0.5f});
  expectColorAt(d, {40, 40}, {0, 0, 1, 0.5f});
  expectColorAt(d, {60, 60}, {0, 0, 1, 0.5f});
}

TEST(SvgGroupOpacity, AnOpaqueChildStaysOneCell) {
  // The opaque top circle of a 0.7 group (its alpha 0.7 as a float, 0.7 / 0.7 within float
  // rounding of 1) covers what is under it whole: one cell, no seams along the circles below.
  const Drawing d = parseOk("<g opacity='0.7'><circle cx='66' cy='22' r='14' fill='#20a020' fill-opacity='0.5'/>"
                            "<circle cx='80' cy='22' r='14' fill='#e0a000' fill-opacity='0.6'/>"
                            "<circle cx='73' cy='34' r='12' fill='#a020c0'/></g>");
  int top = 0;
  for (const VectorShape& s : d.shapes) top += s.color[0] == d.shapes.back().color[0];
  EXPECT_EQ(top, 1);
  EXPECT_NEAR(area(d.shapes.back().outline), kPi * 144, 2 * kPi * 12 * d.tolerance);
  // Cells: green only, yellow only, their lens, less the purple circle; and the circle.
  EXPECT_EQ(d.shapes.size(), 4u);
}

TEST(SvgGroupOpacity, TranslucentChildrenCompositeInTheLayer) {
  // Inside the layer the upper square (alpha 0.5) is blended over the lower (alpha 0.5):
  // source over in premultiplied sRGB values, a = 0.5 + 0.5 * 0.5 = 0.75, then the layer's
  // 0.6. Colour there: (0.5 * blue + 0.25 * red) / 0.75.
  const Drawing d = parseOk("<g opacity='0.6'><rect x='10' y='10' width='40' height='40' fill='#ff0000' "
                            "fill-opacity='0.5'/><rect x='30' y='30' width='40' height='40' fill='rgba(0,0,255,0.5)'/>"
                            "</g>");
  EXPECT_NEAR(totalArea(d), 2 * 1600 - 400, 1e-6);
  expectColorAt(d, {20, 20}, {1, 0, 0, 0.3f});
  expectColorAt(d, {40, 40}, {0.25f / 0.75f, 0, 0.5f / 0.75f, 0.75f * 0.6f});
  expectColorAt(d, {60, 60}, {0, 0, 1, 0.3f});
}

TEST(SvgGroupOpacity, NestedGroupsFillAndStrokeAndUse) {
  // A translucent group inside another: the inner layer is made first (its overlap has the
  // upper colour at the inner opacity), then composited in the outer layer over the square.
  const Drawing d = parseOk("<g opacity='0.8'><rect x='0' y='0' width='60' height='60' fill='#00ff00'/>"
                            "<g opacity='0.5'><rect x='40' y='40' width='30' height='30' fill='#ff0000'/>"
                            "<rect x='50' y='50' width='30' height='30' fill='#0000ff'/></g></g>");
  EXPECT_TRUE(d.warnings.empty()) << allWarnings(d);
  expectColorAt(d, {20, 20}, {0, 1, 0, 0.8f});
  expectColorAt(d, {45, 45}, {0.5f, 0.5f, 0, 0.8f});  // red at 0.5 over opaque green, then 0.8
  expectColorAt(d, {55, 55}, {0, 0.5f, 0.5f, 0.8f});  // blue at 0.5 over green
  expectColorAt(d, {75, 75}, {0, 0, 1, 0.4f});
  // A shape's own opacity covers its fill and stroke as one layer: the stroke hides the fill
  // under it. The fill's cell is the square less the stroke's inner half.
  const Drawing s = parseOk("<rect x='20' y='20' width='40' height='40' fill='#ff0000' stroke='#0000ff' "
                            "stroke-width='10' opacity='0.5'/>");
  EXPECT_NEAR(totalArea(s), 50 * 50, 1e-6);
  expectColorAt(s, {40, 40}, {1, 0, 0, 0.5f});
  expectColorAt(s, {22, 40}, {0, 0, 1, 0.5f});
  // <use> with opacity: the used group is the layer.
  const Drawing u = parseOk("<defs><g id='p'><rect width='20' height='20' fill='#ff0000'/>"
                            "<rect x='10' width='20' height='20' fill='#0000ff'/></g></defs>"
                            "<use href='#p' x='10' y='10' opacity='0.25'/>");
  expectColorAt(u, {15, 15}, {1, 0, 0, 0.25f});
  expectColorAt(u, {25, 15}, {0, 0, 1, 0.25f});
  // Apart children need no cells; a layer of opacity 0 draws nothing.
  EXPECT_EQ(
      parseOk("<g opacity='0.5'><rect width='10' height='10'/><rect x='20' width='10' height='10'/></g>").shapes.size(),
      2u);
  EXPECT_TRUE(
      parseOk("<g opacity='0'><rect width='10' height='10'/><rect x='5' width='10' height='10'/></g>").shapes.empty());
}

TEST(SvgGroupOpacity, PastTheLimitEachShapeIsFadedWithAWarning) {
  // 257 overlapping squares in one translucent group: past the 256 shapes a layer is made of,
  // each shape is faded on its own, said once.
  std::string body = "<g opacity='0.5'>";
  for (int k = 0; k < 257; ++k) body += "<rect x='" + std::to_string(k % 50) + "' width='10' height='10'/>";
  const Drawing d = parseOk(body + "</g>");
  EXPECT_EQ(d.shapes.size(), 257u);
  EXPECT_EQ(allWarnings(d), "clip.svg:2: opacity: group opacity applied to each shape (more than 256 shapes: "
                            "overlapping shapes of the group show through each other)\n");
  for (const VectorShape& s : d.shapes) EXPECT_FLOAT_EQ(s.color[3], 0.5f);
}

TEST(SvgGroupOpacity, TheRootIsAGroup) {
  // opacity and clip-path on the root <svg> apply to everything in it.
  Expected<Drawing> d = parseSvg("<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 100 100' opacity='0.5' "
                                 "clip-path='url(#c)'><clipPath id='c'><rect width='60' height='100'/></clipPath>"
                                 "<rect x='10' y='10' width='40' height='40' fill='#ff0000'/>"
                                 "<rect x='30' y='30' width='40' height='40' fill='#0000ff'/></svg>",
                                 "root.svg");
  ASSERT_TRUE(d) << d.error();
  EXPECT_TRUE(d->warnings.empty()) << allWarnings(*d);
  EXPECT_NEAR(totalArea(*d), 1600 + 30 * 40 - 400, 1e-6);
  expectColorAt(*d, {20, 20}, {1, 0, 0, 0.5f});
  expectColorAt(*d, {40, 40}, {0, 0, 1, 0.5f});
  EXPECT_TRUE(colorsAt(*d, {65, 65}).empty());
}

TEST(SvgGroupOpacity, ClipAndOpacityTogether) {
  // The group's clip and its opacity: the clipped layer, faded once.
  const Drawing d = parseOk("<clipPath id='c'><rect x='0' y='0' width='35' height='100'/></clipPath>"
                            "<g opacity='0.5' clip-path='url(#c)'><rect x='10' y='10' width='40' height='40' "
                            "fill='#ff0000'/><rect x='30' y='30' width='40' height='40' fill='#0000ff'/></g>");
  EXPECT_NEAR(totalArea(d), 25 * 40 + 5 * 20, 1e-6);
  expectColorAt(d, {20, 20}, {1, 0, 0, 0.5f});
  expectColorAt(d, {33, 40}, {0, 0, 1, 0.5f});
  EXPECT_TRUE(colorsAt(d, {40, 40}).empty());
}

// What compositing costs: tests/svg/group-opacity.svg as it is and with every opacity made 1
// (the same shapes, nothing composited): shapes, triangles in the glyph tables and the time
// of parseSvg + addDrawing (the fastest of 5), printed. The composited layer must cover exactly what its shapes
// cover (the union of the outlines, resolved together).
TEST(SvgGroupOpacity, WhatCompositingCosts) {
  std::ifstream in(std::string(MESHTEXT_SOURCE_DIR) + "/tests/svg/group-opacity.svg");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string composited = ss.str();
  const std::string plain = std::regex_replace(composited, std::regex(" opacity=\"[0-9.]+\""), "");
  ASSERT_NE(plain, composited);
  struct Cost {
    size_t shapes = 0, triangles = 0;
    double ms = 0, area = 0;
  };
  auto cost = [](const std::string& text) {
    Cost c;
    constexpr int kRuns = 5;
    for (int run = 0; run < kRuns; ++run) {
      const auto t0 = std::chrono::steady_clock::now();
      Expected<Drawing> d = parseSvg(text, "group-opacity.svg");
      EXPECT_TRUE(d) << d.error();
      if (!d) return c;
      GlyphTables tables;
      std::vector<std::string> errors;
      addDrawing(tables, *d, "group-opacity.svg", &errors);
      EXPECT_TRUE(errors.empty());
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      c.ms = run == 0 ? ms : std::min(c.ms, ms);
      c.shapes = d->shapes.size();
      c.triangles = tables.triangles.size();
      if (run == 0) {
        Outline all;  // every shape at once: the union of what the drawing covers
        for (const VectorShape& s : d->shapes) {
          Expected<GlyphMesh> m = buildGlyphMesh(s.outline);
          EXPECT_TRUE(m) << m.error();
          if (!m) return c;
          for (const BoundaryCurve& b : m->boundary)
            all.contours.push_back({{{Segment::Quadratic, {{b.a.x, b.a.y}, {b.c.x, b.c.y}, {b.b.x, b.b.y}, {}}}}});
        }
        c.area = area(all);
      }
    }
    return c;
  };
  const Cost with = cost(composited), without = cost(plain);
  std::printf("svg_group_opacity_cost composited: shapes=%zu triangles=%zu build_ms=%.2f; per shape: shapes=%zu "
              "triangles=%zu build_ms=%.2f\n",
              with.shapes, with.triangles, with.ms, without.shapes, without.triangles, without.ms);
  EXPECT_GT(with.shapes, without.shapes) << "overlaps became cells";
  EXPECT_NEAR(with.area, without.area, 1e-3 * without.area) << "the cells cover the union of the shapes";
}

}  // namespace
}  // namespace meshtext::test
