// meshtext-render: shapes a string with HarfBuzz, builds its glyphs, draws it in one
// mesh-shader draw (or through the vertex pipeline in one indirect draw) and writes a PNG; and/or draws an SVG
// drawing in the same draw, under the text.
//
//   meshtext-render --font FILE [--face N] --size PX --text UTF8 [--width W --height H]
//                   [--msaa N] [--color RRGGBBAA] [--path mesh|vertex] [--renderer auto|mesh|indirect]
//                   [--aa auto|shading|mask|analytic]
//                   [--compositing srgb|linear] [--darken on|off] [--barycentrics auto|on|off] [--frames N] [--stats]
//                   [--compare-freetype] [--outline WIDTH_PX[:RRGGBBAA]] [--shadow DX,DY[,BLUR][:RRGGBBAA]]
//                   [--validation] -o out.png
//   meshtext-render --svg FILE [--width W --height H] [...] -o out.png
//   meshtext-render --help     (kUsage: every option, its value and default)
//
// --svg fits the drawing's viewport box (Drawing::viewBox) to the canvas (xMidYMid meet; the
// canvas is the SVG's own width x height unless --width/--height), white background;
// unsupported SVG features are listed on stderr and skipped; a malformed file exits 1 with
// "file:line: what".
//
// The pen starts at (16, 16 + ascender) px; '\n' breaks lines (line advance = ascender -
// descender + line gap); black on white unless --color; the canvas fits the text plus
// 16 px margins unless --width/--height are given. --compositing srgb (the default) blends in
// sRGB-encoded values on a UNORM target, as FreeType-based toolkits and librsvg do; linear
// blends in linear light on an sRGB target. Exit codes: 0 done, 1 a device or font error, 2 bad arguments, 3 invalid
// UTF-8 (the image is still written, with U+FFFD in place of the bad bytes).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "markup.h"
#include "meshtext/reference.h"
#include "meshtext/text.h"
#include "meshtext/vector.h"

using namespace meshtext;

namespace {

struct Args {
  std::string font, text, output, svg;
  uint32_t face = 0;
  double size = 0;
  uint32_t width = 0, height = 0;
  uint32_t msaa = 4;
  float color[4] = {0, 0, 0, 1};  // sRGB-encoded RGBA
  bool vertexPath = false;
  Renderer renderer = Renderer::Auto;  // --path mesh: the text pipeline's renderer
  std::string aa = "auto";             // auto | shading | mask | analytic
  Compositing compositing = Compositing::Srgb;
  bool darken = false;  // stem darkening (FreeType's CFF curve) at --size
  bool stats = false;
  bool validation = false;
  uint32_t frames = 1;                // > 1: render that many frames, --stats reports the median GPU time
  std::string barycentrics = "auto";  // auto | on | off
  bool compareFreetype = false;       // also FreeType's exact-area image, and the edge error
  bool markup = false;                // --text is markup (render/markup.cpp)
  // Text effects (meshtext/text_effects.h), drawn through the text system: pixels here, em there.
  float outlinePx = 0, outlineColor[4] = {1, 1, 1, 1};
  bool shadow = false;
  float shadowPx[2] = {0, 0}, shadowColor[4] = {0, 0, 0, 0.5f};
  float shadowBlurPx = 0;  // CSS text-shadow's blur radius (2 sigma)
};

// The whole help, once: --help prints it on stdout (exit 0), a bad argument on stderr under the
// problem (exit 2), so the two never disagree.
constexpr const char* kUsage =
    "usage: meshtext-render --font FILE [--face N] --size PX --text UTF8 [options] -o OUT.png\n"
    "       meshtext-render --svg FILE [--font FILE [--face N] --size PX --text UTF8] [options] -o OUT.png\n"
    "Shapes UTF8 with HarfBuzz and draws it in one draw of the text pipeline (--renderer; or one indirect draw of\n"
    "the vertex path),\n"
    "and/or an SVG drawing in the same draw under the text, on white, into a PNG.\n"
    "\n"
    "  --font FILE                 the text's font (TrueType, OpenType, collections); needs --size\n"
    "  --face N                    the face of a collection (default 0)\n"
    "  --size PX                   pixels per em, in (0, 4096]; required with --font\n"
    "  --text UTF8                 the string (default empty); '\\n' breaks lines; the pen starts at\n"
    "                              (16, 16 + ascender) px; invalid UTF-8 is drawn as U+FFFD and exits 3\n"
    "  --markup                    --text is markup (<color=#rrggbb[aa]>, <b>, <i>, <size=N|N%>, <u>, <s>,\n"
    "                              &lt; &gt; &amp;: meshtext/rich_text.h), drawn through the text system with --font\n"
    "                              as a family (a variable font's wght axis for <b>, ital or slnt for <i>); bad\n"
    "                              markup is listed with its byte offset, drawn as text, and exits 3; with\n"
    "                              --font, --size, --width/--height, --msaa, --color, --aa, --compositing, --stats,\n"
    "                              --outline, --shadow (drawn on every span)\n"
    "  --svg FILE                  an SVG drawing fitted to the canvas by its viewport (xMidYMid meet), drawn\n"
    "                              under the text; --path mesh only; unsupported features are listed and skipped\n"
    "  --width W --height H        the canvas in pixels, both or neither (default: the text plus 16 px margins,\n"
    "                              or with --svg the drawing's width x height)\n"
    "  --msaa N                    samples per pixel: 1, 2, 4 or 8, as the device offers (default 4)\n"
    "  --color RRGGBBAA            the text's colour, sRGB, hex (default 000000ff: black)\n"
    "  --path mesh|vertex          mesh: the text pipeline, one draw (--renderer); vertex: the benchmark's older\n"
    "                              indirect vertex-pipeline draw (default mesh)\n"
    "  --renderer auto|mesh|indirect\n"
    "                              --path mesh: mesh shaders, or the indirect renderer (a culling compute pass,\n"
    "                              one indirect draw); auto: indirect without mesh shaders or on CPU devices,\n"
    "                              else mesh (default auto; --stats prints the one taken)\n"
    "  --aa auto|shading|mask|analytic\n"
    "                              shading: per-sample invocations; mask: one per pixel writing gl_SampleMask;\n"
    "                              analytic: one quad per glyph, the exact area of each pixel (any --msaa, 1\n"
    "                              included); auto: analytic at --msaa 1, else mask on GPUs and shading on CPU\n"
    "                              devices (defaultAntiAliasing; --path vertex: mask or shading) (default auto)\n"
    "  --compositing srgb|linear   srgb: blend in sRGB-encoded values (UNORM target), as FreeType-based toolkits,\n"
    "                              browsers and librsvg do; linear: in linear light (sRGB target) (default srgb)\n"
    "  --darken on|off             stem darkening: glyphs emboldened by FreeType's CFF darkening amount for the\n"
    "                              font's stem width ('l') at --size, built per whole pixel size; meant for\n"
    "                              --compositing linear; --compare-freetype still compares with the plain\n"
    "                              outlines (default off)\n"
    "  --barycentrics auto|on|off  the mesh path's (u,v): on: VK_KHR_fragment_shader_barycentric (exit 1 where\n"
    "                              missing), off: the emulated per-primitive matrix; auto: the extension where\n"
    "                              offered (default auto)\n"
    "  --frames N                  render N frames, --stats gives the median times (default 1)\n"
    "  --stats                     print draws=D characters=C glyphlets=G gpu_ms=X cpu_record_ms=Y renderer=R\n"
    "                              on stdout (R: mesh, indirect or vertex); with --outline or --shadow\n"
    "                              draws=D runs=N characters=C glyphlets=G aa=A (A: the mode taken)\n"
    "  --compare-freetype          also render the text with FreeType (exact area, unhinted, the same glyph\n"
    "                              positions and colours) to OUT-freetype.png and print mae_edge=E p99=P max=M\n"
    "                              ink_ratio=R edge_pixels=N: this image against it on the edge pixels; the\n"
    "                              reference is composited in sRGB-encoded values (conventional compositing);\n"
    "                              --font only, not with --svg\n"
    "  --outline WIDTH_PX[:RRGGBBAA]\n"
    "                              an outline WIDTH_PX wide (every edge of the glyphs moved out by it, in steps\n"
    "                              of 1/256 em, at most 1/4 em) under the text, in the colour (default ffffffff)\n"
    "  --shadow DX,DY[,BLUR][:RRGGBBAA]\n"
    "                              a shadow of the text (and its outline) moved by DX, DY px (y down), under\n"
    "                              it, in the colour (default 00000080); BLUR: CSS text-shadow's blur radius\n"
    "                              in px, a Gaussian of standard deviation BLUR / 2, at most 64 (default 0,\n"
    "                              hard); soft in every --aa mode\n"
    "                              --outline and --shadow draw through the text system (one draw); --font\n"
    "                              only, --path mesh, not with --svg, --darken or --compare-freetype; with\n"
    "                              --markup too\n"
    "  --validation                the Vulkan validation layer on\n"
    "  -o OUT.png                  the PNG to write (required)\n"
    "  -h, --help                  print this help and exit\n"
    "The device: $MESHTEXT_DEVICE (part of a device name), else the first discrete GPU, else the first that fits.\n"
    "Exit codes: 0 done, 1 a device, font, SVG or PNG error, 2 bad arguments, 3 invalid UTF-8 (the image is\n"
    "still written).\n";

[[noreturn]] void usage(const std::string& problem) {
  std::fprintf(stderr, "meshtext-render: %s\n%s", problem.c_str(), kUsage);
  std::exit(2);
}

// RRGGBBAA in hex into an sRGB colour, or a usage error naming the flag.
void parseColor(const std::string& flag, const std::string& v, float out[4]) {
  if (v.size() != 8 || v.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos)
    usage(flag + " wants RRGGBBAA in hex, got '" + v + "'");
  for (int k = 0; k < 4; ++k) out[k] = float(std::stoul(v.substr(2 * k, 2), nullptr, 16)) / 255.0f;
}

// A finite number (the whole of `v`), or a usage error naming the flag.
float parseFloat(const std::string& flag, const std::string& v) {
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || *end || !std::isfinite(x)) usage(flag + " wants a number, got '" + v + "'");
  return float(x);
}

// VALUE[:RRGGBBAA]: the part before the colon, the colour after it (when given) into `color`.
std::string splitColor(const std::string& flag, const std::string& v, float color[4]) {
  const size_t colon = v.find(':');
  if (colon != std::string::npos) parseColor(flag, v.substr(colon + 1), color);
  return v.substr(0, colon);
}

void parseOutline(Args& a, const std::string& v) {
  a.outlinePx = parseFloat("--outline", splitColor("--outline", v, a.outlineColor));
  if (!(a.outlinePx > 0)) usage("--outline wants a width above 0 px, got '" + v + "'");
}

void parseShadow(Args& a, const std::string& v) {
  const std::string offset = splitColor("--shadow", v, a.shadowColor);
  const size_t comma = offset.find(',');
  if (comma == std::string::npos) usage("--shadow wants DX,DY[,BLUR][:RRGGBBAA], got '" + v + "'");
  const size_t blur = offset.find(',', comma + 1);
  if (blur != std::string::npos && offset.find(',', blur + 1) != std::string::npos)
    usage("--shadow wants DX,DY[,BLUR][:RRGGBBAA] (at most three numbers), got '" + v + "'");
  a.shadowPx[0] = parseFloat("--shadow", offset.substr(0, comma));
  a.shadowPx[1] = parseFloat("--shadow", offset.substr(comma + 1, blur - comma - 1));
  if (blur != std::string::npos) {
    a.shadowBlurPx = parseFloat("--shadow", offset.substr(blur + 1));
    if (!(a.shadowBlurPx >= 0 && a.shadowBlurPx <= kMaxShadowBlurPx))
      usage("--shadow wants a blur radius within [0, 64] px, got '" + offset.substr(blur + 1) + "'");
  }
  a.shadow = true;
}

uint32_t parseUint(const std::string& flag, const char* v) {
  char* end = nullptr;
  const unsigned long n = std::strtoul(v, &end, 10);
  if (!*v || *end || n > 1u << 20) usage(flag + " wants a whole number, got '" + v + "'");
  return uint32_t(n);
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string f = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) usage(f + " needs a value");
      return argv[++i];
    };
    if (f == "--help" || f == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    } else if (f == "--font") a.font = value();
    else if (f == "--svg") a.svg = value();
    else if (f == "--face") a.face = parseUint(f, value());
    else if (f == "--size") {
      const char* v = value();
      char* end = nullptr;
      a.size = std::strtod(v, &end);
      if (*end || !(a.size > 0 && a.size <= 4096))
        usage("--size wants pixels per em in (0, 4096], got '" + std::string(v) + "'");
    } else if (f == "--text") a.text = value();
    else if (f == "--markup") a.markup = true;
    else if (f == "--width") a.width = parseUint(f, value());
    else if (f == "--height") a.height = parseUint(f, value());
    else if (f == "--msaa") a.msaa = parseUint(f, value());
    else if (f == "--color") parseColor(f, value(), a.color);
    else if (f == "--outline") parseOutline(a, value());
    else if (f == "--shadow") parseShadow(a, value());
    else if (f == "--path") {
      const std::string v = value();
      if (v != "mesh" && v != "vertex") usage("--path is mesh or vertex, got '" + v + "'");
      a.vertexPath = v == "vertex";
    } else if (f == "--renderer") {
      const std::string v = value();
      if (!parseRenderer(v, a.renderer)) usage("--renderer is auto, mesh or indirect, got '" + v + "'");
    } else if (f == "--aa") {
      const std::string v = value();
      if (v != "auto" && v != "shading" && v != "mask" && v != "analytic")
        usage("--aa is auto, shading, mask or analytic, got '" + v + "'");
      a.aa = v;
    } else if (f == "--compositing") {
      const std::string v = value();
      if (v != "srgb" && v != "linear") usage("--compositing is srgb or linear, got '" + v + "'");
      a.compositing = v == "srgb" ? Compositing::Srgb : Compositing::Linear;
    } else if (f == "--darken") {
      const std::string v = value();
      if (v != "on" && v != "off") usage("--darken is on or off, got '" + v + "'");
      a.darken = v == "on";
    } else if (f == "--stats") a.stats = true;
    else if (f == "--compare-freetype") a.compareFreetype = true;
    else if (f == "--validation") a.validation = true;
    else if (f == "--frames") a.frames = std::max(1u, parseUint(f, value()));
    else if (f == "--barycentrics") {
      a.barycentrics = value();
      if (a.barycentrics != "auto" && a.barycentrics != "on" && a.barycentrics != "off")
        usage("--barycentrics is auto, on or off");
    } else if (f == "-o") a.output = value();
    else usage("unknown argument '" + f + "'");
  }
  if (a.font.empty() && a.svg.empty()) usage("--font or --svg is required");
  if (!a.font.empty() && a.size <= 0) usage("--size is required");
  if (!a.svg.empty() && a.vertexPath) usage("--svg draws with --path mesh only");
  if (a.aa == "analytic" && a.vertexPath) usage("--aa analytic draws with --path mesh only");
  if (a.output.empty()) usage("-o is required");
  if (a.msaa != 1 && a.msaa != 2 && a.msaa != 4 && a.msaa != 8) usage("--msaa is 1, 2, 4 or 8");
  if ((a.width == 0) != (a.height == 0)) usage("--width and --height go together");
  if (a.compareFreetype && (a.font.empty() || !a.svg.empty())) usage("--compare-freetype wants --font and no --svg");
  if (a.markup && (a.font.empty() || !a.svg.empty() || a.vertexPath || a.darken || a.compareFreetype || a.frames != 1))
    usage("--markup wants --font and none of --svg, --path vertex, --darken, --compare-freetype, --frames");
  if ((a.outlinePx > 0 || a.shadow) &&
      (a.font.empty() || !a.svg.empty() || a.vertexPath || a.darken || a.compareFreetype))
    usage("--outline and --shadow want --font, --path mesh, and no --svg, --darken or --compare-freetype");
  if (a.outlinePx > 0 && a.outlinePx / a.size > kEffectMaxGrowthEm)
    usage("--outline is at most 1/4 em (" + std::to_string(a.size * kEffectMaxGrowthEm) + " px at --size)");
  return a;
}

TextPipelineDesc pipelineDesc(const Args& args, const Context& c, const RenderTargetDesc& rd);

// --aa's name of a resolved anti-aliasing mode.
const char* aaName(AntiAliasing aa) {
  return aa == AntiAliasing::Analytic ? "analytic" : aa == AntiAliasing::SampleMask ? "mask" : "shading";
}

// The device context (the validation layer with --validation); an error is printed.
auto openContext(const Args& args) {
  ContextOptions co;
  co.validation = args.validation;
  auto ctx = createContext(co);
  if (!ctx) std::fprintf(stderr, "meshtext-render: %s\n", ctx.error().c_str());
  return ctx;
}

// The effects of --outline / --shadow in em of the text's size, and where the text starts so
// that the margin fits the outline and the shadow's blur (4.5 sigma); the margin, the canvas
// wider and taller by the shadow's offset.
float effectsOf(const Args& args, TextEffects& fx, float originPx[2]) {
  const float margin = 16 + args.outlinePx + 2.25f * args.shadowBlurPx;
  originPx[0] = margin + std::max(0.0f, -args.shadowPx[0]);
  originPx[1] = margin + std::max(0.0f, -args.shadowPx[1]);
  fx.outlineEm = float(args.outlinePx / args.size);
  std::copy(args.outlineColor, args.outlineColor + 4, fx.outlineColor);
  if (args.shadow) {
    fx.shadowOffsetEm[0] = float(args.shadowPx[0] / args.size);
    fx.shadowOffsetEm[1] = float(args.shadowPx[1] / args.size);
    std::copy(args.shadowColor, args.shadowColor + 4, fx.shadowColor);
    fx.shadowBlurPx = args.shadowBlurPx;
  }
  return margin;
}

// --outline / --shadow: the text as a TextItem with its effects, drawn by a text system in one
// draw on white; the canvas fits the text, the outline and the shadow plus 16 px margins.
int renderWithEffects(const Args& args) {
  auto ctx = openContext(args);
  if (!ctx) return 1;
  Context& c = **ctx;
  auto guard = [&](int code) {
    destroyContext(c);
    return code;
  };
  TextItem t;
  t.sizePx = float(args.size);
  std::copy(args.color, args.color + 4, t.color);
  t.utf8 = args.text;
  const float margin = effectsOf(args, t.effects, t.positionPx);
  RenderTargetDesc rd{args.width, args.height, VkSampleCountFlagBits(args.msaa),
                      args.compositing == Compositing::Srgb ? VK_FORMAT_R8G8B8A8_UNORM : VK_FORMAT_R8G8B8A8_SRGB};
  Expected<TextSystemPtr> sys = createTextSystem(c, pipelineDesc(args, c, rd));
  if (!sys) {
    std::fprintf(stderr, "meshtext-render: %s\n", sys.error().c_str());
    return guard(1);
  }
  FontOptions fo;
  fo.faceIndex = args.face;
  Expected<FontId> font = addSystemFont(**sys, args.font, fo);
  int code = font ? 0 : 1;
  if (!font) std::fprintf(stderr, "meshtext-render: %s\n", font.error().c_str());
  if (font) {
    t.font = *font;
    const TextLayout& l = measureText(**sys, *font, args.text, t.sizePx);
    if (!rd.width) {
      rd.width = uint32_t(std::ceil(2 * margin + std::abs(args.shadowPx[0]) + l.width * args.size));
      rd.height = uint32_t(std::ceil(2 * margin + std::abs(args.shadowPx[1]) + l.height * args.size));
    }
    auto target = createRenderTarget(c, rd);
    if (!target) {
      std::fprintf(stderr, "meshtext-render: %s\n", target.error().c_str());
      code = 1;
    } else {
      TextView view;
      view.width = rd.width, view.height = rd.height;
      prepareText(c, **sys, TextFrameItems{.texts = std::span(&t, 1)}, view);
      for (const TextDiagnostic& d : textDiagnostics(**sys))
        std::fprintf(stderr, "meshtext-render: %s\n", d.message.c_str());
      FrameRing ring = createFrameRing(c, 1);
      Frame& frame = beginFrame(c, ring);
      beginRendering(c, frame.cmd, *target, ClearValues{});
      recordTextSystem(c, frame, **sys, view);
      endRendering(c, frame.cmd, *target);
      recordReadback(c, frame.cmd, *target);
      submitFrame(c, ring, frame);
      waitFrames(c, ring);
      const TextStats& st = textStats(**sys);
      if (args.stats)
        std::printf("draws=%u runs=%u characters=%u glyphlets=%llu aa=%s\n", st.draws, st.runs, st.characters,
                    (unsigned long long)st.glyphlets, aaName(textPipeline(**sys).desc.antiAliasing));
      const Status written = writePng(args.output, ImageRGBA8{rd.width, rd.height, readPixels(c, *target)});
      if (!written) std::fprintf(stderr, "meshtext-render: %s\n", written.error().c_str());
      code = written ? 0 : 1;
      destroyFrameRing(c, ring);
      destroyRenderTarget(c, *target);
    }
  }
  destroyTextSystem(c, **sys);
  return guard(code);
}

TextPipelineDesc pipelineDesc(const Args& args, const Context& c, const RenderTargetDesc& rd) {
  TextPipelineDesc pd;
  pd.colorFormat = rd.colorFormat;
  pd.depthFormat = rd.depthFormat;
  pd.samples = rd.samples;
  pd.compositing = args.compositing;
  pd.antiAliasing = args.aa == "auto"       ? AntiAliasing::Auto
                    : args.aa == "mask"     ? AntiAliasing::SampleMask
                    : args.aa == "analytic" ? AntiAliasing::Analytic
                                            : AntiAliasing::SampleShading;
  pd.path = c.features.barycentrics && args.barycentrics != "off" ? BarycentricPath::Extension
                                                                  : BarycentricPath::Emulated;
  return pd;
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse(argc, argv);
  if (args.markup) {
    MarkupRender m{args.font, args.text, args.output, args.size, args.width, args.height, args.msaa};
    std::copy(args.color, args.color + 4, m.color);
    m.antiAliasing = args.aa == "auto"       ? AntiAliasing::Auto
                     : args.aa == "mask"     ? AntiAliasing::SampleMask
                     : args.aa == "analytic" ? AntiAliasing::Analytic
                                             : AntiAliasing::SampleShading;
    m.compositing = args.compositing;
    m.stats = args.stats;
    m.validation = args.validation;
    m.marginPx = effectsOf(args, m.effects, m.originPx) +
                 std::max(std::abs(args.shadowPx[0]), std::abs(args.shadowPx[1])) / 2;
    return renderMarkup(m);
  }
  if (args.outlinePx > 0 || args.shadow) return renderWithEffects(args);
  const size_t bad = firstInvalidUtf8(args.text);
  if (bad != std::string::npos)
    std::fprintf(stderr, "meshtext-render: --text has invalid UTF-8 at byte %zu; it is drawn as U+FFFD\n", bad);

  // The drawing first: a malformed file is reported before any device work.
  Drawing drawing;
  if (!args.svg.empty()) {
    Expected<Drawing> d = loadSvg(args.svg);
    if (!d) {
      std::fprintf(stderr, "meshtext-render: %s\n", d.error().c_str());
      return 1;
    }
    drawing = std::move(*d);
    for (const std::string& w : drawing.warnings) std::fprintf(stderr, "meshtext-render: %s\n", w.c_str());
  }

  GlyphTables tables;
  FontSlot slot;
  ShapingFont shaping;
  TextLayout text;                           // em, first baseline at y = 0
  std::vector<gpu::GpuCharacter> textChars;  // run 0
  std::vector<uint32_t> ids;                 // the font's glyph id of each character
  if (!args.font.empty()) {
    FontOptions fo;
    fo.faceIndex = args.face;
    Expected<Font> font = loadFont(args.font, fo);
    if (!font) {
      std::fprintf(stderr, "meshtext-render: %s\n", font.error().c_str());
      return 1;
    }
    Expected<ShapingFont> s = createShapingFont(fontBytes(*font), args.face, args.font);
    if (!s) {
      std::fprintf(stderr, "meshtext-render: %s\n", s.error().c_str());
      return 1;
    }
    shaping = *s;
    slot = addFont(tables, *font);
    if (args.darken) {
      // The darkened slot of this size replaces the plain one (sizes past the curve keep it).
      const double stem = fontStemWidth(*font).units;
      if (const uint32_t ppem = darkeningPpem(args.size, stem, font->unitsPerEm))
        slot = addDarkenedFont(tables, slot, stem, ppem);
    }
    const LayoutFont chain[1] = {{&shaping}};
    layoutParagraphs(chain, args.text, {}, text);
    appendLayoutCharacters(text, {&slot.base, 1}, 0, textChars);
    for (const GlyphPlacement& g : text.glyphs) ids.push_back(g.glyphId);
    std::vector<GlyphBuildError> errors;
    buildGlyphs(tables, slot, ids, &errors);
    for (const GlyphBuildError& e : errors)
      std::fprintf(stderr, "meshtext-render: %s (drawn as .notdef)\n", e.message.c_str());
  }
  const double em = shaping.unitsPerEm ? 1.0 / shaping.unitsPerEm : 1.0;

  const bool textOnly = args.svg.empty();
  const uint32_t width = args.width ? args.width
                         : textOnly ? uint32_t(std::ceil(32 + text.width * args.size))
                                    : uint32_t(std::ceil(drawing.width));
  const uint32_t height = args.height ? args.height
                          : textOnly  ? uint32_t(std::ceil(32 + text.height * args.size))
                                      : uint32_t(std::ceil(drawing.height));

  auto ctx = openContext(args);
  if (!ctx) return 1;
  Context& c = **ctx;
  const VkFormat format = args.compositing == Compositing::Srgb ? VK_FORMAT_R8G8B8A8_UNORM : VK_FORMAT_R8G8B8A8_SRGB;
  RenderTargetDesc rd{width, height, VkSampleCountFlagBits(args.msaa), format};
  auto target = createRenderTarget(c, rd);
  if (!target) {
    std::fprintf(stderr, "meshtext-render: %s\n", target.error().c_str());
    return 1;
  }
  if (args.barycentrics == "on" && !c.features.barycentrics) {
    std::fprintf(stderr, "meshtext-render: %s has no VK_KHR_fragment_shader_barycentric\n", c.properties.deviceName);
    return 1;
  }
  const TextPipelineDesc pd = pipelineDesc(args, c, rd);

  // Premultiplied, linear or sRGB-encoded as the target blends.
  const bool linearColors = linearRunColors(pd.compositing, pd.colorFormat);
  const gpu::vec4 p = premultipliedColor(args.color, 1.0f, linearColors);
  const float color[4] = {p.x, p.y, p.z, p.w};
  // Run 0 is the text; the drawing's shapes follow, one run each, drawn first and farther
  // (depths 0.9 down to 0.6), so the text lies on top and every shape blends over the last.
  std::vector<gpu::GpuRun> runs = {
      hudRun(16.0f, float(16 + text.ascender * args.size), float(args.size), width, height, color, 0.5f)};
  std::vector<gpu::GpuCharacter> chars;
  if (!args.svg.empty()) {
    std::vector<std::string> errors;
    const ArtSlot art = addDrawing(tables, drawing, args.svg, &errors);
    for (const std::string& e : errors) std::fprintf(stderr, "meshtext-render: %s\n", e.c_str());
    appendHudArt(art, fitViewBox(art, width, height), 1.0f, linearColors, width, height, 0.9f,
                 0.3f / float(art.colors.size() + 1), chars, runs);
  }
  const size_t textStart = chars.size();
  chars.insert(chars.end(), textChars.begin(), textChars.end());
  // Analytic: glyphs that overlap (joins) drawn as their join variants, so they sum to the union.
  JoinVariants joins;
  if (defaultAntiAliasing(c, pd) == AntiAliasing::Analytic)
    applyJoinVariants(tables, joins, std::span(chars).subspan(textStart));

  GpuGlyphTables gpuTables;
  TextPipeline pipeline;
  IndirectRenderer indirect;
  IndirectTables indirectTables;
  if (args.vertexPath) {
    // The vertex path keeps its own per-glyph buffers, indexed by the same global glyph index.
    indirectTables.glyphs.resize(slot.base + slot.font.glyphCount);
    std::vector<char> seen(slot.font.glyphCount, 0);
    for (uint32_t id : ids) {
      if (seen[id]++) continue;
      Expected<GlyphOutline> o = loadGlyphOutline(slot.font, id);
      if (o && slot.darken != 0) o->outline = emboldenOutline(o->outline, slot.darken, slot.darken);
      Expected<GlyphMesh> m = o ? buildGlyphMesh(o->outline, slot.options) : Expected<GlyphMesh>(Error{o.error()});
      if (!m) continue;  // failures reported above
      Status set = setIndirectGlyph(indirectTables, slot.base + id, *m, float(em));
      if (!set) std::fprintf(stderr, "meshtext-render: %s\n", set.error().c_str());
    }
    auto r = createIndirectRenderer(c, pd, indirectTables);
    if (!r) {
      std::fprintf(stderr, "meshtext-render: %s\n", r.error().c_str());
      return 1;
    }
    indirect = *r;
  } else {
    syncGlyphTables(c, gpuTables, tables);
    TextPipelineDesc textDesc = pd;
    textDesc.renderer = args.renderer;
    auto p = createTextPipeline(c, textDesc);
    if (!p) {
      std::fprintf(stderr, "meshtext-render: %s\n", p.error().c_str());
      return 1;
    }
    pipeline = *p;
  }

  // Frames are waited for one by one so each frame's GPU time is its own.
  FrameRing ring = createFrameRing(c, 1);
  uint32_t draws = 0;
  std::vector<double> gpuMs, cpuMs;
  for (uint32_t i = 0; i < args.frames; ++i) {
    Frame& frame = beginFrame(c, ring);
    // The GPU time: the indirect renderer's culling pass (before the rendering pass) and the draw.
    const uint32_t cull = beginGpuRegion(c, frame, "cull");
    TextFrameData textFrame;
    if (!args.vertexPath)
      textFrame =
          prepareTextFrame(c, frame.cmd, FrameUpload{&frame.upload}, pipeline, gpuTables, chars, runs, width, height);
    endGpuRegion(c, frame, cull);
    beginRendering(c, frame.cmd, *target, ClearValues{});
    const uint32_t region = beginGpuRegion(c, frame, "text");
    if (args.vertexPath)
      draws = recordIndirect(c, frame.cmd, indirect, buildIndirectFrame(c, frame, indirect, chars, runs));
    else draws = recordTextFrame(c, frame.cmd, pipeline, gpuTables, textFrame, width, height).characters ? 1 : 0;
    endGpuRegion(c, frame, region);
    endRendering(c, frame.cmd, *target);
    if (i + 1 == args.frames) recordReadback(c, frame.cmd, *target);
    submitFrame(c, ring, frame);
    waitFrames(c, ring);
    if (frame.lastGpuTimes.size() >= 2) gpuMs.push_back(frame.lastGpuTimes[0].ms + frame.lastGpuTimes[1].ms);
    cpuMs.push_back(frame.cpuRecordMs);
  }
  auto median = [](std::vector<double> v) {
    if (v.empty()) return -1.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  uint64_t glyphlets = 0;  // launched by the mesh path if nothing is culled
  for (const gpu::GpuCharacter& ch : chars) glyphlets += tables.entries[ch.glyph].glyphletCount;
  if (args.stats)
    std::printf("draws=%u characters=%zu glyphlets=%llu gpu_ms=%.3f cpu_record_ms=%.3f renderer=%s\n", draws,
                chars.size(), (unsigned long long)glyphlets, median(gpuMs), median(cpuMs),
                args.vertexPath ? "vertex" : rendererName(pipeline.desc.renderer));
  const ImageRGBA8 image{width, height, readPixels(c, *target)};
  const Status written = writePng(args.output, image);
  bool compared = true;
  if (args.compareFreetype) {
    // The run as drawn: hudRun's origin and the layout's pens; white background (ClearValues).
    const RunPlacement run{&slot.font, ids, textChars, args.size, 16.0, double(float(16 + text.ascender * args.size))};
    const float white[3] = {1, 1, 1};
    const std::string base = args.output.ends_with(".png") ? args.output.substr(0, args.output.size() - 4)
                                                           : args.output;
    const Expected<EdgeError> e =
        compareWithFreetype(run, image, textColors(args.color, white), base + "-freetype.png");
    if (e) std::printf("%s\n", formatEdgeError(e.value()).c_str());
    else std::fprintf(stderr, "meshtext-render: --compare-freetype: %s\n", e.error().c_str());
    compared = e.ok();
  }

  destroyFrameRing(c, ring);
  if (args.vertexPath) destroyIndirectRenderer(c, indirect);
  else destroyTextPipeline(c, pipeline);
  destroyGpuGlyphTables(c, gpuTables);
  destroyRenderTarget(c, *target);
  if (shaping.font) destroyShapingFont(shaping);
  destroyContext(c);
  if (!written) {
    std::fprintf(stderr, "meshtext-render: %s\n", written.error().c_str());
    return 1;
  }
  if (!compared) return 1;
  return bad != std::string::npos ? 3 : 0;
}
