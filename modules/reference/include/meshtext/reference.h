// meshtext reference — the test oracles, built as their own library (meshtext::reference,
// not installed) for tests, tools and fuzzers: the exact winding number of an outline, glyph
// checks against it, the hand-made ')' glyph, the GPU counts a frame must produce (computed on
// the CPU by the task shader's rules), FreeType's exact-area coverage of placed outlines and the
// edge error users see between two images of text. Nothing here shares code with what it checks.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "meshtext/glyph.h"
#include "meshtext/glyph_tables.h"

namespace meshtext {

// ---- Glyph checks (reference/src/glyph_check.cpp) -------------------------------------------

// Checks glyphlets against the outline they came from: sample points, each classified exactly
// from the original outline (windingNumber, cubics included) and counted against the kept
// primitives of the glyphlets (solid triangles, curve triangles by f = u^2 - v). A point inside
// must be covered exactly once, a point outside never; covered twice is a mismatch even
// inside. Points closer to the outline than `ignoreDistance` are not counted.
struct GlyphCheckOptions {
  uint32_t samples = 1024;    // half uniform in the bounds, half within nearDistance
  double nearDistance = 0;    // font units (tools use 0.01 em)
  double ignoreDistance = 0;  // font units (tools use max(1e-4 em, the curve tolerance))
  uint32_t seed = 1;          // the samples are a deterministic function of the seed
};
struct GlyphCheck {
  uint32_t points = 0;  // points counted (not ignored)
  uint32_t mismatches = 0;
  Vec2 firstMismatch;             // font units
  int expected = 0, covered = 0;  // at firstMismatch: inside (0/1) and how often covered
};
GlyphCheck checkGlyph(const Outline& original, const GlyphletMesh& glyph, const GlyphCheckOptions& options);

// How often the kept primitives of `glyph` cover p (font units).
int coverage(const GlyphletMesh& glyph, Vec2 p);

// ---- The example of docs/DESIGN.md §1: a right parenthesis ----------------------------------
//
//        A1 A2            (units: font units, unitsPerEm 1000, y up)
//         \  \__ cU
//          \    \         outer side: two convex quadratics A2-cU-M, M-cL-B2
//     ciU   |    M        inner side: two concave quadratics B1-ciL-Mi, Mi-ciU-A1
//     Mi    |    |        caps: lines A1-A2 (top), B2-B1 (bottom)
//     ciL  /  __/ cL
//         /  /
//        B1 B2
Outline parenOutline();
// The same glyph triangulated by hand: 6 solid, 2 convex, 2 concave triangles. Its glyphlets
// come from packSingleGlyphlet (meshtext/glyph.h).
GlyphMesh parenMesh();
constexpr float kParenUnitsPerEm = 1000.0f;

// ---- Exact point-in-outline test (CPU reference for golden images and glyph checks) ---------

// Winding number of a closed outline around p (lines, quadratics and cubics evaluated exactly
// by their crossings with the ray y = p.y to the right of p).
int windingNumber(const Outline& outline, Vec2 p);
bool insideOutline(const Outline& outline, Vec2 p);

// ---- Expected GPU counts (reference/src/expected_counts.cpp) --------------------------------
//
// What pipeline statistics must find for a frame of characters: the task and mesh shaders'
// culling and packing repeated on the CPU.

// Glyphlets the frame launches when nothing is culled: the sum over characters of their
// glyph's glyphlet count (what pipeline statistics must find, at MT_MESH_WORKGROUP_SIZE
// invocations each).
uint64_t expectedGlyphlets(const GlyphTables& tables, std::span<const gpu::GpuCharacter> characters);
// Triangles the frame emits for the drawn characters (all when `drawn` is empty): what the
// clipping-primitives statistic must find when they lie inside the view.
uint64_t expectedTriangles(const GlyphTables& tables, std::span<const gpu::GpuCharacter> characters,
                           std::span<const uint8_t> drawn = {});
// Which characters the task shader draws (1) or skips (0: an empty glyph, or bounds wholly
// outside the view or the run's clip rectangle): its half-space tests repeated on the CPU,
// for the tests' expected counts (a glyph within rounding of a plane may come out otherwise).
std::vector<uint8_t> expectedDrawn(const GlyphTables& tables, std::span<const gpu::GpuCharacter> characters,
                                   std::span<const gpu::GpuRun> runs, uint32_t viewportWidth, uint32_t viewportHeight);
// Mesh workgroups the frame launches: text.task.glsl's segments (packs of one-glyphlet
// characters, one workgroup per glyphlet of the others), by the same greedy walk per task
// workgroup — what pipeline statistics must find, at MT_MESH_WORKGROUP_SIZE invocations
// each. `pack` as TextPipelineDesc::packGlyphlets; drawn[i] = 0 for a character the task
// shader culls (empty: all drawn).
uint64_t expectedMeshWorkgroups(const GlyphTables& tables, std::span<const gpu::GpuCharacter> characters,
                                bool pack = true, std::span<const uint8_t> drawn = {});

// ---- Area coverage (reference/src/area_coverage.cpp) ----------------------------------------
//
// FreeType's unhinted exact-area anti-aliasing of the UNION of placed outlines: what users
// compare small text with. Each outline is rasterized by FreeType's gray rasterizer
// (FT_Outline_Render, FT_RASTER_FLAG_AA) at `supersample` times the resolution, the sub-pixel
// coverages of all outlines summed and clamped to 1, then box-averaged per pixel. At 16x this
// is the exact pixel area of the union to within the 1/16 px strips along the boundaries of
// overlaps (joins, composite glyphs), where a single 1x render overshoots (it integrates the
// winding number and clamps it per pixel); away from overlaps it equals the 1x render.

// An affine map from font units (y up) to pixels (y down, pixel (i, j) covers [i, i+1) x [j, j+1)):
// pixel = (xx x + xy y + tx, yx x + yy y + ty).
struct Affine2 {
  double xx = 1, xy = 0, yx = 0, yy = 1, tx = 0, ty = 0;
};
// The usual placement: `pixelsPerUnit` (size px/em / unitsPerEm), the glyph origin at pixel
// (originX, originY), the glyph turned `radians` counter-clockwise as seen on screen.
Affine2 glyphPlacement(double pixelsPerUnit, double originX, double originY, double radians = 0);
Vec2 apply(const Affine2& m, Vec2 p);

struct OutlinePlacement {
  const Outline* outline = nullptr;  // font units; its fill rule is honoured
  Affine2 toPixel;
};

struct CoverageImage {
  uint32_t width = 0, height = 0;
  std::vector<float> coverage;  // 0..1, width * height, top row first
};

struct AreaCoverageOptions {
  // Sub-pixels per pixel side, 1..16. 1: the winding integral clamped per pixel, as a plain
  // FreeType render; 16: the union's area (see above).
  uint32_t supersample = 16;
  // Curves are cut into pieces that lie within this many px of their chords before FreeType
  // flattens them, since its own flattening leaves chords up to 1/16 px (conics) and 1/8 px
  // (cubics) off the curve at 1x: up to 0.06 and 0.11 of a pixel's coverage, measured on DejaVu
  // Sans and Source Sans 3. 0: FreeType's flattening alone ({1, 0} is FreeType's plain render).
  double maxChordError = 1.0 / 256;
};

// Errors name the placement, contour and segment at fault: a gap between segments, a
// non-finite map or point, a glyph too large for FreeType (32,767 points, 2^20 px).
Expected<CoverageImage> areaCoverage(std::span<const OutlinePlacement> outlines, uint32_t width, uint32_t height,
                                     const AreaCoverageOptions& options = {});

// The signed areas of an outline's contours summed (shoelace for lines, the exact Bezier area
// terms for quadratics and cubics), font units^2, positive counter-clockwise in y-up units:
// the filled area, up to sign, of an outline whose contours do not overlap.
double signedOutlineArea(const Outline& outline);

// ---- Edge error of an image of text (reference/src/edge_error.cpp) --------------------------
//
// Computed on the image users see: text of one colour on a uniform background, 8-bit encoded
// values (sRGB-encoded, composited as value = bg + coverage (fg - bg) on those values). Per
// pixel the normalised difference d = |ours - ref| / |fg - bg| is taken in the channel of
// largest contrast |fg - bg|.
//   partial pixels: reference pixels neither bg nor fg in that channel;
//   edge set: the partial pixels and their 8 neighbours (inside the image);
//   maeEdge = sum of d over the edge set / the number of PARTIAL pixels;
//   p99, max: the 99th percentile (nearest rank: the ceil(0.99 n)-th smallest) and the maximum
//             of d over the edge set (0 for an empty set);
//   inkRatio = sum of our ink / sum of the reference's ink over the whole image, ink =
//             |value - bg| / |fg - bg|.

struct ImageView8 {
  std::span<const uint8_t> pixels;  // width * height * channels, top row first
  uint32_t width = 0, height = 0;
  uint32_t channels = 1;  // 1 (luminance) or 4 (RGBA)
};

struct TextColors {
  std::array<uint8_t, 4> fg{0, 0, 0, 255};        // a fully covered pixel, as stored (RGBA or [0])
  std::array<uint8_t, 4> bg{255, 255, 255, 255};  // the background, as stored
};

struct EdgeError {
  double maeEdge = 0, p99 = 0, max = 0, inkRatio = 0;
  uint32_t partialPixels = 0, edgePixels = 0;  // edgePixels: the size of the edge set
};

// Errors: sizes or channel counts that differ, fg = bg, a reference without ink.
Expected<EdgeError> edgeError(const ImageView8& ours, const ImageView8& reference, const TextColors& colors);

// Coverage composited over the background in encoded values: round(bg + c (fg - bg)) per
// channel (`channels` 1 or 4, alpha included).
std::vector<uint8_t> compositeCoverage(const CoverageImage& coverage, const TextColors& colors, uint32_t channels);

// The line tools print: "mae_edge=0.xxxx p99=0.xxxx max=0.xxxx ink_ratio=x.xxxx edge_pixels=N".
std::string formatEdgeError(const EdgeError& e);

// ---- Comparison with FreeType (reference/src/freetype_compare.cpp) --------------------------

// A run of one font as a renderer drew it: glyph glyphIds[i] at characters[i].pen (em, y up),
// `sizePx` px/em, the run origin at pixel (originX, originY) (y down), as hudRun places it.
struct RunPlacement {
  const Font* font = nullptr;
  std::span<const uint32_t> glyphIds;             // the font's glyph id of each character
  std::span<const gpu::GpuCharacter> characters;  // only .pen is read
  double sizePx = 0, originX = 0, originY = 0;
};

// The placements of a run's glyphs for areaCoverage; `outlines` receives the glyph outlines
// (loaded unhinted) that the placements point into. Errors name the glyph FreeType cannot load.
Expected<std::vector<OutlinePlacement>> placeRun(const RunPlacement& run, std::vector<Outline>& outlines,
                                                 double radians = 0);

// The colours of text drawn in `srgb` (sRGB-encoded RGBA, straight alpha, 0..1) over an
// opaque `background` (sRGB-encoded RGB), as stored in 8 bits: fg is a fully covered pixel,
// bg + alpha (fg - bg) in encoded values.
TextColors textColors(const float srgb[4], const float background[3]);

// FreeType's coverage of `run` (areaCoverage at 16x), composited like `ours` (RGBA8, colours
// `colors`), written to `referencePng`, and the edge error of `ours` against it.
Expected<EdgeError> compareWithFreetype(const RunPlacement& run, const ImageRGBA8& ours, const TextColors& colors,
                                        const std::string& referencePng);

}  // namespace meshtext
