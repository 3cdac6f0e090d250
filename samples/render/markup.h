// meshtext-render --markup (render/markup.cpp): the --text as markup through the text system.
#pragma once

#include <cstdint>
#include <string>

#include "meshtext/renderer.h"
#include "meshtext/text_effects.h"

namespace meshtext {

struct MarkupRender {
  std::string font, markup, output;
  double size = 0;
  uint32_t width = 0, height = 0;  // 0: the text plus 16 px margins
  uint32_t msaa = 4;
  float color[4] = {0, 0, 0, 1};  // sRGB, straight alpha: the text's colour outside colour tags
  AntiAliasing antiAliasing = AntiAliasing::Auto;
  Compositing compositing = Compositing::Srgb;
  bool stats = false, validation = false;
  // --outline / --shadow: the text's effects, drawn on every span; the margin around the text
  // (px) and where the text starts in it, both fitting the outline and the shadow.
  TextEffects effects;
  float marginPx = 16, originPx[2] = {16, 16};
};
// 0 done, 1 a device, font or PNG error, 3 bad markup, bad spans or invalid UTF-8 (the image is
// still written, the bad markup drawn as text).
int renderMarkup(const MarkupRender& args);

}  // namespace meshtext
