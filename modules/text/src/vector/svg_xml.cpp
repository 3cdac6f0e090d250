// The internal DTD subset of an SVG file (svg.h expandInternalEntities). XML 1.0 (fifth
// edition): §2.8 the document type declaration, §4.2 entity declarations, §4.4.4-§4.4.5
// references included where they stand (in content as content, in attribute values as text),
// §4.5 a literal entity value's character references replaced when it is declared, §3.3.3
// attribute-value normalization (line ends become spaces). tinyxml2 reads none of the DTD and
// knows only the five predefined entities, so the document it parses is this one: the subset
// left out (its lines kept) and each reference to a declared entity replaced by its text.
#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include "vector/svg.h"

namespace meshtext::svg {

namespace {

// Past this many bytes of replacement text a document stops being expanded (nested entities
// grow exponentially: "billion laughs").
constexpr size_t kMaxExpansion = size_t(4) << 20;
constexpr int kMaxDepth = 16;  // entities within entities

bool nameStart(char c) { return std::isalpha((unsigned char)c) || c == '_' || c == ':' || (unsigned char)c >= 0x80; }
bool nameChar(char c) { return nameStart(c) || std::isdigit((unsigned char)c) || c == '-' || c == '.'; }
bool space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

bool predefined(std::string_view n) { return n == "lt" || n == "gt" || n == "amp" || n == "apos" || n == "quot"; }

// UTF-8 of code point c (0 for one XML does not allow).
std::string utf8(uint32_t c) {
  std::string s;
  if (c == 0 || c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF)) return s;
  if (c < 0x80) {
    s += char(c);
  } else if (c < 0x800) {
    s += char(0xC0 | c >> 6), s += char(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    s += char(0xE0 | c >> 12), s += char(0x80 | (c >> 6 & 0x3F)), s += char(0x80 | (c & 0x3F));
  } else {
    s += char(0xF0 | c >> 18), s += char(0x80 | (c >> 12 & 0x3F)), s += char(0x80 | (c >> 6 & 0x3F));
    s += char(0x80 | (c & 0x3F));
  }
  return s;
}

// Past the space, comment or processing instruction at `i` (i itself where none starts there).
size_t skipMisc(std::string_view text, size_t i) {
  if (space(text[i])) return i + 1;
  for (const auto& [open, close] : {std::pair<std::string_view, std::string_view>{"<!--", "-->"}, {"<?", "?>"}}) {
    if (text.compare(i, open.size(), open) != 0) continue;
    const size_t end = text.find(close, i + open.size());
    return end == std::string_view::npos ? text.size() : end + close.size();
  }
  return i;
}

// The name at `at` of `s` (empty where none starts there).
std::string_view nameAt(std::string_view s, size_t at) {
  if (at >= s.size() || !nameStart(s[at])) return {};
  size_t end = at + 1;
  while (end < s.size() && nameChar(s[end])) ++end;
  return s.substr(at, end - at);
}

// The first of `stops` at or after `i` outside quoted literals (text.size() where none).
size_t outsideQuotes(std::string_view text, size_t i, std::string_view stops) {
  for (char quote = 0; i < text.size(); ++i) {
    if (quote) quote = text[i] == quote ? 0 : quote;
    else if (text[i] == '"' || text[i] == '\'') quote = text[i];
    else if (stops.find(text[i]) != std::string_view::npos) return i;
  }
  return text.size();
}

struct Expander {
  std::string_view text;
  std::vector<std::pair<int, std::string>>& problems;
  std::map<std::string, std::string, std::less<>> entities;  // name -> replacement text
  size_t expanded = 0;                                       // replacement bytes written and references followed
  bool stopped = false;                                      // past kMaxExpansion or kMaxDepth

  int lineAt(size_t at) const {
    return 1 + int(std::count(text.begin(), text.begin() + std::min(at, text.size()), '\n'));
  }
  std::set<std::string, std::less<>> said;  // each problem once (an undefined name too)
  void problem(size_t at, std::string what) {
    if (said.insert(what).second) problems.emplace_back(lineAt(at), std::move(what));
  }

  // A literal entity value with its character references replaced (§4.5).
  std::string literalValue(std::string_view v) const {
    std::string out;
    for (size_t i = 0; i < v.size(); ++i) {
      const size_t semi = v.find(';', i);
      if (v[i] != '&' || i + 1 >= v.size() || v[i + 1] != '#' || semi == std::string_view::npos) {
        out += v[i];
        continue;
      }
      const bool hex = i + 2 < v.size() && v[i + 2] == 'x';
      const std::string_view digits = v.substr(i + (hex ? 3 : 2), semi - i - (hex ? 3 : 2));
      uint32_t c = 0;
      bool ok = !digits.empty() && digits.size() <= 8;
      for (char d : digits) {
        const bool dec = std::isdigit((unsigned char)d) != 0, hx = std::isxdigit((unsigned char)d) != 0;
        ok &= hex ? hx : dec;
        c = c * (hex ? 16 : 10) + uint32_t(dec ? d - '0' : std::tolower((unsigned char)d) - 'a' + 10);
      }
      const std::string ch = ok ? utf8(c) : std::string();
      if (ch.empty()) {
        out += v[i];  // not a character reference: kept as written
        continue;
      }
      out += ch == "&" ? "&#38;" : ch == "<" ? "&#60;" : ch;  // still escaped where the value is used
      i = semi;
    }
    return out;
  }

  // One markup declaration of the subset from `at` (after "<!"); returns where it ends.
  size_t declaration(size_t at) {
    const size_t start = at - 2;
    size_t i = at;
    auto skipSpace = [&] {
      while (i < text.size() && space(text[i])) ++i;
    };
    auto toClose = [&] { return std::min(outsideQuotes(text, i, ">") + 1, text.size()); };
    const std::string_view keyword = nameAt(text, i);
    i += keyword.size();
    if (keyword != "ENTITY") {
      // ELEMENT and NOTATION change nothing drawn; ATTLIST could give attributes defaults.
      if (keyword == "ATTLIST") problem(start, "DTD attribute-list declarations not read, ignored");
      return toClose();
    }
    skipSpace();
    const bool parameter = i < text.size() && text[i] == '%';
    if (parameter) ++i, skipSpace();
    const std::string name(nameAt(text, i));
    i += name.size();
    skipSpace();
    if (name.empty()) {
      problem(start, "an entity declaration without a name, ignored");
      return toClose();
    }
    if (i < text.size() && (text[i] == '"' || text[i] == '\'')) {
      const size_t close = text.find(text[i], i + 1);
      if (close == std::string_view::npos) {
        problem(start, "entity '" + name + "': its value has no closing quote, ignored");
        return text.size();
      }
      const std::string value = literalValue(text.substr(i + 1, close - i - 1));
      i = close + 1;
      if (parameter) problem(start, "parameter entity '%" + name + "' not read, ignored");
      else entities.emplace(name, value);  // the first declaration binds (§4.2)
      return toClose();
    }
    problem(start, std::string(parameter ? "parameter entity '%" : "external entity '") + name + "' not loaded");
    return toClose();
  }

  // The internal subset from `at` (after '['); returns the position of its closing ']'.
  size_t subset(size_t at) {
    size_t i = at;
    while (i < text.size()) {
      if (const size_t past = skipMisc(text, i); past != i) {
        i = past;
      } else if (text[i] == ']') {
        return i;
      } else if (text.compare(i, 2, "<!") == 0) {
        i = declaration(i + 2);
      } else if (text[i] == '%') {
        problem(i, "parameter-entity references not read, ignored");
        const size_t semi = text.find(';', i);
        i = semi == std::string_view::npos ? text.size() : semi + 1;
      } else {
        problem(i, "unexpected text in the DTD, skipped to the next declaration");
        const size_t next = text.find_first_of("<]", i + 1);  // past it: text[i] may be '<'
        i = next == std::string_view::npos ? text.size() : next;
      }
    }
    return i;
  }

  // The replacement text of `name` with the entities it refers to expanded, as it goes into an
  // attribute value (quoted by `quote`) or into content (quote 0).
  void replace(std::string_view name, char quote, size_t at, int depth, std::vector<std::string_view>& open,
               std::string& out) {
    const auto it = entities.find(name);
    if (std::find(open.begin(), open.end(), name) != open.end()) {
      problem(at, "entity '" + std::string(name) + "' refers to itself, not expanded");
      return;
    }
    if (depth > kMaxDepth) {  // no deeper, and no more: the rest would only repeat this
      problem(at, "entities nested deeper than " + std::to_string(kMaxDepth) + ", the rest not expanded");
      stopped = true;
      return;
    }
    open.push_back(name);
    const std::string& v = it->second;
    for (size_t i = 0; i < v.size() && !stopped; ++i) {
      if (v[i] == '&' && i + 1 < v.size() && v[i + 1] != '#') {
        const std::string_view inner = nameAt(v, i + 1);
        const size_t end = i + 1 + inner.size();
        if (!inner.empty() && end < v.size() && v[end] == ';' && entities.count(inner)) {
          ++expanded;  // an entity of empty text costs too
          replace(inner, quote, at, depth + 1, open, out);
          i = end;
          continue;
        }
      }
      if (++expanded > kMaxExpansion) {  // bytes written, and references followed (below)
        problem(at, "entities expand past " + std::to_string(kMaxExpansion >> 20) + " MiB, the rest not expanded");
        stopped = true;
        break;
      }
      const char c = v[i];
      // Line ends become spaces (attribute values normalize them; in content they would move
      // every later line number). Markup is text inside an attribute value.
      if (c == '\n' || c == '\r' || (quote && c == '\t')) out += ' ';
      else if (quote && c == '<') out += "&lt;";
      else if (quote && c == quote) out += quote == '"' ? "&quot;" : "&apos;";
      else out += c;
    }
    open.pop_back();
  }

  // The document from `at` on, declared entities replaced outside comments, CDATA sections
  // and processing instructions, undefined ones reported.
  void body(size_t at, std::string& out) {
    char quote = 0;
    bool inTag = false;
    for (size_t i = at; i < text.size(); ++i) {
      const char c = text[i];
      if (!inTag && c == '<') {
        for (const auto& [open, close] : {std::pair{"<!--", "-->"}, {"<![CDATA[", "]]>"}, {"<?", "?>"}}) {
          if (text.compare(i, std::char_traits<char>::length(open), open) != 0) continue;
          const size_t end = text.find(close, i);
          const size_t stop = end == std::string_view::npos ? text.size() : end + std::char_traits<char>::length(close);
          out.append(text.substr(i, stop - i));
          i = stop - 1;
          break;
        }
        if (text[i] != '<') continue;  // a comment, CDATA section or instruction was copied
        inTag = true;
      } else if (inTag) {
        if (quote) quote = c == quote ? 0 : quote;
        else if (c == '"' || c == '\'') quote = c;
        else if (c == '>') inTag = false;
      }
      if (c != '&' || (inTag && !quote) || stopped) {
        out += c;
        continue;
      }
      const std::string_view name = nameAt(text, i + 1);
      const size_t end = i + 1 + name.size();
      if (name.empty() || end >= text.size() || text[end] != ';' || predefined(name)) {
        out += c;  // a character reference, a predefined entity or a bare '&': tinyxml2's
        continue;
      }
      if (!entities.count(name)) {
        problem(i, "undefined entity '&" + std::string(name) + ";', kept as text");
        out += c;
        continue;
      }
      std::vector<std::string_view> open;
      replace(name, quote, i, 0, open, out);
      i = end;
    }
  }
};

}  // namespace

std::string expandInternalEntities(std::string_view text, std::vector<std::pair<int, std::string>>& problems) {
  Expander x{text, problems, {}};
  // The prolog: the XML declaration, comments, instructions, then perhaps the DOCTYPE.
  size_t i = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;  // a UTF-8 byte order mark
  for (size_t past; i < text.size() && (past = skipMisc(text, i)) != i;) i = past;
  std::string out;
  if (text.compare(i, 9, "<!DOCTYPE") != 0) {
    if (text.find('&') == std::string_view::npos) return std::string(text);
    x.body(0, out);  // no DTD: every entity but the predefined five is undefined
    return out;
  }
  // <!DOCTYPE name ExternalID? [subset]? >: the external DTD is not read.
  size_t j = outsideQuotes(text, i + 9, "[>");
  if (j < text.size() && text[j] == '[') {
    j = x.subset(j + 1);
    j = text.find('>', j);
    j = j == std::string_view::npos ? text.size() : j + 1;
  } else if (j < text.size()) {
    ++j;  // past '>'
  }
  // The DOCTYPE's place keeps its line ends, so tinyxml2's line numbers stay the file's.
  out.append(text.substr(0, i));
  out.append(size_t(std::count(text.begin() + i, text.begin() + j, '\n')), '\n');
  x.body(j, out);
  return out;
}

}  // namespace meshtext::svg
