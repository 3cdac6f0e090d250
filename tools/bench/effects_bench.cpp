// meshtext-bench --effects: the GPU cost of text effects (meshtext/text_effects.h) against plain
// text, drawn by the text system in its one draw. N characters as HUD Text components of one
// line each (64 characters), stacked down the canvas and wrapped back to the top (overdraw, as
// the wrap scene), at the first of --sizes; each effect a run of its own per component.
//
//   none     the plain text
//   outline  an outline of 1/16 em (grown glyphs under the opaque fill)
//   ring     the same outline under a translucent fill (alpha 0.8): rings, grown minus fill
//   shadow   a hard shadow moved by (1/16, 1/16) em
//   both     shadow and outline
//   softR    the shadow blurred, CSS blur radius R px (soft2, soft8): quads in every mode
// Per effect and N: the median GPU time of the text draw (timestamps around it), the median CPU
// time of prepareText, runs and glyphlets launched, and the ratio to none.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "effects_bench.h"
#include "meshtext/text.h"
#include "stats.h"

namespace meshtext {

// The components of one effect for n characters.
void makeEffectItems(const std::string& effect, uint64_t n, float sizePx, uint32_t height, FontId font,
                     std::vector<TextItem>& items) {
  items.clear();
  const std::string_view line = kBenchLine.substr(0, 64);
  const uint32_t rows = std::max(1u, uint32_t((height - 32) / (sizePx * 1.2f)));
  for (uint64_t i = 0; i * 64 < n; ++i) {
    TextItem t;
    t.key = i + 1;
    t.font = font;
    t.sizePx = sizePx;
    t.positionPx[0] = 16 + float(i / rows % 8) * 3.0f;  // wrapped copies a little apart
    t.positionPx[1] = 16 + float(i % rows) * sizePx * 1.2f;
    t.utf8 = line.substr(0, size_t(std::min<uint64_t>(64, n - i * 64)));
    if (effect == "outline" || effect == "ring" || effect == "both") {
      t.effects.outlineEm = 1.0f / 16;
      t.effects.outlineColor[0] = 1;
    }
    if (effect == "ring") t.color[3] = 0.8f;
    if (effect == "shadow" || effect == "both" || softBlurPx(effect) >= 0) {
      t.effects.shadowColor[3] = 0.6f;
      t.effects.shadowOffsetEm[0] = t.effects.shadowOffsetEm[1] = 1.0f / 16;
      t.effects.shadowBlurPx = std::max(0.0f, softBlurPx(effect));
    }
    items.push_back(t);
  }
}

SystemBenchResult measureTextSystem(Context& ctx, TextSystem& sys, RenderTarget& target, const TextFrameItems& items,
                                    uint32_t frames, uint32_t warmup) {
  TextView view;
  view.width = target.desc.width, view.height = target.desc.height;
  FrameRing ring = createFrameRing(ctx, 1);
  std::vector<double> gpu, cpu;
  SystemBenchResult r;
  for (uint32_t f = 0; f < warmup + frames; ++f) {
    Frame& frame = beginFrame(ctx, ring);
    const auto t0 = std::chrono::steady_clock::now();
    prepareText(ctx, sys, items, view);
    const auto t1 = std::chrono::steady_clock::now();
    beginRendering(ctx, frame.cmd, target, ClearValues{});
    const uint32_t region = beginGpuRegion(ctx, frame, "text");
    recordTextSystem(ctx, frame, sys, view);
    endGpuRegion(ctx, frame, region);
    endRendering(ctx, frame.cmd, target);
    submitFrame(ctx, ring, frame);
    waitFrames(ctx, ring);
    if (f < warmup) continue;
    if (!frame.lastGpuTimes.empty()) gpu.push_back(frame.lastGpuTimes[0].ms);
    cpu.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  destroyFrameRing(ctx, ring);
  const Stats g = stats(gpu);
  r.gpuMs = g.median, r.gpuP10 = g.p10, r.gpuP90 = g.p90;
  if (gpu.empty()) r.gpuMs = r.gpuP10 = r.gpuP90 = -1;  // no timestamps came back
  r.cpuMs = stats(cpu).median;
  const TextStats ts = textStats(sys);
  r.runs = ts.runs;
  r.glyphlets = ts.glyphlets;
  r.colorGlyphs = ts.colorGlyphs;
  r.colorLayerRuns = ts.colorLayerRuns;
  r.glyphsWaiting = ts.glyphsWaiting;
  return r;
}

bool openBenchTarget(Context& ctx, uint32_t width, uint32_t height, uint32_t msaa, AntiAliasing aa,
                     RenderTarget& target, TextPipelineDesc& pipeline) {
  RenderTargetDesc rd{width, height, VkSampleCountFlagBits(msaa), VK_FORMAT_R8G8B8A8_UNORM};
  auto t = createRenderTarget(ctx, rd);
  if (!t) {
    std::fprintf(stderr, "meshtext-bench: %s\n", t.error().c_str());
    return false;
  }
  target = *t;
  pipeline = TextPipelineDesc{};
  pipeline.samples = rd.samples;
  pipeline.antiAliasing = aa;
  return true;
}

TextSystemPtr openBenchSystem(Context& ctx, const TextPipelineDesc& pipeline, const std::string& path, FontId& font,
                              const std::vector<uint8_t>* bytes) {
  Expected<TextSystemPtr> sys = createTextSystem(ctx, pipeline);
  std::vector<std::string> warnings;
  Expected<FontId> f = !sys    ? Expected<FontId>(Error{sys.error()})
                       : bytes ? addSystemFontFromMemory(**sys, *bytes, path, {}, {}, &warnings)
                               : addSystemFont(**sys, path);
  for (const std::string& w : warnings) std::fprintf(stderr, "meshtext-bench: %s\n", w.c_str());
  if (f && !warnings.empty()) f = Error{path + ": the colour glyphs above cannot be drawn in colour"};
  if (!f) {
    std::fprintf(stderr, "meshtext-bench: %s\n", f.error().c_str());
    if (sys) destroyTextSystem(ctx, **sys);
    return nullptr;
  }
  font = *f;
  return std::move(*sys);
}

float softBlurPx(const std::string& effect) {
  if (effect.size() < 5 || effect.compare(0, 4, "soft") != 0) return -1;
  char* end = nullptr;
  const float r = std::strtof(effect.c_str() + 4, &end);
  return *end == 0 && r >= 0 && r <= kMaxShadowBlurPx ? r : -1;
}

int effectsBench(Context& ctx, const EffectsBenchOptions& o) {
  RenderTarget target;
  TextPipelineDesc pd;
  if (!openBenchTarget(ctx, o.width, o.height, o.msaa, o.antiAliasing, target, pd)) return 1;
  std::printf("%-11s %9s %7s %10s %10s %10s %7s\n", "effect", "N", "runs", "glyphlets", "gpu_ms", "cpu_ms", "x_none");
  for (uint64_t n : o.n) {
    double none = 0;
    for (const std::string& effect : o.effects) {
      const bool soft = softBlurPx(effect) >= 0;
      std::vector<bool> grids{o.blurGrid != "off"};
      if (soft && o.blurGrid == "both") grids.push_back(false);
      for (bool grid : grids) {
        pd.blurAreaGrid = grid;
        const std::string name = effect + (soft && !grid ? "-walk" : "");
        FontId font;
        TextSystemPtr sys = openBenchSystem(ctx, pd, o.font, font);
        if (!sys) {
          destroyRenderTarget(ctx, target);
          return 1;
        }
        std::vector<TextItem> items;
        makeEffectItems(effect, n, o.sizePx, o.height, font, items);
        std::fprintf(stderr, "meshtext-bench: --effects %s N=%llu\n", name.c_str(), (unsigned long long)n);
        const SystemBenchResult r =
            measureTextSystem(ctx, *sys, target, TextFrameItems{.texts = items}, o.frames, o.warmup);
        if (effect == "none") none = r.gpuMs;
        std::printf("%-11s %9llu %7u %10llu %10.3f %10.3f %7.2f\n", name.c_str(), (unsigned long long)n, r.runs,
                    (unsigned long long)r.glyphlets, r.gpuMs, r.cpuMs, none > 0 ? r.gpuMs / none : 0.0);
        destroyTextSystem(ctx, *sys);
      }
    }
  }
  destroyRenderTarget(ctx, target);
  return 0;
}

}  // namespace meshtext
