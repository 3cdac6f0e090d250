// libFuzzer target: SVG bytes -> parseSvg (XML, styles, transforms, paths, arcs, strokes) ->
// addDrawing (every shape through the glyph builder into glyph tables) -> fitViewBox and
// appendHudArt. The input is an SVG file as it is.
//
// Expected outcomes: an Error naming the file ("fuzz-svg:line: what"), warnings, shapes the
// builder rejects (reported as "fuzz-svg:line: ..."). Bugs (the process stops, libFuzzer keeps
// the input): a crash or sanitizer report, an error or report that does not name the file,
// tables the GPU could not read safely (glyphlet_invariants.h), non-finite placements or
// colours, a run over libFuzzer's -timeout.
//
// Work per input is bounded after parsing: drawings with more than kMaxSegments segments in
// all are not built (resolution is quadratic in the worst case). Parsing itself is not
// bounded here: an SVG that makes the importer itself run long is a finding.
#include <cmath>
#include <cstring>

#include "fuzz/fuzz_checks.h"
#include "fuzz/glyphlet_invariants.h"
#include "meshtext/reference.h"
#include "meshtext/vector.h"

namespace {

using namespace meshtext;

constexpr size_t kMaxSegments = 2000;
const char* const kName = "fuzz-svg";

using fuzz::bug;

void expectNamed(const std::string& message) { fuzz::expectNamed(message, std::string(kName) + ":"); }

// The tables as one GlyphletMesh (their glyphlet bases are absolute), and every entry's
// glyphlet range inside them.
void checkTables(const GlyphTables& t) {
  GlyphletMesh all;
  all.vertices = t.vertices;
  all.triangles = t.triangles;
  all.glyphlets = t.glyphlets;
  const std::string problem = test::glyphletProblem(all);
  if (!problem.empty()) bug(problem);
  for (const gpu::GpuGlyphEntry& e : t.entries) {
    if (size_t(e.firstGlyphlet) + e.glyphletCount > all.glyphlets.size()) bug("an entry's glyphlets past the table");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Expected<Drawing> drawing = parseSvg(text, kName);
  if (!drawing) {
    expectNamed(drawing.error());
    return 0;
  }
  for (const std::string& w : drawing->warnings) expectNamed(w);
  size_t segments = 0;
  for (const VectorShape& s : drawing->shapes) {
    for (const float c : s.color)
      if (!std::isfinite(c) || c < 0 || c > 1) bug("a colour outside [0, 1]");
    for (const Contour& c : s.outline.contours) segments += c.segments.size();
  }
  if (segments > kMaxSegments) return 0;

  GlyphTables tables;
  tables.cellGrids = tables.areaGrids = true;  // both grids of every shape
  std::vector<std::string> errors;
  const ArtSlot art = addDrawing(tables, *drawing, kName, &errors);
  for (const std::string& e : errors) expectNamed(e);
  if (art.colors.size() != drawing->shapes.size()) bug("not one entry per shape");
  checkTables(tables);

  const ArtPlacement placement = fitViewBox(art, 256, 256);
  if (!std::isfinite(placement.x) || !std::isfinite(placement.y) || !std::isfinite(placement.scale))
    bug("fitViewBox: a placement that is not finite");
  std::vector<gpu::GpuCharacter> characters;
  std::vector<gpu::GpuRun> runs;
  appendHudArt(art, placement, 1, true, 256, 256, 0.5f, 1e-4f, characters, runs);
  for (const gpu::GpuCharacter& c : characters)
    if (c.glyph < art.base || c.glyph >= art.base + art.colors.size() || c.run >= runs.size())
      bug("appendHudArt: a character outside the drawing");
  return 0;
}
