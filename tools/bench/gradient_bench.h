// meshtext-bench --gradients (gradient_bench.cpp): gradient icons beside text in the one draw,
// against the same scene with solid colours.
#pragma once

#include <cstdint>
#include <string>

#include "meshtext/text.h"

namespace meshtext {

struct GradientBenchOptions {
  std::string font;
  uint64_t characters = 10000;
  uint32_t icons = 1000;
  float sizePx = 16;
  uint32_t width = 1920, height = 1080, msaa = 4;
  uint32_t frames = 30, warmup = 5;
  AntiAliasing antiAliasing = AntiAliasing::Auto;
};
// Prints a table on stdout (progress on stderr); 1 on a font, drawing or target error.
int gradientBench(Context& ctx, const GradientBenchOptions& options);

}  // namespace meshtext
