// Internal interface between the SVG importer's two files (not installed):
//
//   svg_values.cpp   attribute values: numbers, lengths, colours, transforms, path data
//   svg_viewport.cpp viewBox and preserveAspectRatio, clipping to a viewport
//   svg_css.cpp      <style> sheets: selectors, specificity, the CSS 2.1 cascade
//   dash.cpp         stroke-dasharray: a path cut into its dashes
//   regions.cpp      union, intersection and difference of fill regions (clip paths, group opacity)
//   paint.cpp        gradients: their colour at a point, their GPU paint record
//   svg_import.cpp   the XML tree (tinyxml2): styles, inheritance, use/symbol/switch, shapes -> Drawing
//
// Value parsers return false (or an Error, or an error text) with a message saying what was
// expected where; the importer adds the file name, the line and the attribute, and ignores the
// value (SVG 2 §"Error processing", CSS "invalid values are ignored").
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "glyph/geometry.h"
#include "meshtext/vector.h"

namespace tinyxml2 {
class XMLElement;
}

namespace meshtext::svg {

// 2D affine map: x' = a x + c y + e, y' = b x + d y + f (SVG's matrix(a b c d e f)).
struct Affine {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
  Vec2 apply(Vec2 p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
};
Affine operator*(const Affine& m, const Affine& n);  // m after n
// The largest factor by which the map stretches a length (largest singular value).
double maxScale(const Affine& m);

// SVG 1.1 §4.2 numbers ("1", "-.5", "1e-3", "+2"); skips leading white space.
bool parseNumber(std::string_view s, size_t& at, double& out);

// CSS lengths (CSS Values 3 §6): a number and a unit, ASCII case-insensitive; no unit is px
// (user units).
enum class Unit : uint8_t { Px, Pt, Pc, Mm, Cm, In, Em, Ex, Percent };
struct Length {
  double value = 0;
  Unit unit = Unit::Px;
};
// The whole string (white space around it allowed) one length.
bool parseLength(std::string_view s, Length& out);
// In px (user units): absolute units at 96 px per inch, em against `fontSize` (px), ex as half
// an em (CSS's fallback when the font's x-height is not known), percentages of `percentBase`.
double resolveLength(const Length& l, double fontSize, double percentBase);

// Whitespace/comma separated numbers. On a bad number, `out` keeps the numbers before it and
// `*errorAt` (if given) is the byte offset of the bad one.
bool parseNumberList(std::string_view s, std::vector<double>& out, size_t* errorAt = nullptr);
// SVG 1.1 §7.6 transform lists. Error text: what is wrong.
Expected<Affine> parseTransform(std::string_view s);

// CSS Color Module Level 3 colours: the 147 keywords of §4.3 (ASCII case-insensitive),
// `transparent`, #rgb, #rgba, #rrggbb, #rrggbbaa, rgb()/rgba() with numbers or percentages
// (all of one kind; clamped to 0..255 / 0..100%), hsl()/hsla() (§4.2.4), an alpha as a number
// (clamped to 0..1) or a percentage. rgb and rgba, hsl and hsla take three or four values
// (CSS Color 4 makes them aliases), separated by commas or spaces, the alpha after ',' or '/'.
// `rgba`: sRGB 0..1 and alpha 0..1. Returns false for anything else (`none` and `currentColor`
// are paints, not colours: the importer reads them).
bool parseColor(std::string_view s, float rgba[4]);

// SVG 1.1 §8.3 path data, every command absolute and relative; arcs become quadratics within
// `tolerance`. On an error, the path up to the last complete segment before it (SVG 2 §9.5.4
// "Error handling in path data") and `*error` = "bad path data at character N: what" (N
// counted from 1); else `*error` is left as it is.
Path parsePathData(std::string_view d, double tolerance, std::string* error);

// ---- svg_viewport.cpp ----------------------------------------------------------------------

// preserveAspectRatio (SVG 1.1 §7.8, SVG 2 §8.7): where the viewBox goes along each axis (0 min,
// 1 mid, 2 max), and meet (all of it visible) or slice (the viewport covered); `none` scales
// each axis on its own. "defer" (images only) is accepted and ignored.
struct AspectRatio {
  bool none = false;
  uint8_t alignX = 1, alignY = 1;
  bool slice = false;
};
// Error text: what is wrong.
bool parseAspectRatio(std::string_view s, AspectRatio& out, std::string& why);

// The map from viewBox {x, y, w, h} to the viewport (x, y, width, height), SVG 2 §8.2 "The
// equivalent transform of an SVG viewport": scale, then align, then translate.
Affine viewBoxTransform(const std::array<double, 4>& viewBox, const AspectRatio& par, double x, double y, double width,
                        double height);

// A convex clip region (a viewport rectangle in root space: a parallelogram, corners in order).
using ClipQuad = std::array<Vec2, 4>;
// Cuts every contour of `contours` (lines and quadratics, closed) to the inside of `clip`
// (Sutherland-Hodgman on curves, one half-plane per edge: a curve is split where it crosses
// the edge's line, the parts outside are replaced by the stretch of the line between the exit
// and the next entry). Inside the clip the winding number of every point is unchanged, so
// either fill rule fills what it filled there; contours wholly outside disappear.
void clipContours(std::vector<Contour>& contours, const ClipQuad& clip);

// ---- svg_css.cpp ---------------------------------------------------------------------------

// A style sheet of <style> elements (CSS 2.1 §4.1 syntax, §5 selectors, §6.4 cascade). The
// selectors read: type (`rect`, case-sensitive as XML names are), universal `*`, classes
// `.a`, ids `#a`, compounds of them (`rect.a#b`), the descendant (white space) and child (`>`)
// combinators, and lists (`a, b`). Declarations keep `!important`.
struct CssDeclaration {
  std::string property;  // lower case
  std::string value;     // trimmed, without "!important"
  bool important = false;
  int line = 0;  // in the file
};
struct CssCompound {
  std::string type;  // empty: any element
  std::string id;
  std::vector<std::string> classes;
};
struct CssRule {
  std::vector<CssCompound> compounds;  // left to right
  std::vector<char> combinators;       // between compounds: ' ' (descendant) or '>' (child)
  uint32_t specificity = 0;            // CSS 2.1 §6.4.3 b, c, d as 0xBBCCDD (each capped at 255)
  std::vector<CssDeclaration> declarations;
};
struct StyleSheet {
  std::vector<CssRule> rules;  // in document order (the order breaks specificity ties)
};
// Appends the rules of `text` (a <style> element's content starting on line `line`). What is
// not read (at-rules, other selectors, a rule without its '}') goes to `problems` as
// (line, what), the rest still read (CSS 2.1 §4.2: a malformed part is skipped).
void parseStyleSheet(std::string_view text, int line, StyleSheet& sheet,
                     std::vector<std::pair<int, std::string>>& problems);
// Whether the rule's selector matches `el` (the compounds right to left, up the XML tree).
bool selectorMatches(const CssRule& rule, const tinyxml2::XMLElement* el);
// Splits a declaration block ("a: b; c: d !important") starting on `line` into declarations
// (each with its own line). One without a ':' is skipped, and reported in `problems` as
// (line, what) where given.
std::vector<CssDeclaration> parseDeclarations(std::string_view block, int line,
                                              std::vector<std::pair<int, std::string>>* problems = nullptr);
// The text without CSS comments.
std::string stripCssComments(std::string_view text);

// ---- svg_xml.cpp ----------------------------------------------------------------------------

// The document as tinyxml2 should read it: the general entities of its internal DTD subset
// (<!DOCTYPE svg [ <!ENTITY st0 "fill:red;"> ]>, as Adobe Illustrator writes) replaced where
// they are referred to, in content and in attribute values (line ends as spaces, so line
// numbers stay the file's), and the DOCTYPE left out (its lines kept). What is not read goes to
// `problems` as (line, what): external and parameter entities, attribute-list declarations,
// references to undefined entities (kept as text), self-reference, expansion past 4 MiB.
std::string expandInternalEntities(std::string_view text, std::vector<std::pair<int, std::string>>& problems);

// ---- dash.cpp -------------------------------------------------------------------------------

// SVG 1.1 §11.4 stroke-dasharray / stroke-dashoffset, SVG 2 §13.5.7 "Dashing": `path` cut into
// its dashes, each an open subpath (a zero-length dash a subpath without segments, which round
// and square caps still draw). `dashes` are user-unit lengths, non-negative, an even count
// (an odd list already repeated), not all zero; the pattern restarts on every subpath.
// Curves are measured by arc length within `tolerance`.
Path dashPath(const Path& path, const std::vector<double>& dashes, double offset, double tolerance);

// ---- paint.cpp ------------------------------------------------------------------------------

// The GPU record of a gradient (gpu_types.h GpuPaint) in glyph-local units (root x, -y), and
// its stops in `stops` (firstStop and stopCount are set by appendPaint).
gpu::GpuPaint gradientPaint(const Gradient& g, std::vector<gpu::GpuPaintStop>& stops);

// ---- regions.cpp ----------------------------------------------------------------------------

// A region is an outline of closed contours of lines and quadratics whose winding number is 0
// or 1 everywhere (fill rule nonzero): what fill-region resolution keeps (docs/DESIGN.md §1).
// `outline` (any fill rule, cubics allowed: converted within `tolerance`) as a region; an
// Error where the resolution fails.
Expected<Outline> resolveRegion(const Outline& outline, double tolerance);
enum class RegionOp : uint8_t { Union, Intersection, Difference };
// a op b of two regions (regions.cpp says how each is resolved).
Expected<Outline> combineRegions(const Outline& a, const Outline& b, RegionOp op);
// The tight bounding box of an outline (curve extremes, not control points); x0 > x1 when empty.
detail::Box outlineBounds(const Outline& o);

std::string_view trim(std::string_view s);
// ASCII case-insensitive equality (CSS keywords).
bool equalsIgnoringCase(std::string_view a, std::string_view b);

}  // namespace meshtext::svg
