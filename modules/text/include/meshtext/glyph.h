// meshtext glyphs — outlines, fonts (FreeType), cubics to quadratics, glyph meshes and
// glyphlets: everything that turns a glyph outline into what the GPU glyph tables hold.
//
// Coordinate spaces: outlines, GlyphMesh vertices and glyphlet vertices are in font units
// (y up, as in the font), unhinted; scale lives in the run transform (docs/DESIGN.md §4).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "meshtext/engine.h"
#include "meshtext/gpu_types.h"

namespace meshtext {

// ---- Outlines (font units) ------------------------------------------------------------------

struct Vec2 {
  double x = 0, y = 0;
};

// One piece of a closed contour. p[0] is the start, the end is p[1] (line), p[2] (quadratic,
// control p[1]) or p[3] (cubic, controls p[1], p[2]); each segment starts where the previous
// one ends and the last ends where the first starts.
struct Segment {
  enum Kind : uint8_t { Line, Quadratic, Cubic };
  Kind kind = Line;
  Vec2 p[4];
  // The points the kind uses, p[0] to p[pointCount() - 1]; the others mean nothing (an
  // importer may leave anything there).
  int pointCount() const { return kind == Line ? 2 : kind == Quadratic ? 3 : 4; }
  Vec2 end() const { return p[pointCount() - 1]; }
};

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double length(Vec2 a) { return std::sqrt(dot(a, a)); }
// (1 - t) a + t b: exactly a at t = 0 and exactly b at t = 1 (a + t (b - a) is not, at t = 1).
inline Vec2 lerp(Vec2 a, Vec2 b, double t) { return {(1 - t) * a.x + t * b.x, (1 - t) * a.y + t * b.y}; }
inline Vec2 perp(Vec2 a) { return {-a.y, a.x}; }

// The point at parameter t in [0, 1] of a line, quadratic or cubic (de Casteljau).
Vec2 segmentAt(const Segment& s, double t);

struct Contour {
  std::vector<Segment> segments;
};

// NonZero and EvenOdd as TrueType, CFF and SVG define them; Positive fills where the winding
// number is above 0 (an outline minus reversed contours: a difference of two resolved regions);
// AtLeastTwo where it is 2 or more (two resolved regions overlaid: their intersection).
enum class FillRule : uint8_t { NonZero, EvenOdd, Positive, AtLeastTwo };

struct Outline {
  std::vector<Contour> contours;
  FillRule fill = FillRule::NonZero;
};

// ---- Glyph meshes (docs/DESIGN.md §1) -------------------------------------------------------

enum class TriangleType : uint8_t {
  Solid = MT_TRI_SOLID,
  Convex = MT_TRI_CONVEX,    // curve triangle (a, c, b): keeps f = u^2 - v <= 0
  Concave = MT_TRI_CONCAVE,  // curve triangle (a, c, b): keeps f >= 0
};

struct MeshTriangle {
  uint32_t v[3];  // vertex indices; curve triangles in (a, c, b) order
  TriangleType type;
};

// A piece of the resolved boundary, fill on its left: a quadratic (a, c, b), or a line with c
// its midpoint. Font units, as the GPU sees them (analytic anti-aliasing reads these).
struct BoundaryCurve {
  gpu::vec2 a, c, b;
};

// Shared vertices: a vertex used by solid and curve triangles is stored once.
struct GlyphMesh {
  std::vector<gpu::vec2> vertices;  // font units
  std::vector<MeshTriangle> triangles;
  // The fill region's boundary after resolution (before curve splitting): non-crossing
  // pieces whose signed area integral is the glyph's exact coverage (docs/DESIGN.md §1).
  std::vector<BoundaryCurve> boundary;
};

// A glyph's glyphlets in GPU form: vertex and triangle arrays with glyphlet ranges into them
// (vertexBase/triangleBase relative to this glyph's arrays).
struct GlyphletMesh {
  std::vector<gpu::vec2> vertices;
  std::vector<uint32_t> triangles;  // gpu::packTriangle words, local indices
  std::vector<gpu::GpuGlyphlet> glyphlets;
  std::vector<BoundaryCurve> boundary;  // GlyphMesh::boundary
  // The area grid of soft shadows (cellAreas of meshtext/glyph_tables.h over glyphBounds), when
  // made with the mesh (by the text system's glyph worker, off the frame's thread); empty:
  // appendGlyphData makes it where the tables ask for one.
  std::vector<uint32_t> areaGrid;
};

// Packs a mesh that already fits one glyphlet (<= 64 vertices, <= 124 triangles). Returns an
// Error naming the counts otherwise.
Expected<GlyphletMesh> packSingleGlyphlet(const GlyphMesh& mesh);

// ---- Fonts (glyph/font.cpp, FreeType) -------------------------------------------------------

struct FontFace;  // FreeType library + face + the font bytes (font.cpp); opaque

struct FontOptions {
  uint32_t faceIndex = 0;  // face in a .ttc/.otc collection
  // Variable fonts: empty = default instance; a named instance ("Bold", "SemiBold Italic");
  // or axis values in design units, "wght=700,opsz=32" (axes not named keep their default).
  std::string instance;
  // Colour glyphs (COLRv0 + CPAL): the CPAL palette their layers take colours from; a palette
  // the font lacks is reported (ColorGlyphs::warnings) and palette 0 used.
  uint32_t palette = 0;
};

// A loaded face. Copies share one FreeType face, which is not thread-safe: use a Font and its
// copies from one thread at a time (load the font once per thread to build in parallel).
struct Font {
  std::shared_ptr<FontFace> face;  // shared: copies of a Font use the same FreeType face
  std::string name;                // the file path, or the name given for memory fonts
  uint32_t unitsPerEm = 0;         // font units per em
  uint32_t glyphCount = 0;
  bool cubic = false;     // CFF/CFF2 outlines (cubics); else TrueType (quadratics)
  bool variable = false;  // has variation axes (then outlines come unrounded, see font.cpp)
};

// A whole file's bytes; an Error "path: cannot open the <what> (reason)", "... is empty".
Expected<std::vector<uint8_t>> readFileBytes(const std::string& path, const std::string& what);

// Errors name the file and what failed (not found, not a font, no such face / instance).
Expected<Font> loadFont(const std::string& path, const FontOptions& options = {});
// The bytes are kept alive by the Font. `name` is used in error messages.
Expected<Font> loadFontFromMemory(std::vector<uint8_t> bytes, const FontOptions& options = {},
                                  const std::string& name = "<memory>");

// The glyph id of a Unicode code point through the font's character map; 0 (.notdef) where
// the font has none.
uint32_t glyphForCodepoint(const Font& font, char32_t codepoint);

// The font file's bytes (kept by the Font for its whole life), e.g. for HarfBuzz.
std::span<const uint8_t> fontBytes(const Font& font);

// What tells one font from another (baked glyph files, meshtext/baked_glyphs.h): the face's
// family and style names, the file's size and FNV-1a 64 hash of its bytes, the face index, and
// a variable font's design coordinates (FreeType's 16.16 fixed values, one per axis; empty
// for a static font).
struct FontIdentity {
  std::string family, style;
  uint64_t fileSize = 0, fileHash = 0;
  uint32_t faceIndex = 0;
  std::vector<int32_t> coordinates;
};
FontIdentity fontIdentity(const Font& font);
// FNV-1a, 64 bits (Fowler, Noll, Vo): the offset basis 14695981039346656037, the prime
// 1099511628211; `hash` continues an earlier call.
uint64_t fnv1a64(std::span<const uint8_t> bytes, uint64_t hash = 14695981039346656037ull);

// The same font (face, instance) with a FreeType face of its own over the same bytes (not
// copied; the first Font's bytes live as long as either): one per thread that builds glyphs.
// Opened on the calling thread; errors are loadFont's.
Expected<Font> reopenFont(const Font& font);

// Unhinted metrics in font units (y up): advance, bearings from the glyph origin, exact bounds
// of the outline (curve extrema, FT_Outline_Get_BBox). Empty glyphs have zero bounds.
struct GlyphMetrics {
  double advance = 0;
  double bearingX = 0, bearingY = 0;  // left side bearing, top side bearing (= yMax)
  double xMin = 0, yMin = 0, xMax = 0, yMax = 0;
};

struct GlyphOutline {
  Outline outline;  // lines, quadratics (TrueType) or cubics (CFF), font units
  GlyphMetrics metrics;
};

// Glyph `glyphId` (< font.glyphCount) unhinted, unscaled. A glyph without contours (space)
// gives an empty outline; a glyph FreeType cannot load gives an Error naming font and glyph.
Expected<GlyphOutline> loadGlyphOutline(const Font& font, uint32_t glyphId);

// ---- Colour glyphs (glyph/color.cpp, OpenType COLR version 0 + CPAL) -----------------------
//
// A base glyph with COLR layers is drawn as its layers in order, each an ordinary glyph of the
// font filled with a palette colour, or with the text's colour for palette index 0xFFFF. Read
// through HarfBuzz (hb_ot_color_glyph_get_layers, hb_ot_color_palette_get_colors), checked
// here: a layer naming a glyph past the font's glyph count or a colour past the palette makes
// its base glyph an ordinary (outline) glyph, with a warning naming base glyph, layer and
// value. Not drawn in colour (one warning per font each, the glyphs keep their outlines, or
// .notdef where they have none): COLR version 1 paint graphs (their version 0 records are
// used), bitmap colour glyphs (CBDT, sbix) and SVG glyphs.

inline constexpr uint16_t kForegroundColor = 0xFFFF;  // CPAL index meaning "the text's colour"

struct ColorLayer {
  uint32_t glyph = 0;       // glyph id in the same font
  uint16_t colorIndex = 0;  // into ColorGlyphs::palette, or kForegroundColor
};

struct ColorGlyphs {
  // Per glyph id, its layers layers[layerStart[g], layerStart[g + 1]); empty when the font has
  // no usable colour glyphs.
  std::vector<uint32_t> layerStart;
  std::vector<ColorLayer> layers;
  std::vector<std::array<float, 4>> palette;  // the chosen palette: sRGB, straight alpha, 0..1
  uint32_t paletteIndex = 0;                  // the palette used
  std::vector<std::string> warnings;          // what could not be drawn in colour, and why
  std::span<const ColorLayer> layersOf(uint32_t glyph) const {
    if (glyph + 1 >= layerStart.size()) return {};
    return std::span(layers).subspan(layerStart[glyph], layerStart[glyph + 1] - layerStart[glyph]);
  }
  bool any() const { return !layers.empty(); }
};

// The font's COLRv0 colour glyphs in palette `paletteIndex` (FontOptions::palette by default).
// Never fails: problems are warnings, the glyphs concerned keep their outlines.
ColorGlyphs readColorGlyphs(const Font& font);

// ---- Cubics to quadratics (glyph/outline.cpp) -----------------------------------------------

// The curve tolerance is tied to the largest size text is drawn at: an error of at most
// maxErrorPixels px at maxPixelsPerEm px/em (default 1/16 px at 1000 px/em = 1/16000 em). A
// boundary moved by d px changes a pixel's coverage by up to d: against FreeType's exact area of
// Source Sans 3 at 1000 px, 1/8 px left a p99 edge error of 7%, 1/16 px leaves 3.1% for 12%
// more glyph bytes than 1/8 (tests/gpu/test_analytic.cpp, docs/DESIGN.md §7).
struct CurveTolerance {
  double maxPixelsPerEm = 1000;
  double maxErrorPixels = 1.0 / 16;
};
// The tolerance in font units for a font of `unitsPerEm`.
double curveToleranceUnits(double unitsPerEm, const CurveTolerance& tolerance = {});

// Replaces every cubic by quadratics within `tolerance` font units, keeping end points and
// end tangents (cubics are first cut at their inflections; the fewest equal pieces that fit
// are used; outline.cpp says how the error is bounded). Lines and quadratics are copied.
Outline cubicsToQuadratics(const Outline& outline, double tolerance);

// ---- Glyph meshes from outlines (glyph/pieces, resolve, split, triangulate, mesh) -----------

struct MeshOptions {
  // Font units. Cubics are approximated within it; curve pieces whose triangles still overlap
  // after splitting become lines once within tolerance / 8 of their chord (glyph/split.cpp). Set
  // it from the font: curveToleranceUnits(unitsPerEm).
  double tolerance = 0.125;
  int maxSplitRounds = 24;  // bound on the t = 1/2 splitting of overlapping curve triangles
};

// Counts of what was built, for tools and tests.
struct MeshStats {
  uint32_t resolvedPieces = 0;  // boundary pieces kept by fill-region resolution
  uint32_t intersections = 0;   // points where resolution split a segment (crossings, touches)
  uint32_t splitRounds = 0;     // rounds of t = 1/2 splitting that were needed
};

// The glyph's fill region as a partition: solid triangles of a CDT plus convex and concave
// curve triangles (docs/DESIGN.md §1). The outline's fill rule is used; cubics are converted with
// options.tolerance. An outline that cannot be resolved gives an Error (never a wrong mesh).
Expected<GlyphMesh> buildGlyphMesh(const Outline& outline, const MeshOptions& options = {}, MeshStats* stats = nullptr);

// True when this build has the glyph builder (CMake option MESHTEXT_GLYPH_BUILDER, ON by
// default). Without it buildGlyphMesh, and so every glyph, drawing shape, join variant and
// effect ring made from outlines, is an Error: only baked glyphs (meshtext/baked_glyphs.h) draw.
bool hasGlyphBuilder();

// Area a mesh covers, by the partition (font units squared): solid triangles in full, the
// kept part of convex curve triangles 2/3 of the triangle, of concave ones 1/3.
double meshArea(const GlyphMesh& mesh);
// Signed area enclosed by an outline (Green's theorem with exact quadratic/cubic terms),
// positive for counter-clockwise contours. Font units squared.
double outlineArea(const Outline& outline);

// ---- Glyphlets (glyph/glyphlets.cpp) --------------------------------------------------------

// Splits a mesh into glyphlets of <= MT_GLYPHLET_MAX_VERTICES vertices and
// <= MT_GLYPHLET_MAX_TRIANGLES triangles, growing each over triangle adjacency (breadth first
// across shared edges) so neighbouring triangles stay together. Triangle words:
// gpu::packTriangle(local a, c, b, type), paint index 0 (bits 26-31, meshtext/gpu_types.h).
GlyphletMesh buildGlyphlets(const GlyphMesh& mesh);

// ---- Emboldening and stem darkening (glyph/embolden.cpp, docs/DESIGN.md §1) -------------------

// The outline `strengthX` font units wider and `strengthY` higher, as FreeType documents
// FT_Outline_EmboldenXY: every on-curve and control point moved outward along the bisector of
// its two edges' normals, so that each edge moves out by strength / 2 (x and y of the shift
// scaled separately). The fill side comes from the outline's orientation (the sign of
// outlineArea); negative strengths thin. The number and kinds of segments stay the same, so
// sharp corners and close contours can overlap afterwards: buildGlyphMesh resolves that. Sharp
// corners are limited (embolden.cpp); an outline of zero area or a non-finite strength is
// returned unchanged.
Outline emboldenOutline(const Outline& outline, double strengthX, double strengthY);

// FreeType's stem darkening curve (the CFF driver's `darkening-parameters`, ftdriver.h): four
// control points (stem width, darkening amount), both in 1/1000 px; FreeType's defaults.
struct DarkeningCurve {
  std::array<std::array<double, 2>, 4> points{{{500, 400}, {1000, 275}, {1667, 275}, {2333, 0}}};
};
// The darkening amount in pixels of a stem `stemWidthPx` px wide: piecewise linear through the
// curve's points, constant before the first and after the last. The amount is what the stem
// grows by (half on each side): emboldenOutline's strength.
double darkeningAmountPx(double stemWidthPx, const DarkeningCurve& curve = {});
// The darkening amount in font units for a font whose stems are `stemWidthUnits` wide, drawn
// at `pixelsPerEm`: darkeningAmountPx of the stem in pixels, back in font units. 0 for sizes or
// units per em that are not above 0.
double stemDarkeningAmount(double stemWidthUnits, double unitsPerEm, double pixelsPerEm,
                           const DarkeningCurve& curve = {});

// A font's stem width, the input of the darkening curve. FreeType's CFF driver uses the Private
// DICT's StdVW, which its API does not give for CFF (FT_Get_PS_Font_Private: Type 1 only), so
// for every font it is measured from the outline: the leftmost filled span at half the height
// of 'l', else of 'I'; a font with neither gets kDefaultStemEm em.
inline constexpr double kDefaultStemEm = 0.08;  // a regular weight's vertical stem, em
struct StemWidth {
  double units = 0;  // font units
  enum Source : uint8_t { LowercaseL, CapitalI, Default } source = Default;
};
StemWidth fontStemWidth(const Font& font);

// ---- One glyph of a font, all stages (glyph/mesh.cpp) ---------------------------------------

struct Glyph {
  GlyphMetrics metrics;    // font units
  GlyphMesh mesh;          // font units
  GlyphletMesh glyphlets;  // what goes into the GPU glyph tables
};
// loadGlyphOutline, buildGlyphMesh with the font's tolerance (curveToleranceUnits), and
// buildGlyphlets. Errors name the font and the glyph.
Expected<Glyph> buildGlyph(const Font& font, uint32_t glyphId, const CurveTolerance& tolerance = {},
                           MeshStats* stats = nullptr);

}  // namespace meshtext
