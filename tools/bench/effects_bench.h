// meshtext-bench --effects (effects_bench.cpp): text effects against plain text, drawn by the
// text system.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "meshtext/text.h"

namespace meshtext {

struct EffectsBenchOptions {
  std::vector<std::string> effects;  // none, outline, ring, shadow, both, softR
  std::vector<uint64_t> n;           // characters per frame
  std::string font;
  float sizePx = 16;
  uint32_t width = 1920, height = 1080, msaa = 4;
  uint32_t frames = 30, warmup = 5;
  AntiAliasing antiAliasing = AntiAliasing::Auto;
};
// Prints a table on stdout (progress on stderr); 1 on a font or target error.
int effectsBench(Context& ctx, const EffectsBenchOptions& options);
// The blur radius (px) of effect "softR", -1 for any other name or a radius outside [0, 64].
float softBlurPx(const std::string& effect);

}  // namespace meshtext
