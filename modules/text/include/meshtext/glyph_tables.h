// meshtext glyph tables on the CPU — the four GPU tables of docs/DESIGN.md §3 as typed arrays
// of the structs in meshtext/gpu_types.h, fonts appended to them, and glyphs built on first use.
// They become bytes only when uploaded (meshtext/renderer.h, syncGlyphTables).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "meshtext/glyph.h"

namespace meshtext {

// ---- GPU glyph tables (gpu/glyph_tables.cpp, docs/DESIGN.md §3) -----------------------------

// Append-only: adding a font or a glyph never changes elements already there, so an upload
// only copies the elements past a previous GlyphTablesSize. The one exception, entries of
// glyphs built on first use, are rewritten in place and tracked as a dirty range.
struct GlyphTables {
  std::vector<gpu::GpuGlyphEntry> entries;  // per global glyph index
  std::vector<gpu::GpuGlyphlet> glyphlets;  // absolute vertex / triangle bases
  std::vector<gpu::vec2> vertices;          // glyph-local font units
  std::vector<uint32_t> triangles;          // triangle words (gpu::packTriangle)
  std::vector<gpu::GpuBand> bands;          // analytic anti-aliasing: per glyph, its bands
  std::vector<gpu::GpuCurve> curves;        // the bands' boundary curves, glyph-local font units
  // Whether appendGlyphData stores each glyph's cell grid (classifyCells below), which only
  // pipelines with TextPipelineDesc::analyticCellGrid read: the text system sets it from its
  // pipeline. Off, an entry has no grid and every pixel of its quad walks its band.
  bool cellGrids = false;
  // Whether appendGlyphData stores each glyph's area grid (cellAreas below), which soft shadows
  // read on pipelines with TextPipelineDesc::blurAreaGrid: the text system sets it from its
  // pipeline. Off, a blurred pixel walks its glyph's curves.
  bool areaGrids = false;
  // Paint servers of vector art (gradients, docs/DESIGN.md §3 "Paints"): GpuRun::paint indexes
  // `paints` (index 0 is a placeholder, so 0 means the run's flat colour); each names its
  // stops in `paintStops`. Append-only; never dropped by compaction.
  std::vector<gpu::GpuPaint> paints;
  std::vector<gpu::GpuPaintStop> paintStops;
  // Entries rewritten in place since the last GPU sync, [dirtyBegin, dirtyEnd) in entries;
  // the other tables only ever grow, but for compactGlyphTables.
  size_t dirtyBegin = SIZE_MAX, dirtyEnd = 0;
  // Bumped by compactGlyphTables: the GPU copy is then uploaded whole, into new buffers.
  uint64_t generation = 0;
};

// Sizes in bytes of the tables at some moment (what the GPU already has).
struct GlyphTablesSize {
  size_t entries = 0, glyphlets = 0, vertices = 0, triangles = 0, bands = 0, curves = 0, paints = 0, paintStops = 0;
};
GlyphTablesSize glyphTablesSize(const GlyphTables& tables);

struct ByteRange {
  size_t offset = 0, size = 0;  // bytes
};
// What is new in each table since `since` (offset = since's size, size = what was added).
struct GlyphTablesUpload {
  ByteRange entries, glyphlets, vertices, triangles, bands, curves, paints, paintStops;
};
GlyphTablesUpload newSince(const GlyphTables& tables, const GlyphTablesSize& since);

// The bytes of glyph data entry `globalIndex` points at (glyphlets, vertices, triangles,
// bands, curves; not the entry itself).
size_t glyphDataBytes(const GlyphTables& tables, uint32_t globalIndex);
// Drops the glyph data of the entries with evict[i] set (evict.size() == entries.size()): their
// entries become empty (glyphletCount and bandCount 0, invUnitsPerEm kept) and everything the
// others point at is copied, in entry order, into tables holding nothing else; entries keep
// their global indices. Bumps `generation` and marks every entry dirty. Returns the bytes freed.
size_t compactGlyphTables(GlyphTables& tables, std::span<const uint8_t> evict);

// Appends a paint and its stops (at least 2, offsets non-decreasing; firstStop and stopCount
// are set here) and returns its index for GpuRun::paint (never 0).
uint32_t appendPaint(GlyphTables& tables, gpu::GpuPaint paint, std::span<const gpu::GpuPaintStop> stops);

// The bounds of a glyph's vertices (xMin, yMin, xMax, yMax; they contain its curves): the
// entry's bounds, which the task shader culls by and the grids are laid over. Zero when empty.
gpu::vec4 glyphBounds(const GlyphletMesh& glyph);
// Appends one glyph's glyphlets, vertices and triangles, and its boundary in bands (not its
// entry), and returns the entry that points at them; setGlyphEntry writes it in place (marking it dirty for the GPU).
gpu::GpuGlyphEntry appendGlyphData(GlyphTables& tables, const GlyphletMesh& glyph, double unitsPerEm);
void setGlyphEntry(GlyphTables& tables, uint32_t globalIndex, const gpu::GpuGlyphEntry& entry);
// Appends one font: glyphs[id] is glyph id's glyphlets (missing ids past glyphs.size(), up to
// glyphCount, and glyphs without glyphlets are empty entries). Returns the font base: global
// glyph index = base + glyph id.
uint32_t appendFont(GlyphTables& tables, std::span<const GlyphletMesh> glyphs, uint32_t glyphCount, double unitsPerEm);

// ---- Cells wholly inside or outside (gpu/cell_grid.cpp, docs/DESIGN.md §1) -----------------

// The MT_CELL_GRID rows of a glyph's cell grid over `bounds` (cell i of a row at bits 2i):
// MT_CELL_PARTIAL where some curve's control box meets the cell (widened by 1/1000 of a cell),
// else MT_CELL_FULL or MT_CELL_EMPTY by the boundary's winding number at the cell's centre
// (above 0: full). Every cell partial where the bounds are empty or a coordinate not finite.
// appendGlyphData stores it after the glyph's bands (GpuGlyphEntry::cellGrid) unless every cell
// is partial.
std::array<uint32_t, MT_CELL_GRID> classifyCells(std::span<const BoundaryCurve> boundary, gpu::vec4 bounds);
// The GpuBand records an entry's cell grid takes after its bands (MT_CELL_GRID / 2, or 0).
inline uint32_t cellGridBands(const gpu::GpuGlyphEntry& e) {
  return (e.grids & MT_GRID_CELLS) != 0 ? MT_CELL_GRID / 2 : 0;
}
// The GpuBand records all of an entry's grids take after its bands (cells, then areas).
inline uint32_t gridBands(const gpu::GpuGlyphEntry& e) {
  return cellGridBands(e) + ((e.grids & MT_GRID_AREAS) != 0 ? MT_AREA_GRID_BANDS : 0);
}
// The area grid of soft shadows (docs/DESIGN.md §2 "Soft shadow"): the share of each of the
// MT_CELL_GRID x MT_CELL_GRID cells over `bounds` that the boundary's fill covers (the box
// integral's closed form per cell, in double), rounded to a byte (255 = full) and packed as
// MT_GRID_AREAS says (cell i of row j in byte i % 4 of word 4j + i / 4). Every cell 0 where
// the bounds are empty or a coordinate not finite. appendGlyphData stores it after the cell
// grid when the tables ask for it (GlyphTables::areaGrids).
inline constexpr size_t kAreaGridWords = MT_CELL_GRID * MT_CELL_GRID / 4;
std::array<uint32_t, kAreaGridWords> cellAreas(std::span<const BoundaryCurve> boundary, gpu::vec4 bounds);
// Cell (i, j)'s byte of entry `globalIndex`'s area grid as the tables hold it; UINT32_MAX for
// an entry without one.
uint32_t glyphCellArea(const GlyphTables& tables, uint32_t globalIndex, uint32_t i, uint32_t j);
// Cell (i, j) (column, row from bounds.x, bounds.y) of entry `globalIndex` as the tables hold
// it; MT_CELL_PARTIAL for an entry without a grid.
uint32_t glyphCell(const GlyphTables& tables, uint32_t globalIndex, uint32_t i, uint32_t j);

// ---- Glyphs built on first use (gpu/glyph_cache.cpp) ----------------------------------------

// One font in the glyph tables: its entries are appended at once, empty; glyphs are built
// when first asked for and their entries rewritten then.
struct FontSlot {
  Font font;
  uint32_t base = 0;  // global glyph index of the font's glyph 0
  // Per glyph id: 0 not built, 1 built, 2 failed (shows .notdef), 3 not built and waiting for
  // a frame's glyph budget (the text system's; built like 0).
  std::vector<uint8_t> state;
  MeshOptions options;  // tolerance from the font's units per em
  // Stem darkening: every glyph of this slot is emboldened by this many font units before it is
  // built (emboldenOutline, x and y alike); 0: the font's own outlines.
  double darken = 0;
};
FontSlot addFont(GlyphTables& tables, Font font);

// ---- Darkened glyphs (gpu/glyph_cache.cpp, docs/DESIGN.md §2 "Stem darkening") ---------------

// Darkened glyphs are separate entries per font and whole pixel size: the size a slot is built
// for is `pixelsPerEm` rounded to the nearest whole pixel (at least 1), or 0 where the font's
// stems (`stemWidthUnits`, fontStemWidth) are wide enough at that size to get no darkening
// (darkeningAmountPx 0, FreeType's curve past 2.333 px), so no darkened slot is needed.
uint32_t darkeningPpem(double pixelsPerEm, double stemWidthUnits, double unitsPerEm);
// A slot of `font`'s glyphs darkened for `ppem` (> 0) pixels per em: its entries appended empty
// (glyphs built on first use, like addFont's), darken = stemDarkeningAmount at that size.
FontSlot addDarkenedFont(GlyphTables& tables, const FontSlot& font, double stemWidthUnits, uint32_t ppem);

struct GlyphBuildError {
  uint32_t glyphId;
  std::string message;  // names the font and the glyph
};
// One glyph of a slot built (loaded, darkened, resolved, split) without touching the tables:
// pure, so any thread may call it with a Font of its own (reopenFont). Errors name the glyph.
Expected<GlyphletMesh> buildSlotGlyph(const Font& font, const MeshOptions& options, double darken, uint32_t id);
// Puts a glyph built by buildSlotGlyph into the tables (its entry rewritten, state 1), or, for
// an error, the font's .notdef in its place (state 2, reported in `errors`, may be null;
// without the glyph builder, hasGlyphBuilder, nothing: its entry stays empty).
// Nothing happens to a glyph built or failed meanwhile. True when the glyph went in.
bool installGlyph(GlyphTables& tables, FontSlot& slot, uint32_t id, const Expected<GlyphletMesh>& glyph,
                  std::vector<GlyphBuildError>* errors);
// Builds the listed glyphs not built yet (state 0 or 3). A glyph that cannot be loaded or resolved shows
// the font's .notdef (glyph 0) instead, and is reported once in `errors` (may be null).
// Returns how many glyphs were built by this call.
uint32_t buildGlyphs(GlyphTables& tables, FontSlot& slot, std::span<const uint32_t> glyphIds,
                     std::vector<GlyphBuildError>* errors);

// ---- Glyphs that overlap in a run (gpu/joins.cpp, docs/DESIGN.md §1 "Overlapping glyphs") --

// Analytic anti-aliasing sums, at a pixel, the coverage of the run's glyphs that reach it
// (MT_ANALYTIC_NEIGHBOURS): the area of their union where they do not overlap, but an overlap
// (an Arabic join, a Devanagari headline, a script font's connection) is counted twice. A join
// variant of a character's glyph is that glyph minus the glyphs of the next
// MT_ANALYTIC_NEIGHBOURS characters of its run that overlap it, at their offsets: the variants
// of a run are disjoint and together fill the union, so their sum is its exact area. A variant
// is an entry of its own, appended to the tables like a glyph (triangles for the MSAA paths,
// bands for the analytic one), and cached by the glyphs and their offsets.
struct JoinVariants {
  // Key: the glyph, then each overlapping neighbour's glyph and offset (float bits); value:
  // the variant's global index, or the glyph itself where the ink does not overlap.
  std::unordered_map<std::string, uint32_t> byKey;
  uint32_t built = 0;   // variants made
  uint32_t failed = 0;  // differences that could not be resolved (the plain glyph is kept)
  // Entries of variants evicted from the tables (the text system's glyph-table budget), given
  // to the next variants made before the entry table grows.
  std::vector<uint32_t> freeEntries;
  std::string key;  // scratch
};

// The glyph's resolved boundary as the tables hold it (each curve once, glyph-local font units).
void glyphBoundary(const GlyphTables& tables, uint32_t globalIndex, std::vector<BoundaryCurve>& out);

// A glyph placed in another glyph's local units: point = offset + scale * local.
struct GlyphOperand {
  uint32_t glyph = 0;  // global glyph index (built)
  gpu::vec2 offset{0, 0};
  float scale = 1;
};
// `glyph` minus the operands at their placements: the resolved boundary of the glyph plus each
// operand's reversed, filled where the winding number is above 0 (FillRule::Positive), built
// like any glyph. `overlapped` false where the operands' ink does not reach the glyph's (its
// resolved area did not change). Join variants and outline rings (text effects) are made so.
Expected<GlyphletMesh> glyphDifference(const GlyphTables& tables, uint32_t glyph, std::span<const GlyphOperand> minus,
                                       bool& overlapped);

// For `characters`, all of one run and in the run's order (pens in em of the run's space), the
// glyph of each character that overlaps a glyph of the next MT_ANALYTIC_NEIGHBOURS characters is
// replaced by its join variant (built on first use; the glyphs must be built). Returns the
// number of characters changed.
uint32_t applyJoinVariants(GlyphTables& tables, JoinVariants& variants, std::span<gpu::GpuCharacter> characters);

}  // namespace meshtext
