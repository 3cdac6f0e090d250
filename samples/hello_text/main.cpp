// meshtext-hello-text: the text system in the fewest lines, headless. A context, a render
// target, the text system with a font, a HUD Text and a world Label3D on an entity with a
// Transform, one frame (prepareText before the rendering pass, the one text draw inside it),
// written to a PNG. The lines between "readme: begin" and "readme: end" are README.md's
// "Using it from an engine" verbatim (the test readme_matches_hello_text keeps them equal).
// Installed with the package (share/meshtext/samples/hello_text, with a CMakeLists.txt that
// finds it).
//
//   meshtext-hello-text [-o out/hello_text.png] [--validation] [--device NAME]   (--help: kUsage)
#include <cstdio>
#include <cstdlib>
#include <string>

#include "meshtext/text.h"

using namespace meshtext;

namespace {

constexpr const char* kUsage =
    "usage: meshtext-hello-text [-o FILE.png] [--validation] [--device NAME]\n"
    "Draws a HUD text and a world label with the text system, headless, into a 320x200 PNG (DejaVu Sans,\n"
    "/usr/share/fonts/truetype/dejavu), and prints the PNG's path and the frame's counts.\n"
    "\n"
    "  -o FILE.png      the PNG to write (default out/hello_text.png)\n"
    "  --validation     the Vulkan validation layer on; any message makes the exit code 3\n"
    "  --device NAME    part of the Vulkan device's name (default: $MESHTEXT_DEVICE, else the first discrete GPU,\n"
    "                   else the first that fits)\n"
    "  -h, --help       print this help and exit\n"
    "Exit codes: 0 done, 1 a device, font or PNG error, 2 bad arguments, 3 validation messages.\n";

// Fills `options` and `output` from the command line; exits on --help (0) and bad arguments (2).
void parseArguments(int argc, char** argv, ContextOptions& options, std::string& output) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool hasValue = i + 1 < argc;
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    } else if (a == "--validation") {
      options.validation = true;
    } else if ((a == "-o" || a == "--device") && hasValue) {
      (a == "-o" ? output : options.deviceName) = argv[++i];
    } else {
      std::fprintf(stderr, "meshtext-hello-text: %s '%s'\n%s",
                   a == "-o" || a == "--device" ? "a value is missing after" : "unknown argument", a.c_str(), kUsage);
      std::exit(2);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  ContextOptions options;
  std::string output = "out/hello_text.png";
  parseArguments(argc, argv, options, output);
  auto fail = [](const std::string& message) {
    std::fprintf(stderr, "meshtext-hello-text: %s\n", message.c_str());
    return 1;
  };
  Expected<std::unique_ptr<Context>> created = createContext(options);
  if (!created) return fail(created.error());
  Context& ctx = **created;
  RenderTargetDesc desc{320, 200, VK_SAMPLE_COUNT_4_BIT};  // RGBA8 UNORM + D32, 4x MSAA
  Expected<RenderTarget> target = createRenderTarget(ctx, desc);
  if (!target) return fail(target.error());
  FrameRing ring = createFrameRing(ctx, 2);
  Registry registry;
  // A camera 6 m in front of the origin, looking at it.
  TextView view;
  view.width = desc.width;
  view.height = desc.height;
  view.cameraPosition = glm::vec3(0, 1, 6);
  view.view = glm::lookAt(view.cameraPosition, glm::vec3(0, 1, 0), glm::vec3(0, 1, 0));
  view.projection = perspectiveVulkan(0.9f, float(desc.width) / float(desc.height), 0.1f, 100.0f);
  int status = 0;

  // readme: begin
  // Once: the text system, for the target's formats and sample count, and a font.
  Expected<TextSystemPtr> text = createTextSystem(ctx, TextPipelineDesc{.samples = desc.samples});
  if (!text) return fail(text.error());
  TextSystem& system = **text;
  Expected<FontId> font = addSystemFont(system, "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf");
  if (!font) return fail(font.error());
  // Components: HUD text in framebuffer pixels; a label in the world, at its entity's
  // Transform (a Label3D without one is skipped and reported in textDiagnostics).
  Text& hud = add<Text>(registry, createEntity(registry));
  hud.utf8 = "Score: 42";
  hud.font = *font;
  hud.sizePx = 24;
  hud.positionPx[0] = hud.positionPx[1] = 16;
  const Entity building = createEntity(registry);
  add<Transform>(registry, building).translation = glm::vec3(0, 1, 0);  // metres
  Label3D& label = add<Label3D>(registry, building);
  label.utf8 = "Town Hall";
  label.font = *font;
  // Every frame: world matrices, then the text (before the rendering pass), then its one
  // draw inside the pass, after the scene.
  Frame& frame = beginFrame(ctx, ring);
  updateTransforms(registry);
  prepareText(ctx, system, registry, view);
  beginRendering(ctx, frame.cmd, *target, ClearValues{{0.1f, 0.1f, 0.15f, 1}});
  // ... the scene's draws ...
  recordTextSystem(ctx, frame, system, view);  // exactly one draw
  endRendering(ctx, frame.cmd, *target);
  // readme: end

  recordReadback(ctx, frame.cmd, *target);
  submitFrame(ctx, ring, frame);
  waitFrames(ctx, ring);
  for (const TextDiagnostic& d : textDiagnostics(system)) status = fail(d.message);
  const TextStats stats = textStats(system);
  Status written = writePng(output, ImageRGBA8{desc.width, desc.height, readPixels(ctx, *target)});
  if (!written) status = fail(written.error());
  destroyTextSystem(ctx, system);
  destroyFrameRing(ctx, ring);
  destroyRenderTarget(ctx, *target);
  const uint32_t messages = ctx.validation ? ctx.validation->count : 0;
  destroyContext(ctx);
  if (messages) {
    fail(std::to_string(messages) + " validation message(s)");
    return 3;
  }
  if (status == 0)
    std::printf("%s draws=%u runs=%u characters=%u\n", output.c_str(), stats.draws, stats.runs, stats.characters);
  return status;
}
