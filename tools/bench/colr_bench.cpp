// meshtext-bench --colr: the GPU cost of COLRv0 colour glyphs (docs/DESIGN.md §2 "Colour
// glyphs") against plain glyphs, drawn by the text system in its one draw. The scene is the
// effects bench's (effects_bench.cpp): N characters as HUD Text components of one line each (64
// characters), stacked down the canvas and wrapped back to the top, at the first of --sizes.
// Each N and effect is drawn twice, each in a text system of its own: in the bench's font
// ("plain"), then in the colour font makeBenchColorFont makes from it at start ("colr"), where
// every character but the space is a colour glyph of 3 overlapping layers (a run per layer index
// and palette entry). Per row: runs and glyphlets launched, colour glyphs drawn, the median GPU
// time of the draw (timestamps around it) with its 10th and 90th percentiles, the median CPU time
// of prepareText, and the ratio of the colour row's GPU time to the plain row's.
#include <cstdio>
#include <ctime>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "colr_bench.h"
#include "effects_bench.h"
#include "meshtext/colr_font.h"
#include "meshtext/text.h"

namespace meshtext {

namespace {

constexpr char32_t kDisc = U'\u25CF', kDot = U'\u00B7';
constexpr uint32_t kLayersPerGlyph = 3;

const char* antiAliasingName(AntiAliasing aa) {
  switch (aa) {
    case AntiAliasing::SampleShading: return "shading";
    case AntiAliasing::SampleMask: return "mask";
    case AntiAliasing::Analytic: return "analytic";
    default: return "auto";
  }
}

// One row: the scene of `effect` at n characters in the plain font or (colour) the colour font.
struct Row {
  bool colour = false;
  std::string effect;
  uint64_t n = 0;
  SystemBenchResult r;
  double ratio = 0;  // GPU time over the plain row's of the same effect and N (1 for plain)
};

void printRow(const Row& w) {
  char range[48];
  std::snprintf(range, sizeof(range), "%.3f..%.3f", w.r.gpuP10, w.r.gpuP90);
  std::printf("%-6s %-8s %9llu %7u %10llu %7u %10.3f %21s %10.3f %8.2f\n", w.colour ? "colr" : "plain",
              w.effect.c_str(), (unsigned long long)w.n, w.r.runs, (unsigned long long)w.r.glyphlets, w.r.colorGlyphs,
              w.r.gpuMs, range, w.r.cpuMs, w.ratio);
}

nlohmann::json rowJson(const Row& w) {
  return {{"font", w.colour ? "colr" : "plain"},
          {"effect", w.effect},
          {"n", w.n},
          {"runs", w.r.runs},
          {"glyphlets", w.r.glyphlets},
          {"color_glyphs", w.r.colorGlyphs},
          {"color_layer_runs", w.r.colorLayerRuns},
          {"gpu_ms", {{"median", w.r.gpuMs}, {"p10", w.r.gpuP10}, {"p90", w.r.gpuP90}}},
          {"cpu_ms", w.r.cpuMs},
          {"gpu_ratio_to_plain", w.ratio}};
}

bool writeJson(Context& ctx, const ColrBenchOptions& o, AntiAliasing resolved, const nlohmann::json& rows) {
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof(date), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  const nlohmann::json j{{"tool", "meshtext-bench --colr"},
                         {"command", o.command},
                         {"date", date},
                         {"device", ctx.properties.deviceName},
                         {"driver", ctx.driverName},
                         {"width", o.scene.width},
                         {"height", o.scene.height},
                         {"msaa", o.scene.msaa},
                         {"anti_aliasing", antiAliasingName(resolved)},
                         {"frames", o.scene.frames},
                         {"warmup", o.scene.warmup},
                         {"font", o.scene.font},
                         {"size_px", o.scene.sizePx},
                         {"layers_per_color_glyph", kLayersPerGlyph},
                         {"validation_messages", ctx.validation ? ctx.validation->count : 0},
                         {"results", rows}};
  std::ofstream out(o.json);
  out << j.dump(2) << "\n";
  if (!out) std::fprintf(stderr, "meshtext-bench: cannot write %s\n", o.json.c_str());
  return bool(out);
}

// One row measured in a text system of its own; false (reported) on an error.
bool measureRow(Context& ctx, const ColrBenchOptions& o, const TextPipelineDesc& pd, RenderTarget& target,
                const std::vector<uint8_t>& colr, Row& w) {
  FontId font;
  const std::string name = w.colour ? o.scene.font + " with COLR layers" : o.scene.font;
  TextSystemPtr sys = openBenchSystem(ctx, pd, name, font, w.colour ? &colr : nullptr);
  if (!sys) return false;
  std::vector<TextItem> items;
  makeEffectItems(w.effect, w.n, o.scene.sizePx, o.scene.height, font, items);
  std::fprintf(stderr, "meshtext-bench: --colr %s %s N=%llu\n", w.colour ? "colr" : "plain", w.effect.c_str(),
               (unsigned long long)w.n);
  w.r = measureTextSystem(ctx, *sys, target, TextFrameItems{.texts = items}, o.scene.frames, o.scene.warmup);
  destroyTextSystem(ctx, *sys);
  if (w.r.glyphsWaiting > 0) {
    std::fprintf(stderr,
                 "meshtext-bench: --colr %s N=%llu: %u glyphs still wait for the glyph budget after the "
                 "warm-up (raise --warmup)\n",
                 w.effect.c_str(), (unsigned long long)w.n, w.r.glyphsWaiting);
    return false;
  }
  if (w.colour && w.r.colorGlyphs == 0) {
    std::fprintf(stderr, "meshtext-bench: --colr: %s drew no colour glyph\n", name.c_str());
    return false;
  }
  return true;
}

}  // namespace

Expected<std::vector<uint8_t>> makeBenchColorFont(const std::string& path) {
  Expected<Font> base = loadFont(path);
  if (!base) return Error{base.error()};
  std::string missing;
  auto glyph = [&](char32_t c) {
    const uint32_t g = glyphForCodepoint(*base, c);
    char code[16];
    std::snprintf(code, sizeof(code), " U+%04X", unsigned(c));
    if (g == 0 || g > 0xFFFF) missing += code;
    return uint16_t(g);
  };
  ColrFontSpec spec;
  spec.palettes = {{{{250, 200, 40, 255}}, {{220, 40, 40, 255}}, {{40, 90, 220, 255}}, {{40, 180, 80, 255}}}};
  const uint16_t disc = glyph(kDisc), dot = glyph(kDot);
  std::set<char> seen;
  uint16_t k = 0;
  for (char c : kBenchLine.substr(0, 64)) {
    if (c == ' ' || !seen.insert(c).second) continue;
    const uint16_t g = glyph(char32_t(c));
    spec.glyphs.push_back({g, {{disc, uint16_t(k % 4)}, {g, uint16_t((k + 2) % 4)}, {dot, kForegroundColor}}});
    ++k;
  }
  if (!missing.empty()) return Error{path + ": no glyph for" + missing + " (--colr's colour glyphs need them)"};
  return addColrTables(fontBytes(*base), spec);
}

int colrBench(Context& ctx, const ColrBenchOptions& o) {
  Expected<std::vector<uint8_t>> colr = makeBenchColorFont(o.scene.font);
  if (!colr) {
    std::fprintf(stderr, "meshtext-bench: %s\n", colr.error().c_str());
    return 1;
  }
  RenderTarget target;
  TextPipelineDesc pd;
  if (!openBenchTarget(ctx, o.scene.width, o.scene.height, o.scene.msaa, o.scene.antiAliasing, target, pd)) return 1;
  const AntiAliasing resolved = defaultAntiAliasing(ctx, pd);
  std::printf("--colr: %s, %ux%u, %ux, --aa %s; colour glyphs of %u layers, every character but the space\n",
              ctx.properties.deviceName, o.scene.width, o.scene.height, o.scene.msaa, antiAliasingName(resolved),
              kLayersPerGlyph);
  std::printf("%-6s %-8s %9s %7s %10s %7s %10s %21s %10s %8s\n", "font", "effect", "N", "runs", "glyphlets", "colour",
              "gpu_ms", "gpu_p10..p90", "cpu_ms", "x_plain");
  nlohmann::json rows = nlohmann::json::array();
  int code = 0;
  const std::vector<std::string> effects = o.scene.effects.empty() ? std::vector<std::string>{"none"} : o.scene.effects;
  for (size_t i = 0; i < o.scene.n.size() * effects.size() && code == 0; ++i) {
    Row plain{false, effects[i % effects.size()], o.scene.n[i / effects.size()]};
    Row colour{true, plain.effect, plain.n};
    if (!measureRow(ctx, o, pd, target, *colr, plain) || !measureRow(ctx, o, pd, target, *colr, colour)) {
      code = 1;
      break;
    }
    plain.ratio = 1;
    colour.ratio = plain.r.gpuMs > 0 ? colour.r.gpuMs / plain.r.gpuMs : 0;
    for (const Row* w : {&plain, &colour}) {
      printRow(*w);
      rows.push_back(rowJson(*w));
    }
  }
  std::printf("x_plain: the colour row's GPU time over the plain row's of the same effect and N; colour: colour "
              "glyphs drawn per frame\n");
  destroyRenderTarget(ctx, target);
  if (!o.json.empty() && !writeJson(ctx, o, resolved, rows)) code = 1;
  return code;
}

}  // namespace meshtext
