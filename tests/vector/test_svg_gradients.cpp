// SVG gradients (paint servers): the CPU evaluation checked against values computed from the
// definitions of SVG 1.1 §13.2 and SVG 2 §14.4 (pad / reflect / repeat, the focal point and
// focal radius, units, href inheritance), the importer's error rules, and the GPU paint table
// drawn through both renderers (mesh, indirect) and both anti-aliasing paths (Loop-Blinn with
// MSAA, analytic) against rsvg-convert at 1x and 8x (svg_compare.h).
//
// Image tolerances, per file: edge pixels within a mean absolute error of 0.02 in both modes
// (test_vector's goldens allow 0.04 through MSAA), and over ALL pixels at most 0.5% off by more than 0.1 in a channel,
// since the inside of a gradient matters as much as its edge; the mean over all pixels is
// printed beside.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "meshtext/vector.h"
#include "support/svg_compare.h"
#include "support/vk_test.h"

namespace meshtext::test {
namespace {

const std::string kSvgDir = std::string(MESHTEXT_SOURCE_DIR) + "/tests/svg/";

std::string svg(const std::string& body) {
  return "<svg xmlns='http://www.w3.org/2000/svg' xmlns:xlink='http://www.w3.org/1999/xlink' viewBox='0 0 100 100'>\n" +
         body + "\n</svg>\n";
}

Drawing parseOk(const std::string& text) {
  Expected<Drawing> d = parseSvg(text, "test.svg");
  EXPECT_TRUE(d) << d.error();
  return d ? *d : Drawing{};
}

// Two stops, black (0) to white (1), opaque: the premultiplied colour is (t, t, t, 1).
Gradient greyRamp(Gradient::Kind kind, Gradient::Spread spread) {
  Gradient g;
  g.kind = kind;
  g.spread = spread;
  g.stops = {GradientStop{0, {0, 0, 0, 1}}, GradientStop{1, {1, 1, 1, 1}}};
  return g;
}

double red(const Gradient& g, double x, double y) { return evaluateGradient(g, {x, y})[0]; }

// ---- evaluation from the definitions --------------------------------------------------------

TEST(GradientEvaluation, LinearSpreadMethods) {
  // Vector (2, 0) -> (6, 0): t = (x - 2) / 4 along it, whatever y.
  for (Gradient::Spread spread : {Gradient::Spread::Pad, Gradient::Spread::Reflect, Gradient::Spread::Repeat}) {
    Gradient g = greyRamp(Gradient::Kind::Linear, spread);
    g.x1 = 2, g.x2 = 6;
    for (double x = -9; x <= 15; x += 0.37) {
      const double t = (x - 2) / 4;
      double want = std::clamp(t, 0.0, 1.0);  // pad: the end stops' colours beyond the vector
      if (spread == Gradient::Spread::Repeat) want = t - std::floor(t);
      if (spread == Gradient::Spread::Reflect)
        want = std::fmod(std::abs(t), 2.0) > 1 ? 2 - std::fmod(std::abs(t), 2.0) : std::fmod(std::abs(t), 2.0);
      EXPECT_NEAR(red(g, x, 7.5), want, 1e-12) << "x " << x << " spread " << int(spread);
    }
  }
  // A slanted vector: t is the projection, constant along the normal.
  Gradient g = greyRamp(Gradient::Kind::Linear, Gradient::Spread::Pad);
  g.x1 = 0, g.y1 = 0, g.x2 = 3, g.y2 = 4;  // length 5
  EXPECT_NEAR(red(g, 1.5, 2), 0.5, 1e-12);
  EXPECT_NEAR(red(g, 1.5 + 4, 2 - 3), 0.5, 1e-12);  // moved along the normal (4, -3)
  EXPECT_NEAR(red(g, 0.6, 0.8), 0.2, 1e-12);
}

TEST(GradientEvaluation, RadialFocalPointAndFocalRadius) {
  // End circle (0, 0) r 1, focus (0.5, 0): circle s has centre (0.5 - 0.5 s, 0) and radius s,
  // so its rightmost point is x = 0.5 + 0.5 s and its leftmost x = 0.5 - 1.5 s.
  Gradient g = greyRamp(Gradient::Kind::Radial, Gradient::Spread::Pad);
  g.cx = 0, g.cy = 0, g.r = 1, g.fx = 0.5, g.fy = 0;
  EXPECT_NEAR(red(g, 0.5, 0), 0, 1e-12);  // the focus
  EXPECT_NEAR(red(g, 0.75, 0), 0.5, 1e-12);
  EXPECT_NEAR(red(g, -0.25, 0), 0.5, 1e-12);
  EXPECT_NEAR(red(g, 1, 0), 1, 1e-12);
  EXPECT_NEAR(red(g, -1, 0), 1, 1e-12);
  EXPECT_NEAR(red(g, 0, 1), 1, 1e-9);    // every point of the end circle is t = 1
  EXPECT_NEAR(red(g, 0, -3), 1, 1e-12);  // padded outside
  // A focal radius: concentric circles from r 0.2 (t = 0) to r 1 (t = 1), t = (d - 0.2) / 0.8;
  // inside the focal circle, padded to the first stop.
  g.fx = 0, g.fr = 0.2;
  EXPECT_NEAR(red(g, 0.6, 0), 0.5, 1e-12);
  EXPECT_NEAR(red(g, 0, -0.36), 0.2, 1e-12);
  EXPECT_NEAR(red(g, 0.1, 0), 0, 1e-12);
  // Repeat: t = 1.5 at d = 1.4 shows 0.5; reflect as well (mirrored).
  g.spread = Gradient::Spread::Repeat;
  EXPECT_NEAR(red(g, 1.4, 0), 0.5, 1e-12);
  EXPECT_NEAR(red(g, 1.16, 0), 0.2, 1e-9);
  g.spread = Gradient::Spread::Reflect;
  EXPECT_NEAR(red(g, 1.16, 0), 0.8, 1e-9);
  // A focal circle reaching outside the end circle (SVG 2: a cone): points no circle passes
  // through are not painted.
  Gradient cone = greyRamp(Gradient::Kind::Radial, Gradient::Spread::Pad);
  cone.cx = 0, cone.cy = 0, cone.r = 1, cone.fx = 3, cone.fy = 0, cone.fr = 0.5;
  EXPECT_EQ(evaluateGradient(cone, {3, 3})[3], 0.0);
  EXPECT_NEAR(evaluateGradient(cone, {0, 0})[3], 1.0, 1e-12);
}

TEST(GradientEvaluation, StopsInterpolateStraightThenPremultiply) {
  // Red opaque to blue transparent: halfway the straight colour is (0.5, 0, 0.5) at alpha 0.5,
  // premultiplied (0.25, 0, 0.25, 0.5), as librsvg (cairo) draws it.
  Gradient g;
  g.stops = {GradientStop{0, {1, 0, 0, 1}}, GradientStop{1, {0, 0, 1, 0}}};
  const auto c = evaluateGradient(g, {0.5, 0});
  EXPECT_NEAR(c[0], 0.25, 1e-12);
  EXPECT_NEAR(c[1], 0, 1e-12);
  EXPECT_NEAR(c[2], 0.25, 1e-12);
  EXPECT_NEAR(c[3], 0.5, 1e-12);
  // Several stops, a repeated offset (a hard step), opacity and the colours under and over.
  g.stops = {GradientStop{0, {0, 0, 0, 1}}, GradientStop{0.5, {1, 1, 1, 1}}, GradientStop{0.5, {0, 1, 0, 1}},
             GradientStop{1, {0, 0, 0, 1}}};
  EXPECT_NEAR(evaluateGradient(g, {0.25, 0})[0], 0.5, 1e-12);
  EXPECT_NEAR(evaluateGradient(g, {0.5, 0})[0], 0, 1e-12);  // past the step: green
  EXPECT_NEAR(evaluateGradient(g, {0.75, 0})[1], 0.5, 1e-12);
  g.opacity = 0.5;
  g.under = {0, 0, 1, 1};
  g.over = {0.2, 0, 0, 0.2};
  const auto u = evaluateGradient(g, {0.25, 0});  // grey 0.5 at alpha 0.5 over blue, under red 0.2
  EXPECT_NEAR(u[0], 0.2 + 0.8 * 0.25, 1e-12);
  EXPECT_NEAR(u[2], 0.8 * (0.25 + 0.5), 1e-12);
  EXPECT_NEAR(u[3], 1, 1e-12);
}

// ---- the importer -----------------------------------------------------------------------------

TEST(SvgGradient, ObjectBoundingBoxAndUserSpaceUnits) {
  const Drawing d =
      parseOk(svg("<linearGradient id='box'><stop offset='0' stop-color='black'/><stop offset='1' stop-color='white'/>"
                  "</linearGradient>"
                  "<linearGradient id='user' href='#box' gradientUnits='userSpaceOnUse' x1='0' x2='50%'/>"
                  "<radialGradient id='round' href='#box' r='50%'/>"
                  "<rect x='10' y='10' width='40' height='20' fill='url(#box)'/>"
                  "<g transform='translate(0 50)'><rect x='10' width='80' height='10' fill='url(#user)'/></g>"
                  "<rect x='60' y='10' width='40' height='20' fill='url(#round)' fill-opacity='0.5'/>"));
  ASSERT_EQ(d.shapes.size(), 3u);
  ASSERT_TRUE(d.shapes[0].gradient && d.shapes[1].gradient && d.shapes[2].gradient);
  // The box's x: 10 -> 0, 50 -> 1.
  EXPECT_NEAR(evaluateGradient(*d.shapes[0].gradient, {20, 15})[0], 0.25, 1e-9);
  EXPECT_NEAR(evaluateGradient(*d.shapes[0].gradient, {40, 29})[0], 0.75, 1e-9);
  // User space of the element: x 0 -> 0, 50 (50% of the viewBox) -> 1, whatever the translate.
  EXPECT_NEAR(evaluateGradient(*d.shapes[1].gradient, {30, 55})[0], 0.6, 1e-9);
  // A radial gradient in a 40 x 20 box is an ellipse: (80 + 10, 20) is t = 0.5, so is (80, 25).
  EXPECT_NEAR(evaluateGradient(*d.shapes[2].gradient, {90, 20})[0], 0.5, 1e-9);
  EXPECT_NEAR(evaluateGradient(*d.shapes[2].gradient, {80, 25})[0], 0.5, 1e-9);
  // The shape's colour is the modulator: white, the fill opacity in its alpha.
  EXPECT_FLOAT_EQ(d.shapes[2].color[0], 1);
  EXPECT_FLOAT_EQ(d.shapes[2].color[3], 0.5f);
  EXPECT_TRUE(d.warnings.empty()) << d.warnings.front();
}

TEST(SvgGradient, HrefInheritsAttributesAndStops) {
  const Drawing d = parseOk(
      svg("<style>.b { stop-color: #0000ff }</style>"
          "<linearGradient id='a' x1='0.5' spreadMethod='repeat'><stop offset='0' stop-color='red'/>"
          "<stop offset='100%' class='b' stop-opacity='0.5'/></linearGradient>"
          "<linearGradient id='b' xlink:href='#a' x2='0.75' gradientTransform='translate(0.25 0)'/>"
          "<linearGradient id='c' href='#b'><stop offset='0' stop-color='lime'/><stop offset='1' style='stop-color: "
          "lime'/></linearGradient>"
          "<rect width='100' height='10' fill='url(#b)'/><rect y='20' width='100' height='10' fill='url(#c)'/>"));
  ASSERT_EQ(d.shapes.size(), 2u);
  const Gradient& b = *d.shapes[0].gradient;
  EXPECT_EQ(b.spread, Gradient::Spread::Repeat);  // from a
  EXPECT_DOUBLE_EQ(b.x1, 0.5);                    // from a
  EXPECT_DOUBLE_EQ(b.x2, 0.75);                   // its own
  ASSERT_EQ(b.stops.size(), 2u);                  // a's stops, the sheet's colour
  EXPECT_FLOAT_EQ(b.stops[1].color[2], 1);
  EXPECT_FLOAT_EQ(b.stops[1].color[3], 0.5f);
  // Translated by a quarter of the box: x = 100 (1.0 in the box) is t = (0.75 - 0.5) / 0.25 = 1.
  EXPECT_NEAR(evaluateGradient(b, {87.5, 5})[3], 0.75, 1e-9);  // t = 0.5
  // c has stops of its own, and the attributes of b and a.
  const Gradient& c = *d.shapes[1].gradient;
  EXPECT_FLOAT_EQ(c.stops[0].color[1], 1);
  EXPECT_EQ(c.spread, Gradient::Spread::Repeat);
  EXPECT_DOUBLE_EQ(c.x2, 0.75);
  EXPECT_TRUE(d.warnings.empty()) << d.warnings.front();
}

TEST(SvgGradient, DegenerateCasesAsTheSpecSays) {
  const Drawing d = parseOk(
      svg("<linearGradient id='none'/>"
          "<linearGradient id='one'><stop offset='0.3' stop-color='#ff0000' stop-opacity='0.5'/></linearGradient>"
          "<linearGradient id='point' x1='0.5' x2='0.5'><stop stop-color='red'/><stop offset='1' "
          "stop-color='lime'/></linearGradient>"
          "<radialGradient id='dot' r='0'><stop stop-color='red'/><stop offset='1' stop-color='blue'/></radialGradient>"
          "<radialGradient id='flat' href='#dot' r='0.5'/>"
          "<rect width='10' height='10' fill='url(#none)'/>"
          "<rect y='20' width='10' height='10' fill='url(#one)'/>"
          "<rect y='40' width='10' height='10' fill='url(#point)'/>"
          "<rect y='60' width='10' height='10' fill='url(#dot)'/>"
          "<line x1='0' y1='90' x2='100' y2='90' fill='none' stroke='url(#flat)' stroke-width='4'/>"));
  // none: not painted; one stop: its colour; zero length or radius: the last stop's colour;
  // a zero-height box under objectBoundingBox: not rendered.
  // (librsvg 2.54 differs from the spec in two of them: it averages the stops of a zero-length
  // vector and paints nothing for r = 0; the image tests avoid both.)
  ASSERT_EQ(d.shapes.size(), 3u);
  for (const VectorShape& s : d.shapes) EXPECT_FALSE(s.gradient);
  EXPECT_FLOAT_EQ(d.shapes[0].color[0], 1);
  EXPECT_FLOAT_EQ(d.shapes[0].color[3], 0.5f);
  EXPECT_FLOAT_EQ(d.shapes[1].color[1], 1);  // lime
  EXPECT_FLOAT_EQ(d.shapes[2].color[2], 1);  // blue
}

TEST(SvgGradient, InvalidValuesAreIgnoredWithOneWarningEach) {
  const Drawing d =
      parseOk(svg("<linearGradient id='g' spreadMethod='bounce' gradientUnits='pixels' x1='left' "
                  "gradientTransform='spin(3)'>\n"
                  "<stop offset='half' stop-color='grean'/><stop offset='1' stop-color='blue' stop-opacity='lots'/>\n"
                  "</linearGradient>\n"
                  "<linearGradient id='loop' href='#loop2'/><linearGradient id='loop2' href='#loop'/>\n"
                  "<pattern id='p'/>\n"
                  "<rect width='10' height='10' fill='url(#g)'/><rect y='20' width='10' height='10' fill='url(#g)'/>\n"
                  "<rect y='40' width='10' height='10' fill='url(#missing) #00ff00'/>\n"
                  "<rect y='60' width='10' height='10' fill='url(#loop)'/>\n"
                  "<rect y='80' width='10' height='10' fill='url(#p) red'/>"));
  // Each bad value once (two rects use g), with its line and attribute; the pattern once, at
  // the element (its use in a fill is not reported again).
  std::vector<std::string> attributes;
  for (const SvgWarning& w : d.warningDetails) attributes.push_back(w.attribute);
  const std::vector<std::string> want{"",       "gradientUnits", "gradientTransform", "spreadMethod", "x1",
                                      "offset", "stop-color",    "stop-opacity",      "fill",         "href"};
  EXPECT_EQ(attributes, want) << ::testing::PrintToString(d.warnings);
  ASSERT_EQ(d.warningDetails.size(), want.size());
  EXPECT_EQ(d.warningDetails[1].line, 2);
  EXPECT_EQ(d.warningDetails[5].line, 3);
  EXPECT_NE(d.warnings[0].find("test.svg:6: patterns not supported"), std::string::npos) << d.warnings[0];
  EXPECT_NE(d.warnings[8].find("test.svg:8: fill: '#missing' names no element, the fallback colour used"),
            std::string::npos)
      << d.warnings[8];
  EXPECT_NE(d.warnings[9].find("test.svg:5: href: '#loop' refers back to itself"), std::string::npos) << d.warnings[9];
  // What stays: both g rects (defaults in place of the bad values), the fallback colour, the
  // pattern's fallback; the cycle paints nothing.
  ASSERT_EQ(d.shapes.size(), 4u);
  EXPECT_TRUE(d.shapes[0].gradient && d.shapes[1].gradient);
  EXPECT_EQ(d.shapes[0].gradient->spread, Gradient::Spread::Pad);
  EXPECT_FLOAT_EQ(d.shapes[2].color[1], 1);
  EXPECT_FLOAT_EQ(d.shapes[3].color[0], 1);
}

TEST(SvgGradient, CompositedGroupCellsCarryTheGradient) {
  // An opaque blue square under a gradient circle in a group at 50%: where they overlap, the
  // cell is the gradient over blue (its colour under it), faded once by the group.
  const Drawing d =
      parseOk(svg("<linearGradient id='g'><stop stop-color='red' stop-opacity='0.5'/><stop offset='1' stop-color='red' "
                  "stop-opacity='0.5'/></linearGradient>"
                  "<g opacity='0.5'><rect width='60' height='60' fill='blue'/><circle cx='60' cy='60' r='30' "
                  "fill='url(#g)'/></g>"));
  bool overlap = false;
  for (const VectorShape& s : d.shapes) {
    if (!s.gradient || s.gradient->under[3] == 0) continue;
    overlap = true;
    EXPECT_FLOAT_EQ(s.color[3], 0.5f);
    const auto c = evaluateGradient(*s.gradient, {50, 50});  // red 0.5 over blue
    EXPECT_NEAR(c[0], 0.5, 1e-9);
    EXPECT_NEAR(c[2], 0.5, 1e-9);
    EXPECT_NEAR(c[3], 1, 1e-9);
  }
  EXPECT_TRUE(overlap);
  EXPECT_TRUE(d.warnings.empty()) << d.warnings.front();
}

// ---- images against rsvg-convert ------------------------------------------------------------

constexpr uint32_t kCanvas = 160;  // pixels; the test files are 100 x 100 user units
constexpr double kEdgeTolerance = 0.02, kBadPixels = 0.005;

struct GradientCase {
  const char* file;
  double zoomX, zoomY;  // user point at the centre of the 8x view
  size_t warnings = 0;
};
void PrintTo(const GradientCase& c, std::ostream* os) { *os << c.file; }

class GradientGolden : public VulkanTest, public ::testing::WithParamInterface<GradientCase> {
 protected:
  void matchesRsvg(AntiAliasing aa, Renderer renderer);
};

TEST_P(GradientGolden, MatchesRsvgConvertAt1xAnd8x) {
  for (Renderer r : {Renderer::Mesh, Renderer::Indirect})
    for (AntiAliasing aa : {AntiAliasing::SampleShading, AntiAliasing::SampleMask, AntiAliasing::Analytic})
      matchesRsvg(aa, r);
}

void GradientGolden::matchesRsvg(AntiAliasing aa, Renderer renderer) {
  const GradientCase& c = GetParam();
  const std::string path = kSvgDir + c.file;
  const std::string mode = std::string(aa == AntiAliasing::SampleMask ? "samplemask" : antiAliasingName(aa)) +
                           (renderer == Renderer::Mesh ? "_mesh" : "_indirect");
  auto sys = createSvgTextSystem(*ctx, aa, renderer);
  ASSERT_TRUE(sys) << sys.error();
  auto art = addTestSvg(**sys, path, c.warnings);
  ASSERT_TRUE(art) << art.error();
  const ArtSlot& slot = systemArt(**sys, *art);
  EXPECT_GT(std::count_if(slot.paints.begin(), slot.paints.end(), [](uint32_t p) { return p != 0; }), 0);
  for (double zoom : {1.0, 8.0}) {
    auto r = compareWithRsvg(*ctx, **sys, *art, path, kCanvas, kCanvas, zoom, c.zoomX, c.zoomY);
    ASSERT_TRUE(r) << r.error();
    EXPECT_EQ(r->got.commands.meshDraws + r->got.commands.indirectDraws, 1u);
    const EdgeError& e = r->edge;
    std::printf("gradient_mae file=%s mode=%s zoom=%gx edge_mae=%.4f edge_pixels=%u all_mae=%.4f off_0.1=%.3f%%\n",
                c.file, mode.c_str(), zoom, e.mean, e.edgePixels, r->all.mean, 100 * r->all.bad);
    const bool ok = e.mean <= kEdgeTolerance && r->all.bad <= kBadPixels && e.edgePixels > 0;
    EXPECT_TRUE(ok) << c.file << " (" << mode << ") at " << zoom << "x: mean edge error " << e.mean
                    << ", pixels off by more than 0.1: " << 100 * r->all.bad << "%";
    if (!ok || std::getenv("MESHTEXT_SVG_IMAGES"))
      writeDiff(outputDir() + "/gradient_" + std::string(c.file) + "_" + mode + "_" + std::to_string(int(zoom)) + "x",
                r->got.image, r->reference);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Files, GradientGolden,
    ::testing::Values(GradientCase{"gradient-linear.svg", 30, 89}, GradientCase{"gradient-radial.svg", 66, 72},
                      GradientCase{"gradient-spread.svg", 50, 78}, GradientCase{"gradient-href.svg", 40, 56, 1},
                      GradientCase{"gradient-group.svg", 35, 30}),
    [](const auto& info) {
      std::string n = info.param.file;
      n = n.substr(0, n.find('.'));
      std::replace(n.begin(), n.end(), '-', '_');
      return n;
    });

// Linear compositing on an sRGB target: the paint's sRGB-encoded colour is linearized like a
// solid run colour (MT_RUN_LINEAR_PAINT), so the stored (sRGB-encoded) bytes inside the shapes
// are librsvg's; only edge pixels blend otherwise (in linear light).
class GradientCompositing : public VulkanTest {};

TEST_F(GradientCompositing, LinearCompositingOnAnSrgbTargetKeepsTheColours) {
  const std::string path = kSvgDir + "gradient-spread.svg";  // opaque stops only
  for (AntiAliasing aa : {AntiAliasing::SampleShading, AntiAliasing::Analytic}) {
    auto sys = createSvgTextSystem(*ctx, aa, Renderer::Mesh, VK_FORMAT_R8G8B8A8_SRGB, Compositing::Linear);
    ASSERT_TRUE(sys) << sys.error();
    auto art = addSystemSvg(**sys, path);
    ASSERT_TRUE(art) << art.error();
    auto r = compareWithRsvg(*ctx, **sys, *art, path, kCanvas, kCanvas, 1, 0, 0, VK_FORMAT_R8G8B8A8_SRGB);
    ASSERT_TRUE(r) << r.error();
    const PixelError& all = r->all;
    std::printf("gradient_linear_compositing mode=%s all_mae=%.4f off_0.1=%.3f%%\n", antiAliasingName(aa), all.mean,
                100 * all.bad);
    // Edges blend in linear light, which moves those pixels (about 4% of them, measured); the
    // insides must stay (sRGB-encoded values stored as linear would be off by up to 0.23).
    EXPECT_LE(all.bad, 0.06) << antiAliasingName(aa);
    EXPECT_LE(all.mean, 0.01) << antiAliasingName(aa);
    if (all.bad > 0.06 || std::getenv("MESHTEXT_SVG_IMAGES"))
      writeDiff(outputDir() + "/gradient_linear_compositing_" + antiAliasingName(aa), r->got.image, r->reference);
  }
}

}  // namespace
}  // namespace meshtext::test
