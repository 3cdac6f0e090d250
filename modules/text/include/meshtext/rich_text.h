// meshtext rich text — spans of a Text's or Label3D's string with a colour, font, size and
// decorations of their own (system/spans.cpp), the paragraph style (letter spacing, line
// height, maximum lines and ellipsis), inline icons, and the markup parser that makes spans
// from tagged text (layout/markup.cpp). The layout underneath is layoutRichParagraphs
// (meshtext/layout.h, "Rich text"): the whole string is one paragraph per '\n', whatever the
// spans, so bidi, line breaking and wrapping see the whole of it, and shaping is split only
// where the font or the size changes: a span that changes only the colour or the decorations
// leaves every glyph as HarfBuzz shapes the whole string (kerning and ligatures across it).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "meshtext/glyph.h"

namespace meshtext {

// Handles of the text system (meshtext/text_system.h): a font (addSystemFont) and a drawing
// (addSystemArt, addSystemSvg; meshtext/vector.h).
struct FontId {
  uint32_t index = UINT32_MAX;  // the system's fonts, in the order they were added
  bool valid() const { return index != UINT32_MAX; }
};
struct ArtId {
  uint32_t index = UINT32_MAX;  // the system's drawings, in the order they were added
  bool valid() const { return index != UINT32_MAX; }
};

// Decoration bits of a span (TextSpan::decorations).
enum TextDecoration : uint8_t {
  kUnderline = 1,      // at the font's post.underlinePosition, post.underlineThickness thick
  kStrikethrough = 2,  // at the font's OS/2 yStrikeoutPosition, yStrikeoutSize thick
};

// Bytes [begin, end) of the component's UTF-8 string, drawn in a style of their own. Every
// field left at its default takes the component's value; bytes in no span are the component's.
struct TextSpan {
  uint32_t begin = 0, end = 0;
  // A system font (its own fallback fonts apply within the span); not set: the component's.
  FontId font;
  // The span's size in the component's size units (Text::sizePx: pixels per em; Label3D::size)
  // times sizeScale; size 0: the component's size. Mixed sizes on a line share its baseline and
  // the line is as tall as its largest span.
  float size = 0;
  float sizeScale = 1;
  bool hasColor = false;          // else the component's colour
  float color[4] = {1, 1, 1, 1};  // sRGB, straight alpha; one GpuRun per change of colour
  uint8_t decorations = 0;        // TextDecoration bits, in the span's colour
  // Underline: gaps where glyph ink (descenders) crosses the underline's band, each gap one
  // underline thickness wider than the ink on both sides (inkIntervals below).
  bool skipInk = false;
  // Inline icon: the span's text must be one U+FFFC (OBJECT REPLACEMENT CHARACTER), which is
  // laid out as this drawing: as wide as its viewBox scaled to the span's size (the viewBox's
  // height is one em: `iconEm` em, default 1), its viewBox bottom on the baseline, through
  // wrapping and bidi like a neutral character, drawn in the same draw with its shapes'
  // colours (times the span's colour when hasColor).
  ArtId icon;
  float iconEm = 1;
  // Bold or italic was asked for (markup's <b>, <i>) but the font family has no such face: the
  // glyphs are drawn with the family's regular face, faux bold (its glyphs grown by
  // kFauxBoldEm on every side, meshtext/text_effects.h) and faux italic (a shear of
  // kFauxItalicSlant in the span's run transform, each glyph about its own baseline), added
  // to the component's own TextEffects::boldEm and slant.
  bool fauxBold = false, fauxItalic = false;
};

// How a paragraph's lines are made (LayoutOptions of meshtext/layout.h).
struct ParagraphStyle {
  // Added after every cluster, em of the cluster's own size; non-zero spacing turns the
  // optional ligatures (liga, clig) off, as CSS does; required ones stay.
  float letterSpacingEm = 0;
  float lineHeight = 1;       // a multiple of the natural distance between baselines
  uint32_t maxLines = 0;      // 0: no limit; lines past it are not drawn
  bool ellipsis = false;      // with maxLines: the last line ends in "…" when lines were dropped
};

// ---- Checking spans (system/spans.cpp) -------------------------------------------------------
//
// Spans the text system cannot use as given are bad input: each is reported as a
// TextDiagnostic (field "spans[i]", byteOffset the position concerned) and the text is still
// drawn, with the span repaired or left out:
//   begin >= end (no text)                         left out
//   begin or end past the string's end             cut at the end (left out when nothing is left)
//   begin or end inside a UTF-8 sequence           moved back to the start of that sequence
//   overlapping an earlier span (by begin)         starts where the earlier one ends
//   font not one of the system's                   the component's font
//   size or sizeScale not finite, size < 0,
//     sizeScale <= 0                               the component's size
//   color not finite                               the component's colour
//   icon not one of the system's drawings, or its
//     text not exactly one U+FFFC                  drawn as text
//   iconEm not finite and above 0                  1

// A span as the text system lays it out: repaired, in byte order, and `source`, its index in
// the spans given.
struct CheckedSpan {
  TextSpan span;
  uint32_t source = 0;
};
struct SpanProblem {
  uint32_t span = 0;  // index in the spans given
  uint32_t byte = 0;  // the byte offset concerned
  std::string what;   // what is wrong and what was done, one line
};
// Replaces `out` with the usable spans of `utf8` and appends what was wrong to `problems`.
// fontCount / artCount: the fonts and drawings that exist.
void checkSpans(std::string_view utf8, std::span<const TextSpan> spans, uint32_t fontCount, uint32_t artCount,
                std::vector<CheckedSpan>& out, std::vector<SpanProblem>& problems);

// The x intervals (merged, ascending) where the filled outline (nonzero rule; lines and
// quadratics, as cubicsToQuadratics leaves it) covers the band y0 <= y <= y1: the union of its
// exact crossings at 9 rows evenly spaced from y0 to y1 (layout/decorations.cpp). Underlines
// with TextSpan::skipInk leave a gap over each, one underline thickness wider on each side.
void inkIntervals(const Outline& outline, double y0, double y1, std::vector<std::pair<double, double>>& out);

// ---- Markup (layout/markup.cpp) --------------------------------------------------------------
//
// A small tag language, parsed into a plain string and spans (TextSpan) over it:
//   <color=#rrggbb> <color=#rrggbbaa> <color=NAME>   colour (NAME: black, white, red, green,
//                                                     blue, yellow, cyan, magenta, orange,
//                                                     gray or grey, purple); </color>
//   <b> </b>  <i> </i>       the family's bold / italic / bold-italic face (MarkupFonts);
//                            fauxBold / fauxItalic where it has none
//   <size=N> <size=N%>       N pixels per em (the component's size units), or N percent of
//                            the enclosing size; </size>
//   <u> </u>  <s> </s>       underline, strikethrough
//   <icon=NAME>              an inline icon (MarkupFonts::icons), one U+FFFC; no closing tag
//   &lt; &gt; &amp;          '<', '>', '&'
// Tags nest; a closing tag closes the innermost open tag of its name, which must be the
// innermost open tag of all. Tag names are lower case, and no spaces are allowed inside a tag.
// Bad markup is reported with its byte offset in the markup and drawn as the literal text it
// is: an unknown tag, a bad value (a colour that is not #rrggbb[aa] or a known name, a size
// that is not a positive number, an icon name not given), a closing tag that does not close
// the innermost open one, a tag never closed, '<' that starts no tag (write &lt;), and '&'
// followed by a name and ';' that is not one of the escapes (a lone '&' is just '&').

struct IconName {
  std::string name;
  ArtId art;
  float em = 1;  // TextSpan::iconEm
};
// What <b>, <i> and <icon=NAME> refer to. A face not set is missing from the family (regular
// not set: the component's font stands for it).
struct MarkupFonts {
  FontId regular, bold, italic, boldItalic;
  std::vector<IconName> icons;
};
struct MarkupError {
  uint32_t byte = 0;    // offset in the markup
  std::string message;  // what is wrong, naming the tag as written
};
struct MarkedUpText {
  std::string utf8;             // the text without its tags, escapes replaced
  std::vector<TextSpan> spans;  // in byte order, not overlapping; bytes of utf8
  std::vector<MarkupError> errors;
};
// Replaces `out` with the parse of `markup`. Invalid UTF-8 is copied as it is (the text system
// reports it when it lays the text out).
void parseMarkup(std::string_view markup, const MarkupFonts& fonts, MarkedUpText& out);
MarkedUpText parseMarkup(std::string_view markup, const MarkupFonts& fonts = {});

}  // namespace meshtext
