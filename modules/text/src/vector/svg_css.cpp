// Style sheets (svg.h): <style> content as CSS 2.1 has it. §4.1.7 rule sets (selector list,
// declaration block), §4.1.8 declarations and !important, §4.1.9 comments, §4.2 rules for
// handling parsing errors (what cannot be read is skipped up to the end of its block),
// §5.2-§5.9 selectors (here: type, universal, class, id, descendant and child), §6.4.3
// specificity. The cascade itself (which declaration wins) is the importer's
// (svg_import.cpp, Declarations).
#include <tinyxml2.h>

#include <algorithm>
#include <cctype>

#include "vector/svg.h"

namespace meshtext::svg {

namespace {

bool nameChar(char c) { return std::isalnum((unsigned char)c) || c == '-' || c == '_' || (unsigned char)c >= 0x80; }

int linesIn(std::string_view s) { return int(std::count(s.begin(), s.end(), '\n')); }

// One selector (no commas) -> rule compounds; false for what we do not read.
bool parseSelector(std::string_view s, CssRule& rule) {
  s = trim(s);
  if (s.empty()) return false;
  size_t at = 0;
  char pending = 0;  // combinator before the next compound
  while (at < s.size()) {
    CssCompound c;
    bool any = false;
    while (at < s.size() && !std::isspace((unsigned char)s[at]) && s[at] != '>') {
      const char k = s[at];
      size_t end = at + (k == '.' || k == '#' || k == '*' ? 1 : 0);
      if (k == '*') {
        at = end;
        any = true;
        continue;
      }
      const size_t nameBegin = end;
      while (end < s.size() && nameChar(s[end])) ++end;
      if (end == nameBegin) return false;  // '[', ':', '+', '~', a namespace '|' ...
      const std::string name(s.substr(nameBegin, end - nameBegin));
      if (k == '.') c.classes.push_back(name);
      else if (k == '#') c.id = name;
      else c.type = name;
      any = true;
      at = end;
    }
    if (!any) return false;
    if (!rule.compounds.empty()) rule.combinators.push_back(pending ? pending : ' ');
    rule.compounds.push_back(std::move(c));
    pending = 0;
    while (at < s.size() && (std::isspace((unsigned char)s[at]) || s[at] == '>')) {
      if (s[at] == '>') {
        if (pending == '>') return false;
        pending = '>';
      }
      ++at;
    }
    if (at == s.size() && pending == '>') return false;
  }
  uint32_t ids = 0, classes = 0, types = 0;
  for (const CssCompound& c : rule.compounds) {
    ids += !c.id.empty();
    classes += uint32_t(c.classes.size());
    types += !c.type.empty();
  }
  rule.specificity = std::min(ids, 255u) << 16 | std::min(classes, 255u) << 8 | std::min(types, 255u);
  return true;
}

bool compoundMatches(const CssCompound& c, const tinyxml2::XMLElement* el) {
  if (!c.type.empty()) {
    std::string_view n(el->Name());
    if (const size_t colon = n.find(':'); colon != std::string_view::npos) n = n.substr(colon + 1);
    if (n != c.type) return false;
  }
  if (!c.id.empty()) {
    const char* id = el->Attribute("id");
    if (!id || c.id != id) return false;
  }
  if (!c.classes.empty()) {
    const char* cls = el->Attribute("class");
    if (!cls) return false;
    const std::string_view list(cls);
    for (const std::string& want : c.classes) {
      bool found = false;
      for (size_t at = 0; at < list.size() && !found;) {
        while (at < list.size() && std::isspace((unsigned char)list[at])) ++at;
        size_t end = at;
        while (end < list.size() && !std::isspace((unsigned char)list[end])) ++end;
        found = list.substr(at, end - at) == want;
        at = end;
      }
      if (!found) return false;
    }
  }
  return true;
}

// Compounds [0, k] against `el` and its ancestors, compound k on `el` itself.
bool matchesFrom(const CssRule& rule, size_t k, const tinyxml2::XMLElement* el) {
  if (!compoundMatches(rule.compounds[k], el)) return false;
  if (k == 0) return true;
  const tinyxml2::XMLElement* up = el->Parent() ? el->Parent()->ToElement() : nullptr;
  if (rule.combinators[k - 1] == '>') return up && matchesFrom(rule, k - 1, up);
  for (; up; up = up->Parent() ? up->Parent()->ToElement() : nullptr)
    if (matchesFrom(rule, k - 1, up)) return true;
  return false;
}

}  // namespace

std::string stripCssComments(std::string_view in) {
  std::string text;
  while (!in.empty()) {
    const size_t c = in.find("/*");
    text += in.substr(0, c);
    if (c == std::string_view::npos) break;
    const size_t end = in.find("*/", c + 2);
    // Newlines of the comment kept, so lines still count right.
    const std::string_view comment = in.substr(c, end == std::string_view::npos ? std::string_view::npos : end - c);
    text.append(size_t(linesIn(comment)), '\n');
    in = end == std::string_view::npos ? std::string_view{} : in.substr(end + 2);
  }
  return text;
}

std::vector<CssDeclaration> parseDeclarations(std::string_view rest, int line,
                                              std::vector<std::pair<int, std::string>>* problems) {
  std::vector<CssDeclaration> out;
  while (!rest.empty()) {
    const size_t semi = rest.find(';');
    const std::string_view decl = rest.substr(0, semi);
    rest = semi == std::string_view::npos ? std::string_view{} : rest.substr(semi + 1);
    const size_t colon = decl.find(':');
    const int at = line + linesIn(decl.substr(0, colon == std::string_view::npos ? decl.size() : colon));
    const int begins = line + linesIn(decl.substr(0, std::min(decl.size(), decl.find_first_not_of(" \t\r\n\f"))));
    line += linesIn(decl);
    if (colon == std::string_view::npos) {
      // CSS 2.1 §4.2: a malformed declaration is skipped (an empty one is no error).
      if (problems && !trim(decl).empty())
        problems->emplace_back(begins, "declaration '" + std::string(trim(decl)) + "' without a ':', skipped");
      continue;
    }
    CssDeclaration d;
    std::string_view value = trim(decl.substr(colon + 1));
    if (const size_t bang = value.rfind('!');
        bang != std::string_view::npos && equalsIgnoringCase(trim(value.substr(bang + 1)), "important")) {
      value = trim(value.substr(0, bang));
      d.important = true;
    }
    for (char c : trim(decl.substr(0, colon))) d.property += char(std::tolower((unsigned char)c));
    d.value = std::string(value);
    d.line = at;
    out.push_back(std::move(d));
  }
  return out;
}

void parseStyleSheet(std::string_view raw, int line, StyleSheet& sheet,
                     std::vector<std::pair<int, std::string>>& problems) {
  const std::string text = stripCssComments(raw);
  std::string_view rest = text;
  auto advance = [&](size_t n) {
    line += linesIn(rest.substr(0, n));
    rest = rest.substr(std::min(n, rest.size()));
  };
  while (true) {
    const size_t skip = rest.find_first_not_of(" \t\r\n\f");
    if (skip == std::string_view::npos) break;
    advance(skip);
    const int ruleLine = line;
    const size_t open = rest.find('{');
    if (rest[0] == '@') {
      // At-rules (@media, @import, @font-face ...): skipped to their ';' or their block's end.
      const size_t semi = rest.find(';');
      const std::string name(rest.substr(0, std::min(rest.find_first_of(" \t\r\n{;"), rest.size())));
      problems.emplace_back(ruleLine, "at-rule " + name + " not supported, skipped");
      if (semi != std::string_view::npos && (open == std::string_view::npos || semi < open)) {
        advance(semi + 1);
        continue;
      }
      if (open == std::string_view::npos) break;
      int depth = 0;  // a block of nested blocks (@media): to its matching '}'
      size_t at = open;
      for (; at < rest.size(); ++at) {
        if (rest[at] == '{') ++depth;
        else if (rest[at] == '}' && --depth == 0) break;
      }
      advance(at + 1);
      continue;
    }
    const size_t close = open == std::string_view::npos ? open : rest.find('}', open);
    if (close == std::string_view::npos) {
      problems.emplace_back(ruleLine, "a rule without its '}', skipped");
      break;
    }
    const std::string_view selectors = rest.substr(0, open);
    const int blockLine = line + linesIn(rest.substr(0, open));
    const std::vector<CssDeclaration> decls =
        parseDeclarations(rest.substr(open + 1, close - open - 1), blockLine, &problems);
    for (size_t at = 0; at <= selectors.size();) {
      const size_t comma = std::min(selectors.find(',', at), selectors.size());
      const std::string_view one = trim(selectors.substr(at, comma - at));
      CssRule rule;
      if (parseSelector(one, rule)) {
        rule.declarations = decls;
        sheet.rules.push_back(std::move(rule));
      } else {
        problems.emplace_back(ruleLine, "selector '" + std::string(one) + "' not supported, its rule skipped");
      }
      at = comma + 1;
    }
    advance(close + 1);
  }
}

bool selectorMatches(const CssRule& rule, const tinyxml2::XMLElement* el) {
  return !rule.compounds.empty() && matchesFrom(rule, rule.compounds.size() - 1, el);
}

}  // namespace meshtext::svg
