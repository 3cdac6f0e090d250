// meshtext layout — shaping (HarfBuzz) and paragraph layout: script itemization, bidi
// (FriBidi), font fallback, line breaking (libunibreak), alignment, carets and hit tests.
// Positions are in em of the chain's first font, y up, first baseline at y = 0.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "meshtext/engine.h"

// HarfBuzz handles (hb.h declares them the same way).
struct hb_blob_t;
struct hb_face_t;
struct hb_font_t;

namespace meshtext {

// ---- Shaping (layout/shaping.cpp, HarfBuzz) -------------------------------------------------

// A HarfBuzz face and font over font bytes the caller keeps alive, positions in font units.
struct ShapingFont {
  hb_blob_t* blob = nullptr;
  hb_face_t* face = nullptr;
  hb_font_t* font = nullptr;
  uint32_t unitsPerEm = 0;
  int32_t ascender = 0, descender = 0, lineGap = 0;  // font units (hhea / OS/2 via HarfBuzz)
  // Decorations, font units, y up, positions of the stroke's top edge as the OpenType spec
  // defines them (HarfBuzz's fallbacks where the tables lack them): post underlinePosition /
  // underlineThickness, OS/2 yStrikeoutPosition / yStrikeoutSize.
  int32_t underlinePosition = 0, underlineThickness = 0, strikeoutPosition = 0, strikeoutSize = 0;
};
// Sets a variable font's instance for shaping (advances, GPOS, GSUB): the syntax of
// FontOptions::instance (meshtext/glyph.h): a named instance's subfamily name, or axis values
// "wght=700,slnt=-10". An Error names the font and the instance it does not have.
Status setShapingInstance(ShapingFont& font, const std::string& instance, const std::string& name);
// Error when HarfBuzz finds no face at `faceIndex` in the bytes.
Expected<ShapingFont> createShapingFont(std::span<const uint8_t> bytes, uint32_t faceIndex, const std::string& name);
void destroyShapingFont(ShapingFont& font);

struct ShapedGlyph {
  uint32_t glyphId;                              // the font's glyph index
  uint32_t cluster;                              // byte offset in the UTF-8 input of the cluster it belongs to
  int32_t xAdvance, yAdvance, xOffset, yOffset;  // font units
};

// `glyphId` when the face has it, else 0 (.notdef): a broken cmap or GSUB can name glyphs past
// maxp.numGlyphs, and HarfBuzz passes them on. Shaping and layout give only such ids.
uint32_t faceGlyph(const ShapingFont& font, uint32_t glyphId);

// Shapes one line (no '\n' handling) with script, direction and language guessed from the
// text, default features (kerning, ligatures, marks). Invalid UTF-8 becomes U+FFFD.
// `out` is the caller's, reused (docs/CONTRIBUTING.md §7).
void shapeLine(const ShapingFont& font, std::string_view utf8, std::vector<ShapedGlyph>& out);

// ---- Paragraph layout (layout/paragraph.cpp) ------------------------------------------------
//
// Script itemization, bidirectional text (UAX #9, FriBidi), font fallback per character
// (the first font of the chain that has it; the first font's .notdef when none has),
// shaping per run, line breaking (UAX #14, libunibreak) with wrapping, alignment. Units: em
// of the chain's first font, first baseline at y = 0, y up, line l at -l * lineAdvance.

struct LayoutFont {
  const ShapingFont* shaping = nullptr;
};

enum class TextAlign : uint8_t { Left, Center, Right };

struct LayoutOptions {
  double wrapWidthEm = 0;  // 0: lines break only at '\n'
  TextAlign align = TextAlign::Left;
  // Paragraph style (the same for every paragraph of the text):
  double letterSpacingEm = 0;  // added after every cluster, em of its size; not 0: no liga, clig
  double lineHeight = 1;       // baseline-to-baseline distance as a multiple of the natural one
  uint32_t maxLines = 0;       // 0: no limit; else lines past it are dropped (TextLayout::truncated)
  // With maxLines: the last line kept ends with U+2026 "…" (or "..." when no font of its
  // chain has it), in the paragraph's direction (the right end of a left-to-right paragraph,
  // the left end of a right-to-left one); with wrapping, clusters are taken off its end until
  // it fits the wrap width with the ellipsis.
  bool ellipsis = false;
};

struct GlyphPlacement {
  uint32_t font = 0;     // index in the chain
  uint32_t glyphId = 0;  // that font's glyph index
  double x = 0, y = 0;   // pen position, em
  double advance = 0;    // em
  uint32_t byte = 0;     // byte offset of its cluster in the UTF-8 input
  bool rtl = false;
  // Rich text (layoutRichParagraphs): the chain the font index is in, the size of the glyph
  // relative to the layout's em, and the span its cluster lies in (UINT32_MAX: none).
  uint32_t chain = 0;
  double scale = 1;
  uint32_t span = UINT32_MAX;
  bool ellipsis = false;  // part of the ellipsis LayoutOptions::ellipsis added
  bool icon = false;      // an inline object of its span (LayoutSpan::iconAdvance); glyphId 0
};

struct LayoutLine {
  uint32_t firstGlyph = 0, glyphCount = 0;  // visual order
  double x = 0;                             // alignment offset, em
  double width = 0;                         // em, trailing spaces excluded
  double baselineY = 0;                     // em
  uint32_t byteBegin = 0, byteEnd = 0;
  // Its own extent above and below the baseline, em (descender < 0): the largest of the
  // layout's first font and of every glyph's chain at that glyph's scale.
  double ascender = 0, descender = 0;
};

struct TextLayout {
  std::vector<GlyphPlacement> glyphs;
  std::vector<LayoutLine> lines;
  double width = 0, height = 0;                         // em: widest line; ascender - descender + (lines - 1) advances
  double ascender = 0, descender = 0, lineAdvance = 0;  // em, of the chain's first font
  bool truncated = false;                               // LayoutOptions::maxLines dropped lines
};

void layoutParagraphs(std::span<const LayoutFont> chain, std::string_view utf8, const LayoutOptions& options,
                      TextLayout& out);

// ---- Rich text: spans of other fonts and sizes in one paragraph (layout/paragraph.cpp) -------
//
// A span gives bytes [begin, end) of the input a font chain of their own and a size relative
// to the layout's em. The text is still ONE paragraph per '\n': bidi levels, line breaking
// and wrapping run over the whole of it; shaping runs (items) split where the chain or the
// scale changes, and only there, so spans that differ only in things that do not change
// glyphs (colour, decoration: meshtext/rich_text.h) shape as if there were none. Codepoints
// outside every span use chains[0] at scale 1. Lines: every line's ascender and descender are
// the largest of chains[0] and of its glyphs' chains at their scales (one baseline per line);
// the distance between baselines is lineHeight x (descender of the line above + line gap of
// chains[0] + ascender of the line below). Spans must be sorted, not overlap, lie on UTF-8
// boundaries and name chains that exist (normalizeSpans, meshtext/rich_text.h, makes them so);
// a codepoint in no valid span is laid out as outside every span.
// An inline object (iconAdvance >= 0): each U+FFFC of the span is not shaped but placed as a
// box iconAdvance wide and iconAscent above the baseline (em of the layout), a neutral
// character for bidi and line breaking; its GlyphPlacement has `icon` set.
struct LayoutSpan {
  uint32_t begin = 0, end = 0;  // bytes of the UTF-8 input
  uint32_t chain = 0;           // index into the chains
  double scale = 1;             // this span's em / the layout's em
  double iconAdvance = -1, iconAscent = 0;
};
void layoutRichParagraphs(std::span<const std::span<const LayoutFont>> chains, std::span<const LayoutSpan> spans,
                          std::string_view utf8, const LayoutOptions& options, TextLayout& out);

// Measuring API for UI code (em, layout space).
struct CaretPosition {
  uint32_t line = 0;
  double x = 0, baselineY = 0;
};
CaretPosition caretAt(const TextLayout& layout, uint32_t byteOffset);
// The byte offset of the cluster under (x, y), or the line's start / end beside it.
uint32_t hitTest(const TextLayout& layout, double x, double y);

// ---- Pixels (layout/measure.cpp) -------------------------------------------------------------
//
// The same answers in pixels for a size: block space, pixels, origin at the top-left of the
// text block (x = 0 at the layout's x = 0, y = 0 on the first line's ascender), y down.

struct LineBoxPx {
  float x = 0, y = 0;           // top-left: alignment offset, the line's ascender
  float width = 0, height = 0;  // trailing spaces excluded; ascender - descender
  uint32_t byteBegin = 0, byteEnd = 0;
};
struct TextMetricsPx {
  float width = 0, height = 0;                         // widest line; first ascender to last descender
  float ascender = 0, descender = 0, lineAdvance = 0;  // of the chain's first font, descender < 0
  std::vector<LineBoxPx> lines;
};
void measureLayoutPx(const TextLayout& layout, float sizePx, TextMetricsPx& out);

struct CaretPx {
  uint32_t line = 0;
  float x = 0, top = 0, bottom = 0;  // the caret's line segment, block space
};
CaretPx caretAtPx(const TextLayout& layout, uint32_t byteOffset, float sizePx);
// hitTest at a point of block space.
uint32_t hitTestPx(const TextLayout& layout, float xPx, float yPx, float sizePx);

// Byte offset of the first invalid UTF-8 sequence, or npos when the string is valid.
size_t firstInvalidUtf8(std::string_view s);

}  // namespace meshtext
