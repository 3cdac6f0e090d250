// SVG images against librsvg (tests/vector): one frame of the text system into a UNORM 4x MSAA
// target on white, rsvg-convert's rendering of the same file at the same place, and the
// comparison of the two.
//
// The comparison. rsvg-convert (cairo) blends in sRGB-encoded, premultiplied 8-bit values with
// exact-area anti-aliasing; our side renders into an R8G8B8A8_UNORM target (not SRGB) with
// sRGB-encoded premultiplied colours, so both blend in the same space. The measure is the
// mean absolute error per channel, 0..1, over edge pixels: pixels whose 3x3 neighbourhood is
// not flat in either image (some neighbour differs from the pixel by more than 2/255 in some
// channel). Flat areas are checked apart: the fraction of them off by more than 3/255.
#pragma once

#include <string>

#include "meshtext/reference.h"
#include "meshtext/text.h"
#include "support/vk_test.h"

namespace meshtext::test {

// The mean absolute error per channel over edge pixels (0..1) a file may have against
// rsvg-convert. With analytic anti-aliasing, the exact area of each pixel as cairo's: 0.02,
// what is left being the two renderers' own curve flattening and 8-bit rounding. Through 4x
// MSAA: 0.04, for coverage comes in quarter steps (a pixel that a straight edge cuts is off by
// 1/16 on average, by up to 1/8).
constexpr double kSvgAnalyticTolerance = 0.02;
constexpr double kSvgMsaaTolerance = 0.04;
constexpr double svgTolerance(AntiAliasing aa) {
  return aa == AntiAliasing::Analytic ? kSvgAnalyticTolerance : kSvgMsaaTolerance;
}
constexpr double kSvgFlatTolerance = 0.005;  // fraction of flat pixels allowed off by more than 3/255

struct Rendered {
  ImageRGBA8 image;
  TextStats stats;
  CommandCounts commands;
};

// A text system for SVG comparisons: an R8G8B8A8_UNORM target (blending sRGB-encoded values,
// as cairo does) and `aa`. Destroyed on every way out (a failed assertion too: the validation
// layer reports what a test leaves behind at device destruction).
struct OwnedTextSystem {
  Context* ctx = nullptr;
  TextSystemPtr system;
  OwnedTextSystem(Context& c, TextSystemPtr s) : ctx(&c), system(std::move(s)) {}
  OwnedTextSystem(OwnedTextSystem&& o) = default;
  OwnedTextSystem& operator=(OwnedTextSystem&&) = delete;
  ~OwnedTextSystem() {
    if (system) destroyTextSystem(*ctx, *system);
  }
  TextSystem& operator*() const { return *system; }
};
Expected<OwnedTextSystem> createSvgTextSystem(Context& ctx, AntiAliasing aa, Renderer renderer = Renderer::Mesh,
                                              VkFormat format = VK_FORMAT_R8G8B8A8_UNORM,
                                              Compositing compositing = Compositing::Srgb);
// "msaa4" or "analytic", as the tests print it.
const char* antiAliasingName(AntiAliasing aa);

// One frame of the text system with `registry`, into an R8G8B8A8_UNORM 4x MSAA target on white.
Rendered renderFrame(Context& ctx, TextSystem& sys, Registry& registry, uint32_t width, uint32_t height,
                     PipelineStatsQuery* query = nullptr, PipelineStats* stats = nullptr,
                     VkFormat format = VK_FORMAT_R8G8B8A8_UNORM);

struct EdgeError {
  double mean = 0;  // 0..1 per channel
  uint32_t edgePixels = 0;
  double flatBad = 0;  // fraction of flat pixels off by more than 3/255
};
// RGB only (both images are opaque on white).
EdgeError compareImages(const ImageRGBA8& a, const ImageRGBA8& b);

// Every pixel (gradients: the inside of shapes matters as much as their edges): the mean
// absolute error per channel, 0..1, and the fraction of pixels with a channel off by more
// than 0.1.
struct PixelError {
  double mean = 0;
  double bad = 0;
};
PixelError compareAllPixels(const ImageRGBA8& a, const ImageRGBA8& b);

// addSystemSvg of a test file that must load with `warnings` warnings (checked, the first one
// printed where the count differs).
Expected<ArtId> addTestSvg(TextSystem& sys, const std::string& path, size_t warnings);

// One drawing of `sys` (`art`, loaded from `path`) rendered on a width x height canvas and
// rsvg-convert's rendering of the same file at the same place: the drawing's viewport fitted
// to the canvas (fitViewBox) times `zoom`, centred on user point (cx, cy) when zoom > 1, into
// a target of `format` (the system's).
struct SvgComparison {
  Rendered got;
  ImageRGBA8 reference;
  EdgeError edge;
  PixelError all;
};
Expected<SvgComparison> compareWithRsvg(Context& ctx, TextSystem& sys, ArtId art, const std::string& path,
                                        uint32_t width, uint32_t height, double zoom = 1, double cx = 0, double cy = 0,
                                        VkFormat format = VK_FORMAT_R8G8B8A8_UNORM);

// base + "_rendered.png", "_reference.png" and "_diff.png" (4x the difference, inverted).
void writeDiff(const std::string& base, const ImageRGBA8& got, const ImageRGBA8& ref);

// rsvg-convert of the whole document at `zoom` times its intrinsic size (px per px), placed
// with its top-left corner at pixel (left, top) of a width x height page on white, in the C
// locale (systemLanguage matches no language, as SvgOptions::languages empty).
Expected<ImageRGBA8> rsvgReference(const std::string& file, double zoom, double left, double top, uint32_t width,
                                   uint32_t height);

}  // namespace meshtext::test
