// meshtext-demo: renders the main job headless and writes a PNG.
// For now: the right-parenthesis glyph of DESIGN.md §1 through the mesh pipeline, with
// per-primitive triangle types, per-sample f evaluation and 4x MSAA.
//
//   meshtext-demo [-o out/demo.png] [--msaa N] [--validation] [--device NAME]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "meshtext/text.h"

using namespace meshtext;

int main(int argc, char** argv) {
  std::string output = "out/demo.png";
  ContextOptions options;
  uint32_t msaa = 4;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "meshtext-demo: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "-o") output = next();
    else if (a == "--msaa") msaa = uint32_t(std::atoi(next()));
    else if (a == "--validation") options.validation = true;
    else if (a == "--device") options.deviceName = next();
    else {
      std::fprintf(stderr, "meshtext-demo: unknown argument '%s'\nusage: meshtext-demo [-o FILE.png] [--msaa 1|4|8] [--validation] [--device NAME]\n", a.c_str());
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
  auto glyph = packSingleGlyphlet(parenMesh());
  auto preview = createGlyphPreview(c, *glyph, desc, BarycentricPath::Emulated);
  if (!preview) {
    std::fprintf(stderr, "meshtext-demo: %s\n", preview.error().c_str());
    return 1;
  }

  // The glyph's 1000-unit em fills the canvas height less 20 px margins.
  const double scale = (desc.height - 40.0) / kParenUnitsPerEm;
  float transform[16];
  planeToClip(scale, 160.0 - scale * 250.0, 20.0 + scale * 800.0, desc.width, desc.height, transform);
  const float black[4] = {0, 0, 0, 1};

  FrameRing ring = createFrameRing(c, 2);
  Frame& frame = beginFrame(c, ring);
  beginRendering(c, frame.cmd, *target, ClearValues{});
  recordGlyphPreview(c, frame.cmd, *preview, transform, black);
  endRendering(c, frame.cmd, *target);
  recordReadback(c, frame.cmd, *target);
  submitFrame(c, ring, frame);
  waitFrames(c, ring);

  ImageRGBA8 image{desc.width, desc.height, readPixels(c, *target)};
  Status written = writePng(output, image);
  destroyFrameRing(c, ring);
  destroyGlyphPreview(c, *preview);
  destroyRenderTarget(c, *target);
  destroyContext(c);
  if (!written) {
    std::fprintf(stderr, "meshtext-demo: %s\n", written.error().c_str());
    return 1;
  }
  std::printf("%s\n", output.c_str());
  return 0;
}
