// The markup parser (meshtext/rich_text.h, "Markup"), in three passes over the markup:
//   1. tokens: text (escapes replaced), opening tags, closing tags, icons; a tag that is not
//      well formed or not known, or whose value is bad, becomes literal text with an error;
//   2. matching: a closing tag pairs with the innermost open tag when their names agree, else it
//      is literal text; tags still open at the end are literal text;
//   3. output: the text of every token in order, each piece in the style of the paired opening
//      tags around it, as spans (equal neighbours merged).
#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "meshtext/rich_text.h"

namespace meshtext {

namespace {

enum class Kind : uint8_t { Text, Open, Close, Icon };

struct Token {
  Kind kind = Kind::Text;
  uint32_t byte = 0;  // where it starts in the markup
  std::string text;   // Text: its characters; tags: the tag as written
  std::string name, value;
  bool paired = false;  // an Open or Close matched with its partner
};

struct Style {
  bool hasColor = false;
  float color[4] = {1, 1, 1, 1};
  bool bold = false, italic = false;
  float size = 0, scale = 1;
  uint8_t decorations = 0;
};

struct NamedColor {
  const char* name;
  uint8_t r, g, b;
};
constexpr NamedColor kColors[] = {{"black", 0, 0, 0},      {"white", 255, 255, 255}, {"red", 255, 0, 0},
                                  {"green", 0, 128, 0},    {"blue", 0, 0, 255},      {"yellow", 255, 255, 0},
                                  {"cyan", 0, 255, 255},   {"magenta", 255, 0, 255}, {"orange", 255, 165, 0},
                                  {"gray", 128, 128, 128}, {"grey", 128, 128, 128},  {"purple", 128, 0, 128}};

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// #rrggbb, #rrggbbaa or a name (CSS's values for the names) -> sRGB, straight alpha.
bool parseColor(const std::string& v, float out[4]) {
  for (const NamedColor& c : kColors)
    if (v == c.name) {
      out[0] = c.r / 255.0f, out[1] = c.g / 255.0f, out[2] = c.b / 255.0f, out[3] = 1;
      return true;
    }
  if (v.size() != 7 && v.size() != 9) return false;
  if (v[0] != '#') return false;
  out[3] = 1;
  for (size_t k = 1; k < v.size(); k += 2) {
    const int hi = hexDigit(v[k]), lo = hexDigit(v[k + 1]);
    if (hi < 0 || lo < 0) return false;
    out[k / 2] = float(hi * 16 + lo) / 255.0f;
  }
  return true;
}

// N or N% with N a positive finite number (digits and at most one '.').
bool parseSize(const std::string& v, float& size, bool& percent) {
  percent = !v.empty() && v.back() == '%';
  const std::string number = percent ? v.substr(0, v.size() - 1) : v;
  if (number.empty() || number.find_first_not_of("0123456789.") != std::string::npos ||
      std::count(number.begin(), number.end(), '.') > 1 || number == ".")
    return false;
  size = std::strtof(number.c_str(), nullptr);
  return std::isfinite(size) && size > 0;
}

const IconName* findIcon(const MarkupFonts& fonts, const std::string& name) {
  for (const IconName& i : fonts.icons)
    if (i.name == name) return &i;
  return nullptr;
}

bool isTagName(const std::string& name) {
  return name == "color" || name == "b" || name == "i" || name == "size" || name == "u" || name == "s" ||
         name == "icon";
}

// What is wrong with the tag (empty: nothing); name and value already split.
std::string tagProblem(const Token& t, const MarkupFonts& fonts) {
  const std::string tag = "'" + t.text + "'";
  if (!isTagName(t.name)) return "unknown tag " + tag;
  if (t.kind == Kind::Close) {
    if (t.name == "icon") return "<icon=NAME> has no closing tag: " + tag;
    return t.value.empty() ? "" : "a closing tag takes no value: " + tag;
  }
  const bool needsValue = t.name == "color" || t.name == "size" || t.name == "icon";
  if (needsValue != !t.value.empty())
    return needsValue ? tag + " needs a value (<" + t.name + "=...>)" : tag + " takes no value";
  float c[4], size;
  bool percent;
  if (t.name == "color" && !parseColor(t.value, c))
    return "bad colour " + tag + " (want #rrggbb, #rrggbbaa or a colour name)";
  if (t.name == "size" && !parseSize(t.value, size, percent))
    return "bad size " + tag + " (want a positive number of pixels, or a percentage)";
  if (t.name == "icon" && !findIcon(fonts, t.value)) return "unknown icon " + tag;
  return "";
}

// The tag from '<' at i to its '>' at j, as a token; a bad one as literal text with an error.
Token tagToken(std::string_view m, size_t i, size_t j, const MarkupFonts& fonts, std::vector<MarkupError>& errors) {
  Token t;
  t.byte = uint32_t(i);
  t.text = std::string(m.substr(i, j + 1 - i));
  std::string_view body = m.substr(i + 1, j - i - 1);
  t.kind = Kind::Open;
  if (!body.empty() && body[0] == '/') t.kind = Kind::Close, body.remove_prefix(1);
  const size_t eq = body.find('=');
  t.name = std::string(body.substr(0, eq));
  if (eq != std::string_view::npos) t.value = std::string(body.substr(eq + 1));
  if (eq != std::string_view::npos && t.value.empty()) t.value = "=";  // "<color=>": a value that is bad
  const std::string problem = tagProblem(t, fonts);
  if (!problem.empty()) {
    errors.push_back({t.byte, problem + "; drawn as text"});
    t.kind = Kind::Text;
    return t;
  }
  if (t.name == "icon") t.kind = Kind::Icon;
  return t;
}

// Pass 1: tokens, with literal text for what is not markup.
void tokenize(std::string_view m, const MarkupFonts& fonts, std::vector<Token>& tokens,
              std::vector<MarkupError>& errors) {
  auto text = [&](size_t at) -> std::string& {
    if (tokens.empty() || tokens.back().kind != Kind::Text) tokens.push_back({Kind::Text, uint32_t(at)});
    return tokens.back().text;
  };
  size_t i = 0;
  while (i < m.size()) {
    if (m[i] == '<') {
      const size_t j = m.find_first_of("<>", i + 1);
      if (j == std::string_view::npos || m[j] == '<') {
        errors.push_back({uint32_t(i), "'<' starts no tag (no '>' after it; write &lt; for a '<'); drawn as text"});
        text(i) += '<';
        ++i;
        continue;
      }
      Token t = tagToken(m, i, j, fonts, errors);
      if (t.kind == Kind::Text) text(i) += t.text;
      else tokens.push_back(std::move(t));
      i = j + 1;
      continue;
    }
    if (m[i] == '&') {
      static const std::pair<std::string_view, char> kEscapes[] = {{"&lt;", '<'}, {"&gt;", '>'}, {"&amp;", '&'}};
      const auto known = std::find_if(std::begin(kEscapes), std::end(kEscapes),
                                      [&](const auto& e) { return m.substr(i, e.first.size()) == e.first; });
      if (known != std::end(kEscapes)) {
        text(i) += known->second;
        i += known->first.size();
        continue;
      }
      size_t j = i + 1;
      while (j < m.size() && j - i <= 32 && (std::isalnum(static_cast<unsigned char>(m[j])) || m[j] == '#')) ++j;
      if (j > i + 1 && j < m.size() && m[j] == ';')
        errors.push_back({uint32_t(i), "unknown escape '" + std::string(m.substr(i, j + 1 - i)) +
                                           "' (known: &lt; &gt; &amp;); drawn as text"});
    }
    const size_t next = std::min(m.find_first_of("<&", i + 1), m.size());
    text(i) += m.substr(i, next - i);
    i = next;
  }
}

// Pass 2: closing tags paired with the innermost open tag; the rest become text.
void match(std::vector<Token>& tokens, std::vector<MarkupError>& errors) {
  std::vector<size_t> open;
  for (size_t k = 0; k < tokens.size(); ++k) {
    Token& t = tokens[k];
    if (t.kind == Kind::Open) open.push_back(k);
    if (t.kind != Kind::Close) continue;
    if (!open.empty() && tokens[open.back()].name == t.name) {
      tokens[open.back()].paired = t.paired = true;
      open.pop_back();
      continue;
    }
    errors.push_back({t.byte, open.empty() ? "'" + t.text + "' closes no open tag; drawn as text"
                                           : "'" + t.text + "' does not close the innermost open tag '" +
                                                 tokens[open.back()].text + "' (byte " +
                                                 std::to_string(tokens[open.back()].byte) + "); drawn as text"});
    t.kind = Kind::Text;
  }
  for (size_t k : open) {
    errors.push_back({tokens[k].byte, "'" + tokens[k].text + "' is never closed; drawn as text"});
    tokens[k].kind = Kind::Text;
  }
  std::sort(errors.begin(), errors.end(), [](const MarkupError& a, const MarkupError& b) { return a.byte < b.byte; });
}

// The style inside the open tags `stack` (outermost first).
Style styleOf(const std::vector<const Token*>& stack) {
  Style s;
  for (const Token* t : stack) {
    if (t->name == "color") s.hasColor = parseColor(t->value, s.color);
    else if (t->name == "b") s.bold = true;
    else if (t->name == "i") s.italic = true;
    else if (t->name == "u") s.decorations |= kUnderline;
    else if (t->name == "s") s.decorations |= kStrikethrough;
    else if (t->name == "size") {
      float v;
      bool percent;
      parseSize(t->value, v, percent);
      if (percent) s.scale *= v / 100;
      else s.size = v, s.scale = 1;
    }
  }
  return s;
}

// The span of a style over [begin, end): the family's face for bold and italic, faux flags
// where it has none.
TextSpan spanOf(const Style& s, const MarkupFonts& f, uint32_t begin, uint32_t end) {
  TextSpan span;
  span.begin = begin, span.end = end;
  span.hasColor = s.hasColor;
  std::copy(s.color, s.color + 4, span.color);
  span.size = s.size, span.sizeScale = s.scale;
  span.decorations = s.decorations;
  span.font = f.regular;
  if (s.bold && s.italic) {
    if (f.boldItalic.valid()) span.font = f.boldItalic;
    else if (f.italic.valid()) span.font = f.italic, span.fauxBold = true;
    else if (f.bold.valid()) span.font = f.bold, span.fauxItalic = true;
    else span.fauxBold = span.fauxItalic = true;
  } else if (s.bold) {
    if (f.bold.valid()) span.font = f.bold;
    else span.fauxBold = true;
  } else if (s.italic) {
    if (f.italic.valid()) span.font = f.italic;
    else span.fauxItalic = true;
  }
  return span;
}

bool isPlain(const Style& s) {
  return !s.hasColor && !s.bold && !s.italic && s.size == 0 && s.scale == 1 && s.decorations == 0;
}

bool sameStyle(const TextSpan& a, const TextSpan& b) {
  return a.font.index == b.font.index && a.size == b.size && a.sizeScale == b.sizeScale && a.hasColor == b.hasColor &&
         std::equal(a.color, a.color + 4, b.color) && a.decorations == b.decorations && a.fauxBold == b.fauxBold &&
         a.fauxItalic == b.fauxItalic && !a.icon.valid() && !b.icon.valid();
}

// Appends the span, merged with the one before when it continues it in the same style.
void addSpan(std::vector<TextSpan>& spans, const TextSpan& s) {
  if (!spans.empty() && spans.back().end == s.begin && sameStyle(spans.back(), s)) spans.back().end = s.end;
  else spans.push_back(s);
}

}  // namespace

void parseMarkup(std::string_view markup, const MarkupFonts& fonts, MarkedUpText& out) {
  out = MarkedUpText{};
  std::vector<Token> tokens;
  tokenize(markup, fonts, tokens, out.errors);
  match(tokens, out.errors);
  std::vector<const Token*> stack;
  for (const Token& t : tokens) {
    const Style style = styleOf(stack);
    const uint32_t begin = uint32_t(out.utf8.size());
    if (t.kind == Kind::Open) stack.push_back(&t);
    else if (t.kind == Kind::Close) stack.pop_back();
    else if (t.kind == Kind::Icon) {
      out.utf8 += "\xEF\xBF\xBC";  // U+FFFC, the icon's place in the text
      TextSpan span = spanOf(style, fonts, begin, uint32_t(out.utf8.size()));
      const IconName* icon = findIcon(fonts, t.value);
      span.icon = icon->art;
      span.iconEm = icon->em;
      out.spans.push_back(span);
    } else {
      out.utf8 += t.text;
      if (!isPlain(style) && out.utf8.size() > begin)
        addSpan(out.spans, spanOf(style, fonts, begin, uint32_t(out.utf8.size())));
    }
  }
}

MarkedUpText parseMarkup(std::string_view markup, const MarkupFonts& fonts) {
  MarkedUpText out;
  parseMarkup(markup, fonts, out);
  return out;
}

}  // namespace meshtext
