// Pixel answers of the measuring API (meshtext/layout.h, "Pixels"): a layout in em (y up,
// first baseline at 0) scaled by a size to block space (pixels, y down, origin at the block's
// top-left on the first line's ascender):
//
//   block y = (ascender - layout y) * sizePx        block x = layout x * sizePx
//
//   y = 0   ─────────────── ascender of line 0
//                Hello
//           ─────────────── baseline 0 (y = ascender * sizePx)
//           ─────────────── descender of line 0, ascender of line 1 one lineAdvance lower
#include "meshtext/layout.h"

namespace meshtext {

void measureLayoutPx(const TextLayout& l, float sizePx, TextMetricsPx& out) {
  const double s = sizePx;
  out.width = float(l.width * s);
  out.height = float(l.height * s);
  out.ascender = float(l.ascender * s);
  out.descender = float(l.descender * s);
  out.lineAdvance = float(l.lineAdvance * s);
  out.lines.clear();
  // Each line's box from its own extent (rich text: a larger span makes its line taller).
  for (const LayoutLine& L : l.lines)
    out.lines.push_back({float(L.x * s), float((l.ascender - L.ascender - L.baselineY) * s), float(L.width * s),
                         float((L.ascender - L.descender) * s), L.byteBegin, L.byteEnd});
}

CaretPx caretAtPx(const TextLayout& l, uint32_t byteOffset, float sizePx) {
  const CaretPosition c = caretAt(l, byteOffset);
  const double s = sizePx;
  if (c.line >= l.lines.size())
    return {c.line, float(c.x * s), float(-c.baselineY * s), float((l.ascender - l.descender - c.baselineY) * s)};
  const LayoutLine& L = l.lines[c.line];
  return {c.line, float(c.x * s), float((l.ascender - L.ascender - c.baselineY) * s),
          float((l.ascender - L.descender - c.baselineY) * s)};
}

uint32_t hitTestPx(const TextLayout& l, float xPx, float yPx, float sizePx) {
  return hitTest(l, double(xPx) / sizePx, l.ascender - double(yPx) / sizePx);
}

}  // namespace meshtext
