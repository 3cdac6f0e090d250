// meshtext-scene-labels: the town square of assets/town.gltf, lit, with an orbit camera, a
// Label3D above every building and HUD text (an outlined title, a shadowed line, coloured
// markup spans with an inline icon, COLR colour glyphs, frame time and text statistics) -- all
// the text of a frame in one draw (mesh shaders, or the indirect renderer: --renderer), depth-tested
// against the scene.
//
//   meshtext-scene-labels                    a window; drag / wheel / arrows / +- to orbit
//   meshtext-scene-labels --frames N --capture out.png
//                                            headless: N frames of a scripted camera, the
//                                            last one written to out.png (no window)
//   meshtext-scene-labels --frames N [--ready-file F] [--hold-ms MS]
//                                            a window showing the same N scripted frames,
//                                            then holding the last one: F is created once it
//                                            is on screen, and the program ends when F is
//                                            deleted or after MS milliseconds (tests capture
//                                            the window meanwhile)
//   --resize WxH (windowed, scripted)      resizes the window half-way through the N frames
//                                            (tests the swapchain and target rebuild)
//   common: [--size WxH] [--msaa 1|2|4|8] [--renderer auto|mesh|indirect] [--validation]
//           [--device NAME] [--scene FILE.gltf]
//   meshtext-scene-labels --help             every option, its value and default (kUsage)
//
// The window shows exactly the headless pixels: every frame is rendered into the same
// offscreen RenderTarget, which the window path then blits into the swapchain image.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

#include "meshtext/colr_font.h"
#include "meshtext/scene.h"
#include "meshtext/text.h"
#include "meshtext/window.h"

using namespace meshtext;

namespace {

struct Options {
  std::string scene = MESHTEXT_SCENE_LABELS_ASSETS "/town.gltf";
  std::string capture;  // headless when set
  std::string readyFile;
  uint32_t frames = 0;  // 0: interactive
  uint32_t width = 960, height = 540;
  uint32_t resizeWidth = 0, resizeHeight = 0;  // --resize
  uint32_t msaa = 4;
  std::string aa = "auto";  // auto | shading | mask | analytic
  Renderer renderer = Renderer::Auto;
  Compositing compositing = Compositing::Srgb;
  bool darken = false;  // stem darkening (setStemDarkening)
  uint32_t holdMs = 0;
  ContextOptions context;
};

// Fonts from Debian's fonts-dejavu-core (scripts/setup.sh installs them).
constexpr const char* kFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
constexpr const char* kBoldFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

// The buildings that get a label (node names of town.gltf).
constexpr const char* kBuildings[] = {"Town Hall", "Clock Tower", "Library", "Bakery",
                                      "Inn",       "Market",      "Smithy",  "Fountain"};

struct App {
  Registry registry;
  LoadedScene scene;
  SceneGpu gpu;
  RenderTarget target;
  Entity camera = kNullEntity;
  OrbitCamera orbit;
  std::vector<NodeAnchor> anchors;  // label anchors of every named node, refreshed each frame
  TextSystemPtr text;
  Entity title = kNullEntity, hudStats = kNullEntity;
  bool scripted = false;  // --frames: a deterministic replay (fixed frame time shown)
  double lastFrameMs = 0;
  TextView textView;
};

// Labels above every building, HUD title and statistics (the text module's components).
Status addText(App& app) {
  auto regular = addSystemFont(*app.text, kFont);
  if (!regular) return Error{regular.error()};
  auto bold = addSystemFont(*app.text, kBoldFont, {}, {*regular});
  if (!bold) return Error{bold.error()};
  // Colour glyphs: DejaVu Sans with COLRv0 layers added (meshtext/colr_font.h, the tests' font).
  Expected<TestColorFont> colorBytes = makeTestColorFont(kFont);
  if (!colorBytes) return Error{colorBytes.error()};
  std::vector<std::string> warnings;
  auto color = addSystemFontFromMemory(*app.text, colorBytes->bytes, "colour DejaVu Sans", {}, {}, &warnings);
  if (!color) return Error{color.error()};
  for (const std::string& w : warnings) std::fprintf(stderr, "meshtext-scene-labels: %s\n", w.c_str());
  updateTransforms(app.registry);
  collectNodeAnchors(app.registry, app.scene.data.meshes, app.anchors);
  for (const NodeAnchor& a : app.anchors) {
    if (std::find(std::begin(kBuildings), std::end(kBuildings), a.name) == std::end(kBuildings)) continue;
    // Above the building and its parts (roofs, spires are child nodes).
    float top = a.topWorld.y;
    for (const NodeAnchor& child : app.anchors)
      if (get<Transform>(app.registry, child.entity).parent == a.entity) top = std::max(top, child.topWorld.y);
    Label3D label;
    label.utf8 = std::string(a.name);
    label.font = *bold;
    label.size = 18;  // px per em, constant on screen
    // 1.5 m above the top; the low fountain's label higher, clear of the Bakery's in front of it.
    float lift = a.name == std::string_view("Fountain") ? 4.0f : 1.5f;
    label.offsetWorld = glm::vec3(a.topWorld.x, top + lift, a.topWorld.z) - a.originWorld;
    label.color[0] = 1.0f, label.color[1] = 0.97f, label.color[2] = 0.85f, label.color[3] = 1.0f;
    label.fadeStartMeters = 80;
    label.fadeEndMeters = 110;
    if (a.name == std::string_view("Market")) {  // a colour glyph in a span of the colour font
      label.utf8 += " \u2605";
      TextSpan star;
      star.begin = uint32_t(label.utf8.size() - 3), star.end = uint32_t(label.utf8.size());
      star.font = *color;
      label.spans.push_back(star);
    }
    add<Label3D>(app.registry, a.entity, label);
  }
  // The HUD shows each text effect: an outlined title, a line with a hard shadow, coloured
  // spans with an inline icon (markup), and colour glyphs.
  app.title = createEntity(app.registry);
  // A HUD line: its font, size in px per em and top-left corner in framebuffer pixels.
  auto hudLine = [&](Entity e, FontId font, float sizePx, float x, float y) -> Text& {
    Text& t = add<Text>(app.registry, e);
    t.font = font;
    t.sizePx = sizePx;
    t.positionPx[0] = x, t.positionPx[1] = y;
    return t;
  };
  Text& title = hudLine(app.title, *bold, 30, 16, 12);
  title.utf8 = "meshtext \u2014 town square";
  title.effects.outlineEm = 0.07f;  // em on every side, in the outline colour
  title.effects.outlineColor[0] = 0.08f, title.effects.outlineColor[1] = 0.12f, title.effects.outlineColor[2] = 0.3f;
  Text& subtitle = hudLine(createEntity(app.registry), *regular, 16, 18, 52);
  subtitle.utf8 = "Market day \u2014 every label, icon and glyph drawn from its outline";
  subtitle.effects.shadowColor[3] = 0.75f;  // a hard shadow, black at 75%
  subtitle.effects.shadowOffsetEm[0] = subtitle.effects.shadowOffsetEm[1] = 0.1f;
  // A translucent panel under the HUD lines (vector art: drawn before the text of its layer).
  Expected<Drawing> panelSvg =
      parseSvg("<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 492 70'><rect width='492' height='70' rx='10' "
               "fill='#0c1428'/></svg>",
               "HUD panel");
  if (!panelSvg) return Error{panelSvg.error()};
  VectorArt& panel = add<VectorArt>(app.registry, createEntity(app.registry));
  panel.art = addSystemArt(*app.text, *panelSvg, "HUD panel");
  panel.positionPx[0] = 8;
  panel.positionPx[1] = 80;
  panel.opacity = 0.6f;
  // Coloured spans and an inline icon, from markup; the coin is an SVG drawn as vector art.
  Expected<Drawing> coin = parseSvg(
      "<svg xmlns='http://www.w3.org/2000/svg' viewBox='0 0 20 20'><circle cx='10' cy='10' r='9.5' fill='#9a6a12'/>"
      "<circle cx='10' cy='10' r='7.5' fill='#f2c230'/><rect x='8.6' y='5' width='2.8' height='10' rx='1' "
      "fill='#9a6a12'/></svg>",
      "coin icon");
  if (!coin) return Error{coin.error()};
  MarkupFonts markupFonts{*regular, *bold};
  markupFonts.icons.push_back({"coin", addSystemArt(*app.text, *coin, "coin icon"), 0.9f});
  Text& market = hudLine(createEntity(app.registry), *regular, 18, 18, 88);
  MarkedUpText marked =
      parseMarkup("<b><color=#ffd75e>Gold 120</color></b> <icon=coin>   <color=#b6f07a>Wood 48</color>   "
                  "<color=#ff8a7a>Bread 12</color>   <u>open until dusk</u>",
                  markupFonts);
  if (!marked.errors.empty()) return Error{"markup: " + marked.errors[0].message};
  market.utf8 = marked.utf8;
  market.spans = marked.spans;
  Text& glyphs = hudLine(createEntity(app.registry), *color, 26, 18, 114);
  glyphs.utf8 = "\u2605 \u2665 colour glyphs (COLR) \u2665 \u2605";
  glyphs.color[0] = 0.95f, glyphs.color[1] = 0.95f, glyphs.color[2] = 1.0f;  // the layers in the text colour
  app.hudStats = createEntity(app.registry);
  Text& stats = hudLine(app.hudStats, *regular, 14, 16, 0);  // placed each frame (prepareLabels)
  stats.anchor = TextAnchor::BottomLeft;
  stats.color[0] = 0.08f, stats.color[1] = 0.1f, stats.color[2] = 0.16f;
  return Ok{};
}

constexpr float kClear[4] = {0.55f, 0.70f, 0.90f, 1.0f};  // sky

// The scripted camera of frame i: a slow turn around the square. Headless and windowed
// runs of the same --frames N therefore end on the same view.
OrbitCamera scriptedOrbit(uint32_t frame) {
  OrbitCamera o;
  o.target = {0, 6, 0};
  o.distanceMeters = 54;
  o.pitchRadians = 0.35f;
  o.yawRadians = 0.3f + 0.04f * float(frame);
  return o;
}

// The text module records its one draw here — inside the scene's rendering pass,
// after the scene, depth-tested against it (docs/DESIGN.md §2: world labels first, HUD last).
// What it will use: app.anchors (NodeAnchor: name, originWorld, topWorld for each building),
// viewProj (world -> clip) for world labels, and target.desc (width, height, samples,
// formats) for HUD placement and its pipeline. Its uploads (and the indirect renderer's
// culling pass) were recorded before the pass (recordFrame).
void recordLabels(const Context& ctx, Frame& frame, App& app, const glm::mat4&) {
  recordTextDraw(ctx, frame.cmd, *app.text);
}

// Before the rendering pass: the HUD statistics line, then gathering, layout and glyph
// uploads of every text component.
void prepareLabels(const Context& ctx, App& app) {
  const Camera& cam = get<Camera>(app.registry, app.camera);
  const Transform& camT = get<Transform>(app.registry, app.camera);
  TextView& v = app.textView;
  v.width = app.target.desc.width;
  v.height = app.target.desc.height;
  v.view = viewMatrix(camT.world);
  v.projection =
      perspectiveVulkan(cam.verticalFovRadians, float(v.width) / float(v.height), cam.nearMeters, cam.farMeters);
  v.cameraPosition = glm::vec3(camT.world[3]);
  const TextStats& last = textStats(*app.text);  // of the previous frame
  char line[256];
  std::snprintf(line, sizeof line, "frame %s \u00b7 text: %u components, %u characters, %llu glyphlets, %u draw%s",
                app.scripted ? "16.7 ms (scripted)"
                             : (std::to_string(int(app.lastFrameMs * 10) / 10.0).substr(0, 5) + " ms").c_str(),
                last.components, last.characters, (unsigned long long)last.glyphlets, last.draws,
                last.draws == 1 ? "" : "s");
  Text& stats = get<Text>(app.registry, app.hudStats);
  stats.utf8 = line;
  stats.positionPx[0] = 16;
  stats.positionPx[1] = float(v.height) - 12;
  prepareText(ctx, *app.text, app.registry, v);
}

// One frame of the scene into app.target (both paths): camera, transforms, anchors, draws.
void recordFrame(const Context& ctx, Frame& frame, App& app) {
  get<Transform>(app.registry, app.camera) = orbitTransform(app.orbit);
  updateTransforms(app.registry);
  collectNodeAnchors(app.registry, app.scene.data.meshes, app.anchors);
  const float aspect = float(app.target.desc.width) / float(app.target.desc.height);
  const glm::mat4 viewProj = viewProjection(app.registry, app.camera, aspect);
  prepareLabels(ctx, app);
  recordTextUploads(ctx, frame.cmd, FrameUpload{&frame.upload}, *app.text);

  ClearValues clear;
  std::copy(kClear, kClear + 4, clear.color);
  beginRendering(ctx, frame.cmd, app.target, clear);
  recordScene(ctx, frame.cmd, app.gpu, app.registry, viewProj);
  recordLabels(ctx, frame, app, viewProj);
  endRendering(ctx, frame.cmd, app.target);
}

// After a scripted windowed run, the last frame stays on screen ("held") so that a test can
// dump the window: `ready` is created once window, swapchain and target agree on the size
// and three identical frames have been presented; the hold ends when the file is deleted,
// after --hold-ms (a timeout with --ready-file, the hold's length without), or after 60 s.
struct Hold {
  std::chrono::steady_clock::time_point start;
  bool started = false, readyWritten = false;
  uint32_t settledFrames = 0;
};

bool keepHolding(Hold& h, const Options& o, const Context& ctx, Window& window, const RenderTarget& target) {
  const auto now = std::chrono::steady_clock::now();
  if (!h.started) h.start = now, h.started = true;
  const double ms = std::chrono::duration<double, std::milli>(now - h.start).count();
  const VkExtent2D fb = framebufferSize(window), sc = window.swapchain.extent;
  if (fb.width == sc.width && fb.height == sc.height && sc.width == target.desc.width &&
      sc.height == target.desc.height)
    ++h.settledFrames;
  if (o.readyFile.empty()) return h.settledFrames < 3 || ms < o.holdMs;
  if (!h.readyWritten && h.settledFrames >= 3) {
    ctx.vk.QueueWaitIdle(ctx.queue);  // the frames shown are finished
    if (std::FILE* f = std::fopen(o.readyFile.c_str(), "w")) std::fclose(f);
    h.readyWritten = true;
    return true;
  }
  if (h.readyWritten && !std::filesystem::exists(o.readyFile)) return false;
  return ms < (o.holdMs ? o.holdMs : 60000.0);
}

int fail(const std::string& message) {
  std::fprintf(stderr, "meshtext-scene-labels: %s\n", message.c_str());
  return 1;
}

// The whole help, once: --help prints it on stdout (exit 0), a bad argument on stderr under the
// problem (exit 2), so the two never disagree.
constexpr const char* kUsage =
    "usage: meshtext-scene-labels [--frames N [--capture OUT.png | [--ready-file F] [--hold-ms MS] [--resize WxH]]]\n"
    "       [--size WxH] [--msaa N] [--aa MODE] [--compositing srgb|linear] [--darken on|off]\n"
    "       [--renderer auto|mesh|indirect] [--validation] [--device NAME] [--scene FILE.gltf]\n"
    "The town square of a glTF scene, lit, with a label above every building and HUD text (title, frame time,\n"
    "text statistics), all the text of a frame in one draw, depth-tested against the scene.\n"
    "Without --frames: a window with an orbit camera (drag, wheel, arrow keys, + and -) until it is closed.\n"
    "\n"
    "  --frames N          N frames of a scripted camera (a slow turn around the square), in the window unless\n"
    "                      --capture (default 0: interactive)\n"
    "  --capture OUT.png   headless, no window: the last of the N frames written to OUT.png; needs --frames\n"
    "  --ready-file F      windowed, with --frames: create F once the last frame is on screen, then hold it until\n"
    "                      F is deleted\n"
    "  --hold-ms MS        windowed, with --frames: with --ready-file, end the hold after MS ms anyway (default\n"
    "                      60000); without, hold the last frame MS ms (default 0: end once it is on screen)\n"
    "  --resize WxH        windowed, with --frames: resize the window to WxH half-way through the N frames\n"
    "  --size WxH          the window or image in pixels (default 960x540)\n"
    "  --msaa N            samples per pixel: 1, 2, 4 or 8, as the device offers (default 4)\n"
    "  --aa MODE           the text's anti-aliasing: shading, mask, analytic (exact area, any --msaa) or auto\n"
    "                      (analytic at --msaa 1, else mask on GPUs and shading on CPU devices) (default auto)\n"
    "  --compositing C     srgb: text blends in sRGB-encoded values (UNORM target), linear: in linear light\n"
    "                      (sRGB target; with --capture only) (default srgb)\n"
    "  --darken on|off     stem darkening of HUD text and screen-sized labels, FreeType's CFF curve (default off)\n"
    "  --renderer R        the text's renderer: mesh (mesh shaders), indirect (a culling compute pass and one\n"
    "                      indirect draw) or auto (indirect without mesh shaders or on CPU devices, else mesh);\n"
    "                      the one taken is printed on stdout (default auto)\n"
    "  --validation        the Vulkan validation layer on; any message makes the exit code 3\n"
    "  --device NAME       part of the Vulkan device's name (default: $MESHTEXT_DEVICE, else the first discrete\n"
    "                      GPU, else the first that fits)\n"
    "  --scene FILE.gltf   the scene (default " MESHTEXT_SCENE_LABELS_ASSETS "/town.gltf);\n"
    "                      a label goes above each node named after one of town.gltf's eight buildings\n"
    "  -h, --help          print this help and exit\n"
    "Exit codes: 0 done, 1 a window, device, scene, font or PNG error, 2 bad arguments, 3 validation messages.\n";

// Empty when the arguments are good, else what is wrong with them.
std::string parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "meshtext-scene-labels: %s needs a value\n%s", a.c_str(), kUsage);
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    } else if (a == "--frames") o.frames = uint32_t(std::atoi(next()));
    else if (a == "--capture") o.capture = next();
    else if (a == "--ready-file") o.readyFile = next();
    else if (a == "--hold-ms") o.holdMs = uint32_t(std::atoi(next()));
    else if (a == "--scene") o.scene = next();
    else if (a == "--msaa") {
      const std::string v = next();
      if (v != "1" && v != "2" && v != "4" && v != "8") return "--msaa is 1, 2, 4 or 8, got '" + v + "'";
      o.msaa = uint32_t(std::stoul(v));
    } else if (a == "--aa") {
      const std::string v = next();
      if (v != "auto" && v != "shading" && v != "mask" && v != "analytic")
        return "--aa is auto, shading, mask or analytic, got '" + v + "'";
      o.aa = v;
    } else if (a == "--compositing") {
      const std::string v = next();
      if (v != "srgb" && v != "linear") return "--compositing is srgb or linear, got '" + v + "'";
      o.compositing = v == "srgb" ? Compositing::Srgb : Compositing::Linear;
    } else if (a == "--darken") {
      const std::string v = next();
      if (v != "on" && v != "off") return "--darken is on or off, got '" + v + "'";
      o.darken = v == "on";
    } else if (a == "--renderer") {
      const std::string v = next();
      if (!parseRenderer(v, o.renderer)) return "--renderer is auto, mesh or indirect, got '" + v + "'";
    } else if (a == "--validation") o.context.validation = true;
    else if (a == "--device") o.context.deviceName = next();
    else if (a == "--size") {
      const std::string v = next();
      if (std::sscanf(v.c_str(), "%ux%u", &o.width, &o.height) != 2 || !o.width || !o.height)
        return "--size wants WxH, got '" + v + "'";
    } else if (a == "--resize") {
      const std::string v = next();
      if (std::sscanf(v.c_str(), "%ux%u", &o.resizeWidth, &o.resizeHeight) != 2 || !o.resizeWidth)
        return "--resize wants WxH, got '" + v + "'";
    } else {
      return "unknown argument '" + a + "'";
    }
  }
  if (!o.capture.empty() && o.frames == 0) return "--capture needs --frames N";
  // The window blits the target's bytes into a UNORM swapchain image: an sRGB target would be
  // decoded on the way.
  if (o.compositing == Compositing::Linear && o.capture.empty()) return "--compositing linear needs --capture";
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  if (const std::string problem = parse(argc, argv, opt); !problem.empty()) {
    std::fprintf(stderr, "meshtext-scene-labels: %s\n%s", problem.c_str(), kUsage);
    return 2;
  }
  const bool headless = !opt.capture.empty();

  // Window system first: the instance needs its surface extensions.
  if (!headless) {
    auto extensions = initWindowSystem();
    if (!extensions) return fail(extensions.error());
    opt.context.instanceExtensions = *extensions;
    opt.context.swapchain = true;
  }
  auto created = createContext(opt.context);
  if (!created) return fail(created.error());
  Context& ctx = **created;

  App app;
  auto loaded = loadGltf(opt.scene, app.registry);
  if (!loaded) return fail(loaded.error());
  app.scene = std::move(*loaded);
  app.camera = createEntity(app.registry);
  add<Camera>(app.registry, app.camera, Camera{0.9f, 0.1f, 500.0f});
  add<Transform>(app.registry, app.camera);
  app.orbit = scriptedOrbit(0);

  RenderTargetDesc desc{opt.width, opt.height, VkSampleCountFlagBits(opt.msaa),
                        opt.compositing == Compositing::Srgb ? VK_FORMAT_R8G8B8A8_UNORM : VK_FORMAT_R8G8B8A8_SRGB};
  std::unique_ptr<Window> window;
  if (!headless) {
    auto w = createWindow(ctx, WindowDesc{opt.width, opt.height, "meshtext scene_labels", true}, 2);
    if (!w) return fail(w.error());
    window = std::move(*w);
    const VkExtent2D fb = framebufferSize(*window);
    desc.width = fb.width ? fb.width : desc.width;
    desc.height = fb.height ? fb.height : desc.height;
  }
  auto target = createRenderTarget(ctx, desc);
  if (!target) return fail(target.error());
  app.target = *target;
  app.gpu = createSceneGpu(ctx, app.scene.data, desc);
  TextPipelineDesc textDesc;
  textDesc.colorFormat = desc.colorFormat;
  textDesc.depthFormat = desc.depthFormat;
  textDesc.samples = desc.samples;
  textDesc.path = defaultBarycentricPath(ctx);
  textDesc.antiAliasing = opt.aa == "auto"       ? AntiAliasing::Auto
                          : opt.aa == "mask"     ? AntiAliasing::SampleMask
                          : opt.aa == "analytic" ? AntiAliasing::Analytic
                                                 : AntiAliasing::SampleShading;
  textDesc.compositing = opt.compositing;
  textDesc.renderer = opt.renderer;
  auto text = createTextSystem(ctx, textDesc);
  if (!text) return fail(text.error());
  app.text = std::move(*text);
  std::printf("text renderer: %s (--renderer %s)\n", rendererName(textRenderer(*app.text)), rendererName(opt.renderer));
  setStemDarkening(*app.text, opt.darken);
  app.scripted = opt.frames > 0;
  if (Status s = addText(app); !s) return fail(s.error());
  FrameRing ring = createFrameRing(ctx, 2);

  if (headless) {
    for (uint32_t i = 0; i < opt.frames; ++i) {
      app.orbit = scriptedOrbit(i);
      Frame& frame = beginFrame(ctx, ring);
      recordFrame(ctx, frame, app);
      if (i + 1 == opt.frames) recordReadback(ctx, frame.cmd, app.target);
      submitFrame(ctx, ring, frame);
    }
    waitFrames(ctx, ring);
    Status written = writePng(opt.capture, ImageRGBA8{desc.width, desc.height, readPixels(ctx, app.target)});
    if (!written) return fail(written.error());
    std::printf("%s\n", opt.capture.c_str());
  } else {
    using Clock = std::chrono::steady_clock;
    auto last = Clock::now();
    Hold hold;
    uint32_t frameIndex = 0;
    for (;;) {
      const WindowInput input = pollWindow(*window);
      if (input.closeRequested) break;
      const auto now = Clock::now();
      const float dt = std::chrono::duration<float>(now - last).count();
      last = now;
      if (opt.frames) {
        // Scripted: frames 0..N-1, then hold the last (same pixels every present).
        app.orbit = scriptedOrbit(std::min(frameIndex, opt.frames - 1));
        if (opt.resizeWidth && frameIndex == opt.frames / 2) setWindowSize(*window, opt.resizeWidth, opt.resizeHeight);
        if (frameIndex >= opt.frames) {
          if (!keepHolding(hold, opt, ctx, *window, app.target)) break;
          std::this_thread::sleep_for(std::chrono::milliseconds(15));
        }
      } else {
        updateOrbit(app.orbit, input.orbit, dt);
      }

      Frame& frame = beginFrame(ctx, ring);
      acquireWindowImage(ctx, *window, ring, frame);
      const VkExtent2D fb = window->swapchain.extent;
      if (fb.width && (fb.width != app.target.desc.width || fb.height != app.target.desc.height)) {
        // Resized: a render target of the new size (the pipeline does not depend on it).
        waitFrames(ctx, ring);
        RenderTargetDesc d = app.target.desc;
        d.width = fb.width;
        d.height = fb.height;
        auto resized = createRenderTarget(ctx, d);
        if (resized) {
          destroyRenderTarget(ctx, app.target);
          app.target = *resized;
        }
      }
      const CpuTimer frameTimer;
      recordFrame(ctx, frame, app);
      app.lastFrameMs = frameTimer.elapsedMs();
      recordPresentCopy(ctx, frame.cmd, *window, app.target);
      presentFrame(ctx, ring, frame, *window);
      ++frameIndex;
    }
  }

  waitFrames(ctx, ring);
  destroyFrameRing(ctx, ring);
  destroyTextSystem(ctx, *app.text);
  destroySceneGpu(ctx, app.gpu);
  destroyRenderTarget(ctx, app.target);
  if (window) destroyWindow(ctx, *window);
  const uint32_t messages = ctx.validation ? ctx.validation->count : 0;
  destroyContext(ctx);
  if (window) shutdownWindowSystem();
  if (messages) {
    std::fprintf(stderr, "meshtext-scene-labels: %u validation message(s)\n", messages);
    return 3;
  }
  return 0;
}
