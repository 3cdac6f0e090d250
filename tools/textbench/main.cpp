// meshtext-textbench: CPU time per frame of the text system (prepareText: gathering,
// cached layout, placement, per-frame buffers) for N world labels of about 10 characters
// with the camera moving, (1) strings unchanged and (2) every string changed every frame;
// or (--paragraph) the first prepareText of one HUD paragraph of 10^3 to 10^6 characters of
// prose-like text wrapped at 380 px in 16 px, whose time per character shows whether layout
// stays linear. Not a test: it prints numbers.
//
//   meshtext-textbench [--labels N] [--frames F] [--font FILE]
//   meshtext-textbench --paragraph [--max N] [--font FILE]
//   meshtext-textbench --help    (kUsage: every option, its value and default)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string>
#include <vector>

#include "meshtext/text.h"

using namespace meshtext;

namespace {

// The whole help, once: --help prints it on stdout (exit 0), a bad argument on stderr under the
// problem (exit 2), so the two never disagree.
constexpr const char* kUsage =
    "usage: meshtext-textbench [--labels N] [--frames F] [--views V] [--font FILE]\n"
    "       meshtext-textbench --paragraph [--max N] [--font FILE]\n"
    "CPU time per frame of the text system (prepareText: gathering, cached layout, placement, per-frame buffers)\n"
    "for N world labels of about 10 characters with the camera moving, (1) strings unchanged and (2) every string\n"
    "changed every frame, after a warm-up pass; prints the median of each (a benchmark, not a test).\n"
    "With --paragraph: the first prepareText of one HUD Text of prose-like text (one paragraph, 16 px, wrapped at\n"
    "380 px) of 10^3, 10^4, ... characters up to --max, each string new to the layout cache, its glyphs built\n"
    "beforehand by a warm-up text; prints chars, ms and ns/char (layout linear in the length: ns/char flat).\n"
    "\n"
    "  --labels N    world labels (default 10000)\n"
    "  --frames F    frames per pass (at least 2), the first not counted (default 60)\n"
    "  --views V     views per prepareText, cameras 6.4 cm apart (two eyes, split screen); the labels' time is\n"
    "                then for all V, and the line after it the cost per view past the first (default 1)\n"
    "  --paragraph   the paragraph benchmark instead of the labels\n"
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

}  // namespace

int main(int argc, char** argv) {
  uint32_t labels = 10000, frames = 60, maxChars = 1000000, views = 1;
  bool paragraph = false;
  std::string font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  // One argument at a time (not pairs), so that a lone --help or a trailing flag is seen
  // rather than skipped into a benchmark run.
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (a == "--paragraph") {
      paragraph = true;
      continue;
    }
    if (a != "--labels" && a != "--frames" && a != "--font" && a != "--max" && a != "--views")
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
    const unsigned long least = a == "--frames" ? 2 : 1;
    if (!*v || *end || n < least || n > 10000000)
      return usage(a + " wants a whole number from " + std::to_string(least) + ", got '" + v + "'");
    (a == "--labels" ? labels : a == "--frames" ? frames : a == "--views" ? views : maxChars) = uint32_t(n);
  }
  auto ctx = createContext({});
  if (!ctx) {
    std::fprintf(stderr, "meshtext-textbench: %s\n", ctx.error().c_str());
    return 1;
  }
  auto sys = createTextSystem(**ctx, TextPipelineDesc{});
  if (!sys) {
    std::fprintf(stderr, "meshtext-textbench: %s\n", sys.error().c_str());
    return 1;
  }
  auto fontId = addSystemFont(**sys, font);
  if (!fontId) {
    std::fprintf(stderr, "meshtext-textbench: %s\n", fontId.error().c_str());
    return 1;
  }
  if (paragraph) {
    const int rc = paragraphBench(**ctx, **sys, *fontId, maxChars);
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
      const float a = 0.01f * float(f);
      eyes.assign(viewCount, view);
      for (uint32_t v = 0; v < viewCount; ++v) {
        eyes[v].cameraPosition = glm::vec3(60 * std::sin(a) + 0.064f * float(v), 20, 60 * std::cos(a) - 50);
        eyes[v].view = glm::lookAt(eyes[v].cameraPosition, glm::vec3(0, 0, -50), glm::vec3(0, 1, 0));
      }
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
