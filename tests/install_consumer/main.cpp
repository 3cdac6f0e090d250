// Builds glyphs into glyph tables through the installed package (headless: meshtext::text
// only) and prints what it got; exits non-zero if anything is off. It also calls a Vulkan
// prototype of its own, after meshtext's headers have included vulkan.h: that compiles only if
// the package leaves the prototypes to its users (VK_NO_PROTOTYPES stays meshtext's).
#include <cstdio>

#include "meshtext/text.h"

int main() {
  using namespace meshtext;
  uint32_t apiVersion = 0;
  if (vkEnumerateInstanceVersion(&apiVersion) != VK_SUCCESS || VK_API_VERSION_MAJOR(apiVersion) != 1) {
    std::printf("consumer: vkEnumerateInstanceVersion failed (version %u)\n", apiVersion);
    return 1;
  }
  std::printf("consumer: the loader offers Vulkan 1.%u\n", VK_API_VERSION_MINOR(apiVersion));
  // A unit square with a quadratic bump on top, font units (unitsPerEm 1000).
  Outline o;
  Contour c;
  c.segments.push_back({Segment::Line, {{0, 0}, {1000, 0}}});
  c.segments.push_back({Segment::Line, {{1000, 0}, {1000, 1000}}});
  c.segments.push_back({Segment::Quadratic, {{1000, 1000}, {500, 1400}, {0, 1000}}});
  c.segments.push_back({Segment::Line, {{0, 1000}, {0, 0}}});
  o.contours.push_back(c);
  Expected<GlyphMesh> mesh = buildGlyphMesh(o);
  if (!mesh) {
    std::printf("consumer: %s\n", mesh.error().c_str());
    return 1;
  }
  const GlyphletMesh g = buildGlyphlets(*mesh);
  GlyphTables tables;
  const uint32_t base = appendFont(tables, {&g, 1}, 1, 1000.0);
  std::printf("consumer: base=%u glyphlets=%zu triangles=%zu entries=%zu\n", base, g.glyphlets.size(),
              g.triangles.size(), tables.entries.size());
  return base == 0 && g.glyphlets.size() == 1 && !g.triangles.empty() && tables.entries.size() == 1 ? 0 : 1;
}
