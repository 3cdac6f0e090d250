// The cell grid of analytic anti-aliasing (classifyCells, docs/DESIGN.md §1 "Cells wholly
// inside or outside") against the exact winding test (reference windingNumber) of the glyph's
// boundary as the tables hold it: every point of a full cell is inside, every point of an
// empty one outside, for TrueType, CFF and Arabic glyphs; the grid survives compaction and is
// the same for a glyph loaded from a baked file. The area grid of soft shadows (cellAreas)
// against FreeType's exact area of the same boundary per cell and the boundary's exact area.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "meshtext/baked_glyphs.h"
#include "meshtext/reference.h"
#include "meshtext/text.h"
#include "support/fonts.h"

namespace meshtext::test {
namespace {

struct GridCase {
  const char* font;
  std::u32string text;
};
// TrueType, CFF and Arabic glyphs, for both grids.
const GridCase kGridCases[] = {
    {fonts::kDejaVuSans, U"HAMBURGEFONSTIVhamburgefonstiv0123456789@&%WMgQ"},
    {fonts::kDejaVuSerif, U"Wolf quickly jumps BORDEAUX"},
    {fonts::kSourceSans3, U"0123456789 Rag CFF Oobdq@&"},
    {fonts::kNotoSansArabic, U"\u0628\u0633\u0647\u0645\u0639\u0635\u0642\u0643\u0644\u0646\u0648\u064a"},
};

// The tables' boundary of a glyph as one outline of quadratics (the winding number is the sum
// of every piece's crossings, so the pieces need not be in contour order).
Outline boundaryOutline(const GlyphTables& tables, uint32_t index) {
  std::vector<BoundaryCurve> curves;
  glyphBoundary(tables, index, curves);
  Outline o;
  o.fill = FillRule::Positive;
  o.contours.emplace_back();
  for (const BoundaryCurve& c : curves) {
    Segment s;
    s.kind = Segment::Quadratic;
    s.p[0] = {c.a.x, c.a.y}, s.p[1] = {c.c.x, c.c.y}, s.p[2] = {c.b.x, c.b.y};
    o.contours[0].segments.push_back(s);
  }
  return o;
}

// The same boundary chained into closed contours (each piece starts where another ends, the
// points equal), for FreeType's rasterizer; an error names the piece that no piece follows.
Expected<Outline> boundaryContours(const GlyphTables& tables, uint32_t index) {
  std::vector<BoundaryCurve> curves;
  glyphBoundary(tables, index, curves);
  std::multimap<std::pair<float, float>, size_t> starts;
  for (size_t k = 0; k < curves.size(); ++k) starts.emplace(std::pair{curves[k].a.x, curves[k].a.y}, k);
  std::vector<bool> used(curves.size(), false);
  Outline o;
  o.fill = FillRule::Positive;
  for (size_t first = 0; first < curves.size(); ++first) {
    if (used[first]) continue;
    o.contours.emplace_back();
    for (size_t k = first; !used[k];) {
      used[k] = true;
      const BoundaryCurve& c = curves[k];
      Segment seg;
      seg.kind = Segment::Quadratic;
      seg.p[0] = {c.a.x, c.a.y}, seg.p[1] = {c.c.x, c.c.y}, seg.p[2] = {c.b.x, c.b.y};
      o.contours.back().segments.push_back(seg);
      auto [lo, hi] = starts.equal_range({c.b.x, c.b.y});
      auto next = std::find_if(lo, hi, [&](const auto& kv) { return !used[kv.second] || kv.second == first; });
      if (next == hi) return Error{"piece " + std::to_string(k) + " ends where no piece starts"};
      k = next->second;
    }
  }
  return o;
}

struct CellCounts {
  uint64_t full = 0, empty = 0, partial = 0, wrong = 0;
};

// Every full or empty cell of entry `index` at 64 random points (its corners among them)
// against the exact winding test.
void checkCells(const GlyphTables& tables, uint32_t index, std::mt19937& rng, CellCounts& n, const std::string& what) {
  const gpu::GpuGlyphEntry& e = tables.entries[index];
  const Outline o = boundaryOutline(tables, index);
  const double w = (double(e.bounds.z) - e.bounds.x) / MT_CELL_GRID,
               h = (double(e.bounds.w) - e.bounds.y) / MT_CELL_GRID;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (uint32_t j = 0; j < MT_CELL_GRID; ++j)
    for (uint32_t i = 0; i < MT_CELL_GRID; ++i) {
      const uint32_t cell = glyphCell(tables, index, i, j);
      if (cell == MT_CELL_PARTIAL) {
        ++n.partial;
        continue;
      }
      ++(cell == MT_CELL_FULL ? n.full : n.empty);
      for (int k = 0; k < 64; ++k) {
        const double fx = k < 4 ? double(k & 1) : u(rng), fy = k < 4 ? double(k >> 1) : u(rng);
        const Vec2 p{e.bounds.x + (i + fx) * w, e.bounds.y + (j + fy) * h};
        if (insideOutline(o, p) == (cell == MT_CELL_FULL)) continue;
        if (++n.wrong <= 5)
          ADD_FAILURE() << what << ": cell (" << i << ", " << j << ") is " << (cell == MT_CELL_FULL ? "full" : "empty")
                        << " but the winding test differs at (" << p.x << ", " << p.y << ")";
        break;
      }
    }
}

TEST(CellGrid, FullAndEmptyCellsAgreeWithTheExactWindingTest) {
  std::mt19937 rng(7);
  CellCounts total;
  for (const GridCase& c : kGridCases) {
    Expected<Font> font = loadFont(c.font);
    ASSERT_TRUE(font.ok()) << font.error();
    GlyphTables tables;
    tables.cellGrids = true;
    FontSlot slot = addFont(tables, std::move(*font));
    std::vector<uint32_t> ids;
    for (char32_t cp : c.text) ids.push_back(glyphForCodepoint(slot.font, cp));
    std::vector<GlyphBuildError> errors;
    buildGlyphs(tables, slot, ids, &errors);
    EXPECT_TRUE(errors.empty()) << c.font << ": " << errors.front().message;
    CellCounts n;
    for (uint32_t id : ids)
      checkCells(tables, slot.base + id, rng, n, std::string(c.font) + " glyph " + std::to_string(id));
    std::printf("%s: %llu full, %llu empty, %llu partial cells\n", c.font, (unsigned long long)n.full,
                (unsigned long long)n.empty, (unsigned long long)n.partial);
    EXPECT_GT(n.full, 0u) << c.font;  // the fast path has something to do
    EXPECT_GT(n.empty, 0u) << c.font;
    total.wrong += n.wrong;
  }
  EXPECT_EQ(total.wrong, 0u);
}

// Every cell of entry `index`'s area grid against FreeType's area of the tables' boundary
// rendered with one pixel per cell (16x supersampled, curves within 1/256 px of their chords):
// within 1/255 (the byte's rounding) + 0.2% at every cell, the grid's total within 0.2% + a
// byte a cell of the boundary's exact area, and the cell grid's full cells 255, its empty ones 0.
struct AreaCounts {
  double worst = 0, sum = 0;
  uint64_t cells = 0;
};
void checkAreas(const GlyphTables& tables, uint32_t index, AreaCounts& n, const std::string& what) {
  const gpu::GpuGlyphEntry& e = tables.entries[index];
  Expected<Outline> contours = boundaryContours(tables, index);
  ASSERT_TRUE(contours.ok()) << what << ": " << contours.error();
  const Outline& o = *contours;
  const double w = (double(e.bounds.z) - e.bounds.x) / MT_CELL_GRID,
               h = (double(e.bounds.w) - e.bounds.y) / MT_CELL_GRID;
  OutlinePlacement place{&o, {1 / w, 0, 0, -1 / h, -e.bounds.x / w, e.bounds.w / h}};  // row 0 at the top
  Expected<CoverageImage> ref = areaCoverage(std::span(&place, 1), MT_CELL_GRID, MT_CELL_GRID);
  ASSERT_TRUE(ref.ok()) << what << ": " << ref.error();
  double total = 0;
  for (uint32_t j = 0; j < MT_CELL_GRID; ++j)
    for (uint32_t i = 0; i < MT_CELL_GRID; ++i) {
      const uint32_t byte = glyphCellArea(tables, index, i, j);
      ASSERT_LE(byte, 255u) << what << ": no area grid";
      const double ours = byte / 255.0, theirs = ref->coverage[(MT_CELL_GRID - 1 - j) * MT_CELL_GRID + i];
      const double err = std::abs(ours - theirs);
      n.worst = std::max(n.worst, err), n.sum += err, ++n.cells, total += ours;
      EXPECT_LE(err, 1 / 255.0 + 0.002) << what << ": cell (" << i << ", " << j << ") " << ours << " against "
                                        << theirs;
      const uint32_t cell = glyphCell(tables, index, i, j);
      if (cell == MT_CELL_FULL) {
        EXPECT_EQ(byte, 255u) << what << ": full cell (" << i << ", " << j << ")";
      }
      if (cell == MT_CELL_EMPTY) {
        EXPECT_EQ(byte, 0u) << what << ": empty cell (" << i << ", " << j << ")";
      }
    }
  const double exact = std::abs(signedOutlineArea(o)) / (w * h);  // in cells
  EXPECT_NEAR(total, exact, 0.002 * exact + MT_CELL_GRID * MT_CELL_GRID / 510.0) << what;
}

TEST(AreaGrid, CellAreasAreFreetypesExactAreaOfEachCell) {
  for (const GridCase& c : kGridCases) {
    Expected<Font> font = loadFont(c.font);
    ASSERT_TRUE(font.ok()) << font.error();
    GlyphTables tables;
    tables.cellGrids = tables.areaGrids = true;
    FontSlot slot = addFont(tables, std::move(*font));
    std::vector<uint32_t> ids;
    for (char32_t cp : c.text) ids.push_back(glyphForCodepoint(slot.font, cp));
    buildGlyphs(tables, slot, ids, nullptr);
    AreaCounts n;
    for (uint32_t id : ids) {
      if (tables.entries[slot.base + id].bandCount == 0) continue;  // the space
      checkAreas(tables, slot.base + id, n, std::string(c.font) + " glyph " + std::to_string(id));
    }
    std::printf("%s: %llu cells, mean error %.5f, most %.5f\n", c.font, (unsigned long long)n.cells,
                n.sum / std::max<uint64_t>(n.cells, 1), n.worst);
    EXPECT_GT(n.cells, 0u);
  }
}

// Cells of glyph `index` in reading order, then its area grid's bytes.
std::vector<uint32_t> cells(const GlyphTables& tables, uint32_t index) {
  std::vector<uint32_t> out;
  for (uint32_t j = 0; j < MT_CELL_GRID; ++j)
    for (uint32_t i = 0; i < MT_CELL_GRID; ++i) out.push_back(glyphCell(tables, index, i, j));
  for (uint32_t j = 0; j < MT_CELL_GRID; ++j)
    for (uint32_t i = 0; i < MT_CELL_GRID; ++i) out.push_back(glyphCellArea(tables, index, i, j));
  return out;
}

TEST(CellGrid, KeptByCompactionAndBakedFiles) {
  Expected<Font> font = loadFont(fonts::kDejaVuSans);
  ASSERT_TRUE(font.ok()) << font.error();
  GlyphTables tables;
  tables.cellGrids = tables.areaGrids = true;
  FontSlot slot = addFont(tables, std::move(*font));
  const uint32_t o = glyphForCodepoint(slot.font, U'O'), b = glyphForCodepoint(slot.font, U'B');
  const uint32_t ids[] = {o, b};
  buildGlyphs(tables, slot, ids, nullptr);
  const std::vector<uint32_t> before = cells(tables, slot.base + b);
  ASSERT_EQ(tables.entries[slot.base + b].grids, MT_GRID_CELLS | MT_GRID_AREAS);
  std::vector<uint8_t> evict(tables.entries.size(), 0);
  evict[slot.base + o] = 1;  // B's bands and grid move down
  compactGlyphTables(tables, evict);
  EXPECT_EQ(cells(tables, slot.base + b), before);
  EXPECT_EQ(tables.entries[slot.base + o].grids, 0u);

  // A baked file stores the boundary, not the grid: loading derives the same grid.
  const uint32_t one[] = {b};
  Expected<BakedGlyphs> baked =
      readBakedGlyphs(writeBakedGlyphs(bakeGlyphs(slot.font, slot.options, one, nullptr)), "B.mtglyphs");
  ASSERT_TRUE(baked.ok()) << baked.error();
  Expected<Font> again = loadFont(fonts::kDejaVuSans);
  ASSERT_TRUE(again.ok()) << again.error();
  GlyphTables loaded;
  loaded.cellGrids = loaded.areaGrids = true;
  FontSlot loadedSlot = addFont(loaded, std::move(*again));
  ASSERT_EQ(installBakedGlyphs(loaded, loadedSlot, *baked), 1u);
  EXPECT_EQ(cells(loaded, loadedSlot.base + b), before);
}

// Tables store grids only when asked (GlyphTables::cellGrids and areaGrids, set by the text
// system from TextPipelineDesc::analyticCellGrid and blurAreaGrid): without, the same bands and
// no grid records.
TEST(CellGrid, StoredOnlyWhenAsked) {
  size_t bands[4] = {};
  for (uint32_t grids = 0; grids < 4; ++grids) {
    Expected<Font> font = loadFont(fonts::kDejaVuSans);
    ASSERT_TRUE(font.ok()) << font.error();
    GlyphTables tables;
    tables.cellGrids = (grids & MT_GRID_CELLS) != 0, tables.areaGrids = (grids & MT_GRID_AREAS) != 0;
    FontSlot slot = addFont(tables, std::move(*font));
    const uint32_t b = glyphForCodepoint(slot.font, U'B');
    buildGlyphs(tables, slot, std::span(&b, 1), nullptr);
    const gpu::GpuGlyphEntry& e = tables.entries[slot.base + b];
    EXPECT_GT(e.bandCount, 0u);
    EXPECT_EQ(e.grids, grids);
    bands[grids] = tables.bands.size();
    if ((grids & MT_GRID_CELLS) == 0) {
      EXPECT_EQ(glyphCell(tables, slot.base + b, 8, 8), MT_CELL_PARTIAL);
    }
    if ((grids & MT_GRID_AREAS) == 0) {
      EXPECT_EQ(glyphCellArea(tables, slot.base + b, 8, 8), UINT32_MAX);
    } else {
      EXPECT_EQ(glyphCellArea(tables, slot.base + b, 0, 15), 255u) << "the top of B's stem is full";
    }
  }
  EXPECT_EQ(bands[MT_GRID_CELLS], bands[0] + MT_CELL_GRID / 2) << "a cell grid's rows, two to a GpuBand record";
  EXPECT_EQ(bands[MT_GRID_AREAS], bands[0] + MT_AREA_GRID_BANDS) << "an area grid's 64 words, two to a record";
  EXPECT_EQ(bands[3], bands[0] + MT_CELL_GRID / 2 + MT_AREA_GRID_BANDS);
}

TEST(CellGrid, EveryCellPartialWithoutArea) {
  const BoundaryCurve line{{0, 0}, {0.5f, 0.5f}, {1, 1}};
  const auto rows = classifyCells(std::span(&line, 1), {0, 0, 0, 1});  // no width
  for (uint32_t r : rows) EXPECT_EQ(r, 0u);
  const BoundaryCurve bad{{0, 0}, {NAN, 0.5f}, {1, 1}};
  for (uint32_t r : classifyCells(std::span(&bad, 1), {0, 0, 1, 1})) EXPECT_EQ(r, 0u);
  // The area grid: every cell 0 (empty) there.
  for (uint32_t word : cellAreas(std::span(&line, 1), {0, 0, 0, 1})) EXPECT_EQ(word, 0u);
  for (uint32_t word : cellAreas(std::span(&bad, 1), {0, 0, 1, 1})) EXPECT_EQ(word, 0u);
}

// A closed polygon of lines (each a quadratic with its midpoint as control point), fill on the left.
std::vector<BoundaryCurve> polygon(std::initializer_list<gpu::vec2> points) {
  std::vector<gpu::vec2> p(points);
  std::vector<BoundaryCurve> out;
  for (size_t k = 0; k < p.size(); ++k) {
    const gpu::vec2 a = p[k], b = p[(k + 1) % p.size()];
    out.push_back({a, {0.5f * (a.x + b.x), 0.5f * (a.y + b.y)}, b});
  }
  return out;
}

uint32_t areaByte(const std::array<uint32_t, kAreaGridWords>& words, uint32_t i, uint32_t j) {
  return (words[4 * j + i / 4] >> (8 * (i % 4))) & 0xffu;
}

// Shapes whose cell areas are known exactly: the left half of the bounds, a triangle below the
// diagonal (half of each diagonal cell), and a shape reaching 10^30 units past the bounds on
// both sides in x (its part over the bounds is the band 0.25 <= y <= 0.75), which must neither
// overflow nor hang.
TEST(AreaGrid, KnownShapes) {
  const gpu::vec4 unit{0, 0, 1, 1};
  const auto half = cellAreas(polygon({{0, 0}, {0.5f, 0}, {0.5f, 1}, {0, 1}}), unit);
  const auto diagonal = cellAreas(polygon({{0, 0}, {1, 0}, {1, 1}}), unit);
  const auto far = cellAreas(polygon({{-1e30f, 0.25f}, {1e30f, 0.25f}, {1e30f, 0.75f}, {-1e30f, 0.75f}}), unit);
  for (uint32_t j = 0; j < MT_CELL_GRID; ++j)
    for (uint32_t i = 0; i < MT_CELL_GRID; ++i) {
      EXPECT_EQ(areaByte(half, i, j), i < MT_CELL_GRID / 2 ? 255u : 0u) << i << ", " << j;
      EXPECT_EQ(areaByte(diagonal, i, j), i > j ? 255u : i == j ? 128u : 0u) << i << ", " << j;
      EXPECT_EQ(areaByte(far, i, j), j >= 4 && j < 12 ? 255u : 0u) << i << ", " << j;
    }
}

}  // namespace
}  // namespace meshtext::test
