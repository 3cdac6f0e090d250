// SVG images against librsvg (svg_compare.h).
#include "support/svg_compare.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>

namespace meshtext::test {

Expected<OwnedTextSystem> createSvgTextSystem(Context& ctx, AntiAliasing aa, Renderer renderer, VkFormat format,
                                              Compositing compositing) {
  TextPipelineDesc pd;
  pd.colorFormat = format;
  pd.antiAliasing = aa;
  pd.renderer = renderer;  // Mesh by default: the corpus counts mesh draws and statistics
  pd.compositing = compositing;
  auto sys = createTextSystem(ctx, pd);
  if (!sys) return Error{sys.error()};
  return OwnedTextSystem(ctx, std::move(*sys));
}

const char* antiAliasingName(AntiAliasing aa) { return aa == AntiAliasing::Analytic ? "analytic" : "msaa4"; }

// One frame of the text system with `registry`, into an R8G8B8A8_UNORM 4x MSAA target on white.
Rendered renderFrame(Context& ctx, TextSystem& sys, Registry& registry, uint32_t width, uint32_t height,
                     PipelineStatsQuery* query, PipelineStats* stats, VkFormat format) {
  Rendered out;
  RenderTargetDesc desc{width, height, VK_SAMPLE_COUNT_4_BIT, format};
  auto target = createRenderTarget(ctx, desc);
  EXPECT_TRUE(target) << target.error();
  if (!target) return out;
  auto targetGuard = atScopeExit([&] { destroyRenderTarget(ctx, *target); });
  FrameRing ring = createFrameRing(ctx, 1);
  auto ringGuard = atScopeExit([&] { destroyFrameRing(ctx, ring); });
  TextView view;
  view.width = width;
  view.height = height;
  view.view = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
  view.projection = perspectiveVulkan(0.9f, float(width) / float(height), 0.1f, 100.0f);
  view.cameraPosition = glm::vec3(0, 0, 5);
  Frame& f = beginFrame(ctx, ring);
  prepareText(ctx, sys, registry, view);
  if (query) resetPipelineStats(ctx, f.cmd, *query);
  beginRendering(ctx, f.cmd, *target, ClearValues{});
  if (query) beginPipelineStats(ctx, f.cmd, *query);
  recordTextSystem(ctx, f, sys, view);
  if (query) endPipelineStats(ctx, f.cmd, *query);
  endRendering(ctx, f.cmd, *target);
  recordReadback(ctx, f.cmd, *target);
  out.commands = recordedCommands(f.cmd);
  submitFrame(ctx, ring, f);
  waitFrames(ctx, ring);
  if (query && stats) *stats = readPipelineStats(ctx, *query);
  out.image = {width, height, readPixels(ctx, *target)};
  out.stats = textStats(sys);
  return out;
}

// Edge pixels: the 3x3 neighbourhood is not flat (a neighbour more than 2/255 away in some
// channel) in either image. RGB only (both are opaque on white).
EdgeError compareImages(const ImageRGBA8& a, const ImageRGBA8& b) {
  const uint32_t w = a.width, h = a.height;
  auto px = [&](const ImageRGBA8& im, uint32_t x, uint32_t y, int c) {
    return int(im.pixels[(size_t(y) * w + x) * 4 + c]);
  };
  auto notFlat = [&](const ImageRGBA8& im, uint32_t x, uint32_t y) {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = int(x) + dx, ny = int(y) + dy;
        if (nx < 0 || ny < 0 || nx >= int(w) || ny >= int(h)) continue;
        for (int c = 0; c < 3; ++c)
          if (std::abs(px(im, nx, ny, c) - px(im, x, y, c)) > 2) return true;
      }
    return false;
  };
  EdgeError e;
  double sum = 0;
  uint32_t flat = 0, flatBad = 0;
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      int d[3], worst = 0;
      for (int c = 0; c < 3; ++c) worst = std::max(worst, d[c] = std::abs(px(a, x, y, c) - px(b, x, y, c)));
      if (notFlat(a, x, y) || notFlat(b, x, y)) {
        e.edgePixels++;
        sum += (d[0] + d[1] + d[2]) / (3 * 255.0);
      } else {
        flat++;
        flatBad += worst > 3;
      }
    }
  e.mean = e.edgePixels ? sum / e.edgePixels : 0;
  e.flatBad = flat ? double(flatBad) / flat : 0;
  return e;
}

PixelError compareAllPixels(const ImageRGBA8& a, const ImageRGBA8& b) {
  PixelError e;
  const size_t n = size_t(a.width) * a.height;
  if (n == 0 || a.pixels.size() != b.pixels.size()) return {1, 1};
  size_t bad = 0;
  for (size_t i = 0; i < n; ++i) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int d = std::abs(int(a.pixels[i * 4 + c]) - int(b.pixels[i * 4 + c]));
      e.mean += d / (3 * 255.0);
      worst = std::max(worst, d);
    }
    bad += worst > 25.5;
  }
  e.mean /= double(n);
  e.bad = double(bad) / double(n);
  return e;
}

Expected<ArtId> addTestSvg(TextSystem& sys, const std::string& path, size_t warnings) {
  std::vector<std::string> got;
  Expected<ArtId> art = addSystemSvg(sys, path, &got);
  if (art) {  // braces: EXPECT_EQ is an if-else of its own
    EXPECT_EQ(got.size(), warnings) << path << ": " << (got.empty() ? std::string() : got.front());
  }
  return art;
}

Expected<SvgComparison> compareWithRsvg(Context& ctx, TextSystem& sys, ArtId art, const std::string& path,
                                        uint32_t width, uint32_t height, double zoom, double cx, double cy,
                                        VkFormat format) {
  const ArtSlot& slot = systemArt(sys, art);
  Expected<Drawing> drawing = loadSvg(path);
  if (!drawing) return Error{drawing.error()};
  ArtPlacement p = fitViewBox(slot, width, height);
  if (zoom != 1) {
    p.scale = float(p.scale * zoom);
    p.x = float(width / 2.0 - p.scale * cx);
    p.y = float(height / 2.0 - p.scale * cy);
  }
  Registry registry;
  VectorArt& va = add<VectorArt>(registry, createEntity(registry));
  va.art = art;
  va.scale = p.scale;
  va.positionPx[0] = float(p.x + p.scale * slot.viewBox[0]);  // the viewBox's top-left corner
  va.positionPx[1] = float(p.y + p.scale * slot.viewBox[1]);
  SvgComparison c;
  c.got = renderFrame(ctx, sys, registry, width, height, nullptr, nullptr, format);
  // The drawing's box is the viewport: its width in px is the file's intrinsic width.
  Expected<ImageRGBA8> ref = rsvgReference(path, p.scale * slot.viewBox[2] / drawing->width, va.positionPx[0],
                                           va.positionPx[1], width, height);
  if (!ref) return Error{ref.error()};
  if (ref->width != width || ref->height != height) return Error{"rsvg-convert made an image of another size"};
  c.reference = std::move(*ref);
  c.edge = compareImages(c.got.image, c.reference);
  c.all = compareAllPixels(c.got.image, c.reference);
  return c;
}

void writeDiff(const std::string& base, const ImageRGBA8& got, const ImageRGBA8& ref) {
  ImageRGBA8 diff = got;
  for (size_t i = 0; i < diff.pixels.size(); ++i)
    diff.pixels[i] = i % 4 == 3 ? 255
                                : uint8_t(255 - std::min(255, 4 * std::abs(int(got.pixels[i]) - int(ref.pixels[i]))));
  (void)writePng(base + "_rendered.png", got);
  (void)writePng(base + "_reference.png", ref);
  (void)writePng(base + "_diff.png", diff);
}

// rsvg-convert of the whole document at `zoom` times its intrinsic size (px per px), placed
// with its top-left corner at canvas pixel (left, top) and cropped to the canvas. In the C
// locale (systemLanguage matches no language, as SvgOptions::languages empty).
Expected<ImageRGBA8> rsvgReference(const std::string& file, double zoom, double left, double top, uint32_t width,
                                   uint32_t height) {
  const std::string out = outputDir() + "/svg_ref_" +
                          std::to_string(std::hash<std::string>{}(file + std::to_string(zoom))) + ".png";
  char cmd[1024];
  std::snprintf(cmd, sizeof(cmd),
                "env -u LANGUAGE LC_ALL=C rsvg-convert -b white --zoom=%.6f --left=%.4fpx --top=%.4fpx "
                "--page-width=%upx --page-height=%upx '%s' -o '%s'",
                zoom, left, top, width, height, file.c_str(), out.c_str());
  if (std::system(cmd) != 0) return Error{std::string("rsvg-convert failed: ") + cmd};
  return readPng(out);
}

}  // namespace meshtext::test
