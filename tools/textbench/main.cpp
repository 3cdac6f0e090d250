// meshtext-textbench: CPU time per frame of the text system (prepareText: gathering,
// cached layout, placement, per-frame buffers) for N world labels of about 10 characters
// with the camera moving, (1) strings unchanged and (2) every string changed every frame;
// or (--paragraph) the first prepareText of one HUD paragraph of 10^3 to 10^6 characters of
// prose-like text wrapped at 380 px in 16 px, whose time per character shows whether layout
// stays linear; or (--items) the Registry feeder against the item spans
// (meshtext/text_items.h) for N components, half world labels, half HUD texts, strings
// unchanged. Not a test: it prints numbers.
//
//   meshtext-textbench [--labels N] [--frames F] [--font FILE]
//   meshtext-textbench --paragraph [--max N] [--font FILE]
//   meshtext-textbench --items [--labels N] [--frames F] [--font FILE]
//   meshtext-textbench --snap [--labels N] [--frames F] [--font FILE]
//   meshtext-textbench --budget B [--labels N] [--font FILE]
//   meshtext-textbench --help    (kUsage: every option, its value and default)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "../cpu_time.h"
#include "meshtext/text.h"

using namespace meshtext;

namespace {

// The whole help, once: --help prints it on stdout (exit 0), a bad argument on stderr under the
// problem (exit 2), so the two never disagree.
constexpr const char* kUsage =
    "usage: meshtext-textbench [--labels N] [--frames F] [--views V] [--font FILE]\n"
    "       meshtext-textbench --paragraph [--max N] [--font FILE]\n"
    "       meshtext-textbench --items [--labels N] [--frames F] [--font FILE]\n"
    "       meshtext-textbench --snap [--labels N] [--frames F] [--font FILE]\n"
    "       meshtext-textbench --budget B [--worker] [--labels N] [--font FILE]\n"
    "       meshtext-textbench --table-budget MIB [--labels N] [--font FILE]\n"
    "CPU time per frame of the text system (prepareText: gathering, cached layout, placement, per-frame buffers)\n"
    "for N world labels of about 10 characters with the camera moving, (1) strings unchanged and (2) every string\n"
    "changed every frame, after a warm-up pass; prints the median of each (a benchmark, not a test).\n"
    "With --paragraph: the first prepareText of one HUD Text of prose-like text (one paragraph, 16 px, wrapped at\n"
    "380 px) of 10^3, 10^4, ... characters up to --max, each string new to the layout cache, its glyphs built\n"
    "beforehand by a warm-up text; prints chars, ms and ns/char (layout linear in the length: ns/char flat).\n"
    "With --items: N components (N/2 world labels, N/2 HUD texts, strings unchanged, the camera moving) through\n"
    "prepareText of meshtext's Registry (the feeder) and through item spans built each frame from arrays of the\n"
    "bench's own (structure of arrays, 64-bit ids); prints the median CPU time of the thread for each, and for\n"
    "building each path's spans alone.\n"
    "With --snap: N rich HUD texts (two lines: a colour, a 1.5x size and an underlined span; line height 1.13),\n"
    "strings unchanged, each moved by 0.1 px a frame, with snapBaseline off and on, alternated three times (the\n"
    "best of each); prints the median prepareText CPU time of each and their ratio.\n"
    "With --budget B: one HUD text of N distinct CJK ideographs (from U+4E00; --font a CJK font) shown at once,\n"
    "frames until every glyph is built, with a glyph budget of B a frame (0: none); prints the frames, the\n"
    "slowest and the total prepareText CPU ms and the glyph tables' bytes; with --worker the glyph worker builds\n"
    "them while frames come at 60 Hz, and the wall time until the text is whole is printed too.\n"
    "With --table-budget MIB: 8 HUD texts of N distinct CJK ideographs each (--font a CJK font), one a frame, four\n"
    "rounds, without a glyph-table budget and with one of MIB MiB; prints the tables' peak and final size, glyphs\n"
    "built and dropped, compactions, and the median and slowest prepareText CPU ms.\n"
    "\n"
    "  --labels N    world labels; with --items, components; with --snap, texts (default 10000)\n"
    "  --frames F    frames per pass (at least 2), the first not counted (default 60)\n"
    "  --views V     views per prepareText, cameras 6.4 cm apart (two eyes, split screen); the labels' time is\n"
    "                then for all V, and the line after it the cost per view past the first (default 1)\n"
    "  --paragraph   the paragraph benchmark instead of the labels\n"
    "  --items       the Registry feeder against item spans\n"
    "  --snap        rich HUD texts with snapBaseline off and on\n"
    "  --budget B    the glyph budget benchmark, B glyphs a frame (0: no budget, or with --worker none on the\n"
    "                frame's thread)\n"
    "  --worker      --budget: the glyph worker builds what the frames leave, frames at 60 Hz\n"
    "  --table-budget MIB  the glyph-table budget benchmark, MIB MiB (at least 1)\n"
    "  --max N       --paragraph: the longest paragraph, characters (default 1000000)\n"
    "  --font FILE   the labels' font (default /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf)\n"
    "  -h, --help    print this help and exit\n"
    "The device: $MESHTEXT_DEVICE (part of a device name), else the first discrete GPU, else the first that fits.\n"
    "Exit codes: 0 done, 1 a device or font error, 2 bad arguments.\n";

int usage(const std::string& why) {
  std::fprintf(stderr, "meshtext-textbench: %s\n%s", why.c_str(), kUsage);
  return 2;
}

// About `chars` characters (ASCII: bytes) of prose-like text, one paragraph: words of a fixed
// list in an order drawn by a linear congruential generator from `seed`, commas, full stops.
std::string prose(size_t chars, uint32_t seed) {
  static const char* const kWords[] = {"the",   "river",  "ran",    "quietly", "past",   "old",    "houses",
                                       "where", "AVATAR", "office", "workers", "waited", "for",    "a",
                                       "train", "that",   "never",  "came",    "under",  "grey",   "skies",
                                       "of",    "1984",   "Wolf",   "fjords",  "and",    "rhythm", "yesterday"};
  std::string s;
  s.reserve(chars + 16);
  uint32_t x = seed;
  while (s.size() < chars) {
    x = x * 1664525u + 1013904223u;  // Numerical Recipes' LCG constants
    s += kWords[(x >> 8) % (sizeof kWords / sizeof *kWords)];
    s += (x >> 20) % 13 == 0 ? ". " : (x >> 20) % 7 == 0 ? ", " : " ";
  }
  s.resize(chars);
  return s;
}

// The paragraph benchmark (--paragraph): one HUD Text whose string is new at each length.
int paragraphBench(const Context& ctx, TextSystem& sys, FontId font, size_t maxChars) {
  Registry registry;
  const Entity e = createEntity(registry);
  Text& text = add<Text>(registry, e);
  text.font = font;
  text.sizePx = 16;
  text.wrapWidthPx = 380;
  TextView view;
  view.width = 1920;
  view.height = 1080;
  text.utf8 = prose(5000, 7);  // builds the glyphs of the word list once, uploads, warms caches
  prepareText(ctx, sys, registry, view);
  std::printf("device: %s\n%10s %12s %10s %8s\n", ctx.properties.deviceName, "chars", "ms", "ns/char", "lines");
  for (size_t n = 1000; n <= maxChars; n *= 10) {
    get<Text>(registry, e).utf8 = prose(n, uint32_t(n));  // a string the layout cache has not seen
    const CpuTimer t;
    prepareText(ctx, sys, registry, view);
    const double ms = t.elapsedMs();
    const TextLayout& l = measureText(sys, font, get<Text>(registry, e).utf8, 16, 380);  // cached: no new layout
    std::printf("%10zu %12.3f %10.1f %8zu\n", n, ms, ms * 1e6 / double(n), l.lines.size());
  }
  return 0;
}

// The camera of frame f: circling the labels' grid.
// The camera of frame f, `eye` metres to the right of the path (several views: two eyes).
void moveCamera(TextView& view, uint32_t f, float eye = 0) {
  const float a = 0.01f * float(f);
  view.cameraPosition = glm::vec3(60 * std::sin(a) + eye, 20, 60 * std::cos(a) - 50);
  view.view = glm::lookAt(view.cameraPosition, glm::vec3(0, 0, -50), glm::vec3(0, 1, 0));
}

// The median of `frames` calls of `run(f)`, the first not counted, in ms of this thread's CPU
// time (the machines the numbers come from are shared: wall time would count waiting for a core).
template <class Run>
double medianMs(uint32_t frames, Run run) {
  std::vector<double> ms;
  for (uint32_t f = 0; f < frames; ++f) {
    const double start = cpuSeconds();
    run(f);
    ms.push_back((cpuSeconds() - start) * 1e3);
  }
  std::sort(ms.begin() + 1, ms.end());
  return ms[1 + (ms.size() - 1) / 2];
}

// The item benchmark (--items): the same N components in meshtext's Registry and in the
// bench's own arrays (what an engine with another ECS has), each path on a system of its own.
int itemsBench(const Context& ctx, TextSystem& registrySys, TextSystem& itemSys, FontId font, uint32_t n,
               uint32_t frames) {
  struct Soa {  // the other ECS: one array per field, ids of its own
    std::vector<uint64_t> id;
    std::vector<std::string> utf8;
    std::vector<glm::mat4> world;
    std::vector<glm::vec2> screen;
  } soa;
  Registry registry;
  for (uint32_t i = 0; i < n; ++i) {
    soa.id.push_back(0x9E3779B97F4A7C15ull * (i + 1));
    soa.utf8.push_back((i % 2 ? "Building " : "HUD ") + std::to_string(i % 1000));
    soa.world.push_back(glm::translate(glm::mat4(1), glm::vec3(float(i % 100) - 50, 0, -float(i / 100))));
    soa.screen.push_back({float(i % 97) * 19.0f, float(i % 89) * 12.0f});
    const Entity e = createEntity(registry);
    if (i % 2) {
      add<Transform>(registry, e).world = soa.world[i];
      Label3D& l = add<Label3D>(registry, e);
      l.utf8 = soa.utf8[i];
      l.font = font;
    } else {
      Text& t = add<Text>(registry, e);
      t.utf8 = soa.utf8[i];
      t.font = font;
      t.positionPx[0] = soa.screen[i].x, t.positionPx[1] = soa.screen[i].y;
    }
  }
  std::vector<TextItem> texts;
  std::vector<LabelItem> labels;
  auto fill = [&] {
    texts.clear();
    labels.clear();
    for (uint32_t i = 0; i < n; ++i)
      if (i % 2) {
        LabelItem& l = labels.emplace_back();
        l.key = soa.id[i], l.utf8 = soa.utf8[i], l.world = &soa.world[i], l.font = font;
      } else {
        TextItem& t = texts.emplace_back();
        t.key = soa.id[i], t.utf8 = soa.utf8[i], t.font = font;
        t.positionPx[0] = soa.screen[i].x, t.positionPx[1] = soa.screen[i].y;
      }
  };
  TextView view;
  view.width = 1920;
  view.height = 1080;
  view.projection = perspectiveVulkan(0.9f, 1920.0f / 1080.0f, 0.1f, 1000.0f);
  auto feeder = [&](uint32_t f) {
    moveCamera(view, f);
    prepareText(ctx, registrySys, registry, view);
  };
  auto spans = [&](uint32_t f) {
    moveCamera(view, f);
    fill();
    prepareText(ctx, itemSys, TextFrameItems{texts, labels, {}, {}}, view);
  };
  medianMs(frames, feeder);  // warm-up: layouts, glyphs, states
  medianMs(frames, spans);
  const double feederMs = medianMs(frames, feeder), spanMs = medianMs(frames, spans);
  const double fillMs = medianMs(frames, [&](uint32_t) { fill(); });
  TextItemVectors gathered;
  const double gatherMs = medianMs(frames, [&](uint32_t) { gatherRegistryItems(registry, gathered); });
  const TextStats& s = textStats(itemSys);
  std::printf("device: %s\ncomponents=%u characters=%u runs=%u\n", ctx.properties.deviceName, n, s.characters, s.runs);
  std::printf("prepareText median: Registry feeder %.3f ms, item spans %.3f ms (building the spans %.3f ms; the\n"
              "feeder's gatherRegistryItems %.3f ms)\n",
              feederMs, spanMs, fillMs, gatherMs);
  return 0;
}

// The snapped-baseline benchmark (--snap): n rich two-line HUD texts moving by 0.1 px a frame
// (snapping's work is per frame: the layouts stay cached), drawn with snapBaseline off and on.
int snapBench(const Context& ctx, TextSystem& sys, FontId font, uint32_t n, uint32_t frames) {
  const std::string line = "Score 42 of 100";
  const std::string text = line + "\n" + line;
  std::vector<TextSpan> spans;
  for (uint32_t at : {0u, uint32_t(line.size() + 1)}) {
    TextSpan red, big;
    red.begin = at, red.end = at + 5;
    red.hasColor = true;
    red.color[1] = red.color[2] = 0;
    big.begin = at + 6, big.end = at + 8;
    big.sizeScale = 1.5f;
    big.decorations = kUnderline;
    spans.insert(spans.end(), {red, big});
  }
  std::vector<TextItem> texts(n);
  for (uint32_t i = 0; i < n; ++i) {
    TextItem& t = texts[i];
    t.key = i + 1, t.utf8 = text, t.font = font, t.sizePx = 15, t.spans = spans;
    t.paragraph.lineHeight = 1.13f;
  }
  TextView view;
  view.width = 1920;
  view.height = 1080;
  auto frame = [&](bool on) {
    return [&, on](uint32_t f) {
      for (uint32_t i = 0; i < n; ++i) {
        texts[i].snapBaseline = on;
        texts[i].positionPx[0] = float(i % 97) * 19.0f;
        texts[i].positionPx[1] = float(i % 31) * 34.0f + 0.1f * float(f % 10);
      }
      prepareText(ctx, sys, TextFrameItems{.texts = texts}, view);
    };
  };
  medianMs(frames, frame(true));  // warm-up: the layout, its glyphs and the items' states
  double off = 1e30, on = 1e30;
  for (int pass = 0; pass < 3; ++pass) {
    off = std::min(off, medianMs(frames, frame(false)));
    on = std::min(on, medianMs(frames, frame(true)));
  }
  const TextStats& s = textStats(sys);
  std::printf("device: %s\ntexts=%u characters=%u runs=%u\n", ctx.properties.deviceName, n, s.characters, s.runs);
  std::printf("prepareText median: snapBaseline off %.3f ms, on %.3f ms (%.2fx)\n", off, on, on / off);
  return 0;
}

// The glyph budget benchmark (--budget): frames until a text of n new glyphs is whole.
int budgetBench(const Context& ctx, TextSystem& sys, FontId font, uint32_t n, uint32_t budget, bool worker) {
  if (budget || !worker) setGlyphBuildBudget(sys, budget ? budget : UINT32_MAX);
  std::string text;
  for (uint32_t c = 0x4E00; c < 0x4E00 + n; ++c) {  // UTF-8 of a 3-byte code point
    text += char(0xE0 | (c >> 12));
    text += char(0x80 | ((c >> 6) & 0x3F));
    text += char(0x80 | (c & 0x3F));
  }
  TextItem item;
  item.utf8 = text;
  item.font = font;
  item.wrapWidthPx = 1800;
  TextView view;
  view.width = 1920;
  view.height = 1080;
  double slowest = 0, total = 0;
  uint32_t frames = 0;
  const auto wallStart = std::chrono::steady_clock::now();
  do {
    // With the worker, frames come at 60 Hz (the worker's time is what they wait for).
    if (worker && frames > 0) std::this_thread::sleep_for(std::chrono::microseconds(16667));
    const double start = cpuSeconds();
    prepareText(ctx, sys, TextFrameItems{std::span(&item, 1), {}, {}, {}}, view);
    const double ms = (cpuSeconds() - start) * 1e3;
    slowest = std::max(slowest, ms), total += ms, frames++;
  } while (textStats(sys).glyphsWaiting > 0 && frames < 100000);
  const double wallMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wallStart).count();
  const GlyphTables& t = glyphTables(sys);
  const size_t bytes = t.entries.size() * sizeof(t.entries[0]) + t.glyphlets.size() * sizeof(t.glyphlets[0]) +
                       t.vertices.size() * sizeof(t.vertices[0]) + t.triangles.size() * sizeof(t.triangles[0]) +
                       t.bands.size() * sizeof(t.bands[0]) + t.curves.size() * sizeof(t.curves[0]);
  // On the GPU: the tables' buffers (rounded up by doubling; no band or curve table on a
  // per-sample pipeline, GpuGlyphTables::analytic).
  // gpu_used: what they hold, the same whether the glyphs came in one upload or in several.
  const double gpuMiB = double(gpuGlyphTables(sys).bytes()) / (1 << 20),
               gpuUsedMiB = double(gpuGlyphTables(sys).usedBytes()) / (1 << 20);
  std::printf("device: %s\nglyphs=%u budget=%u worker=%s frames=%u slowest=%.1f ms total=%.1f ms (this thread's "
              "CPU) wall=%.1f ms tables=%.2f MiB gpu_tables=%.2f MiB gpu_used=%.2f MiB\n",
              ctx.properties.deviceName, n, budget, worker ? "on" : "off", frames, slowest, total, wallMs,
              double(bytes) / (1 << 20), gpuMiB, gpuUsedMiB);
  return 0;
}

// The glyph-table budget benchmark (--table-budget): 8 strings of n distinct CJK ideographs
// each (no two share one), one a frame, four rounds; unbounded and with the budget.
int tableBudgetBench(const Context& ctx, const std::string& fontPath, uint32_t n, uint32_t budgetMiB) {
  std::vector<std::string> strings(8);
  for (uint32_t k = 0; k < strings.size(); ++k)
    for (uint32_t c = 0x4E00 + k * n; c < 0x4E00 + (k + 1) * n; ++c) {
      strings[k] += char(0xE0 | (c >> 12));
      strings[k] += char(0x80 | ((c >> 6) & 0x3F));
      strings[k] += char(0x80 | (c & 0x3F));
    }
  std::printf("device: %s\n%u strings of %u ideographs, one a frame, 4 rounds\n", ctx.properties.deviceName,
              uint32_t(strings.size()), n);
  for (const size_t budget : {SIZE_MAX, size_t(budgetMiB) << 20}) {
    auto sys = createTextSystem(ctx, TextPipelineDesc{});
    Expected<FontId> font = sys ? addSystemFont(**sys, fontPath) : Expected<FontId>(Error{sys.error()});
    if (!font) {
      std::fprintf(stderr, "meshtext-textbench: %s\n", font.error().c_str());
      if (sys) destroyTextSystem(ctx, **sys);
      return 1;
    }
    setGlyphTableBudget(**sys, budget);
    TextItem item;
    item.font = *font;
    item.wrapWidthPx = 1800;
    TextView view;
    view.width = 1920, view.height = 1080;
    std::vector<double> ms;
    size_t peak = 0;
    uint32_t evicted = 0, compactions = 0, built = 0;
    for (uint32_t f = 0; f < 4 * strings.size(); ++f) {
      item.utf8 = strings[f % strings.size()];
      const double start = cpuSeconds();
      prepareText(ctx, **sys, TextFrameItems{std::span(&item, 1), {}, {}, {}}, view);
      ms.push_back((cpuSeconds() - start) * 1e3);
      const TextStats& s = textStats(**sys);
      peak = std::max(peak, s.glyphTableBytes);
      evicted += s.glyphsEvicted, compactions += s.glyphsEvicted > 0, built += s.glyphsBuiltThisFrame;
    }
    const double first = ms[0];
    std::sort(ms.begin(), ms.end());
    std::printf("%s: tables peak %.2f MiB, end %.2f MiB; %u glyphs built, %u dropped in %u compactions; prepareText "
                "median %.1f ms, slowest %.1f ms (first frame %.1f ms)\n",
                budget == SIZE_MAX ? "no budget" : ("budget " + std::to_string(budgetMiB) + " MiB").c_str(),
                double(peak) / (1 << 20), double(textStats(**sys).glyphTableBytes) / (1 << 20), built, evicted,
                compactions, ms[ms.size() / 2], ms.back(), first);
    destroyTextSystem(ctx, **sys);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  uint32_t labels = 10000, frames = 60, maxChars = 1000000, views = 1;
  bool paragraph = false, items = false, snap = false, worker = false;
  uint32_t budget = UINT32_MAX;  // --budget: UINT32_MAX when not given
  uint32_t tableBudget = 0;      // --table-budget: 0 when not given
  std::string font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  // One argument at a time (not pairs), so that a lone --help or a trailing flag is seen
  // rather than skipped into a benchmark run.
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (a == "--worker") {
      worker = true;
      continue;
    }
    if (a == "--paragraph" || a == "--items" || a == "--snap") {
      (a == "--items" ? items : a == "--snap" ? snap : paragraph) = true;
      continue;
    }
    if (a != "--labels" && a != "--frames" && a != "--font" && a != "--max" && a != "--budget" && a != "--views" &&
        a != "--table-budget")
      return usage("unknown argument '" + a + "'");
    if (i + 1 >= argc) return usage(a + " needs a value");
    const char* v = argv[++i];
    if (a == "--font") {
      font = v;
      continue;
    }
    // Whole numbers only; --frames at least 2, since the first frame of a pass is not counted.
    char* end = nullptr;
    const unsigned long n = std::strtoul(v, &end, 10);
    const unsigned long least = a == "--frames" ? 2 : a == "--budget" ? 0 : 1;
    if (!*v || *end || n < least || n > 10000000)
      return usage(a + " wants a whole number from " + std::to_string(least) + ", got '" + v + "'");
    (a == "--labels"         ? labels
     : a == "--frames"       ? frames
     : a == "--budget"       ? budget
     : a == "--views"        ? views
     : a == "--table-budget" ? tableBudget
                             : maxChars) = uint32_t(n);
  }
  auto ctx = createContext({});
  if (!ctx) {
    std::fprintf(stderr, "meshtext-textbench: %s\n", ctx.error().c_str());
    return 1;
  }
  auto sys = createTextSystem(**ctx, TextPipelineDesc{}, TextSystemOptions{.glyphWorker = worker});
  if (!sys) {
    std::fprintf(stderr, "meshtext-textbench: %s\n", sys.error().c_str());
    return 1;
  }
  auto fontId = addSystemFont(**sys, font);
  if (!fontId) {
    std::fprintf(stderr, "meshtext-textbench: %s\n", fontId.error().c_str());
    return 1;
  }
  if (tableBudget) {
    const int rc = tableBudgetBench(**ctx, font, labels, tableBudget);
    destroyTextSystem(**ctx, **sys);
    destroyContext(**ctx);
    return rc;
  }
  if (budget != UINT32_MAX) {
    const int rc = budgetBench(**ctx, **sys, *fontId, labels, budget, worker);
    destroyTextSystem(**ctx, **sys);
    destroyContext(**ctx);
    return rc;
  }
  if (items) {
    auto second = createTextSystem(**ctx, TextPipelineDesc{});
    Expected<FontId> secondFont = second ? addSystemFont(**second, font) : Expected<FontId>(Error{second.error()});
    int rc = 1;
    if (secondFont) rc = itemsBench(**ctx, **sys, **second, *fontId, labels, frames);
    else std::fprintf(stderr, "meshtext-textbench: %s\n", secondFont.error().c_str());
    if (second) destroyTextSystem(**ctx, **second);
    destroyTextSystem(**ctx, **sys);
    destroyContext(**ctx);
    return rc;
  }
  if (paragraph || snap) {
    const int rc = snap ? snapBench(**ctx, **sys, *fontId, labels, frames)
                        : paragraphBench(**ctx, **sys, *fontId, maxChars);
    destroyTextSystem(**ctx, **sys);
    destroyContext(**ctx);
    return rc;
  }
  Registry registry;
  std::vector<Entity> entities;
  for (uint32_t i = 0; i < labels; ++i) {
    const Entity e = createEntity(registry);
    Transform& t = add<Transform>(registry, e);
    t.world = glm::translate(glm::mat4(1), glm::vec3(float(i % 100) - 50, 0, -float(i / 100)));
    Label3D& l = add<Label3D>(registry, e);
    l.utf8 = "Building " + std::to_string(i % 1000);  // ~10 characters
    l.font = *fontId;
    entities.push_back(e);
  }
  TextView view;
  view.width = 1920;
  view.height = 1080;
  view.projection = perspectiveVulkan(0.9f, 1920.0f / 1080.0f, 0.1f, 1000.0f);
  std::vector<TextView> eyes;
  auto measure = [&](bool changeStrings, uint32_t viewCount) {
    std::vector<double> ms;
    for (uint32_t f = 0; f < frames; ++f) {
      eyes.assign(viewCount, view);
      for (uint32_t v = 0; v < viewCount; ++v) moveCamera(eyes[v], f, 0.064f * float(v));
      if (changeStrings)
        for (uint32_t i = 0; i < labels; ++i)
          get<Label3D>(registry, entities[i]).utf8 = "Bldg " + std::to_string((i + f * 7919) % 100000);
      const CpuTimer t;
      prepareText(**ctx, **sys, registry, std::span<const TextView>(eyes));
      ms.push_back(t.elapsedMs());
    }
    std::sort(ms.begin() + 1, ms.end());  // frame 0 warms caches
    return ms[1 + (ms.size() - 1) / 2];
  };
  measure(false, 1);  // warm-up: every string laid out and every glyph built once
  // With several views, one view and all views alternate three times (the best of each), so
  // that the machine's noise does not land on one of them.
  double unchanged = measure(false, views), single = unchanged;
  for (int pass = 0; views > 1 && pass < 3; ++pass) {
    single = std::min(pass ? single : 1e30, measure(false, 1));
    unchanged = std::min(pass ? unchanged : 1e30, measure(false, views));
  }
  const double changed = measure(true, views);
  const TextStats& s = textStats(**sys);
  std::printf("device: %s\nlabels=%u characters=%u runs=%u\n", (*ctx)->properties.deviceName, labels, s.characters,
              s.runs);
  std::printf("prepareText median: unchanged strings %.3f ms, all strings changed %.3f ms (%.1f ns/char unchanged)\n",
              unchanged, changed, unchanged * 1e6 / std::max(1u, s.characters));
  if (views > 1)
    std::printf("views=%u: unchanged strings %.3f ms for one view, %.3f ms per further view (%.1f ns per run)\n", views,
                single, (unchanged - single) / (views - 1), (unchanged - single) / (views - 1) * 1e6 / s.runs);
  destroyTextSystem(**ctx, **sys);
  destroyContext(**ctx);
  return 0;
}
