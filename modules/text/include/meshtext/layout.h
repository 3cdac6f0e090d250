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
};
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
};

struct GlyphPlacement {
  uint32_t font = 0;     // index in the chain
  uint32_t glyphId = 0;  // that font's glyph index
  double x = 0, y = 0;   // pen position, em
  double advance = 0;    // em
  uint32_t byte = 0;     // byte offset of its cluster in the UTF-8 input
  bool rtl = false;
};

struct LayoutLine {
  uint32_t firstGlyph = 0, glyphCount = 0;  // visual order
  double x = 0;                             // alignment offset, em
  double width = 0;                         // em, trailing spaces excluded
  double baselineY = 0;                     // em
  uint32_t byteBegin = 0, byteEnd = 0;
};

struct TextLayout {
  std::vector<GlyphPlacement> glyphs;
  std::vector<LayoutLine> lines;
  double width = 0, height = 0;                         // em: widest line; ascender - descender + (lines - 1) advances
  double ascender = 0, descender = 0, lineAdvance = 0;  // em, of the chain's first font
};

void layoutParagraphs(std::span<const LayoutFont> chain, std::string_view utf8, const LayoutOptions& options,
                      TextLayout& out);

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
