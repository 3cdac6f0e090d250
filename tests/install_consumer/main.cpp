// Builds the ')' glyph of DESIGN.md into glyph tables through the installed package and
// prints what it got; exits non-zero if anything is off.
#include <cstdio>

#include "meshtext/text.h"

int main() {
  meshtext::GlyphTables tables;
  const meshtext::GlyphletMesh g = meshtext::buildGlyphlets(meshtext::parenMesh());
  const uint32_t base = meshtext::appendFont(tables, {&g, 1}, 1, meshtext::kParenUnitsPerEm);
  std::printf("consumer: base=%u glyphlets=%zu triangles=%zu\n", base, g.glyphlets.size(), g.triangles.size());
  return base == 0 && g.glyphlets.size() == 1 && g.triangles.size() == 10 ? 0 : 1;
}
