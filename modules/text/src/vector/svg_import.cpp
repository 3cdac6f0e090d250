// SVG import: the XML tree (tinyxml2) -> Drawing (vector.h).
//
// SVG 1.1: §5 structure (svg, g, defs), §6.4 presentation attributes and the style attribute
// (a declaration in `style` wins over the attribute of the same name), §7 coordinate systems
// (viewBox, transform), §9 basic shapes, §11 painting (fill, stroke and their properties,
// inherited down the tree; opacity is not inherited but multiplies down). Each element's
// geometry is built in its own user space: fills are transformed to the root's space, strokes
// are built in the element's space (so non-uniform scales give the right stroke shape) and
// then transformed. Curves are converted in the element's space with the root tolerance
// divided by the transform's largest stretch.
//
// Errors: SVG 2 §"Error processing" and CSS Syntax ("invalid values are ignored"): every value
// is parsed where it is declared; an invalid one is reported (Importer::invalid: name:line,
// the attribute, what is wrong) and dropped, as if it were not there, so the next declaration
// down the cascade applies (a presentation attribute under a bad `style` declaration, else the
// inherited or initial value). Only the XML itself and the root element can fail the file.
// currentColor follows CSS Color 4 (what browsers and librsvg do): fill and stroke keep the
// keyword when inherited and take the `color` of the element they paint.
#include <tinyxml2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <unordered_map>

#include "glyph/stages.h"
#include "vector/svg.h"

namespace meshtext {

using namespace detail;
using svg::Affine;

namespace {

struct Paint {
  enum Kind : uint8_t { None, Color, CurrentColor, Server };
  Kind kind = None;  // None also for a paint server we do not draw
  float rgba[4] = {0, 0, 0, 1};
  const tinyxml2::XMLElement* server = nullptr;  // Server: a linearGradient or radialGradient
  int line = 0;                                  // Server: of the declaration
};

// Inherited properties (SVG 1.1 §11, "Inherited: yes"), plus the accumulated opacity.
struct Style {
  Paint fill{Paint::Color, {0, 0, 0, 1}};  // initial value: black
  Paint stroke;                            // initial value: none
  float color[4] = {0, 0, 0, 1};           // `color`, what currentColor paints with (initial: black)
  double fillOpacity = 1, strokeOpacity = 1;
  double opacity = 1;     // the product of the element's and its ancestors' opacity
  double ownOpacity = 1;  // the element's own (not inherited; `inherit` takes the parent's)
  double fontSize = 16;   // px: CSS's initial `medium`; the em of lengths
  FillRule fillRule = FillRule::NonZero;
  FillRule clipRule = FillRule::NonZero;  // clip-rule, for the shapes of a clipPath
  StrokeStyle strokeStyle;
  std::vector<double> dashes;  // stroke-dasharray in user units, an even count; empty: solid
  double dashOffset = 0;       // stroke-dashoffset, user units
  bool visible = true;
  Affine ctm;
};

// The range of viewBox that fitViewBox places in finite float pixels (canvases up to 2^32 px).
constexpr double kMinViewBoxSize = 1e-20, kMaxViewBoxOffset = 1e20;

// What percentages of lengths refer to (SVG 2 §8.9 "Units"): the viewport, in user units.
enum class Axis : uint8_t { X, Y, Diagonal };

struct Importer {
  std::string name;
  Drawing drawing;
  std::set<std::string> warned;             // features reported
  double viewportW = 300, viewportH = 150;  // the nearest viewport's viewBox (else its size), user units
  std::vector<std::string> languages;       // SvgOptions::languages
  svg::StyleSheet sheet;                    // every <style> of the file
  std::unordered_map<std::string, const tinyxml2::XMLElement*> ids;  // first element of each id
  std::vector<const tinyxml2::XMLElement*> instancing;               // elements being drawn through <use>
  std::vector<svg::ClipQuad> clips;  // the viewports around the element that clip (root space)
  size_t instanced = 0;              // elements drawn through <use> so far
  int depth = 0;                     // elements being drawn, nested
  // Clip paths: those being evaluated (cycles), those evaluated once (their warnings were
  // given then: `muted` while one is evaluated again).
  std::vector<const tinyxml2::XMLElement*> clipping;
  std::set<const tinyxml2::XMLElement*> clipsEvaluated;
  std::set<const tinyxml2::XMLElement*> gradientsRead;  // gradients resolved once (their warnings given)
  bool muted = false;
  // While some element wants its bounding box (objectBoundingBox clips): the fill geometry of
  // every shape drawn, root space (`boxesWanted` elements want it).
  int boxesWanted = 0;
  std::vector<Outline> geometry;

  void add(int line, std::string_view attribute, std::string text) {
    if (muted) return;
    drawing.warnings.push_back(text);
    drawing.warningDetails.push_back({line, std::string(attribute), std::move(text)});
  }
  // A feature we do not draw: once per file, at its first use.
  void unsupported(int line, std::string_view attribute, const std::string& feature) {
    if (warned.insert(feature).second)
      add(line, attribute, name + ":" + std::to_string(line) + ": " + feature + " not supported, skipped");
  }
  // A feature drawn otherwise than SVG says: once per file, `what` says how.
  void approximated(int line, std::string_view attribute, const std::string& feature, const std::string& what) {
    if (warned.insert(feature).second)
      add(line, attribute, name + ":" + std::to_string(line) + ": " + std::string(attribute) + ": " + what);
  }
  // An invalid value of `attribute`: `what` says what is wrong and what happens instead.
  void invalid(int line, std::string_view attribute, const std::string& what) {
    add(line, attribute, name + ":" + std::to_string(line) + ": " + std::string(attribute) + ": " + what);
  }
  double percentBase(Axis axis) const {
    return axis == Axis::X   ? viewportW
           : axis == Axis::Y ? viewportH
                             : std::sqrt((viewportW * viewportW + viewportH * viewportH) / 2);
  }
};

std::string_view localName(const char* qualified) {
  std::string_view n(qualified);
  const size_t colon = n.find(':');
  return colon == std::string_view::npos ? n : n.substr(colon + 1);
}

int attributeLine(const tinyxml2::XMLElement* el, const char* name) {
  const tinyxml2::XMLAttribute* a = el->FindAttribute(name);
  return a && a->GetLineNum() > 0 ? a->GetLineNum() : el->GetLineNum();
}

// The element's declarations of a property in cascade order, lowest precedence first (CSS 2.1
// §6.4.1 and SVG 1.1 §6.4: presentation attributes count as author rules of specificity 0
// placed before the style sheets; then the sheets' normal declarations by specificity and
// order, the style attribute's, the sheets' !important ones, the style attribute's !important
// ones). The presentation attribute itself is read where it is looked up (`each`, `get`).
struct Declarations {
  const tinyxml2::XMLElement* el;
  std::vector<svg::CssDeclaration> ordered;  // sheets and style attribute, in precedence order
  Declarations(const tinyxml2::XMLElement* e, const svg::StyleSheet& sheet) : el(e) {
    std::vector<const svg::CssRule*> rules;
    for (const svg::CssRule& r : sheet.rules)
      if (svg::selectorMatches(r, e)) rules.push_back(&r);
    std::stable_sort(rules.begin(), rules.end(),
                     [](const svg::CssRule* a, const svg::CssRule* b) { return a->specificity < b->specificity; });
    std::vector<svg::CssDeclaration> inline_;
    if (const char* s = e->Attribute("style"))
      inline_ = svg::parseDeclarations(svg::stripCssComments(s), attributeLine(e, "style"));
    for (const bool important : {false, true}) {
      for (const svg::CssRule* r : rules)
        for (const svg::CssDeclaration& d : r->declarations)
          if (d.important == important) ordered.push_back(d);
      for (const svg::CssDeclaration& d : inline_)
        if (d.important == important) ordered.push_back(d);
    }
  }
  // Calls f(value, line) for each declaration of `property`, lowest precedence first.
  template <class F>
  void each(const char* property, F f) const {
    if (const char* v = el->Attribute(property)) f(svg::trim(v), attributeLine(el, property));
    for (const svg::CssDeclaration& d : ordered)
      if (d.property == property) f(std::string_view(d.value), d.line);
  }
  // The declared value with the highest precedence, valid or not (nullptr: none).
  const char* get(const char* property) const {
    for (auto it = ordered.rbegin(); it != ordered.rend(); ++it)
      if (it->property == property) return it->value.c_str();
    return el->Attribute(property);
  }
};

// The cascade of one property of one element: every declaration parsed in precedence order,
// each invalid one reported and skipped, the last valid one kept in `out`; `inherit` takes
// `inherited`. `parse(value, line, out, why)` returns false with why = what is wrong.
template <class T, class Parse>
void cascade(Importer& im, const Declarations& d, const char* property, const T& inherited, T& out, Parse parse) {
  d.each(property, [&](std::string_view v, int line) {
    if (svg::equalsIgnoringCase(v, "inherit")) {
      out = inherited;
      return;
    }
    T value = out;
    std::string why;
    if (parse(v, line, value, why)) out = value;
    else im.invalid(line, property, why + ", ignored");
  });
}

// A CSS keyword property: the index of the value among `names` (ASCII case-insensitive).
// `unsupported`: valid values of the property we do not draw (reported as such, ignored).
void keyword(Importer& im, const Declarations& d, const char* property, std::initializer_list<const char*> names,
             std::initializer_list<const char*> unsupported, int inherited, int& out) {
  cascade(im, d, property, inherited, out, [&](std::string_view v, int, int& index, std::string& why) {
    index = 0;
    for (const char* n : names) {
      if (svg::equalsIgnoringCase(v, n)) return true;
      ++index;
    }
    for (const char* n : unsupported)
      if (svg::equalsIgnoringCase(v, n)) {
        why = "value '" + std::string(v) + "' not supported";
        return false;
      }
    why = "unknown value '" + std::string(v) + "'";
    return false;
  });
}

std::string colourError(std::string_view v) {
  const bool word = !v.empty() && v.find_first_of("#(") == std::string_view::npos;
  return std::string(word ? "unknown colour '" : "invalid colour '") + std::string(v) + "'";
}

// A number or a percentage, clamped to 0..1 (CSS Color 4 `<alpha-value>`, as opacities take it).
bool parseAlpha(std::string_view v, double& out, std::string& why) {
  size_t at = 0;
  double x;
  if (svg::parseNumber(v, at, x)) {
    const bool percent = at < v.size() && v[at] == '%';
    if (at + percent == v.size()) {
      out = std::clamp(percent ? x / 100 : x, 0.0, 1.0);
      return true;
    }
  }
  why = "expected a number or a percentage, got '" + std::string(v) + "'";
  return false;
}

// font-size (CSS Fonts 3 §3.5): a length (em and % of the parent's), an absolute keyword
// (medium = 16 px, scaled by CSS's factors), larger / smaller (x 1.2).
bool parseFontSize(std::string_view v, double parent, double& out, std::string& why) {
  static constexpr std::pair<const char*, double> kKeywords[] = {
      {"xx-small", 3.0 / 5}, {"x-small", 3.0 / 4}, {"small", 8.0 / 9}, {"medium", 1},
      {"large", 6.0 / 5},    {"x-large", 3.0 / 2}, {"xx-large", 2},    {"xxx-large", 3}};
  for (const auto& [k, f] : kKeywords)
    if (svg::equalsIgnoringCase(v, k)) return out = 16 * f, true;
  const bool larger = svg::equalsIgnoringCase(v, "larger"), smaller = svg::equalsIgnoringCase(v, "smaller");
  svg::Length l;
  if (!larger && !smaller && !svg::parseLength(v, l)) {
    why = "expected a length, got '" + std::string(v) + "'";
    return false;
  }
  if (l.value < 0) {
    why = "negative size '" + std::string(v) + "'";
    return false;
  }
  const double px = larger ? parent * 1.2 : smaller ? parent / 1.2 : svg::resolveLength(l, parent, parent);
  if (!std::isfinite(px)) {
    why = "size '" + std::string(v) + "' out of range";
    return false;
  }
  out = px;
  return true;
}

void applyFontSize(Importer& im, const Declarations& d, const Style& parent, Style& s) {
  cascade(im, d, "font-size", parent.fontSize, s.fontSize, [&](std::string_view v, int, double& out, std::string& why) {
    return parseFontSize(v, parent.fontSize, out, why);
  });
}

// A length property or attribute in px (user units) of an element with `fontSize`.
bool parseLengthValue(const Importer& im, std::string_view v, double fontSize, Axis axis, bool nonNegative, double& out,
                      std::string& why) {
  svg::Length l;
  if (!svg::parseLength(v, l)) {
    why = "expected a length, got '" + std::string(v) + "'";
    return false;
  }
  if (nonNegative && l.value < 0) {
    why = "negative value '" + std::string(v) + "'";
    return false;
  }
  const double px = svg::resolveLength(l, fontSize, im.percentBase(axis));
  if (!std::isfinite(px)) {
    why = "value '" + std::string(v) + "' out of range";
    return false;
  }
  out = px;
  return true;
}

// stroke-dasharray and stroke-dashoffset (SVG 1.1 §11.4, SVG 2 §13.5.7): lengths and
// percentages (of the viewport's diagonal), separated by commas or white space, none of them
// negative; an odd list is repeated to an even one; all zero draws the stroke solid.
void applyDashes(Importer& im, const Declarations& d, const Style& parent, Style& s) {
  cascade(im, d, "stroke-dasharray", parent.dashes, s.dashes,
          [&](std::string_view v, int, std::vector<double>& out, std::string& why) {
            out.clear();
            if (svg::equalsIgnoringCase(v, "none")) return true;
            std::string list(v);
            std::replace(list.begin(), list.end(), ',', ' ');
            std::istringstream in(list);
            double sum = 0;
            for (std::string item; in >> item;) {
              double x;
              if (!parseLengthValue(im, item, s.fontSize, Axis::Diagonal, true, x, why)) return false;
              out.push_back(x);
              sum += x;
            }
            if (out.empty()) return why = "expected lengths or none", false;
            if (out.size() % 2) out.insert(out.end(), out.begin(), out.end());
            if (!(sum > 0) || !std::isfinite(sum)) out.clear();
            return true;
          });
  cascade(im, d, "stroke-dashoffset", parent.dashOffset, s.dashOffset,
          [&](std::string_view v, int, double& out, std::string& why) {
            return parseLengthValue(im, v, s.fontSize, Axis::Diagonal, false, out, why);
          });
}

bool isGradient(std::string_view tag) { return tag == "linearGradient" || tag == "radialGradient"; }

// A paint "url(#id) [fallback]" (SVG 1.1 §11.2): a gradient of this file; a pattern (not drawn,
// reported) or a reference to nothing takes the fallback colour, else none (SVG 2 §13.2).
bool paintServer(Importer& im, std::string_view v, int line, const char* property, Paint& p, std::string& why) {
  const size_t close = v.find(')');
  if (close == std::string_view::npos) return why = "invalid paint '" + std::string(v) + "'", false;
  std::string_view ref = svg::trim(v.substr(4, close - 4));
  if (ref.size() >= 2 && (ref[0] == '"' || ref[0] == '\'') && ref.back() == ref[0]) ref = ref.substr(1, ref.size() - 2);
  const std::string_view fallback = svg::trim(v.substr(close + 1));
  Paint fb;  // none
  if (svg::equalsIgnoringCase(fallback, "currentColor")) fb.kind = Paint::CurrentColor;
  else if (!fallback.empty() && !svg::equalsIgnoringCase(fallback, "none")) {
    if (!svg::parseColor(fallback, fb.rgba)) return why = colourError(fallback), false;
    fb.kind = Paint::Color;
  }
  if (ref.empty() || ref[0] != '#') {
    im.unsupported(line, property, "references to other files");
    return p = fb, true;
  }
  const auto it = im.ids.find(std::string(ref.substr(1)));
  const std::string_view tag = it == im.ids.end() ? std::string_view() : localName(it->second->Name());
  if (isGradient(tag)) {
    p.kind = Paint::Server;
    p.server = it->second;
    p.line = line;
    return true;
  }
  if (tag == "pattern") im.unsupported(line, property, "patterns");
  else
    im.invalid(line, property,
               "'" + std::string(ref) + "' " + (it == im.ids.end() ? "names no element" : "is not a gradient") + ", " +
                   (fb.kind == Paint::None ? "not painted" : "the fallback colour used"));
  p = fb;
  return true;
}

// Reads the style properties of `el` over the inherited `s` (font-size already applied).
void applyStyle(Importer& im, const Declarations& d, const Style& parent, Style& s) {
  const int line = d.el->GetLineNum();
  auto paint = [&](const char* property) {
    return [&im, property](std::string_view v, int at, Paint& p, std::string& why) {
      if (svg::equalsIgnoringCase(v, "none")) p.kind = Paint::None;
      else if (svg::equalsIgnoringCase(v.substr(0, 4), "url(")) return paintServer(im, v, at, property, p, why);
      else if (svg::equalsIgnoringCase(v, "currentColor")) p.kind = Paint::CurrentColor;
      else if (svg::parseColor(v, p.rgba)) p.kind = Paint::Color;
      else return why = colourError(v), false;
      return true;
    };
  };
  cascade(im, d, "fill", parent.fill, s.fill, paint("fill"));
  cascade(im, d, "stroke", parent.stroke, s.stroke, paint("stroke"));
  using Rgba = std::array<float, 4>;
  const Rgba inheritedColor{parent.color[0], parent.color[1], parent.color[2], parent.color[3]};
  Rgba color = inheritedColor;
  cascade(im, d, "color", inheritedColor, color, [&](std::string_view v, int, Rgba& c, std::string& why) {
    if (svg::equalsIgnoringCase(v, "currentColor"))
      return c = inheritedColor, true;  // `color: currentColor` is `inherit`
    if (svg::parseColor(v, c.data())) return true;
    return why = colourError(v), false;
  });
  std::copy(color.begin(), color.end(), s.color);
  auto alpha = [](std::string_view v, int, double& out, std::string& why) { return parseAlpha(v, out, why); };
  cascade(im, d, "fill-opacity", parent.fillOpacity, s.fillOpacity, alpha);
  cascade(im, d, "stroke-opacity", parent.strokeOpacity, s.strokeOpacity, alpha);
  s.ownOpacity = 1;
  cascade(im, d, "opacity", parent.ownOpacity, s.ownOpacity, alpha);
  s.opacity = parent.opacity * s.ownOpacity;
  cascade(im, d, "stroke-width", parent.strokeStyle.width, s.strokeStyle.width,
          [&](std::string_view v, int, double& out, std::string& why) {
            return parseLengthValue(im, v, s.fontSize, Axis::Diagonal, true, out, why);
          });
  cascade(im, d, "stroke-miterlimit", parent.strokeStyle.miterLimit, s.strokeStyle.miterLimit,
          [&](std::string_view v, int, double& out, std::string& why) {
            size_t at = 0;
            double x;
            if (svg::parseNumber(v, at, x) && at == v.size() && x >= 1) return out = x, true;
            why = "expected a number of at least 1, got '" + std::string(v) + "'";
            return false;
          });
  int rule = int(s.fillRule), clipRule = int(s.clipRule), join = int(s.strokeStyle.join), cap = int(s.strokeStyle.cap),
      visible = !s.visible;
  keyword(im, d, "fill-rule", {"nonzero", "evenodd"}, {}, int(parent.fillRule), rule);
  keyword(im, d, "clip-rule", {"nonzero", "evenodd"}, {}, int(parent.clipRule), clipRule);
  keyword(im, d, "stroke-linejoin", {"miter", "round", "bevel", "miter-clip", "arcs"}, {}, int(parent.strokeStyle.join),
          join);
  if (join == 4) {  // SVG 2 §13.5.4: arcs past the miter limit fall back to miter-clip; we draw that always
    im.approximated(line, "stroke-linejoin", "arcs", "arcs drawn as miter-clip");
    join = int(LineJoin::MiterClip);
  }
  keyword(im, d, "stroke-linecap", {"butt", "round", "square"}, {}, int(parent.strokeStyle.cap), cap);
  keyword(im, d, "visibility", {"visible", "hidden", "collapse"}, {}, !parent.visible, visible);
  s.fillRule = FillRule(rule);
  s.clipRule = FillRule(clipRule);
  s.strokeStyle.join = LineJoin(join);
  s.strokeStyle.cap = LineCap(cap);
  s.visible = visible == 0;
  const std::pair<const char*, const char*> unsupported[] = {
      {"mask", "masks"}, {"marker-start", "markers"}, {"marker-mid", "markers"}, {"marker-end", "markers"}};
  for (const auto& [property, feature] : unsupported)
    if (const char* v = d.get(property); v && !svg::equalsIgnoringCase(svg::trim(v), "none"))
      im.unsupported(line, property, feature);
  applyDashes(im, d, parent, s);
}

// A length attribute of a shape (SVG 2: percentages of the viewport along `axis`). Absent:
// `out` unchanged; invalid: reported, `out` unchanged. `autoOk`: "auto" means absent (rx, ry).
void lengthAttr(Importer& im, const tinyxml2::XMLElement* el, const char* name, const Style& s, Axis axis,
                bool nonNegative, double& out, bool autoOk = false) {
  const char* v = el->Attribute(name);
  if (!v) return;
  const std::string_view t = svg::trim(v);
  if (autoOk && svg::equalsIgnoringCase(t, "auto")) return;
  std::string why;
  if (!parseLengthValue(im, t, s.fontSize, axis, nonNegative, out, why))
    im.invalid(attributeLine(el, name), name, why + ", ignored");
}

Outline transformed(std::vector<Contour> contours, const Affine& m, FillRule rule) {
  Outline o;
  o.fill = rule;
  for (Contour& c : contours) {
    for (Segment& s : c.segments)
      for (Vec2& p : s.p) p = m.apply(p);
    o.contours.push_back(std::move(c));
  }
  return o;
}

// The colour a paint draws with for an element: straight sRGB and its alpha times `opacity`.
void paintColor(const Paint& p, const Style& s, double opacity, float out[4]) {
  const float* rgba = p.kind == Paint::CurrentColor ? s.color : p.rgba;
  for (int k = 0; k < 3; ++k) out[k] = rgba[k];
  out[3] = float(rgba[3] * opacity);
}

// An outline in root space cut to the viewports around it that clip (svg.h, clipContours);
// curves first made quadratics within the drawing's tolerance.
void clipToViewports(const Importer& im, Outline& o) {
  if (im.clips.empty() || o.contours.empty()) return;
  o = cubicsToQuadratics(o, im.drawing.tolerance);
  for (const svg::ClipQuad& q : im.clips) svg::clipContours(o.contours, q);
}

// The path cut into the element's dashes (svg.h, dashPath). A pattern that would make more
// than kMaxDashes dashes is drawn solid, with a warning.
constexpr double kMaxDashes = 100000;
Path dashed(Importer& im, const Style& s, const Path& path, double tolerance, int line) {
  if (s.dashes.empty()) return path;
  double period = 0, hull = 0;  // the control polygons' length bounds the path's
  for (double v : s.dashes) period += v;
  for (const Subpath& sp : path)
    for (const Segment& g : sp.segments) {
      const int n = g.kind == Segment::Line ? 1 : g.kind == Segment::Quadratic ? 2 : 3;
      for (int k = 0; k < n; ++k) hull += length(g.p[k + 1] - g.p[k]);
    }
  if ((hull / period + double(path.size())) * double(s.dashes.size()) > kMaxDashes) {
    im.invalid(line, "stroke-dasharray", "more than " + std::to_string(int(kMaxDashes)) + " dashes, drawn solid");
    return path;
  }
  return svg::dashPath(path, s.dashes, s.dashOffset, tolerance);
}

// The fill of a path: every subpath with segments closed by a line back to its start.
std::vector<Contour> fillContours(const Path& path) {
  std::vector<Contour> contours;
  for (const Subpath& sp : path) {
    if (sp.segments.empty()) continue;
    Contour c{sp.segments};
    const Vec2 end = c.segments.back().end();
    if (end.x != sp.start.x || end.y != sp.start.y) c.segments.push_back({Segment::Line, {end, sp.start, {}, {}}});
    contours.push_back(std::move(c));
  }
  return contours;
}

Affine inverse(const Affine& m) {
  const double det = m.a * m.d - m.b * m.c;
  return {m.d / det, -m.b / det, -m.c / det, m.a / det, (m.c * m.f - m.d * m.e) / det, (m.b * m.e - m.a * m.f) / det};
}

// ---- gradients (SVG 1.1 §13.2, SVG 2 §14.4) ---------------------------------------------------

// A gradient element and the ones it inherits from through href / xlink:href (SVG 1.1
// §13.2.2: attributes not given and, when it has no stops of its own, the stops), nearest
// first. A reference to something that is not a gradient or to nothing ends it with a
// warning; one back into the chain is an error (SVG 1.1 §5.3.1 "circular references"), so the
// chain is returned empty and nothing is painted, as librsvg does.
std::vector<const tinyxml2::XMLElement*> gradientChain(Importer& im, const tinyxml2::XMLElement* el) {
  std::vector<const tinyxml2::XMLElement*> chain{el};
  for (;;) {
    const tinyxml2::XMLElement* last = chain.back();
    const char* href = nullptr;
    const char* attribute = "href";
    for (const tinyxml2::XMLAttribute* a = last->FirstAttribute(); a && !href; a = a->Next())
      if (localName(a->Name()) == "href") href = a->Value(), attribute = a->Name();
    if (!href) return chain;
    const std::string_view ref = svg::trim(href);
    const int line = attributeLine(last, attribute);
    const auto it = ref.size() > 1 && ref[0] == '#' ? im.ids.find(std::string(ref.substr(1))) : im.ids.end();
    if (it == im.ids.end() || !isGradient(localName(it->second->Name()))) {
      im.invalid(line, attribute, "'" + std::string(ref) + "' is not a gradient of this file, nothing inherited");
      return chain;
    }
    if (std::find(chain.begin(), chain.end(), it->second) != chain.end()) {
      im.invalid(line, attribute, "'" + std::string(ref) + "' refers back to itself, the gradient not painted");
      return {};
    }
    chain.push_back(it->second);
  }
}

// The first element of the chain that has `name`, and its value (nullptr: none has it).
std::pair<const tinyxml2::XMLElement*, const char*> chainAttribute(
    const std::vector<const tinyxml2::XMLElement*>& chain, const char* name) {
  for (const tinyxml2::XMLElement* e : chain)
    if (const char* v = e->Attribute(name)) return {e, v};
  return {nullptr, nullptr};
}

// A coordinate attribute of the chain: with objectBoundingBox a number or a percentage of
// the box (a fraction), with userSpaceOnUse a length (percentages of the viewport along
// `axis`). Absent or invalid (reported): `out` unchanged.
void gradientLength(Importer& im, const std::vector<const tinyxml2::XMLElement*>& chain, const char* name,
                    bool boundingBox, Axis axis, bool nonNegative, double& out) {
  const auto [el, v] = chainAttribute(chain, name);
  if (!v) return;
  std::string why;
  svg::Length l;
  double x = 0;
  bool ok;
  if (boundingBox) {
    ok = svg::parseLength(v, l) && (l.unit == svg::Unit::Px || l.unit == svg::Unit::Percent);
    x = l.unit == svg::Unit::Percent ? l.value / 100 : l.value;
    if (!ok) why = "expected a number or a percentage, got '" + std::string(svg::trim(v)) + "'";
    else if (nonNegative && x < 0) ok = false, why = "negative value '" + std::string(svg::trim(v)) + "'";
  } else {
    ok = parseLengthValue(im, svg::trim(v), 16, axis, nonNegative, x, why);
  }
  if (ok) out = x;
  else im.invalid(attributeLine(el, name), name, why + ", ignored");
}

// The stops of the first element of the chain that has any (SVG 1.1 §13.2.4): offset (a number
// or a percentage, clamped to 0..1 and to at least the previous stop's), stop-color and
// stop-opacity as attributes, in `style` or in a sheet (currentColor: the stop's `color`).
std::vector<GradientStop> gradientStops(Importer& im, const std::vector<const tinyxml2::XMLElement*>& chain) {
  std::vector<GradientStop> stops;
  for (const tinyxml2::XMLElement* e : chain) {
    for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (localName(c->Name()) != "stop") continue;
      GradientStop& st = stops.emplace_back();
      if (const char* v = c->Attribute("offset")) {
        svg::Length l;
        if (svg::parseLength(v, l) && (l.unit == svg::Unit::Px || l.unit == svg::Unit::Percent))
          st.offset = std::clamp(l.unit == svg::Unit::Percent ? l.value / 100 : l.value, 0.0, 1.0);
        else
          im.invalid(attributeLine(c, "offset"), "offset",
                     "expected a number or a percentage, got '" + std::string(svg::trim(v)) + "', 0 used");
      }
      if (stops.size() > 1) st.offset = std::max(st.offset, stops[stops.size() - 2].offset);
      const Declarations d(c, im.sheet);
      using Rgba = std::array<float, 4>;
      Rgba color{0, 0, 0, 1}, stopColor{0, 0, 0, 1};
      cascade(im, d, "color", color, color, [&](std::string_view v, int, Rgba& out, std::string& why) {
        return svg::parseColor(v, out.data()) ? true : (why = colourError(v), false);
      });
      cascade(im, d, "stop-color", stopColor, stopColor, [&](std::string_view v, int, Rgba& out, std::string& why) {
        if (svg::equalsIgnoringCase(v, "currentColor")) return out = color, true;
        return svg::parseColor(v, out.data()) ? true : (why = colourError(v), false);
      });
      double opacity = 1;
      cascade(im, d, "stop-opacity", 1.0, opacity,
              [](std::string_view v, int, double& out, std::string& why) { return parseAlpha(v, out, why); });
      for (int k = 0; k < 4; ++k) st.color[k] = stopColor[k];
      st.color[3] = float(stopColor[3] * opacity);
    }
    if (!stops.empty()) break;
  }
  return stops;
}

// What a gradient paints on an element: nothing, one colour (a gradient of one stop, or of
// zero length: SVG 1.1 §13.2.2-3, the last stop's), or the gradient.
struct GradientPaint {
  enum Kind : uint8_t { Nothing, Solid, Varying } kind = Nothing;
  float color[4] = {0, 0, 0, 0};
  Gradient gradient;
};

// The geometry of the gradient in its units: x1 y1 x2 y2 (linear), cx cy r fx fy fr (radial).
void gradientGeometry(Importer& im, const std::vector<const tinyxml2::XMLElement*>& chain, bool bbox, Gradient& g) {
  // Defaults are fractions of the box or of the viewport (SVG 1.1 §13.2.2-3).
  auto len = [&](const char* name, Axis axis, bool nonNegative, double& out, double fraction) {
    out = bbox ? fraction : fraction * im.percentBase(axis);
    gradientLength(im, chain, name, bbox, axis, nonNegative, out);
  };
  if (g.kind == Gradient::Kind::Linear) {
    len("x1", Axis::X, false, g.x1, 0);
    len("y1", Axis::Y, false, g.y1, 0);
    len("x2", Axis::X, false, g.x2, 1);
    len("y2", Axis::Y, false, g.y2, 0);
    return;
  }
  len("cx", Axis::X, false, g.cx, 0.5);
  len("cy", Axis::Y, false, g.cy, 0.5);
  len("r", Axis::Diagonal, true, g.r, 0.5);
  g.fx = g.cx, g.fy = g.cy;
  gradientLength(im, chain, "fx", bbox, Axis::X, false, g.fx);
  gradientLength(im, chain, "fy", bbox, Axis::Y, false, g.fy);
  len("fr", Axis::Diagonal, true, g.fr, 0);
}

// Resolves the gradient `el` for an element of style `s` whose bounding box in its user
// space is `box` (objectBoundingBox units), its geometry and stops taken through href.
GradientPaint resolveGradient(Importer& im, const tinyxml2::XMLElement* el, const Style& s, const detail::Box& box) {
  GradientPaint out;
  const std::vector<const tinyxml2::XMLElement*> chain = gradientChain(im, el);
  if (chain.empty()) return out;
  Gradient& g = out.gradient;
  g.kind = localName(el->Name()) == "radialGradient" ? Gradient::Kind::Radial : Gradient::Kind::Linear;
  bool bbox = true;
  if (const auto [e, v] = chainAttribute(chain, "gradientUnits"); v) {
    const std::string_view u = svg::trim(v);
    bbox = u != "userSpaceOnUse";
    if (bbox && u != "objectBoundingBox")
      im.invalid(attributeLine(e, "gradientUnits"), "gradientUnits",
                 "unknown value '" + std::string(u) + "', objectBoundingBox used");
  }
  Affine transform;
  if (const auto [e, v] = chainAttribute(chain, "gradientTransform"); v) {
    Expected<Affine> m = svg::parseTransform(v);
    if (m) transform = *m;
    else im.invalid(attributeLine(e, "gradientTransform"), "gradientTransform", m.error() + ", the attribute ignored");
  }
  if (const auto [e, v] = chainAttribute(chain, "spreadMethod"); v) {
    const std::string_view m = svg::trim(v);
    if (m == "reflect") g.spread = Gradient::Spread::Reflect;
    else if (m == "repeat") g.spread = Gradient::Spread::Repeat;
    else if (m != "pad")
      im.invalid(attributeLine(e, "spreadMethod"), "spreadMethod", "unknown value '" + std::string(m) + "', pad used");
  }
  gradientGeometry(im, chain, bbox, g);
  g.stops = gradientStops(im, chain);
  if (g.stops.empty()) return out;                                // no stops: as if none (SVG 1.1 §13.2.4)
  if (bbox && !(box.x1 > box.x0 && box.y1 > box.y0)) return out;  // no box: not rendered (SVG 2 §8.10)
  const bool zeroLength = g.kind == Gradient::Kind::Linear ? g.x1 == g.x2 && g.y1 == g.y2 : g.r == 0;
  if (g.stops.size() == 1 || zeroLength) {
    out.kind = GradientPaint::Solid;
    std::copy(g.stops.back().color, g.stops.back().color + 4, out.color);
    return out;
  }
  // SVG 1.1 §13.2.3: a focal point outside the end circle is moved onto it (fr = 0 only).
  if (g.kind == Gradient::Kind::Radial && g.fr == 0) {
    const double dx = g.fx - g.cx, dy = g.fy - g.cy, d = std::hypot(dx, dy);
    if (d > g.r) g.fx = g.cx + dx * g.r / d, g.fy = g.cy + dy * g.r / d;
  }
  const Affine units = bbox ? Affine{box.x1 - box.x0, 0, 0, box.y1 - box.y0, box.x0, box.y0} : Affine{};
  const Affine toRoot = s.ctm * units * transform;
  if (!(std::abs(toRoot.a * toRoot.d - toRoot.b * toRoot.c) > 0)) return out;  // singular: nothing
  const Affine m = inverse(toRoot);
  g.toGradient = {m.a, m.b, m.c, m.d, m.e, m.f};
  out.kind = GradientPaint::Varying;
  return out;
}

// Paints `shape` with `p` for an element of style `s` (opacity: the product of its opacities);
// false: nothing to draw. `path` gives the bounding box of objectBoundingBox gradients.
bool paintShape(Importer& im, const Paint& p, const Style& s, double opacity, const Path& path, VectorShape& shape) {
  if (p.kind != Paint::Server) {
    paintColor(p, s, opacity, shape.color);
    return true;
  }
  Outline geometry;
  geometry.contours = fillContours(path);
  const bool wasMuted = im.muted;
  im.muted |= !im.gradientsRead.insert(p.server).second;  // each invalid value reported once
  const GradientPaint g = resolveGradient(im, p.server, s, svg::outlineBounds(geometry));
  im.muted = wasMuted;
  if (g.kind == GradientPaint::Nothing) return false;
  if (g.kind == GradientPaint::Solid) {
    std::copy(g.color, g.color + 4, shape.color);
    shape.color[3] = float(shape.color[3] * opacity);
    return true;
  }
  shape.gradient = g.gradient;
  shape.color[0] = shape.color[1] = shape.color[2] = 1;
  shape.color[3] = float(opacity);
  return true;
}

// The element's fill and stroke as shapes, from its geometry in its own user space.
void addShapes(Importer& im, const Style& s, const Path& path, int line) {
  if (im.boxesWanted > 0) im.geometry.push_back(transformed(fillContours(path), s.ctm, s.fillRule));
  if (!s.visible) return;
  if (s.fill.kind != Paint::None) {
    Outline o = transformed(fillContours(path), s.ctm, s.fillRule);
    clipToViewports(im, o);
    VectorShape shape;
    if (!o.contours.empty() && paintShape(im, s.fill, s, s.fillOpacity * s.opacity, path, shape)) {
      shape.outline = std::move(o);
      shape.line = line;
      im.drawing.shapes.push_back(std::move(shape));
    }
  }
  if (s.stroke.kind != Paint::None && s.strokeStyle.width > 0) {
    const double local = im.drawing.tolerance / svg::maxScale(s.ctm);
    Outline o = strokePath(dashed(im, s, path, local, line), s.strokeStyle, local);
    o = transformed(std::move(o.contours), s.ctm, FillRule::NonZero);
    clipToViewports(im, o);
    VectorShape shape;
    if (!o.contours.empty() && paintShape(im, s.stroke, s, s.strokeOpacity * s.opacity, path, shape)) {
      shape.outline = std::move(o);
      shape.stroke = true;
      shape.line = line;
      im.drawing.shapes.push_back(std::move(shape));
    }
  }
}

void rectPath(Importer& im, const tinyxml2::XMLElement* el, const Style& s, double tol, Path& path) {
  double x = 0, y = 0, w = 0, h = 0, rx = -1, ry = -1;
  lengthAttr(im, el, "x", s, Axis::X, false, x);
  lengthAttr(im, el, "y", s, Axis::Y, false, y);
  lengthAttr(im, el, "width", s, Axis::X, true, w);
  lengthAttr(im, el, "height", s, Axis::Y, true, h);
  lengthAttr(im, el, "rx", s, Axis::X, true, rx, true);
  lengthAttr(im, el, "ry", s, Axis::Y, true, ry, true);
  if (w <= 0 || h <= 0) return;  // disables rendering (§9.2)
  // §9.2: an unspecified radius takes the other's value; both at most half the side.
  if (rx < 0) rx = ry;
  if (ry < 0) ry = rx;
  rx = std::clamp(rx, 0.0, w / 2);
  ry = std::clamp(ry, 0.0, h / 2);
  Subpath sp{{x + rx, y}, {}, true};
  Vec2 pen = sp.start;
  auto lineTo = [&](Vec2 p) {
    if (p.x != pen.x || p.y != pen.y) sp.segments.push_back({Segment::Line, {pen, p, {}, {}}});
    pen = p;
  };
  auto corner = [&](Vec2 p) {
    appendArc(sp.segments, pen, rx, ry, 0, false, true, p, tol);
    pen = p;
  };
  lineTo({x + w - rx, y});
  corner({x + w, y + ry});
  lineTo({x + w, y + h - ry});
  corner({x + w - rx, y + h});
  lineTo({x + rx, y + h});
  corner({x, y + h - ry});
  lineTo({x, y + ry});
  corner({x + rx, y});
  path.push_back(std::move(sp));
}

// polyline and polygon: the coordinate pairs before an error (SVG 2 §10.6: as path data).
void polyPath(Importer& im, const tinyxml2::XMLElement* el, bool closed, Path& path) {
  std::vector<double> v;
  const char* pts = el->Attribute("points");
  if (!pts) return;
  size_t bad = 0;
  const int line = attributeLine(el, "points");
  if (!svg::parseNumberList(pts, v, &bad))
    im.invalid(line, "points",
               "expected a number at character " + std::to_string(bad + 1) + ", drawn up to the last pair before it");
  else if (v.size() % 2) im.invalid(line, "points", "an odd number of coordinates, the last one ignored");
  if (v.size() < 4) return;
  Subpath sp{{v[0], v[1]}, {}, closed};
  Vec2 pen = sp.start;
  for (size_t i = 2; i + 1 < v.size(); i += 2) {
    sp.segments.push_back({Segment::Line, {pen, {v[i], v[i + 1]}, {}, {}}});
    pen = {v[i], v[i + 1]};
  }
  if (sp.closed) sp.segments.push_back({Segment::Line, {pen, sp.start, {}, {}}});
  path.push_back(std::move(sp));
}

// Basic shapes (SVG 1.1 §9) as paths in the element's user space.
void shapePath(Importer& im, const tinyxml2::XMLElement* el, std::string_view tag, const Style& s, double tol,
               Path& path) {
  double cx = 0, cy = 0;
  auto ellipse = [&](double erx, double ery) {
    Subpath sp{{cx + erx, cy}, {}, true};
    appendEllipseArc(sp.segments, {cx, cy}, erx, ery, 0, 0, 2 * std::numbers::pi, tol);
    sp.segments.back().p[2] = sp.start;
    path.push_back(std::move(sp));
  };
  if (tag == "rect") {
    rectPath(im, el, s, tol, path);
  } else if (tag == "circle" || tag == "ellipse") {
    lengthAttr(im, el, "cx", s, Axis::X, false, cx);
    lengthAttr(im, el, "cy", s, Axis::Y, false, cy);
    double rx = 0, ry = 0;
    if (tag == "circle") {
      lengthAttr(im, el, "r", s, Axis::Diagonal, true, rx);
      ry = rx;
    } else {
      // SVG 2 §10.4: rx and ry default to auto, which takes the other's value.
      rx = ry = -1;
      lengthAttr(im, el, "rx", s, Axis::X, true, rx, true);
      lengthAttr(im, el, "ry", s, Axis::Y, true, ry, true);
      if (rx < 0) rx = ry;
      if (ry < 0) ry = rx;
    }
    if (rx > 0 && ry > 0) ellipse(rx, ry);
  } else if (tag == "line") {
    double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
    lengthAttr(im, el, "x1", s, Axis::X, false, x1);
    lengthAttr(im, el, "y1", s, Axis::Y, false, y1);
    lengthAttr(im, el, "x2", s, Axis::X, false, x2);
    lengthAttr(im, el, "y2", s, Axis::Y, false, y2);
    path.push_back({{x1, y1}, {{Segment::Line, {{x1, y1}, {x2, y2}, {}, {}}}}, false});
  } else if (tag == "polyline" || tag == "polygon") {
    polyPath(im, el, tag == "polygon", path);
  } else if (tag == "path") {
    const char* d = el->Attribute("d");
    if (!d) return;
    std::string error;
    path = svg::parsePathData(d, tol, &error);
    if (!error.empty()) im.invalid(attributeLine(el, "d"), "d", error + ", drawn up to the last segment before it");
  }
}

// The feature an element we do not draw stands for.
std::string unsupportedElement(std::string_view tag) {
  if (tag == "pattern") return "patterns";
  if (tag == "filter") return "filters";
  if (tag == "text") return "text";
  if (tag == "mask") return "masks";
  return "<" + std::string(tag) + ">";
}

// Limits that keep a file of <use> chains from multiplying without end (each use may draw a
// group of uses...): elements drawn through <use> in all, and elements nested while drawing.
constexpr size_t kMaxInstanced = 100000;
constexpr int kMaxDepth = 256;

// Conditional processing (SVG 1.1 §5.8.3-§5.8.5, as librsvg evaluates it): requiredExtensions
// passes only when empty (no extension is supported); requiredFeatures when empty or every
// feature string is one of SVG 1.1's (http://www.w3.org/TR/SVG11/feature#...); systemLanguage
// when one of its comma-separated tags equals one of SvgOptions::languages or starts with
// one followed by '-' (ASCII case-insensitive).
bool conditionsPass(const Importer& im, const tinyxml2::XMLElement* el) {
  auto words = [](std::string_view v, char sep) {
    std::vector<std::string_view> out;
    for (size_t at = 0; at <= v.size();) {
      size_t end = sep == ' ' ? v.find_first_of(" \t\r\n", at) : v.find(sep, at);
      if (end == std::string_view::npos) end = v.size();
      if (const std::string_view w = svg::trim(v.substr(at, end - at)); !w.empty()) out.push_back(w);
      at = end + 1;
    }
    return out;
  };
  if (const char* v = el->Attribute("requiredExtensions"); v && !words(v, ' ').empty()) return false;
  if (const char* v = el->Attribute("requiredFeatures"))
    for (std::string_view f : words(v, ' '))
      if (f.substr(0, 35) != "http://www.w3.org/TR/SVG11/feature#") return false;
  if (const char* v = el->Attribute("systemLanguage")) {
    for (std::string_view tag : words(v, ','))
      for (const std::string& lang : im.languages)
        if (svg::equalsIgnoringCase(tag, lang) || (tag.size() > lang.size() && tag[lang.size()] == '-' &&
                                                   svg::equalsIgnoringCase(tag.substr(0, lang.size()), lang)))
          return true;
    return false;
  }
  return true;
}

// A viewBox attribute: x y width height with positive sizes that fitViewBox can place in float
// pixels (sizes of at least kMinViewBoxSize, corners within kMaxViewBoxOffset sizes of the
// origin: beyond that the placement overflows a float). Else reported and ignored.
std::optional<std::array<double, 4>> readViewBox(Importer& im, const tinyxml2::XMLElement* el) {
  const char* vb = el->Attribute("viewBox");
  if (!vb) return std::nullopt;
  std::vector<double> v;
  const std::string text(svg::trim(vb));
  if (!svg::parseNumberList(vb, v) || v.size() != 4 || !(v[2] > 0) || !(v[3] > 0)) {
    im.invalid(attributeLine(el, "viewBox"), "viewBox",
               "expected x y width height with positive sizes, got '" + text + "', ignored");
  } else if (v[2] < kMinViewBoxSize || v[3] < kMinViewBoxSize || std::abs(v[0]) > kMaxViewBoxOffset * v[2] ||
             std::abs(v[1]) > kMaxViewBoxOffset * v[3]) {
    im.invalid(attributeLine(el, "viewBox"), "viewBox", "'" + text + "' out of range, ignored");
  } else {
    return std::array<double, 4>{v[0], v[1], v[2], v[3]};
  }
  return std::nullopt;
}

svg::AspectRatio readAspectRatio(Importer& im, const tinyxml2::XMLElement* el) {
  svg::AspectRatio par;
  if (const char* v = el->Attribute("preserveAspectRatio")) {
    std::string why;
    if (!svg::parseAspectRatio(v, par, why))
      im.invalid(attributeLine(el, "preserveAspectRatio"), "preserveAspectRatio", why + ", xMidYMid meet used");
  }
  return par;
}

void element(Importer& im, const tinyxml2::XMLElement* c, const Style& parent, const tinyxml2::XMLElement* use);

void children(Importer& im, const tinyxml2::XMLElement* el, const Style& s) {
  for (const tinyxml2::XMLElement* c = el->FirstChildElement(); c; c = c->NextSiblingElement())
    element(im, c, s, nullptr);
}

// A new viewport: a nested <svg> (SVG 1.1 §7.9), or a <symbol> or <svg> drawn by `use` (§5.6:
// the use's width and height, when given, replace the element's; a symbol's default to 100%).
// x, y, width, height are lengths of the parent viewport; the viewBox maps into the rectangle
// by preserveAspectRatio; percentages inside refer to the viewBox (else the rectangle); with
// overflow hidden or scroll (the UA style sheet's default for both) what lies outside the
// rectangle is clipped.
void viewport(Importer& im, const tinyxml2::XMLElement* el, const tinyxml2::XMLElement* use, const Declarations& d,
              Style s) {
  const bool symbol = localName(el->Name()) == "symbol";
  double x = 0, y = 0, w = im.viewportW, h = im.viewportH;
  if (!symbol) {
    lengthAttr(im, el, "x", s, Axis::X, false, x);
    lengthAttr(im, el, "y", s, Axis::Y, false, y);
  }
  lengthAttr(im, el, "width", s, Axis::X, true, w);
  lengthAttr(im, el, "height", s, Axis::Y, true, h);
  if (use) {
    lengthAttr(im, use, "width", s, Axis::X, true, w);
    lengthAttr(im, use, "height", s, Axis::Y, true, h);
  }
  if (!(w > 0) || !(h > 0)) return;  // a zero-sized viewport disables rendering
  const std::optional<std::array<double, 4>> vb = readViewBox(im, el);
  const svg::AspectRatio par = readAspectRatio(im, el);
  const Affine outer = s.ctm;
  s.ctm = outer * (vb ? svg::viewBoxTransform(*vb, par, x, y, w, h) : Affine{1, 0, 0, 1, x, y});
  const double saveW = im.viewportW, saveH = im.viewportH;
  im.viewportW = vb ? (*vb)[2] : w;
  im.viewportH = vb ? (*vb)[3] : h;
  const char* overflow = d.get("overflow");
  const bool clip = !overflow || !(svg::equalsIgnoringCase(svg::trim(overflow), "visible") ||
                                   svg::equalsIgnoringCase(svg::trim(overflow), "auto"));
  if (clip)
    im.clips.push_back({outer.apply({x, y}), outer.apply({x + w, y}), outer.apply({x + w, y + h}),
                        outer.apply({x, y + h})});
  children(im, el, s);
  if (clip) im.clips.pop_back();
  im.viewportW = saveW;
  im.viewportH = saveH;
}

// The element a <use> points at (SVG 2 §5.6: href, else xlink:href; only "#id" of this file).
const tinyxml2::XMLElement* useTarget(Importer& im, const tinyxml2::XMLElement* use) {
  const char* href = use->Attribute("href");
  const char* attribute = "href";
  for (const tinyxml2::XMLAttribute* a = use->FirstAttribute(); a && !href; a = a->Next())
    if (localName(a->Name()) == "href") href = a->Value(), attribute = a->Name();
  if (!href) return nullptr;  // nothing to draw, as SVG 2 has it
  const std::string_view ref = svg::trim(href);
  const int line = attributeLine(use, attribute);
  if (ref.empty() || ref[0] != '#') {
    im.unsupported(line, attribute, "references to other files");
    return nullptr;
  }
  const auto it = im.ids.find(std::string(ref.substr(1)));
  if (it == im.ids.end()) {
    im.invalid(line, attribute, "no element with id '" + std::string(ref.substr(1)) + "', nothing drawn");
    return nullptr;
  }
  if (std::find(im.instancing.begin(), im.instancing.end(), it->second) != im.instancing.end()) {
    im.invalid(line, attribute, "'" + std::string(ref) + "' refers to itself through <use>, not drawn again");
    return nullptr;
  }
  return it->second;
}

// What the target of a <use> inherits: the use's style, with translate(x, y) after its transform.
Style useStyle(Importer& im, const tinyxml2::XMLElement* use, const Style& s) {
  double x = 0, y = 0;
  lengthAttr(im, use, "x", s, Axis::X, false, x);
  lengthAttr(im, use, "y", s, Axis::Y, false, y);
  Style inner = s;
  inner.ctm = s.ctm * Affine{1, 0, 0, 1, x, y};
  return inner;
}

// <use> (SVG 1.1 §5.6): the element drawn as if it were a child of the use, inheriting from
// it, with the use's transform followed by translate(x, y). Style sheet rules still match the
// element where it stands in the file (they did already, the element is the same).
void instantiate(Importer& im, const tinyxml2::XMLElement* use, const Style& s) {
  const tinyxml2::XMLElement* target = useTarget(im, use);
  if (!target) return;
  if (im.instanced > kMaxInstanced) {
    im.unsupported(use->GetLineNum(), "", "more than " + std::to_string(kMaxInstanced) + " elements through <use>");
    return;
  }
  im.instancing.push_back(target);
  element(im, target, useStyle(im, use, s), use);
  im.instancing.pop_back();
}

// <switch> (SVG 1.1 §5.8.2): the first direct child whose conditions pass (conditionsPass),
// whatever it is (one that is display: none or not drawn still counts), and nothing else.
void switchChild(Importer& im, const tinyxml2::XMLElement* sw, const Style& s) {
  for (const tinyxml2::XMLElement* c = sw->FirstChildElement(); c; c = c->NextSiblingElement())
    if (conditionsPass(im, c)) {
      element(im, c, s, nullptr);
      return;
    }
}

// Whether the bounding boxes (control points included) of two shapes from `first` on overlap;
// past kMaxCompared shapes, assumed so.
bool shapesOverlap(const std::vector<VectorShape>& shapes, size_t first) {
  constexpr size_t kMaxCompared = 256;
  if (shapes.size() - first > kMaxCompared) return true;
  std::vector<std::array<double, 4>> boxes;
  for (size_t k = first; k < shapes.size(); ++k) {
    std::array<double, 4> b{1e300, 1e300, -1e300, -1e300};
    for (const Contour& c : shapes[k].outline.contours)
      for (const Segment& g : c.segments)
        for (int i = 0; i <= (g.kind == Segment::Line ? 1 : g.kind == Segment::Quadratic ? 2 : 3); ++i)
          b = {std::min(b[0], g.p[i].x), std::min(b[1], g.p[i].y), std::max(b[2], g.p[i].x), std::max(b[3], g.p[i].y)};
    for (const auto& o : boxes)
      if (b[0] < o[2] && o[0] < b[2] && b[1] < o[3] && o[1] < b[3]) return true;
    boxes.push_back(b);
  }
  return false;
}

bool isShape(std::string_view tag) {
  return tag == "path" || tag == "rect" || tag == "circle" || tag == "ellipse" || tag == "line" || tag == "polyline" ||
         tag == "polygon";
}

bool isContainer(std::string_view tag) {
  return tag == "g" || tag == "a" || tag == "switch" || tag == "use" || tag == "svg" || tag == "symbol";
}

bool displayNone(const Declarations& d) {
  const char* display = d.get("display");
  return display && svg::equalsIgnoringCase(svg::trim(display), "none");
}

// An element's style over the inherited `parent`: font-size first (the em of its lengths), the
// other properties, then its transform after the parent's.
Style elementStyle(Importer& im, const Declarations& d, const Style& parent) {
  Style s = parent;
  applyFontSize(im, d, parent, s);
  applyStyle(im, d, parent, s);
  if (const char* t = d.el->Attribute("transform")) {
    Expected<Affine> m = svg::parseTransform(t);
    if (m) s.ctm = parent.ctm * *m;
    else im.invalid(attributeLine(d.el, "transform"), "transform", m.error() + ", the attribute ignored");
  }
  return s;
}

// ---- clip paths (CSS Masking 1 §6, SVG 1.1 §14.3) and group opacity (SVG 1.1 §14.5) ----------

// The element of this file that `url` (url(#id), the id maybe quoted) names, where it is a
// <tag>; else nullptr, reported: a reference to another file as unsupported, one to no
// element or to another kind as invalid ("..., <ignored>").
const tinyxml2::XMLElement* urlTarget(Importer& im, int line, std::string_view attribute, std::string_view url,
                                      std::string_view tag, const std::string& ignored) {
  std::string_view ref = svg::trim(url.substr(4, url.size() - 5));
  if (ref.size() >= 2 && (ref[0] == '"' || ref[0] == '\'') && ref.back() == ref[0])
    ref = svg::trim(ref.substr(1, ref.size() - 2));
  if (ref.empty() || ref[0] != '#') {
    im.unsupported(line, attribute, "references to other files");
    return nullptr;
  }
  const auto it = im.ids.find(std::string(ref.substr(1)));
  if (it == im.ids.end() || localName(it->second->Name()) != tag) {
    im.invalid(line, attribute,
               "'" + std::string(ref) + "' " +
                   (it == im.ids.end() ? "names no element" : "is not a <" + std::string(tag) + ">") + ", " + ignored);
    return nullptr;
  }
  return it->second;
}

// clip-path="url(#id)" of a <clipPath> of this file.
struct ClipRef {
  const tinyxml2::XMLElement* el = nullptr;
  bool boundingBox = false;  // clipPathUnits="objectBoundingBox"
  int line = 0;              // of the clip-path declaration
};

// The element's clip-path: none, or a reference to a <clipPath>. Anything else is reported and
// the element drawn unclipped (CSS Masking 1 §6.1: a reference that is not valid, to nothing
// or to an element that is not a clipPath, is as if clip-path had not been given).
std::optional<ClipRef> clipReference(Importer& im, const Declarations& d) {
  std::string value;
  int line = d.el->GetLineNum();
  d.each("clip-path", [&](std::string_view v, int at) { value = v, line = at; });
  if (value.empty() || svg::equalsIgnoringCase(value, "none")) return std::nullopt;
  std::string_view ref = value;
  if (!svg::equalsIgnoringCase(ref.substr(0, 4), "url(") || ref.back() != ')') {
    im.unsupported(line, "clip-path", "clip-path shapes (only url(#id) is read)");
    return std::nullopt;
  }
  const tinyxml2::XMLElement* el = urlTarget(im, line, "clip-path", ref, "clipPath", "not clipped");
  if (!el) return std::nullopt;
  ClipRef out{el, false, line};
  if (const char* units = el->Attribute("clipPathUnits")) {
    const std::string_view u = svg::trim(units);
    out.boundingBox = u == "objectBoundingBox";
    if (!out.boundingBox && u != "userSpaceOnUse" && !im.clipsEvaluated.count(el))
      im.invalid(attributeLine(el, "clipPathUnits"), "clipPathUnits",
                 "unknown value '" + std::string(u) + "', userSpaceOnUse used");
  }
  return out;
}

// The bounding box of root-space outlines in the user space of `ctm` (SVG 2 §8.10 "object
// bounding box": the fill geometry, strokes and clips left out); x0 > x1 when there is none.
detail::Box localBox(const std::vector<Outline>& outlines, size_t first, const Affine& ctm) {
  detail::Box b{1e300, 1e300, -1e300, -1e300};
  const Affine inv = inverse(ctm);
  for (size_t k = first; k < outlines.size(); ++k) {
    const detail::Box g = svg::outlineBounds(transformed(outlines[k].contours, inv, FillRule::NonZero));
    b = {std::min(b.x0, g.x0), std::min(b.y0, g.y0), std::max(b.x1, g.x1), std::max(b.y1, g.y1)};
  }
  return b;
}

// ---- filter: Gaussian blurs ---------------------------------------------------------------

// A filter this importer draws: one Gaussian blur of the element (Filter Effects 1 §9.16
// feGaussianBlur of SourceGraphic, the only primitive of a <filter>; or the CSS function
// blur(length), §7.1), standard deviations in the element's user space (or fractions of its
// bounding box: primitiveUnits="objectBoundingBox").
struct Blur {
  double sx = 0, sy = 0;
  bool boundingBox = false;
  int line = 0;  // of the filter declaration
};

bool anyBlurred(const std::vector<VectorShape>& shapes, size_t first) {
  return std::any_of(shapes.begin() + std::ptrdiff_t(first), shapes.end(),
                     [](const VectorShape& sh) { return sh.blur > 0; });
}

// The blur of a <filter>: its one primitive, an feGaussianBlur of SourceGraphic. Anything else
// is reported once and nullopt returned (the element is drawn unfiltered).
std::optional<Blur> filterElementBlur(Importer& im, const tinyxml2::XMLElement* f, int line) {
  std::vector<const tinyxml2::XMLElement*> primitives;
  std::string names;
  for (const tinyxml2::XMLElement* p = f->FirstChildElement(); p; p = p->NextSiblingElement()) {
    const std::string_view t = localName(p->Name());
    if (t.substr(0, 2) != "fe") continue;  // <desc>, <title>, foreign elements
    primitives.push_back(p);
    if (names.find(std::string(t)) == std::string::npos) names += (names.empty() ? "" : ", ") + std::string(t);
  }
  const char* in = primitives.size() == 1 ? primitives[0]->Attribute("in") : nullptr;
  const bool blur = primitives.size() == 1 && localName(primitives[0]->Name()) == "feGaussianBlur";
  if (blur && in && svg::trim(in) != "SourceGraphic") names += " of " + std::string(svg::trim(in));
  if (!blur || (in && svg::trim(in) != "SourceGraphic")) {
    im.unsupported(line, "filter",
                   "filters other than one feGaussianBlur of the SourceGraphic (" + (names.empty() ? "none" : names) +
                       ")");
    return std::nullopt;
  }
  Blur b{0, 0, false, line};
  if (const char* u = f->Attribute("primitiveUnits")) b.boundingBox = svg::trim(u) == "objectBoundingBox";
  const char* sd = primitives[0]->Attribute("stdDeviation");
  std::vector<double> v;
  if (sd &&
      (!svg::parseNumberList(sd, v) || v.empty() || v.size() > 2 || !std::isfinite(v[0]) || !std::isfinite(v.back()))) {
    im.invalid(attributeLine(primitives[0], "stdDeviation"), "stdDeviation",
               "expected one or two numbers, got '" + std::string(sd) + "', not blurred");
    return std::nullopt;
  }
  if (v.empty()) return std::nullopt;  // initial value 0: the blur is disabled (§9.16)
  b.sx = v[0], b.sy = v.back();
  return b;
}

// The element's filter (Filter Effects 1 §5.2): none; url(#id) of a <filter> whose only
// primitive is a Gaussian blur; blur(length). A reference to nothing or to another element
// is ignored with a warning (the element drawn unfiltered, as §5.2 says); other filters are
// reported as unsupported. A blur of 0 (or less, §9.16: disabled) is none.
std::optional<Blur> filterBlur(Importer& im, const Declarations& d) {
  std::string value;
  int line = d.el->GetLineNum();
  d.each("filter", [&](std::string_view v, int at) { value = v, line = at; });
  std::string_view v = svg::trim(value);
  if (v.empty() || svg::equalsIgnoringCase(v, "none")) return std::nullopt;
  std::optional<Blur> out;
  if (svg::equalsIgnoringCase(v.substr(0, 5), "blur(") && v.back() == ')') {
    const std::string_view arg = svg::trim(v.substr(5, v.size() - 6));
    double sigma = 0;
    std::string why;
    if (!arg.empty() && !parseLengthValue(im, arg, 16, Axis::X, true, sigma, why)) {
      im.invalid(line, "filter", "blur(): " + why + ", not blurred");
      return std::nullopt;
    }
    out = Blur{sigma, sigma, false, line};
  } else if (svg::equalsIgnoringCase(v.substr(0, 4), "url(") && v.back() == ')') {
    const tinyxml2::XMLElement* el = urlTarget(im, line, "filter", v, "filter", "not filtered");
    if (!el) return std::nullopt;
    out = filterElementBlur(im, el, line);
  } else {
    im.unsupported(line, "filter", "filter functions other than blur()");
    return std::nullopt;
  }
  if (out && !(out->sx > 0 && out->sy > 0)) return std::nullopt;
  return out;
}

// The element's shapes [first, end) blurred: standard deviations in its user space (`s.ctm`
// to root units: times the square root of the map's area scale), composed with a blur they
// already have (Gaussians convolve: the variances add). One standard deviation per shape: where
// x and y differ, or the map stretches one way more, their geometric mean, with a warning. An
// element of several overlapping shapes (a group, a fill with its stroke) has each blurred on
// its own, with a warning (not the blur of their composite).
void applyBlur(Importer& im, const Blur& b, const Style& s, size_t first) {
  std::vector<VectorShape>& shapes = im.drawing.shapes;
  if (shapes.size() == first) return;
  double sx = b.sx, sy = b.sy;
  if (b.boundingBox) {
    std::vector<Outline> outlines;
    for (size_t k = first; k < shapes.size(); ++k) outlines.push_back(shapes[k].outline);
    const detail::Box box = localBox(outlines, 0, s.ctm);
    sx *= std::max(box.x1 - box.x0, 0.0), sy *= std::max(box.y1 - box.y0, 0.0);
  }
  const double area = std::abs(s.ctm.a * s.ctm.d - s.ctm.b * s.ctm.c), stretch = svg::maxScale(s.ctm);
  const double sigma = std::sqrt(sx * sy * area);
  if (!(sigma > 0) || !std::isfinite(sigma)) return;
  if (std::abs(sx - sy) > 0.05 * std::max(sx, sy) || stretch * stretch > 1.05 * area)
    im.approximated(b.line, "filter", "anisotropic blur",
                    "a blur stretched more one way than the other drawn with one standard deviation (their "
                    "geometric mean)");
  if (shapes.size() - first > 1 && shapesOverlap(shapes, first))
    im.approximated(b.line, "filter", "blur of overlapping shapes",
                    "overlapping shapes under one filter are blurred each on its own, not as one image");
  for (size_t k = first; k < shapes.size(); ++k)
    shapes[k].blur = std::sqrt(shapes[k].blur * shapes[k].blur + sigma * sigma);
}

Expected<Outline> clipRegion(Importer& im, const ClipRef& ref, const Affine& ctm, const detail::Box& box);

// The region (root space) of one child of a clipPath: a shape's fill geometry with its
// clip-rule, or a <use> of one (SVG 1.1 §14.3.5: shapes, text and use of them; fill, stroke and
// opacity do not matter), cut to the child's own clip-path.
Expected<Outline> clipChildRegion(Importer& im, const tinyxml2::XMLElement* c, const Style& parent,
                                  const tinyxml2::XMLElement* use) {
  const std::string_view tag = localName(c->Name());
  if (tag == "title" || tag == "desc" || tag == "metadata" || !conditionsPass(im, c)) return Outline{};
  if (tag == "text") {
    im.unsupported(c->GetLineNum(), "", "text");
    return Outline{};
  }
  if (!isShape(tag) && !(tag == "use" && !use)) {
    im.add(c->GetLineNum(), "",
           im.name + ":" + std::to_string(c->GetLineNum()) + ": <" + std::string(tag) +
               "> cannot be part of a clipPath, ignored");
    return Outline{};
  }
  const Declarations d(c, im.sheet);
  if (displayNone(d)) return Outline{};
  const Style s = elementStyle(im, d, parent);
  Expected<Outline> region = Outline{};
  if (tag == "use") {
    const tinyxml2::XMLElement* target = useTarget(im, c);
    if (!target) return Outline{};
    im.instancing.push_back(target);
    region = clipChildRegion(im, target, useStyle(im, c, s), c);
    im.instancing.pop_back();
  } else if (const double scale = svg::maxScale(s.ctm); scale > 0 && std::isfinite(scale)) {
    Path path;
    shapePath(im, c, tag, s, im.drawing.tolerance / scale, path);
    region = svg::resolveRegion(transformed(fillContours(path), s.ctm, s.clipRule), im.drawing.tolerance);
  }
  if (!s.visible) return Outline{};
  if (!region) return region;
  if (const std::optional<ClipRef> own = clipReference(im, d)) {
    Expected<Outline> clip = clipRegion(im, *own, s.ctm, localBox({*region}, 0, s.ctm));
    if (!clip) return clip;
    region = svg::combineRegions(*region, *clip, svg::RegionOp::Intersection);
  }
  return region;
}

// The region (root space) a clipPath leaves visible on an element whose user space is `ctm`
// and whose bounding box there is `box`: the union of its children's regions (CSS Masking 1
// §6.2), in the element's user space (or the box's, objectBoundingBox), after the clipPath's
// transform, cut to the clipPath's own clip-path. An Error: a clip path that refers to itself,
// or a region the resolution cannot make.
Expected<Outline> clipRegion(Importer& im, const ClipRef& ref, const Affine& ctm, const detail::Box& box) {
  if (std::find(im.clipping.begin(), im.clipping.end(), ref.el) != im.clipping.end())
    return Error{"the clip path refers to itself"};
  if (ref.boundingBox && !(box.x1 > box.x0 && box.y1 > box.y0)) return Outline{};  // no box: nothing shows
  const bool wasMuted = im.muted;
  im.muted |= !im.clipsEvaluated.insert(ref.el).second;  // its warnings were given the first time
  im.clipping.push_back(ref.el);
  const Declarations d(ref.el, im.sheet);
  Style base;  // a clipPath inherits nothing from where it is used
  base.ctm = ctm;
  Style cs = elementStyle(im, d, base);
  if (ref.boundingBox) cs.ctm = cs.ctm * Affine{box.x1 - box.x0, 0, 0, box.y1 - box.y0, box.x0, box.y0};
  Expected<Outline> region = Outline{};
  for (const tinyxml2::XMLElement* c = ref.el->FirstChildElement(); c && region; c = c->NextSiblingElement()) {
    Expected<Outline> r = clipChildRegion(im, c, cs, nullptr);
    region = r ? svg::combineRegions(*region, *r, svg::RegionOp::Union) : r;
  }
  if (region)
    if (const std::optional<ClipRef> own = clipReference(im, d)) {
      Expected<Outline> clip = clipRegion(im, *own, ctm, box);
      region = clip ? svg::combineRegions(*region, *clip, svg::RegionOp::Intersection) : clip;
    }
  im.clipping.pop_back();
  im.muted = wasMuted;
  return region;
}

// The element's shapes [first, end) cut to its clip-path: each made a region with its own
// fill rule and intersected with the clip's; shapes left empty are dropped. The clip stays
// geometry, so clipped art is triangles like any other.
void applyClip(Importer& im, const ClipRef& ref, const Style& s, size_t geometryFirst, size_t first) {
  detail::Box box{0, 0, 0, 0};
  if (ref.boundingBox) {
    box = localBox(im.geometry, geometryFirst, s.ctm);
    if (--im.boxesWanted == 0) im.geometry.clear();
  }
  std::vector<VectorShape>& shapes = im.drawing.shapes;
  if (shapes.size() == first) return;
  if (anyBlurred(shapes, first))
    im.approximated(ref.line, "clip-path", "clip of a blur", "a blurred shape is cut before its blur, not after");
  Expected<Outline> clip = clipRegion(im, ref, s.ctm, box);
  if (!clip) {
    im.invalid(ref.line, "clip-path", clip.error() + ", not clipped");
    return;
  }
  size_t out = first;
  for (size_t k = first; k < shapes.size(); ++k) {
    Expected<Outline> r = svg::resolveRegion(shapes[k].outline, im.drawing.tolerance);
    if (r) r = svg::combineRegions(*r, *clip, svg::RegionOp::Intersection);
    if (r) shapes[k].outline = std::move(*r);
    else im.invalid(ref.line, "clip-path", "the clipped shape cannot be resolved (" + r.error() + "), drawn unclipped");
    if (shapes[k].outline.contours.empty()) continue;
    if (out != k) shapes[out] = std::move(shapes[k]);
    ++out;
  }
  shapes.resize(out);
}

// One cell of a translucent group's layer: a region and the layer's colour there
// (premultiplied sRGB-encoded values, alpha within the layer), or a gradient with the colours
// under and over it in the cell.
struct Cell {
  Outline region;
  std::array<double, 4> premul{0, 0, 0, 0};
  int line = 0;
  detail::Box box{0, 0, 0, 0};
  std::optional<Gradient> gradient;
};

// What a shape paints in the layer: its colour (alpha within the layer `a`) or its gradient.
struct LayerPaint {
  std::array<double, 4> premul;
  double a;
  std::optional<Gradient> gradient;  // with its alpha within the layer in `opacity`
  bool opaque;
};

LayerPaint layerPaint(const VectorShape& sh, double layerOpacity) {
  // The alpha inside the layer; within float rounding of 1 it is opaque (alphas are floats).
  double a = double(sh.color[3]) / layerOpacity;
  if (a > 1 - 1e-6) a = 1;
  LayerPaint p{{sh.color[0] * a, sh.color[1] * a, sh.color[2] * a, a}, a, sh.gradient, a == 1};
  if (p.gradient) {
    p.gradient->opacity *= a;
    for (const GradientStop& st : p.gradient->stops) p.opaque &= st.color[3] == 1;
    p.opaque &= p.gradient->kind == Gradient::Kind::Linear || p.gradient->fr == 0;  // radial: every point painted
  }
  return p;
}

// The shape's paint over a cell's (source over in premultiplied sRGB-encoded values): a colour
// over a colour, a gradient over a colour (under it), a colour over a gradient (over it). A
// translucent gradient over another gradient is an Error (one paint a cell).
Expected<Cell> paintOver(const LayerPaint& p, const Cell& below) {
  Cell c;
  c.line = below.line;
  if (p.gradient && below.gradient) return Error{"translucent gradients overlap"};
  if (p.gradient) {
    c.gradient = p.gradient;
    c.gradient->under = below.premul;
    return c;
  }
  c.gradient = below.gradient;
  c.premul = below.premul;
  std::array<double, 4>& base = c.gradient ? c.gradient->over : c.premul;
  for (int i = 0; i < 4; ++i) base[i] = p.premul[i] + base[i] * (1 - p.a);
  return c;
}

// The layer of shapes [first, end) as disjoint cells, painted in document order: a shape
// splits every cell it overlaps into the part it covers (its paint over the cell's,
// paintOver; an opaque shape just covers) and the rest, and adds the part that covers no cell.
// `layerOpacity` is what the shapes' alphas were multiplied by on top of the layer's. An
// Error where a region cannot be resolved, the cells pass kMaxCells or two translucent
// gradients overlap.
Expected<std::vector<Cell>> layerCells(const Importer& im, size_t first, double layerOpacity) {
  constexpr size_t kMaxCells = 1024;
  using svg::RegionOp;
  std::vector<Cell> cells, next;
  Outline covered;
  for (size_t k = first; k < im.drawing.shapes.size(); ++k) {
    const VectorShape& sh = im.drawing.shapes[k];
    const LayerPaint p = layerPaint(sh, layerOpacity);
    if (!(p.a > 0)) continue;
    Expected<Outline> r = svg::resolveRegion(sh.outline, im.drawing.tolerance);
    if (!r) return Error{r.error()};
    const detail::Box rb = svg::outlineBounds(*r);
    next.clear();
    auto keep = [&](Expected<Outline> o, Cell c) -> bool {
      if (o && !o->contours.empty()) {
        c.box = svg::outlineBounds(*o);  // before the outline is moved
        c.region = std::move(*o);
        next.push_back(std::move(c));
      }
      return bool(o);
    };
    for (Cell& c : cells) {
      if (!detail::boxesOverlap(c.box, rb)) {
        next.push_back(std::move(c));
        continue;
      }
      if (!p.opaque) {  // an opaque shape covers the cells under it whole (added below)
        Expected<Cell> over = paintOver(p, c);
        if (!over) return Error{over.error()};
        over->line = sh.line;
        if (!keep(svg::combineRegions(c.region, *r, RegionOp::Intersection), std::move(*over)))
          return Error{"an overlap cannot be resolved"};
      }
      Cell rest{Outline{}, c.premul, c.line, {}, c.gradient};
      if (!keep(svg::combineRegions(c.region, *r, RegionOp::Difference), std::move(rest)))
        return Error{"an overlap cannot be resolved"};
    }
    // An opaque shape covers the cells under it whole; a translucent one adds what it does not
    // share with them (the shared parts were painted above).
    if (!keep(p.opaque ? Expected<Outline>(*r) : svg::combineRegions(*r, covered, RegionOp::Difference),
              Cell{Outline{}, p.premul, sh.line, {}, p.gradient}))
      return Error{"an overlap cannot be resolved"};
    Expected<Outline> u = svg::combineRegions(covered, *r, RegionOp::Union);
    if (!u) return Error{u.error()};
    covered = std::move(*u);
    cells.swap(next);
    if (cells.size() > kMaxCells) return Error{"more than " + std::to_string(kMaxCells) + " overlaps"};
  }
  return cells;
}

// Group opacity (SVG 1.1 §14.5: the element and its children drawn into a layer, the layer
// blended with `opacity`): where the element's shapes overlap, they are replaced by the
// layer's cells (layerCells), each with the layer's colour faded by the opacity, so no pixel
// blends twice. Past kMaxComposited shapes or kMaxSegments segments (the cost grows with
// both), or where the cells cannot be made, each shape is faded on its own with a warning.
void groupOpacity(Importer& im, size_t first, const Style& s, int line) {
  constexpr size_t kMaxComposited = 256, kMaxSegments = 20000;
  std::vector<VectorShape>& shapes = im.drawing.shapes;
  if (!(s.ownOpacity < 1) || shapes.size() - first < 2 || !shapesOverlap(shapes, first)) return;
  if (!(s.opacity > 0)) {  // an invisible layer
    shapes.resize(first);
    return;
  }
  size_t segments = 0;
  for (size_t k = first; k < shapes.size(); ++k)
    for (const Contour& c : shapes[k].outline.contours) segments += c.segments.size();
  Expected<std::vector<Cell>> cells = anyBlurred(shapes, first) ? Error{"blurred shapes"}
                                      : shapes.size() - first > kMaxComposited
                                          ? Error{"more than " + std::to_string(kMaxComposited) + " shapes"}
                                      : segments > kMaxSegments
                                          ? Error{"more than " + std::to_string(kMaxSegments) + " segments"}
                                          : layerCells(im, first, s.opacity);
  if (!cells) {
    im.approximated(line, "opacity", "group opacity",
                    "group opacity applied to each shape (" + cells.error() +
                        ": overlapping shapes of the group show through each other)");
    return;
  }
  shapes.resize(first);
  for (Cell& c : *cells) {
    VectorShape& sh = shapes.emplace_back();
    sh.outline = std::move(c.region);
    if (c.gradient) {
      sh.gradient = std::move(c.gradient);
      sh.color[0] = sh.color[1] = sh.color[2] = 1;
      sh.color[3] = float(s.opacity);
    } else {
      for (int i = 0; i < 3; ++i) sh.color[i] = float(c.premul[i] / c.premul[3]);
      sh.color[3] = float(c.premul[3] * s.opacity);
    }
    sh.line = c.line;
  }
}

// One element and what is under it, drawn with the inherited style `parent`; `use`: the <use>
// that draws it (else it is drawn where it stands).
void element(Importer& im, const tinyxml2::XMLElement* c, const Style& parent, const tinyxml2::XMLElement* use) {
  const std::string_view tag = localName(c->Name());
  if (tag == "title" || tag == "desc" || tag == "metadata" || tag == "style") return;
  // An element of another namespace (an editor's: sodipodi:namedview, inkscape:page ...) is
  // not SVG and draws nothing (SVG 1.1 §23.1 "Foreign namespaces and private data").
  if (const std::string_view q(c->Name()); q.size() != tag.size() && q.substr(0, q.size() - tag.size()) != "svg:")
    return;
  if (tag == "defs") {
    for (const tinyxml2::XMLElement* d = c->FirstChildElement(); d; d = d->NextSiblingElement()) {
      const std::string_view t = localName(d->Name());
      if (t == "pattern") im.unsupported(d->GetLineNum(), "", unsupportedElement(t));
    }
    return;  // definitions are only drawn when referenced
  }
  if ((tag == "symbol" && !use) || tag == "clipPath" || tag == "filter" || isGradient(tag))
    return;  // drawn only through <use>, clip-path, filter, a paint
  if (!isShape(tag) && !isContainer(tag)) {
    im.unsupported(c->GetLineNum(), "", unsupportedElement(tag));
    return;
  }
  if (!conditionsPass(im, c)) return;
  if (im.depth >= kMaxDepth) {
    im.unsupported(c->GetLineNum(), "", "elements nested deeper than " + std::to_string(kMaxDepth));
    return;
  }
  if (!im.instancing.empty()) ++im.instanced;
  const Declarations d(c, im.sheet);
  if (displayNone(d)) return;
  const Style s = elementStyle(im, d, parent);
  const std::optional<ClipRef> clip = clipReference(im, d);
  const std::optional<Blur> blur = filterBlur(im, d);
  const size_t geometryFirst = im.geometry.size(), before = im.drawing.shapes.size();
  if (clip && clip->boundingBox) ++im.boxesWanted;
  if (isContainer(tag)) {
    ++im.depth;
    if (tag == "use") instantiate(im, c, s);
    else if (tag == "switch") switchChild(im, c, s);
    else if (tag == "svg" || tag == "symbol") viewport(im, c, use, d, s);
    else children(im, c, s);
    --im.depth;
  } else if (const double scale = svg::maxScale(s.ctm); scale > 0 && std::isfinite(scale)) {
    Path path;  // (a singular transform draws nothing)
    shapePath(im, c, tag, s, im.drawing.tolerance / scale, path);
    addShapes(im, s, path, c->GetLineNum());
  }
  if (blur) applyBlur(im, *blur, s, before);  // SVG 2 §"Rendering order": filter, clip, opacity
  if (clip) applyClip(im, *clip, s, geometryFirst, before);
  groupOpacity(im, before, s, c->GetLineNum());
}

// The root's width or height (px; 0: not given). Percentages and "auto" leave the size to the
// viewBox (rootViewport).
double rootSize(Importer& im, const tinyxml2::XMLElement* root, const char* name, const Style& s) {
  const char* v = root->Attribute(name);
  if (!v) return 0;
  const std::string_view t = svg::trim(v);
  svg::Length l;
  if (svg::equalsIgnoringCase(t, "auto") || (svg::parseLength(t, l) && l.unit == svg::Unit::Percent)) return 0;
  double out = 0;
  std::string why;
  if (!parseLengthValue(im, t, s.fontSize, Axis::X, true, out, why)) {
    im.invalid(attributeLine(root, name), name, why + ", ignored");
    return 0;
  }
  if (out > 0 && out < kMinViewBoxSize) {
    im.invalid(attributeLine(root, name), name, "value '" + std::string(t) + "' out of range, ignored");
    return 0;
  }
  return out;
}

// The root's viewport (SVG 2 §8.2, CSS 2.1 §10.3.2 and §10.6.2 for a replaced element with an
// intrinsic ratio, as librsvg sizes a file): width and height as given; one missing (or a
// percentage, or auto) follows from the other by the viewBox's ratio; both missing, the
// viewBox's size; without a viewBox, 300 x 150 for what is missing (CSS's default replaced
// size). The drawing keeps the viewBox's user units when the viewBox maps into the viewport
// by one scale (every preserveAspectRatio but none with another ratio): its box is then the
// viewport in those units, larger than the viewBox for meet, smaller for slice; the root is
// not clipped (as librsvg does not). With none and a different ratio the stretch is in the
// root transform and the drawing's units are the viewport's px. Returns the root transform.
Affine rootViewport(Importer& im, const tinyxml2::XMLElement* root, const Style& s) {
  Drawing& dr = im.drawing;
  double w = rootSize(im, root, "width", s), h = rootSize(im, root, "height", s);
  const std::optional<std::array<double, 4>> vb = readViewBox(im, root);
  const svg::AspectRatio par = readAspectRatio(im, root);
  if (vb) {
    if (w == 0 && h == 0) w = (*vb)[2], h = (*vb)[3];
    else if (w == 0) w = h * (*vb)[2] / (*vb)[3];
    else if (h == 0) h = w * (*vb)[3] / (*vb)[2];
  }
  if (!(w >= kMinViewBoxSize) || !std::isfinite(w)) w = vb ? (*vb)[2] : 300;
  if (!(h >= kMinViewBoxSize) || !std::isfinite(h)) h = vb ? (*vb)[3] : 150;
  dr.width = w;
  dr.height = h;
  if (!vb) {
    dr.viewBox = {0, 0, w, h};
    im.viewportW = w, im.viewportH = h;
    return {};
  }
  im.viewportW = (*vb)[2];
  im.viewportH = (*vb)[3];
  const Affine m = svg::viewBoxTransform(*vb, par, 0, 0, w, h);
  if (std::abs(m.a - m.d) > 1e-9 * std::max(m.a, m.d)) {
    dr.viewBox = {0, 0, w, h};
    return m;
  }
  // The viewport (0, 0, w, h) back in user units: (p - (e, f)) / scale; where that box is out
  // of the range fitViewBox places (a size far from the viewBox's ratio), the viewBox itself.
  const std::array<double, 4> box{-m.e / m.a, -m.f / m.d, w / m.a, h / m.d};
  const bool placeable = box[2] >= kMinViewBoxSize && box[3] >= kMinViewBoxSize && std::isfinite(box[2]) &&
                         std::isfinite(box[3]) && std::abs(box[0]) <= kMaxViewBoxOffset * box[2] &&
                         std::abs(box[1]) <= kMaxViewBoxOffset * box[3];
  if (!placeable)
    im.invalid(attributeLine(root, "viewBox"), "viewBox",
               "the viewport of " + std::to_string(w) + " x " + std::to_string(h) +
                   " px out of range, the viewBox shown");
  dr.viewBox = placeable ? box : *vb;
  return {};
}

// Every id (the first element of each, as getElementById) and every <style> sheet (CSS
// applies to the whole file wherever the sheet stands).
void indexDocument(Importer& im, const tinyxml2::XMLElement* el) {
  for (const tinyxml2::XMLElement* c = el; c; c = c->NextSiblingElement()) {
    if (const char* id = c->Attribute("id")) im.ids.emplace(id, c);
    if (const char* style = c->Attribute("style")) {  // its malformed declarations, once
      std::vector<std::pair<int, std::string>> problems;
      svg::parseDeclarations(svg::stripCssComments(style), attributeLine(c, "style"), &problems);
      for (const auto& [line, what] : problems)
        im.add(line, "style", im.name + ":" + std::to_string(line) + ": style: " + what);
    }
    if (localName(c->Name()) == "style") {
      const char* type = c->Attribute("type");
      if (type && !svg::equalsIgnoringCase(svg::trim(type), "text/css") && !svg::trim(type).empty()) {
        im.unsupported(c->GetLineNum(), "type", std::string("style sheets of type ") + type);
      } else {
        std::vector<std::pair<int, std::string>> problems;
        for (const tinyxml2::XMLNode* n = c->FirstChild(); n; n = n->NextSibling())
          if (const tinyxml2::XMLText* t = n->ToText())
            svg::parseStyleSheet(t->Value(), t->GetLineNum(), im.sheet, problems);
        for (const auto& [line, what] : problems)
          im.add(line, "style", im.name + ":" + std::to_string(line) + ": " + what);
      }
      continue;
    }
    if (c->FirstChildElement()) indexDocument(im, c->FirstChildElement());
  }
}

}  // namespace

Expected<Drawing> parseSvg(std::string_view text, const std::string& name, const SvgOptions& options) {
  std::vector<std::pair<int, std::string>> xmlProblems;
  const std::string xml = svg::expandInternalEntities(text, xmlProblems);
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
    const char* detail = doc.ErrorStr();
    return Error{name + ":" + std::to_string(doc.ErrorLineNum()) + ": malformed XML (" + doc.ErrorName() + ")" +
                 (detail ? std::string(": ") + detail : std::string())};
  }
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root) return Error{name + ":1: no root element"};
  if (localName(root->Name()) != "svg")
    return Error{name + ":" + std::to_string(root->GetLineNum()) + ": the root element is <" + root->Name() +
                 ">, not <svg>"};
  Importer im;
  im.name = name;
  im.languages = options.languages;
  for (const auto& [line, what] : xmlProblems) im.add(line, "DOCTYPE", name + ":" + std::to_string(line) + ": " + what);
  indexDocument(im, root);
  Drawing& dr = im.drawing;
  const Declarations d(root, im.sheet);
  const Style initial;
  Style s;
  applyFontSize(im, d, initial, s);  // the em of the root's own lengths
  s.ctm = rootViewport(im, root, s);
  dr.tolerance = options.tolerance > 0 ? options.tolerance : std::max(dr.viewBox[2], dr.viewBox[3]) / 8000;
  applyStyle(im, d, initial, s);
  // The root is a group too: its clip-path and opacity apply to everything.
  const std::optional<ClipRef> clip = clipReference(im, d);
  if (clip && clip->boundingBox) ++im.boxesWanted;
  children(im, root, s);
  if (clip) applyClip(im, *clip, s, 0, 0);
  groupOpacity(im, 0, s, root->GetLineNum());
  return std::move(im.drawing);
}

Expected<Drawing> loadSvg(const std::string& path, const SvgOptions& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open the file"};
  std::stringstream ss;
  ss << in.rdbuf();
  return parseSvg(ss.str(), path, options);
}

}  // namespace meshtext
