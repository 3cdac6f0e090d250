#include "support/coverage.h"

#include <algorithm>
#include <cmath>

#include "support/vk_test.h"

namespace meshtext::test {

PixelBounds pixelBounds(const PlacedOutline& p) {
  PixelBounds b{1e300, 1e300, -1e300, -1e300};
  for (const Contour& c : p.outline->contours)
    for (const Segment& s : c.segments)
      for (int k = 0; k <= (s.kind == Segment::Line ? 1 : s.kind == Segment::Quadratic ? 2 : 3); ++k) {
        const double px = p.originX + p.scale * s.p[k].x, py = p.originY - p.scale * s.p[k].y;
        b = {std::min(b.x0, px), std::min(b.y0, py), std::max(b.x1, px), std::max(b.y1, py)};
      }
  return b;
}

double distanceToOutline(const PlacedOutline& p, double x, double y) {
  return distanceToOutline(
      *p.outline, [&](Vec2 l) { return Vec2{p.originX + p.scale * l.x, p.originY - p.scale * l.y}; }, x, y);
}

std::vector<uint8_t> exactCoverage(uint32_t width, uint32_t height, VkSampleCountFlagBits samples,
                                   const std::vector<PlacedOutline>& placed) {
  const auto locations = standardSampleLocations(samples);
  const uint32_t n = uint32_t(locations.size());
  std::vector<uint32_t> masks(size_t(width) * height, 0);
  for (const PlacedOutline& p : placed) {
    const auto [x0, y0, x1, y1] = pixelBounds(p);
    const int ix0 = std::max(0, int(std::floor(x0))), ix1 = std::min(int(width) - 1, int(std::ceil(x1)));
    const int iy0 = std::max(0, int(std::floor(y0))), iy1 = std::min(int(height) - 1, int(std::ceil(y1)));
    for (int y = iy0; y <= iy1; ++y)
      for (int x = ix0; x <= ix1; ++x)
        for (uint32_t s = 0; s < n; ++s) {
          const double px = x + locations[s][0], py = y + locations[s][1];
          if (insideOutline(*p.outline, Vec2{(px - p.originX) / p.scale, (p.originY - py) / p.scale}))
            masks[size_t(y) * width + x] |= 1u << s;
        }
  }
  std::vector<uint8_t> out(masks.size());
  for (size_t i = 0; i < masks.size(); ++i) {
    const int inside = __builtin_popcount(masks[i]);
    out[i] = uint8_t(std::lround(255.0 * (n - inside) / n));
  }
  return out;
}

void writeGray(const std::string& path, const std::vector<uint8_t>& g, uint32_t width, uint32_t height) {
  ImageRGBA8 img{width, height, {}};
  img.pixels.reserve(g.size() * 4);
  for (uint8_t v : g) img.pixels.insert(img.pixels.end(), {v, v, v, 255});
  (void)writePng(path, img);
}

CoverageDiff compareCoverage(const std::vector<uint8_t>& got, const std::vector<uint8_t>& ref, uint32_t width,
                             uint32_t height, VkSampleCountFlagBits samples, const std::string& name,
                             bool writeImages) {
  CoverageDiff d;
  const int oneSample = int(std::lround(255.0 / double(samples)));
  std::vector<uint8_t> diff(ref.size(), 255);
  for (size_t i = 0; i < ref.size() && i < got.size(); ++i) {
    if (ref[i] != 255 && ref[i] != 0) d.edgePixels++;
    if (ref[i] == 0) d.inkPixels++;
    const int e = std::abs(int(got[i]) - int(ref[i]));
    if (e > 1) diff[i] = uint8_t(255 - std::min(255, 4 * e));
    if (e > oneSample + 1) d.worse++;
    else if (e > 1) d.oneSample++;
  }
  if (writeImages) {
    const std::string base = outputDir() + "/" + name;
    writeGray(base + "_rendered.png", got, width, height);
    writeGray(base + "_reference.png", ref, width, height);
    writeGray(base + "_diff.png", diff, width, height);
  }
  return d;
}

std::vector<uint8_t> redChannel(const std::vector<uint8_t>& rgba) {
  std::vector<uint8_t> r(rgba.size() / 4);
  for (size_t i = 0; i < r.size(); ++i) r[i] = rgba[4 * i];
  return r;
}

}  // namespace meshtext::test
