// Rich text in the text system (meshtext/rich_text.h, docs/DESIGN.md §2 "Rich text"): an item's
// spans and paragraph style -> one layoutRichParagraphs per (string, font, wrap, alignment,
// spans, paragraph style), cached like plain layouts -> runs: one GpuRun per change of colour,
// size, faux bold or faux italic along the layout (glyphs of a run in run space em of their own
// size: pen / scale; stem darkened at that size without effects; with text effects one shadow
// and one outline run per group of runs apart in colour only, and their fill runs, effects.cpp),
// one per shape of an inline icon, one per
// decoration rectangle (a unit square glyph scaled by the run; with text effects also its shadow
// and outline runs, before the glyphs). With effects the item's characters are drawn in pass
// order: every shadow run's, every outline run's, then the fills'.
// Every run of an item shares its placement (HUD pixels or the label's world plane) and its depth
// slice, each run a step nearer than the one before within it (RichRun::layer): an icon's shapes
// blend in document order, decorations over the glyphs, and where glyphs of two runs share a
// pixel (a colour change between touching glyphs) the later one is blended over the earlier
// instead of failing the depth test there (analytic anti-aliasing: one fragment per pixel).
//
//   layout em, y up                       run space of a span of scale s: layout / s
//   ┌──────────────────────────┐          icon of height h em: user units, y up, viewBox
//   │ Score <b>42</b> ▣ ____   │          bottom on the baseline: layout = u (pen + local),
//   └──────────────────────────┘          u = h / viewBox height; decoration: unit square
//                                         scaled to its rectangle
#include <algorithm>
#include <cmath>
#include <cstring>

#include <hb-ot.h>
#include <hb.h>

#include <glm/gtc/matrix_transform.hpp>

#include "text_system_state.h"

namespace meshtext {

namespace {

template <class T>
void appendBytes(std::string& key, const T& v) {
  key.append(reinterpret_cast<const char*>(&v), sizeof(v));
}

bool sameSpan(const TextSpan& a, const TextSpan& b) {
  return a.begin == b.begin && a.end == b.end && a.font.index == b.font.index && a.size == b.size &&
         a.sizeScale == b.sizeScale && a.hasColor == b.hasColor && std::equal(a.color, a.color + 4, b.color) &&
         a.decorations == b.decorations && a.skipInk == b.skipInk && a.icon.index == b.icon.index &&
         a.iconEm == b.iconEm && a.fauxBold == b.fauxBold && a.fauxItalic == b.fauxItalic;
}

bool sameParagraph(const ParagraphStyle& a, const ParagraphStyle& b) {
  return a.letterSpacingEm == b.letterSpacingEm && a.lineHeight == b.lineHeight && a.maxLines == b.maxLines &&
         a.ellipsis == b.ellipsis;
}

// Whether any span's size is relative to the item's size (then the base size is part of the key).
bool sizedSpans(std::span<const TextSpan> spans) {
  return std::any_of(spans.begin(), spans.end(), [](const TextSpan& s) { return s.size > 0; });
}

// The chain of a span's font (the item's font when not set), made on first use.
uint32_t chainOf(const TextSystem& sys, CachedLayout& entry, FontId font,
                 std::vector<std::vector<uint32_t>>& chainIds) {
  const uint32_t index = font.valid() ? font.index : entry.font.index;
  for (uint32_t k = 0; k < entry.chainFonts.size(); ++k)
    if (entry.chainFonts[k] == index) return k;
  entry.chainFonts.push_back(index);
  std::vector<uint32_t>& ids = chainIds.emplace_back(1, index);
  for (FontId fb : sys.fonts[index]->fallbacks)
    if (fb.valid() && fb.index < sys.fonts.size()) ids.push_back(fb.index);
  return uint32_t(entry.chainFonts.size() - 1);
}

// The layout spans of the checked spans: chains, scales, icon boxes (em of the layout).
void layoutSpans(const TextSystem& sys, CachedLayout& entry, float baseSize,
                 std::vector<std::vector<uint32_t>>& chainIds, std::vector<LayoutSpan>& out) {
  for (const CheckedSpan& c : entry.spans) {
    const TextSpan& s = c.span;
    LayoutSpan l;
    l.begin = s.begin;
    l.end = s.end;
    l.chain = chainOf(sys, entry, s.font, chainIds);
    l.scale = double(s.size > 0 ? s.size / baseSize : 1.0f) * s.sizeScale;
    if (s.icon.valid()) {
      const std::array<double, 4>& vb = sys.arts[s.icon.index].viewBox;
      l.iconAscent = s.iconEm * l.scale;
      l.iconAdvance = vb[3] > 0 ? l.iconAscent * vb[2] / vb[3] : 0;
    }
    out.push_back(l);
  }
}

// ---- Decorations ---------------------------------------------------------------------------

struct OpenDecoration {
  bool open = false;
  DecorationRect rect{};
  const TextSpan* span = nullptr;
  double scale = 1;
  uint32_t chain = 0;
};

// Two glyphs' decorations join when they would be drawn alike: colour, size and font.
bool joins(const OpenDecoration& d, const TextSpan& s, const GlyphPlacement& g) {
  return d.open && d.scale == g.scale && d.chain == g.chain && d.span->hasColor == s.hasColor &&
         (!s.hasColor || std::equal(s.color, s.color + 4, d.span->color)) && d.span->skipInk == s.skipInk;
}

// The underline minus the ink of its glyphs (skipInk): where a glyph's ink crosses the
// underline's band, a gap one thickness wider than the ink on each side.
void skipInk(const TextSystem& sys, const CachedLayout& cl, const std::vector<std::vector<uint32_t>>& chainIds,
             const LayoutLine& L, DecorationRect r, std::vector<DecorationRect>& out) {
  const double t = r.y1 - r.y0;
  std::vector<std::pair<double, double>> gaps, ink;
  for (uint32_t i = L.firstGlyph; i < L.firstGlyph + L.glyphCount; ++i) {
    const GlyphPlacement& g = cl.layout.glyphs[i];
    if (g.icon || g.x + g.advance < r.x0 || g.x > r.x1) continue;
    const Font& font = sys.fonts[chainIds[g.chain][g.font]]->slot.font;
    Expected<GlyphOutline> outline = loadGlyphOutline(font, g.glyphId);
    if (!outline) continue;
    const double units = font.unitsPerEm / g.scale;  // font units per layout em
    const Outline quads = cubicsToQuadratics(outline->outline, curveToleranceUnits(font.unitsPerEm));
    inkIntervals(quads, (r.y0 - g.y) * units, (r.y1 - g.y) * units, ink);
    for (auto [a, b] : ink) gaps.push_back({g.x + a / units - t, g.x + b / units + t});
  }
  std::sort(gaps.begin(), gaps.end());
  double x = r.x0;
  for (auto [a, b] : gaps) {
    if (a > x) out.push_back({x, r.y0, std::min(a, r.x1), r.y1, r.span, r.line});
    x = std::max(x, b);
    if (x >= r.x1) return;
  }
  if (x < r.x1) out.push_back({x, r.y0, r.x1, r.y1, r.span, r.line});
}

void closeDecoration(const TextSystem& sys, CachedLayout& cl, const std::vector<std::vector<uint32_t>>& chainIds,
                     const LayoutLine& L, OpenDecoration& d, bool underline) {
  if (!d.open) return;
  d.open = false;
  if (underline && d.span->skipInk) return skipInk(sys, cl, chainIds, L, d.rect, cl.decorations);
  cl.decorations.push_back(d.rect);
}

// One decoration kind along line `line`: runs of glyphs whose spans ask for it, at the position
// and thickness of their chain's first font at their scale.
void decorateLine(const TextSystem& sys, CachedLayout& cl, const std::vector<std::vector<uint32_t>>& chainIds,
                  uint32_t line, uint8_t bit) {
  const LayoutLine& L = cl.layout.lines[line];
  OpenDecoration d;
  for (uint32_t i = L.firstGlyph; i < L.firstGlyph + L.glyphCount; ++i) {
    const GlyphPlacement& g = cl.layout.glyphs[i];
    const TextSpan* s = g.span < cl.spans.size() ? &cl.spans[g.span].span : nullptr;
    if (!s || !(s->decorations & bit)) {
      closeDecoration(sys, cl, chainIds, L, d, bit == kUnderline);
      continue;
    }
    if (joins(d, *s, g)) {
      d.rect.x1 = std::max(d.rect.x1, g.x + g.advance);
      continue;
    }
    closeDecoration(sys, cl, chainIds, L, d, bit == kUnderline);
    const ShapingFont& f = sys.fonts[cl.chainFonts[g.chain]]->shaping;
    const double em = g.scale / f.unitsPerEm;
    const double top = bit == kUnderline ? f.underlinePosition : f.strikeoutPosition;
    const double thick = std::max(1, bit == kUnderline ? f.underlineThickness : f.strikeoutSize);
    d = {true,
         {g.x, L.baselineY + (top - thick) * em, g.x + g.advance, L.baselineY + top * em, g.span, line},
         s,
         g.scale,
         g.chain};
  }
  closeDecoration(sys, cl, chainIds, L, d, bit == kUnderline);
}

// ---- Runs ------------------------------------------------------------------------------------

// Layout glyph i's y (em, y up) moved with its line's snapped baseline (snaps: appendRichRuns).
double snappedY(const CachedLayout& cl, uint32_t i, std::span<const double> snaps) {
  return snaps.empty() ? cl.layout.glyphs[i].y : cl.layout.glyphs[i].y + snaps[i];
}

// The unit square [0, 1]² (y up) decorations are drawn with, added on first use.
uint32_t decorationGlyph(TextSystem& sys) {
  if (!sys.hasDecorationSquare) {
    Drawing square;
    square.viewBox = {0, -1, 1, 1};
    VectorShape& shape = square.shapes.emplace_back();
    Contour& c = shape.outline.contours.emplace_back();
    const Vec2 p[4] = {{0, 0}, {0, -1}, {1, -1}, {1, 0}};  // SVG's y down: y up after addDrawing
    for (int k = 0; k < 4; ++k) c.segments.push_back({Segment::Line, {p[k], p[(k + 1) % 4]}});
    sys.decorationSquare = addDrawing(sys.tables, square, "decoration square", nullptr);
    sys.hasDecorationSquare = true;
  }
  return sys.decorationSquare.base;
}

// ---- Decorations' effects --------------------------------------------------------------------
//
// A decoration is a rectangle (a run of the unit square scaled to it); with text effects it gets
// the glyphs' passes, as CSS draws text-shadow and text-stroke for text-decoration:
//
//   shadow: the rectangle grown by the        outline: opaque fill   translucent fill: the ring
//   outline width (the outlined shape),       +--------------+       +--------------+  top
//   moved by the offset (blurred when soft)   | +----------+ |       +-+----------+-+
//                                             | |   fill   | |       | |   fill   | |  sides
//                                             | +----------+ |       +-+----------+-+
//                                             +--------------+       +--------------+  bottom
//
// Each piece of a skip-ink underline is a rectangle of its own, so its outline follows the
// pieces. The ring is four disjoint rectangles (their runs blended one over another at shared
// edge pixels, as a glyph's ring and fill). Shadow and outline runs are drawn before the item's
// glyphs, in the farthest layers of their passes' slices (glyph shadows and outlines blend over
// them; a glyph's shadow is kept out where the line's outline lies, as under a glyph's outline),
// the fills after the glyphs, over them as without effects.

// The outline's width in layout em (the glyphs' quantised growth at scale 1), 0 without one.
double decorationOutlineEm(const TextEffects& fx) { return effectSteps(fx.outlineEm) * kEffectStepEm; }

// A run of the unit square scaled to [x0, x1] x [y0, y1] (layout em) for `pass`, with its character.
RichRun& pushRectangle(TextSystem& sys, double x0, double y0, double x1, double y1, EffectPass pass, uint32_t firstRun,
                       std::vector<RichRun>& out) {
  const uint32_t square = decorationGlyph(sys);
  RichRun& r = out.emplace_back();
  r.local = glm::translate(glm::mat4(1.0f), glm::vec3(float(x0), float(y0), 0.0f));
  r.local = glm::scale(r.local, glm::vec3(float(x1 - x0), float(y1 - y0), 1.0f));
  r.pass = pass;
  r.layer = uint32_t(out.size() - 1);
  sys.characters.push_back({{0, 0}, square, firstRun + uint32_t(out.size() - 1)});
  return r;
}

// Decoration `d` moved with its line's baseline (snaps: appendRichRuns), else as laid out.
DecorationRect snapped(const CachedLayout& cl, const DecorationRect& d, std::span<const double> snaps) {
  if (snaps.empty()) return d;
  const double snap = snaps[cl.layout.lines[d.line].firstGlyph];
  return {d.x0, d.y0 + snap, d.x1, d.y1 + snap, d.span, d.line};
}

// The decorations' shadow runs, then their outline runs (all of them before the glyphs: a fill
// quad drawn earlier would keep a farther run out of the pixels its quad reaches).
void appendDecorationEffects(TextSystem& sys, const CachedLayout& cl, const TextEffects& fx, float itemAlpha,
                             float fade, uint32_t firstRun, std::span<const double> snaps, std::vector<RichRun>& out) {
  const double w = decorationOutlineEm(fx);
  if (hasShadow(fx))
    for (const DecorationRect& laid : cl.decorations) {
      const DecorationRect d = snapped(cl, laid, snaps);
      pushRectangle(sys, d.x0 - w, d.y0 - w, d.x1 + w, d.y1 + w, EffectPass::Shadow, firstRun, out);
    }
  if (w <= 0) return;
  for (const DecorationRect& laid : cl.decorations) {
    const DecorationRect d = snapped(cl, laid, snaps);
    const TextSpan& s = cl.spans[d.span].span;
    const float alpha = s.hasColor ? s.color[3] * fade : itemAlpha;
    if (alpha >= 1) {
      pushRectangle(sys, d.x0 - w, d.y0 - w, d.x1 + w, d.y1 + w, EffectPass::Outline, firstRun, out);
      continue;
    }
    pushRectangle(sys, d.x0 - w, d.y1, d.x1 + w, d.y1 + w, EffectPass::Outline, firstRun, out);  // top
    pushRectangle(sys, d.x0 - w, d.y0 - w, d.x1 + w, d.y0, EffectPass::Outline, firstRun, out);  // bottom
    pushRectangle(sys, d.x0 - w, d.y0, d.x0, d.y1, EffectPass::Outline, firstRun, out);          // left
    pushRectangle(sys, d.x1, d.y0, d.x1 + w, d.y1, EffectPass::Outline, firstRun, out);          // right
  }
}

// The decorations' fill runs, over the glyphs.
void appendDecorations(TextSystem& sys, const CachedLayout& cl, uint32_t firstRun, std::span<const double> snaps,
                       std::vector<RichRun>& out) {
  for (const DecorationRect& laid : cl.decorations) {
    const DecorationRect d = snapped(cl, laid, snaps);
    const TextSpan& s = cl.spans[d.span].span;
    RichRun& r = pushRectangle(sys, d.x0, d.y0, d.x1, d.y1, EffectPass::Fill, firstRun, out);
    r.hasColor = s.hasColor;
    std::copy(s.color, s.color + 4, r.color);
  }
}

// The shapes of an icon glyph, a run each, layered in document order above the text. With a
// shadow, first the icon's silhouette: all its shapes in one shadow run (no paint), joined on
// analytic pipelines (join variants: disjoint, so their sum is the union's coverage, blurred or
// not) and blended once where they overlap (the run's depth test). Icons get no outline (CSS's
// text stroke does not stroke images either).
// `baselineY`: the glyph's y in layout em (moved with its line's snapped baseline).
void appendIcon(TextSystem& sys, const GlyphPlacement& g, double baselineY, const TextSpan& s, const TextEffects& fx,
                uint32_t firstRun, std::vector<RichRun>& out) {
  const ArtSlot& art = sys.arts[s.icon.index];
  const std::array<double, 4>& vb = art.viewBox;
  if (!(vb[3] > 0)) return;
  const double u = s.iconEm * g.scale / vb[3];  // layout em per user unit
  const gpu::vec2 pen{float(g.x / u - vb[0]), float(baselineY / u + vb[1] + vb[3])};
  if (hasShadow(fx)) {
    RichRun& r = out.emplace_back();
    r.local = glm::scale(glm::mat4(1.0f), glm::vec3(float(u), float(u), 1.0f));
    r.pass = EffectPass::Shadow;
    const size_t start = sys.characters.size();
    for (uint32_t k = 0; k < art.colors.size(); ++k)
      if (art.glyphlets[k] != 0) sys.characters.push_back({pen, art.base + k, firstRun + uint32_t(out.size() - 1)});
    joinRunCharacters(sys, start);
  }
  for (uint32_t k = 0; k < art.colors.size(); ++k) {
    if (art.glyphlets[k] == 0) continue;
    RichRun& r = out.emplace_back();
    r.local = glm::scale(glm::mat4(1.0f), glm::vec3(float(u), float(u), 1.0f));
    r.hasColor = true;
    for (int c = 0; c < 4; ++c) r.color[c] = art.colors[k][c] * (s.hasColor ? s.color[c] : 1.0f);
    r.paint = art.paints[k];
    sys.characters.push_back({pen, art.base + k, firstRun + uint32_t(out.size() - 1)});
  }
}

// The run of a segment without its pass: its scale, colour and slant.
RichRun segmentRun(const RichSegment& seg, const TextEffects& fx) {
  RichRun r;
  r.local = glm::scale(glm::mat4(1.0f), glm::vec3(float(seg.scale), float(seg.scale), 1.0f));
  r.hasColor = seg.color != nullptr;
  if (seg.color) std::copy(seg.color, seg.color + 4, r.color);
  r.slant = fx.slant + (seg.fauxItalic ? kFauxItalicSlant : 0.0f);
  return r;
}

// The item's effects in em of a segment's size over its scale (an outline is as wide at every
// size), with the segment's faux bold.
TextEffects segmentEffects(const RichSegment& seg, const TextEffects& fx) {
  TextEffects runFx = fx;
  runFx.outlineEm = float(fx.outlineEm / seg.scale);
  runFx.boldEm = float((fx.boldEm + (seg.fauxBold ? kFauxBoldEm : 0.0f)) / seg.scale);
  return runFx;
}

// Whether `next` draws its effects in the runs of `group`'s: the same run transform, growth and
// ring (fill alpha below 1 or not): a colour change only. Without effects every segment is a
// group of its own.
bool sharesEffects(const std::vector<RichSegment>& group, const RichSegment& next, const TextEffects& fx) {
  if (group.empty() || !needsEffectPath(segmentEffects(next, fx))) return false;
  const RichSegment& g = group.back();
  return g.end == next.first && g.scale == next.scale && g.fauxBold == next.fauxBold &&
         g.fauxItalic == next.fauxItalic && (g.alpha < 1) == (next.alpha < 1);
}

// A group of segments (sharesEffects) as its runs: each segment's fill run, or with effects (the
// item's, or the span's faux bold) one shadow and one outline run of the whole group
// (appendEffectCharacters: joined over it, so they blend once across a colour change and a ring
// is cut by the fills of either colour) and the fill runs of its segments. With `snaps` every
// character then moves to its line's snapped baseline (join variants and rings stay those of the
// layout's pens, as for plain text, so the cached effect glyphs hold). Slanted runs' pens lean
// each glyph about its own baseline (effects.cpp, slantPens).
void appendGlyphGroup(TextSystem& sys, const CachedLayout& cl, const std::vector<RichSegment>& group,
                      const TextEffects& fx, float darkenSizePx, uint32_t firstRun, std::span<const double> snaps,
                      uint32_t& nextColor, std::vector<RichRun>& out) {
  const RichSegment& head = group.front();
  const TextEffects runFx = segmentEffects(head, fx);
  const RichRun base = segmentRun(head, fx);
  const size_t start = sys.characters.size();
  const uint32_t first = head.first, count = group.back().end - first;
  uint32_t fillStart = uint32_t(out.size());  // segment k's fill: run fillStart + k of `out`
  if (!needsEffectPath(runFx)) {
    for (uint32_t i = first; i < first + count; ++i) {
      const GlyphPlacement& g = cl.layout.glyphs[i];
      sys.characters.push_back(
          {{float(g.x / g.scale), float(g.y / g.scale)}, cl.globalGlyphs[i], firstRun + uint32_t(out.size())});
    }
    darkenRunCharacters(sys, start, darkenSizePx * float(head.scale));
    out.push_back(base);
  } else {
    std::vector<uint32_t>& breaks = sys.richBreaks;
    breaks.clear();
    for (size_t k = 1; k < group.size(); ++k) breaks.push_back(group[k].first - first);
    const RunStyle style = runStyle(runFx, head.alpha);
    appendEffectCharacters(sys, cl, first, count, style, firstRun + uint32_t(out.size()), breaks);
    for (EffectPass pass : {EffectPass::Shadow, EffectPass::Outline}) {
      if ((pass == EffectPass::Shadow && !style.shadow) || (pass == EffectPass::Outline && !style.outlineSteps))
        continue;
      out.push_back(base);
      out.back().pass = pass;
    }
    // The fill block (the last `count` characters) to each segment's run.
    fillStart = uint32_t(out.size());
    gpu::GpuCharacter* fill = sys.characters.data() + sys.characters.size() - count;
    for (const RichSegment& seg : group) {
      for (uint32_t i = seg.first; i < seg.end; ++i) fill[i - first].run = firstRun + uint32_t(out.size());
      out.push_back(segmentRun(seg, fx));
    }
  }
  snapPens(sys, cl.layout, start, first, count, snaps);
  if (base.slant != 0)
    for (size_t i = start; i < sys.characters.size(); ++i)
      sys.characters[i].pen.x -= base.slant * sys.characters[i].pen.y;
  // Each segment's colour glyphs: their layers over its fill run, at the same pens.
  for (size_t k = 0; k < group.size(); ++k)
    for (; nextColor < cl.colorGlyphs.size() && cl.colorGlyphs[nextColor].glyph < group[k].end; ++nextColor) {
      const uint32_t i = cl.colorGlyphs[nextColor].glyph;
      const GlyphPlacement& g = cl.layout.glyphs[i];
      const float y = float(snappedY(cl, i, snaps) / g.scale);
      placeColorGlyph(sys, nextColor, {float(g.x / g.scale) - base.slant * y, y}, fillStart + uint32_t(k));
    }
}

// The item's characters from `first` on in draw order by pass: every shadow run's, then every
// outline run's, then the fills' (stable: each run's characters stay together and in order). A
// shadow or outline drawn after another run's fill would be kept out of the pixels that fill's
// analytic quads reached at their nearer depth (early fragment tests).
void orderByPass(TextSystem& sys, size_t first, uint32_t firstRun, const std::vector<RichRun>& runs) {
  std::vector<gpu::GpuCharacter>& scratch = sys.richOrder;
  scratch.assign(sys.characters.begin() + first, sys.characters.end());
  size_t at = first;
  for (EffectPass pass : {EffectPass::Shadow, EffectPass::Outline, EffectPass::Fill})
    for (const gpu::GpuCharacter& c : scratch)
      if (runs[c.run - firstRun].pass == pass) sys.characters[at++] = c;
}

}  // namespace

bool RichInput::plain() const { return spans.empty() && sameParagraph(paragraph, ParagraphStyle{}); }

void appendRichKey(std::string& key, const RichInput& in) {
  key.push_back('R');  // a rich key never equals a plain one
  appendBytes(key, in.paragraph.letterSpacingEm);
  appendBytes(key, in.paragraph.lineHeight);
  appendBytes(key, in.paragraph.maxLines);
  key.push_back(char(in.paragraph.ellipsis));
  const float base = sizedSpans(in.spans) ? in.baseSize : 0.0f;
  appendBytes(key, base);
  appendBytes(key, uint32_t(in.spans.size()));
  for (const TextSpan& s : in.spans) {
    appendBytes(key, s.begin), appendBytes(key, s.end), appendBytes(key, s.font.index);
    appendBytes(key, s.size), appendBytes(key, s.sizeScale), appendBytes(key, s.color);
    appendBytes(key, s.icon.index), appendBytes(key, s.iconEm);
    key.push_back(char(s.hasColor | s.skipInk << 1 | s.fauxBold << 2 | s.fauxItalic << 3));
    key.push_back(char(s.decorations));
  }
}

bool sameRichInput(const CachedLayout& cl, const RichInput& in) {
  if (!sameParagraph(cl.paragraph, in.paragraph) || cl.givenSpans.size() != in.spans.size()) return false;
  if (sizedSpans(in.spans) && cl.baseSize != in.baseSize) return false;
  for (size_t i = 0; i < in.spans.size(); ++i)
    if (!sameSpan(cl.givenSpans[i], in.spans[i])) return false;
  return true;
}

void layoutRich(TextSystem& sys, CachedLayout& entry, FontId font, std::string_view utf8, const LayoutOptions& base,
                const RichInput& in, std::vector<std::vector<uint32_t>>& chainIds) {
  entry.rich = true;
  entry.font = font;
  entry.givenSpans.assign(in.spans.begin(), in.spans.end());
  entry.paragraph = in.paragraph;
  entry.baseSize = in.baseSize;
  checkSpans(utf8, in.spans, uint32_t(sys.fonts.size()), uint32_t(sys.arts.size()), entry.spans, entry.spanProblems);
  chainIds.clear();
  entry.chainFonts.clear();
  chainOf(sys, entry, font, chainIds);  // chain 0: the item's font
  std::vector<LayoutSpan> spans;
  layoutSpans(sys, entry, in.baseSize, chainIds, spans);
  std::vector<std::vector<LayoutFont>> chains(chainIds.size());
  std::vector<std::span<const LayoutFont>> views;
  for (size_t k = 0; k < chainIds.size(); ++k) {
    for (uint32_t id : chainIds[k]) chains[k].push_back({&sys.fonts[id]->shaping});
    views.push_back(chains[k]);
  }
  LayoutOptions options = base;
  options.letterSpacingEm = in.paragraph.letterSpacingEm;
  options.lineHeight = in.paragraph.lineHeight;
  options.maxLines = in.paragraph.maxLines;
  options.ellipsis = in.paragraph.ellipsis;
  layoutRichParagraphs(views, spans, utf8, options, entry.layout);
  for (uint32_t line = 0; line < entry.layout.lines.size(); ++line) {
    decorateLine(sys, entry, chainIds, line, kUnderline);
    decorateLine(sys, entry, chainIds, line, kStrikethrough);
  }
}

uint64_t appendRichRuns(TextSystem& sys, const CachedLayout& cl, const TextEffects& fx, float itemAlpha, float fade,
                        float darkenSizePx, std::vector<RichRun>& out, std::span<const double> snaps) {
  out.clear();
  const uint32_t firstRun = uint32_t(sys.runs.size());
  const size_t firstCharacter = sys.characters.size();
  appendDecorationEffects(sys, cl, fx, itemAlpha, fade, firstRun, snaps, out);  // under the item's glyphs
  // The segments that draw their effects as one (sharesEffects), flushed when the next cannot.
  std::vector<RichSegment>& group = sys.richGroup;
  group.clear();
  bool open = false;
  RichSegment seg;
  uint32_t nextColor = 0;  // the next of cl.colorGlyphs (ascending by layout glyph)
  const auto& glyphs = cl.layout.glyphs;
  auto flushGroup = [&] {
    if (!group.empty()) appendGlyphGroup(sys, cl, group, fx, darkenSizePx, firstRun, snaps, nextColor, out);
    group.clear();
  };
  auto closeSegment = [&](size_t end) {
    if (!open) return;
    open = false;
    seg.end = uint32_t(end);
    if (!sharesEffects(group, seg, fx)) flushGroup();
    group.push_back(seg);
  };
  for (size_t i = 0; i < glyphs.size(); ++i) {
    const GlyphPlacement& g = glyphs[i];
    const TextSpan* s = g.span < cl.spans.size() ? &cl.spans[g.span].span : nullptr;
    const float* c = s && s->hasColor ? s->color : nullptr;
    if (g.icon) {
      closeSegment(i);
      flushGroup();
      if (s && s->icon.valid()) appendIcon(sys, g, snappedY(cl, uint32_t(i), snaps), *s, fx, firstRun, out);
      continue;
    }
    const bool bold = s && s->fauxBold, italic = s && s->fauxItalic;
    if (!open || g.scale != seg.scale || bold != seg.fauxBold || italic != seg.fauxItalic ||
        (c != seg.color && (!c || !seg.color || !std::equal(c, c + 4, seg.color)))) {
      closeSegment(i);
      seg = {uint32_t(i), uint32_t(i), g.scale, c, c ? c[3] * fade : itemAlpha, bold, italic};
      open = true;
    }
  }
  closeSegment(glyphs.size());
  flushGroup();
  for (uint32_t k = 0; k < out.size(); ++k) out[k].layer = k;  // later runs nearer (span_runs.cpp top)
  appendDecorations(sys, cl, firstRun, snaps, out);
  appendColorLayers(sys, cl, firstRun, out, fx, firstCharacter);  // colour glyphs' layers: runs after the item's own
  if (effectRuns(fx)) orderByPass(sys, firstCharacter, firstRun, out);
  uint64_t glyphlets = 0;
  for (size_t i = firstCharacter; i < sys.characters.size(); ++i)
    glyphlets += sys.tables.entries[sys.characters[i].glyph].glyphletCount;
  return glyphlets;
}

void applyRichRun(gpu::GpuRun& run, const RichRun& rich, const float itemColor[4], float alphaScale, bool linear,
                  float layerStep) {
  glm::mat4 m;
  std::memcpy(&m[0][0], run.transform.m, sizeof(run.transform.m));
  m = m * rich.local;
  std::memcpy(run.transform.m, &m[0][0], sizeof(run.transform.m));
  if (rich.pass == EffectPass::Fill)
    run.color = premultipliedColor(rich.hasColor ? rich.color : itemColor, alphaScale, linear);
  // Steps are towards the near plane as stored (DepthSlices); an underPass run half a step farther.
  run.depth -= layerStep * (float(rich.layer) - (rich.underPass ? 0.5f : 0.0f));
  paintRun(run, rich.paint, linear);
}

gpu::GpuRun richPassRun(const TextSystem& sys, const gpu::GpuRun& base, const RichRun& rich, const TextEffects& fx,
                        const float itemColor[4], float fade, float layerStep, float fartherStep) {
  TextEffects runFx = fx;
  runFx.slant = rich.slant;  // glyph runs: the item's slant and the span's faux italic; else none
  gpu::GpuRun run = passRun(base, runFx, rich.pass, fade, sys.linearColor, fartherStep);
  applyRichRun(run, rich, itemColor, fade, sys.linearColor, layerStep);
  return run;
}

float richLayerStep(const std::vector<RichRun>& runs, float step) {
  uint32_t layers = 0;
  for (const RichRun& r : runs) layers = std::max(layers, r.layer);
  return step / float(layers + 1);
}

void checkSpanProblems(const CachedLayout& cl, std::vector<InputProblem>& out) {
  for (const SpanProblem& p : cl.spanProblems)
    out.push_back({"spans", "spans[" + std::to_string(p.span) + "] at byte " + std::to_string(p.byte), p.what, false,
                   p.byte, "drawn with the span repaired"});
}

namespace {

// A variable font's instances for bold and italic (addSystemFontFamily): empty where it has no
// such axis.
void familyInstances(hb_face_t* face, std::string& bold, std::string& italic) {
  hb_ot_var_axis_info_t axis;
  if (hb_ot_var_find_axis_info(face, HB_TAG('w', 'g', 'h', 't'), &axis))
    bold = "wght=" + std::to_string(std::clamp(700.0f, axis.min_value, axis.max_value));
  if (hb_ot_var_find_axis_info(face, HB_TAG('i', 't', 'a', 'l'), &axis))
    italic = "ital=" + std::to_string(std::clamp(1.0f, axis.min_value, axis.max_value));
  else if (hb_ot_var_find_axis_info(face, HB_TAG('s', 'l', 'n', 't'), &axis))  // negative: clockwise, italic
    italic = "slnt=" +
             std::to_string(std::abs(axis.min_value) >= std::abs(axis.max_value) ? axis.min_value : axis.max_value);
}

}  // namespace

Expected<MarkupFonts> addSystemFontFamily(TextSystem& sys, const std::string& path, std::vector<FontId> fallbacks) {
  MarkupFonts family;
  auto add = [&](const std::string& instance, FontId& out) -> Status {
    Expected<FontId> id = addSystemFont(sys, path, FontOptions{0, instance}, fallbacks);
    if (!id) return Error{id.error()};
    out = *id;
    return Ok{};
  };
  if (Status s = add("", family.regular); !s) return Error{s.error()};
  std::string bold, italic;
  familyInstances(sys.fonts[family.regular.index]->shaping.face, bold, italic);
  if (!bold.empty())
    if (Status s = add(bold, family.bold); !s) return Error{s.error()};
  if (!italic.empty())
    if (Status s = add(italic, family.italic); !s) return Error{s.error()};
  if (!bold.empty() && !italic.empty())
    if (Status s = add(bold + "," + italic, family.boldItalic); !s) return Error{s.error()};
  return family;
}

}  // namespace meshtext
