// Paragraph layout: script itemization, bidirectional text (Unicode Bidirectional
// Algorithm, UAX #9, through FriBidi), font fallback per character, shaping per run
// (HarfBuzz), line breaking (UAX #14, through libunibreak) with wrapping to a width,
// alignment, and the measuring API (caret positions, hit-testing). Rich text (spans of other
// font chains and sizes, letter spacing, line height, maximum lines and ellipsis) is the same
// pass with a style per codepoint (meshtext/layout.h, "Rich text").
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

// What a codepoint is laid out with: its span's chain and scale (layoutRichParagraphs).
struct CpStyle {
  uint32_t chain = 0;
  double scale = 1;
  uint32_t span = UINT32_MAX;
  double iconAdvance = -1, iconAscent = 0;  // LayoutSpan's: an inline object's box, em
  bool sameShaping(const CpStyle& o) const {
    return chain == o.chain && scale == o.scale && iconAdvance == o.iconAdvance && iconAscent == o.iconAscent;
  }
};

constexpr uint32_t kObjectReplacement = 0xFFFC;
constexpr uint32_t kIconGlyph = UINT32_MAX;  // Shaped::glyphId of an inline object

using Chains = std::span<const std::span<const LayoutFont>>;

// A run: codepoints [begin, end) of one bidi level, script, chain, scale and font.
struct Item {
  uint32_t begin, end;
  int level;
  hb_script_t script;
  uint32_t font;  // index in the chain
  CpStyle style;
};

constexpr uint32_t kEllipsisCp = UINT32_MAX;  // Shaped::cp of the ellipsis' glyphs

struct Shaped {
  uint32_t cp;  // codepoint index of the glyph's cluster (paragraph-relative)
  uint32_t glyphId;
  uint32_t font;
  double advance;  // em
  double dx, dy;   // em
  int level;
  CpStyle style;
};

using LineRange = std::pair<uint32_t, uint32_t>;  // codepoints [first, second) of one line

// UAX #9: the embedding level of each of the paragraph's n codepoints (types, brackets:
// scratch); returns the paragraph's level (0 left to right, 1 right to left).
int bidiLevels(const uint32_t* cps, uint32_t n, std::vector<FriBidiLevel>& levels, std::vector<FriBidiCharType>& types,
               std::vector<FriBidiBracketType>& brackets) {
  levels.assign(n, 0);
  if (!n) return 0;
  types.resize(n);
  brackets.resize(n);
  fribidi_get_bidi_types(cps, n, types.data());
  fribidi_get_bracket_types(cps, n, types.data(), brackets.data());
  FriBidiParType dir = FRIBIDI_PAR_ON;
  if (!fribidi_get_par_embedding_levels_ex(types.data(), brackets.data(), n, &dir, levels.data())) {
    levels.assign(n, 0);  // FriBidi failed (out of memory): left to right
    return 0;
  }
  return FRIBIDI_IS_RTL(dir) ? 1 : 0;
}

// Font fallback: the first font of the chain that has cp, else the first font.
uint32_t fallbackFont(std::span<const LayoutFont> chain, uint32_t cp) {
  uint32_t font = 0;
  while (font + 1 < chain.size() && !hasGlyph(*chain[font].shaping, cp)) ++font;
  if (!hasGlyph(*chain[font].shaping, cp)) font = 0;  // no font has it: .notdef of the first
  return font;
}

// Items: same level, script (neutral characters join their neighbour), chain, scale and font.
void itemize(Chains chains, hb_unicode_funcs_t* ufuncs, const uint32_t* cps, const CpStyle* styles, uint32_t n,
             const std::vector<FriBidiLevel>& levels, std::vector<Item>& items) {
  items.clear();
  for (uint32_t i = 0; i < n; ++i) {
    hb_script_t script = hb_unicode_script(ufuncs, cps[i]);
    const std::span<const LayoutFont> chain = chains[styles[i].chain];
    const uint32_t font = fallbackFont(chain, cps[i]);
    Item* last = items.empty() ? nullptr : &items.back();
    const bool icon = cps[i] == kObjectReplacement && styles[i].iconAdvance >= 0;
    if (last && (icon || !last->style.sameShaping(styles[i]) || last->script == HB_SCRIPT_INVALID)) last = nullptr;
    if (icon) script = HB_SCRIPT_INVALID;  // an item of its own, not shaped (shapeItems)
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
    items.push_back({i, i + 1, levels[i], script, font, styles[i]});
  }
}

// Letter spacing after every cluster of an item's glyphs shaped[first, end) (logical order):
// on the cluster's visually last glyph, so the glyphs of a cluster keep their places.
void spaceClusters(std::vector<Shaped>& shaped, size_t first, bool rtl, double spacingEm) {
  for (size_t k = first; k < shaped.size(); ++k) {
    const bool visuallyLast = rtl ? (k == first || shaped[k - 1].cp != shaped[k].cp)
                                  : (k + 1 == shaped.size() || shaped[k + 1].cp != shaped[k].cp);
    if (visuallyLast) shaped[k].advance += spacingEm * shaped[k].style.scale;
  }
}

// Where letters are spaced, optional ligatures are not applied (CSS Text 3, "Letter
// spacing": ligatures would hide the spacing inside them); required ones (rlig: Arabic lam-alef)
// are kept. dlig and hlig are off by default.
const hb_feature_t kNoOptionalLigatures[] = {
    {HB_TAG('l', 'i', 'g', 'a'), 0, HB_FEATURE_GLOBAL_START, HB_FEATURE_GLOBAL_END},
    {HB_TAG('c', 'l', 'i', 'g'), 0, HB_FEATURE_GLOBAL_START, HB_FEATURE_GLOBAL_END}};

// Shapes each item in logical order; shaped gets its glyphs in logical order, em.
void shapeItems(Chains chains, hb_buffer_t* buf, const uint32_t* cps, const CpStyle* styles, uint32_t n,
                const std::vector<Item>& items, double spacingEm, std::vector<Shaped>& shaped) {
  shaped.clear();
  for (const Item& it : items) {
    if (it.script == HB_SCRIPT_INVALID) {  // an inline object: its box, no glyph
      shaped.push_back({it.begin, kIconGlyph, 0, it.style.iconAdvance, 0, 0, it.level, styles[it.begin]});
      if (spacingEm != 0) spaceClusters(shaped, shaped.size() - 1, false, spacingEm);
      continue;
    }
    const ShapingFont& f = *chains[it.style.chain][it.font].shaping;
    const double em = it.style.scale / f.unitsPerEm;
    hb_buffer_clear_contents(buf);
    hb_buffer_add_codepoints(buf, cps, int(n), it.begin, int(it.end - it.begin));  // context kept
    hb_buffer_set_direction(buf, (it.level & 1) ? HB_DIRECTION_RTL : HB_DIRECTION_LTR);
    hb_buffer_set_script(buf, isNeutralScript(it.script) ? HB_SCRIPT_LATIN : it.script);
    hb_buffer_set_language(buf, hb_language_get_default());
    if (spacingEm != 0) hb_shape(f.font, buf, kNoOptionalLigatures, 2);
    else hb_shape(f.font, buf, nullptr, 0);
    unsigned count = 0;
    const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buf, &count);
    const hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(buf, &count);
    // RTL buffers come out in visual order; store logical order (reverse) for line breaking.
    const size_t first = shaped.size();
    for (unsigned g = 0; g < count; ++g) {
      CpStyle style = it.style;
      style.span = styles[info[g].cluster].span;  // the span of the cluster's first codepoint
      shaped.push_back({info[g].cluster, faceGlyph(f, info[g].codepoint), it.font, pos[g].x_advance * em,
                        pos[g].x_offset * em, pos[g].y_offset * em, it.level, style});
    }
    if (it.level & 1) std::reverse(shaped.begin() + first, shaped.end());
    if (spacingEm != 0) spaceClusters(shaped, first, (it.level & 1) != 0, spacingEm);
  }
}

// Cluster widths per codepoint, for line breaking: the advance of each cluster on its first codepoint.
void clusterWidths(const std::vector<Shaped>& shaped, uint32_t n, std::vector<double>& cpWidth) {
  cpWidth.assign(n + 1, 0);
  for (const Shaped& s : shaped)
    if (s.cp < n) cpWidth[s.cp] += s.advance;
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

// Appends L and its glyphs (visual order, pen from x = 0 on L's baseline) to out; offsets: the
// paragraph's (the ellipsis' glyphs get the line's end).
void placeLine(const std::vector<const Shaped*>& line, const uint32_t* offsets, LayoutLine L, TextLayout& out) {
  L.firstGlyph = uint32_t(out.glyphs.size());
  L.glyphCount = uint32_t(line.size());
  double x = 0;
  for (const Shaped* s : line) {
    GlyphPlacement g;
    g.font = s->font;
    g.icon = s->glyphId == kIconGlyph;
    g.glyphId = g.icon ? 0 : s->glyphId;
    g.x = x + s->dx;
    g.y = L.baselineY + s->dy;
    g.advance = s->advance;
    g.ellipsis = s->cp == kEllipsisCp;
    g.byte = g.ellipsis ? L.byteEnd : offsets[s->cp];
    g.rtl = (s->level & 1) != 0;
    g.chain = s->style.chain;
    g.scale = s->style.scale;
    g.span = s->style.span;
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

// Each codepoint's style from the spans (sorted, not overlapping: a codepoint takes the last
// span that starts at or before it and still covers it).
void codepointStyles(Chains chains, std::span<const LayoutSpan> spans, const Codepoints& all,
                     std::vector<CpStyle>& styles) {
  styles.assign(all.cp.size(), CpStyle{});
  size_t k = 0;
  for (size_t i = 0; i < all.cp.size(); ++i) {
    const uint32_t byte = all.offset[i];
    while (k < spans.size() && spans[k].end <= byte) ++k;
    if (k == spans.size()) break;
    const LayoutSpan& sp = spans[k];
    if (sp.begin <= byte && sp.chain < chains.size() && !chains[sp.chain].empty() && std::isfinite(sp.scale) &&
        sp.scale > 0)
      styles[i] = {sp.chain, sp.scale, uint32_t(k), sp.iconAdvance, sp.iconAscent};
  }
}

// Scratch of one layout, reused from paragraph to paragraph and line to line
// (docs/CONTRIBUTING.md §7), and the running state of the lines placed so far.
struct Pass {
  Chains chains;
  const LayoutOptions& options;
  Codepoints all;
  std::vector<CpStyle> styles;
  hb_unicode_funcs_t* ufuncs = hb_unicode_funcs_get_default();
  hb_buffer_t* buf = hb_buffer_create();
  std::vector<FriBidiCharType> types;
  std::vector<FriBidiBracketType> brackets;
  std::vector<FriBidiLevel> levels;
  std::vector<char> breaks;
  std::vector<uint32_t> breakText;  // the paragraph as libunibreak may read it
  std::vector<Item> items;
  std::vector<Shaped> shaped;
  std::vector<Shaped> ellipsis;  // the ellipsis' glyphs, visual order
  std::vector<double> cpWidth;   // advance of each codepoint's cluster (on its first codepoint)
  std::vector<LineRange> lineRanges;
  std::vector<const Shaped*> line;  // one line's glyphs in visual order
  // Lines: how many, the last baseline and descender, and the sum of what made the distances
  // between baselines differ from lineAdvance (0 while every line has the first font's extent,
  // so that such layouts keep baseline l at exactly -l * lineAdvance).
  uint32_t lineIndex = 0;
  double baseAscender = 0, baseDescender = 0;  // chains[0]'s first font, em
  double lastDescender = 0, extra = 0;
  bool done = false;  // maxLines reached
  Pass(Chains c, const LayoutOptions& o) : chains(c), options(o) {}
  ~Pass() { hb_buffer_destroy(buf); }
  Pass(const Pass&) = delete;
  Pass& operator=(const Pass&) = delete;
};

// The ellipsis in the style of the codepoint it follows, in the paragraph's direction:
// U+2026 from the first font of the chain that has it, else "..." (meshtext/layout.h).
double shapeEllipsis(Pass& p, const CpStyle& style, int paragraphLevel) {
  p.ellipsis.clear();
  const std::span<const LayoutFont> chain = p.chains[style.chain];
  static const uint32_t kEllipsis[] = {0x2026}, kDots[] = {'.', '.', '.'};
  uint32_t font = fallbackFont(chain, 0x2026);
  const bool have = hasGlyph(*chain[font].shaping, 0x2026);
  if (!have) font = fallbackFont(chain, '.');
  const ShapingFont& f = *chain[font].shaping;
  hb_buffer_clear_contents(p.buf);
  hb_buffer_add_codepoints(p.buf, have ? kEllipsis : kDots, have ? 1 : 3, 0, have ? 1 : 3);
  hb_buffer_set_direction(p.buf, (paragraphLevel & 1) ? HB_DIRECTION_RTL : HB_DIRECTION_LTR);
  hb_buffer_set_script(p.buf, HB_SCRIPT_LATIN);
  hb_buffer_set_language(p.buf, hb_language_get_default());
  hb_shape(f.font, p.buf, nullptr, 0);
  unsigned count = 0;
  const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(p.buf, &count);
  const hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(p.buf, &count);
  const double em = style.scale / f.unitsPerEm;
  double width = 0;
  for (unsigned g = 0; g < count; ++g) {
    p.ellipsis.push_back({kEllipsisCp, faceGlyph(f, info[g].codepoint), font, pos[g].x_advance * em,
                          pos[g].x_offset * em, pos[g].y_offset * em, paragraphLevel, style});
    width += pos[g].x_advance * em;
  }
  return width;
}

// The line [b, e) of a paragraph about to be cut by maxLines, with the ellipsis: its new end
// (clusters taken off the end until it fits the wrap width with the ellipsis, then trailing
// spaces), the ellipsis shaped into p.ellipsis.
uint32_t ellipsize(Pass& p, const uint32_t* cps, const CpStyle* styles, uint32_t b, uint32_t e, int paragraphLevel) {
  const CpStyle style = e > b ? styles[e - 1] : CpStyle{};
  const double ellipsisWidth = shapeEllipsis(p, style, paragraphLevel);
  double width = 0;
  for (uint32_t i = b; i < e; ++i) width += p.cpWidth[i];
  const double wrap = p.options.wrapWidthEm;
  while (wrap > 0 && e > b && width + ellipsisWidth > wrap) width -= p.cpWidth[--e];
  while (e > b && (cps[e - 1] == ' ' || cps[e - 1] == '\t')) --e;
  return e;
}

// The line's extent: the first font's, or more where a glyph's chain at its scale reaches
// further.
void lineExtent(Pass& p, LayoutLine& L) {
  L.ascender = p.baseAscender;
  L.descender = p.baseDescender;
  for (const Shaped* s : p.line) {
    if (s->glyphId == kIconGlyph) L.ascender = std::max(L.ascender, s->style.iconAscent);
    if (s->style.chain == 0 && s->style.scale == 1) continue;
    const ShapingFont& f = *p.chains[s->style.chain][0].shaping;
    L.ascender = std::max(L.ascender, s->style.scale * f.ascender / f.unitsPerEm);
    L.descender = std::min(L.descender, s->style.scale * f.descender / f.unitsPerEm);
  }
}

// The baseline of the next line (meshtext/layout.h, "Rich text").
double nextBaseline(Pass& p, const LayoutLine& L, const TextLayout& out) {
  const double h = p.options.lineHeight;
  if (p.lineIndex > 0) p.extra += h * ((L.ascender - p.baseAscender) + (p.baseDescender - p.lastDescender));
  return -(double(p.lineIndex) * out.lineAdvance * h) - p.extra;
}

// One paragraph: codepoints [pstart, pstart + n) of p.all; `last`: no paragraph follows.
void layoutParagraph(Pass& p, size_t pstart, uint32_t n, bool last, std::string_view utf8, TextLayout& out) {
  const uint32_t* cps = p.all.cp.data() + pstart;
  const CpStyle* styles = p.styles.data() + pstart;
  const int level = bidiLevels(cps, n, p.levels, p.types, p.brackets);
  itemize(p.chains, p.ufuncs, cps, styles, n, p.levels, p.items);
  shapeItems(p.chains, p.buf, cps, styles, n, p.items, p.options.letterSpacingEm, p.shaped);
  clusterWidths(p.shaped, n, p.cpWidth);
  breakOpportunities(cps, n, p.breakText, p.breaks);
  wrapLines(cps, n, p.cpWidth, p.breaks, p.options.wrapWidthEm, p.lineRanges);
  const bool sorted =
      std::is_sorted(p.shaped.begin(), p.shaped.end(), [](const Shaped& x, const Shaped& y) { return x.cp < y.cp; });
  const uint32_t* offsets = p.all.offset.data() + pstart;
  for (size_t r = 0; r < p.lineRanges.size(); ++r) {
    auto [b, e] = p.lineRanges[r];
    const bool cut = p.options.maxLines > 0 && p.lineIndex + 1 >= p.options.maxLines;
    const bool more = r + 1 < p.lineRanges.size() || !last;
    const bool withEllipsis = cut && more && p.options.ellipsis;
    if (withEllipsis) e = ellipsize(p, cps, styles, b, e, level);
    visualOrder(p.shaped, sorted, b, e, p.line);
    if (withEllipsis) {
      const size_t at = (level & 1) ? 0 : p.line.size();  // the paragraph's end, visually
      std::vector<const Shaped*> dots;
      for (const Shaped& s : p.ellipsis) dots.push_back(&s);
      p.line.insert(p.line.begin() + long(at), dots.begin(), dots.end());
    }
    LayoutLine L;
    L.width = trimmedWidth(p.line, cps, p.cpWidth, b, e);
    L.byteBegin = n ? offsets[b] : (pstart < p.all.offset.size() ? p.all.offset[pstart] : uint32_t(utf8.size()));
    L.byteEnd = pstart + e < p.all.offset.size() ? offsets[e] : uint32_t(utf8.size());
    lineExtent(p, L);
    if (p.lineIndex == 0) out.ascender = L.ascender;
    L.baselineY = nextBaseline(p, L, out);
    placeLine(p.line, offsets, L, out);
    p.lastDescender = L.descender;
    p.lineIndex++;
    if (cut) {
      out.truncated = more;
      p.done = true;
      return;
    }
  }
}

}  // namespace

// Per paragraph: embedding levels, items, shaping, cluster widths, break opportunities and
// wrapping, then per line the visual order and positions; alignment last.
void layoutRichParagraphs(Chains chains, std::span<const LayoutSpan> spans, std::string_view utf8,
                          const LayoutOptions& options, TextLayout& out) {
  out = TextLayout{};
  if (chains.empty() || chains[0].empty()) return;
  const ShapingFont& primary = *chains[0][0].shaping;
  const double em0 = 1.0 / primary.unitsPerEm;
  out.ascender = primary.ascender * em0;
  out.descender = primary.descender * em0;
  out.lineAdvance = (primary.ascender - primary.descender + primary.lineGap) * em0;

  Pass p(chains, options);
  p.baseAscender = out.ascender;
  p.baseDescender = out.descender;
  decode(utf8, p.all);
  codepointStyles(chains, spans, p.all, p.styles);
  out.glyphs.reserve(p.all.cp.size());  // about one glyph a codepoint: no regrowth of a long text
  size_t pstart = 0;
  while (pstart <= p.all.cp.size() && !p.done) {
    size_t pend = pstart;
    while (pend < p.all.cp.size() && p.all.cp[pend] != '\n') ++pend;
    layoutParagraph(p, pstart, uint32_t(pend - pstart), pend >= p.all.cp.size(), utf8, out);
    if (pend >= p.all.cp.size()) break;
    pstart = pend + 1;
  }
  alignLines(options, out);
  out.height = out.lines.empty() ? 0 : -out.lines.back().baselineY + out.ascender - out.lines.back().descender;
}

void layoutParagraphs(std::span<const LayoutFont> chain, std::string_view utf8, const LayoutOptions& options,
                      TextLayout& out) {
  const std::span<const LayoutFont> chains[1] = {chain};
  layoutRichParagraphs(chains, {}, utf8, options, out);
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
    const double mid = layout.lines[l].baselineY + (layout.lines[l].ascender + layout.lines[l].descender) / 2;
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
