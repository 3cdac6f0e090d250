// Internal interface between the SVG importer's two files (not installed):
//
//   svg_values.cpp   attribute values: numbers, lengths, colours, transforms, path data
//   svg_import.cpp   the XML tree (tinyxml2): styles, inheritance, shapes -> Drawing
//
// Value parsers return false (or an Error, or an error text) with a message saying what was
// expected where; the importer adds the file name, the line and the attribute, and ignores the
// value (SVG 2 §"Error processing", CSS "invalid values are ignored").
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "meshtext/vector.h"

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

std::string_view trim(std::string_view s);
// ASCII case-insensitive equality (CSS keywords).
bool equalsIgnoringCase(std::string_view a, std::string_view b);

}  // namespace meshtext::svg
