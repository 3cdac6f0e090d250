// A renderer's image of a run against FreeType's exact-area coverage of the same unhinted
// outlines at the same pen positions (areaCoverage at 16x), composited in encoded values.
#include <algorithm>
#include <cmath>

#include "meshtext/reference.h"

namespace meshtext {

Expected<std::vector<OutlinePlacement>> placeRun(const RunPlacement& run, std::vector<Outline>& outlines,
                                                 double radians) {
  if (!run.font || run.font->unitsPerEm == 0) return Error{"placeRun: no font"};
  if (run.glyphIds.size() != run.characters.size())
    return Error{"placeRun: " + std::to_string(run.glyphIds.size()) + " glyph ids for " +
                 std::to_string(run.characters.size()) + " characters"};
  // Outlines first, so that the placements can point into the finished vector.
  outlines.clear();
  for (size_t i = 0; i < run.glyphIds.size(); ++i) {
    Expected<GlyphOutline> g = loadGlyphOutline(*run.font, run.glyphIds[i]);
    if (!g) return Error{"character " + std::to_string(i) + ": " + g.error()};
    outlines.push_back(std::move(g->outline));
  }
  const double k = run.sizePx / run.font->unitsPerEm, c = std::cos(radians), s = std::sin(radians);
  std::vector<OutlinePlacement> placed;
  for (size_t i = 0; i < outlines.size(); ++i) {
    // The pen, em with y up, turned with the run about its origin, then y flipped.
    const double px = run.sizePx * run.characters[i].pen.x, py = run.sizePx * run.characters[i].pen.y;
    const double ox = run.originX + c * px - s * py, oy = run.originY - (s * px + c * py);
    placed.push_back({&outlines[i], glyphPlacement(k, ox, oy, radians)});
  }
  return placed;
}

TextColors textColors(const float srgb[4], const float background[3]) {
  TextColors c;
  for (int k = 0; k < 3; ++k) {
    const double bg = 255.0 * std::clamp(background[k], 0.0f, 1.0f), fg = 255.0 * std::clamp(srgb[k], 0.0f, 1.0f);
    c.bg[k] = uint8_t(std::lround(bg));
    c.fg[k] = uint8_t(std::lround(bg + std::clamp(srgb[3], 0.0f, 1.0f) * (fg - bg)));
  }
  c.bg[3] = c.fg[3] = 255;
  return c;
}

Expected<EdgeError> compareWithFreetype(const RunPlacement& run, const ImageRGBA8& ours, const TextColors& colors,
                                        const std::string& referencePng) {
  std::vector<Outline> outlines;
  Expected<std::vector<OutlinePlacement>> placed = placeRun(run, outlines);
  if (!placed) return Error{placed.error()};
  Expected<CoverageImage> coverage = areaCoverage(*placed, ours.width, ours.height);
  if (!coverage) return Error{coverage.error()};
  const ImageRGBA8 reference{ours.width, ours.height, compositeCoverage(*coverage, colors, 4)};
  if (Status written = writePng(referencePng, reference); !written) return Error{written.error()};
  return edgeError({ours.pixels, ours.width, ours.height, 4}, {reference.pixels, ours.width, ours.height, 4}, colors);
}

}  // namespace meshtext
