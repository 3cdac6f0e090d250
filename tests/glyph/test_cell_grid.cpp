// The cell grid of analytic anti-aliasing (classifyCells, docs/DESIGN.md §1 "Cells wholly
// inside or outside") against the exact winding test (reference windingNumber) of the glyph's
// boundary as the tables hold it: every point of a full cell is inside, every point of an
// empty one outside, for TrueType, CFF and Arabic glyphs; the grid survives compaction and is
// the same for a glyph loaded from a baked file.
#include <gtest/gtest.h>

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
  const GridCase cases[] = {
      {fonts::kDejaVuSans, U"HAMBURGEFONSTIVhamburgefonstiv0123456789@&%WMgQ"},
      {fonts::kDejaVuSerif, U"Wolf quickly jumps BORDEAUX"},
      {fonts::kSourceSans3, U"0123456789 Rag CFF Oobdq@&"},
      {fonts::kNotoSansArabic, U"\u0628\u0633\u0647\u0645\u0639\u0635\u0642\u0643\u0644\u0646\u0648\u064a"},
  };
  std::mt19937 rng(7);
  CellCounts total;
  for (const GridCase& c : cases) {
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

// Cells of glyph `index` in reading order.
std::vector<uint32_t> cells(const GlyphTables& tables, uint32_t index) {
  std::vector<uint32_t> out;
  for (uint32_t j = 0; j < MT_CELL_GRID; ++j)
    for (uint32_t i = 0; i < MT_CELL_GRID; ++i) out.push_back(glyphCell(tables, index, i, j));
  return out;
}

TEST(CellGrid, KeptByCompactionAndBakedFiles) {
  Expected<Font> font = loadFont(fonts::kDejaVuSans);
  ASSERT_TRUE(font.ok()) << font.error();
  GlyphTables tables;
  tables.cellGrids = true;
  FontSlot slot = addFont(tables, std::move(*font));
  const uint32_t o = glyphForCodepoint(slot.font, U'O'), b = glyphForCodepoint(slot.font, U'B');
  const uint32_t ids[] = {o, b};
  buildGlyphs(tables, slot, ids, nullptr);
  const std::vector<uint32_t> before = cells(tables, slot.base + b);
  ASSERT_NE(tables.entries[slot.base + b].cellGrid, 0u);
  std::vector<uint8_t> evict(tables.entries.size(), 0);
  evict[slot.base + o] = 1;  // B's bands and grid move down
  compactGlyphTables(tables, evict);
  EXPECT_EQ(cells(tables, slot.base + b), before);
  EXPECT_EQ(tables.entries[slot.base + o].cellGrid, 0u);

  // A baked file stores the boundary, not the grid: loading derives the same grid.
  const uint32_t one[] = {b};
  Expected<BakedGlyphs> baked =
      readBakedGlyphs(writeBakedGlyphs(bakeGlyphs(slot.font, slot.options, one, nullptr)), "B.mtglyphs");
  ASSERT_TRUE(baked.ok()) << baked.error();
  Expected<Font> again = loadFont(fonts::kDejaVuSans);
  ASSERT_TRUE(again.ok()) << again.error();
  GlyphTables loaded;
  loaded.cellGrids = true;
  FontSlot loadedSlot = addFont(loaded, std::move(*again));
  ASSERT_EQ(installBakedGlyphs(loaded, loadedSlot, *baked), 1u);
  EXPECT_EQ(cells(loaded, loadedSlot.base + b), before);
}

// Tables store grids only when asked (GlyphTables::cellGrids, set by the text system from
// TextPipelineDesc::analyticCellGrid): without, the same bands and no grid records.
TEST(CellGrid, StoredOnlyWhenAsked) {
  size_t bands[2] = {0, 0};
  for (bool grids : {false, true}) {
    Expected<Font> font = loadFont(fonts::kDejaVuSans);
    ASSERT_TRUE(font.ok()) << font.error();
    GlyphTables tables;
    tables.cellGrids = grids;
    FontSlot slot = addFont(tables, std::move(*font));
    const uint32_t b = glyphForCodepoint(slot.font, U'B');
    buildGlyphs(tables, slot, std::span(&b, 1), nullptr);
    const gpu::GpuGlyphEntry& e = tables.entries[slot.base + b];
    EXPECT_GT(e.bandCount, 0u);
    EXPECT_EQ(e.cellGrid, grids ? 1u : 0u);
    bands[grids] = tables.bands.size();
    if (!grids) {
      EXPECT_EQ(glyphCell(tables, slot.base + b, 8, 8), MT_CELL_PARTIAL);
    }
  }
  EXPECT_EQ(bands[1], bands[0] + MT_CELL_GRID / 2) << "a grid's rows, two to a GpuBand record";
}

TEST(CellGrid, EveryCellPartialWithoutArea) {
  const BoundaryCurve line{{0, 0}, {0.5f, 0.5f}, {1, 1}};
  const auto rows = classifyCells(std::span(&line, 1), {0, 0, 0, 1});  // no width
  for (uint32_t r : rows) EXPECT_EQ(r, 0u);
  const BoundaryCurve bad{{0, 0}, {NAN, 0.5f}, {1, 1}};
  for (uint32_t r : classifyCells(std::span(&bad, 1), {0, 0, 1, 1})) EXPECT_EQ(r, 0u);
}

}  // namespace
}  // namespace meshtext::test
