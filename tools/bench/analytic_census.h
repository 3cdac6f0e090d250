// meshtext-bench: where the analytic mode's time goes, counted on the CPU for a frame (the
// fragment shader's walk repeated: fragments, curves read, pixels the cell grid settles).
#pragma once

#include <cstdint>
#include <span>

#include "meshtext/glyph_tables.h"

namespace meshtext::bench {

struct AnalyticCensus {
  uint64_t pixels = 0;                         // of the canvas
  uint64_t fragments = 0;                      // shaded: quad pixels, less those the run's depth slice rejects
  uint64_t curves = 0;                         // curves read by the walks (own glyph and neighbours)
  uint64_t neighbourWalks = 0;                 // neighbour glyphs walked
  uint64_t settledFull = 0, settledEmpty = 0;  // own glyph settled by the cell grid
  uint64_t blocks = 0, settledBlocks = 0;      // 4x4 pixel blocks with a fragment of a run; every one settled
  uint64_t skipped = 0;                        // characters of runs that are not axis-aligned (not counted)
};

// HUD (axis-aligned) runs only; quads as the mesh shader makes them (bounds moved out by one
// pixel), the first quad of a run at a pixel taking it (later runs shade over earlier ones).
AnalyticCensus analyticCensus(const GlyphTables& tables, std::span<const gpu::GpuCharacter> characters,
                              std::span<const gpu::GpuRun> runs, uint32_t width, uint32_t height, bool cells);

}  // namespace meshtext::bench
