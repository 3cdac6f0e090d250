// meshtext-demo: the smallest program that draws with meshtext's renderer, headless, to a PNG:
// one glyph built from an outline (a right parenthesis of two convex and two concave
// quadratics), put into the glyph tables, and drawn as one character of one HUD run by the
// one-draw text pipeline (task, mesh and fragment shaders) at 4x MSAA. The fuller examples are
// meshtext-render (fonts, layout, SVG) and meshtext-scene-labels (the text system in a scene).
//
//   meshtext-demo [-o out/demo.png] [--msaa N] [--validation] [--device NAME]   (--help: kUsage)
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "meshtext/text.h"

using namespace meshtext;

namespace {

// The whole help, once: --help prints it on stdout (exit 0), a bad argument on stderr under the
// problem (exit 2), so the two never disagree.
constexpr const char* kUsage =
    "usage: meshtext-demo [-o FILE.png] [--msaa N] [--validation] [--device NAME]\n"
    "Draws one glyph, a ')' built from its outline, with the one-draw mesh pipeline, headless, into a 320x400\n"
    "PNG, and prints the PNG's path.\n"
    "\n"
    "  -o FILE.png      the PNG to write (default out/demo.png)\n"
    "  --msaa N         samples per pixel: 1, 2, 4 or 8, as the device offers (default 4)\n"
    "  --validation     the Vulkan validation layer on\n"
    "  --device NAME    part of the Vulkan device's name (default: $MESHTEXT_DEVICE, else the first discrete GPU,\n"
    "                   else the first that fits)\n"
    "  -h, --help       print this help and exit\n"
    "Exit codes: 0 done, 1 a device or PNG error, 2 bad arguments.\n";

}  // namespace

int main(int argc, char** argv) {
  std::string output = "out/demo.png";
  ContextOptions options;
  uint32_t msaa = 4;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "meshtext-demo: %s needs a value\n%s", a.c_str(), kUsage);
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "-o") output = next();
    else if (a == "--msaa") {
      const std::string v = next();
      if (v != "1" && v != "2" && v != "4" && v != "8") {
        std::fprintf(stderr, "meshtext-demo: --msaa is 1, 2, 4 or 8, got '%s'\n%s", v.c_str(), kUsage);
        return 2;
      }
      msaa = uint32_t(std::stoul(v));
    } else if (a == "--validation") options.validation = true;
    else if (a == "--device") options.deviceName = next();
    else {
      std::fprintf(stderr, "meshtext-demo: unknown argument '%s'\n%s", a.c_str(), kUsage);
      return 2;
    }
  }

  auto ctx = createContext(options);
  if (!ctx) {
    std::fprintf(stderr, "meshtext-demo: %s\n", ctx.error().c_str());
    return 1;
  }
  Context& c = **ctx;

  RenderTargetDesc desc;
  desc.width = 320;
  desc.height = 400;
  desc.samples = VkSampleCountFlagBits(msaa);
  auto target = createRenderTarget(c, desc);
  if (!target) {
    std::fprintf(stderr, "meshtext-demo: %s\n", target.error().c_str());
    return 1;
  }
  // The glyph: a ')' of lines and quadratics in font units (1000 per em, y up).
  Outline paren;
  paren.contours.push_back(Contour{{
      {Segment::Line, {{150, 800}, {250, 800}}},
      {Segment::Quadratic, {{250, 800}, {450, 500}, {450, 300}}},
      {Segment::Quadratic, {{450, 300}, {450, 100}, {250, -200}}},
      {Segment::Line, {{250, -200}, {150, -200}}},
      {Segment::Quadratic, {{150, -200}, {330, 50}, {330, 300}}},
      {Segment::Quadratic, {{330, 300}, {330, 550}, {150, 800}}},
  }});
  Expected<GlyphMesh> mesh = buildGlyphMesh(paren);
  TextPipelineDesc pd;
  pd.samples = desc.samples;
  pd.path = defaultBarycentricPath(c);
  pd.antiAliasing = AntiAliasing::Auto;  // at 4x: defaultMsaaAntiAliasing
  auto pipeline = createTextPipeline(c, pd);
  if (!mesh || !pipeline) {
    std::fprintf(stderr, "meshtext-demo: %s\n", !mesh ? mesh.error().c_str() : pipeline.error().c_str());
    return 1;
  }
  const GlyphletMesh glyphlets = buildGlyphlets(*mesh);
  GlyphTables tables;
  const uint32_t base = appendFont(tables, {&glyphlets, 1}, 1, 1000.0);
  GpuGlyphTables gpuTables;
  syncGlyphTables(c, gpuTables, tables);

  // One character at the pen (0, 0) of one HUD run: the em fills the canvas height less 40 px.
  const float black[4] = {0, 0, 0, 1};
  const float emPx = float(desc.height - 40);
  const gpu::GpuCharacter character{{0, 0}, base, 0};
  const gpu::GpuRun run = hudRun(160.0f - 0.3f * emPx, 20.0f + 0.8f * emPx, emPx, desc.width, desc.height, black, 0.5f);

  FrameRing ring = createFrameRing(c, 2);
  Frame& frame = beginFrame(c, ring);
  // Before the rendering pass: the character and run into the frame's memory (and, with the
  // indirect renderer, its culling pass); inside it, the one draw.
  const TextFrameData text = prepareTextFrame(c, frame.cmd, FrameUpload{&frame.upload}, *pipeline, gpuTables,
                                              {&character, 1}, {&run, 1}, desc.width, desc.height);
  beginRendering(c, frame.cmd, *target, ClearValues{});
  recordTextFrame(c, frame.cmd, *pipeline, gpuTables, text, desc.width, desc.height);
  endRendering(c, frame.cmd, *target);
  recordReadback(c, frame.cmd, *target);
  submitFrame(c, ring, frame);
  waitFrames(c, ring);

  ImageRGBA8 image{desc.width, desc.height, readPixels(c, *target)};
  Status written = writePng(output, image);
  destroyFrameRing(c, ring);
  destroyTextPipeline(c, *pipeline);
  destroyGpuGlyphTables(c, gpuTables);
  destroyRenderTarget(c, *target);
  destroyContext(c);
  if (!written) {
    std::fprintf(stderr, "meshtext-demo: %s\n", written.error().c_str());
    return 1;
  }
  std::printf("%s\n", output.c_str());
  return 0;
}
