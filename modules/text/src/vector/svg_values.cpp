// SVG attribute values: numbers, lengths, colours, transforms and path data (svg.h).
//
// Grammars: SVG 1.1 §4.2 (numbers), CSS Values 3 §6 (lengths), CSS Color Module Level 3 (colours:
// §4.2 the functional and hex forms, §4.2.4 HSL to RGB, §4.3 the 147 extended colour keywords),
// SVG 1.1 §7.6 (transform lists), §8.3 (path data, with the implementation notes of Appendix F.6
// for arcs; SVG 2 §9.5.4 for errors: the path up to the last complete segment is kept).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <span>

#include "glyph/stages.h"
#include "vector/svg.h"

namespace meshtext::svg {

using namespace detail;
using meshtext::operator*;  // overloads with the Affine product below instead of being hidden by it

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }

void skipSpaces(std::string_view s, size_t& at) {
  while (at < s.size() && isSpace(s[at])) ++at;
}
// White space with at most one comma.
void skipSeparator(std::string_view s, size_t& at) {
  skipSpaces(s, at);
  if (at < s.size() && s[at] == ',') {
    ++at;
    skipSpaces(s, at);
  }
}

// Numbers each path command takes (SVG 1.1 §8.3.9 grammar).
int argumentCount(char upperCommand) {
  switch (upperCommand) {
    case 'H':
    case 'V': return 1;
    case 'M':
    case 'L':
    case 'T': return 2;
    case 'S':
    case 'Q': return 4;
    case 'C': return 6;
    case 'A': return 7;
    default: return 0;  // Z
  }
}

struct NamedColor {
  const char* name;
  uint32_t rgb;  // 0xRRGGBB
};
// CSS Color 3 §4.3 "Extended color keywords" (the same list as SVG 1.1 §4.4), sorted by name
// for the binary search (checked below: "grey" sorts after "green").
constexpr NamedColor kColors[] = {
    {"aliceblue", 0xf0f8ff},
    {"antiquewhite", 0xfaebd7},
    {"aqua", 0x00ffff},
    {"aquamarine", 0x7fffd4},
    {"azure", 0xf0ffff},
    {"beige", 0xf5f5dc},
    {"bisque", 0xffe4c4},
    {"black", 0x000000},
    {"blanchedalmond", 0xffebcd},
    {"blue", 0x0000ff},
    {"blueviolet", 0x8a2be2},
    {"brown", 0xa52a2a},
    {"burlywood", 0xdeb887},
    {"cadetblue", 0x5f9ea0},
    {"chartreuse", 0x7fff00},
    {"chocolate", 0xd2691e},
    {"coral", 0xff7f50},
    {"cornflowerblue", 0x6495ed},
    {"cornsilk", 0xfff8dc},
    {"crimson", 0xdc143c},
    {"cyan", 0x00ffff},
    {"darkblue", 0x00008b},
    {"darkcyan", 0x008b8b},
    {"darkgoldenrod", 0xb8860b},
    {"darkgray", 0xa9a9a9},
    {"darkgreen", 0x006400},
    {"darkgrey", 0xa9a9a9},
    {"darkkhaki", 0xbdb76b},
    {"darkmagenta", 0x8b008b},
    {"darkolivegreen", 0x556b2f},
    {"darkorange", 0xff8c00},
    {"darkorchid", 0x9932cc},
    {"darkred", 0x8b0000},
    {"darksalmon", 0xe9967a},
    {"darkseagreen", 0x8fbc8f},
    {"darkslateblue", 0x483d8b},
    {"darkslategray", 0x2f4f4f},
    {"darkslategrey", 0x2f4f4f},
    {"darkturquoise", 0x00ced1},
    {"darkviolet", 0x9400d3},
    {"deeppink", 0xff1493},
    {"deepskyblue", 0x00bfff},
    {"dimgray", 0x696969},
    {"dimgrey", 0x696969},
    {"dodgerblue", 0x1e90ff},
    {"firebrick", 0xb22222},
    {"floralwhite", 0xfffaf0},
    {"forestgreen", 0x228b22},
    {"fuchsia", 0xff00ff},
    {"gainsboro", 0xdcdcdc},
    {"ghostwhite", 0xf8f8ff},
    {"gold", 0xffd700},
    {"goldenrod", 0xdaa520},
    {"gray", 0x808080},
    {"green", 0x008000},
    {"greenyellow", 0xadff2f},
    {"grey", 0x808080},
    {"honeydew", 0xf0fff0},
    {"hotpink", 0xff69b4},
    {"indianred", 0xcd5c5c},
    {"indigo", 0x4b0082},
    {"ivory", 0xfffff0},
    {"khaki", 0xf0e68c},
    {"lavender", 0xe6e6fa},
    {"lavenderblush", 0xfff0f5},
    {"lawngreen", 0x7cfc00},
    {"lemonchiffon", 0xfffacd},
    {"lightblue", 0xadd8e6},
    {"lightcoral", 0xf08080},
    {"lightcyan", 0xe0ffff},
    {"lightgoldenrodyellow", 0xfafad2},
    {"lightgray", 0xd3d3d3},
    {"lightgreen", 0x90ee90},
    {"lightgrey", 0xd3d3d3},
    {"lightpink", 0xffb6c1},
    {"lightsalmon", 0xffa07a},
    {"lightseagreen", 0x20b2aa},
    {"lightskyblue", 0x87cefa},
    {"lightslategray", 0x778899},
    {"lightslategrey", 0x778899},
    {"lightsteelblue", 0xb0c4de},
    {"lightyellow", 0xffffe0},
    {"lime", 0x00ff00},
    {"limegreen", 0x32cd32},
    {"linen", 0xfaf0e6},
    {"magenta", 0xff00ff},
    {"maroon", 0x800000},
    {"mediumaquamarine", 0x66cdaa},
    {"mediumblue", 0x0000cd},
    {"mediumorchid", 0xba55d3},
    {"mediumpurple", 0x9370db},
    {"mediumseagreen", 0x3cb371},
    {"mediumslateblue", 0x7b68ee},
    {"mediumspringgreen", 0x00fa9a},
    {"mediumturquoise", 0x48d1cc},
    {"mediumvioletred", 0xc71585},
    {"midnightblue", 0x191970},
    {"mintcream", 0xf5fffa},
    {"mistyrose", 0xffe4e1},
    {"moccasin", 0xffe4b5},
    {"navajowhite", 0xffdead},
    {"navy", 0x000080},
    {"oldlace", 0xfdf5e6},
    {"olive", 0x808000},
    {"olivedrab", 0x6b8e23},
    {"orange", 0xffa500},
    {"orangered", 0xff4500},
    {"orchid", 0xda70d6},
    {"palegoldenrod", 0xeee8aa},
    {"palegreen", 0x98fb98},
    {"paleturquoise", 0xafeeee},
    {"palevioletred", 0xdb7093},
    {"papayawhip", 0xffefd5},
    {"peachpuff", 0xffdab9},
    {"peru", 0xcd853f},
    {"pink", 0xffc0cb},
    {"plum", 0xdda0dd},
    {"powderblue", 0xb0e0e6},
    {"purple", 0x800080},
    {"red", 0xff0000},
    {"rosybrown", 0xbc8f8f},
    {"royalblue", 0x4169e1},
    {"saddlebrown", 0x8b4513},
    {"salmon", 0xfa8072},
    {"sandybrown", 0xf4a460},
    {"seagreen", 0x2e8b57},
    {"seashell", 0xfff5ee},
    {"sienna", 0xa0522d},
    {"silver", 0xc0c0c0},
    {"skyblue", 0x87ceeb},
    {"slateblue", 0x6a5acd},
    {"slategray", 0x708090},
    {"slategrey", 0x708090},
    {"snow", 0xfffafa},
    {"springgreen", 0x00ff7f},
    {"steelblue", 0x4682b4},
    {"tan", 0xd2b48c},
    {"teal", 0x008080},
    {"thistle", 0xd8bfd8},
    {"tomato", 0xff6347},
    {"turquoise", 0x40e0d0},
    {"violet", 0xee82ee},
    {"wheat", 0xf5deb3},
    {"white", 0xffffff},
    {"whitesmoke", 0xf5f5f5},
    {"yellow", 0xffff00},
    {"yellowgreen", 0x9acd32},
};
constexpr bool sortedByName(std::span<const NamedColor> t) {
  for (size_t i = 1; i < t.size(); ++i)
    if (!(std::string_view(t[i - 1].name) < std::string_view(t[i].name))) return false;
  return true;
}
static_assert(sortedByName(kColors), "the colour keywords must be sorted by name");
static_assert(std::size(kColors) == 147, "CSS Color 3 has 147 extended colour keywords");

void setRgb(uint32_t v, float rgba[4]) {
  for (int k = 0; k < 3; ++k) rgba[k] = float((v >> (16 - 8 * k)) & 0xFF) / 255.0f;
}

// #rgb, #rgba, #rrggbb, #rrggbbaa (CSS Color 3 §4.2.1; the forms with alpha from CSS Color 4).
bool parseHexColor(std::string_view h, float rgba[4]) {
  if ((h.size() != 3 && h.size() != 4 && h.size() != 6 && h.size() != 8) ||
      h.find_first_not_of("0123456789abcdefABCDEF") != std::string_view::npos)
    return false;
  uint32_t v = 0;
  std::from_chars(h.data(), h.data() + h.size(), v, 16);
  if (h.size() <= 4) {  // each digit doubled: #f80 is #ff8800
    uint32_t wide = 0;
    for (size_t k = 0; k < h.size(); ++k) {
      const size_t shift = h.size() - 1 - k;  // digit k from the left
      wide |= (((v >> (4 * shift)) & 0xF) * 0x11) << (8 * shift);
    }
    v = wide;
  }
  const bool alpha = h.size() == 4 || h.size() == 8;
  setRgb(alpha ? v >> 8 : v, rgba);
  rgba[3] = alpha ? float(v & 0xFF) / 255.0f : 1.0f;
  return true;
}

// CSS Color 3 §4.2.4: HSL to RGB, h in turns, s and l in 0..1.
double hueToRgb(double m1, double m2, double h) {
  if (h < 0) h += 1;
  if (h > 1) h -= 1;
  if (h * 6 < 1) return m1 + (m2 - m1) * h * 6;
  if (h * 2 < 1) return m2;
  if (h * 3 < 2) return m1 + (m2 - m1) * (2.0 / 3 - h) * 6;
  return m1;
}
void hslToRgb(double h, double s, double l, float rgba[4]) {
  const double m2 = l <= 0.5 ? l * (s + 1) : l + s - l * s, m1 = l * 2 - m2;
  rgba[0] = float(hueToRgb(m1, m2, h + 1.0 / 3));
  rgba[1] = float(hueToRgb(m1, m2, h));
  rgba[2] = float(hueToRgb(m1, m2, h - 1.0 / 3));
}

// rgb(), rgba(), hsl(), hsla(): `name` lower case, `args` from the '(' on.
bool parseColorFunction(std::string_view name, std::string_view args, float rgba[4]) {
  const bool rgb = name == "rgb" || name == "rgba", hsl = name == "hsl" || name == "hsla";
  if ((!rgb && !hsl) || args.size() < 2 || args.back() != ')') return false;
  const std::string_view body = args.substr(1, args.size() - 2);
  double v[4] = {0, 0, 0, 1};
  bool percent[4] = {false, false, false, false};
  size_t at = 0;
  int n = 0;
  for (; n < 4; ++n) {
    size_t next = at;  // a separator counts only with a number after it
    if (n > 0) {
      skipSpaces(body, next);
      if (next < body.size() && (body[next] == ',' || (n == 3 && body[next] == '/'))) ++next;
    }
    if (!parseNumber(body, next, v[n])) break;
    at = next;
    if (at < body.size() && body[at] == '%') {
      percent[n] = true;
      ++at;
    } else if (hsl && n == 0 && equalsIgnoringCase(body.substr(at, 3), "deg")) {
      at += 3;
    }
  }
  skipSpaces(body, at);
  if ((n != 3 && n != 4) || at != body.size()) return false;
  rgba[3] = float(std::clamp(percent[3] ? v[3] / 100 : v[3], 0.0, 1.0));
  if (rgb) {
    // All numbers (0..255) or all percentages; out of range values are clamped (§4.2.1).
    if (percent[0] != percent[1] || percent[0] != percent[2]) return false;
    for (int k = 0; k < 3; ++k) rgba[k] = float(std::clamp(percent[k] ? v[k] / 100 : v[k] / 255, 0.0, 1.0));
    return true;
  }
  // The hue a number of degrees (any value, taken modulo 360); saturation and lightness
  // percentages, clamped to 0..100% (§4.2.4).
  if (percent[0] || !percent[1] || !percent[2]) return false;
  const double h = std::fmod(std::fmod(v[0], 360) + 360, 360) / 360;
  hslToRgb(h, std::clamp(v[1] / 100, 0.0, 1.0), std::clamp(v[2] / 100, 0.0, 1.0), rgba);
  return true;
}

}  // namespace

Affine operator*(const Affine& m, const Affine& n) {
  return {m.a * n.a + m.c * n.b, m.b * n.a + m.d * n.b,       m.a * n.c + m.c * n.d,
          m.b * n.c + m.d * n.d, m.a * n.e + m.c * n.f + m.e, m.b * n.e + m.d * n.f + m.f};
}

double maxScale(const Affine& m) {
  // Singular values of [a c; b d]: s^2 = (S +- sqrt(S^2 - 4 det^2)) / 2, S the squared norm.
  const double S = m.a * m.a + m.b * m.b + m.c * m.c + m.d * m.d, det = m.a * m.d - m.b * m.c;
  return std::sqrt((S + std::sqrt(std::max(0.0, S * S - 4 * det * det))) / 2);
}

std::string_view trim(std::string_view s) {
  size_t b = 0, e = s.size();
  while (b < e && isSpace(s[b])) ++b;
  while (e > b && isSpace(s[e - 1])) --e;
  return s.substr(b, e - b);
}

bool parseNumber(std::string_view s, size_t& at, double& out) {
  skipSpaces(s, at);
  size_t i = at;
  if (i < s.size() && s[i] == '+') ++i;  // from_chars takes '-' but not '+'
  if (i >= s.size() || !(std::isdigit((unsigned char)s[i]) || s[i] == '.' || s[i] == '-')) return false;
  if (s[i] == '-' && (i + 1 >= s.size() || !(std::isdigit((unsigned char)s[i + 1]) || s[i + 1] == '.'))) return false;
  // "1.5.5" is 1.5 then .5; from_chars stops at the second '.', as the grammar does.
  const auto r = std::from_chars(s.data() + i, s.data() + s.size(), out);
  if (r.ec != std::errc() || !std::isfinite(out)) return false;
  at = size_t(r.ptr - s.data());
  return true;
}

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower((unsigned char)a[i]) != std::tolower((unsigned char)b[i])) return false;
  return true;
}

bool parseLength(std::string_view s, Length& out) {
  s = trim(s);
  size_t at = 0;
  if (!parseNumber(s, at, out.value)) return false;
  const std::string_view unit = s.substr(at);
  const struct {
    const char* name;
    Unit unit;
  } units[] = {{"", Unit::Px},   {"px", Unit::Px}, {"pt", Unit::Pt}, {"pc", Unit::Pc}, {"mm", Unit::Mm},
               {"cm", Unit::Cm}, {"in", Unit::In}, {"em", Unit::Em}, {"ex", Unit::Ex}, {"%", Unit::Percent}};
  for (const auto& u : units)
    if (equalsIgnoringCase(unit, u.name)) {
      out.unit = u.unit;
      return true;
    }
  return false;
}

double resolveLength(const Length& l, double fontSize, double percentBase) {
  switch (l.unit) {
    case Unit::Px: return l.value;
    case Unit::Pt: return l.value * 96 / 72;  // CSS Values 3 §6.2: 1in = 96px = 72pt = 6pc
    case Unit::Pc: return l.value * 16;
    case Unit::Mm: return l.value * 96 / 25.4;
    case Unit::Cm: return l.value * 96 / 2.54;
    case Unit::In: return l.value * 96;
    case Unit::Em: return l.value * fontSize;
    case Unit::Ex: return l.value * fontSize / 2;  // CSS: 0.5em where the x-height is not known
    case Unit::Percent: return l.value / 100 * percentBase;
  }
  return l.value;
}

bool parseNumberList(std::string_view s, std::vector<double>& out, size_t* errorAt) {
  out.clear();
  size_t at = 0;
  skipSpaces(s, at);
  while (at < s.size()) {
    double v;
    if (!parseNumber(s, at, v)) {
      if (errorAt) *errorAt = at;
      return false;
    }
    out.push_back(v);
    skipSeparator(s, at);
  }
  return true;
}

Expected<Affine> parseTransform(std::string_view s) {
  Affine m;
  size_t at = 0;
  skipSeparator(s, at);
  while (at < s.size()) {
    const size_t nameBegin = at;
    while (at < s.size() && std::isalpha((unsigned char)s[at])) ++at;
    const std::string_view name = s.substr(nameBegin, at - nameBegin);
    skipSpaces(s, at);
    if (at >= s.size() || s[at] != '(') return Error{"expected '(' after '" + std::string(name) + "' in transform"};
    ++at;
    double v[6];
    int n = 0;
    skipSpaces(s, at);
    while (at < s.size() && s[at] != ')') {
      if (n == 6 || !parseNumber(s, at, v[n])) return Error{"bad number in transform " + std::string(name) + "()"};
      ++n;
      skipSeparator(s, at);
    }
    if (at >= s.size()) return Error{"missing ')' in transform"};
    ++at;
    const double rad = n > 0 ? v[0] * std::numbers::pi / 180 : 0;
    Affine t;
    if (name == "matrix" && n == 6) t = {v[0], v[1], v[2], v[3], v[4], v[5]};
    else if (name == "translate" && (n == 1 || n == 2)) t = {1, 0, 0, 1, v[0], n == 2 ? v[1] : 0};
    else if (name == "scale" && (n == 1 || n == 2)) t = {v[0], 0, 0, n == 2 ? v[1] : v[0], 0, 0};
    else if (name == "rotate" && (n == 1 || n == 3)) {
      const Affine r{std::cos(rad), std::sin(rad), -std::sin(rad), std::cos(rad), 0, 0};
      t = n == 1 ? r : Affine{1, 0, 0, 1, v[1], v[2]} * r * Affine{1, 0, 0, 1, -v[1], -v[2]};
    } else if (name == "skewX" && n == 1) t = {1, 0, std::tan(rad), 1, 0, 0};
    else if (name == "skewY" && n == 1) t = {1, std::tan(rad), 0, 1, 0, 0};
    else return Error{"unknown transform " + std::string(name) + "() with " + std::to_string(n) + " values"};
    m = m * t;
    skipSeparator(s, at);
  }
  return m;
}

bool parseColor(std::string_view s, float rgba[4]) {
  s = trim(s);
  if (!s.empty() && s[0] == '#') return parseHexColor(s.substr(1), rgba);
  std::string lower(s);
  for (char& c : lower) c = char(std::tolower((unsigned char)c));
  if (lower == "transparent") {  // CSS Color 3 §4.2.3: rgba(0, 0, 0, 0)
    std::fill(rgba, rgba + 4, 0.0f);
    return true;
  }
  const size_t open = lower.find('(');
  if (open != std::string::npos) return parseColorFunction(lower.substr(0, open), s.substr(open), rgba);
  const NamedColor* it =
      std::lower_bound(std::begin(kColors), std::end(kColors), lower,
                       [](const NamedColor& c, const std::string& n) { return n.compare(c.name) > 0; });
  if (it == std::end(kColors) || lower != it->name) return false;
  setRgb(it->rgb, rgba);
  rgba[3] = 1;
  return true;
}

Path parsePathData(std::string_view d, double tolerance, std::string* error) {
  Path path;
  Vec2 pen{0, 0}, start{0, 0}, lastControl{0, 0};
  char previous = 0;  // the previous command, for S/T reflection
  size_t at = 0;
  char command = 0;
  // Everything before the bad segment is kept.
  auto fail = [&](size_t where, const std::string& what) {
    if (error)
      *error = where >= d.size() ? "bad path data at the end: " + what
                                 : "bad path data at character " + std::to_string(where + 1) + ": " + what;
    return std::move(path);
  };
  // A drawing command after Z (no moveto) starts a new subpath at the closed one's start.
  auto current = [&]() -> Subpath& {
    if (path.empty() || path.back().closed) path.push_back({pen, {}, false});
    return path.back();
  };
  auto push = [&](Segment s) { current().segments.push_back(s); };
  skipSpaces(d, at);
  while (at < d.size()) {
    if (std::isalpha((unsigned char)d[at])) {
      command = d[at++];
      if (std::string_view("MmZzLlHhVvCcSsQqTtAa").find(command) == std::string_view::npos)
        return fail(at - 1, std::string("unknown command '") + command + "'");
    } else if (command == 0) {
      return fail(at, "expected a command (M or m) first");
    } else if (command == 'Z' || command == 'z') {
      return fail(at, "expected a command after Z");
    }
    if (path.empty() && command != 'M' && command != 'm') return fail(at - 1, "path data must start with M or m");
    const bool rel = std::islower((unsigned char)command);
    const char upper = char(std::toupper((unsigned char)command));
    double v[7];
    const int n = argumentCount(upper);
    for (int k = 0; k < n; ++k) {
      if (k > 0) skipSeparator(d, at);
      if (upper == 'A' && (k == 3 || k == 4)) {  // flags: one character, no separator needed
        skipSpaces(d, at);
        if (at >= d.size() || (d[at] != '0' && d[at] != '1')) return fail(at, "expected an arc flag (0 or 1)");
        v[k] = d[at++] - '0';
        continue;
      }
      if (!parseNumber(d, at, v[k])) return fail(at, std::string("expected a number for '") + command + "'");
    }
    auto pt = [&](int k) { return rel ? Vec2{pen.x + v[k], pen.y + v[k + 1]} : Vec2{v[k], v[k + 1]}; };
    switch (upper) {
      case 'M':
        pen = start = pt(0);
        path.push_back({pen, {}, false});
        command = rel ? 'l' : 'L';  // SVG 1.1 §8.3.2: pairs after a moveto are linetos
        break;
      case 'Z':
        if (pen.x != start.x || pen.y != start.y) push({Segment::Line, {pen, start, {}, {}}});
        current().closed = true;
        pen = start;
        break;
      case 'L': {
        const Vec2 p = pt(0);
        push({Segment::Line, {pen, p, {}, {}}});
        pen = p;
        break;
      }
      case 'H':
      case 'V': {
        Vec2 p = pen;
        (upper == 'H' ? p.x : p.y) = v[0] + (rel ? (upper == 'H' ? pen.x : pen.y) : 0);
        push({Segment::Line, {pen, p, {}, {}}});
        pen = p;
        break;
      }
      case 'C':
      case 'S': {
        const bool smooth = upper == 'S';
        const Vec2 reflected =
            std::string_view("CcSs").find(previous) != std::string_view::npos ? 2.0 * pen - lastControl : pen;
        const Vec2 c1 = smooth ? reflected : pt(0), c2 = pt(smooth ? 0 : 2), p = pt(smooth ? 2 : 4);
        push({Segment::Cubic, {pen, c1, c2, p}});
        lastControl = c2;
        pen = p;
        break;
      }
      case 'Q':
      case 'T': {
        const bool smooth = upper == 'T';
        const Vec2 reflected =
            std::string_view("QqTt").find(previous) != std::string_view::npos ? 2.0 * pen - lastControl : pen;
        const Vec2 c = smooth ? reflected : pt(0), p = pt(smooth ? 0 : 2);
        push({Segment::Quadratic, {pen, c, p, {}}});
        lastControl = c;
        pen = p;
        break;
      }
      case 'A': {
        const Vec2 p = pt(5);
        appendArc(current().segments, pen, v[0], v[1], v[2], v[3] != 0, v[4] != 0, p, tolerance);
        pen = p;
        break;
      }
    }
    previous = upper == 'M' ? 'M' : command;
    skipSeparator(d, at);
  }
  return path;
}

}  // namespace meshtext::svg
