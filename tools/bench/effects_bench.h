// meshtext-bench --effects (effects_bench.cpp): text effects against plain text, drawn by the
// text system.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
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
  // Soft shadows (softR): "on" from the glyphs' area grids where they may (TextPipelineDesc::
  // blurAreaGrid), "off" every blurred pixel walking its curves, "both" each softR twice (the
  // walk as "softR-walk"), in the same process.
  std::string blurGrid = "on";
};
// Prints a table on stdout (progress on stderr); 1 on a font or target error.
int effectsBench(Context& ctx, const EffectsBenchOptions& options);
// The blur radius (px) of effect "softR", -1 for any other name or a radius outside [0, 64].
float softBlurPx(const std::string& effect);

// The R8G8B8A8_UNORM target of width x height at `msaa` samples that the text-system benchmarks
// draw into, and their pipeline for it; false (reported on stderr) when the target cannot be made.
bool openBenchTarget(Context& ctx, uint32_t width, uint32_t height, uint32_t msaa, AntiAliasing aa,
                     RenderTarget& target, TextPipelineDesc& pipeline);

// A text system of `pipeline` with the font at `path` in `font`, or with the font `bytes` when
// given (`path` naming it); null (reported on stderr, the system destroyed) on an error or, for
// `bytes`, on any warning of addSystemFontFromMemory (colour glyphs it cannot draw in colour).
TextSystemPtr openBenchSystem(Context& ctx, const TextPipelineDesc& pipeline, const std::string& path, FontId& font,
                              const std::vector<uint8_t>* bytes = nullptr);

// What one scene costs through the text system: the median GPU time of its draw (timestamps
// around it) and CPU time of prepareText over `frames` frames after `warmup`, and what it drew.
// gpuP10, gpuP90: the 10th and 90th percentiles of the GPU times; colorGlyphs, colorLayerRuns,
// glyphsWaiting: the last frame's TextStats.
struct SystemBenchResult {
  double gpuMs = 0, gpuP10 = 0, gpuP90 = 0, cpuMs = 0;
  uint32_t runs = 0;
  uint64_t glyphlets = 0;
  uint32_t colorGlyphs = 0, colorLayerRuns = 0, glyphsWaiting = 0;
};
SystemBenchResult measureTextSystem(Context& ctx, TextSystem& sys, RenderTarget& target, const TextFrameItems& items,
                                    uint32_t frames, uint32_t warmup);
// The line of the effects scene: its first 64 characters make every component.
inline constexpr std::string_view kBenchLine = "The quick brown fox jumps over the lazy dog; sphinx of black quartz";

// HUD Text items of n characters in lines of 64, stacked down a canvas `height` px tall and
// wrapped back to the top (the effects scene without effects: `effect` "none").
void makeEffectItems(const std::string& effect, uint64_t n, float sizePx, uint32_t height, FontId font,
                     std::vector<TextItem>& items);

}  // namespace meshtext
