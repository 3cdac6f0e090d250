// libFuzzer target: bytes -> readBakedGlyphs (meshtext/baked_glyphs.h) against DejaVu Sans and
// against no font, and what is accepted installed into glyph tables. The input is a baked
// file as it is (meshtext-bake writes them; tests/fuzz/regressions/baked holds a valid one of
// the test suite's DejaVu Sans, the seed), read once as it is and once with its checksums
// made right (the format's FNV-1a 64 of each section and of the section table, where the
// table's offsets lie inside the input), so that mutations reach the checks behind them.
//
// Expected outcomes: the file accepted, or refused with an Error "fuzz-baked: byte N: what".
// Bugs (the process stops, libFuzzer keeps the input): a crash or sanitizer report, an Error
// that does not name the file and a byte, an accepted glyph whose glyphlets the GPU could not
// read safely (glyphlet_invariants.h), an accepted glyph that does not go into the tables.
#include "fuzz/fuzz_checks.h"
#include "fuzz/glyphlet_invariants.h"
#include "meshtext/text.h"
#include "support/fonts.h"

#include <vector>

namespace {

using namespace meshtext;

void put64(std::vector<uint8_t>& b, size_t at, uint64_t v) {
  for (int i = 0; i < 8; ++i) b[at + i] = uint8_t(v >> (8 * i));
}
uint64_t get64(const std::vector<uint8_t>& b, size_t at) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= uint64_t(b[at + i]) << (8 * i);
  return v;
}

// The input with every checksum recomputed (header 32 bytes, table entries of 24 at byte 32:
// count at +4, offset at +8, checksum at +16; record sizes as the header documents).
std::vector<uint8_t> withChecksums(std::span<const uint8_t> in) {
  constexpr size_t kTable = 32, kEntry = 24;
  constexpr uint64_t kRecord[kBakedSections] = {1, 36, 8, 4, 16, 24};
  std::vector<uint8_t> b(in.begin(), in.end());
  if (b.size() < kTable + kBakedSections * kEntry) return b;
  for (size_t i = 0; i < kBakedSections; ++i) {
    const size_t e = kTable + i * kEntry;
    const uint64_t count = uint64_t(b[e + 4]) | uint64_t(b[e + 5]) << 8 | uint64_t(b[e + 6]) << 16 |
                           uint64_t(b[e + 7]) << 24;
    const uint64_t offset = get64(b, e + 8), size = count * kRecord[i];
    if (offset <= b.size() && size <= b.size() - offset) put64(b, e + 16, fnv1a64(std::span(b).subspan(offset, size)));
  }
  put64(b, 24, fnv1a64(std::span(b).subspan(kTable, kBakedSections * kEntry)));
  return b;
}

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
  const std::span<const uint8_t> given(data, size);
  check(readBakedGlyphs(given, kName));
  const std::vector<uint8_t> bytes = withChecksums(given);
  MeshOptions options;
  options.tolerance = curveToleranceUnits(font->unitsPerEm);
  Expected<BakedGlyphs> baked = readBakedGlyphs(bytes, kName, &*font, &options);
  check(baked);
  if (!baked) return 0;
  GlyphTables tables;
  tables.cellGrids = tables.areaGrids = true;  // both grids of every accepted boundary, however far out
  FontSlot slot = addFont(tables, *font);
  if (installBakedGlyphs(tables, slot, *baked) != baked->glyphs.size())
    fuzz::bug("an accepted glyph was not installed");
  return 0;
}
