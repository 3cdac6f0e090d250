// The edge error of an image of text against a reference image, on the encoded values users
// see (meshtext/reference.h "Edge error" defines each figure), and the compositing that makes
// a reference image from coverage.
//
// Why per partial pixel: interior and background pixels agree in any renderer, so an average
// over the whole image shrinks with the amount of ink; the partial pixels of the reference
// are the pixels anti-aliasing decides. Their neighbours are in the set too, so that ink a
// renderer puts next to the reference's edge (a pixel the reference has empty or full) counts.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "meshtext/reference.h"

namespace meshtext {

namespace {

// The channel of largest |fg - bg| among those the images have (alpha excluded for RGBA).
uint32_t contrastChannel(const TextColors& colors, uint32_t channels) {
  uint32_t best = 0;
  for (uint32_t c = 1; c < std::min(channels, 3u); ++c)
    if (std::abs(colors.fg[c] - colors.bg[c]) > std::abs(colors.fg[best] - colors.bg[best])) best = c;
  return best;
}

Status checkImages(const ImageView8& ours, const ImageView8& ref) {
  for (const ImageView8* v : {&ours, &ref}) {
    const char* name = v == &ours ? "the image" : "the reference";
    if (v->channels != 1 && v->channels != 4)
      return Error{std::string("edgeError: ") + name + " has " + std::to_string(v->channels) +
                   " channels; 1 (luminance) or 4 (RGBA) are read"};
    if (v->pixels.size() != size_t(v->width) * v->height * v->channels)
      return Error{std::string("edgeError: ") + name + " holds " + std::to_string(v->pixels.size()) + " bytes, not " +
                   std::to_string(v->width) + " x " + std::to_string(v->height) + " x " + std::to_string(v->channels)};
  }
  if (ours.width != ref.width || ours.height != ref.height || ours.channels != ref.channels)
    return Error{"edgeError: the image is " + std::to_string(ours.width) + " x " + std::to_string(ours.height) + " x " +
                 std::to_string(ours.channels) + ", the reference " + std::to_string(ref.width) + " x " +
                 std::to_string(ref.height) + " x " + std::to_string(ref.channels)};
  return Ok{};
}

// 1 for the partial pixels of the reference and their 8 neighbours.
std::vector<uint8_t> edgeSet(const ImageView8& ref, uint32_t channel, uint8_t bg, uint8_t fg, uint32_t& partial) {
  const uint32_t w = ref.width, h = ref.height;
  std::vector<uint8_t> set(size_t(w) * h, 0);
  partial = 0;
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      const uint8_t v = ref.pixels[(size_t(y) * w + x) * ref.channels + channel];
      if (v == bg || v == fg) continue;
      partial++;
      for (uint32_t yy = y ? y - 1 : 0; yy <= std::min(h - 1, y + 1); ++yy)
        for (uint32_t xx = x ? x - 1 : 0; xx <= std::min(w - 1, x + 1); ++xx) set[size_t(yy) * w + xx] = 1;
    }
  return set;
}

}  // namespace

Expected<EdgeError> edgeError(const ImageView8& ours, const ImageView8& ref, const TextColors& colors) {
  if (Status s = checkImages(ours, ref); !s) return Error{s.error()};
  const uint32_t ch = contrastChannel(colors, ref.channels);
  const uint8_t bg = colors.bg[ch], fg = colors.fg[ch];
  if (fg == bg) return Error{"edgeError: text and background have the same colour; there is no ink to compare"};
  const double contrast = std::abs(double(fg) - double(bg));
  EdgeError e;
  const std::vector<uint8_t> set = edgeSet(ref, ch, bg, fg, e.partialPixels);
  std::vector<double> diffs;
  double sum = 0, ourInk = 0, refInk = 0;
  for (size_t i = 0; i < set.size(); ++i) {
    const int o = ours.pixels[i * ours.channels + ch], r = ref.pixels[i * ref.channels + ch];
    ourInk += std::abs(o - bg) / contrast;
    refInk += std::abs(r - bg) / contrast;
    if (!set[i]) continue;
    const double d = std::abs(o - r) / contrast;
    diffs.push_back(d);
    sum += d;
  }
  if (refInk == 0) return Error{"edgeError: the reference image has no ink (every pixel is the background)"};
  e.inkRatio = ourInk / refInk;
  e.edgePixels = uint32_t(diffs.size());
  if (diffs.empty()) return e;
  e.maeEdge = sum / std::max(1u, e.partialPixels);
  std::sort(diffs.begin(), diffs.end());
  const size_t rank = size_t(std::ceil(0.99 * double(diffs.size())));  // nearest rank, 1-based
  e.p99 = diffs[std::max<size_t>(rank, 1) - 1];
  e.max = diffs.back();
  return e;
}

std::vector<uint8_t> compositeCoverage(const CoverageImage& coverage, const TextColors& colors, uint32_t channels) {
  std::vector<uint8_t> out(coverage.coverage.size() * channels);
  for (size_t i = 0; i < coverage.coverage.size(); ++i) {
    const double c = std::clamp(double(coverage.coverage[i]), 0.0, 1.0);
    for (uint32_t k = 0; k < channels; ++k)
      out[i * channels + k] = uint8_t(std::lround(colors.bg[k] + c * (double(colors.fg[k]) - colors.bg[k])));
  }
  return out;
}

std::string formatEdgeError(const EdgeError& e) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "mae_edge=%.4f p99=%.4f max=%.4f ink_ratio=%.4f edge_pixels=%u", e.maeEdge, e.p99,
                e.max, e.inkRatio, e.edgePixels);
  return buf;
}

}  // namespace meshtext
