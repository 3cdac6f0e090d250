// meshtext-bench: frames of N characters through the five paths of docs/PERFORMANCE.md,
//   (a) mesh      one vkCmdDrawMeshTasksEXT for all text (modules/text/src/gpu/mesh_renderer.cpp)
//   (b) baseline  three vkCmdDrawIndexed per character (vertex_baseline.cpp, the seed's)
//   (c) indirect  one vkCmdDrawIndexedIndirect, a command per character (gpu/indirect_renderer.cpp)
//   (d) atlas     one indexed draw of textured quads from a FreeType coverage atlas (atlas_text.cpp)
//   (e) text-*    the text pipeline by --renderer (default auto, the text system's choice for the
//                 device): Renderer::Indirect is its culling pass before the rendering pass and one
//                 vkCmdDrawIndirectCount (gpu/indirect_text.cpp), Renderer::Mesh path (a) again
// with GPU time (timestamps around the text draw, and around the whole pass: clear, draw, MSAA
// resolve), CPU time (building the per-frame buffers,
// recording, submitting), the pipelined frame time (2 frames in flight), the GPU memory of
// the glyph data and the ratio to (a); a table on stdout, --json and --chart files.
//
//   meshtext-bench [--quick] [--paths a,b,c,d,e] [--renderer auto|mesh|indirect] [--n 1000,10000,...] [--sizes 8,12,...]
//                  [--frames F] [--min-ms T] [--warmup W] [--b-max-n N] [--width W --height H]
//                  [--msaa S] [--font FILE] [--hinting] [--aa auto|shading|mask|analytic] [--scene wrap|page|labels]
//                  [--barycentrics auto|on|off] [--pack on|off] [--cells on|off] [--views V] [--validation] [--json PATH]
//                  [--chart PATH]
//   meshtext-bench --effects E,E,... [--blur-grid on|off|both] | --gradients M | --colr [--effects E,E,...]
//   meshtext-bench [--help]     (kUsage: every option, its value and default)
//
// Exit codes: 0 done, 1 a device or font error (or validation messages with --validation),
// 2 bad arguments.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <map>
#include <span>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "analytic_census.h"
#include "baselines.h"
#include "chart.h"
#include "colr_bench.h"
#include "effects_bench.h"
#include "gradient_bench.h"
#include "meshtext/reference.h"
#include "meshtext/text.h"
#include "stats.h"

using namespace meshtext;

namespace {

constexpr uint32_t kMaxFrames = 5000;  // measured frames per path and N, whatever --min-ms asks

struct Args {
  std::string font = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  std::string paths = "abcde";
  Renderer renderer = Renderer::Auto;  // (e)
  std::vector<uint64_t> n = {1000, 10000, 100000, 1000000};
  std::vector<float> sizes = {8, 11, 14, 18, 24, 32, 48, 64};
  uint32_t frames = 30, warmup = 5;
  // Measured frames go on past `frames` until they span this long (at most kMaxFrames):
  // frames 1.4 ms apart (10^3 characters on the H100) are measured ~360 times, so the
  // median of a sub-millisecond CPU or GPU time is not one run's noise.
  double minMs = 500;
  uint64_t bMaxN = UINT64_MAX;  // path (b) skipped above this N (3 draws per character)
  uint32_t width = 1920, height = 1080, msaa = 4;
  bool hinting = false, validation = false;
  std::string aa = "auto";      // (a), (b), (c): the anti-aliasing mode (defaultMsaaAntiAliasing); analytic: (a)
  std::string scene = "wrap";   // wrap | page | labels
  std::string colors = "line";  // line | character | both
  Compositing compositing = Compositing::Srgb;  // srgb: UNORM target; linear: sRGB target
  std::string barycentrics = "auto";            // (a) only: VK_KHR_fragment_shader_barycentric where offered
  bool pack = true;                             // (a) only: several one-glyphlet characters per mesh workgroup
  bool cells = false;                           // (a) analytic: the cell grid's fast path (--cells)
  std::string blurGrid = "on";                  // --effects softR: the area grids (--blur-grid)
  bool darken = false;                          // (a) only: HUD lines drawn with stem-darkened glyphs
  uint32_t views = 1;                           // (a) only: views side by side, one draw each
  std::string json, chart, command;
  std::vector<std::string> effects;  // --effects: the text-effects benchmark instead (effects_bench.cpp)
  uint32_t gradientIcons = 0;        // --gradients M: the gradient benchmark instead (gradient_bench.cpp)
  bool colr = false;                 // --colr: the colour-glyph benchmark instead (colr_bench.cpp)
};

// The whole help, once: --help (or no arguments) prints it on stdout (exit 0), a bad argument on
// stderr under the problem (exit 2), so the two never disagree.
constexpr const char* kUsage =
    "usage: meshtext-bench [--quick] [--paths a,b,c,d,e] [--renderer auto|mesh|indirect] [--n 1000,10000,...]\n"
    "       [--sizes 8,12,...]\n"
    "       [--frames F] [--min-ms T] [--warmup W] [--b-max-n N] [--width W --height H] [--msaa S]\n"
    "       [--font FILE] [--hinting] [--aa auto|shading|mask|analytic] [--scene wrap|page|labels]\n"
    "       [--compositing srgb|linear] [--barycentrics auto|on|off] [--pack on|off] [--cells on|off] [--views V]\n"
    "       [--validation] [--json PATH] [--chart PATH] [--effects none,outline,ring,shadow,both,softR]\n"
    "       [--blur-grid on|off|both]\n"
    "       [--gradients M] [--colr]\n"
    "Frames of N characters through the paths of docs/PERFORMANCE.md: (a) mesh, one mesh-shader draw for all\n"
    "text; (b) baseline, three indexed draws per character; (c) indirect, one indexed indirect draw; (d) atlas,\n"
    "textured quads from a FreeType coverage atlas; (e) the text pipeline by --renderer (the text system's choice\n"
    "for the device by default: without mesh shaders the indirect renderer, a culling compute\n"
    "pass and one indirect draw). Per path and N: GPU time, CPU time, the pipelined frame time\n"
    "(2 frames in flight), the glyph data's GPU memory and the ratio to (a); a table on stdout, progress on\n"
    "stderr. With no arguments it prints this help: to run with every default, give any option (--paths a,b,c,d,e).\n"
    "\n"
    "  --quick                   sets --n 1000,10000 --frames 10 --min-ms 0 --warmup 4 (later options override)\n"
    "  --paths a,b,c,d,e         the paths to run, letters of a-e, commas optional (default a,b,c,d,e)\n"
    "  --renderer auto|mesh|indirect\n"
    "                            (e): the text pipeline's renderer; auto: the text system's choice for the\n"
    "                            device (indirect without mesh shaders or on CPU devices, else mesh); its gpu\n"
    "                            ms includes the culling pass (default auto)\n"
    "  --n N,N,...               characters per frame, each in [1, 1e8] (default 1000,10000,100000,1000000)\n"
    "  --sizes PX,PX,...         px per em, each in [1, 1024], cycled line by line; (d) has bitmaps at these\n"
    "                            sizes (default 8,11,14,18,24,32,48,64)\n"
    "  --frames F                at least F measured frames per path and N, F in [1, 100000] (default 30)\n"
    "  --min-ms T                go on measuring until the frames span T ms, at most 5000 frames, in [0, 600000]\n"
    "                            (default 500)\n"
    "  --warmup W                unmeasured frames first, in [0, 100000] (default 5)\n"
    "  --b-max-n N               skip path (b) above N characters; the table says so (default: never)\n"
    "  --width W --height H      the canvas in pixels, each in [16, 16384] (default 1920x1080)\n"
    "  --msaa S                  samples per pixel: 1, 2, 4 or 8, as the device offers (default 4)\n"
    "  --font FILE               the font (default /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf)\n"
    "  --hinting                 (d): hinted atlas bitmaps (default unhinted)\n"
    "  --aa auto|shading|mask|analytic\n"
    "                            (a), (b), (c): per-sample shading or gl_SampleMask; auto: mask on GPUs,\n"
    "                            shading on CPU devices; analytic: (a) integrates each pixel's exact area (any\n"
    "                            --msaa), (b) and (c) keep auto (default auto)\n"
    "  --scene wrap|page|labels  wrap: N characters in lines of --sizes wrapped over the canvas (overdraw); page:\n"
    "                            the canvas filled once with lines of the first size, no overdraw (N is what\n"
    "                            fits; --n ignored); labels: 10,000 world labels in perspective under 20 HUD\n"
    "                            lines (--n ignored) (default wrap)\n"
    "  --colors line|character|both  line: one colour (run) per line; character: every character a run and a\n"
    "                            colour of its own, as a Text whose every character is a colour span; both: each\n"
    "                            N twice and the ratio character / line printed (default line)\n"
    "  --compositing srgb|linear  srgb: a UNORM target, blending in sRGB-encoded values; linear: an sRGB target,\n"
    "                            blending in linear light (default srgb)\n"
    "  --barycentrics auto|on|off  (a)'s (u,v): on: VK_KHR_fragment_shader_barycentric (exit 1 where missing),\n"
    "                            off: the emulated per-primitive matrix; auto: the extension where offered\n"
    "                            (default auto)\n"
    "  --pack on|off             (a): several one-glyphlet characters per mesh workgroup, or one glyphlet each\n"
    "                            (default on)\n"
    "  --cells on|off            (a) with --aa analytic: pixels in cells of a glyph wholly inside or outside it\n"
    "                            take coverage 1 or 0 without walking its curves, or every pixel walks them\n"
    "                            (the same image) (default off, as TextPipelineDesc::analyticCellGrid)\n"
    "  --blur-grid on|off|both   --effects softR: blurred pixels take the blur from their glyphs' area grids\n"
    "                            where they may (TextPipelineDesc::blurAreaGrid), or walk their curves; both:\n"
    "                            each softR twice, the walk as softR-walk (default on)\n"
    "  --darken on|off           (a) only: HUD lines drawn with glyphs emboldened by FreeType's stem darkening\n"
    "                            amount for their size, as the text system's setStemDarkening does (world\n"
    "                            labels, sized in metres, keep the plain glyphs) (default off)\n"
    "  --views V                 (a): V views side by side (split screen, each W/V x H), the characters uploaded\n"
    "                            once, a run table and one draw per view; prints the cost per view (default 1)\n"
    "  --effects E,E,...         instead of the paths: text effects drawn by the text system against plain text,\n"
    "                            N characters as HUD Text of 64 characters a line at the first of --sizes\n"
    "                            (--n, --frames, --warmup, --msaa, --aa, --font, --width/--height apply); E of\n"
    "                            none (plain), outline (1/16 em, opaque fill), ring (the same, fill at alpha 0.8),\n"
    "                            shadow (hard, (1/16, 1/16) em), both (shadow and outline), softR (the shadow\n"
    "                            blurred, CSS blur radius R px, e.g. soft4; every --aa); GPU ms of the draw,\n"
    "                            CPU ms of prepareText and the ratio to none\n"
    "  --gradients M             instead of the paths: M icons with gradient fills and a gradient stroke (32 px)\n"
    "                            beside the first of --n characters (as --effects none) in the text system's one\n"
    "                            draw, against the same scene with solid colours; GPU ms of the draw, CPU ms of\n"
    "                            prepareText and the ratio to the solid scene\n"
    "  --colr                    instead of the paths: the --effects scene in a colour font made at start from\n"
    "                            --font (COLR v0 and CPAL added: every character of its line but the space a\n"
    "                            colour glyph of 3 overlapping layers, a disc, the glyph and a dot) against the\n"
    "                            same components in --font, alternately, each in a text system of its own; with\n"
    "                            --effects, each effect in both fonts (default none); --n, --frames, --warmup,\n"
    "                            --msaa, --aa, --width/--height and --json apply; GPU ms of the draw (median,\n"
    "                            p10..p90), CPU ms of prepareText, runs, glyphlets, colour glyphs and the ratio\n"
    "                            colour / plain\n"
    "  --validation              the Vulkan validation layer on; any message makes the exit code 1\n"
    "  --json PATH               write the results, settings and device as JSON\n"
    "  --chart PATH              write a PNG chart: frame and CPU time against N, per path\n"
    "  -h, --help                print this help and exit\n"
    "The device: $MESHTEXT_DEVICE (part of a device name), else the first discrete GPU, else the first that fits.\n"
    "Exit codes: 0 done, 1 a device, font or file error (or validation messages), 2 bad arguments.\n";

[[noreturn]] void usage(const std::string& problem) {
  std::fprintf(stderr, "meshtext-bench: %s\n%s", problem.c_str(), kUsage);
  std::exit(2);
}

[[noreturn]] void help() {
  std::fputs(kUsage, stdout);
  std::exit(0);
}

template <class T>
std::vector<T> parseList(const std::string& flag, const std::string& v, double lo, double hi) {
  std::vector<T> out;
  size_t start = 0;
  while (start <= v.size()) {
    const size_t comma = std::min(v.find(',', start), v.size());
    const std::string item = v.substr(start, comma - start);
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (item.empty() || *end || !(x >= lo && x <= hi))
      usage(flag + " wants numbers in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" + item + "'");
    out.push_back(T(x));
    start = comma + 1;
  }
  return out;
}

uint32_t parseUint(const std::string& flag, const char* v, uint32_t lo, uint32_t hi) {
  return parseList<uint32_t>(flag, v, lo, hi).at(0);
}

Args parse(int argc, char** argv) {
  Args a;
  // No arguments: the help, not a full run of many minutes (any option, e.g. --paths a,b,c,d,
  // starts one with every default).
  if (argc <= 1) help();
  for (int i = 0; i < argc; ++i) a.command += (i ? " " : "") + std::string(argv[i]);
  for (int i = 1; i < argc; ++i) {
    const std::string f = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) usage(f + " needs a value");
      return argv[++i];
    };
    if (f == "--help" || f == "-h") help();
    else if (f == "--quick") {
      a.n = {1000, 10000};
      a.frames = 10;
      a.minMs = 0;
      a.warmup = 4;  // 2 per frame slot: the upload arena grows, then merges once
    } else if (f == "--paths") {
      std::string v = value(), p;
      for (char c : v)
        if (c != ',') {
          if (c < 'a' || c > 'e' || p.find(c) != std::string::npos)
            usage("--paths wants letters of a,b,c,d,e, got '" + v + "'");
          p += c;
        }
      if (p.empty()) usage("--paths is empty");
      std::sort(p.begin(), p.end());
      a.paths = p;
    } else if (f == "--renderer") {
      const std::string v = value();
      if (!parseRenderer(v, a.renderer)) usage("--renderer is auto, mesh or indirect, got '" + v + "'");
    } else if (f == "--n") a.n = parseList<uint64_t>(f, value(), 1, 1e8);
    else if (f == "--sizes") a.sizes = parseList<float>(f, value(), 1, 1024);
    else if (f == "--frames") a.frames = parseUint(f, value(), 1, 100000);
    else if (f == "--min-ms") a.minMs = parseUint(f, value(), 0, 600000);
    else if (f == "--warmup") a.warmup = parseUint(f, value(), 0, 100000);
    else if (f == "--b-max-n") a.bMaxN = parseList<uint64_t>(f, value(), 0, 1e8).at(0);
    else if (f == "--width") a.width = parseUint(f, value(), 16, 16384);
    else if (f == "--height") a.height = parseUint(f, value(), 16, 16384);
    else if (f == "--msaa") a.msaa = parseUint(f, value(), 1, 8);
    else if (f == "--font") a.font = value();
    else if (f == "--hinting") a.hinting = true;
    else if (f == "--aa") {
      const std::string v = value();
      if (v != "auto" && v != "shading" && v != "mask" && v != "analytic")
        usage("--aa is auto, shading, mask or analytic, got '" + v + "'");
      a.aa = v;
    } else if (f == "--compositing") {
      const std::string v = value();
      if (v != "srgb" && v != "linear") usage("--compositing is srgb or linear, got '" + v + "'");
      a.compositing = v == "srgb" ? Compositing::Srgb : Compositing::Linear;
    } else if (f == "--scene") {
      a.scene = value();
      if (a.scene != "wrap" && a.scene != "page" && a.scene != "labels")
        usage("--scene is wrap, page or labels, got '" + a.scene + "'");
    } else if (f == "--colors") {
      a.colors = value();
      if (a.colors != "line" && a.colors != "character" && a.colors != "both")
        usage("--colors is line, character or both, got '" + a.colors + "'");
    } else if (f == "--barycentrics") {
      a.barycentrics = value();
      if (a.barycentrics != "auto" && a.barycentrics != "on" && a.barycentrics != "off")
        usage("--barycentrics is auto, on or off, got '" + a.barycentrics + "'");
    } else if (f == "--pack") {
      const std::string v = value();
      if (v != "on" && v != "off") usage("--pack is on or off, got '" + v + "'");
      a.pack = v == "on";
    } else if (f == "--blur-grid") {
      a.blurGrid = value();
      if (a.blurGrid != "on" && a.blurGrid != "off" && a.blurGrid != "both")
        usage("--blur-grid is on, off or both, got '" + a.blurGrid + "'");
    } else if (f == "--darken" || f == "--cells") {
      const std::string v = value();
      if (v != "on" && v != "off") usage(f + " is on or off, got '" + v + "'");
      (f == "--cells" ? a.cells : a.darken) = v == "on";
    } else if (f == "--views") a.views = parseUint(f, value(), 1, 64);
    else if (f == "--validation") a.validation = true;
    else if (f == "--json") a.json = value();
    else if (f == "--chart") a.chart = value();
    else if (f == "--effects") {
      const std::string v = value();
      a.effects.clear();
      for (size_t start = 0; start <= v.size();) {
        const size_t comma = std::min(v.find(',', start), v.size());
        const std::string e = v.substr(start, comma - start);
        if (e != "none" && e != "outline" && e != "ring" && e != "shadow" && e != "both" && softBlurPx(e) < 0)
          usage("--effects wants none, outline, ring, shadow, both or softR (R a blur radius in [0, 64] px), got '" +
                e + "'");
        a.effects.push_back(e);
        start = comma + 1;
      }
    } else if (f == "--gradients") a.gradientIcons = parseUint(f, value(), 1, 1000000);
    else if (f == "--colr") a.colr = true;
    else usage("unknown argument '" + f + "'");
  }
  if (a.msaa != 1 && a.msaa != 2 && a.msaa != 4 && a.msaa != 8) usage("--msaa is 1, 2, 4 or 8");
  if (a.darken && a.paths != "a") usage("--darken on applies to path (a) only: add --paths a");
  if (a.colr && a.gradientIcons > 0) usage("--colr and --gradients are two benchmarks: give one of them");
  if (a.colr && a.views > 1) usage("--views applies to path (a), not to --colr");
  return a;
}

// Latin running text: pangrams, digits and punctuation, kerned pairs (AV, To, Wa), ligature
// candidates (fi, fl, ffi), so the glyph mix looks like a page of prose and a HUD.
const char* kCorpus = "The quick brown fox jumps over the lazy dog. Sphinx of black quartz, judge my vow! "
                      "AVAWAY To Wa Ye: office, flour, affine; 0123456789 (42.7%) - Pack my box with five dozen "
                      "liquor jugs. How vexingly quick daft zebras jump? Jackdaws love my big sphinx of quartz. "
                      "Lorem ipsum dolor sit amet, consectetur adipiscing elit, sed do eiusmod tempor incididunt "
                      "ut labore et dolore magna aliqua. Score 12,345 / Level 7 / HP 98 [x3] {ok} #1 @home ";

// The frame's text: lines of the corpus (cycled) broken at the canvas width, one run per
// line, the size cycling through `sizes`; lines wrap back to the top when the canvas is full
// (overdraw, as a page scrolled over itself).
struct Scene {
  std::vector<gpu::GpuCharacter> characters;
  std::vector<gpu::GpuRun> runs;
  std::vector<uint32_t> runSlots;  // size index of each run (path (d))
  std::vector<float> runSizes;     // px per em of each HUD run, 0 for world labels (--darken)
  uint64_t emptyCharacters = 0;    // spaces: characters without outline
};

// The corpus laid out once: its characters (run 0) and the font's glyph id of each.
struct Corpus {
  std::vector<gpu::GpuCharacter> characters;
  std::vector<uint32_t> glyphIds;
};

// The analytic mode's work for the frame, counted on the CPU (analytic_census.h), on stderr.
void printCensus(const GlyphTables& tables, const Scene& scene, const Args& args, uint64_t n) {
  const bench::AnalyticCensus c =
      bench::analyticCensus(tables, scene.characters, scene.runs, args.width, args.height, args.cells);
  const double f = double(std::max<uint64_t>(c.fragments, 1));
  std::fprintf(stderr,
               "[a %llu] analytic census (CPU, HUD runs; cell grid %s): %.2f fragments per pixel, %.2f curves read "
               "per fragment, %.2f neighbour walks per fragment, cell grid settles %.1f%% (full %.1f%%, empty "
               "%.1f%%), 4x4 blocks where nothing walks %.1f%% of %llu; %llu characters not axis-aligned\n",
               (unsigned long long)n, args.cells ? "on" : "off", f / double(c.pixels), double(c.curves) / f,
               double(c.neighbourWalks) / f, 100.0 * double(c.settledFull + c.settledEmpty) / f,
               100.0 * double(c.settledFull) / f, 100.0 * double(c.settledEmpty) / f,
               100.0 * double(c.settledBlocks) / double(std::max<uint64_t>(c.blocks, 1)), (unsigned long long)c.blocks,
               (unsigned long long)c.skipped);
}

// maxLines: stop after that many lines; overdraw false: stop at the bottom of the canvas.
Scene buildScene(const Corpus& corpus, uint64_t n, const std::vector<float>& sizes, uint32_t width, uint32_t height,
                 const std::vector<uint8_t>& emptyGlyph, bool overdraw = true, uint32_t maxLines = UINT32_MAX) {
  Scene s;
  s.characters.reserve(std::min<uint64_t>(n, 1u << 20));
  const size_t m = corpus.characters.size();
  std::vector<double> advance(m);
  for (size_t i = 0; i < m; ++i)
    advance[i] = i + 1 < m ? corpus.characters[i + 1].pen.x - corpus.characters[i].pen.x : 0.3;
  const double margin = 8;
  double baseline = margin;
  uint32_t line = 0;
  size_t k = 0;
  while (s.characters.size() < n) {
    const uint32_t slot = line % uint32_t(sizes.size());
    const float size = sizes[slot];
    baseline += size * 1.2;
    if (line >= maxLines || (!overdraw && baseline > height - margin)) break;
    if (baseline > height - margin) baseline = margin + size + 3.0 * (line % 7);  // wrap to the top
    const float grey = 0.1f * float(line % 3);
    const float color[4] = {grey, grey, grey, 1};
    s.runs.push_back(hudRun(float(margin), float(baseline), size, width, height, color, 0.5f));
    s.runSlots.push_back(slot);
    s.runSizes.push_back(size);
    const double limit = (width - 2 * margin) / size;
    double x = 0;
    while (s.characters.size() < n) {
      const gpu::GpuCharacter& c = corpus.characters[k % m];
      if (x + advance[k % m] > limit && x > 0) break;
      s.characters.push_back({{float(x), c.pen.y}, c.glyph, line});
      s.emptyCharacters += emptyGlyph[k % m];
      x += advance[k % m];
      k++;
    }
    line++;
  }
  return s;
}

// A HUD over a town of labels: 10,000 world labels of 10 characters on a 100 x 100 grid (1 m
// apart, 1 m above the ground, facing the camera's +z side, 0.25 m per em, depth from the
// transform) seen in perspective from 8 m up and 60 m back, then 20 HUD lines of 16 px on top.
Scene buildLabelScene(const Corpus& corpus, uint32_t width, uint32_t height, const std::vector<uint8_t>& emptyGlyph) {
  Scene s;
  const glm::mat4 proj = perspectiveVulkan(glm::radians(60.0f), float(width) / float(height), 0.1f, 200.0f);
  const glm::mat4 view = glm::lookAt(glm::vec3(0, 8, 60), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
  const size_t m = corpus.characters.size();
  for (uint32_t i = 0; i < 10000; ++i) {
    const glm::vec3 at(float(i % 100) - 50.0f, 1.0f, float(i / 100) - 50.0f);
    const glm::mat4 t = proj * view * glm::translate(glm::mat4(1.0f), at) *
                        glm::scale(glm::mat4(1.0f), glm::vec3(0.25f));
    gpu::GpuRun run{};
    std::memcpy(run.transform.m, &t[0][0], sizeof(run.transform.m));
    run.color = {0.9f, 0.9f, 0.2f, 1.0f};
    run.clip = {1, 1, 0, 0};
    run.flags = MT_RUN_WORLD | MT_RUN_DEPTH_FROM_TRANSFORM;
    const size_t first = (size_t(i) * 7) % (m - 10);
    const float x0 = corpus.characters[first].pen.x;
    for (size_t k = first; k < first + 10; ++k) {
      const gpu::GpuCharacter& c = corpus.characters[k];
      s.characters.push_back({{c.pen.x - x0, c.pen.y}, c.glyph, uint32_t(s.runs.size())});
      s.emptyCharacters += emptyGlyph[k];
    }
    s.runs.push_back(run);
    s.runSlots.push_back(0);
    s.runSizes.push_back(0);
  }
  // The HUD on top of everything: depth slice 0 (strict LESS against the labels' depths).
  Scene hud = buildScene(corpus, UINT64_MAX, {16.0f}, width, height, emptyGlyph, false, 20);
  const uint32_t base = uint32_t(s.runs.size());
  for (gpu::GpuRun& r : hud.runs) r.depth = 0.0f;
  for (gpu::GpuCharacter c : hud.characters) {
    c.run += base;
    s.characters.push_back(c);
  }
  s.runs.insert(s.runs.end(), hud.runs.begin(), hud.runs.end());
  s.runSlots.insert(s.runSlots.end(), hud.runSlots.begin(), hud.runSlots.end());
  s.runSizes.insert(s.runSizes.end(), hud.runSizes.begin(), hud.runSizes.end());
  s.emptyCharacters += hud.emptyCharacters;
  return s;
}

// --colors character: every character in a run of its own, its line's run with a colour of its
// own (what the text system makes of a Text whose every character is a colour span).
void colorEveryCharacter(Scene& s) {
  std::vector<gpu::GpuRun> runs;
  std::vector<uint32_t> slots;
  std::vector<float> sizes;
  runs.reserve(s.characters.size());
  for (size_t i = 0; i < s.characters.size(); ++i) {
    gpu::GpuCharacter& c = s.characters[i];
    gpu::GpuRun r = s.runs[c.run];
    const float k = float(i % 7) / 7.0f;
    r.color = {k, 1.0f - k, 0.5f * k, 1.0f};
    slots.push_back(s.runSlots[c.run]);
    sizes.push_back(s.runSizes[c.run]);
    c.run = uint32_t(runs.size());
    runs.push_back(r);
  }
  s.runs = std::move(runs);
  s.runSlots = std::move(slots);
  s.runSizes = std::move(sizes);
}

// --darken: every HUD run's characters moved to the darkened slot of its size (built on first
// use, as the text system does per font and whole pixel size; sizes the curve leaves plain and
// world labels keep the plain glyphs). `bases` holds the darkened slots made so far, as (ppem,
// the slot's global glyph base).
void darkenScene(Scene& s, GlyphTables& tables, const FontSlot& plain, const std::vector<uint32_t>& glyphIds,
                 std::vector<std::pair<uint32_t, uint32_t>>& bases) {
  const double stem = fontStemWidth(plain.font).units;
  std::vector<uint32_t> runShift(s.runs.size(), 0);
  for (size_t r = 0; r < s.runs.size(); ++r) {
    const uint32_t ppem = s.runSizes[r] > 0 ? darkeningPpem(s.runSizes[r], stem, plain.font.unitsPerEm) : 0;
    if (ppem == 0) continue;
    auto it = std::find_if(bases.begin(), bases.end(), [&](const auto& b) { return b.first == ppem; });
    if (it == bases.end()) {
      FontSlot dark = addDarkenedFont(tables, plain, stem, ppem);
      std::vector<GlyphBuildError> errors;
      buildGlyphs(tables, dark, glyphIds, &errors);
      for (const GlyphBuildError& e : errors)
        std::fprintf(stderr, "meshtext-bench: %s (darkened, drawn as .notdef)\n", e.message.c_str());
      it = bases.insert(bases.end(), {ppem, dark.base});
    }
    runShift[r] = it->second - plain.base;
  }
  for (gpu::GpuCharacter& c : s.characters) c.glyph += runShift[c.run];
}

nlohmann::json toJson(const Stats& s) {
  return {{"median", s.median}, {"p10", s.p10}, {"p90", s.p90}, {"min", s.min}, {"max", s.max}};
}

struct Result {
  char path;
  uint64_t n = 0;
  bool skipped = false;
  std::string note;
  Stats gpu, pass, cpu, build, record, submit, wall;  // pass: clear + draw + MSAA resolve, GPU
  double frameMs = 0;                                 // max(median CPU, median GPU): the pipelined frame time
  uint32_t draws = 0;                                 // draw calls recorded per frame
  uint32_t frames = 0;                                // frames measured (after warm-up)
  bool perCharacterColor = false;                     // --colors: every character a run of its own
  double measuredMs = 0;                              // the time they took, from the end of the warm-up
  VkDeviceSize glyphBytes = 0;
};

// (e)'s name: "text-" and the renderer the text pipeline resolved (main sets it).
std::string g_rendererPath = "text";

const char* pathName(char p) {
  switch (p) {
    case 'a': return "mesh";
    case 'b': return "baseline";
    case 'c': return "indirect";
    case 'e': return g_rendererPath.c_str();
    default: return "atlas";
  }
}

double msSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

// Path (a) into `views` views side by side (split screen): the characters go up once, each
// view gets a run table of its own (here the same runs: the text system places them per view
// on the CPU, text_system.h "Several views") and one draw in its tile of the target. Returns
// the draws recorded.
uint32_t recordMeshViews(const Context& ctx, Frame& frame, const TextPipeline& mesh, const GpuGlyphTables& tables,
                         std::span<const gpu::GpuCharacter> characters, std::span<const gpu::GpuRun> runs,
                         uint32_t views, uint32_t width, uint32_t height) {
  if (views == 1) return recordText(ctx, frame, mesh, tables, characters, runs, width, height).characters ? 1 : 0;
  if (characters.empty()) return 0;
  const UploadSlice chars = allocateUpload(ctx, frame.upload, characters.size_bytes(), 16);
  std::memcpy(chars.data, characters.data(), characters.size_bytes());
  const uint32_t tile = width / views;
  uint32_t draws = 0;
  for (uint32_t v = 0; v < views; ++v) {
    const UploadSlice r = allocateUpload(ctx, frame.upload, std::max<size_t>(runs.size_bytes(), 16), 16);
    std::memcpy(r.data, runs.data(), runs.size_bytes());
    const VkViewport viewport{float(v * tile), 0, float(tile), float(height), 0, 1};
    ctx.vk.CmdSetViewport(frame.cmd, 0, 1, &viewport);
    draws += recordTextMeshDraw(ctx, frame.cmd, mesh, tables, chars.address, uint32_t(characters.size()), r.address,
                                runs.size(), tile, height)
                     .characters
                 ? 1
                 : 0;
  }
  setViewportScissor(ctx, frame.cmd, width, height);
  return draws;
}

// Path (e)'s frame before the rendering pass: the characters and runs put in the frame's
// memory (CPU time: buildMs) and, with Renderer::Indirect, the culling pass (GPU region "cull").
struct RendererFrame {
  TextFrameData data;
  double buildMs = 0;
};
RendererFrame prepareRendererFrame(const Context& ctx, Frame& frame, const TextPipeline& pipeline,
                                   const GpuGlyphTables& tables, const Scene& scene, uint32_t width, uint32_t height) {
  RendererFrame out;
  const auto t0 = std::chrono::steady_clock::now();
  const uint32_t region = beginGpuRegion(ctx, frame, "cull");
  out.data = prepareTextFrame(ctx, frame.cmd, FrameUpload{&frame.upload}, pipeline, tables, scene.characters,
                              scene.runs, width, height);
  endGpuRegion(ctx, frame, region);
  out.buildMs = msSince(t0);
  return out;
}

// The text's GPU time of a frame: every region but region 0 (the whole pass): the draw, and
// the culling pass where the frame had one.
double drawGpuMs(const std::vector<GpuRegionTime>& times) {
  double ms = 0;
  for (size_t i = 1; i < times.size(); ++i) ms += times[i].ms;
  return ms;
}

// The text system's anti-aliasing for --aa (--effects, --gradients): auto leaves it to
// defaultAntiAliasing.
AntiAliasing systemAntiAliasing(const std::string& aa) {
  return aa == "analytic"  ? AntiAliasing::Analytic
         : aa == "mask"    ? AntiAliasing::SampleMask
         : aa == "shading" ? AntiAliasing::SampleShading
                           : AntiAliasing::Auto;
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse(argc, argv);

  Expected<Font> font = loadFont(args.font);
  if (!font) {
    std::fprintf(stderr, "meshtext-bench: %s\n", font.error().c_str());
    return 1;
  }
  Expected<ShapingFont> shaping = createShapingFont(fontBytes(*font), 0, args.font);
  if (!shaping) {
    std::fprintf(stderr, "meshtext-bench: %s\n", shaping.error().c_str());
    return 1;
  }
  ContextOptions co;
  co.validation = args.validation;
  auto ctxResult = createContext(co);
  if (!ctxResult) {
    std::fprintf(stderr, "meshtext-bench: %s\n", ctxResult.error().c_str());
    return 1;
  }
  Context& ctx = **ctxResult;
  if (!ctx.features.timestamps) {
    std::fprintf(stderr, "meshtext-bench: %s has no timestamp queries on its graphics queue\n",
                 ctx.properties.deviceName);
    return 1;
  }
  if (args.gradientIcons > 0) {
    GradientBenchOptions go;
    go.font = args.font, go.characters = args.n.at(0), go.icons = args.gradientIcons, go.sizePx = args.sizes.at(0);
    go.width = args.width, go.height = args.height, go.msaa = args.msaa, go.frames = args.frames;
    go.warmup = args.warmup;
    go.antiAliasing = systemAntiAliasing(args.aa);
    const int code = gradientBench(ctx, go);
    const bool messages = ctx.validation && ctx.validation->count > 0;
    destroyShapingFont(*shaping);
    destroyContext(ctx);
    return code ? code : messages ? 1 : 0;
  }
  if (args.colr) {
    const ColrBenchOptions co{{args.effects, args.n, args.font, args.sizes.at(0), args.width, args.height, args.msaa,
                               args.frames, args.warmup, systemAntiAliasing(args.aa)},
                              args.json,
                              args.command};
    const int code = colrBench(ctx, co);
    const bool messages = ctx.validation && ctx.validation->count > 0;
    destroyShapingFont(*shaping);
    destroyContext(ctx);
    return code ? code : messages ? 1 : 0;
  }
  if (!args.effects.empty()) {
    const EffectsBenchOptions eo{args.effects, args.n,    args.font,   args.sizes.at(0), args.width,
                                 args.height,  args.msaa, args.frames, args.warmup,      systemAntiAliasing(args.aa),
                                 args.blurGrid};
    const int code = effectsBench(ctx, eo);
    const bool messages = ctx.validation && ctx.validation->count > 0;
    destroyShapingFont(*shaping);
    destroyContext(ctx);
    return code ? code : messages ? 1 : 0;
  }

  // Glyphs: the corpus's, built once for every path (setup, not timed).
  GlyphTables tables;
  tables.cellGrids = args.cells;  // (a) --cells reads them
  FontSlot slot = addFont(tables, *font);
  Corpus corpus;
  const LayoutFont chain[1] = {{&*shaping}};
  TextLayout layout;
  layoutParagraphs(chain, kCorpus, {}, layout);
  appendLayoutCharacters(layout, {&slot.base, 1}, 0, corpus.characters);
  for (const GlyphPlacement& g : layout.glyphs) corpus.glyphIds.push_back(g.glyphId);
  std::vector<GlyphBuildError> errors;
  buildGlyphs(tables, slot, corpus.glyphIds, &errors);
  for (const GlyphBuildError& e : errors)
    std::fprintf(stderr, "meshtext-bench: %s (drawn as .notdef)\n", e.message.c_str());
  const float invUnitsPerEm = 1.0f / float(font->unitsPerEm);
  BaselineTables baselineTables;
  IndirectTables indirectTables;
  baselineTables.glyphs.resize(slot.base + font->glyphCount);
  indirectTables.glyphs.resize(slot.base + font->glyphCount);
  std::vector<uint32_t> distinct = corpus.glyphIds;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  std::vector<uint8_t> emptyById(font->glyphCount, 1);
  for (uint32_t id : distinct) {
    Expected<GlyphOutline> o = loadGlyphOutline(slot.font, id);
    Expected<GlyphMesh> mesh = o ? buildGlyphMesh(o->outline, slot.options) : Expected<GlyphMesh>(Error{o.error()});
    if (!mesh) continue;  // reported by buildGlyphs
    emptyById[id] = mesh->triangles.empty();
    setBaselineGlyph(baselineTables, slot.base + id, *mesh, invUnitsPerEm);
    const Status st = setIndirectGlyph(indirectTables, slot.base + id, *mesh, invUnitsPerEm);
    if (!st) std::fprintf(stderr, "meshtext-bench: %s\n", st.error().c_str());
  }
  std::vector<uint8_t> emptyGlyph(corpus.glyphIds.size());
  for (size_t i = 0; i < emptyGlyph.size(); ++i) emptyGlyph[i] = emptyById[corpus.glyphIds[i]];

  RenderTargetDesc rd{args.width, args.height, VkSampleCountFlagBits(args.msaa),
                      args.compositing == Compositing::Srgb ? VK_FORMAT_R8G8B8A8_UNORM : VK_FORMAT_R8G8B8A8_SRGB};
  auto target = createRenderTarget(ctx, rd);
  if (!target) {
    std::fprintf(stderr, "meshtext-bench: %s\n", target.error().c_str());
    return 1;
  }
  TextPipelineDesc pd;
  pd.colorFormat = rd.colorFormat;
  pd.depthFormat = rd.depthFormat;
  pd.samples = rd.samples;
  pd.path = BarycentricPath::Emulated;  // (b)-(d) have their own u,v attributes
  pd.compositing = args.compositing;
  // (a), (b) and (c) run the same per-sample test in the same anti-aliasing mode, the faster
  // one on this device unless --aa says otherwise (docs/DESIGN.md §1 asks to measure both; a
  // baseline in the slower mode would be a weakened baseline). (d) shades once per pixel.
  pd.antiAliasing = args.aa == "auto"   ? defaultMsaaAntiAliasing(ctx)
                    : args.aa == "mask" ? AntiAliasing::SampleMask
                                        : AntiAliasing::SampleShading;
  const bool sampleMask = pd.antiAliasing == AntiAliasing::SampleMask;

  GpuGlyphTables gpuTables;
  syncGlyphTables(ctx, gpuTables, tables);
  TextPipeline mesh;
  VertexBaseline baseline;
  IndirectRenderer indirect;
  GlyphAtlas atlas;
  std::string setupError;
  TextPipeline chosen;  // (e)
  bool meshBarycentrics = false;
  TextPipelineDesc meshDesc = pd;
  meshDesc.packGlyphlets = args.pack;
  meshDesc.analyticCellGrid = args.cells;
  meshDesc.renderer = Renderer::Mesh;
  if (args.aa == "analytic") meshDesc.antiAliasing = AntiAliasing::Analytic;
  // Both barycentric paths give the same image (tests/test_text_quality.cpp); auto takes the
  // extension where the device offers it, as the text system and meshtext-render do.
  if (args.barycentrics == "on" && !ctx.features.barycentrics) {
    std::fprintf(stderr, "meshtext-bench: --barycentrics on: %s has no VK_KHR_fragment_shader_barycentric\n",
                 ctx.properties.deviceName);
    return 1;
  }
  meshDesc.path = args.barycentrics == "off" ? BarycentricPath::Emulated : defaultBarycentricPath(ctx);
  meshBarycentrics = meshDesc.path == BarycentricPath::Extension;
  if (args.paths.find('a') != std::string::npos) {
    auto p = createTextPipeline(ctx, meshDesc);
    if (p) mesh = *p;
    else setupError = p.error();
  }
  if (args.paths.find('e') != std::string::npos) {
    TextPipelineDesc chosenDesc = meshDesc;
    chosenDesc.renderer = args.renderer;
    auto p = createTextPipeline(ctx, chosenDesc);
    if (p) chosen = *p;
    else setupError = p.error();
    g_rendererPath = std::string("text-") + rendererName(chosen.desc.renderer);
  }
  if (args.paths.find('b') != std::string::npos) {
    auto p = createVertexBaseline(ctx, pd, baselineTables);
    if (p) baseline = *p;
    else setupError = p.error();
  }
  if (args.paths.find('c') != std::string::npos) {
    auto p = createIndirectRenderer(ctx, pd, indirectTables);
    if (p) indirect = *p;
    else setupError = p.error();
  }
  if (args.paths.find('d') != std::string::npos) {
    AtlasOptions ao;
    ao.hinting = args.hinting;
    auto p = createGlyphAtlas(ctx, pd, *font, slot.base, distinct, args.sizes, ao);
    if (p) atlas = std::move(*p);
    else setupError = p.error();
  }
  if (!setupError.empty()) {
    std::fprintf(stderr, "meshtext-bench: %s\n", setupError.c_str());
    return 1;
  }

  const char* meshAa = args.aa == "analytic" ? "analytic" : sampleMask ? "sample mask" : "sample shading";
  const VkDeviceSize targetBytes = target->color.bytes + target->resolve.bytes + target->depth.bytes;
  std::printf("meshtext-bench on %s (%s), %ux%u, MSAA %ux (target %.1f MiB), scene %s, >= %u frames and >= %.0f ms "
              "(at most %u frames) after %u warm-up, 2 in flight, (a) AA %s, (b)-(c) AA %s, (a) (u,v) from %s, "
              "glyphlets %s%s%s\n",
              ctx.properties.deviceName, ctx.driverName.c_str(), args.width, args.height, args.msaa,
              double(targetBytes) / (1 << 20), args.scene.c_str(), args.frames, args.minMs, kMaxFrames, args.warmup,
              meshAa, sampleMask ? "sample mask" : "sample shading",
              meshBarycentrics ? "VK_KHR_fragment_shader_barycentric" : "the per-primitive matrix",
              args.pack ? "packed" : "one per mesh workgroup", args.darken ? ", (a) stem darkening" : "",
              args.cells ? ", (a) cell grid" : "");
  if (args.paths.find('e') != std::string::npos)
    std::printf("(e) the text pipeline, --renderer %s: %s%s\n", rendererName(args.renderer),
                rendererName(chosen.desc.renderer),
                chosen.desc.renderer == Renderer::Indirect
                    ? (chosen.drawIndirectCount ? " (culling pass, vkCmdDrawIndirectCount)"
                                                : " (culling pass, vkCmdDrawIndirect of the full list)")
                    : "");
  if (args.paths.find('d') != std::string::npos)
    std::printf("atlas: %u bitmaps (%zu glyphs x %zu sizes), %ux%u R8 texels, %s\n", atlas.bitmaps, distinct.size(),
                args.sizes.size(), atlas.width, atlas.height, args.hinting ? "hinted" : "unhinted");

  std::vector<Result> results;
  const uint32_t ringSize = 2;
  // page and labels are one fixed scene each; N is what they hold.
  std::vector<uint64_t> ns = args.n;
  Scene fixedScene;
  if (args.scene == "page")
    fixedScene = buildScene(corpus, UINT64_MAX, {args.sizes[0]}, args.width, args.height, emptyGlyph, false);
  if (args.scene == "labels") fixedScene = buildLabelScene(corpus, args.width, args.height, emptyGlyph);
  if (args.scene != "wrap") ns = {fixedScene.characters.size()};
  std::vector<std::pair<uint32_t, uint32_t>> darkBases;  // --darken: (ppem, slot base)
  std::vector<std::pair<bool, uint64_t>> measure;        // (--colors: a colour per character, N)
  for (bool perCharacter : {false, true})
    if (args.colors == "both" || perCharacter == (args.colors == "character"))
      for (uint64_t n : ns) measure.push_back({perCharacter, n});
  for (auto [perCharacter, n] : measure) {
    Scene scene = args.scene == "wrap" ? buildScene(corpus, n, args.sizes, args.width, args.height, emptyGlyph)
                                       : fixedScene;
    if (perCharacter) colorEveryCharacter(scene);
    if (args.darken) {
      darkenScene(scene, tables, slot, distinct, darkBases);
      syncGlyphTables(ctx, gpuTables, tables);
      std::fprintf(stderr, "[a %llu] stem darkening: %zu darkened sizes\n", (unsigned long long)n, darkBases.size());
    }
    if (args.paths.find('a') != std::string::npos) {
      // What (a) launches (nothing is culled: the scene lies in the canvas).
      const std::vector<uint8_t> drawn = expectedDrawn(tables, scene.characters, scene.runs, args.width, args.height);
      std::fprintf(stderr, "[a %llu] glyphlets %llu, mesh workgroups %llu, triangles %llu\n", (unsigned long long)n,
                   (unsigned long long)expectedGlyphlets(tables, scene.characters),
                   (unsigned long long)expectedMeshWorkgroups(tables, scene.characters, args.pack, drawn),
                   (unsigned long long)expectedTriangles(tables, scene.characters, drawn));
      if (args.aa == "analytic") printCensus(tables, scene, args, n);
    }
    for (char p : args.paths) {
      Result r;
      r.path = p;
      r.n = n;
      r.perCharacterColor = perCharacter;
      if (p == 'b' && n > args.bMaxN) {
        r.skipped = true;
        r.note = "skipped: N > --b-max-n " + std::to_string(args.bMaxN) + " (up to " + std::to_string(3 * n) +
                 " draws)";
        results.push_back(r);
        std::fprintf(stderr, "[%c %llu] %s\n", p, (unsigned long long)n, r.note.c_str());
        continue;
      }
      FrameRing ring = createFrameRing(ctx, ringSize);
      std::vector<double> gpu, pass, cpu, build, record, submit, wall;
      std::vector<uint32_t> slotFrame(ringSize, UINT32_MAX);
      auto last = std::chrono::steady_clock::now(), measuring = last;
      for (uint32_t f = 0;; ++f) {
        if (f == args.warmup) measuring = std::chrono::steady_clock::now();
        if (f >= args.warmup + args.frames) {
          const double spent = msSince(measuring);
          if (spent >= args.minMs || f >= args.warmup + kMaxFrames) {
            r.measuredMs = spent;
            break;
          }
        }
        gpu.push_back(-1);
        pass.push_back(-1);
        const uint32_t slotIndex = ring.current;
        Frame& frame = beginFrame(ctx, ring);
        // Frame interval in the steady state: beginFrame waits for the slot's previous
        // submission, so this is max(CPU, GPU) when pipelined.
        const auto now = std::chrono::steady_clock::now();
        if (f > args.warmup) wall.push_back(std::chrono::duration<double, std::milli>(now - last).count());
        last = now;
        if (slotFrame[slotIndex] != UINT32_MAX && frame.lastGpuTimes.size() >= 2) {
          pass[slotFrame[slotIndex]] = frame.lastGpuTimes[0].ms;
          gpu[slotFrame[slotIndex]] = drawGpuMs(frame.lastGpuTimes);
        }
        slotFrame[slotIndex] = f;
        const auto t0 = std::chrono::steady_clock::now();
        // Region 0: the whole pass (clear, the draw, the MSAA resolve); region 1: the draw.
        const uint32_t passRegion = beginGpuRegion(ctx, frame, "pass");
        // (e), Renderer::Indirect: the characters and runs up, the culling pass (region 2) before
        // the rendering pass; its time is added to the draw's.
        RendererFrame chosenFrame;
        if (p == 'e') chosenFrame = prepareRendererFrame(ctx, frame, chosen, gpuTables, scene, args.width, args.height);
        beginRendering(ctx, frame.cmd, *target, ClearValues{});
        const uint32_t region = beginGpuRegion(ctx, frame, pathName(p));
        double b = 0;
        uint32_t draws = 0;
        const auto tb = std::chrono::steady_clock::now();
        switch (p) {
          case 'a':
            // Building = copying characters and runs into the arena; the same call records
            // its three commands (bind, push, draw), well under a microsecond.
            draws = recordMeshViews(ctx, frame, mesh, gpuTables, scene.characters, scene.runs, args.views, args.width,
                                    args.height);
            b = msSince(tb);
            break;
          case 'b':
            // Nothing to build: every character is push constants + draws, all recording.
            draws = recordVertexBaseline(ctx, frame.cmd, baseline, scene.characters, scene.runs);
            break;
          case 'e':
            draws =
                recordTextFrame(ctx, frame.cmd, chosen, gpuTables, chosenFrame.data, args.width, args.height).characters
                    ? 1
                    : 0;
            b = chosenFrame.buildMs;
            break;
          case 'c': {
            const IndirectFrame fr = buildIndirectFrame(ctx, frame, indirect, scene.characters, scene.runs);
            b = msSince(tb);
            draws = recordIndirect(ctx, frame.cmd, indirect, fr);
            break;
          }
          default: {
            const AtlasFrame fr = buildAtlasFrame(ctx, frame, atlas, scene.characters, scene.runs, scene.runSlots);
            b = msSince(tb);
            draws = recordAtlas(ctx, frame.cmd, atlas, fr);
          }
        }
        endGpuRegion(ctx, frame, region);
        endRendering(ctx, frame.cmd, *target);
        endGpuRegion(ctx, frame, passRegion);
        const double beforeSubmit = msSince(t0);
        submitFrame(ctx, ring, frame);
        build.push_back(b);
        record.push_back(beforeSubmit - b);  // the path's commands + begin/end rendering + timestamps
        submit.push_back(frame.cpuSubmitMs);
        cpu.push_back(beforeSubmit + frame.cpuSubmitMs);
        r.draws = draws;
      }
      waitFrames(ctx, ring);
      for (uint32_t s = 0; s < ringSize; ++s)
        if (slotFrame[s] != UINT32_MAX && ring.frames[s].lastGpuTimes.size() >= 2) {
          pass[slotFrame[s]] = ring.frames[s].lastGpuTimes[0].ms;
          gpu[slotFrame[s]] = drawGpuMs(ring.frames[s].lastGpuTimes);
        }
      destroyFrameRing(ctx, ring);
      auto measured = [&](const std::vector<double>& v) {
        std::vector<double> out;
        for (size_t f = args.warmup; f < v.size(); ++f)
          if (v[f] >= 0) out.push_back(v[f]);
        return out;
      };
      r.frames = uint32_t(cpu.size() - std::min<size_t>(cpu.size(), args.warmup));
      r.gpu = stats(measured(gpu));
      r.pass = stats(measured(pass));
      r.cpu = stats(measured(cpu));
      r.build = stats(measured(build));
      r.record = stats(measured(record));
      r.submit = stats(measured(submit));
      r.wall = stats(wall);
      r.frameMs = std::max(r.cpu.median, r.gpu.median);
      r.glyphBytes = p == 'a' || p == 'e' ? gpuTables.bytes()
                     : p == 'b'           ? baseline.vertices.size + baseline.indices.size
                     : p == 'c'           ? indirect.bytes()
                                          : atlas.bytes();
      results.push_back(r);
      std::fprintf(stderr, "[%c %llu] gpu %.3f ms, cpu %.3f ms, %u frames measured\n", p, (unsigned long long)n,
                   r.gpu.median, r.cpu.median, r.frames);
      if (p == 'a' && args.views > 1)
        std::printf("[views] (a) N=%llu views=%u: gpu %.3f ms (%.3f per view), build %.3f ms (%.3f per view), "
                    "draws %u\n",
                    (unsigned long long)n, args.views, r.gpu.median, r.gpu.median / args.views, r.build.median,
                    r.build.median / args.views, r.draws);
    }
  }

  const bool validationFailed = ctx.validation && ctx.validation->count > 0;

  // Table and JSON.
  auto find = [&](char p, uint64_t n, bool perCharacter) -> const Result* {
    for (const Result& r : results)
      if (r.path == p && r.n == n && !r.skipped && r.perCharacterColor == perCharacter) return &r;
    return nullptr;
  };
  std::printf("\n%-12s %9s %10s %19s %10s %10s %9s %9s %10s %6s %10s %8s %8s\n", "path", "N", "gpu ms", "gpu p10..p90",
              "pass ms", "cpu ms", "build ms", "ns/char", "frame ms", "draws", "glyph KiB", "gpu a/x", "frame a/x");
  nlohmann::json jr = nlohmann::json::array();
  for (const Result& r : results) {
    nlohmann::json j{{"path", std::string(1, r.path)}, {"name", pathName(r.path)}, {"n", r.n}, {"skipped", r.skipped}};
    if (r.skipped) {
      j["note"] = r.note;
      jr.push_back(j);
      std::printf("(%c) %-8s %9llu   %s\n", r.path, pathName(r.path), (unsigned long long)r.n, r.note.c_str());
      continue;
    }
    const Result* a = find('a', r.n, r.perCharacterColor);
    // Speed-up of (a) over this path: this path's time / (a)'s (> 1: the mesh path is faster).
    const double gpuRatio = a && a->gpu.median > 0 ? r.gpu.median / a->gpu.median : 0;
    const double frameRatio = a && a->frameMs > 0 ? r.frameMs / a->frameMs : 0;
    const double nsPerChar = r.build.median * 1e6 / double(r.n);
    char range[64];
    std::snprintf(range, sizeof(range), "%.3f..%.3f", r.gpu.p10, r.gpu.p90);
    const std::string name = std::string(pathName(r.path)) + (r.perCharacterColor ? "*" : "");
    std::printf("(%c) %-8s %9llu %10.3f %19s %10.3f %10.3f %9.3f %9.2f %10.3f %6u %10.1f %8.2f %8.2f\n", r.path,
                name.c_str(), (unsigned long long)r.n, r.gpu.median, range, r.pass.median, r.cpu.median, r.build.median,
                nsPerChar, r.frameMs, r.draws, r.glyphBytes / 1024.0, gpuRatio, frameRatio);
    j["gpu_ms"] = toJson(r.gpu);
    j["pass_gpu_ms"] = toJson(r.pass);
    j["cpu_ms"] = toJson(r.cpu);
    j["build_ms"] = toJson(r.build);
    j["record_ms"] = toJson(r.record);
    j["submit_ms"] = toJson(r.submit);
    j["wall_frame_ms"] = toJson(r.wall);
    j["build_ns_per_char"] = nsPerChar;
    j["frame_ms"] = r.frameMs;
    j["draws_per_frame"] = r.draws;
    if (r.path == 'a') j["views"] = args.views;
    j["frames_measured"] = r.frames;
    j["measured_ms"] = r.measuredMs;
    j["glyph_bytes"] = r.glyphBytes;
    j["gpu_ratio_to_a"] = gpuRatio;
    j["frame_ratio_to_a"] = frameRatio;
    j["per_character_color"] = r.perCharacterColor;
    jr.push_back(j);
  }
  // --colors both: what a colour of its own per character costs over one colour per line.
  for (const Result& r : results) {
    const Result* line = r.perCharacterColor ? find(r.path, r.n, false) : nullptr;
    if (!line || r.skipped || line->gpu.median <= 0) continue;
    std::printf("[colors] (%c) N=%llu: per-character colour / one colour per line: "
                "gpu %.3f / %.3f ms = %.2fx, frame %.3f / %.3f ms = %.2fx\n",
                r.path, (unsigned long long)r.n, r.gpu.median, line->gpu.median, r.gpu.median / line->gpu.median,
                r.frameMs, line->frameMs, r.frameMs / line->frameMs);
  }
  std::printf("gpu a/x, frame a/x: this path's time over (a)'s (> 1: the mesh path is faster). frame ms = "
              "max(median cpu, median gpu); pass ms: GPU time of the whole pass (clear, draw, MSAA resolve); N counts "
              "spaces too (no geometry on any path).%s\n",
              args.colors == "line" ? "" : " *: every character a run and a colour of its own (--colors).");

  if (!args.json.empty()) {
    const std::time_t now = std::time(nullptr);
    char date[32];
    std::strftime(date, sizeof(date), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    nlohmann::json j{{"tool", "meshtext-bench"},
                     {"command", args.command},
                     {"date", date},
                     {"device", ctx.properties.deviceName},
                     {"driver", ctx.driverName},
                     {"width", args.width},
                     {"height", args.height},
                     {"msaa", args.msaa},
                     {"darken", args.darken},
                     {"frames", args.frames},
                     {"min_measured_ms", args.minMs},
                     {"warmup", args.warmup},
                     {"frames_in_flight", ringSize},
                     {"anti_aliasing", sampleMask ? "mask" : "shading"},  // (b), (c); and (a) unless analytic
                     {"mesh_anti_aliasing", meshAa},
                     {"scene", args.scene},
                     {"target_bytes", targetBytes},
                     {"mesh_pack_glyphlets", args.pack},
                     {"mesh_cell_grid", args.cells},
                     {"mesh_barycentrics", meshBarycentrics ? "extension" : "emulated"},
                     {"font", args.font},
                     {"sizes_px", args.sizes},
                     {"atlas",
                      {{"hinting", args.hinting},
                       {"width", atlas.width},
                       {"height", atlas.height},
                       {"bitmaps", atlas.bitmaps},
                       {"texture_bytes", atlas.texture.image.bytes}}},
                     {"validation_messages", ctx.validation ? ctx.validation->count : 0},
                     {"results", jr}};
    std::ofstream out(args.json);
    out << j.dump(2) << "\n";
    if (!out) {
      std::fprintf(stderr, "meshtext-bench: cannot write %s\n", args.json.c_str());
      return 1;
    }
  }
  if (!args.chart.empty()) {
    const std::array<uint8_t, 3> colors[5] = {
        {220, 40, 40}, {90, 90, 90}, {30, 90, 220}, {40, 160, 60}, {200, 120, 20}};
    std::vector<bench::Series> series;
    for (char p : args.paths) {
      bench::Series frame{std::string("(") + p + ") " + pathName(p) + " frame", colors[p - 'a'], false, {}, {}};
      bench::Series cpu{std::string("(") + p + ") " + pathName(p) + " cpu", colors[p - 'a'], true, {}, {}};
      for (uint64_t n : ns)
        if (const Result* r = find(p, n, args.colors == "character")) {
          frame.x.push_back(double(n)), frame.y.push_back(r->frameMs);
          cpu.x.push_back(double(n)), cpu.y.push_back(r->cpu.median);
        }
      series.push_back(frame);
      series.push_back(cpu);
    }
    const std::string title = std::string("MESHTEXT-BENCH: ") + ctx.properties.deviceName + ", " +
                              std::to_string(args.width) + "X" + std::to_string(args.height) + " MSAA " +
                              std::to_string(args.msaa) + "X";
    const Status st = writePng(args.chart, bench::drawChart(title, "CHARACTERS PER FRAME (N)",
                                                            "MS: FRAME = MAX(CPU, GPU), DASHED = CPU", series));
    if (!st) {
      std::fprintf(stderr, "meshtext-bench: %s\n", st.error().c_str());
      return 1;
    }
  }

  destroyGlyphAtlas(ctx, atlas);
  destroyIndirectRenderer(ctx, indirect);
  destroyVertexBaseline(ctx, baseline);
  destroyTextPipeline(ctx, mesh);
  destroyTextPipeline(ctx, chosen);
  destroyGpuGlyphTables(ctx, gpuTables);
  destroyRenderTarget(ctx, *target);
  destroyShapingFont(*shaping);
  destroyContext(ctx);
  if (validationFailed) {
    std::fprintf(stderr, "meshtext-bench: validation messages were reported\n");
    return 1;
  }
  return 0;
}
