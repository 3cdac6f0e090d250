// meshtext vector art — SVG import (vector/svg_import.cpp), elliptical arcs (vector/arc.cpp),
// strokes (vector/stroke.cpp), drawings in the glyph tables and the VectorArt components
// (vector/drawing.cpp, system/text_system.cpp).
//
// A drawing is a list of shapes in document order; each fill or stroke of an SVG element is
// one shape: a closed Outline built by the glyph builder (cubics to quadratics, fill-region
// resolution with the shape's fill rule, CDT, glyphlets) into glyph tables entries of its own,
// with one flat colour. In the text system every shape is one character of one run of its own
// (the run carries the shape's colour and its own depth slice), so shapes blend in document
// order inside the frame's single text draw (docs/DESIGN.md §2: the depth slice of a run lets its
// first write win; one run per shape keeps different shapes from merging).
//
// Coordinate spaces: a Drawing's outlines are in the user units of the SVG's root (the
// viewBox space: every transform applied), y down as in SVG. Glyph-table vertices are the same
// units with y negated (y up, like font units), unitsPerEm 1.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "meshtext/glyph.h"
#include "meshtext/glyph_tables.h"
#include "meshtext/text_system.h"

namespace meshtext {

// ---- Paths and strokes (vector/stroke.cpp, vector/arc.cpp) ----------------------------------

// One subpath of an SVG path: segments as in Segment (lines, quadratics, cubics), each starting
// where the previous one ends. `start` is where it begins (a subpath may have no segments:
// "M x y" alone, which round and square caps still draw). Closed: ends with a join back to
// the start ("Z"); the closing line, if any, is among the segments.
struct Subpath {
  Vec2 start;
  std::vector<Segment> segments;
  bool closed = false;
};
using Path = std::vector<Subpath>;

// MiterClip: SVG 2 §13.5.4, a miter over the limit cut at miterlimit * width / 2 from the vertex
// (Miter bevels it).
enum class LineJoin : uint8_t { Miter, Round, Bevel, MiterClip };
enum class LineCap : uint8_t { Butt, Round, Square };

struct StrokeStyle {
  double width = 1;  // user units
  LineJoin join = LineJoin::Miter;
  LineCap cap = LineCap::Butt;
  double miterLimit = 4;  // SVG: miter length / stroke width above which a miter is bevelled
};

// Appends the elliptical arc from `from` to `to` (SVG path "A", endpoint parameterization) as
// quadratics within `tolerance` (user units), per SVG 1.1 implementation notes F.6.5 (endpoint
// to centre conversion) and F.6.6 (out-of-range radii scaled up; a zero radius gives a line).
// Each quadratic spans at most 45 degrees of the ellipse's parameter.
void appendArc(std::vector<Segment>& out, Vec2 from, double rx, double ry, double xAxisRotationDegrees, bool largeArc,
               bool sweep, Vec2 to, double tolerance);

// The filled outline of a stroke (SVG 1.1 §11.4, "stroke shape"): per segment the region swept
// by the normal line of half the width on each side, joins at inner vertices (and the start of
// closed subpaths), caps at the ends of open ones, each as a closed counter-clockwise contour of
// lines and quadratics; their union is the fill of the result under the nonzero rule (the
// builder's fill-region resolution merges the overlaps). Offsets of quadratics are not
// quadratics: each is approximated by quadratics with the same end points and end tangents,
// halving the source curve until the approximation is within `tolerance` (user units) of the
// true offset at every checked parameter. Round joins and caps are circular arcs of quadratics
// of at most 45 degrees. Cubics in `path` are converted first (cubicsToQuadratics).
Outline strokePath(const Path& path, const StrokeStyle& style, double tolerance);

// ---- Gradients (vector/paint.cpp) -----------------------------------------------------------

// A linear or radial gradient (SVG 1.1 §13.2, SVG 2 §14.4: fr) resolved for one shape: units,
// transforms and href inheritance applied, so every coordinate is in the gradient's own space
// and `toGradient` takes a root-space point (y down) there.
struct GradientStop {
  double offset = 0;              // 0..1, non-decreasing along the list
  float color[4] = {0, 0, 0, 1};  // straight sRGB; alpha = stop-color's alpha times stop-opacity
};
struct Gradient {
  enum class Kind : uint8_t { Linear, Radial };
  enum class Spread : uint8_t { Pad, Reflect, Repeat };
  Kind kind = Kind::Linear;
  Spread spread = Spread::Pad;
  std::array<double, 6> toGradient{1, 0, 0, 1, 0, 0};              // SVG matrix(a b c d e f): root -> gradient space
  double x1 = 0, y1 = 0, x2 = 1, y2 = 0;                           // linear: the gradient vector (distinct points)
  double cx = 0.5, cy = 0.5, r = 0.5, fx = 0.5, fy = 0.5, fr = 0;  // radial: end circle, focal circle
  std::vector<GradientStop> stops;                                 // at least 2
  // Inside a composited group (docs/DESIGN.md "Group opacity"): the gradient's alpha factor in
  // the layer, and premultiplied sRGB-encoded colours under and over it in its cell.
  double opacity = 1;
  std::array<double, 4> under{0, 0, 0, 0}, over{0, 0, 0, 0};
};
// The premultiplied sRGB-encoded colour of `g` at a root-space point, from SVG's definitions:
// the parameter t of the point (linear: its projection on the gradient vector; radial: the
// largest s whose circle, interpolated from the focal circle to the end circle, passes
// through it; none: transparent), spreadMethod, the stops interpolated in straight sRGB and
// then premultiplied (as librsvg does), times `opacity`, then composited over `under` and
// under `over`. The fragment shaders (shaders/paint.glsl) compute the same.
std::array<double, 4> evaluateGradient(const Gradient& g, Vec2 rootPoint);

// ---- Drawings (vector/svg_import.cpp) -------------------------------------------------------

struct VectorShape {
  // Root user units, y down; fill rule from the SVG (strokes, clipped shapes and the cells of
  // a composited group: nonzero).
  Outline outline;
  // sRGB, straight alpha; the element's opacities multiplied in. With a gradient: the
  // modulator of the gradient's colour (white, the opacities in its alpha).
  float color[4] = {0, 0, 0, 1};
  std::optional<Gradient> gradient;  // a gradient fill or stroke (else the flat colour)
  bool stroke = false;               // a stroke outline (else a fill, or a cell of a composited group)
  int line = 0;                      // line of the element in the file
  // A Gaussian blur of the shape (filter: feGaussianBlur, blur()): its standard deviation in
  // root user units; 0 sharp. Drawn as a run's blurSigma (appendHudArt).
  double blur = 0;
};

// One warning of the import, as data. An invalid value: "name:12: fill: unknown colour 'grean',
// ignored" (line 12, attribute "fill"). An unsupported feature, once per file at its first use:
// "name:3: text not supported, skipped" (attribute: the property that asked for it, e.g.
// "filter", or empty for an element).
struct SvgWarning {
  int line = 0;           // line in the file
  std::string attribute;  // the attribute or property ("fill", "d", "transform", "style" declarations by name)
  std::string text;       // the readable message, as in Drawing::warnings
};

struct Drawing {
  std::vector<VectorShape> shapes;            // document order
  std::array<double, 4> viewBox{0, 0, 0, 0};  // the root viewport: x, y, width, height (drawing units)
  double width = 0, height = 0;               // intrinsic size in px (parseSvg says how it is found)
  double tolerance = 0;                       // user units, what curves were converted with
  std::vector<std::string> warnings;          // readable, in file order: each SvgWarning's text
  std::vector<SvgWarning> warningDetails;     // the same warnings with line and attribute as fields
};

struct SvgOptions {
  // Curve tolerance in root user units; 0: the largest side of the viewBox / 8000 (1/8 px when
  // the drawing is shown 1000 px across, as CurveTolerance does for fonts).
  double tolerance = 0;
  // The user's languages for systemLanguage (SVG 1.1 §5.8.5), BCP 47 tags such as "en" or
  // "fr-CA"; empty: no systemLanguage test passes (as librsvg in the C locale).
  std::vector<std::string> languages;
};

// What is supported: path (every command), rect (rounded), circle, ellipse (rx / ry auto as
// SVG 2 §10.2, §10.4 have them), line, polyline, polygon; g, a, nested transforms. The root's
// viewport (SVG 2 §8.2, CSS 2.1 §10.3.2): width and height, one missing or a percentage taken
// from the other by the viewBox's ratio, both missing the viewBox's size (without a viewBox
// 300 x 150); viewBox with every preserveAspectRatio (SVG 1.1 §7.8). Nested <svg> viewports
// (§7.9) and <symbol> through <use>: x, y, width, height, viewBox, preserveAspectRatio, the
// content clipped to the viewport unless overflow is visible or auto. <defs>; <use> (§5.6) of
// "#id" by href or xlink:href, with x, y (and width, height for symbol and svg), inheriting
// from the use; <switch> (§5.8) and the conditions requiredFeatures, requiredExtensions and
// systemLanguage (SvgOptions::languages) on every element. <style> sheets (CSS 2.1: type,
// universal, class and id selectors, descendant and child combinators, specificity,
// !important over the style attribute over the sheets over presentation attributes). fill,
// stroke, color, opacity, fill-opacity, stroke-opacity, fill-rule, stroke-width,
// stroke-linejoin (miter, round, bevel, miter-clip; arcs drawn as miter-clip with a warning),
// stroke-linecap, stroke-miterlimit, stroke-dasharray, stroke-dashoffset, font-size (for em and
// ex), visibility, display, overflow as attributes, in `style` or in a sheet, inherited as SVG
// does, `inherit` everywhere. Colours as CSS Color 3
// has them: the 147 keywords (ASCII case-insensitive), transparent, #rgb, #rgba, #rrggbb,
// #rrggbbaa, rgb()/rgba(), hsl()/hsla(); currentColor (the element's `color`); a colour's
// alpha multiplies with fill-opacity / stroke-opacity and opacity. Lengths: px, pt, pc, mm,
// cm, in (96 px per inch), em and ex (against font-size, initially 16 px; ex = em / 2),
// percentages of the nearest viewport (its viewBox, else its size) as SVG defines them per
// attribute (x, width, cx, rx... of its width, y, height, cy, ry... of its height, r,
// stroke-width and dashes of sqrt((w^2 + h^2) / 2)). clip-path="url(#id)" (CSS Masking 1 §6)
// on any drawn element, groups and strokes included: the union of the clipPath's shapes and
// <use>s of shapes, each with its clip-rule, in clipPathUnits userSpaceOnUse or
// objectBoundingBox, after the clipPath's transform, cut by clip-path on the clipPath and on
// its children; the clip is applied to the outlines on the CPU (shapes stay triangles).
// Group opacity (opacity on a group, a <use>, a viewport or a shape with fill and stroke) is
// composited once: where the element's shapes overlap they are replaced by disjoint cells with
// the layer's colour (docs/DESIGN.md, "Group opacity"). fill and stroke of url(#id) [fallback]
// naming a linearGradient or radialGradient (SVG 1.1 §13.2, SVG 2 §14.4): gradientUnits,
// gradientTransform, spreadMethod, x1 y1 x2 y2, cx cy r fx fy fr, stops with offset, stop-color
// and stop-opacity (attributes, `style`, sheets), href / xlink:href inheritance of attributes
// and stops; drawn on the GPU from a paint table (VectorShape::gradient). filter (Filter
// Effects 1) of url(#id) naming a <filter> whose only primitive is feGaussianBlur of the
// SourceGraphic, or blur(length): the element's shapes blurred (VectorShape::blur; unequal
// deviations, the shapes of one filtered group and a clip around a blur approximated with a
// warning; the filter region not applied). Patterns, other filters, text, masks, images,
// markers, references to other files and CSS at-rules or other selectors are reported once in
// warnings and skipped.
//
// Coordinates: Drawing::viewBox is the root viewport in the drawing's units. Those are the
// root's user units when the viewBox maps into the viewport by one scale (then the box is the
// viewBox grown (meet) or cut (slice) to the viewport's ratio); with preserveAspectRatio none
// and another ratio they are the viewport's px (the stretch applied to the outlines).
//
// Errors, as SVG 2 §"Error processing" and CSS ("invalid values are ignored") have them: an
// invalid or unsupported value of an attribute or property is ignored with one warning naming
// name:line and the attribute, the element keeping the inherited or initial value (a bad
// declaration in `style` leaves the presentation attribute in force); an unknown transform
// drops that transform attribute only; bad path data draws the path up to the last complete
// segment before the error (the warning names the character of d); a bad points list draws the
// pairs before it. Only malformed XML and a root that is not <svg> fail: an Error
// "name:line: what".
Expected<Drawing> parseSvg(std::string_view text, const std::string& name, const SvgOptions& options = {});
Expected<Drawing> loadSvg(const std::string& path, const SvgOptions& options = {});

// ---- Drawings in the glyph tables (vector/drawing.cpp) --------------------------------------

// A drawing in the glyph tables: shape k is global glyph base + k.
struct ArtSlot {
  uint32_t base = 0;
  std::vector<std::array<float, 4>> colors;   // per shape: sRGB, straight alpha
  std::vector<uint32_t> paints;               // per shape: GpuRun::paint (0: the flat colour)
  std::vector<uint32_t> glyphlets;            // per shape (0: empty, nothing drawn)
  std::vector<float> blurs;                   // per shape: VectorShape::blur (user units; 0 sharp)
  std::array<double, 4> viewBox{0, 0, 0, 0};  // x, y, width, height, user units (y down)
};

// Builds every shape (y negated, tolerance drawing.tolerance) and appends them as consecutive
// glyph entries (unitsPerEm 1). A shape the builder cannot resolve stays empty and is reported
// in `errors` ("name:line: ..."); the rest of the drawing and everything already in the tables
// is kept.
ArtSlot addDrawing(GlyphTables& tables, const Drawing& drawing, const std::string& name,
                   std::vector<std::string>* errors);

// The placement that fits the viewBox into a width x height pixel canvas (xMidYMid meet):
// pixel = (x, y) + scale * user point.
struct ArtPlacement {
  float x = 0, y = 0, scale = 1;
};
ArtPlacement fitViewBox(const ArtSlot& art, uint32_t width, uint32_t height);

// How a drawing's shapes are coloured and cut when appended as runs.
struct ArtPaint {
  float opacity = 1;                 // times every shape's alpha
  float tint[4] = {1, 1, 1, 1};      // times every shape's colour, component by component (sRGB, straight)
  std::optional<ClipRectPx> clipPx;  // framebuffer pixels; none: not clipped (MT_RUN_CLIP)
};

// Appends one character and one HUD run per non-empty shape of `art`, in document order,
// placed by `placement` (pixels, y down); shape k gets depth `depth - k * depthStep` (later
// shapes nearer, so they blend over earlier ones). Colours: straight sRGB times the tint,
// alpha times the opacity, made premultiplied, linear when `linearColor` (sRGB targets).
// A blurred shape's run gets blurSigma = its blur times placement.scale (runBlurPx).
void appendHudArt(const ArtSlot& art, const ArtPlacement& placement, const ArtPaint& paint, bool linearColor,
                  uint32_t width, uint32_t height, float depth, float depthStep,
                  std::vector<gpu::GpuCharacter>& characters, std::vector<gpu::GpuRun>& runs);
// The same with only an opacity: no tint, no clip.
inline void appendHudArt(const ArtSlot& art, const ArtPlacement& placement, float opacity, bool linearColor,
                         uint32_t width, uint32_t height, float depth, float depthStep,
                         std::vector<gpu::GpuCharacter>& characters, std::vector<gpu::GpuRun>& runs) {
  ArtPaint paint;
  paint.opacity = opacity;
  appendHudArt(art, placement, paint, linearColor, width, height, depth, depthStep, characters, runs);
}

// A blur of `sigma` run units as GpuRun::blurSigma (pixels of a width x height target):
// sigma times the run's scale at run point `at` (the square root of the area scale of
// run.transform there, through the perspective divide), at most kMaxShadowBlurPx / 2; 0 where
// the point is behind the eye or sigma is not above 0.
float runBlurPx(const gpu::GpuRun& run, gpu::vec2 at, double sigma, uint32_t width, uint32_t height);
// Sets blurSigma of the runs of `art` that appendHudArt made (`runs`, one per non-empty
// shape, in order) from the shapes' blurs, each at the centre of its shape (`tables`' entry
// bounds), after their transforms are final (world art under perspective).
void blurArtRuns(const ArtSlot& art, const GlyphTables& tables, std::span<gpu::GpuRun> runs, uint32_t width,
                 uint32_t height);

// ---- Components (system/text_system.cpp) ----------------------------------------------------
// ArtId, the handle of a drawing, is declared in meshtext/rich_text.h (spans name icons by it).

// HUD vector art, framebuffer pixels (y down). Drawn with HUD text by layer, art before text
// within a layer, then in creation order (text_system.h, "HUD draw order").
struct VectorArt {
  ArtId art;
  float positionPx[2] = {0, 0};  // where the anchor point of the viewBox goes
  float scale = 1;               // pixels per user unit
  TextAnchor anchor = TextAnchor::TopLeft;
  float opacity = 1;
  bool visible = true;
  int32_t layer = 0;  // HUD draw order
  // Multiplied into every shape's colour, component by component (sRGB, straight alpha):
  // a drawing in white takes the tint's colour (symbolic icons), black stays black.
  float tint[4] = {1, 1, 1, 1};
  std::optional<ClipRectPx> clipPx;  // none: not clipped
};

// Vector art in the world: the drawing in its entity's XY plane (Transform::world), user
// y down along the entity's -Y, the anchor point of the viewBox at the entity's origin plus
// the offset. Sorted back to front with the world labels.
struct VectorArt3D {
  ArtId art;
  glm::vec3 offsetWorld{0.0f};  // metres
  float metresPerUnit = 0.01f;
  TextAnchor anchor = TextAnchor::Center;
  float opacity = 1;
  bool depthTested = true;  // hidden behind scene geometry; else always visible
  // Multiplied into every shape's colour, component by component (sRGB, straight alpha), as
  // VectorArt::tint.
  float tint[4] = {1, 1, 1, 1};
};

// Adds a drawing to the system's glyph tables. Warnings and shapes that could not be built go
// to `warnings`; nothing already loaded changes.
ArtId addSystemArt(TextSystem& system, const Drawing& drawing, const std::string& name,
                   std::vector<std::string>* warnings = nullptr);
// loadSvg + addSystemArt; a malformed file is an Error ("path:line: what") and adds nothing.
Expected<ArtId> addSystemSvg(TextSystem& system, const std::string& path, std::vector<std::string>* warnings = nullptr);
// The drawings of the system (inspection): how many, and one of them in the glyph tables.
uint32_t systemArtCount(const TextSystem& system);
const ArtSlot& systemArt(const TextSystem& system, ArtId art);

}  // namespace meshtext
