// Paragraph layout: script itemization, bidirectional text (Unicode Bidirectional
// Algorithm, UAX #9, through FriBidi), font fallback per character, shaping per run
// (HarfBuzz), line breaking (UAX #14, through libunibreak) with wrapping to a width,
// alignment, and the measuring API (caret positions, hit-testing).
//
// Units: em of the chain's first font (every font's positions are scaled by its own units
// per em), first baseline at y = 0, y up, line l at y = -l * lineAdvance.
#include <fribidi/fribidi.h>
#include <hb.h>
#include <linebreak.h>

#include <algorithm>
#include <cmath>

#include "meshtext/layout.h"

namespace meshtext {

namespace {

struct Codepoints {
  std::vector<uint32_t> cp;      // U+FFFD in place of invalid sequences
  std::vector<uint32_t> offset;  // byte offset of each codepoint in the UTF-8 input
};

// Decodes UTF-8 (RFC 3629); an invalid sequence becomes one U+FFFD and decoding resumes at
// the next byte.
void decode(std::string_view s, Codepoints& out) {
  out.cp.clear();
  out.offset.clear();
  size_t i = 0;
  while (i < s.size()) {
    const size_t bad = firstInvalidUtf8(s.substr(i, 4));
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const size_t len = c < 0x80 ? 1 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4;
    out.offset.push_back(uint32_t(i));
    if (bad == 0 || (bad != std::string_view::npos && bad < len)) {
      out.cp.push_back(0xFFFD);
      i += 1;
      continue;
    }
    uint32_t v = len == 1 ? c : len == 2 ? (c & 0x1F) : len == 3 ? (c & 0x0F) : (c & 0x07);
    for (size_t k = 1; k < len; ++k) v = (v << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    out.cp.push_back(v);
    i += len;
  }
}

bool hasGlyph(const ShapingFont& f, uint32_t cp) {
  hb_codepoint_t g;
  return hb_font_get_nominal_glyph(f.font, cp, &g);
}

bool isNeutralScript(hb_script_t s) {
  return s == HB_SCRIPT_COMMON || s == HB_SCRIPT_INHERITED || s == HB_SCRIPT_UNKNOWN;
}

// A run: codepoints [begin, end) of one bidi level, script and font.
struct Item {
  uint32_t begin, end;
  int level;
  hb_script_t script;
  uint32_t font;  // index in the chain
};

struct Shaped {
  uint32_t cp;  // codepoint index of the glyph's cluster (paragraph-relative)
  uint32_t glyphId;
  uint32_t font;
  double advance;  // em
  double dx, dy;   // em
  int level;
};

using LineRange = std::pair<uint32_t, uint32_t>;  // codepoints [first, second) of one line

// UAX #9: the embedding level of each of the paragraph's n codepoints (types, brackets: scratch).
void bidiLevels(const uint32_t* cps, uint32_t n, std::vector<FriBidiLevel>& levels, std::vector<FriBidiCharType>& types,
                std::vector<FriBidiBracketType>& brackets) {
  levels.assign(n, 0);
  if (!n) return;
  types.resize(n);
  brackets.resize(n);
  fribidi_get_bidi_types(cps, n, types.data());
  fribidi_get_bracket_types(cps, n, types.data(), brackets.data());
  FriBidiParType dir = FRIBIDI_PAR_ON;
  if (!fribidi_get_par_embedding_levels_ex(types.data(), brackets.data(), n, &dir, levels.data()))
    levels.assign(n, 0);  // FriBidi failed (out of memory): left to right
}

// Font fallback: the first font of the chain that has cp, else the first font.
uint32_t fallbackFont(std::span<const LayoutFont> chain, uint32_t cp) {
  uint32_t font = 0;
  while (font + 1 < chain.size() && !hasGlyph(*chain[font].shaping, cp)) ++font;
  if (!hasGlyph(*chain[font].shaping, cp)) font = 0;  // no font has it: .notdef of the first
  return font;
}

// Items: same level, script (neutral characters join their neighbour) and font.
void itemize(std::span<const LayoutFont> chain, hb_unicode_funcs_t* ufuncs, const uint32_t* cps, uint32_t n,
             const std::vector<FriBidiLevel>& levels, std::vector<Item>& items) {
  items.clear();
  for (uint32_t i = 0; i < n; ++i) {
    hb_script_t script = hb_unicode_script(ufuncs, cps[i]);
    const uint32_t font = fallbackFont(chain, cps[i]);
    Item* last = items.empty() ? nullptr : &items.back();
    if (last && isNeutralScript(script) && last->level == levels[i] &&
        (hasGlyph(*chain[last->font].shaping, cps[i]) || font == 0)) {
      last->end = i + 1;
      continue;
    }
    if (last && last->level == levels[i] && last->font == font &&
        (script == last->script || isNeutralScript(last->script))) {
      if (isNeutralScript(last->script)) last->script = script;
      last->end = i + 1;
      continue;
    }
    items.push_back({i, i + 1, levels[i], script, font});
  }
}

// Shapes each item in logical order; shaped gets its glyphs in logical order, em.
void shapeItems(std::span<const LayoutFont> chain, hb_buffer_t* buf, const uint32_t* cps, uint32_t n,
                const std::vector<Item>& items, std::vector<Shaped>& shaped) {
  shaped.clear();
  for (const Item& it : items) {
    const ShapingFont& f = *chain[it.font].shaping;
    const double em = 1.0 / f.unitsPerEm;
    hb_buffer_clear_contents(buf);
    hb_buffer_add_codepoints(buf, cps, int(n), it.begin, int(it.end - it.begin));  // context kept
    hb_buffer_set_direction(buf, (it.level & 1) ? HB_DIRECTION_RTL : HB_DIRECTION_LTR);
    hb_buffer_set_script(buf, isNeutralScript(it.script) ? HB_SCRIPT_LATIN : it.script);
    hb_buffer_set_language(buf, hb_language_get_default());
    hb_shape(f.font, buf, nullptr, 0);
    unsigned count = 0;
    const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buf, &count);
    const hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(buf, &count);
    // RTL buffers come out in visual order; store logical order (reverse) for line breaking.
    const size_t first = shaped.size();
    for (unsigned g = 0; g < count; ++g)
      shaped.push_back({info[g].cluster, faceGlyph(f, info[g].codepoint), it.font, pos[g].x_advance * em,
                        pos[g].x_offset * em, pos[g].y_offset * em, it.level});
    if (it.level & 1) std::reverse(shaped.begin() + first, shaped.end());
  }
}

// Cluster widths per codepoint, for line breaking: the advance of each cluster on its first codepoint.
void clusterWidths(const std::vector<Shaped>& shaped, uint32_t n, std::vector<double>& cpWidth) {
  cpWidth.assign(n + 1, 0);
  for (const Shaped& s : shaped) cpWidth[s.cp] += s.advance;
}

// UAX #14: the break opportunity after each of the n codepoints (breakText: scratch).
void breakOpportunities(const uint32_t* cps, uint32_t n, std::vector<uint32_t>& breakText, std::vector<char>& breaks) {
  // libunibreak reads U+FFFF as its end of string (EOS, linebreakdef.h) and fails an
  // assertion when one comes before the end: it gets U+FFFD (also class AL) there.
  breakText.assign(cps, cps + n);
  std::replace(breakText.begin(), breakText.end(), uint32_t(0xFFFF), uint32_t(0xFFFD));
  breaks.assign(n, LINEBREAK_NOBREAK);
  if (n) set_linebreaks_utf32(breakText.data(), n, nullptr, breaks.data());
}

// Greedy wrapping at the break opportunities: the codepoint ranges of the paragraph's lines.
void wrapLines(const uint32_t* cps, uint32_t n, const std::vector<double>& cpWidth, const std::vector<char>& breaks,
               double wrapWidthEm, std::vector<LineRange>& lineRanges) {
  lineRanges.clear();
  uint32_t lineStart = 0, lastBreak = 0;
  double width = 0, widthAtBreak = 0;
  for (uint32_t i = 0; i < n; ++i) {
    width += cpWidth[i];
    const bool space = cps[i] == ' ' || cps[i] == '\t';
    if (wrapWidthEm > 0 && width > wrapWidthEm && !space && lastBreak > lineStart) {
      lineRanges.push_back({lineStart, lastBreak});
      lineStart = lastBreak;
      width -= widthAtBreak;
      lastBreak = lineStart;
    }
    if (breaks[i] == LINEBREAK_ALLOWBREAK) {
      lastBreak = i + 1;
      widthAtBreak = width;
    }
  }
  lineRanges.push_back({lineStart, n});
}

// The glyphs of codepoints [b, e), in logical order, appended to line. Glyphs come in
// logical order item after item, and HarfBuzz's default cluster level keeps clusters
// monotone within an item (hb-buffer.h, HB_BUFFER_CLUSTER_LEVEL_MONOTONE_GRAPHEMES), so when
// `sorted` (checked once per paragraph) the line's glyphs are one contiguous range found by
// binary search: linear layout, not a scan of the paragraph per line. Otherwise every glyph
// is tested, which gives the same glyphs in the same order.
void lineGlyphs(const std::vector<Shaped>& shaped, bool sorted, uint32_t b, uint32_t e,
                std::vector<const Shaped*>& line) {
  if (!sorted) {
    for (const Shaped& s : shaped)
      if (s.cp >= b && s.cp < e) line.push_back(&s);
    return;
  }
  const auto byCp = [](const Shaped& s, uint32_t cp) { return s.cp < cp; };
  const auto first = std::lower_bound(shaped.begin(), shaped.end(), b, byCp);
  const auto last = std::lower_bound(first, shaped.end(), e, byCp);
  for (auto it = first; it != last; ++it) line.push_back(&*it);
}

// Rule L2 of UAX #9: line gets the glyphs of codepoints [b, e) in visual order.
void visualOrder(const std::vector<Shaped>& shaped, bool sorted, uint32_t b, uint32_t e,
                 std::vector<const Shaped*>& line) {
  line.clear();
  lineGlyphs(shaped, sorted, b, e, line);
  // Reverse runs of level >= k, for k from the highest level down to the lowest odd level.
  int maxLevel = 0, minOdd = 1000;
  for (const Shaped* s : line) {
    maxLevel = std::max(maxLevel, s->level);
    if (s->level & 1) minOdd = std::min(minOdd, s->level);
  }
  for (int k = maxLevel; k >= minOdd && k > 0; --k)
    for (size_t i = 0; i < line.size();) {
      if (line[i]->level < k) {
        ++i;
        continue;
      }
      size_t j = i;
      while (j < line.size() && line[j]->level >= k) ++j;
      std::reverse(line.begin() + i, line.begin() + j);
      i = j;
    }
}

// Width of the line of codepoints [b, e), em: trailing spaces do not count (for alignment).
double trimmedWidth(const std::vector<const Shaped*>& line, const uint32_t* cps, const std::vector<double>& cpWidth,
                    uint32_t b, uint32_t e) {
  double width = 0, trimmed = 0;
  for (const Shaped* s : line) width += s->advance;
  trimmed = width;
  for (uint32_t i = e; i > b && (cps[i - 1] == ' ' || cps[i - 1] == '\t'); --i) trimmed -= cpWidth[i - 1];
  return trimmed;
}

// Appends L and its glyphs (visual order, pen from x = 0 on L's baseline) to out; offsets: the paragraph's.
void placeLine(const std::vector<const Shaped*>& line, const uint32_t* offsets, LayoutLine L, TextLayout& out) {
  L.firstGlyph = uint32_t(out.glyphs.size());
  L.glyphCount = uint32_t(line.size());
  double x = 0;
  for (const Shaped* s : line) {
    GlyphPlacement g;
    g.font = s->font;
    g.glyphId = s->glyphId;
    g.x = x + s->dx;
    g.y = L.baselineY + s->dy;
    g.advance = s->advance;
    g.byte = offsets[s->cp];
    g.rtl = (s->level & 1) != 0;
    out.glyphs.push_back(g);
    x += s->advance;
  }
  out.lines.push_back(L);
  out.width = std::max(out.width, L.width);
}

// Alignment within the block (the wrap width when wrapping, else the widest line).
void alignLines(const LayoutOptions& options, TextLayout& out) {
  const double block = options.wrapWidthEm > 0 ? options.wrapWidthEm : out.width;
  for (LayoutLine& L : out.lines) {
    const double shift = options.align == TextAlign::Left     ? 0
                         : options.align == TextAlign::Center ? (block - L.width) / 2
                                                              : block - L.width;
    L.x = shift;
    for (uint32_t g = L.firstGlyph; g < L.firstGlyph + L.glyphCount; ++g) out.glyphs[g].x += shift;
  }
}

}  // namespace

// Per paragraph: embedding levels, items, shaping, cluster widths, break opportunities and
// wrapping, then per line the visual order and positions; alignment last.
void layoutParagraphs(std::span<const LayoutFont> chain, std::string_view utf8, const LayoutOptions& options,
                      TextLayout& out) {
  out = TextLayout{};
  if (chain.empty()) return;
  const ShapingFont& primary = *chain[0].shaping;
  const double em0 = 1.0 / primary.unitsPerEm;
  out.ascender = primary.ascender * em0;
  out.descender = primary.descender * em0;
  out.lineAdvance = (primary.ascender - primary.descender + primary.lineGap) * em0;

  Codepoints all;
  decode(utf8, all);
  out.glyphs.reserve(all.cp.size());  // about one glyph a codepoint: no regrowth of a long text
  hb_unicode_funcs_t* ufuncs = hb_unicode_funcs_get_default();
  hb_buffer_t* buf = hb_buffer_create();

  // Scratch, reused from paragraph to paragraph and line to line (docs/CONTRIBUTING.md §7).
  std::vector<FriBidiCharType> types;
  std::vector<FriBidiBracketType> brackets;
  std::vector<FriBidiLevel> levels;
  std::vector<char> breaks;
  std::vector<uint32_t> breakText;  // the paragraph as libunibreak may read it
  std::vector<Item> items;
  std::vector<Shaped> shaped;
  std::vector<double> cpWidth;  // advance of each codepoint's cluster (on its first codepoint)
  std::vector<LineRange> lineRanges;
  std::vector<const Shaped*> line;  // one line's glyphs in visual order

  size_t pstart = 0;
  uint32_t lineIndex = 0;
  while (pstart <= all.cp.size()) {
    size_t pend = pstart;
    while (pend < all.cp.size() && all.cp[pend] != '\n') ++pend;
    const uint32_t n = uint32_t(pend - pstart);
    const uint32_t* cps = all.cp.data() + pstart;
    bidiLevels(cps, n, levels, types, brackets);
    itemize(chain, ufuncs, cps, n, levels, items);
    shapeItems(chain, buf, cps, n, items, shaped);
    clusterWidths(shaped, n, cpWidth);
    breakOpportunities(cps, n, breakText, breaks);
    wrapLines(cps, n, cpWidth, breaks, options.wrapWidthEm, lineRanges);
    const bool sorted =
        std::is_sorted(shaped.begin(), shaped.end(), [](const Shaped& x, const Shaped& y) { return x.cp < y.cp; });
    for (auto [b, e] : lineRanges) {
      visualOrder(shaped, sorted, b, e, line);
      LayoutLine L;
      L.width = trimmedWidth(line, cps, cpWidth, b, e);
      L.baselineY = -double(lineIndex) * out.lineAdvance;
      L.byteBegin = n ? all.offset[pstart + b]
                      : (pstart < all.offset.size() ? all.offset[pstart] : uint32_t(utf8.size()));
      L.byteEnd = pstart + e < all.offset.size() ? all.offset[pstart + e] : uint32_t(utf8.size());
      placeLine(line, all.offset.data() + pstart, L, out);
      lineIndex++;
    }
    if (pend >= all.cp.size()) break;
    pstart = pend + 1;
  }
  hb_buffer_destroy(buf);

  alignLines(options, out);
  out.height = out.lines.empty() ? 0 : (out.lines.size() - 1) * out.lineAdvance + out.ascender - out.descender;
}

CaretPosition caretAt(const TextLayout& layout, uint32_t byteOffset) {
  CaretPosition best;
  for (uint32_t l = 0; l < layout.lines.size(); ++l) {
    const LayoutLine& L = layout.lines[l];
    if (byteOffset < L.byteBegin || (byteOffset > L.byteEnd && l + 1 < layout.lines.size())) continue;
    best = {l, L.x, L.baselineY};
    // The caret sits before the glyph of the cluster at byteOffset (after it in RTL runs);
    // past the line's last cluster it sits at the line's end.
    double end = L.x;
    for (uint32_t g = L.firstGlyph; g < L.firstGlyph + L.glyphCount; ++g) {
      const GlyphPlacement& p = layout.glyphs[g];
      end = std::max(end, p.x + p.advance);
      if (p.byte == byteOffset) {
        best.x = p.rtl ? p.x + p.advance : p.x;
        return best;
      }
    }
    best.x = end;
    return best;
  }
  return best;
}

uint32_t hitTest(const TextLayout& layout, double x, double y) {
  if (layout.lines.empty()) return 0;
  // The line whose band [baseline + descender, baseline + ascender] is nearest to y.
  uint32_t line = 0;
  double bestDy = 1e300;
  for (uint32_t l = 0; l < layout.lines.size(); ++l) {
    const double mid = layout.lines[l].baselineY + (layout.ascender + layout.descender) / 2;
    if (std::abs(y - mid) < bestDy) bestDy = std::abs(y - mid), line = l;
  }
  const LayoutLine& L = layout.lines[line];
  if (x < L.x) return L.byteBegin;
  if (x >= L.x + L.width) return L.byteEnd;
  uint32_t nearest = L.byteEnd;
  double bestDx = 1e300;
  for (uint32_t g = L.firstGlyph; g < L.firstGlyph + L.glyphCount; ++g) {
    const GlyphPlacement& p = layout.glyphs[g];
    if (x >= p.x && x < p.x + p.advance) return p.byte;
    const double d = x < p.x ? p.x - x : x - p.x - p.advance;
    if (d < bestDx) bestDx = d, nearest = p.byte;
  }
  return nearest;
}

}  // namespace meshtext
