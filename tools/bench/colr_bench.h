// meshtext-bench --colr (colr_bench.cpp): the effects scene in a COLRv0 colour font made from the
// bench's font, against the same components in the plain font.
#pragma once

#include <string>
#include <vector>

#include "effects_bench.h"
#include "meshtext/engine.h"
#include "meshtext/text.h"

namespace meshtext {

// The effects bench's settings; its effects (the effects bench's names, "none" when empty) are
// drawn in both fonts.
struct ColrBenchOptions {
  EffectsBenchOptions scene;
  std::string json, command;  // json: a file for the results ("" none); command: the bench's arguments
};
// Prints a table on stdout (progress on stderr); 1 on a font, target or file error, or when a
// frame left glyphs waiting for the glyph budget or drew no colour glyph in the colour font.
int colrBench(Context& ctx, const ColrBenchOptions& options);

// The colour font of --colr: `path` with COLR and CPAL tables added (meshtext/colr_font.h) that make
// every character of the bench's line but the space a colour glyph of 3 layers, bottom first:
// U+25CF BLACK CIRCLE in palette entry k % 4, the character's own glyph in entry (k + 2) % 4, and
// U+00B7 MIDDLE DOT in the text colour (k: the character's index among the line's distinct
// characters; one palette of 4 opaque colours). Errors name the font and the missing code points.
Expected<std::vector<uint8_t>> makeBenchColorFont(const std::string& path);

}  // namespace meshtext
