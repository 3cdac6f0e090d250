// meshtext-bench --gradients: the GPU cost of gradient paints (docs/DESIGN.md §3 "Paints").
// The scene: N characters as in --effects (HUD lines of 64 characters, wrapped over the canvas)
// and beside them M icons (32 px, on a grid over the canvas) of a drawing with a radial fill,
// a linear fill and a linear stroke, all in the text system's one draw. The same scene is then
// drawn with every gradient replaced by its first stop's colour (same shapes, same triangles,
// runs without a paint), in the same process. Per scene: the median GPU time of the draw, the
// median CPU time of prepareText, and the ratio to the solid scene.
#include <algorithm>
#include <cstdio>
#include <vector>

#include "effects_bench.h"
#include "gradient_bench.h"
#include "meshtext/text.h"

namespace meshtext {

namespace {

// A 24 x 24 icon: a disc with a focal radial gradient, a bar with a linear one, its outline
// stroked with a gradient.
constexpr const char* kIcon = R"svg(<svg xmlns="http://www.w3.org/2000/svg" width="24" height="24" viewBox="0 0 24 24">
  <radialGradient id="r" fx="0.35" fy="0.3"><stop offset="0" stop-color="#fff"/>
    <stop offset="0.4" stop-color="#f6d32d"/><stop offset="1" stop-color="#c01c28"/></radialGradient>
  <linearGradient id="l" x2="0" y2="1"><stop offset="0" stop-color="#1c71d8"/>
    <stop offset="1" stop-color="#613583" stop-opacity="0.6"/></linearGradient>
  <circle cx="12" cy="10" r="8" fill="url(#r)" stroke="url(#l)" stroke-width="1.5"/>
  <rect x="3" y="18" width="18" height="4" rx="1" fill="url(#l)"/>
</svg>)svg";

// The drawing with each gradient replaced by its first stop's colour (times the modulator).
Drawing solidCopy(Drawing d) {
  for (VectorShape& s : d.shapes) {
    if (!s.gradient) continue;
    const GradientStop& first = s.gradient->stops.front();
    for (int k = 0; k < 3; ++k) s.color[k] = first.color[k];
    s.color[3] *= first.color[3];
    s.gradient.reset();
  }
  return d;
}

// M icons of `art` on a grid of 40 px cells over the canvas (wrapping back over it past the last cell).
void makeIcons(ArtId art, uint32_t icons, uint32_t width, uint32_t height, std::vector<ArtItem>& out) {
  const uint32_t columns = std::max(1u, width / 40), rows = std::max(1u, height / 40);
  for (uint32_t i = 0; i < icons; ++i) {
    ArtItem a;
    a.key = i + 1;
    a.art = art;
    a.scale = 32.0f / 24;
    a.positionPx[0] = 4 + float(i % columns) * 40 + float(i / (columns * rows));
    a.positionPx[1] = 4 + float(i / columns % rows) * 40;
    out.push_back(a);
  }
}

}  // namespace

int gradientBench(Context& ctx, const GradientBenchOptions& o) {
  Expected<Drawing> drawing = parseSvg(kIcon, "gradient icon");
  if (!drawing) {
    std::fprintf(stderr, "meshtext-bench: %s\n", drawing.error().c_str());
    return 1;
  }
  RenderTarget target;
  TextPipelineDesc pd;
  if (!openBenchTarget(ctx, o.width, o.height, o.msaa, o.antiAliasing, target, pd)) return 1;
  int code = 0;
  std::printf("%-9s %7s %10s %7s %10s %10s %10s %8s\n", "paint", "icons", "characters", "runs", "glyphlets", "gpu_ms",
              "cpu_ms", "x_solid");
  double solidMs = 0;
  for (const char* paint : {"solid", "gradient"}) {
    FontId font;
    TextSystemPtr sys = openBenchSystem(ctx, pd, o.font, font);
    if (!sys) {
      code = 1;
      break;
    }
    const bool gradient = std::string(paint) == "gradient";
    const ArtId art = addSystemArt(*sys, gradient ? *drawing : solidCopy(*drawing), "gradient icon");
    std::vector<TextItem> texts;
    std::vector<ArtItem> arts;
    makeEffectItems("none", o.characters, o.sizePx, o.height, font, texts);
    makeIcons(art, o.icons, o.width, o.height, arts);
    std::fprintf(stderr, "meshtext-bench: --gradients %s\n", paint);
    const SystemBenchResult r =
        measureTextSystem(ctx, *sys, target, TextFrameItems{.texts = texts, .arts = arts}, o.frames, o.warmup);
    if (!gradient) solidMs = r.gpuMs;
    std::printf("%-9s %7u %10llu %7u %10llu %10.3f %10.3f %8.2f\n", paint, o.icons, (unsigned long long)o.characters,
                r.runs, (unsigned long long)r.glyphlets, r.gpuMs, r.cpuMs, solidMs > 0 ? r.gpuMs / solidMs : 0.0);
    destroyTextSystem(ctx, *sys);
  }
  destroyRenderTarget(ctx, target);
  return code;
}

}  // namespace meshtext
