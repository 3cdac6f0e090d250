// Exact MSAA references: every sample of a pixel classified by the exact winding number of
// the original outlines (modules/text/src/winding.cpp), averaged as a box resolve does.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "meshtext/text.h"

namespace meshtext::test {

// An outline placed in the framebuffer: pixel = (originX + scale * x, originY - scale * y).
struct PlacedOutline {
  const Outline* outline;
  double scale, originX, originY;
};

// 0..255 "background" per pixel: 255 where no sample is inside any outline, 0 where all are.
std::vector<uint8_t> exactCoverage(uint32_t width, uint32_t height, VkSampleCountFlagBits samples,
                                   const std::vector<PlacedOutline>& placed);

struct CoverageDiff {
  uint32_t edgePixels = 0;       // reference pixels neither empty nor full
  uint32_t oneSample = 0;        // pixels off by exactly one sample
  uint32_t worse = 0;            // pixels off by more than one sample
  uint32_t inkPixels = 0;        // reference pixels fully covered
};
// Compares grey images (value 255 = background). Writes rendered, reference and diff PNGs
// as <outputDir>/<name>_*.png when `writeImages`.
CoverageDiff compareCoverage(const std::vector<uint8_t>& got, const std::vector<uint8_t>& ref, uint32_t width,
                             uint32_t height, VkSampleCountFlagBits samples, const std::string& name, bool writeImages);
void writeGray(const std::string& path, const std::vector<uint8_t>& gray, uint32_t width, uint32_t height);

// Red channel of an RGBA8 readback.
std::vector<uint8_t> redChannel(const std::vector<uint8_t>& rgba);

}  // namespace meshtext::test
