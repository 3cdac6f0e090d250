// Emboldening and stem darkening (glyph/embolden.cpp) against FreeType's own
// FT_Outline_EmboldenXY on the same unscaled outlines: point positions where the two
// algorithms agree (corners that are not sharp, edges longer than the strength), and the
// filled area everywhere; every glyph of a Latin font still builds once darkened; the darkening
// curve at FreeType's control points and hand-computed values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "meshtext/reference.h"
#include "meshtext/text.h"
#include "support/fonts.h"
#include "support/freetype_embolden.h"

namespace meshtext {
namespace {

namespace fonts = test::fonts;
using test::FreetypeFont;
using test::Pair;

// ---- Where the two algorithms agree -------------------------------------------------------------

// The points of a contour in order (starts and control points).
std::vector<Vec2> points(const Contour& c) {
  std::vector<Vec2> p;
  for (const Segment& s : c.segments)
    for (int k = 0; k < (s.kind == Segment::Line ? 1 : s.kind == Segment::Quadratic ? 2 : 3); ++k) p.push_back(s.p[k]);
  return p;
}

// A point whose corner turns by less than 90 degrees, with both edges (to the nearest points
// elsewhere) longer than the strength: there neither algorithm limits its shift.
std::vector<uint8_t> regular(const std::vector<Vec2>& p, double strength) {
  const size_t n = p.size();
  std::vector<uint8_t> ok(n, 0);
  auto other = [&](size_t i, int step) {
    for (size_t k = 1; k < n; ++k) {
      const size_t j = (i + n + step * k) % n;
      if (length(p[j] - p[i]) > 0) return p[j];
    }
    return p[i];
  };
  for (size_t i = 0; i < n; ++i) {
    const Vec2 in = p[i] - other(i, -1), out = other(i, 1) - p[i];
    const double li = length(in), lo = length(out);
    ok[i] = li > strength && lo > strength && dot(in, out) > 0;
  }
  std::vector<uint8_t> all(n, 0);  // the neighbours too: implied points move with them
  for (size_t i = 0; i < n; ++i) all[i] = ok[i] && ok[(i + 1) % n] && ok[(i + n - 1) % n];
  return all;
}

struct Agreement {
  size_t points = 0, compared = 0;
  size_t outside = 0;  // compared points farther apart than the tolerance
  double worst = 0;    // font units, over the compared points
};
void comparePoints(const Pair& ft, const Outline& ours, double strength, Agreement& a) {
  ASSERT_EQ(ft.after.contours.size(), ours.contours.size());
  for (size_t c = 0; c < ours.contours.size(); ++c) {
    const std::vector<Vec2> before = points(ft.before.contours[c]), theirs = points(ft.after.contours[c]),
                            mine = points(ours.contours[c]);
    ASSERT_EQ(theirs.size(), mine.size());
    const std::vector<uint8_t> ok = regular(before, strength);
    // FreeType's result is also moved by half the strength, up and right (its left and bottom
    // edges stay where they were); emboldenOutline keeps the glyph centred.
    const Vec2 offset{strength / 2, strength / 2};
    for (size_t i = 0; i < mine.size(); ++i) {
      a.points++;
      if (!ok[i]) continue;
      a.compared++;
      const double d = length(mine[i] + offset - theirs[i]);
      a.worst = std::max(a.worst, d);
      a.outside += d > 0.01 * strength + 0.05;
    }
  }
}

// The area of the union of an outline's contours by FreeType's rasterizer (areaCoverage at 16x,
// `k` px per font unit), font units squared.
double unionArea(const Outline& o, double k) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const Contour& c : o.contours)
    for (const Segment& s : c.segments)
      for (const Vec2& p : s.p)
        x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  const OutlinePlacement placed{&o, {k, 0, 0, -k, 2 - k * x0, 2 + k * y1}};
  Expected<CoverageImage> img = areaCoverage({&placed, 1}, uint32_t(k * (x1 - x0)) + 4, uint32_t(k * (y1 - y0)) + 4);
  EXPECT_TRUE(img.ok()) << img.error();
  double sum = 0;
  for (float c : img->coverage) sum += c;
  return sum / (k * k);
}

struct FontCase {
  const char* path;
  uint32_t glyphStep;  // every glyphStep-th glyph, up to 600
};

void compareWithFreetype(const FontCase& fc) {
  FreetypeFont f(fc.path);
  ASSERT_TRUE(f.face != nullptr);
  const double em = f.unitsPerEm();
  for (double strengthEm : {0.005, 0.02, 0.04}) {
    const double strength = strengthEm * em;
    Agreement a;
    double worstArea = 0;
    uint32_t glyphs = 0;
    for (uint32_t g = 1; g < std::min<uint32_t>(f.glyphCount(), 600); g += fc.glyphStep) {
      Pair ft;
      if (!test::freetypePair(f, g, strength, ft)) continue;
      const Outline ours = emboldenOutline(ft.before, strength, strength);
      comparePoints(ft, ours, strength, a);
      const double theirArea = std::abs(signedOutlineArea(ft.after)), myArea = std::abs(signedOutlineArea(ours));
      const double rel = std::abs(myArea - theirArea) / theirArea;
      EXPECT_LT(rel, 0.005) << fc.path << " glyph " << g << " strength " << strength << ": area " << myArea
                            << " against FreeType's " << theirArea;
      // The outline grew: by about its perimeter times strength / 2.
      EXPECT_GT(myArea, std::abs(signedOutlineArea(ft.before))) << fc.path << " glyph " << g;
      worstArea = std::max(worstArea, rel);
      if (glyphs % 16 == 0) {
        // The mesh of the darkened glyph covers the union FreeType's rasterizer finds: still an
        // exact partition where emboldening made contours overlap.
        MeshOptions mo;
        mo.tolerance = curveToleranceUnits(em);
        Expected<GlyphMesh> mesh = buildGlyphMesh(ours, mo);
        ASSERT_TRUE(mesh.ok()) << fc.path << " glyph " << g << ": " << mesh.error();
        const double u = unionArea(ft.after, 256 / em);
        EXPECT_NEAR(meshArea(*mesh), u, 0.005 * u) << fc.path << " glyph " << g << " strength " << strength;
      }
      glyphs++;
    }
    EXPECT_GT(glyphs, 20u);
    EXPECT_GT(double(a.compared), 0.15 * double(a.points)) << fc.path << ": too few points compared";
    // Within 1% of the strength (FreeType's 16.16 fixed point), except at explicit on-curve
    // points that lie exactly at the midpoint of their two quadratic controls: an Outline cannot
    // tell them from TrueType's implied points, which move with their controls; FreeType moves
    // them as points of their own. At most 0.5% of the points, within 15% of the strength.
    EXPECT_LE(double(a.outside), 0.005 * double(a.compared)) << fc.path << " strength " << strength;
    EXPECT_LT(a.worst, 0.15 * strength) << fc.path << " strength " << strength;
    std::printf("%s strength %.1f units: %u glyphs, %zu of %zu points compared, %zu beyond 1%%, worst %.4f units, "
                "worst area %.4f%%\n",
                fc.path, strength, glyphs, a.compared, a.points, a.outside, a.worst, 100 * worstArea);
  }
}

TEST(Embolden, MatchesFreetypeOnDejaVuSans) { compareWithFreetype({fonts::kDejaVuSans, 3}); }
TEST(Embolden, MatchesFreetypeOnSourceSans3Cff) { compareWithFreetype({fonts::kSourceSans3, 3}); }
TEST(Embolden, MatchesFreetypeOnNotoSansArabic) { compareWithFreetype({fonts::kNotoSansArabic, 3}); }

// ---- Shapes with known answers -------------------------------------------------------------------

Contour box(double x0, double y0, double x1, double y1) {
  const Vec2 p[4] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  Contour c;
  for (int i = 0; i < 4; ++i) c.segments.push_back({Segment::Line, {p[i], p[(i + 1) % 4], {}, {}}});
  return c;
}

TEST(Embolden, SquareGrowsBySFlatInXAndY) {
  Outline o;
  o.contours.push_back(box(0, 0, 100, 50));
  const Outline e = emboldenOutline(o, 10, 4);  // 10 wider, 4 higher: each side 5 and 2
  EXPECT_NEAR(signedOutlineArea(e), 110.0 * 54.0, 1e-9);
  EXPECT_NEAR(e.contours[0].segments[0].p[0].x, -5, 1e-12);
  EXPECT_NEAR(e.contours[0].segments[0].p[0].y, -2, 1e-12);
  // Clockwise contours (TrueType's outer direction) grow too: the fill side is from orientation.
  Outline cw;
  Contour c = box(0, 0, 100, 50);
  std::reverse(c.segments.begin(), c.segments.end());
  for (Segment& s : c.segments) std::swap(s.p[0], s.p[1]);
  cw.contours.push_back(c);
  EXPECT_NEAR(std::abs(signedOutlineArea(emboldenOutline(cw, 10, 10))), 110.0 * 60.0, 1e-9);
  // A hole (the opposite direction inside) shrinks.
  Outline ring = o;
  ring.contours[0] = box(0, 0, 100, 100);
  ring.contours.push_back(cw.contours[0]);
  for (Segment& s : ring.contours[1].segments)
    for (Vec2& p : s.p) p = {p.x * 0.5 + 25, p.y + 25};  // (25, 25)-(75, 75), clockwise
  EXPECT_NEAR(signedOutlineArea(emboldenOutline(ring, 10, 10)), 110.0 * 110.0 - 40.0 * 40.0, 1e-9);
}

TEST(Embolden, BadStrengthOrEmptyOutlineIsUnchanged) {
  Outline o;
  o.contours.push_back(box(0, 0, 10, 10));
  const Outline e = emboldenOutline(o, std::nan(""), 1);
  EXPECT_EQ(e.contours[0].segments[2].p[0].x, 10);
  EXPECT_TRUE(emboldenOutline(Outline{}, 5, 5).contours.empty());
}

// ---- Darkened glyphs still build ------------------------------------------------------------------

// Every glyph of a Latin font (Source Sans 3: CFF; DejaVu Sans: TrueType) at the darkening of 8,
// 12, 16 and 24 px builds, and covers at least the glyph it was made from.
void everyGlyphBuildsDarkened(const char* path) {
  Expected<Font> font = loadFont(path);
  ASSERT_TRUE(font.ok()) << font.error();
  const StemWidth stem = fontStemWidth(*font);
  MeshOptions mo;
  mo.tolerance = curveToleranceUnits(font->unitsPerEm);
  for (double px : {8.0, 12.0, 16.0, 24.0}) {
    const double s = stemDarkeningAmount(stem.units, font->unitsPerEm, px);
    ASSERT_GT(s, 0) << px << " px";
    uint32_t built = 0, empty = 0;
    for (uint32_t g = 0; g < font->glyphCount; ++g) {
      Expected<GlyphOutline> o = loadGlyphOutline(*font, g);
      ASSERT_TRUE(o.ok()) << o.error();
      if (o->outline.contours.empty()) {
        empty++;
        continue;
      }
      const Outline e = emboldenOutline(o->outline, s, s);
      Expected<GlyphMesh> m = buildGlyphMesh(e, mo);
      ASSERT_TRUE(m.ok()) << "glyph " << g << " at " << px << " px (strength " << s << "): " << m.error();
      EXPECT_GE(meshArea(*m), outlineArea(o->outline) * (1 - 1e-6)) << "glyph " << g << " at " << px << " px";
      built++;
    }
    std::printf("%s at %.0f px: strength %.2f units, %u glyphs built, %u empty\n", path, px, s, built, empty);
  }
}
TEST(Embolden, EveryDarkenedGlyphOfSourceSans3Builds) { everyGlyphBuildsDarkened(fonts::kSourceSans3); }
TEST(Embolden, EveryDarkenedGlyphOfDejaVuSansBuilds) { everyGlyphBuildsDarkened(fonts::kDejaVuSans); }

// ---- The darkening curve -------------------------------------------------------------------------

TEST(StemDarkening, CurveThroughFreetypeControlPoints) {
  // ftdriver.h, darkening-parameters: (500, 400), (1000, 275), (1667, 275), (2333, 0) in 1/1000 px.
  EXPECT_DOUBLE_EQ(darkeningAmountPx(0.5), 0.4);
  EXPECT_DOUBLE_EQ(darkeningAmountPx(1.0), 0.275);
  EXPECT_DOUBLE_EQ(darkeningAmountPx(1.667), 0.275);
  EXPECT_NEAR(darkeningAmountPx(2.333), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(darkeningAmountPx(0.1), 0.4);  // constant below the first point
  EXPECT_DOUBLE_EQ(darkeningAmountPx(5.0), 0.0);  // and after the last
  // By hand: 0.75 px is halfway from 0.5 to 1: 0.4 + (0.275 - 0.4) / 2 = 0.3375 px;
  // 2.0 px is (2000 - 1667) / 666 = 1/2 from 1.667 to 2.333: 0.275 / 2 = 0.1375 px.
  EXPECT_NEAR(darkeningAmountPx(0.75), 0.3375, 1e-12);
  EXPECT_NEAR(darkeningAmountPx(2.0), 0.1375, 1e-12);
  // Stems of 200 units in a 2000-unit em at 10 px are 1 px wide: 0.275 px = 55 units.
  EXPECT_NEAR(stemDarkeningAmount(200, 2000, 10), 55, 1e-9);
  EXPECT_EQ(stemDarkeningAmount(200, 2000, 0), 0);
  DarkeningCurve custom;  // the example of ftdriver.h
  custom.points = {{{500, 300}, {1000, 200}, {1500, 100}, {2000, 0}}};
  EXPECT_NEAR(darkeningAmountPx(1.25, custom), 0.15, 1e-12);
}

TEST(StemDarkening, StemWidthOfDejaVuSansIsItsL) {
  Expected<Font> font = loadFont(fonts::kDejaVuSans);
  ASSERT_TRUE(font.ok()) << font.error();
  // DejaVu Sans 'l' is one rectangle: its stem is its bounds' width.
  Expected<GlyphOutline> l = loadGlyphOutline(*font, glyphForCodepoint(*font, U'l'));
  ASSERT_TRUE(l.ok());
  ASSERT_EQ(l->outline.contours.size(), 1u);
  const StemWidth stem = fontStemWidth(*font);
  EXPECT_EQ(stem.source, StemWidth::LowercaseL);
  EXPECT_DOUBLE_EQ(stem.units, l->metrics.xMax - l->metrics.xMin);
  // A font without 'l' or 'I' (Arabic) falls back to kDefaultStemEm.
  Expected<Font> arabic = loadFont(fonts::kNotoSansArabic);
  ASSERT_TRUE(arabic.ok());
  const StemWidth a = fontStemWidth(*arabic);
  if (a.source == StemWidth::Default) EXPECT_DOUBLE_EQ(a.units, kDefaultStemEm * arabic->unitsPerEm);
  else EXPECT_GT(a.units, 0.02 * arabic->unitsPerEm);
  std::printf("stems: DejaVu Sans %.1f of %u units; Noto Sans Arabic %.1f (source %d)\n", stem.units, font->unitsPerEm,
              a.units, int(a.source));
}

}  // namespace
}  // namespace meshtext
