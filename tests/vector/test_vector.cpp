// Vector art: SVG import, arcs, strokes and fill rules checked on the CPU by exact
// areas; drawings rendered through the text system and compared with an independent renderer,
// librsvg's rsvg-convert (Debian's librsvg2-bin), at 1x and at 8x zoom; text and art in one
// mesh-shader draw.
//
// The image comparison. rsvg-convert (cairo) blends in sRGB-encoded, premultiplied 8-bit
// values with exact-area anti-aliasing; our side renders into an R8G8B8A8_UNORM target (not
// SRGB) with sRGB-encoded premultiplied colours, so both blend in the same space, and 4x MSAA
// resolves by a box filter. The measure is the mean absolute error per channel, 0..1, over
// edge pixels: pixels whose 3x3 neighbourhood is not flat in either image (some neighbour
// differs from the pixel by more than 2/255 in some channel). Flat areas (background and
// the inside of fills) are checked apart: at most 0.5% of them may differ by more than 3/255.
// 4x MSAA against exact area coverage differs by about 7% of a pixel's coverage on edges
// (docs/DESIGN.md §1) times the contrast of the edge: the tolerance is 0.04 at 1x and 8x (measured
// 0.005-0.023 on lavapipe); at 8x, curves flattened or offset badly would show as runs of
// wrong pixels along every edge. The references are made at run time from the committed
// SVG files (nothing hand-made is committed; rsvg-convert comes with scripts/setup.sh).
#include <algorithm>
#include <array>
#include <functional>
#include <gtest/gtest.h>
#include <memory>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>

#include "meshtext/reference.h"
#include "meshtext/text_effects.h"
#include "meshtext/vector.h"
#include "support/fonts.h"
#include "support/svg_compare.h"
#include "support/vk_test.h"

namespace meshtext::test {
namespace {

const std::string kSvgDir = std::string(MESHTEXT_SOURCE_DIR) + "/tests/svg/";

Drawing parseOk(const std::string& text) {
  Expected<Drawing> d = parseSvg(text, "test.svg");
  EXPECT_TRUE(d) << d.error();
  return d ? *d : Drawing{};
}

std::string svg(const std::string& body, const std::string& viewBox = "0 0 100 100") {
  return "<svg xmlns='http://www.w3.org/2000/svg' viewBox='" + viewBox + "'>\n" + body + "\n</svg>\n";
}

// Area of the filled region of an outline, by the builder (fill rule applied, overlaps merged).
double filledArea(const Outline& o, double tolerance = 1e-3) {
  MeshOptions mo;
  mo.tolerance = tolerance;
  Expected<GlyphMesh> m = buildGlyphMesh(o, mo);
  EXPECT_TRUE(m) << m.error();
  return m ? meshArea(*m) : 0;
}

// ---- parsing --------------------------------------------------------------------------------

TEST(SvgPath, AbsoluteAndRelativeCommandsAgree) {
  const Drawing d =
      parseOk(svg("<path d='M10 10 L30 10 H40 V30 Q40 40 30 40 T10 40 C5 40 5 35 10 30 S10 20 10 10 Z'/>\n"
                  "<path d='m10 10 l20 0 h10 v20 q0 10 -10 10 t-20 0 c-5 0 -5 -5 0 -10 s0 -10 0 -20 z'/>\n"
                  "<path d='M10,10L30,10H40V30Q40,40,30,40T10,40C5,40,5,35,10,30S10,20,10,10z'/>\n"
                  "<path d='M10 10 30 10 40 10 40 30 Q40 40 30 40 10 40 10 40 Z' fill='none'/>"));
  ASSERT_EQ(d.shapes.size(), 3u);
  const double a = outlineArea(d.shapes[0].outline);
  EXPECT_GT(std::abs(a), 500.0);
  for (int i = 1; i < 3; ++i) {
    EXPECT_NEAR(outlineArea(d.shapes[i].outline), a, 1e-9) << i;
    ASSERT_EQ(d.shapes[i].outline.contours[0].segments.size(), d.shapes[0].outline.contours[0].segments.size());
  }
}

TEST(SvgPath, ArcsFollowTheImplementationNotes) {
  // A full circle from two half arcs; radii too small are scaled up to reach (F.6.6).
  const Drawing d = parseOk(svg("<path d='M30 50 A20 20 0 0 1 70 50 A20 20 0 0 1 30 50 Z'/>"
                                "<path d='M30 50 A1 1 0 0 1 70 50 Z'/>"
                                "<path d='M0 0 A10 5 0 1 0 10 0 Z'/><path d='M0 0 A10 5 0 0 0 10 0 Z'/>"
                                "<path d='M0 0 A10 5 0 1 1 10 0 Z'/><path d='M0 0 A10 5 0 0 1 10 0 Z'/>"));
  ASSERT_EQ(d.shapes.size(), 6u);
  const double tol = d.tolerance;
  EXPECT_NEAR(std::abs(outlineArea(d.shapes[0].outline)), std::numbers::pi * 400, 2 * std::numbers::pi * 20 * tol);
  EXPECT_NEAR(std::abs(outlineArea(d.shapes[1].outline)), std::numbers::pi * 400 / 2, std::numbers::pi * 20 * tol);
  for (const Contour& c : d.shapes[0].outline.contours)
    for (const Segment& s : c.segments) EXPECT_NE(s.kind, Segment::Cubic);
  // Large-arc flag: the large arcs enclose more than the small ones, the sweep flag picks the side.
  const double large0 = outlineArea(d.shapes[2].outline), small0 = outlineArea(d.shapes[3].outline);
  const double large1 = outlineArea(d.shapes[4].outline), small1 = outlineArea(d.shapes[5].outline);
  EXPECT_GT(std::abs(large0), std::abs(small0));
  EXPECT_NEAR(large0, -large1, 1e-6);
  EXPECT_NEAR(small0, -small1, 1e-6);
  EXPECT_NEAR(std::abs(large0) + std::abs(small0), std::numbers::pi * 50, 0.05) << "the two halves make the ellipse";
}

// Radii whose squares overflow a double leave no centre (UBSan: NaN to int, found by
// fuzz_svg): the arc is drawn as its chord, with finite points only.
TEST(SvgPath, ArcsWithOverflowingRadiiBecomeTheirChord) {
  std::vector<Segment> out;
  appendArc(out, {1, 1}, 1e30, 1e-310, 45, false, false, {9, 9}, 1e-3);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].kind, Segment::Line);
  EXPECT_EQ(out[0].p[1].x, 9);
  EXPECT_EQ(out[0].p[1].y, 9);
  const Drawing d = parseOk(svg("<path d='M1 1 A1e30 1e-310 45 0 0 9 9 L1 9 Z'/>"));
  ASSERT_EQ(d.shapes.size(), 1u);
  EXPECT_NEAR(std::abs(outlineArea(d.shapes[0].outline)), 32, 1e-9);
}

TEST(SvgStyle, ColoursOpacityAndInheritance) {
  const Drawing d = parseOk(
      svg("<g fill='red' opacity='0.5'>\n"  // shapes apart: no overlap to composite
          "  <rect width='1' height='1'/>\n"
          "  <rect x='2' width='1' height='1' fill='#0f8'/>\n"
          "  <rect x='4' width='1' height='1' fill='#102030' style='fill:rgb(255, 0, 51); fill-opacity: 0.5'/>\n"
          "  <rect x='6' width='1' height='1' fill='rgb(100%, 50%, 0%)' fill-opacity='0.4'/>\n"
          "  <rect x='8' width='1' height='1' fill='CornflowerBlue'/>\n"
          "  <rect x='12' width='1' height='1' fill='none' stroke='navy' stroke-opacity='0.2'/>\n"
          "</g>"));
  ASSERT_EQ(d.shapes.size(), 6u);
  auto expectColor = [](const VectorShape& s, float r, float g, float b, float a) {
    EXPECT_NEAR(s.color[0], r, 1e-6);
    EXPECT_NEAR(s.color[1], g, 1e-6);
    EXPECT_NEAR(s.color[2], b, 1e-6);
    EXPECT_NEAR(s.color[3], a, 1e-6);
  };
  expectColor(d.shapes[0], 1, 0, 0, 0.5f);
  expectColor(d.shapes[1], 0, 1, 0x88 / 255.0f, 0.5f);
  expectColor(d.shapes[2], 1, 0, 0.2f, 0.25f);  // style wins over the attribute
  expectColor(d.shapes[3], 1, 0.5f, 0, 0.2f);
  expectColor(d.shapes[4], 100 / 255.0f, 149 / 255.0f, 237 / 255.0f, 0.5f);
  expectColor(d.shapes[5], 0, 0, 128 / 255.0f, 0.1f);
  EXPECT_TRUE(d.shapes[5].stroke);
}

TEST(SvgStyle, FillRulesNonzeroAndEvenOdd) {
  const Drawing d = parseOk(svg("<path d='M0 0 H40 V40 H0 Z M10 10 H30 V30 H10 Z'/>"
                                "<path d='M0 0 H40 V40 H0 Z M10 10 H30 V30 H10 Z' fill-rule='evenodd'/>"
                                "<path d='M0 0 H40 V40 H0 Z M10 10 V30 H30 V10 Z'/>"));
  ASSERT_EQ(d.shapes.size(), 3u);
  EXPECT_EQ(d.shapes[1].outline.fill, FillRule::EvenOdd);
  EXPECT_NEAR(filledArea(d.shapes[0].outline), 1600, 1e-6) << "same winding, nonzero: no hole";
  EXPECT_NEAR(filledArea(d.shapes[1].outline), 1200, 1e-6) << "evenodd: a hole";
  EXPECT_NEAR(filledArea(d.shapes[2].outline), 1200, 1e-6) << "opposite winding: a hole either way";
}

TEST(SvgImport, UnsupportedFeaturesAreReportedOnceAndSkipped) {
  const Drawing d = parseOk(svg("<defs><pattern id='a'/><pattern id='b'/></defs>\n"
                                "<rect width='10' height='10' fill='url(#a)' stroke='blue'/>\n"
                                "<rect width='10' height='10' fill='url(#b)'/>\n"
                                "<text x='1' y='1'>hi</text><text x='1' y='1'>again</text>\n"
                                "<filter id='f'/><rect width='5' height='5' filter='url(#f)' mask='url(#m)'/>\n"
                                "<circle r='3' cx='5' cy='5'/>"));
  EXPECT_EQ(d.shapes.size(), 3u) << "the stroke of the first rect, the filtered rect, the circle";
  std::vector<std::string> expected = {"patterns", "text", "filters", "masks"};
  for (const std::string& e : expected) {
    int n = 0;
    for (const std::string& w : d.warnings) n += w.find(e) != std::string::npos;
    EXPECT_EQ(n, 1) << e;
  }
  EXPECT_EQ(d.warnings.size(), expected.size());
}

// ---- colours (CSS Color Module Level 3) -------------------------------------------------------

struct Box {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
};
// The bounding box of an outline's points (control points included: exact for lines).
Box bounds(const Outline& o) {
  Box b;
  for (const Contour& c : o.contours)
    for (const Segment& s : c.segments)
      for (int k = 0; k < (s.kind == Segment::Line ? 2 : s.kind == Segment::Quadratic ? 3 : 4); ++k) {
        b.x0 = std::min(b.x0, s.p[k].x), b.y0 = std::min(b.y0, s.p[k].y);
        b.x1 = std::max(b.x1, s.p[k].x), b.y1 = std::max(b.y1, s.p[k].y);
      }
  return b;
}

void expectColor(const VectorShape& s, float r, float g, float b, float a, const std::string& what = "") {
  EXPECT_NEAR(s.color[0], r, 1e-6) << what;
  EXPECT_NEAR(s.color[1], g, 1e-6) << what;
  EXPECT_NEAR(s.color[2], b, 1e-6) << what;
  EXPECT_NEAR(s.color[3], a, 1e-6) << what;
}

std::string allWarnings(const Drawing& d) {
  std::string all;
  for (const std::string& w : d.warnings) all += w + "\n";
  return all;
}

// CSS Color 3 §4.3 "Extended color keywords": every keyword with its decimal RGB value as the
// specification's table lists it (147 names: 140 colours, the 7 greys spelled both ways).
struct Keyword {
  const char* name;
  int r, g, b;
};
constexpr Keyword kCss3Keywords[] = {
    {"aliceblue", 240, 248, 255},
    {"antiquewhite", 250, 235, 215},
    {"aqua", 0, 255, 255},
    {"aquamarine", 127, 255, 212},
    {"azure", 240, 255, 255},
    {"beige", 245, 245, 220},
    {"bisque", 255, 228, 196},
    {"black", 0, 0, 0},
    {"blanchedalmond", 255, 235, 205},
    {"blue", 0, 0, 255},
    {"blueviolet", 138, 43, 226},
    {"brown", 165, 42, 42},
    {"burlywood", 222, 184, 135},
    {"cadetblue", 95, 158, 160},
    {"chartreuse", 127, 255, 0},
    {"chocolate", 210, 105, 30},
    {"coral", 255, 127, 80},
    {"cornflowerblue", 100, 149, 237},
    {"cornsilk", 255, 248, 220},
    {"crimson", 220, 20, 60},
    {"cyan", 0, 255, 255},
    {"darkblue", 0, 0, 139},
    {"darkcyan", 0, 139, 139},
    {"darkgoldenrod", 184, 134, 11},
    {"darkgray", 169, 169, 169},
    {"darkgreen", 0, 100, 0},
    {"darkgrey", 169, 169, 169},
    {"darkkhaki", 189, 183, 107},
    {"darkmagenta", 139, 0, 139},
    {"darkolivegreen", 85, 107, 47},
    {"darkorange", 255, 140, 0},
    {"darkorchid", 153, 50, 204},
    {"darkred", 139, 0, 0},
    {"darksalmon", 233, 150, 122},
    {"darkseagreen", 143, 188, 143},
    {"darkslateblue", 72, 61, 139},
    {"darkslategray", 47, 79, 79},
    {"darkslategrey", 47, 79, 79},
    {"darkturquoise", 0, 206, 209},
    {"darkviolet", 148, 0, 211},
    {"deeppink", 255, 20, 147},
    {"deepskyblue", 0, 191, 255},
    {"dimgray", 105, 105, 105},
    {"dimgrey", 105, 105, 105},
    {"dodgerblue", 30, 144, 255},
    {"firebrick", 178, 34, 34},
    {"floralwhite", 255, 250, 240},
    {"forestgreen", 34, 139, 34},
    {"fuchsia", 255, 0, 255},
    {"gainsboro", 220, 220, 220},
    {"ghostwhite", 248, 248, 255},
    {"gold", 255, 215, 0},
    {"goldenrod", 218, 165, 32},
    {"gray", 128, 128, 128},
    {"green", 0, 128, 0},
    {"greenyellow", 173, 255, 47},
    {"grey", 128, 128, 128},
    {"honeydew", 240, 255, 240},
    {"hotpink", 255, 105, 180},
    {"indianred", 205, 92, 92},
    {"indigo", 75, 0, 130},
    {"ivory", 255, 255, 240},
    {"khaki", 240, 230, 140},
    {"lavender", 230, 230, 250},
    {"lavenderblush", 255, 240, 245},
    {"lawngreen", 124, 252, 0},
    {"lemonchiffon", 255, 250, 205},
    {"lightblue", 173, 216, 230},
    {"lightcoral", 240, 128, 128},
    {"lightcyan", 224, 255, 255},
    {"lightgoldenrodyellow", 250, 250, 210},
    {"lightgray", 211, 211, 211},
    {"lightgreen", 144, 238, 144},
    {"lightgrey", 211, 211, 211},
    {"lightpink", 255, 182, 193},
    {"lightsalmon", 255, 160, 122},
    {"lightseagreen", 32, 178, 170},
    {"lightskyblue", 135, 206, 250},
    {"lightslategray", 119, 136, 153},
    {"lightslategrey", 119, 136, 153},
    {"lightsteelblue", 176, 196, 222},
    {"lightyellow", 255, 255, 224},
    {"lime", 0, 255, 0},
    {"limegreen", 50, 205, 50},
    {"linen", 250, 240, 230},
    {"magenta", 255, 0, 255},
    {"maroon", 128, 0, 0},
    {"mediumaquamarine", 102, 205, 170},
    {"mediumblue", 0, 0, 205},
    {"mediumorchid", 186, 85, 211},
    {"mediumpurple", 147, 112, 219},
    {"mediumseagreen", 60, 179, 113},
    {"mediumslateblue", 123, 104, 238},
    {"mediumspringgreen", 0, 250, 154},
    {"mediumturquoise", 72, 209, 204},
    {"mediumvioletred", 199, 21, 133},
    {"midnightblue", 25, 25, 112},
    {"mintcream", 245, 255, 250},
    {"mistyrose", 255, 228, 225},
    {"moccasin", 255, 228, 181},
    {"navajowhite", 255, 222, 173},
    {"navy", 0, 0, 128},
    {"oldlace", 253, 245, 230},
    {"olive", 128, 128, 0},
    {"olivedrab", 107, 142, 35},
    {"orange", 255, 165, 0},
    {"orangered", 255, 69, 0},
    {"orchid", 218, 112, 214},
    {"palegoldenrod", 238, 232, 170},
    {"palegreen", 152, 251, 152},
    {"paleturquoise", 175, 238, 238},
    {"palevioletred", 219, 112, 147},
    {"papayawhip", 255, 239, 213},
    {"peachpuff", 255, 218, 185},
    {"peru", 205, 133, 63},
    {"pink", 255, 192, 203},
    {"plum", 221, 160, 221},
    {"powderblue", 176, 224, 230},
    {"purple", 128, 0, 128},
    {"red", 255, 0, 0},
    {"rosybrown", 188, 143, 143},
    {"royalblue", 65, 105, 225},
    {"saddlebrown", 139, 69, 19},
    {"salmon", 250, 128, 114},
    {"sandybrown", 244, 164, 96},
    {"seagreen", 46, 139, 87},
    {"seashell", 255, 245, 238},
    {"sienna", 160, 82, 45},
    {"silver", 192, 192, 192},
    {"skyblue", 135, 206, 235},
    {"slateblue", 106, 90, 205},
    {"slategray", 112, 128, 144},
    {"slategrey", 112, 128, 144},
    {"snow", 255, 250, 250},
    {"springgreen", 0, 255, 127},
    {"steelblue", 70, 130, 180},
    {"tan", 210, 180, 140},
    {"teal", 0, 128, 128},
    {"thistle", 216, 191, 216},
    {"tomato", 255, 99, 71},
    {"turquoise", 64, 224, 208},
    {"violet", 238, 130, 238},
    {"wheat", 245, 222, 179},
    {"white", 255, 255, 255},
    {"whitesmoke", 245, 245, 245},
    {"yellow", 255, 255, 0},
    {"yellowgreen", 154, 205, 50},
};

TEST(SvgColour, EveryCss3KeywordHasItsValue) {
  ASSERT_EQ(std::size(kCss3Keywords), 147u);
  std::string body;
  int grey = 0, gray = 0;
  for (const Keyword& k : kCss3Keywords) {
    std::string upper = k.name;
    for (char& c : upper) c = char(std::toupper((unsigned char)c));
    // As written, and in capitals (keywords are ASCII case-insensitive).
    body += "<rect width='1' height='1' fill='" + std::string(k.name) + "'/><rect width='1' height='1' fill='" + upper +
            "'/>\n";
    grey += std::string_view(k.name).find("grey") != std::string_view::npos;
    gray += std::string_view(k.name).find("gray") != std::string_view::npos;
  }
  EXPECT_EQ(grey, 7);
  EXPECT_EQ(gray, 7);
  const Drawing d = parseOk(svg(body));
  EXPECT_TRUE(d.warnings.empty()) << allWarnings(d);
  ASSERT_EQ(d.shapes.size(), 2 * std::size(kCss3Keywords));
  for (size_t i = 0; i < std::size(kCss3Keywords); ++i) {
    const Keyword& k = kCss3Keywords[i];
    for (int j = 0; j < 2; ++j) expectColor(d.shapes[2 * i + j], k.r / 255.0f, k.g / 255.0f, k.b / 255.0f, 1, k.name);
  }
}

// One rect per value, each in a red group: a value that is not a colour leaves red (and a warning).
Drawing fills(const std::vector<std::string>& values) {
  std::string body = "<g fill='red'>\n";
  for (const std::string& v : values) body += "<rect width='1' height='1' fill='" + v + "'/>\n";
  Expected<Drawing> d = parseSvg(svg(body + "</g>"), "colours.svg");
  EXPECT_TRUE(d) << d.error();
  if (d) {
    EXPECT_EQ(d->shapes.size(), values.size());
  }
  return d && d->shapes.size() == values.size() ? *d : Drawing{};
}

TEST(SvgColour, HexAndFunctionalForms) {
  const Drawing d =
      fills({"#f80", "#F808", "#ff8000", "#FF800080", "rgb(255, 128, 0)", "RGB(100%, 50%, 0%)", "rgb(300, -20, 127.5)",
             "rgb(150%, -5%, 50%)", "rgba(255, 0, 0, 0.25)", "rgba(0%, 0%, 100%, 2)", "rgb(0 255 0 / 50%)",
             "rgba(1,2,3)", "transparent", "Transparent", " lime "});
  ASSERT_FALSE(d.shapes.empty());
  EXPECT_TRUE(d.warnings.empty()) << allWarnings(d);
  const float h88 = 0x88 / 255.0f, h80 = 0x80 / 255.0f;
  expectColor(d.shapes[0], 1, h88, 0, 1, "#rgb: each digit doubled");
  expectColor(d.shapes[1], 1, h88, 0, h88, "#rgba");
  expectColor(d.shapes[2], 1, h80, 0, 1, "#rrggbb");
  expectColor(d.shapes[3], 1, h80, 0, h80, "#rrggbbaa");
  expectColor(d.shapes[4], 1, 128 / 255.0f, 0, 1, "rgb() numbers");
  expectColor(d.shapes[5], 1, 0.5f, 0, 1, "rgb() percentages");
  expectColor(d.shapes[6], 1, 0, 0.5f, 1, "numbers clamped to 0..255");
  expectColor(d.shapes[7], 1, 0, 0.5f, 1, "percentages clamped to 0..100%");
  expectColor(d.shapes[8], 1, 0, 0, 0.25f, "rgba()");
  expectColor(d.shapes[9], 0, 0, 1, 1, "alpha clamped to 0..1");
  expectColor(d.shapes[10], 0, 1, 0, 0.5f, "space-separated, alpha after '/'");
  expectColor(d.shapes[11], 1 / 255.0f, 2 / 255.0f, 3 / 255.0f, 1, "rgba() with three values");
  expectColor(d.shapes[12], 0, 0, 0, 0, "transparent is rgba(0, 0, 0, 0)");
  expectColor(d.shapes[13], 0, 0, 0, 0, "transparent, any case");
  expectColor(d.shapes[14], 0, 1, 0, 1, "white space around");
}

TEST(SvgColour, HslFollowsTheCss3Algorithm) {
  // Expected values worked by hand with CSS Color 3 §4.2.4 (m2 = l(s + 1) for l <= 1/2, else
  // l + s - ls; m1 = 2l - m2; each channel hue.to.rgb of h + 1/3, h, h - 1/3).
  const Drawing d = fills({"hsl(0, 100%, 50%)", "hsl(120, 100%, 25%)", "hsl(240, 100%, 50%)", "hsl(30, 100%, 50%)",
                           "hsl(200, 50%, 75%)", "hsl(-120, 100%, 50%)", "hsl(480, 100%, 50%)", "hsl(0, 0%, 50%)",
                           "hsla(120, 100%, 50%, 0.5)", "hsl(60, 150%, 50%)", "HSL(120deg 100% 25%)"});
  ASSERT_FALSE(d.shapes.empty());
  EXPECT_TRUE(d.warnings.empty()) << allWarnings(d);
  expectColor(d.shapes[0], 1, 0, 0, 1, "red");
  expectColor(d.shapes[1], 0, 0.5f, 0, 1, "green");
  expectColor(d.shapes[2], 0, 0, 1, 1, "blue");
  expectColor(d.shapes[3], 1, 0.5f, 0, 1, "orange");
  // l = 3/4: m2 = 3/4 + 1/2 - 3/8 = 7/8, m1 = 5/8; h = 5/9: r = m1, g = m1 + (m2 - m1)(2/3 - h)6 = 19/24, b = m2.
  expectColor(d.shapes[4], 5 / 8.0f, 19 / 24.0f, 7 / 8.0f, 1, "a light blue");
  expectColor(d.shapes[5], 0, 0, 1, 1, "a negative hue wraps");
  expectColor(d.shapes[6], 0, 1, 0, 1, "a hue over 360 wraps");
  expectColor(d.shapes[7], 0.5f, 0.5f, 0.5f, 1, "no saturation: grey");
  expectColor(d.shapes[8], 0, 1, 0, 0.5f, "hsla()");
  expectColor(d.shapes[9], 1, 1, 0, 1, "saturation clamped to 100%");
  expectColor(d.shapes[10], 0, 0.5f, 0, 1, "deg, space-separated, any case");
}

TEST(SvgColour, InvalidColoursAreIgnored) {
  const std::vector<std::string> bad = {"grean",
                                        "#12",
                                        "#12345",
                                        "#ggg",
                                        "rgb(1, 2)",
                                        "rgb(1, 2, 3,)",
                                        "rgb(0, 100%, 0)",
                                        "rgb(1, 2, 3, 4, 5)",
                                        "hsl(120, 100, 50)",
                                        "hsl(1%, 2%, 3%)",
                                        "rgb (1, 2, 3)",
                                        "rgb(1, 2, 3"};
  const Drawing d = fills(bad);
  ASSERT_FALSE(d.shapes.empty());
  for (const VectorShape& s : d.shapes) expectColor(s, 1, 0, 0, 1, "the inherited red");
  ASSERT_EQ(d.warnings.size(), bad.size()) << allWarnings(d);
  for (size_t i = 0; i < bad.size(); ++i) {
    EXPECT_NE(d.warnings[i].find("colours.svg:" + std::to_string(i + 3) + ": fill: "), std::string::npos)
        << d.warnings[i];
    EXPECT_NE(d.warnings[i].find("colour '" + bad[i] + "', ignored"), std::string::npos) << d.warnings[i];
  }
  EXPECT_EQ(d.warnings[0], "colours.svg:3: fill: unknown colour 'grean', ignored");
}

TEST(SvgColour, CurrentColorTakesTheElementsColor) {
  const Drawing d = parseOk(
      svg("<g color='red' fill='currentColor' stroke='currentColor'>\n"
          "  <rect width='1' height='1' stroke='none'/>\n"
          "  <rect width='1' height='1' color='blue' stroke='none'/>\n"
          "  <g color='rgba(0, 255, 0, 0.5)'><rect width='1' height='1' fill-opacity='0.5'/></g>\n"
          "  <rect width='1' height='1' color='blue' style='color: inherit' fill='CURRENTCOLOR' stroke='none'/>\n"
          "  <rect width='1' height='1' color='blue' style='color: currentColor' stroke='none'/>\n"
          "  <rect width='1' height='1' color='nocolour' stroke='none'/>\n"
          "</g>\n"
          "<rect width='1' height='1' fill='currentColor'/>"));
  ASSERT_EQ(d.shapes.size(), 8u);
  expectColor(d.shapes[0], 1, 0, 0, 1, "the inherited color");
  // CSS Color 4, as browsers and librsvg: the inherited fill is the keyword, the colour the element's.
  expectColor(d.shapes[1], 0, 0, 1, 1, "the element's own color");
  expectColor(d.shapes[2], 0, 1, 0, 0.25f, "the colour's alpha times fill-opacity");
  expectColor(d.shapes[3], 0, 1, 0, 0.5f, "a stroke with the colour's alpha");
  EXPECT_TRUE(d.shapes[3].stroke);
  expectColor(d.shapes[4], 1, 0, 0, 1, "color: inherit, over the attribute");
  expectColor(d.shapes[5], 1, 0, 0, 1, "color: currentColor is inherit, over the attribute");
  expectColor(d.shapes[6], 1, 0, 0, 1, "an invalid color is ignored");
  expectColor(d.shapes[7], 0, 0, 0, 1, "the initial color is black");
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_EQ(d.warnings[0], "test.svg:8: color: unknown colour 'nocolour', ignored");
}

TEST(SvgColour, AlphaMultipliesWithTheOpacities) {
  const Drawing d =
      parseOk(svg("<g opacity='0.5'>\n"  // shapes apart: no overlap to composite
                  "<rect width='1' height='1' fill='rgba(255, 0, 0, 0.5)' fill-opacity='0.5'/>\n"
                  "<rect x='2' width='1' height='1' fill='none' stroke='#0000ff80' stroke-opacity='50%'/>\n"
                  "<rect x='4' width='1' height='1' fill='hsla(0, 100%, 50%, 0.4)' opacity='0.5'/>\n"
                  "<rect x='6' width='1' height='1' fill='transparent' stroke='none'/>\n"
                  "</g>"));
  ASSERT_EQ(d.shapes.size(), 4u);
  expectColor(d.shapes[0], 1, 0, 0, 0.125f, "0.5 x 0.5 x 0.5");
  expectColor(d.shapes[1], 0, 0, 1, 0x80 / 255.0f * 0.25f, "stroke: 0x80 x 50% x 0.5");
  expectColor(d.shapes[2], 1, 0, 0, 0.1f, "0.4 x 0.5 x 0.5");
  expectColor(d.shapes[3], 0, 0, 0, 0, "transparent");
}

// ---- errors: SVG 2 "Error processing", CSS "invalid values are ignored" ----------------------

// Filter Effects 1: a filter whose only primitive is feGaussianBlur of the SourceGraphic (or
// the CSS function blur()) blurs the element's shapes by stdDeviation in its user space.
TEST(SvgFilter, GaussianBlursInUserSpace) {
  const Drawing d = parseOk(svg(
      "<defs><filter id='b'><feGaussianBlur stdDeviation='2'/></filter>\n"
      "<filter id='src'><desc>a soft edge</desc><feGaussianBlur in='SourceGraphic' stdDeviation='1.5 1.5'/></filter>\n"
      "<filter id='box' primitiveUnits='objectBoundingBox'><feGaussianBlur stdDeviation='0.1'/></filter>\n"
      "<filter id='zero'><feGaussianBlur stdDeviation='0'/></filter>\n"
      "<filter id='negative'><feGaussianBlur stdDeviation='-3'/></filter>\n"
      "<filter id='unset'><feGaussianBlur/></filter></defs>\n"
      "<rect width='10' height='10' filter='url(#b)'/>\n"
      "<rect width='10' height='10' transform='scale(3)' filter='url(#b)'/>\n"
      "<rect width='10' height='10' style='filter: url(\"#src\")'/>\n"
      "<rect width='20' height='20' filter='url(#box)'/>\n"
      "<g filter='url(#b)'><rect width='10' height='10' filter='url(#src)'/></g>\n"
      "<rect width='10' height='10' filter='blur(4px)'/>\n"
      "<rect width='10' height='10' filter='blur(0.25in)'/>\n"
      "<rect width='10' height='10' filter='url(#zero)'/>\n"
      "<rect width='10' height='10' filter='url(#negative)'/>\n"
      "<rect width='10' height='10' filter='url(#unset)'/>\n"
      "<rect width='10' height='10' filter='none'/>"));
  EXPECT_TRUE(d.warnings.empty()) << allWarnings(d);
  const double expected[] = {2, 6, 1.5, 2, std::sqrt(2.0 * 2 + 1.5 * 1.5), 4, 24, 0, 0, 0, 0};
  ASSERT_EQ(d.shapes.size(), std::size(expected));
  for (size_t k = 0; k < d.shapes.size(); ++k) EXPECT_NEAR(d.shapes[k].blur, expected[k], 1e-9) << "shape " << k;
}

TEST(SvgFilter, WhatIsNotOneBlurIsReportedAndDrawnSharp) {
  const Drawing d = parseOk(
      svg("<defs><filter id='shadow'><feOffset dx='2' dy='2'/><feGaussianBlur stdDeviation='2'/>"
          "<feMerge><feMergeNode/><feMergeNode in='SourceGraphic'/></feMerge></filter>\n"
          "<filter id='alpha'><feGaussianBlur in='SourceAlpha' stdDeviation='2'/></filter>\n"
          "<filter id='bad'><feGaussianBlur stdDeviation='2 3 4'/></filter>\n"
          "<filter id='wide'><feGaussianBlur stdDeviation='4 1'/></filter>\n"
          "<linearGradient id='g'/></defs>\n"
          "<rect width='10' height='10' filter='url(#shadow)'/>\n"  // line 7
          "<rect width='10' height='10' filter='url(#shadow)'/>\n"  // reported once
          "<rect width='10' height='10' filter='url(#alpha)'/>\n"
          "<rect width='10' height='10' filter='url(#bad)'/>\n"  // line 10
          "<rect width='10' height='10' filter='url(#missing)'/>\n"
          "<rect width='10' height='10' filter='url(#g)'/>\n"
          "<rect width='10' height='10' filter='url(other.svg#f)'/>\n"
          "<rect width='10' height='10' filter='sepia(1)'/>\n"
          "<rect width='10' height='10' filter='blur(lots)'/>\n"  // line 15
          "<rect width='10' height='10' filter='url(#wide)'/>\n"
          "<rect width='10' height='10' transform='scale(4 1)' filter='blur(1)'/>\n"
          "<g filter='blur(1)'><rect width='10' height='10'/><rect x='5' width='10' height='10'/></g>\n"
          "<g clip-path='url(#c)'><rect width='10' height='10' filter='blur(1)'/></g>\n"
          "<clipPath id='c'><rect width='5' height='5'/></clipPath>\n"
          "<g opacity='0.5'><rect width='10' height='10' filter='blur(1)'/><rect x='5' width='10' height='10'/></g>"));
  const std::string all = allWarnings(d);
  const char* expected[] = {
      "test.svg:7: filters other than one feGaussianBlur of the SourceGraphic (feOffset, feGaussianBlur, feMerge) not supported",
      "test.svg:9: filters other than one feGaussianBlur of the SourceGraphic (feGaussianBlur of SourceAlpha) not "
      "supported",
      "test.svg:4: stdDeviation: expected one or two numbers, got '2 3 4', not blurred",
      "test.svg:11: filter: '#missing' names no element, not filtered",
      "test.svg:12: filter: '#g' is not a <filter>, not filtered",
      "test.svg:13: references to other files not supported",
      "test.svg:14: filter functions other than blur() not supported",
      "test.svg:15: filter: blur(): ",
      "test.svg:16: filter: a blur stretched more one way than the other drawn with one standard deviation",
      "test.svg:18: filter: overlapping shapes under one filter are blurred each on its own",
      "test.svg:19: clip-path: a blurred shape is cut before its blur, not after",
      "test.svg:21: opacity: group opacity applied to each shape (blurred shapes",
  };
  for (const char* e : expected) EXPECT_NE(all.find(e), std::string::npos) << e << "\nin:\n" << all;
  EXPECT_EQ(d.warnings.size(), std::size(expected)) << all;
  // Every shape drawn; the unfiltered ones sharp, the blurs where a blur was read.
  ASSERT_EQ(d.shapes.size(), 16u);
  for (size_t k = 0; k < 9; ++k) EXPECT_EQ(d.shapes[k].blur, 0) << "shape " << k;
  EXPECT_NEAR(d.shapes[9].blur, 2, 1e-9);   // sqrt(4 * 1): the geometric mean
  EXPECT_NEAR(d.shapes[10].blur, 2, 1e-9);  // 1 * sqrt(4 * 1)
  for (size_t k = 11; k < 15; ++k) EXPECT_EQ(d.shapes[k].blur, 1) << "shape " << k;
  EXPECT_EQ(d.shapes[15].blur, 0);
}

// A shape's blur becomes its run's blurSigma in pixels: times the placement's scale for HUD
// art; through the run transform (perspective divide included) at the shape's centre for
// world art, checked here against a finite-difference Jacobian.
TEST(SvgFilter, BlursBecomePixelsThroughTheRunTransform) {
  const Drawing d = parseOk(svg("<rect x='10' y='10' width='20' height='20' filter='blur(2)'/>\n"
                                "<rect x='50' y='10' width='20' height='20'/>"));
  GlyphTables tables;
  std::vector<std::string> errors;
  const ArtSlot art = addDrawing(tables, d, "test.svg", &errors);
  EXPECT_TRUE(errors.empty());
  ASSERT_EQ(art.blurs.size(), 2u);
  std::vector<gpu::GpuCharacter> characters;
  std::vector<gpu::GpuRun> runs;
  appendHudArt(art, {5, 7, 1.5f}, 1, false, 200, 100, 0.5f, 1e-4f, characters, runs);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_FLOAT_EQ(runs[0].blurSigma, 3.0f);  // 2 user units at 1.5 px each
  EXPECT_EQ(runs[1].blurSigma, 0.0f);
  EXPECT_NEAR(runBlurPx(runs[0], {20, -20}, 2, 200, 100), 3.0, 1e-5) << "the HUD run maps 1.5 px per unit";
  // A perspective transform: clip = M (x, y, 0, 1) with w = 2 + 0.01 x + 0.02 y.
  gpu::GpuRun run = runs[0];
  const float m[16] = {0.3f, 0.05f, 0, 0.01f, -0.02f, 0.4f, 0, 0.02f, 0, 0, 1, 0, 0.1f, -0.2f, 0.5f, 2};
  std::copy(m, m + 16, run.transform.m);
  auto pixel = [&](double x, double y) {
    const double cx = m[0] * x + m[4] * y + m[12], cy = m[1] * x + m[5] * y + m[13], w = m[3] * x + m[7] * y + m[15];
    return std::array<double, 2>{(cx / w + 1) * 100, (cy / w + 1) * 50};
  };
  const double h = 1e-3, x = 20, y = -20;
  const auto p0 = pixel(x, y), px = pixel(x + h, y), py = pixel(x, y + h);
  const double det = ((px[0] - p0[0]) * (py[1] - p0[1]) - (py[0] - p0[0]) * (px[1] - p0[1])) / (h * h);
  EXPECT_NEAR(runBlurPx(run, {float(x), float(y)}, 2, 200, 100), 2 * std::sqrt(std::abs(det)), 1e-3);
  blurArtRuns(art, tables, std::span(&run, 1), 200, 100);
  EXPECT_NEAR(run.blurSigma, runBlurPx(run, {20, -20}, 2, 200, 100), 1e-5) << "at the shape's centre (20, -20)";
  // Behind the eye: no blur; a huge one: held to kMaxShadowBlurPx / 2.
  run.transform.m[15] = -100;
  EXPECT_EQ(runBlurPx(run, {0, 0}, 2, 200, 100), 0.0f);
  EXPECT_EQ(runBlurPx(runs[0], {0, 0}, 1e9, 200, 100), kMaxShadowBlurPx / 2);
}

TEST(SvgErrors, AnInvalidValueIsIgnoredWithOneWarning) {
  Expected<Drawing> d = parseSvg(svg("<g fill='red' stroke='blue' stroke-width='4'>\n"
                                     "<rect width='10' height='10' fill='grean'/>\n"
                                     "</g>"),
                                 "icon.svg");
  ASSERT_TRUE(d) << d.error();
  ASSERT_EQ(d->shapes.size(), 2u) << "the fill and the stroke: the rest of the element is drawn";
  expectColor(d->shapes[0], 1, 0, 0, 1, "the inherited fill");
  ASSERT_EQ(d->warnings.size(), 1u);
  EXPECT_EQ(d->warnings[0], "icon.svg:3: fill: unknown colour 'grean', ignored");
  ASSERT_EQ(d->warningDetails.size(), 1u);
  EXPECT_EQ(d->warningDetails[0].line, 3);
  EXPECT_EQ(d->warningDetails[0].attribute, "fill");
  EXPECT_EQ(d->warningDetails[0].text, d->warnings[0]);
}

TEST(SvgErrors, ABadStyleDeclarationLeavesThePresentationAttribute) {
  // CSS drops the invalid declaration: the attribute (lower in the cascade) applies; a valid
  // later declaration wins over an invalid earlier one and the reverse.
  const Drawing d = parseOk(svg("<g fill='blue'>\n"
                                "<rect width='1' height='1' fill='red' style='fill: grean'/>\n"
                                "<rect width='1' height='1' style='fill: lime; fill: grean'/>\n"
                                "<rect width='1' height='1' style='fill: grean; FILL: lime !important'/>\n"
                                "<rect width='1' height='1' fill='grean' style='fill: inherit'/>\n"
                                "</g>"));
  ASSERT_EQ(d.shapes.size(), 4u);
  expectColor(d.shapes[0], 1, 0, 0, 1, "the attribute under the bad declaration");
  expectColor(d.shapes[1], 0, 1, 0, 1, "the earlier valid declaration");
  expectColor(d.shapes[2], 0, 1, 0, 1, "the later valid declaration");
  expectColor(d.shapes[3], 0, 0, 1, 1, "inherit over a bad attribute");
  ASSERT_EQ(d.warnings.size(), 4u) << allWarnings(d);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(d.warningDetails[i].line, i + 3);
}

TEST(SvgErrors, InvalidPropertiesKeepTheInheritedValue) {
  const Drawing good =
      parseOk(svg("<g stroke='blue' stroke-width='4' stroke-linecap='square' stroke-linejoin='round' "
                  "stroke-miterlimit='2' fill-rule='evenodd' opacity='0.5' fill-opacity='0.5'>\n"
                  "<path d='M10 10 H40 V40 H10 Z M20 20 H30 V30 H20 Z'/>\n<path d='M50 50 L60 60' fill='none'/>\n"
                  "</g>"));
  const Drawing bad = parseOk(svg("<g stroke='blue' stroke-width='4' stroke-linecap='square' stroke-linejoin='round' "
                                  "stroke-miterlimit='2' fill-rule='evenodd' opacity='0.5' fill-opacity='0.5'>\n"
                                  "<path d='M10 10 H40 V40 H10 Z M20 20 H30 V30 H20 Z' stroke-width='-1' "
                                  "stroke-linejoin='miter-round' fill-rule='odd' opacity='half' fill-opacity='1/2' "
                                  "stroke-miterlimit='0.5' visibility='maybe' stroke='#12'/>\n"
                                  "<path d='M50 50 L60 60' fill='none' stroke-linecap='miter' stroke-width='thick' "
                                  "font-size='-3'/>\n"
                                  "</g>"));
  ASSERT_EQ(good.shapes.size(), 3u);
  ASSERT_EQ(bad.shapes.size(), good.shapes.size());
  for (size_t i = 0; i < good.shapes.size(); ++i) {
    EXPECT_EQ(bad.shapes[i].outline.fill, good.shapes[i].outline.fill) << i;
    EXPECT_NEAR(filledArea(bad.shapes[i].outline), filledArea(good.shapes[i].outline), 1e-6) << i;
    for (int k = 0; k < 4; ++k) EXPECT_EQ(bad.shapes[i].color[k], good.shapes[i].color[k]) << i;
  }
  const std::vector<std::string> expected = {
      "test.svg:3: stroke: invalid colour '#12', ignored",
      "test.svg:3: fill-opacity: expected a number or a percentage, got '1/2', ignored",
      "test.svg:3: opacity: expected a number or a percentage, got 'half', ignored",
      "test.svg:3: stroke-width: negative value '-1', ignored",
      "test.svg:3: stroke-miterlimit: expected a number of at least 1, got '0.5', ignored",
      "test.svg:3: fill-rule: unknown value 'odd', ignored",
      "test.svg:3: stroke-linejoin: unknown value 'miter-round', ignored",
      "test.svg:3: visibility: unknown value 'maybe', ignored",
      "test.svg:4: font-size: negative size '-3', ignored",
      "test.svg:4: stroke-width: expected a length, got 'thick', ignored",
      "test.svg:4: stroke-linecap: unknown value 'miter', ignored"};
  EXPECT_EQ(bad.warnings, expected) << allWarnings(bad);
}

TEST(SvgErrors, AnUnknownTransformDropsThatAttributeOnly) {
  const Drawing d =
      parseOk(svg("<g transform='translate(10 0)'>\n"
                  "<rect width='10' height='10' fill='red' transform='translate(5 5) spin(30)'/>\n"
                  "<g transform='scale(2' fill='lime'><rect width='10' height='10' transform='translate(0 20)'/></g>\n"
                  "<rect width='10' height='10' transform='rotate(1 2)'/>\n"
                  "</g>"));
  ASSERT_EQ(d.shapes.size(), 3u);
  const Box a = bounds(d.shapes[0].outline), b = bounds(d.shapes[1].outline), c = bounds(d.shapes[2].outline);
  EXPECT_EQ(a.x0, 10);  // the parent's translation only
  EXPECT_EQ(a.y0, 0);
  expectColor(d.shapes[0], 1, 0, 0, 1, "the other attributes apply");
  EXPECT_EQ(b.x0, 10);  // the group's bad transform dropped, the child's own kept
  EXPECT_EQ(b.y0, 20);
  EXPECT_EQ(b.x1, 20);
  expectColor(d.shapes[1], 0, 1, 0, 1, "the group's fill applies");
  EXPECT_EQ(c.x0, 10);
  ASSERT_EQ(d.warnings.size(), 3u) << allWarnings(d);
  EXPECT_EQ(d.warnings[0], "test.svg:3: transform: unknown transform spin() with 1 values, the attribute ignored");
  EXPECT_EQ(d.warningDetails[1].attribute, "transform");
  EXPECT_EQ(d.warningDetails[1].line, 4);
  EXPECT_EQ(d.warningDetails[2].line, 5);
}

TEST(SvgErrors, BadPathDataDrawsUpToTheError) {
  // SVG 2 §9.5.4: everything up to the last complete segment before the error.
  Expected<Drawing> d = parseSvg(svg("<path d='M0 0 H40 V40 H0 Z M50 50 L 60 x'/>\n"
                                     "<path d='M0 0 H50 V50 L 0 x'/>\n"
                                     "<path d='M0 0 H50 V50 Q'/>\n"
                                     "<path d='L 10 10'/>\n"
                                     "<path d='M0 0 L 10 0 10 10 X 0 10'/>"),
                                 "bad.svg");
  ASSERT_TRUE(d) << d.error();
  ASSERT_EQ(d->shapes.size(), 4u) << "a path without a moveto draws nothing";
  EXPECT_NEAR(filledArea(d->shapes[0].outline), 1600, 1e-6) << "the square before the bad subpath";
  EXPECT_NEAR(filledArea(d->shapes[1].outline), 1250, 1e-6) << "H and V, closed for the fill: a triangle";
  EXPECT_NEAR(filledArea(d->shapes[2].outline), 1250, 1e-6) << "Q without its numbers";
  EXPECT_NEAR(filledArea(d->shapes[3].outline), 50, 1e-6) << "the two lines before 'X'";
  const std::vector<std::string> expected = {
      "bad.svg:2: d: bad path data at character 31: expected a number for 'L', drawn up to the last segment before it",
      "bad.svg:3: d: bad path data at character 18: expected a number for 'L', drawn up to the last segment before it",
      "bad.svg:4: d: bad path data at the end: expected a number for 'Q', drawn up to the last segment before it",
      "bad.svg:5: d: bad path data at character 1: path data must start with M or m, drawn up to the last segment "
      "before it",
      "bad.svg:6: d: bad path data at character 19: unknown command 'X', drawn up to the last segment before it"};
  EXPECT_EQ(d->warnings, expected) << allWarnings(*d);
}

TEST(SvgErrors, BadLengthsAndPointsAreIgnored) {
  const Drawing d = parseOk(svg("<rect x='left' y='2' width='10' height='10'/>\n"
                                "<rect width='-5' height='10'/>\n"
                                "<rect width='10' height='10' rx='-1' ry='2'/>\n"
                                "<circle cx='5' cy='5' r='-1'/>\n"
                                "<polygon points='0 0 10 0 10 10 x 5'/>\n"
                                "<polygon points='0 0 10 0 10 10 20'/>\n"
                                "<line x1='0' y1='0' x2='1 0' y2='10' fill='none' stroke='black'/>"));
  ASSERT_EQ(d.shapes.size(), 5u) << "the width -5 rect and the r -1 circle are not drawn";
  const Box a = bounds(d.shapes[0].outline);
  EXPECT_EQ(a.x0, 0);
  EXPECT_EQ(a.y0, 2);
  // Four quarter circles of radius 2 in quadratics within the tolerance: within 2 pi r tol.
  EXPECT_NEAR(filledArea(d.shapes[1].outline), 100 - (4 - std::numbers::pi) * 4, 4 * std::numbers::pi * d.tolerance)
      << "rx from ry";
  EXPECT_NEAR(filledArea(d.shapes[2].outline), 50, 1e-9) << "the pairs before the error";
  EXPECT_NEAR(filledArea(d.shapes[3].outline), 50, 1e-9) << "the odd coordinate dropped";
  EXPECT_NEAR(bounds(d.shapes[4].outline).x1, 0.5, 1e-9) << "x2 ignored: 0, a vertical line of width 1";
  const std::vector<std::string> expected = {
      "test.svg:2: x: expected a length, got 'left', ignored",
      "test.svg:3: width: negative value '-5', ignored",
      "test.svg:4: rx: negative value '-1', ignored",
      "test.svg:5: r: negative value '-1', ignored",
      "test.svg:6: points: expected a number at character 16, drawn up to the last pair before it",
      "test.svg:7: points: an odd number of coordinates, the last one ignored",
      "test.svg:8: x2: expected a length, got '1 0', ignored"};
  EXPECT_EQ(d.warnings, expected) << allWarnings(d);
}

TEST(SvgErrors, BadRootAttributesAreIgnored) {
  Expected<Drawing> d = parseSvg("<svg xmlns='http://www.w3.org/2000/svg' width='200' height='wide'\n"
                                 "     viewBox='0 0 -10 10' fill='grean'>\n"
                                 "<rect width='10' height='10'/></svg>",
                                 "root.svg");
  ASSERT_TRUE(d) << d.error();
  ASSERT_EQ(d->shapes.size(), 1u);
  expectColor(d->shapes[0], 0, 0, 0, 1, "the initial fill");
  EXPECT_EQ(d->viewBox, (std::array<double, 4>{0, 0, 200, 150})) << "no viewBox: the size, 150 the default height";
  EXPECT_EQ(d->width, 200);
  EXPECT_EQ(d->height, 150);
  const std::vector<std::string> expected = {
      "root.svg:2: fill: unknown colour 'grean', ignored", "root.svg:1: height: expected a length, got 'wide', ignored",
      "root.svg:2: viewBox: expected x y width height with positive sizes, got '0 0 -10 10', ignored"};
  EXPECT_EQ(d->warnings.size(), expected.size()) << allWarnings(*d);
  for (const std::string& e : expected)
    EXPECT_NE(std::find(d->warnings.begin(), d->warnings.end(), e), d->warnings.end()) << e << "\n" << allWarnings(*d);
  // A viewBox (or a size) no float placement can hold, found by fuzz_svg: ignored.
  Expected<Drawing> far =
      parseSvg("<svg xmlns='http://www.w3.org/2000/svg' width='1e-30' viewBox='1e308 0 100 100'/>", "far.svg");
  ASSERT_TRUE(far) << far.error();
  EXPECT_EQ(far->viewBox, (std::array<double, 4>{0, 0, 300, 150}));
  EXPECT_EQ(far->warnings, (std::vector<std::string>{"far.svg:1: width: value '1e-30' out of range, ignored",
                                                     "far.svg:1: viewBox: '1e308 0 100 100' out of range, ignored"}));
  GlyphTables tables;
  const ArtPlacement p = fitViewBox(addDrawing(tables, *far, "far.svg", nullptr), 256, 256);
  EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.scale));
}

// ---- the internal DTD subset (Adobe Illustrator's exports) ----------------------------------

// Illustrator writes its styles as general entities of the internal subset; tinyxml2 expands
// only the five predefined ones, so without this every shape drew in the initial black.
TEST(SvgXml, InternalEntitiesAreExpandedWhereTheyAreUsed) {
  const std::string doc =
      "<?xml version='1.0' encoding='iso-8859-1'?>\n"
      "<!-- Generator: a test -->\n"
      "<!DOCTYPE svg PUBLIC '-//W3C//DTD SVG 1.0//EN' 'http://www.w3.org/TR/2001/PR-SVG-20010719/DTD/svg10.dtd' [\n"
      "\t<!ENTITY ns_svg \"http://www.w3.org/2000/svg\">\n"
      "\t<!ENTITY st0 \"fill:#FF0000;stroke:none;\">\n"
      "\t<!ENTITY st1 'opacity:0.5;&st0;'>\n"             // an entity within an entity
      "\t<!ENTITY half \"&#x35;0\">\n"                    // a character reference: 50
      "\t<!ENTITY rule \".b { fill: &#35;0000ff }\">\n"   // &#35; is '#'
      "\t<!ENTITY st0 \"fill:#00FF00;\">\n"               // a second declaration: the first binds
      "\t<!ENTITY two \"fill:#00ff00;\nstroke:none\">\n"  // a line end inside: a space
      "\t<!ELEMENT svg ANY>\n"
      "]>\n"
      "<svg xmlns='&ns_svg;' width='100' height='100' viewBox='0 0 100 100'>\n"
      "<style>&rule;</style>\n"
      "<rect style='&st0;' width='&half;' height='10'/>\n"
      "<rect style=\"&st1;\" y='20' width='10' height='10'/>\n"
      "<rect class='b' y='40' width='10' height='10'/>\n"
      "<rect style='&two;' y='60' width='10' height='10'/>\n"
      "<!-- &st0; in a comment --><![CDATA[ &st0; ]]>\n"
      "<rect fill='grean' y='80' width='10' height='10'/>\n"
      "</svg>\n";
  const Drawing d = parseOk(doc);
  ASSERT_EQ(d.shapes.size(), 5u) << allWarnings(d);
  expectColor(d.shapes[0], 1, 0, 0, 1, "&st0;");
  EXPECT_NEAR(d.shapes[0].outline.contours[0].segments[0].p[1].x, 50, 1e-9) << "width &half; = 50";
  expectColor(d.shapes[1], 1, 0, 0, 0.5f, "&st1; holding &st0;");
  expectColor(d.shapes[2], 0, 0, 1, 1, "a sheet from an entity");
  expectColor(d.shapes[3], 0, 1, 0, 1, "a value over two lines");
  expectColor(d.shapes[4], 0, 0, 0, 1, "the bad colour ignored");
  // Line numbers stay the file's: the bad colour is on line 21.
  ASSERT_EQ(d.warnings.size(), 1u) << allWarnings(d);
  EXPECT_EQ(d.warningDetails[0].line, 21) << d.warnings[0];
  // The same after a UTF-8 byte order mark.
  const Drawing bom = parseOk("\xEF\xBB\xBF" + doc);
  ASSERT_EQ(bom.shapes.size(), 5u) << allWarnings(bom);
  expectColor(bom.shapes[1], 1, 0, 0, 0.5f, "&st1; after a byte order mark");
  EXPECT_EQ(bom.warnings.size(), 1u) << allWarnings(bom);
}

TEST(SvgXml, WhatTheSubsetCannotGiveIsReported) {
  // Each problem once, with its line; the drawing is still read.
  std::string laughs = "<!ENTITY l0 \"ha\">\n";
  for (int i = 1; i <= 12; ++i) {  // 10^12 times "ha"
    std::string v;
    for (int k = 0; k < 10; ++k) v += "&l" + std::to_string(i - 1) + ";";
    laughs += "<!ENTITY l" + std::to_string(i) + " \"" + v + "\">";
  }
  laughs += "\n";
  const std::string doc = "<!DOCTYPE svg [\n"                                                 // 1
                          "<!ENTITY ext SYSTEM 'file:///etc/passwd'>\n"                       // 2
                          "<!ENTITY % par 'fill:red'>\n"                                      // 3
                          "<!ATTLIST rect fill CDATA 'red'>\n"                                // 4
                          "<!ENTITY a '&b;'><!ENTITY b 'x&a;'>\n"                             // 5
                          "%par;\n" +                                                         // 6
                          laughs +                                                            // 7-8
                          "]>\n"                                                              // 9
                          "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 100 100'>\n"  // 10
                          "<rect style='&nothing;' width='10' height='10'/>\n"                // 11
                          "<rect id='&a;' width='10' height='10' fill='&ext;'/>\n"            // 12
                          "<desc>&l12;</desc>\n"                                              // 13
                          "<rect style='fill:lime; junk' width='10' height='10'/>\n"          // 14
                          "</svg>\n";
  const Drawing d = parseOk(doc);
  EXPECT_EQ(d.shapes.size(), 3u) << allWarnings(d);
  const std::vector<std::pair<int, std::string>> want = {
      {2, "external entity 'ext' not loaded"},
      {3, "parameter entity '%par' not read, ignored"},
      {4, "DTD attribute-list declarations not read, ignored"},
      {6, "parameter-entity references not read, ignored"},
      {11, "undefined entity '&nothing;', kept as text"},
      {11, "style: declaration '&nothing' without a ':', skipped"},
      {12, "entity 'a' refers to itself, not expanded"},
      {12, "undefined entity '&ext;', kept as text"},
      {13, "entities expand past 4 MiB, the rest not expanded"},
      {14, "style: declaration 'junk' without a ':', skipped"},
  };
  for (const auto& [line, what] : want) {
    const std::string text = "test.svg:" + std::to_string(line) + ": " + what;
    EXPECT_EQ(std::count(d.warnings.begin(), d.warnings.end(), text), 1) << text << "\n" << allWarnings(d);
  }
  // A chain of entities 40 deep, each of no text: stopped at 16.
  std::string chain = "<!DOCTYPE svg [\n";
  for (int i = 0; i < 40; ++i) chain += "<!ENTITY d" + std::to_string(i) + " '&d" + std::to_string(i + 1) + ";'>";
  chain += "\n]>\n<svg xmlns='http://www.w3.org/2000/svg'><rect id='&d0;' width='1' height='1'/></svg>\n";
  // Markup that is not a declaration inside the subset (an element: the fuzzer's hang): skipped to
  // the next declaration, and the file still read.
  const Drawing stray = parseOk("<!DOCTYPE svg [\n<!ENTITY a \"fill:red\">\n<stop offset='0'/>\n]>\n"
                                "<svg xmlns='http://www.w3.org/2000/svg'><rect width='1' height='1'/></svg>\n");
  EXPECT_EQ(stray.shapes.size(), 1u);
  EXPECT_EQ(std::count(stray.warnings.begin(), stray.warnings.end(),
                       "test.svg:3: unexpected text in the DTD, skipped to the next declaration"),
            1)
      << allWarnings(stray);
  const Drawing deep = parseOk(chain);
  EXPECT_EQ(deep.shapes.size(), 1u);
  ASSERT_EQ(deep.warnings.size(), 1u) << allWarnings(deep);
  EXPECT_EQ(deep.warnings[0], "test.svg:4: entities nested deeper than 16, the rest not expanded");
}

TEST(SvgErrors, OnlyMalformedXmlAndTheRootFail) {
  // tinyxml2 names the line of the element it could not finish: the unclosed <g>.
  Expected<Drawing> xml = parseSvg("<svg xmlns='http://www.w3.org/2000/svg'>\n<g>\n<rect/>\n</svg>\n", "bad.svg");
  ASSERT_FALSE(xml);
  EXPECT_NE(xml.error().find("bad.svg:2: malformed XML"), std::string::npos) << xml.error();
  Expected<Drawing> attr =
      parseSvg("<svg xmlns='http://www.w3.org/2000/svg'>\n<g>\n<rect width=3/>\n</g></svg>\n", "bad.svg");
  ASSERT_FALSE(attr);
  EXPECT_NE(attr.error().find("bad.svg:3: malformed XML"), std::string::npos) << attr.error();
  Expected<Drawing> file = loadSvg(kSvgDir + "malformed.svg");
  ASSERT_FALSE(file);
  EXPECT_NE(file.error().find("malformed.svg:6: malformed XML"), std::string::npos) << file.error();
  Expected<Drawing> root = parseSvg("<html/>", "bad.svg");
  ASSERT_FALSE(root);
  EXPECT_NE(root.error().find("bad.svg:1: the root element is <html>, not <svg>"), std::string::npos) << root.error();
  Expected<Drawing> missing = loadSvg(kSvgDir + "no-such-file.svg");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().find("cannot open"), std::string::npos);
  // What used to fail the file now draws: bad path data, an unknown colour.
  Expected<Drawing> path = parseSvg(svg("<rect width='1' height='1'/>\n<path d='M 10 10 L 20 x'/>"), "bad.svg");
  ASSERT_TRUE(path) << path.error();
  EXPECT_EQ(path->shapes.size(), 1u);
  ASSERT_EQ(path->warnings.size(), 1u);
  EXPECT_NE(path->warnings[0].find("bad.svg:3: d: bad path data at character 14"), std::string::npos);
}

// A hundred invalid values spread over a drawing (every kind the rules above cover) draw the
// same shapes, colours and outlines as the drawing without them, with one warning each.
TEST(SvgErrors, AHundredBadValuesLoseNothingElse) {
  // Four groups of four, one group per element (an attribute appears once per element; fill
  // and opacity are the elements' own, so their bad values go in `style`, under the attribute).
  const char* const badValues[4][4] = {
      {"style='fill: grean'", "stroke='rgb(1,2)'", "stroke-width='-2'", "stroke-linecap='miter'"},
      {"stroke-linejoin='x'", "fill-opacity='lots'", "stroke-opacity='1/2'", "transform='spin(3)'"},
      {"stroke-miterlimit='0'", "visibility='maybe'", "font-size='big'", "color='#1234567'"},
      {"style='opacity: half'", "stroke='#ggg'", "transform='matrix(1 2)'", "stroke-width='thick'"}};
  constexpr int kElements = 25, kBad = 100;
  std::string good = "<g fill='navy' stroke='orange' stroke-width='1.5' stroke-linejoin='round'>\n", bad = good;
  int used = 0;
  for (int i = 0; i < kElements; ++i) {
    const double x = (i % 5) * 20, y = (i / 5) * 20;
    char geometry[256];
    switch (i % 3) {
      case 0:
        std::snprintf(geometry, sizeof(geometry), "<rect x='%g' y='%g' width='12' height='8' rx='2'", x, y);
        break;
      case 1: std::snprintf(geometry, sizeof(geometry), "<circle cx='%g' cy='%g' r='6'", x + 8, y + 8); break;
      default:
        std::snprintf(geometry, sizeof(geometry), "<path d='M%g %g l10 0 q5 5 0 10 z' fill-rule='evenodd'", x, y);
    }
    const std::string colour = " fill='" + std::string(i % 2 ? "teal" : "#c0ffee") + "' opacity='0.9'";
    good += geometry + colour + "/>\n";
    bad += geometry + colour;
    for (const char* v : badValues[i % 4]) {
      bad += std::string(" ") + v;
      ++used;
    }
    bad += "/>\n";
  }
  good += "</g>";
  bad += "</g>";
  ASSERT_EQ(used, kBad);
  const Drawing g = parseOk(svg(good)), b = parseOk(svg(bad));
  EXPECT_TRUE(g.warnings.empty()) << allWarnings(g);
  EXPECT_EQ(b.warnings.size(), size_t(kBad)) << allWarnings(b);
  for (const SvgWarning& w : b.warningDetails) {
    EXPECT_GE(w.line, 3);
    EXPECT_FALSE(w.attribute.empty()) << w.text;
    EXPECT_NE(w.text.find("test.svg:" + std::to_string(w.line) + ": " + w.attribute + ": "), std::string::npos)
        << w.text;
  }
  ASSERT_EQ(b.shapes.size(), g.shapes.size());
  EXPECT_EQ(g.shapes.size(), size_t(2 * kElements));
  for (size_t i = 0; i < g.shapes.size(); ++i) {
    const VectorShape &x = g.shapes[i], &y = b.shapes[i];
    EXPECT_EQ(x.stroke, y.stroke) << i;
    for (int k = 0; k < 4; ++k) EXPECT_EQ(x.color[k], y.color[k]) << i;
    EXPECT_EQ(x.outline.fill, y.outline.fill) << i;
    ASSERT_EQ(x.outline.contours.size(), y.outline.contours.size()) << i;
    for (size_t c = 0; c < x.outline.contours.size(); ++c) {
      ASSERT_EQ(x.outline.contours[c].segments.size(), y.outline.contours[c].segments.size()) << i;
      for (size_t s = 0; s < x.outline.contours[c].segments.size(); ++s)
        for (int p = 0; p < 4; ++p) {
          EXPECT_EQ(x.outline.contours[c].segments[s].p[p].x, y.outline.contours[c].segments[s].p[p].x);
          EXPECT_EQ(x.outline.contours[c].segments[s].p[p].y, y.outline.contours[c].segments[s].p[p].y);
        }
    }
  }
}

// ---- lengths (CSS Values 3 §6, SVG 2 §8.9) ------------------------------------------------------

TEST(SvgLengths, AbsoluteUnitsEmExAndPercentages) {
  const Drawing d = parseOk(svg("<rect width='1in' height='72pt'/>\n"
                                "<rect width='25.4MM' height='2.54cm'/>\n"
                                "<rect width='6pc' height='96px'/>\n"
                                "<rect width='2em' height='2ex' font-size='20'/>\n"
                                "<rect width='1em' height='1ex'/>\n"
                                "<g font-size='10'><rect width='1em' height='1em' font-size='150%'/>"
                                "<rect width='1em' height='1em' font-size='2em'/></g>\n"
                                "<rect x='50%' y='50%' width='25%' height='10%'/>\n"
                                "<circle cx='50%' cy='50%' r='10%'/>\n"
                                "<line x1='0' y1='0' x2='0' y2='10' fill='none' stroke='black' stroke-width='5%'/>\n"
                                "<g stroke-width='3'><line x1='0' y1='0' x2='0' y2='10' fill='none' "
                                "stroke='black' stroke-width='inherit' style='stroke-width: 2em'/></g>",
                                "0 0 200 100"));
  ASSERT_EQ(d.shapes.size(), 11u);
  auto size = [&](int i) {
    const Box b = bounds(d.shapes[i].outline);
    return std::pair<double, double>{b.x1 - b.x0, b.y1 - b.y0};
  };
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(size(i).first, 96, 1e-9) << i << ": 96 px per inch";
    EXPECT_NEAR(size(i).second, 96, 1e-9) << i;
  }
  EXPECT_NEAR(size(3).first, 40, 1e-9) << "em: the element's font-size";
  EXPECT_NEAR(size(3).second, 20, 1e-9) << "ex: half an em";
  EXPECT_NEAR(size(4).first, 16, 1e-9) << "the initial font-size, medium = 16 px";
  EXPECT_NEAR(size(4).second, 8, 1e-9);
  EXPECT_NEAR(size(5).first, 15, 1e-9) << "font-size 150% of the parent's 10";
  EXPECT_NEAR(size(6).first, 20, 1e-9) << "font-size 2em of the parent's 10";
  const Box r = bounds(d.shapes[7].outline);
  EXPECT_NEAR(r.x0, 100, 1e-9) << "x: of the viewport's width";
  EXPECT_NEAR(r.y0, 50, 1e-9) << "y: of its height";
  EXPECT_NEAR(r.x1 - r.x0, 50, 1e-9);
  EXPECT_NEAR(r.y1 - r.y0, 10, 1e-9);
  const double diagonal = std::sqrt((200.0 * 200 + 100 * 100) / 2);  // SVG 2 §8.9: other lengths
  EXPECT_NEAR(std::abs(outlineArea(d.shapes[8].outline)), std::numbers::pi * std::pow(0.1 * diagonal, 2),
              2 * std::numbers::pi * 0.1 * diagonal * d.tolerance);
  EXPECT_NEAR(size(9).first, 0.05 * diagonal, 1e-9) << "stroke-width: of the diagonal";
  EXPECT_NEAR(size(10).first, 32, 1e-9) << "the style declaration over inherit";
  EXPECT_TRUE(d.warnings.empty()) << allWarnings(d);
}

TEST(SvgLengths, RootSizesInUnitsAndInherit) {
  const Drawing d =
      parseOk("<svg xmlns='http://www.w3.org/2000/svg' width='2in' height='10em' font-size='8'>"
              "<g stroke-width='7'><g stroke-width='inherit'><line x2='10' fill='none' stroke='red'/></g></g></svg>");
  EXPECT_EQ(d.width, 192);
  EXPECT_EQ(d.height, 80);
  EXPECT_EQ(d.viewBox, (std::array<double, 4>{0, 0, 192, 80}));
  ASSERT_EQ(d.shapes.size(), 1u);
  const Box b = bounds(d.shapes[0].outline);
  EXPECT_NEAR(b.y1 - b.y0, 7, 1e-9);
  const Drawing p = parseOk("<svg xmlns='http://www.w3.org/2000/svg' width='100%' height='auto' viewBox='0 0 40 30'/>");
  EXPECT_EQ(p.width, 40) << "a percentage of no containing block: the viewBox's size";
  EXPECT_EQ(p.height, 30);
  EXPECT_TRUE(p.warnings.empty()) << allWarnings(p);
}

// ---- viewports, use, symbol, switch, style sheets, dashes -----------------------------------

std::string root(const std::string& attributes, const std::string& body) {
  return "<svg xmlns='http://www.w3.org/2000/svg' xmlns:xlink='http://www.w3.org/1999/xlink' " + attributes + ">\n" +
         body + "\n</svg>\n";
}

double totalArea(const Drawing& d) {
  double a = 0;
  for (const VectorShape& s : d.shapes) a += filledArea(s.outline);
  return a;
}

TEST(SvgViewport, PreserveAspectRatioPlacesTheViewBox) {
  // A 100 x 100 viewBox in a 200 x 100 viewport: the drawing's box is the viewport in user units.
  auto box = [](const std::string& par) {
    return parseOk(root("width='200' height='100' viewBox='0 0 100 100' preserveAspectRatio='" + par + "'",
                        "<rect width='100' height='100'/>"))
        .viewBox;
  };
  EXPECT_EQ(box("xMinYMid meet"), (std::array<double, 4>{0, 0, 200, 100}));
  EXPECT_EQ(box("xMidYMid"), (std::array<double, 4>{-50, 0, 200, 100}));
  EXPECT_EQ(box("xMaxYMin meet"), (std::array<double, 4>{-100, 0, 200, 100}));
  EXPECT_EQ(box("xMidYMin slice"), (std::array<double, 4>{0, 0, 100, 50}));
  EXPECT_EQ(box("xMinYMax slice"), (std::array<double, 4>{0, 50, 100, 50}));
  EXPECT_EQ(box("defer xMidYMid slice"), (std::array<double, 4>{0, 25, 100, 50}));
  // none stretches: the drawing is in viewport px, the rect 200 x 100 of them.
  const Drawing none =
      parseOk(root("width='200' height='100' viewBox='0 0 100 100' preserveAspectRatio='none'", "<rect width='100' "
                                                                                                "height='100'/>"));
  EXPECT_EQ(none.viewBox, (std::array<double, 4>{0, 0, 200, 100}));
  ASSERT_EQ(none.shapes.size(), 1u);
  EXPECT_NEAR(filledArea(none.shapes[0].outline), 20000, 1e-6);
  Expected<Drawing> bad = parseSvg(root("viewBox='0 0 10 10' preserveAspectRatio='xMidYmid meet'", ""), "par.svg");
  ASSERT_TRUE(bad) << bad.error();
  EXPECT_EQ(bad->warnings, (std::vector<std::string>{"par.svg:1: preserveAspectRatio: unknown alignment 'xMidYmid', "
                                                     "xMidYMid meet used"}));
}

TEST(SvgViewport, RootSizeFollowsTheViewBoxRatio) {
  auto size = [](const std::string& attributes) {
    const Drawing d = parseOk(root(attributes, ""));
    return std::array<double, 2>{d.width, d.height};
  };
  EXPECT_EQ(size("viewBox='0 0 100 50'"), (std::array<double, 2>{100, 50}));
  EXPECT_EQ(size("width='1in' viewBox='0 0 100 50'"), (std::array<double, 2>{96, 48}));
  EXPECT_EQ(size("height='200' width='50%' viewBox='0 0 100 50'"), (std::array<double, 2>{400, 200}));
  EXPECT_EQ(size("width='80' height='80' viewBox='0 0 100 50'"), (std::array<double, 2>{80, 80}));
  EXPECT_EQ(size("width='120'"), (std::array<double, 2>{120, 150})) << "no viewBox: CSS's 150 px default height";
  EXPECT_EQ(size(""), (std::array<double, 2>{300, 150}));
}

TEST(SvgViewport, NestedViewportsClipTheirContent) {
  const double pi = std::numbers::pi;
  // A circle of radius 10 at the corner of a 10 x 10 viewport: a quarter of it is left.
  const Drawing quarter = parseOk(svg("<svg width='10' height='10'><circle r='10'/></svg>"));
  EXPECT_NEAR(totalArea(quarter), 25 * pi, 0.05);
  // overflow visible: the whole circle.
  EXPECT_NEAR(totalArea(parseOk(svg("<svg width='10' height='10' overflow='visible'><circle r='10'/></svg>"))),
              100 * pi, 0.2);
  // An even-odd ring cut by a rotated viewport keeps its hole: area of the ring's left half.
  const Drawing ring = parseOk(
      svg("<g transform='rotate(90 50 50)'><svg x='0' y='0' width='100' height='50'>"
          "<path fill-rule='evenodd' d='M50 20 A30 30 0 1 1 49.999 20 Z M50 30 A20 20 0 1 1 49.999 30 Z'/></svg></g>"));
  EXPECT_NEAR(totalArea(ring), (900 - 400) * pi / 2, 1.0);
  // A symbol through use: viewBox 0 0 10 10 into 20 x 20 at (5, 5), its 20 x 20 rect cut to it.
  const Drawing sym = parseOk(
      svg("<defs><symbol id='s' viewBox='0 0 10 10'><rect x='-5' y='-5' width='20' height='20'/></symbol></defs>"
          "<use href='#s' x='5' y='5' width='20' height='20'/>"));
  ASSERT_EQ(sym.shapes.size(), 1u);
  EXPECT_NEAR(filledArea(sym.shapes[0].outline), 400, 1e-6);
  const Box b = bounds(sym.shapes[0].outline);
  EXPECT_NEAR(b.x0, 5, 1e-9);
  EXPECT_NEAR(b.x1, 25, 1e-9);
}

TEST(SvgUse, ReferencesInheritAndFailWithAWarning) {
  Expected<Drawing> d =
      parseSvg(root("viewBox='0 0 100 100'",
                    "<defs><rect id='r' width='10' height='10'/><g id='loop'><use href='#loop'/></g></defs>\n"
                    "<g fill='#00f'><use xlink:href='#r' x='20' y='30'/></g>\n"
                    "<use href='#missing'/>\n<use href='other.svg#r'/>\n<use href='#loop'/>"),
               "use.svg");
  ASSERT_TRUE(d) << d.error();
  ASSERT_EQ(d->shapes.size(), 1u);
  expectColor(d->shapes[0], 0, 0, 1, 1, "inherited from the use's parent");
  const Box b = bounds(d->shapes[0].outline);
  EXPECT_NEAR(b.x0, 20, 1e-9);
  EXPECT_NEAR(b.y0, 30, 1e-9);
  EXPECT_EQ(d->warnings,
            (std::vector<std::string>{"use.svg:4: href: no element with id 'missing', nothing drawn",
                                      "use.svg:5: references to other files not supported, skipped",
                                      "use.svg:2: href: '#loop' refers to itself through <use>, not drawn again"}))
      << allWarnings(*d);
  EXPECT_EQ(d->warningDetails[0].attribute, "href");
  // Uses of uses of uses...: bounded, with one warning.
  std::string chain = "<defs><rect id='u0' width='1' height='1'/>";
  for (int k = 1; k < 12; ++k)
    chain += "<g id='u" + std::to_string(k) + "'><use href='#u" + std::to_string(k - 1) + "'/><use href='#u" +
             std::to_string(k - 1) + "'/><use href='#u" + std::to_string(k - 1) + "'/></g>";
  const Drawing many = parseOk(svg(chain + "</defs><use href='#u11'/>"));
  EXPECT_LT(many.shapes.size(), 200000u);
  EXPECT_EQ(many.warnings.size(), 1u) << allWarnings(many);
}

TEST(SvgImport, EditorElementsOfOtherNamespacesDrawNothing) {
  const Drawing d = parseOk(
      root("xmlns:sodipodi='http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd' xmlns:svg='http://www.w3.org/2000/svg' "
           "viewBox='0 0 10 10'",
           "<sodipodi:namedview pagecolor='#fff'><rect width='5' height='5'/></sodipodi:namedview>\n"
           "<svg:rect width='2' height='2'/>"));
  ASSERT_EQ(d.shapes.size(), 1u) << "the svg: rect only";
  EXPECT_NEAR(filledArea(d.shapes[0].outline), 4, 1e-9);
  EXPECT_TRUE(d.warnings.empty()) << allWarnings(d);
}

TEST(SvgSwitch, TheFirstChildWhoseConditionsPass) {
  const std::string body =
      "<switch><rect systemLanguage='fr-CA, de' width='1' height='1' fill='#f00'/>"
      "<rect requiredExtensions='http://example.org/x' width='2' height='2'/>"
      "<rect requiredFeatures='http://www.w3.org/TR/SVG11/feature#Shape' width='3' height='3' fill='#00f'/>"
      "<rect width='4' height='4'/></switch>";
  const Drawing plain = parseOk(svg(body));
  ASSERT_EQ(plain.shapes.size(), 1u);
  EXPECT_NEAR(filledArea(plain.shapes[0].outline), 9, 1e-9) << "no language: the third child";
  SvgOptions fr;
  fr.languages = {"fr"};
  Expected<Drawing> french = parseSvg(svg(body), "switch.svg", fr);
  ASSERT_TRUE(french && french->shapes.size() == 1u);
  EXPECT_NEAR(filledArea(french->shapes[0].outline), 1, 1e-9) << "'fr' matches 'fr-CA'";
  // Outside a switch a failing condition hides the element.
  EXPECT_TRUE(parseOk(svg("<rect requiredExtensions='x' width='4' height='4'/>")).shapes.empty());
}

TEST(SvgCss, TheCascadeOfCss21) {
  const Drawing d = parseOk(*[] {
    std::ifstream in(kSvgDir + "css.svg");
    std::stringstream ss;
    ss << in.rdbuf();
    return std::make_unique<std::string>(ss.str());
  }());
  // Fills in document order; the circles are fill then stroke.
  ASSERT_EQ(d.shapes.size(), 13u);
  auto rgb = [&](size_t k, uint32_t v) {
    expectColor(d.shapes[k], ((v >> 16) & 255) / 255.0f, ((v >> 8) & 255) / 255.0f, (v & 255) / 255.0f, 1,
                std::to_string(k));
  };
  rgb(0, 0x888888);  // type selector over the presentation attribute
  rgb(1, 0xcc3333);  // class over type
  rgb(2, 0x33aa33);  // rect.b (0,1,1) over .a (0,1,0)
  rgb(3, 0x3333cc);  // id over classes
  rgb(4, 0x00aaaa);  // !important in the sheet over the style attribute
  rgb(5, 0xffcc00);  // the style attribute over the sheet
  rgb(6, 0x003366);  // .wide from a selector list: the stroke
  rgb(7, 0xee9900);  // g.row > circle
  rgb(8, 0x333333);  // circle's stroke
  rgb(9, 0x990099);  // g.outer circle.d (0,2,2) over g.row > circle (0,1,2)
  rgb(11, 0x990099);
  rgb(12, 0x000000);  // .f (0,1,0) over circle (0,0,1)
  Expected<Drawing> odd = parseSvg(
      svg("<style>@import url(x.css);\n@media print { rect { fill: red } }\nrect:first-child, rect[x] { fill: red }\n"
          "rect { fill: #0f0 }</style><rect width='5' height='5'/>"),
      "css.svg");
  ASSERT_TRUE(odd) << odd.error();
  ASSERT_EQ(odd->shapes.size(), 1u);
  expectColor(odd->shapes[0], 0, 1, 0, 1, "the rule after the skipped ones");
  EXPECT_EQ(odd->warnings, (std::vector<std::string>{"css.svg:2: at-rule @import not supported, skipped",
                                                     "css.svg:3: at-rule @media not supported, skipped",
                                                     "css.svg:4: selector 'rect:first-child' not supported, its rule "
                                                     "skipped",
                                                     "css.svg:4: selector 'rect[x]' not supported, its rule skipped"}))
      << allWarnings(*odd);
}

TEST(SvgDash, DashesHaveTheExactLength) {
  // A 100-long line, 2 wide, butt caps: the area is twice the dashed length.
  auto area = [](const std::string& dash) {
    return totalArea(parseOk(svg("<path d='M0 50 H100' stroke='#000' stroke-width='2' " + dash + "/>")));
  };
  EXPECT_NEAR(area("stroke-dasharray='10 5'"), 2 * 70, 1e-6);  // 7 dashes of 10
  EXPECT_NEAR(area("stroke-dasharray='10 5' stroke-dashoffset='5'"), 2 * 65, 1e-6);
  EXPECT_NEAR(area("stroke-dasharray='10 5' stroke-dashoffset='-5'"), 2 * 65, 1e-6);
  EXPECT_NEAR(area("stroke-dasharray='10'"), 2 * 50, 1e-6) << "an odd list repeated: 10 10";
  EXPECT_NEAR(area("stroke-dasharray='0 0'"), 2 * 100, 1e-6) << "all zero: solid";
  // A circle of circumference 2 pi 10, dashes of half the period: half the ring.
  const double pi = std::numbers::pi, period = 2 * pi * 10 / 8;
  const double ring = totalArea(parseOk(svg("<circle cx='50' cy='50' r='10' fill='none' stroke='#000' "
                                            "stroke-width='2' stroke-dasharray='" +
                                            std::to_string(period / 2) + "'/>")));
  EXPECT_NEAR(ring, pi * (121 - 81) / 2, 0.05);
  // A closed square whose dash runs through the start corner: one dash, joined (mitred) there.
  const double corner = totalArea(parseOk(svg("<rect x='10' y='10' width='40' height='40' fill='none' stroke='#000' "
                                              "stroke-width='2' stroke-dasharray='150 10' stroke-dashoffset='-5'/>")));
  EXPECT_NEAR(corner, 4 * 40 * 2 - 2 * 10, 1e-6) << "the gap at 35..45 of the first side, every corner mitred";
  Expected<Drawing> bad = parseSvg(svg("<path d='M0 0 H10' stroke='#000' stroke-dasharray='4 -1'/>\n"
                                       "<path d='M0 0 H1e6' stroke='#000' stroke-dasharray='0.001'/>"),
                                   "dash.svg");
  ASSERT_TRUE(bad) << bad.error();
  EXPECT_EQ(bad->warnings, (std::vector<std::string>{"dash.svg:2: stroke-dasharray: negative value '-1', ignored",
                                                     "dash.svg:3: stroke-dasharray: more than 100000 dashes, drawn "
                                                     "solid"}))
      << allWarnings(*bad);
}

TEST(SvgShapes, AutoRadiiOfSvg2) {
  const double pi = std::numbers::pi;
  // Within the curve tolerance (100 / 8000) times the perimeter.
  EXPECT_NEAR(totalArea(parseOk(svg("<ellipse cx='50' cy='50' ry='10'/>"))), 100 * pi, 0.1);
  EXPECT_NEAR(totalArea(parseOk(svg("<ellipse cx='50' cy='50' rx='auto' ry='10'/>"))), 100 * pi, 0.1);
  EXPECT_NEAR(totalArea(parseOk(svg("<ellipse cx='50' cy='50' rx='20' ry='10'/>"))), 200 * pi, 0.2);
  EXPECT_TRUE(parseOk(svg("<ellipse cx='50' cy='50'/>")).shapes.empty());
  // rect: a missing radius takes the other's, each at most half its side.
  EXPECT_NEAR(totalArea(parseOk(svg("<rect width='40' height='20' ry='10'/>"))), 800 - (4 - pi) * 100, 0.1);
  EXPECT_NEAR(totalArea(parseOk(svg("<rect width='40' height='20' rx='100' ry='auto'/>"))), 800 - (4 - pi) * 200, 0.2);
}

// ---- strokes --------------------------------------------------------------------------------

TEST(Stroke, CapsAndJoinsHaveTheExactArea) {
  const double L = 20, w = 4, h = w / 2, pi = std::numbers::pi;
  StrokeStyle s;
  s.width = w;
  auto lineArea = [&](LineCap cap) {
    s.cap = cap;
    Path p{{{0, 0}, {{Segment::Line, {{0, 0}, {L, 0}, {}, {}}}}, false}};
    return filledArea(strokePath(p, s, 1e-4));
  };
  EXPECT_NEAR(lineArea(LineCap::Butt), L * w, 1e-6);
  EXPECT_NEAR(lineArea(LineCap::Square), (L + w) * w, 1e-6);
  EXPECT_NEAR(lineArea(LineCap::Round), L * w + pi * h * h, 1e-3);
  // A right angle: two bands overlapping in an h x h square, and the outer corner's join.
  s.cap = LineCap::Butt;
  auto cornerArea = [&](LineJoin join) {
    s.join = join;
    Path p{{{0, 0}, {{Segment::Line, {{0, 0}, {L, 0}, {}, {}}}, {Segment::Line, {{L, 0}, {L, L}, {}, {}}}}, false}};
    return filledArea(strokePath(p, s, 1e-4));
  };
  const double bands = 2 * L * w - h * h;
  EXPECT_NEAR(cornerArea(LineJoin::Miter), bands + h * h, 1e-6);
  // miter-clip (SVG 2): under the limit the whole miter; over it the miter cut at limit * h from
  // the vertex, which leaves the h x h square less a corner triangle of legs sqrt2 h - limit h.
  s.miterLimit = 1;
  const double cut = (std::sqrt(2.0) - 1) * h;
  EXPECT_NEAR(cornerArea(LineJoin::MiterClip), bands + h * h - cut * cut, 1e-6);
  s.miterLimit = 4;
  EXPECT_NEAR(cornerArea(LineJoin::MiterClip), bands + h * h, 1e-6);
  EXPECT_NEAR(cornerArea(LineJoin::Bevel), bands + h * h / 2, 1e-6);
  EXPECT_NEAR(cornerArea(LineJoin::Round), bands + pi * h * h / 4, 1e-3);
  // Miter limit: a 30-degree angle has ratio 1 / sin(15 deg) = 3.86; limit 3.8 bevels it.
  s.join = LineJoin::Miter;
  const double a = 30 * pi / 180;
  Path sharp{{{0, 0},
              {{Segment::Line, {{0, 0}, {L, 0}, {}, {}}},
               {Segment::Line, {{L, 0}, {L - L * std::cos(a), L * std::sin(a)}, {}, {}}}},
              false}};
  s.miterLimit = 3.9;
  const double mitred = filledArea(strokePath(sharp, s, 1e-4));
  s.miterLimit = 3.8;
  const double bevelled = filledArea(strokePath(sharp, s, 1e-4));
  // The miter V A M B minus the bevel V A B, with the turn alpha = pi - a between the normals
  // at V: h^2 tan(alpha / 2) - h^2 sin(alpha) / 2.
  const double alpha = pi - a;
  EXPECT_NEAR(mitred - bevelled, h * h * (std::tan(alpha / 2) - std::sin(alpha) / 2), 1e-6);
  // A zero-length subpath with round caps is a disc.
  s.cap = LineCap::Round;
  Path dot{{{5, 5}, {{Segment::Line, {{5, 5}, {5, 5}, {}, {}}}}, false}};
  EXPECT_NEAR(filledArea(strokePath(dot, s, 1e-4)), pi * h * h, 1e-3);
}

TEST(Stroke, CurvesStayQuadraticWithinTheTolerance) {
  // A stroked circle: a ring between radii r - h and r + h.
  const double r = 20, w = 6, h = w / 2, tol = 1e-3, pi = std::numbers::pi;
  const Drawing d = parseOk(svg("<circle cx='0' cy='0' r='20' fill='none' stroke='black' stroke-width='6'/>"));
  ASSERT_EQ(d.shapes.size(), 1u);
  const Outline& o = d.shapes[0].outline;
  uint32_t quads = 0;
  double worst = 0;
  for (const Contour& c : o.contours)
    for (const Segment& s : c.segments) {
      ASSERT_NE(s.kind, Segment::Cubic);
      if (s.kind != Segment::Quadratic) continue;
      quads++;
      // Every curve is the centre line or one of its offsets: distance r, r - h or r + h.
      for (double t = 0; t <= 1; t += 1.0 / 16) {
        const double u = 1 - t;
        const double x = u * u * s.p[0].x + 2 * u * t * s.p[1].x + t * t * s.p[2].x;
        const double y = u * u * s.p[0].y + 2 * u * t * s.p[1].y + t * t * s.p[2].y;
        const double dist = std::hypot(x, y);
        worst = std::max(worst, std::min({std::abs(dist - r), std::abs(dist - r - h), std::abs(dist - r + h)}));
      }
    }
  EXPECT_GT(quads, 16u);
  EXPECT_LE(worst, 2 * d.tolerance + 1e-9) << "curve and offset tolerance " << d.tolerance;
  EXPECT_NEAR(filledArea(o, tol), pi * ((r + h) * (r + h) - (r - h) * (r - h)), 2 * pi * (2 * r) * 2 * d.tolerance);
  // A curve tighter than half the width (the offset folds back) still fills its swept area.
  StrokeStyle s;
  s.width = 10;
  Path tight{{{0, 0}, {{Segment::Quadratic, {{0, 0}, {2, 4}, {4, 0}, {}}}}, false}};
  const Outline t = strokePath(tight, s, 1e-3);
  EXPECT_GT(filledArea(t), 40.0);
  MeshOptions mo;
  mo.tolerance = 1e-3;
  EXPECT_TRUE(buildGlyphMesh(t, mo));
}

// Cubics with a handle on an end point (Illustrator writes these; breeze's
// apps/48/kgeography.svg strokes one): the speed goes to 0 at that end while the curve turns
// there, so the curvature is unbounded in a part of a piece that barely turns. The stroke is
// still the band along the curve: the area of its length times the width (less where the inner
// side folds at the handle), and nothing farther from the curve's box than the width.
TEST(Stroke, CubicsWithAHandleOnAnEndAreBandsAlongThem) {
  struct Case {
    const char* name;
    Vec2 p[4];
    double width, foldShare;  // the area's share the inner side's fold may take
  };
  const Vec2 a{-221.02572, 145.86758}, b{-115.82647, 135.06294};
  const Case cases[] = {
      {"kgeography", {a, {-220.03414, 145.86758}, b, b}, 0.41063756, 0.01},
      {"handle on the start", {b, b, {-220.03414, 145.86758}, a}, 0.41063756, 0.01},
      {"quarter turn", {{0, 0}, {10, 0}, {10, 10}, {10, 10}}, 2, 0.05},
  };
  for (const Case& c : cases) {
    const Segment cubic{Segment::Cubic, {c.p[0], c.p[1], c.p[2], c.p[3]}};
    double length = 0;
    for (int i = 0; i < 4096; ++i)
      length += meshtext::length(segmentAt(cubic, (i + 1) / 4096.0) - segmentAt(cubic, i / 4096.0));
    double x0 = 1e30, y0 = 1e30, x1 = -1e30, y1 = -1e30;
    for (const Vec2& v : c.p)
      x0 = std::min(x0, v.x), y0 = std::min(y0, v.y), x1 = std::max(x1, v.x), y1 = std::max(y1, v.y);
    StrokeStyle s;
    s.width = c.width;
    for (double tol : {1e-3, 1e-2, 126 / 8000.0, 0.05, 0.2}) {  // 126 / 8000: kgeography.svg's
      SCOPED_TRACE(std::string(c.name) + ", tolerance " + std::to_string(tol));
      const Outline o = strokePath(Path{{c.p[0], {cubic}, false}}, s, tol);
      const double area = filledArea(o), band = length * c.width;
      EXPECT_LE(area, band * 1.01);
      EXPECT_GE(area, band * (1 - c.foldShare) * 0.99);
      for (const Contour& k : o.contours)
        for (const Segment& q : k.segments)
          for (int i = 0; i < (q.kind == Segment::Line ? 2 : 3); ++i) {
            EXPECT_GE(q.p[i].x, x0 - c.width);
            EXPECT_LE(q.p[i].x, x1 + c.width);
            EXPECT_GE(q.p[i].y, y0 - c.width);
            EXPECT_LE(q.p[i].y, y1 + c.width);
          }
    }
  }
}

}  // namespace
}  // namespace meshtext::test

namespace meshtext::test {
namespace {

// ---- images against rsvg-convert ------------------------------------------------------------

constexpr uint32_t kCanvas = 160;  // pixels; the test files are 100 x 100 user units

struct SvgCase {
  const char* file;
  double zoomX, zoomY;  // user point at the centre of the 8x view: a curved, busy spot
  size_t warnings = 0;  // invalid values the file has on purpose (ignored by both renderers)
};

void PrintTo(const SvgCase& c, std::ostream* os) { *os << c.file; }

class SvgGolden : public VulkanTest, public ::testing::WithParamInterface<SvgCase> {
 protected:
  void matchesRsvg(AntiAliasing aa);
};

// Through the MSAA pipeline (4x, sample shading) and analytic anti-aliasing (on the same 4x
// target: every sample gets the pixel's exact area).
TEST_P(SvgGolden, MatchesRsvgConvertAt1xAnd8x) {
  for (AntiAliasing aa : {AntiAliasing::SampleShading, AntiAliasing::Analytic}) matchesRsvg(aa);
}

void SvgGolden::matchesRsvg(AntiAliasing aa) {
  const SvgCase& c = GetParam();
  const std::string path = kSvgDir + c.file;
  const char* mode = antiAliasingName(aa);
  auto sys = createSvgTextSystem(*ctx, aa);
  ASSERT_TRUE(sys) << sys.error();
  auto art = addTestSvg(**sys, path, c.warnings);
  ASSERT_TRUE(art) << art.error();
  const ArtSlot& slot = systemArt(**sys, *art);
  auto drawing = loadSvg(path);
  ASSERT_TRUE(drawing) << drawing.error();
  const ArtPlacement fit = fitViewBox(slot, kCanvas, kCanvas);
  for (double zoom : {1.0, 8.0}) {
    ArtPlacement p = fit;
    if (zoom > 1) {
      p.scale = float(fit.scale * zoom);
      p.x = float(kCanvas / 2.0 - p.scale * c.zoomX);
      p.y = float(kCanvas / 2.0 - p.scale * c.zoomY);
    }
    Registry registry;
    VectorArt& va = add<VectorArt>(registry, createEntity(registry));
    va.art = *art;
    va.scale = p.scale;
    va.positionPx[0] = float(p.x + p.scale * slot.viewBox[0]);  // the viewBox's top-left corner
    va.positionPx[1] = float(p.y + p.scale * slot.viewBox[1]);
    const Rendered got = renderFrame(*ctx, **sys, registry, kCanvas, kCanvas);
    EXPECT_EQ(got.commands.meshDraws, 1u);
    // The drawing's box is the viewport: its width in px is the file's intrinsic width.
    auto ref = rsvgReference(path, p.scale * slot.viewBox[2] / drawing->width, va.positionPx[0], va.positionPx[1],
                             kCanvas, kCanvas);
    ASSERT_TRUE(ref) << ref.error();
    ASSERT_EQ(ref->width, kCanvas);
    const EdgeError e = compareImages(got.image, *ref);
    std::printf("svg_mae file=%s mode=%s zoom=%gx mae=%.4f edge_pixels=%u flat_off=%.4f%% shapes=%u\n", c.file, mode,
                zoom, e.mean, e.edgePixels, 100 * e.flatBad, got.stats.shapes);
    const bool ok = e.mean <= svgTolerance(aa) && e.flatBad <= kSvgFlatTolerance && e.edgePixels > 0;
    EXPECT_TRUE(ok) << c.file << " (" << mode << ") at " << zoom << "x: mean edge error " << e.mean << " (tolerance "
                    << svgTolerance(aa) << "), flat pixels off " << e.flatBad;
    if (!ok || std::getenv("MESHTEXT_SVG_IMAGES"))
      writeDiff(outputDir() + "/svg_" + std::string(c.file) + "_" + mode + "_" + std::to_string(int(zoom)) + "x",
                got.image, *ref);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Files, SvgGolden,
    ::testing::Values(SvgCase{"shapes.svg", 60, 72}, SvgCase{"holes.svg", 50, 44}, SvgCase{"transforms.svg", 24, 24},
                      SvgCase{"arcs.svg", 24, 40}, SvgCase{"strokes.svg", 48, 12}, SvgCase{"layers.svg", 50, 50},
                      SvgCase{"colors.svg", 62, 72}, SvgCase{"units.svg", 50, 75},
                      SvgCase{"invalid-values.svg", 86, 36, 14}, SvgCase{"viewports.svg", 84, 44},
                      SvgCase{"root-slice.svg", 50, 52}, SvgCase{"root-none.svg", 36, 8},
                      SvgCase{"root-size.svg", 68, 20}, SvgCase{"use-symbol.svg", 25, 45}, SvgCase{"css.svg", 50, 70},
                      SvgCase{"dashes.svg", 50, 48}, SvgCase{"radii.svg", 60, 40}, SvgCase{"clip-paths.svg", 62, 26},
                      SvgCase{"handles.svg", 30, 14}, SvgCase{"entities.svg", 75, 75},
                      // At 8x a card's corner over its soft shadow; the centre on a whole pixel
                      // (librsvg composites a filter's layer as it does a group's, below).
                      SvgCase{"blur.svg", 43.75, 34.375},
                      // The drawing's corner on a whole pixel at 8x: librsvg composites a group's
                      // layer shifted by the fractional part of its page offset with bilinear
                      // filtering, which would soften every edge of the group over two pixels.
                      SvgCase{"group-opacity.svg", 31.25, 18.75}),
    [](const auto& info) {
      std::string n = info.param.file;
      n = n.substr(0, n.find('.'));
      std::replace(n.begin(), n.end(), '-', '_');  // gtest names: letters, digits, '_'
      return n;
    });

// ---- the text system ------------------------------------------------------------------------

class VectorArtSystem : public VulkanTest {};

TEST_F(VectorArtSystem, TextAndArtInOneDraw) {
  TextPipelineDesc pd;
  pd.renderer = Renderer::Mesh;  // its counts are the mesh path's (pipeline statistics)
  auto sys = createTextSystem(*ctx, pd);
  ASSERT_TRUE(sys) << sys.error();
  auto sysGuard = atScopeExit([&] { destroyTextSystem(*ctx, **sys); });
  auto font = addSystemFont(**sys, fonts::kDejaVuSans);
  ASSERT_TRUE(font) << font.error();
  auto shapes = addSystemSvg(**sys, kSvgDir + "shapes.svg");
  auto strokes = addSystemSvg(**sys, kSvgDir + "strokes.svg");
  ASSERT_TRUE(shapes && strokes);
  auto query = createPipelineStatsQuery(*ctx);
  ASSERT_TRUE(query) << query.error();
  auto queryGuard = atScopeExit([&] { destroyPipelineStatsQuery(*ctx, *query); });
  Registry registry;
  Text& t = add<Text>(registry, createEntity(registry));
  t.utf8 = "Score 42";
  t.font = *font;
  t.sizePx = 24;
  t.positionPx[0] = 10;
  t.positionPx[1] = 10;
  t.color[0] = t.color[1] = t.color[2] = 0;  // black on the white target
  VectorArt& hud = add<VectorArt>(registry, createEntity(registry));
  hud.art = *shapes;
  hud.scale = 1.2f;
  hud.positionPx[0] = 100;
  const Entity world = createEntity(registry);
  add<Transform>(registry, world).world = glm::translate(glm::mat4(1), glm::vec3(-1, 0, 0));
  VectorArt3D& w = add<VectorArt3D>(registry, world);
  w.art = *strokes;
  w.metresPerUnit = 0.02f;
  Label3D& label = add<Label3D>(registry, world);
  label.utf8 = "Town Hall";
  label.font = *font;
  label.color[1] = label.color[2] = 0;  // red
  PipelineStats ps;
  const Rendered r = renderFrame(*ctx, **sys, registry, 320, 240, &*query, &ps);
  std::printf("components=%u runs=%u characters=%u shapes=%u glyphlets=%llu draws=%u mesh invocations=%llu\n",
              r.stats.components, r.stats.runs, r.stats.characters, r.stats.shapes,
              (unsigned long long)r.stats.glyphlets, r.commands.total(), (unsigned long long)ps.meshInvocations);
  EXPECT_EQ(r.stats.components, 4u);
  EXPECT_EQ(r.stats.shapes, 10u + 13u);
  EXPECT_EQ(r.commands.meshDraws, 1u) << "text and art in one draw";
  EXPECT_EQ(r.commands.total(), 1u);
  EXPECT_EQ(r.stats.draws, 1u);
  // All in view: every glyphlet of the text and of both drawings launched (small ones packed
  // several to a workgroup), every triangle emitted: nothing lost.
  EXPECT_EQ(expectedGlyphlets(glyphTables(**sys), frameCharacters(**sys)), r.stats.glyphlets);
  EXPECT_EQ(ps.meshInvocations,
            expectedMeshWorkgroups(glyphTables(**sys), frameCharacters(**sys)) * MT_MESH_WORKGROUP_SIZE);
  EXPECT_EQ(ps.clippingPrimitives, expectedTriangles(glyphTables(**sys), frameCharacters(**sys)));
  // The world drawing is there: some pixels left of the centre are the strokes' dark blue.
  uint32_t dark = 0;
  for (size_t i = 0; i < r.image.pixels.size(); i += 4) dark += r.image.pixels[i + 2] < 128;
  EXPECT_GT(dark, 200u);
  if (std::getenv("MESHTEXT_SVG_IMAGES")) (void)writePng(outputDir() + "/svg_text_and_art.png", r.image);
}

TEST_F(VectorArtSystem, MalformedSvgKeepsWhatIsLoaded) {
  auto sys = createTextSystem(*ctx, TextPipelineDesc{});
  ASSERT_TRUE(sys) << sys.error();
  auto sysGuard = atScopeExit([&] { destroyTextSystem(*ctx, **sys); });
  auto good = addSystemSvg(**sys, kSvgDir + "holes.svg");
  ASSERT_TRUE(good) << good.error();
  const GlyphTablesSize before = glyphTablesSize(glyphTables(**sys));
  const std::string bad = outputDir() + "/malformed.svg";
  std::ofstream(bad) << "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 10 10'>\n"
                        "<rect width='5' height='5'/>\n<path d='M 1 1 L 2 2'>\n</svg>\n";
  auto failed = addSystemSvg(**sys, bad);
  ASSERT_FALSE(failed);
  EXPECT_NE(failed.error().find("malformed.svg:3: malformed XML"), std::string::npos) << failed.error();
  EXPECT_EQ(systemArtCount(**sys), 1u);
  const GlyphTablesSize after = glyphTablesSize(glyphTables(**sys));
  EXPECT_EQ(after.entries, before.entries);
  EXPECT_EQ(after.vertices, before.vertices);
  Registry registry;
  add<VectorArt>(registry, createEntity(registry)).art = *good;
  const Rendered r = renderFrame(*ctx, **sys, registry, 100, 100);
  EXPECT_EQ(r.stats.shapes, 5u) << "the drawing loaded before is still drawn";
}

}  // namespace
}  // namespace meshtext::test
