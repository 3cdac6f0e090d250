// libFuzzer target: bytes -> readBakedGlyphs (meshtext/baked_glyphs.h) against DejaVu Sans and
// against no font, and what is accepted installed into glyph tables. The input is a baked
// file as it is (meshtext-bake writes them; tests/fuzz/regressions/baked holds a valid one of
// the test suite's DejaVu Sans, the seed).
//
// Expected outcomes: the file accepted, or refused with an Error "fuzz-baked: byte N: what".
// Bugs (the process stops, libFuzzer keeps the input): a crash or sanitizer report, an Error
// that does not name the file and a byte, an accepted glyph whose glyphlets the GPU could not
// read safely (glyphlet_invariants.h), an accepted glyph that does not go into the tables.
#include "fuzz/fuzz_checks.h"
#include "fuzz/glyphlet_invariants.h"
#include "meshtext/text.h"
#include "support/fonts.h"

namespace {

using namespace meshtext;

const char* const kName = "fuzz-baked";

void check(const Expected<BakedGlyphs>& baked) {
  if (!baked) return fuzz::expectNamed(baked.error(), std::string(kName) + ": byte ");
  for (const BakedGlyph& g : baked.value().glyphs) {
    const std::string problem = test::glyphletProblem(g.mesh);
    if (!problem.empty()) fuzz::bug("glyph " + std::to_string(g.id) + ": " + problem);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static Expected<Font> font = loadFont(test::fonts::kDejaVuSans);
  if (!font) fuzz::bug("the fuzz target's font: " + font.error());
  const std::span<const uint8_t> bytes(data, size);
  check(readBakedGlyphs(bytes, kName));
  MeshOptions options;
  options.tolerance = curveToleranceUnits(font->unitsPerEm);
  Expected<BakedGlyphs> baked = readBakedGlyphs(bytes, kName, &*font, &options);
  check(baked);
  if (!baked) return 0;
  GlyphTables tables;
  FontSlot slot = addFont(tables, *font);
  if (installBakedGlyphs(tables, slot, *baked) != baked->glyphs.size()) fuzz::bug("an accepted glyph was not installed");
  return 0;
}
