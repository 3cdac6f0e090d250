// Glyph building on the CPU: the ')' example, area identities, fill-region resolution on
// overlapping and touching contours, glyphlets, GPU glyph tables, fonts and broken input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "meshtext/reference.h"
#include "meshtext/text.h"
#include "support/font_file.h"
#include "support/fonts.h"

namespace meshtext {
namespace {

namespace fonts = test::fonts;

GlyphCheckOptions checkOptions(double unitsPerEm, uint32_t samples = 4096) {
  GlyphCheckOptions o;
  o.samples = samples;
  o.nearDistance = 0.01 * unitsPerEm;
  o.ignoreDistance = std::max(1e-4 * unitsPerEm, curveToleranceUnits(unitsPerEm));
  return o;
}

// Builds, splits into glyphlets and checks; returns the mesh.
GlyphMesh buildAndCheck(const Outline& o, double unitsPerEm, const char* what) {
  MeshOptions mo;
  mo.tolerance = curveToleranceUnits(unitsPerEm);
  Expected<GlyphMesh> mesh = buildGlyphMesh(o, mo);
  EXPECT_TRUE(mesh.ok()) << what << ": " << (mesh.ok() ? "" : mesh.error());
  if (!mesh) return {};
  const GlyphCheck r = checkGlyph(o, buildGlyphlets(*mesh), checkOptions(unitsPerEm));
  EXPECT_GT(r.points, 1000u) << what;
  EXPECT_EQ(r.mismatches, 0u) << what << ": first at (" << r.firstMismatch.x << ", " << r.firstMismatch.y
                              << ") inside=" << r.expected << " covered=" << r.covered;
  return *mesh;
}

int countType(const GlyphMesh& m, TriangleType t) {
  int n = 0;
  for (const MeshTriangle& tri : m.triangles) n += tri.type == t;
  return n;
}

Segment line(Vec2 a, Vec2 b) { return {Segment::Line, {a, b, {}, {}}}; }
Segment quad(Vec2 a, Vec2 c, Vec2 b) { return {Segment::Quadratic, {a, c, b, {}}}; }

Contour reversed(Contour c) {
  std::reverse(c.segments.begin(), c.segments.end());
  for (Segment& s : c.segments) std::swap(s.p[0], s.p[s.kind == Segment::Line ? 1 : 2]);
  return c;
}

Contour square(double x0, double y0, double x1, double y1, bool ccw = true) {
  Contour c;
  const Vec2 p[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  for (int i = 0; i < 4; ++i) c.segments.push_back(line(p[i], p[(i + 1) % 4]));
  return ccw ? c : reversed(c);
}

// A circle of 8 quadratics (counter-clockwise unless cw).
Contour circle(Vec2 o, double r, bool cw = false) {
  Contour c;
  const double k = r / std::cos(M_PI / 8);
  for (int i = 0; i < 8; ++i) {
    const double a0 = i * M_PI / 4, a1 = (i + 1) * M_PI / 4, am = 0.5 * (a0 + a1);
    c.segments.push_back(quad({o.x + r * std::cos(a0), o.y + r * std::sin(a0)},
                              {o.x + k * std::cos(am), o.y + k * std::sin(am)},
                              {o.x + r * std::cos(a1), o.y + r * std::sin(a1)}));
  }
  return cw ? reversed(c) : c;
}

// ---- the ')' example ------------------------------------------------------------------------

TEST(GlyphMesh, ParenMatchesTheHandMadeMesh) {
  const GlyphMesh built = buildAndCheck(parenOutline(), kParenUnitsPerEm, "paren");
  const GlyphMesh hand = parenMesh();
  EXPECT_EQ(countType(built, TriangleType::Convex), 2);
  EXPECT_EQ(countType(built, TriangleType::Concave), 2);
  EXPECT_EQ(countType(built, TriangleType::Solid), countType(hand, TriangleType::Solid));
  EXPECT_EQ(built.vertices.size(), hand.vertices.size());  // shared vertices: each stored once
  EXPECT_NEAR(meshArea(built), meshArea(hand), 1e-6 * meshArea(hand));
  EXPECT_NEAR(meshArea(built), std::abs(outlineArea(parenOutline())), 1e-6 * meshArea(hand));
  // The same curve triangles: (a, c, b) or the same curve walked the other way, (b, c, a).
  auto key = [](const GlyphMesh& m, const MeshTriangle& t) {
    gpu::vec2 a = m.vertices[t.v[0]], c = m.vertices[t.v[1]], b = m.vertices[t.v[2]];
    if (b.x < a.x || (b.x == a.x && b.y < a.y)) std::swap(a, b);
    return std::vector<float>{a.x, a.y, c.x, c.y, b.x, b.y, float(t.type)};
  };
  std::vector<std::vector<float>> hk, bk;
  for (const MeshTriangle& t : hand.triangles)
    if (t.type != TriangleType::Solid) hk.push_back(key(hand, t));
  for (const MeshTriangle& t : built.triangles)
    if (t.type != TriangleType::Solid) bk.push_back(key(built, t));
  std::sort(hk.begin(), hk.end());
  std::sort(bk.begin(), bk.end());
  EXPECT_EQ(hk, bk);
}

// ---- area identity --------------------------------------------------------------------------

TEST(GlyphMesh, AreaIdentityOnSimpleGlyphs) {
  // Solid area + 2/3 of convex + 1/3 of concave triangles = the outline's area (Green's
  // theorem, exact quadratic terms), for glyphs whose contours do not overlap.
  Expected<Font> font = loadFont(fonts::kDejaVuSans);
  ASSERT_TRUE(font.ok()) << font.error();
  int tested = 0;
  for (uint32_t id = 30; id < 120; ++id) {
    Expected<GlyphOutline> g = loadGlyphOutline(*font, id);
    ASSERT_TRUE(g.ok()) << g.error();
    MeshStats stats;
    MeshOptions mo;
    mo.tolerance = curveToleranceUnits(font->unitsPerEm);
    Expected<GlyphMesh> m = buildGlyphMesh(g->outline, mo, &stats);
    ASSERT_TRUE(m.ok()) << m.error();
    if (stats.intersections > 0 || g->outline.contours.empty()) continue;
    const double a = std::abs(outlineArea(g->outline));
    EXPECT_NEAR(meshArea(*m), a, 1e-6 * a) << "glyph " << id;
    ++tested;
  }
  EXPECT_GT(tested, 50);
}

TEST(GlyphMesh, AreaIdentityWithCubics) {
  Expected<Font> font = loadFont(fonts::kSourceSans3);
  ASSERT_TRUE(font.ok()) << font.error();
  EXPECT_TRUE(font->cubic);
  const double tol = curveToleranceUnits(font->unitsPerEm);
  for (uint32_t id = 1; id < 60; ++id) {
    Expected<GlyphOutline> g = loadGlyphOutline(*font, id);
    ASSERT_TRUE(g.ok()) << g.error();
    MeshStats stats;
    MeshOptions mo;
    mo.tolerance = tol;
    Expected<GlyphMesh> m = buildGlyphMesh(g->outline, mo, &stats);
    ASSERT_TRUE(m.ok()) << m.error();
    if (stats.intersections > 0) continue;
    // Exactly the area of the quadratic outline; within perimeter * tolerance of the cubic one.
    const Outline q = cubicsToQuadratics(g->outline, tol);
    const double a = std::abs(outlineArea(q));
    EXPECT_NEAR(meshArea(*m), a, 1e-6 * a + 1e-3) << "glyph " << id;
    EXPECT_NEAR(a, std::abs(outlineArea(g->outline)), 4 * font->unitsPerEm * tol) << "glyph " << id;
  }
}

// ---- cubics to quadratics -------------------------------------------------------------------

TEST(Outline, CubicToQuadraticKeepsEndsTangentsAndTolerance) {
  Outline o;
  Contour c;
  c.segments = {{Segment::Cubic, {{0, 0}, {100, 400}, {900, 400}, {1000, 0}}}, line({1000, 0}, {0, 0})};
  o.contours = {c};
  const double tol = 0.125;
  const Outline q = cubicsToQuadratics(o, tol);
  const auto& s = q.contours[0].segments;
  ASSERT_GT(s.size(), 3u);
  EXPECT_EQ(s.front().p[0].x, 0);
  EXPECT_EQ(s[s.size() - 2].p[2].x, 1000);
  // Tangent at the start along p1 - p0 = (100, 400).
  EXPECT_NEAR(s.front().p[1].x * 400 - s.front().p[1].y * 100, 0, 1e-6);
  // Every quadratic within tol of the cubic (sampled, against the cubic's nearest parameter).
  auto cubicAt = [](double t) {
    const double u = 1 - t;
    return Vec2{3 * u * u * t * 100 + 3 * u * t * t * 900 + t * t * t * 1000,
                3 * u * u * t * 400 + 3 * u * t * t * 400};
  };
  for (size_t i = 0; i + 1 < s.size(); ++i)
    for (int k = 0; k <= 16; ++k) {
      const double t = k / 16.0, u = 1 - t;
      const Vec2 p{u * u * s[i].p[0].x + 2 * u * t * s[i].p[1].x + t * t * s[i].p[2].x,
                   u * u * s[i].p[0].y + 2 * u * t * s[i].p[1].y + t * t * s[i].p[2].y};
      double best = 1e300;
      for (int j = 0; j <= 20000; ++j) {
        const Vec2 c2 = cubicAt(j / 20000.0);
        best = std::min(best, std::hypot(c2.x - p.x, c2.y - p.y));
      }
      EXPECT_LT(best, tol + 0.01);
    }
}

// ---- fill-region resolution -----------------------------------------------------------------

TEST(Resolve, OverlappingSquaresAndCircles) {
  Outline o;
  o.contours = {square(0, 0, 600, 600), square(300, 300, 900, 900)};
  GlyphMesh m = buildAndCheck(o, 1000, "two squares");
  EXPECT_NEAR(meshArea(m), 2 * 360000 - 90000, 1e-3);

  o.contours = {circle({400, 400}, 300), circle({650, 450}, 250), circle({500, 600}, 200, true)};
  buildAndCheck(o, 1000, "three circles, one clockwise");
  o.fill = FillRule::EvenOdd;
  buildAndCheck(o, 1000, "three circles, even-odd");
}

TEST(GlyphMesh, ShapesWithoutSolidArea) {
  // A 'D' of one curve and its chord, and a lens of two curves: no solid triangle at all.
  Outline o;
  Contour d;
  d.segments = {quad({0, 0}, {500, 500}, {0, 1000}), line({0, 1000}, {0, 0})};
  o.contours = {d};
  GlyphMesh m = buildAndCheck(o, 1000, "D");
  EXPECT_EQ(countType(m, TriangleType::Solid), 0);
  EXPECT_EQ(countType(m, TriangleType::Convex), 1);
  Contour lens;
  lens.segments = {quad({0, 0}, {500, 500}, {0, 1000}), quad({0, 1000}, {-500, 500}, {0, 0})};
  o.contours = {lens};
  m = buildAndCheck(o, 1000, "lens");
  EXPECT_EQ(countType(m, TriangleType::Solid), 0);
  EXPECT_NEAR(meshArea(m), 2 * 2.0 / 3.0 * 250000, 1e-3);
}

TEST(Resolve, NestedAndDuplicateContours) {
  Outline o;
  // Same direction nested: nonzero fills the inner one too (winding 2); even-odd makes a ring.
  o.contours = {square(0, 0, 1000, 1000), square(250, 250, 750, 750)};
  EXPECT_NEAR(meshArea(buildAndCheck(o, 1000, "nested nonzero")), 1e6, 1e-3);
  o.fill = FillRule::EvenOdd;
  EXPECT_NEAR(meshArea(buildAndCheck(o, 1000, "nested even-odd")), 1e6 - 250000, 1e-3);
  // A contour drawn twice (coincident curves), and one reversed: nonzero 2 and 0.
  o.fill = FillRule::NonZero;
  o.contours = {circle({500, 500}, 400), circle({500, 500}, 400)};
  buildAndCheck(o, 1000, "duplicate circle");
  o.contours = {circle({500, 500}, 400), circle({500, 500}, 400, true)};
  EXPECT_EQ(meshArea(buildAndCheck(o, 1000, "circle minus itself")), 0);
  // Squares sharing an edge, and sharing part of one.
  o.contours = {square(0, 0, 500, 500), square(500, 0, 1000, 500)};
  EXPECT_NEAR(meshArea(buildAndCheck(o, 1000, "shared edge")), 500000, 1e-3);
  o.contours = {square(0, 0, 500, 500), square(500, 200, 1000, 900)};
  EXPECT_NEAR(meshArea(buildAndCheck(o, 1000, "shared part of an edge")), 250000 + 350000, 1e-3);
}

TEST(Resolve, TouchingContours) {
  Outline o;
  // Self-touching contour: a bow tie made of one contour through its centre twice.
  Contour bow;
  bow.segments = {line({0, 0}, {500, 500}),       line({500, 500}, {1000, 0}), line({1000, 0}, {1000, 1000}),
                  line({1000, 1000}, {500, 500}), line({500, 500}, {0, 1000}), line({0, 1000}, {0, 0})};
  o.contours = {bow};
  buildAndCheck(o, 1000, "bow tie");
  // Circles touching from outside, a hole touching its outline from inside (tangent curves).
  o.contours = {circle({300, 500}, 200), circle({700, 500}, 200)};
  buildAndCheck(o, 1000, "circles touching");
  o.contours = {circle({500, 500}, 400), circle({600, 500}, 300, true)};
  buildAndCheck(o, 1000, "hole touching the outline");
  // That one needs several rounds of t = 1/2 splitting; with none allowed it is an Error,
  // not a mesh with overlapping curve triangles.
  MeshOptions noSplits;
  noSplits.maxSplitRounds = 0;
  Expected<GlyphMesh> refused = buildGlyphMesh(o, noSplits);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().find("overlap"), std::string::npos);
  // Nearly coincident contours (a duplicate moved by a hair): resolved or an Error, never wrong.
  for (double off : {1e-7, 1e-3, 1e-2}) {
    o.contours = {circle({500, 500}, 400), circle({500, 500 + off}, 400)};
    buildAndCheck(o, 1000, "nearly coincident circles");
  }
  // A T-junction: a square's corner on another's edge.
  o.contours = {square(0, 0, 400, 400), square(400, 100, 800, 300)};
  buildAndCheck(o, 1000, "T-junction");
}

// Points a segment's kind does not use mean nothing (an importer's transform may have moved
// them anywhere). They once set the scale of the snapping distance: two thin stroke bands
// 0.01 apart (from the stroke of breeze's apps/48/audacity.svg), beside a sliver that fixes
// the outline's extent, with the unused points of every segment at the importer's translation
// (-383.4, 499.1), resolved at 100 times too coarse a distance and left an open boundary.
TEST(Resolve, UnusedSegmentPointsMeanNothing) {
  Outline o;
  o.contours = {{{line({16.713436193201062, -23.545567871896083}, {16.894091078235306, -23.262492274952251}),
                  quad({16.894091078235306, -23.262492274952251}, {16.898743543530259, -23.265469806878059},
                       {16.903257520476984, -23.268456425261547}),
                  line({16.903257520476984, -23.268456425261547}, {16.71832749683557, -23.548749930497593}),
                  quad({16.71832749683557, -23.548749930497593}, {16.715940533211494, -23.547170624815521},
                       {16.713436193201062, -23.545567871896083})}},
                {{line({16.720685116363029, -23.550323374370237}, {16.907862269439875, -23.271529701111831}),
                  quad({16.907862269439875, -23.271529701111831}, {16.910191964826765, -23.273098239203591},
                       {16.912485713767751, -23.274670661095911}),
                  line({16.912485713767751, -23.274670661095911}, {16.722984047697366, -23.551885094624026}),
                  quad({16.722984047697366, -23.551885094624026}, {16.72184925407845, -23.551107165401845},
                       {16.720685116363029, -23.550323374370237})}},
                {{line({16.880818817500426, -37.662014653575852}, {17.21629173613286, -37.662115259513143}),
                  line({17.21629173613286, -37.662115259513143}, {17.216291723481959, -37.662157563348387}),
                  line({17.216291723481959, -37.662157563348387}, {17.216291700192187, -37.662199866879178}),
                  line({17.216291700192187, -37.662199866879178}, {16.880818817500426, -37.662014653575852})}}};
  MeshOptions options;
  options.tolerance = 0.006;  // the drawing's (48 px icon, viewBox / 8000)
  Expected<GlyphMesh> clean = buildGlyphMesh(o, options);
  ASSERT_TRUE(clean.ok()) << clean.error();
  for (const Vec2 junk : {Vec2{-383.36151790000002, 499.12926222999999}, Vec2{1e30, -1e30}, Vec2{NAN, INFINITY}}) {
    Outline dirty = o;
    for (Contour& c : dirty.contours)
      for (Segment& seg : c.segments)
        for (int k = seg.pointCount(); k < 4; ++k) seg.p[k] = junk;
    Expected<GlyphMesh> m = buildGlyphMesh(dirty, options);
    ASSERT_TRUE(m.ok()) << "unused points at (" << junk.x << ", " << junk.y << "): " << m.error();
    ASSERT_EQ(m->vertices.size(), clean->vertices.size());
    ASSERT_EQ(m->triangles.size(), clean->triangles.size());
    for (size_t i = 0; i < m->vertices.size(); ++i) {
      EXPECT_EQ(m->vertices[i].x, clean->vertices[i].x);
      EXPECT_EQ(m->vertices[i].y, clean->vertices[i].y);
    }
  }
}

// A run of segments each shorter than the snapping distance eps that add up to more than it
// (the second contour's sliver, 2.5e-6 a step with eps 4e-6) is dropped whole: the pieces
// around it stay joined. Dropped one by one they left a gap of two steps, an open boundary;
// the retry at 100 eps then snapped the fan of joins at (34.3212, -40.6095) apart. These are
// contours of the stroke of breeze's apps/48/audacity.svg (its line 24).
TEST(Resolve, RunsOfShortSegmentsStayJoined) {
  Outline o;
  o.contours = {{{quad({31.933563306315193, -41.187157187913954}, {31.800364684037561, -41.153403188290099},
                       {31.652049595333381, -41.084961017220394}),
                  line({31.652049595333381, -41.084961017220394}, {31.788853577066561, -40.787666908605502}),
                  quad({31.788853577066561, -40.787666908605502}, {31.909784912846646, -40.843472445610928},
                       {32.013753544977931, -40.869819243421944}),
                  line({32.013753544977931, -40.869819243421944}, {31.933563306315193, -41.187157187913954})}},
                {{line({34.169449172985253, -23.451262280355877}, {33.967427100226246, -23.708601996029415}),
                  line({33.967427100226246, -23.708601996029415}, {33.967425155400065, -23.708600464946244}),
                  line({33.967425155400065, -23.708600464946244}, {33.967423205185526, -23.708598929572986}),
                  line({33.967423205185526, -23.708598929572986}, {34.169449172985253, -23.451262280355877})}},
                {{quad({34.322005128705371, -40.602541196763241}, {34.32172573924646, -40.605333610145181},
                       {34.32172573924646, -40.606758230567948}),
                  line({34.32172573924646, -40.606758230567948}, {33.994846614507651, -40.606758230567948}),
                  quad({33.994846614507651, -40.606758230567948}, {33.994846614507651, -40.588975707350187},
                       {33.99675450814226, -40.569906885867908}),
                  line({33.99675450814226, -40.569906885867908}, {34.322005128705371, -40.602541196763241})}},
                {{line({34.321282570466337, -40.609365744209526}, {34.638040333917047, -40.690192087367564}),
                  quad({34.638040333917047, -40.690192087367564}, {34.634944958156154, -40.702357132411066},
                       {34.630942989565199, -40.714229392557286}),
                  line({34.630942989565199, -40.714229392557286}, {34.32123334101658, -40.609535580378974}),
                  quad({34.32123334101658, -40.609535580378974}, {34.321257876446452, -40.609462793449211},
                       {34.321282570466337, -40.609365744209526})}},
                {{line({34.320352738929216, -40.609237902893028}, {34.011523692467904, -40.504841768200663}),
                  quad({34.011523692467904, -40.504841768200663}, {34.018858210084147, -40.483083151392179},
                       {34.02917429918449, -40.46254790975479}),
                  line({34.02917429918449, -40.46254790975479}, {34.320352738929216, -40.609237902893028})}},
                {{line({34.321184428746562, -40.609656891928466}, {34.613194558308578, -40.756765874102143}),
                  quad({34.613194558308578, -40.756765874102143}, {34.604119996342888, -40.77482972761004},
                       {34.592900025729193, -40.791635277373302}),
                  line({34.592900025729193, -40.791635277373302}, {34.321160091553907, -40.609699350970686}),
                  quad({34.321160091553907, -40.609699350970686}, {34.321172240326518, -40.609681154238274},
                       {34.321184428746562, -40.609656891928466})}},
                {{line({34.622752538438988, -40.710450968230703}, {34.317185618579231, -40.622750455022924}),
                  quad({34.317185618579231, -40.622750455022924}, {34.319786910023936, -40.613661389776439},
                       {34.321087555745692, -40.609753941168037}),
                  line({34.321087555745692, -40.609753941168037}, {34.622752538438988, -40.710450968230703})}}};
  MeshOptions options;
  options.tolerance = 0.006;  // the drawing's (48 px icon, viewBox / 8000)
  Expected<GlyphMesh> mesh = buildGlyphMesh(o, options);
  ASSERT_TRUE(mesh.ok()) << mesh.error();
  const GlyphCheck r = checkGlyph(o, buildGlyphlets(*mesh), checkOptions(48, 1 << 16));
  EXPECT_GT(r.points, 1000u);
  EXPECT_EQ(r.mismatches, 0u) << "first at (" << r.firstMismatch.x << ", " << r.firstMismatch.y
                              << ") inside=" << r.expected << " covered=" << r.covered;
}

TEST(Resolve, RandomSelfIntersectingOutlines) {
  // Random contours of lines, quadratics and cubics, crossing themselves and each other, half
  // of them on a coarse grid (coincident points, collinear and overlapping edges, T-junctions),
  // nonzero and even-odd: each is built and exact, or refused with an Error, never wrong.
  int errors = 0;
  for (uint32_t seed = 0; seed < 160; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0, 1000);
    auto coord = [&]() { return seed % 2 ? std::round(unit(rng) / 100) * 100 : unit(rng); };
    Outline o;
    o.fill = seed % 3 == 0 ? FillRule::EvenOdd : FillRule::NonZero;
    const int contours = 1 + int(rng() % 3);
    for (int c = 0; c < contours; ++c) {
      const int n = 3 + int(rng() % 10);
      std::vector<Vec2> p(n);
      for (Vec2& v : p) v = {coord(), coord()};
      Contour ct;
      for (int i = 0; i < n; ++i) {
        const Vec2 a = p[i], b = p[(i + 1) % n];
        switch (rng() % 3) {
          case 0: ct.segments.push_back(line(a, b)); break;
          case 1: ct.segments.push_back(quad(a, {coord(), coord()}, b)); break;
          default: ct.segments.push_back({Segment::Cubic, {a, {unit(rng), unit(rng)}, {unit(rng), unit(rng)}, b}});
        }
      }
      o.contours.push_back(ct);
    }
    Expected<GlyphMesh> m = buildGlyphMesh(o);
    if (!m) {
      ++errors;
      continue;
    }
    GlyphCheckOptions co = checkOptions(1000, 1024);
    co.seed = seed;
    const GlyphCheck r = checkGlyph(o, buildGlyphlets(*m), co);
    EXPECT_EQ(r.mismatches, 0u) << "seed " << seed << ": first at (" << r.firstMismatch.x << ", " << r.firstMismatch.y
                                << ") inside=" << r.expected << " covered=" << r.covered;
  }
  EXPECT_LE(errors, 2);
}

// ---- glyphlets and tables -------------------------------------------------------------------

void expectValidGlyphlets(const GlyphMesh& m, const GlyphletMesh& g) {
  size_t triangles = 0;
  for (const gpu::GpuGlyphlet& gl : g.glyphlets) {
    EXPECT_LE(gl.vertexCount, uint32_t(MT_GLYPHLET_MAX_VERTICES));
    EXPECT_LE(gl.triangleCount, uint32_t(MT_GLYPHLET_MAX_TRIANGLES));
    EXPECT_GT(gl.triangleCount, 0u);
    for (uint32_t i = 0; i < gl.triangleCount; ++i) {
      const uint32_t w = g.triangles[gl.triangleBase + i];
      for (int k = 0; k < 3; ++k) EXPECT_LT((w >> (8 * k)) & 0xffu, gl.vertexCount);
      EXPECT_EQ(gpu::trianglePaint(w), 0u);
    }
    triangles += gl.triangleCount;
  }
  EXPECT_EQ(triangles, m.triangles.size());
}

TEST(Glyphlets, LargeGlyphsSplitWithinLimits) {
  Expected<Font> font = loadFont(fonts::kNotoSansCjk);
  ASSERT_TRUE(font.ok()) << font.error();
  MeshOptions mo;
  mo.tolerance = curveToleranceUnits(font->unitsPerEm);
  int multi = 0;
  for (uint32_t id = 20000; id < 20040; ++id) {
    Expected<GlyphOutline> o = loadGlyphOutline(*font, id);
    ASSERT_TRUE(o.ok()) << o.error();
    Expected<GlyphMesh> m = buildGlyphMesh(o->outline, mo);
    ASSERT_TRUE(m.ok()) << m.error();
    const GlyphletMesh g = buildGlyphlets(*m);
    expectValidGlyphlets(*m, g);
    multi += g.glyphlets.size() > 1;
    const GlyphCheck r = checkGlyph(o->outline, g, checkOptions(font->unitsPerEm, 1024));
    EXPECT_EQ(r.mismatches, 0u) << "glyph " << id;
  }
  EXPECT_GT(multi, 20);
}

TEST(GlyphTables, AppendOnlyAcrossFonts) {
  GlyphTables t;
  const GlyphMesh paren = parenMesh();
  const GlyphletMesh g = buildGlyphlets(paren);
  std::vector<GlyphletMesh> first = {GlyphletMesh{}, g};  // glyph 0 empty, glyph 1 ')'
  EXPECT_EQ(appendFont(t, first, 3, 1000), 0u);
  const GlyphTables before = t;
  const GlyphTablesSize size = glyphTablesSize(t);
  std::vector<GlyphletMesh> second = {g, g};
  EXPECT_EQ(appendFont(t, second, 2, 2048), 3u);
  // Bytes already there are unchanged; what is new is exactly past the old sizes.
  auto sameBytes = [](const auto& a, const auto& b) {
    return a.size() <= b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0;
  };
  EXPECT_TRUE(sameBytes(before.entries, t.entries));
  EXPECT_TRUE(sameBytes(before.glyphlets, t.glyphlets));
  EXPECT_TRUE(sameBytes(before.vertices, t.vertices));
  EXPECT_TRUE(std::equal(before.triangles.begin(), before.triangles.end(), t.triangles.begin()));
  const GlyphTablesUpload up = newSince(t, size);
  EXPECT_EQ(up.entries.offset, 3 * sizeof(gpu::GpuGlyphEntry));
  EXPECT_EQ(up.entries.size, 2 * sizeof(gpu::GpuGlyphEntry));
  EXPECT_EQ(up.vertices.size, 2 * g.vertices.size() * sizeof(gpu::vec2));
  // Entries and absolute bases.
  const std::vector<gpu::GpuGlyphEntry>& e = t.entries;
  EXPECT_EQ(e[0].glyphletCount, 0u);
  EXPECT_EQ(e[1].glyphletCount, 1u);
  EXPECT_EQ(e[2].glyphletCount, 0u);
  EXPECT_FLOAT_EQ(e[1].invUnitsPerEm, 1.0f / 1000);
  EXPECT_FLOAT_EQ(e[4].invUnitsPerEm, 1.0f / 2048);
  const std::vector<gpu::GpuGlyphlet>& gl = t.glyphlets;
  ASSERT_EQ(gl.size(), 3u);
  EXPECT_EQ(gl[e[4].firstGlyphlet].vertexBase, 2 * g.vertices.size());
  EXPECT_EQ(gl[e[4].firstGlyphlet].triangleBase, 2 * g.triangles.size());
}

// ---- fonts and broken input -----------------------------------------------------------------

using test::readFile;

TEST(Fonts, MemoryFontsAndMetrics) {
  Expected<Font> font = loadFontFromMemory(readFile(fonts::kDejaVuSans), {}, "DejaVuSans (memory)");
  ASSERT_TRUE(font.ok()) << font.error();
  EXPECT_EQ(font->unitsPerEm, 2048u);
  EXPECT_FALSE(font->cubic);
  Expected<GlyphOutline> g = loadGlyphOutline(*font, 36);  // 'A'
  ASSERT_TRUE(g.ok()) << g.error();
  EXPECT_GT(g->metrics.advance, 1000);
  EXPECT_LT(g->metrics.xMin, g->metrics.xMax);
  EXPECT_EQ(g->metrics.yMin, 0);
  // A glyph without contours (space) gives an empty outline, mesh and glyphlets.
  Expected<GlyphOutline> space = loadGlyphOutline(*font, 3);
  ASSERT_TRUE(space.ok()) << space.error();
  EXPECT_TRUE(space->outline.contours.empty());
  EXPECT_GT(space->metrics.advance, 0);
  Expected<GlyphMesh> m = buildGlyphMesh(space->outline);
  ASSERT_TRUE(m.ok());
  EXPECT_TRUE(m->triangles.empty());
  EXPECT_TRUE(buildGlyphlets(*m).glyphlets.empty());
  EXPECT_FALSE(loadGlyphOutline(*font, font->glyphCount).ok());
}

TEST(Fonts, VariableInstances) {
  Expected<Font> def = loadFont(fonts::kInterVariable);
  ASSERT_TRUE(def.ok()) << def.error();
  EXPECT_TRUE(def->variable);
  FontOptions bold;
  bold.instance = "Bold";
  Expected<Font> b = loadFont(fonts::kInterVariable, bold);
  ASSERT_TRUE(b.ok()) << b.error();
  FontOptions axes;
  axes.instance = "wght=700";
  Expected<Font> a = loadFont(fonts::kInterVariable, axes);
  ASSERT_TRUE(a.ok()) << a.error();
  const double wDefault = loadGlyphOutline(*def, 36)->metrics.advance;
  const double wBold = loadGlyphOutline(*b, 36)->metrics.advance;
  EXPECT_GT(wBold, wDefault);
  EXPECT_EQ(loadGlyphOutline(*a, 36)->metrics.advance, wBold);
  // The default instance and Bold both check out.
  for (const Font* f : {&*def, &*b}) {
    Expected<GlyphOutline> g = loadGlyphOutline(*f, 36);
    ASSERT_TRUE(g.ok());
    buildAndCheck(g->outline, f->unitsPerEm, "Inter A");
  }
  FontOptions bad;
  bad.instance = "Heavy Oblique Nonsense";
  Expected<Font> x = loadFont(fonts::kInterVariable, bad);
  ASSERT_FALSE(x.ok());
  EXPECT_NE(x.error().find("Heavy Oblique Nonsense"), std::string::npos);
  EXPECT_NE(x.error().find("Bold"), std::string::npos);  // lists what there is
  bad.instance = "wght=5000";
  EXPECT_FALSE(loadFont(fonts::kInterVariable, bad).ok());
  bad.instance = "Bold";
  Expected<Font> s = loadFont(fonts::kDejaVuSans, bad);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("DejaVuSans.ttf"), std::string::npos);
}

TEST(Fonts, BrokenInputGivesErrors) {
  Expected<Font> missing = loadFont("/nonexistent/font.ttf");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().find("/nonexistent/font.ttf"), std::string::npos);
  FontOptions face3;
  face3.faceIndex = 3;
  Expected<Font> noFace = loadFont(fonts::kDejaVuSans, face3);
  ASSERT_FALSE(noFace.ok());
  EXPECT_NE(noFace.error().find("face"), std::string::npos);
  FontOptions cjkFace1;
  cjkFace1.faceIndex = 1;
  EXPECT_TRUE(loadFont(fonts::kNotoSansCjk, cjkFace1).ok());  // collections have more faces
  EXPECT_FALSE(loadFontFromMemory({}).ok());
  const std::vector<uint8_t> notAFont(5000, 0x42);
  EXPECT_FALSE(loadFontFromMemory(notAFont).ok());
  // Truncated fonts: either the face fails to open or glyphs fail to load, never a crash.
  const std::vector<uint8_t> bytes = readFile(fonts::kDejaVuSans);
  for (size_t size : {size_t(12), size_t(400), bytes.size() / 3, bytes.size() / 2, bytes.size() - 1000}) {
    Expected<Font> f = loadFontFromMemory(std::vector<uint8_t>(bytes.begin(), bytes.begin() + size), {}, "truncated");
    if (!f) {
      EXPECT_NE(f.error().find("truncated"), std::string::npos);
      continue;
    }
    for (uint32_t id = 0; id < std::min(f->glyphCount, 300u); ++id) {
      Expected<GlyphOutline> g = loadGlyphOutline(*f, id);
      if (!g) continue;
      Expected<GlyphMesh> m = buildGlyphMesh(g->outline);
      if (m) buildGlyphlets(*m);
    }
  }
  // FreeType's errors come with their text (Debian's FreeType has no FT_Error_String).
  std::vector<uint8_t> noHmtx = bytes;
  const size_t directoryEnd = test::mapFont(bytes).directory.end;
  const auto tag = std::search(noHmtx.begin(), noHmtx.begin() + directoryEnd, std::begin("hmtx"), std::end("hmtx") - 1);
  ASSERT_NE(tag - noHmtx.begin(), std::ptrdiff_t(directoryEnd));
  *tag = 'x';
  Expected<Font> broken = loadFontFromMemory(noHmtx, {}, "no hmtx");
  ASSERT_FALSE(broken.ok());
  EXPECT_EQ(broken.error(),
            "no hmtx: opening face 0 failed: horizontal metrics (hmtx) table missing (FreeType error 0x93)");
  // A font without glyphs (maxp.numGlyphs = 0) has not even the .notdef fallback.
  Expected<Font> none = loadFontFromMemory(test::withGlyphCount(bytes, 0), {}, "no glyphs");
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error(), "no glyphs: the font has no glyphs");
  // A non-finite coordinate is an error, not a mesh.
  Outline o;
  o.contours = {square(0, 0, 1, NAN)};
  EXPECT_FALSE(buildGlyphMesh(o).ok());
}

}  // namespace
}  // namespace meshtext
