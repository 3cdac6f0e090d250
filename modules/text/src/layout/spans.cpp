// Checking spans (meshtext/rich_text.h, "Checking spans"): the spans a component gives,
// repaired into what layoutRichParagraphs needs (in byte order, not overlapping, on UTF-8
// boundaries, inside the string, with usable fields), every repair reported with its byte.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "meshtext/rich_text.h"

namespace meshtext {

namespace {

bool continuation(std::string_view s, uint32_t i) {
  return i < s.size() && (static_cast<unsigned char>(s[i]) & 0xC0) == 0x80;
}

// The start of the UTF-8 sequence byte i lies in (at most 3 continuation bytes back).
uint32_t sequenceStart(std::string_view s, uint32_t i) {
  uint32_t b = i;
  while (b > 0 && i - b < 3 && continuation(s, b)) --b;
  return continuation(s, b) ? i : b;  // not a sequence (stray continuation bytes): unchanged
}

std::string range(const TextSpan& s) {
  return "bytes [" + std::to_string(s.begin) + ", " + std::to_string(s.end) + ")";
}

// The fields of one span that do not depend on the others; false when it is left out.
bool checkFields(std::string_view utf8, TextSpan& s, uint32_t index, uint32_t fontCount, uint32_t artCount,
                 std::vector<SpanProblem>& problems) {
  auto report = [&](uint32_t byte, std::string what) { problems.push_back({index, byte, std::move(what)}); };
  const uint32_t n = uint32_t(utf8.size());
  if (s.begin >= s.end) {
    report(s.begin, range(s) + " hold no text (begin must be below end); left out");
    return false;
  }
  if (s.end > n) {
    report(std::min(s.begin, n), range(s) + " end past the string's " + std::to_string(n) + " bytes; cut there");
    s.end = n;
    if (s.begin >= s.end) return false;
  }
  for (uint32_t* edge : {&s.begin, &s.end}) {
    const uint32_t at = *edge, start = *edge < n ? sequenceStart(utf8, *edge) : *edge;
    if (start == at) continue;
    report(at, std::string(edge == &s.begin ? "begin" : "end") + " = " + std::to_string(at) +
                   " is inside a UTF-8 sequence; moved back to its start, byte " + std::to_string(start));
    *edge = start;
  }
  if (s.begin >= s.end) return false;
  if (s.font.valid() && s.font.index >= fontCount) {
    report(s.begin, "font " + std::to_string(s.font.index) + " is not one of the system's " +
                        std::to_string(fontCount) + " fonts; the component's font is used");
    s.font = FontId{};
  }
  if (!std::isfinite(s.size) || s.size < 0 || !std::isfinite(s.sizeScale) || !(s.sizeScale > 0)) {
    report(s.begin, "size " + std::to_string(s.size) + " x " + std::to_string(s.sizeScale) +
                        " is not a usable size (size >= 0, sizeScale > 0, both finite); the component's size is used");
    s.size = 0, s.sizeScale = 1;
  }
  if (s.hasColor && !(std::isfinite(s.color[0]) && std::isfinite(s.color[1]) && std::isfinite(s.color[2]) &&
                      std::isfinite(s.color[3]))) {
    report(s.begin, "color is not finite; the component's colour is used");
    s.hasColor = false;
  }
  if (s.icon.valid()) {
    const bool one = utf8.substr(s.begin, s.end - s.begin) == "\xEF\xBF\xBC";  // U+FFFC
    if (s.icon.index >= artCount || !one) {
      report(s.begin, s.icon.index >= artCount
                          ? "icon " + std::to_string(s.icon.index) + " is not one of the system's " +
                                std::to_string(artCount) + " drawings; drawn as text"
                          : range(s) + " of an icon must be exactly one U+FFFC; drawn as text");
      s.icon = ArtId{};
    } else if (!(std::isfinite(s.iconEm) && s.iconEm > 0)) {
      report(s.begin, "iconEm " + std::to_string(s.iconEm) + " must be finite and above 0; 1 is used");
      s.iconEm = 1;
    }
  }
  return true;
}

}  // namespace

void checkSpans(std::string_view utf8, std::span<const TextSpan> spans, uint32_t fontCount, uint32_t artCount,
                std::vector<CheckedSpan>& out, std::vector<SpanProblem>& problems) {
  out.clear();
  for (uint32_t i = 0; i < spans.size(); ++i) {
    TextSpan s = spans[i];
    if (checkFields(utf8, s, i, fontCount, artCount, problems)) out.push_back({s, i});
  }
  // In byte order (stable: of two spans with one begin the one given first comes first); a
  // span overlapping the one before starts where that one ends.
  std::stable_sort(out.begin(), out.end(),
                   [](const CheckedSpan& a, const CheckedSpan& b) { return a.span.begin < b.span.begin; });
  uint32_t end = 0;
  size_t kept = 0;
  for (CheckedSpan& c : out) {
    if (c.span.begin < end) {
      const bool gone = c.span.end <= end;
      problems.push_back({c.source, c.span.begin,
                          range(c.span) + " overlap an earlier span, which ends at byte " + std::to_string(end) +
                              (gone ? "; left out" : "; it starts there")});
      if (gone) continue;
      c.span.begin = end;
      if (c.span.icon.valid()) c.span.icon = ArtId{};  // no longer its whole U+FFFC
    }
    end = c.span.end;
    out[kept++] = c;
  }
  out.resize(kept);
}

}  // namespace meshtext
