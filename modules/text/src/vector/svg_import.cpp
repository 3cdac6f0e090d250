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

#include "glyph/stages.h"
#include "vector/svg.h"

namespace meshtext {

using namespace detail;
using svg::Affine;

namespace {

struct Paint {
  enum Kind : uint8_t { None, Color, CurrentColor };
  Kind kind = None;  // None also for a paint server we do not draw
  float rgba[4] = {0, 0, 0, 1};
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
  StrokeStyle strokeStyle;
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
  double viewportW = 300, viewportH = 150;  // the root's viewBox (else its size)

  void add(int line, std::string_view attribute, std::string text) {
    drawing.warnings.push_back(text);
    drawing.warningDetails.push_back({line, std::string(attribute), std::move(text)});
  }
  // A feature we do not draw: once per file, at its first use.
  void unsupported(int line, std::string_view attribute, const std::string& feature) {
    if (warned.insert(feature).second)
      add(line, attribute, name + ":" + std::to_string(line) + ": " + feature + " not supported, skipped");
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

std::string lowerCase(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = char(std::tolower((unsigned char)c));
  return out;
}

int attributeLine(const tinyxml2::XMLElement* el, const char* name) {
  const tinyxml2::XMLAttribute* a = el->FindAttribute(name);
  return a && a->GetLineNum() > 0 ? a->GetLineNum() : el->GetLineNum();
}

// The element's declarations of a property: its presentation attribute, then the declarations
// of its style attribute in order (CSS: later ones win, style over the attribute).
struct Declarations {
  const tinyxml2::XMLElement* el;
  int styleLine = 0;
  std::vector<std::pair<std::string, std::string>> style;  // property (lower case), value
  explicit Declarations(const tinyxml2::XMLElement* e) : el(e) {
    const char* s = e->Attribute("style");
    if (!s) return;
    styleLine = attributeLine(e, "style");
    std::string text;  // without CSS comments
    for (std::string_view in = s; !in.empty();) {
      const size_t c = in.find("/*");
      text += in.substr(0, c);
      const size_t end = c == std::string_view::npos ? c : in.find("*/", c + 2);
      in = end == std::string_view::npos ? std::string_view{} : in.substr(end + 2);
    }
    std::string_view rest = text;
    while (!rest.empty()) {
      const size_t semi = rest.find(';');
      const std::string_view decl = rest.substr(0, semi);
      rest = semi == std::string_view::npos ? std::string_view{} : rest.substr(semi + 1);
      const size_t colon = decl.find(':');
      if (colon == std::string_view::npos) continue;
      std::string_view value = svg::trim(decl.substr(colon + 1));
      // "!important" only matters against style sheets, which we do not read.
      if (const size_t bang = value.rfind('!');
          bang != std::string_view::npos && svg::equalsIgnoringCase(svg::trim(value.substr(bang + 1)), "important"))
        value = svg::trim(value.substr(0, bang));
      style.emplace_back(lowerCase(svg::trim(decl.substr(0, colon))), std::string(value));
    }
  }
  // Calls f(value, line) for each declaration of `property`, lowest precedence first.
  template <class F>
  void each(const char* property, F f) const {
    if (const char* v = el->Attribute(property)) f(svg::trim(v), attributeLine(el, property));
    for (const auto& [p, v] : style)
      if (p == property) f(std::string_view(v), styleLine);
  }
  // The declared value with the highest precedence, valid or not (nullptr: none).
  const char* get(const char* property) const {
    for (auto it = style.rbegin(); it != style.rend(); ++it)
      if (it->first == property) return it->second.c_str();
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

// Reads the style properties of `el` over the inherited `s` (font-size already applied).
void applyStyle(Importer& im, const Declarations& d, const Style& parent, Style& s) {
  const int line = d.el->GetLineNum();
  auto paint = [&](const char* property) {
    return [&im, property](std::string_view v, int at, Paint& p, std::string& why) {
      if (svg::equalsIgnoringCase(v, "none")) p.kind = Paint::None;
      else if (svg::equalsIgnoringCase(v.substr(0, 4), "url(")) {
        im.unsupported(at, property, "gradients and patterns (paint servers)");
        p.kind = Paint::None;
      } else if (svg::equalsIgnoringCase(v, "currentColor")) p.kind = Paint::CurrentColor;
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
  int rule = int(s.fillRule), join = int(s.strokeStyle.join), cap = int(s.strokeStyle.cap), visible = !s.visible;
  keyword(im, d, "fill-rule", {"nonzero", "evenodd"}, {}, int(parent.fillRule), rule);
  keyword(im, d, "stroke-linejoin", {"miter", "round", "bevel"}, {"miter-clip", "arcs"}, int(parent.strokeStyle.join),
          join);
  keyword(im, d, "stroke-linecap", {"butt", "round", "square"}, {}, int(parent.strokeStyle.cap), cap);
  keyword(im, d, "visibility", {"visible", "hidden", "collapse"}, {}, !parent.visible, visible);
  s.fillRule = FillRule(rule);
  s.strokeStyle.join = LineJoin(join);
  s.strokeStyle.cap = LineCap(cap);
  s.visible = visible == 0;
  const std::pair<const char*, const char*> unsupported[] = {{"filter", "filters"},       {"mask", "masks"},
                                                             {"clip-path", "clip paths"}, {"marker-start", "markers"},
                                                             {"marker-mid", "markers"},   {"marker-end", "markers"}};
  for (const auto& [property, feature] : unsupported)
    if (const char* v = d.get(property); v && !svg::equalsIgnoringCase(svg::trim(v), "none"))
      im.unsupported(line, property, feature);
  if (const char* dash = d.get("stroke-dasharray"); dash && !svg::equalsIgnoringCase(svg::trim(dash), "none"))
    im.unsupported(line, "stroke-dasharray", "dashed strokes");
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

// The element's fill and stroke as shapes, from its geometry in its own user space.
void addShapes(Importer& im, const Style& s, const Path& path, int line) {
  if (!s.visible) return;
  if (s.fill.kind != Paint::None) {
    std::vector<Contour> contours;
    for (const Subpath& sp : path) {
      if (sp.segments.empty()) continue;
      Contour c{sp.segments};
      const Vec2 end = c.segments.back().end();
      if (end.x != sp.start.x || end.y != sp.start.y) c.segments.push_back({Segment::Line, {end, sp.start, {}, {}}});
      contours.push_back(std::move(c));
    }
    if (!contours.empty()) {
      VectorShape& shape = im.drawing.shapes.emplace_back();
      shape.outline = transformed(std::move(contours), s.ctm, s.fillRule);
      paintColor(s.fill, s, s.fillOpacity * s.opacity, shape.color);
      shape.line = line;
    }
  }
  if (s.stroke.kind != Paint::None && s.strokeStyle.width > 0) {
    const double local = im.drawing.tolerance / svg::maxScale(s.ctm);
    Outline o = strokePath(path, s.strokeStyle, local);
    if (!o.contours.empty()) {
      VectorShape& shape = im.drawing.shapes.emplace_back();
      shape.outline = transformed(std::move(o.contours), s.ctm, FillRule::NonZero);
      paintColor(s.stroke, s, s.strokeOpacity * s.opacity, shape.color);
      shape.stroke = true;
      shape.line = line;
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
      lengthAttr(im, el, "rx", s, Axis::X, true, rx, true);
      lengthAttr(im, el, "ry", s, Axis::Y, true, ry, true);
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
  if (tag == "linearGradient" || tag == "radialGradient" || tag == "pattern")
    return "gradients and patterns (paint servers)";
  if (tag == "filter") return "filters";
  if (tag == "text") return "text";
  if (tag == "mask") return "masks";
  if (tag == "clipPath") return "clip paths";
  return "<" + std::string(tag) + ">";
}

void walk(Importer& im, const tinyxml2::XMLElement* el, const Style& parent) {
  for (const tinyxml2::XMLElement* c = el->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string_view tag = localName(c->Name());
    if (tag == "title" || tag == "desc" || tag == "metadata") continue;
    if (tag == "defs") {
      for (const tinyxml2::XMLElement* d = c->FirstChildElement(); d; d = d->NextSiblingElement()) {
        const std::string_view t = localName(d->Name());
        if (t == "linearGradient" || t == "radialGradient" || t == "pattern")
          im.unsupported(d->GetLineNum(), "", unsupportedElement(t));
      }
      continue;  // definitions are only drawn when referenced
    }
    const bool shape = tag == "path" || tag == "rect" || tag == "circle" || tag == "ellipse" || tag == "line" ||
                       tag == "polyline" || tag == "polygon";
    if (!shape && tag != "g") {
      im.unsupported(c->GetLineNum(), "", unsupportedElement(tag));
      continue;
    }
    const Declarations d(c);
    if (const char* display = d.get("display"); display && svg::equalsIgnoringCase(svg::trim(display), "none"))
      continue;
    Style s = parent;
    applyFontSize(im, d, parent, s);
    applyStyle(im, d, parent, s);
    if (const char* t = c->Attribute("transform")) {
      Expected<Affine> m = svg::parseTransform(t);
      if (m) s.ctm = parent.ctm * *m;
      else im.invalid(attributeLine(c, "transform"), "transform", m.error() + ", the attribute ignored");
    }
    if (tag == "g") {
      walk(im, c, s);
      continue;
    }
    const double scale = svg::maxScale(s.ctm);
    if (!(scale > 0) || !std::isfinite(scale)) continue;  // a singular transform draws nothing
    Path path;
    shapePath(im, c, tag, s, im.drawing.tolerance / scale, path);
    addShapes(im, s, path, c->GetLineNum());
  }
}

// The root's width or height (px; 0: not given). Percentages and "auto" leave the size to the
// viewBox: a file alone has no containing block to take a percentage of.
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

// The viewBox attribute: x y width height, positive sizes that fitViewBox can place in float
// pixels (sizes of at least kMinViewBoxSize, corners within kMaxViewBoxOffset sizes of the
// origin: beyond that the placement overflows a float). Else reported and ignored.
void readViewBox(Importer& im, const tinyxml2::XMLElement* root) {
  const char* vb = root->Attribute("viewBox");
  if (!vb) return;
  std::vector<double> v;
  const std::string text(svg::trim(vb));
  if (!svg::parseNumberList(vb, v) || v.size() != 4 || !(v[2] > 0) || !(v[3] > 0)) {
    im.invalid(attributeLine(root, "viewBox"), "viewBox",
               "expected x y width height with positive sizes, got '" + text + "', ignored");
  } else if (v[2] < kMinViewBoxSize || v[3] < kMinViewBoxSize || std::abs(v[0]) > kMaxViewBoxOffset * v[2] ||
             std::abs(v[1]) > kMaxViewBoxOffset * v[3]) {
    im.invalid(attributeLine(root, "viewBox"), "viewBox", "'" + text + "' out of range, ignored");
  } else {
    im.drawing.viewBox = {v[0], v[1], v[2], v[3]};
  }
}

}  // namespace

Expected<Drawing> parseSvg(std::string_view text, const std::string& name, const SvgOptions& options) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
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
  Drawing& dr = im.drawing;
  const Declarations d(root);
  const Style initial;
  Style s;
  applyFontSize(im, d, initial, s);  // the em of the root's own lengths
  const double w = rootSize(im, root, "width", s), h = rootSize(im, root, "height", s);
  dr.viewBox = {0, 0, w > 0 ? w : 300, h > 0 ? h : 150};  // without a viewBox: the CSS default replaced size
  readViewBox(im, root);
  dr.width = w > 0 ? w : dr.viewBox[2];
  dr.height = h > 0 ? h : dr.viewBox[3];
  im.viewportW = dr.viewBox[2];
  im.viewportH = dr.viewBox[3];
  if (const char* par = root->Attribute("preserveAspectRatio");
      par && svg::trim(par) != "xMidYMid meet" && svg::trim(par) != "xMidYMid")
    im.unsupported(attributeLine(root, "preserveAspectRatio"), "preserveAspectRatio",
                   "preserveAspectRatio other than xMidYMid meet");
  dr.tolerance = options.tolerance > 0 ? options.tolerance : std::max(dr.viewBox[2], dr.viewBox[3]) / 8000;
  applyStyle(im, d, initial, s);
  walk(im, root, s);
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
