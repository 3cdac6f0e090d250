// meshtext baked glyphs — glyphs built ahead of time (the tool meshtext-bake) and stored in a
// file, so that a program draws them without building them, and a build without the glyph
// builder (MESHTEXT_GLYPH_BUILDER=OFF: no CGAL, GMP or MPFR) draws text at all
// (gpu/baked_glyphs.cpp; docs/DESIGN.md §2 "Baked glyphs").
//
// The file, version 1. Every number little-endian; offsets and sizes in bytes from the file's
// start; every section starts on a multiple of 8.
//
//   header (32 bytes)
//     0  char[8]  magic "MTGLYPHS"
//     8  u32      version (1)
//    12  u32      section count (kBakedSections: 6)
//    16  u64      file size
//    24  u64      FNV-1a 64 (meshtext/glyph.h, fnv1a64) of the section table
//   section table: per section (24 bytes)
//     0  char[4]  tag          4  u32  record count      8  u64  offset
//    16  u64      FNV-1a 64 of the section's bytes (its size: record count x record size)
//   sections, in this order:
//     "FONT" 1 record of its own size (size = the section's record count, in bytes): the
//            font's identity (FontIdentity) and the build options:
//              u32 unitsPerEm, u32 glyphCount, u32 faceIndex, u32 axis count n,
//              u64 file size, u64 file hash, f64 tolerance (MeshOptions, font units),
//              i32 maxSplitRounds, u32 family length f, u32 style length s, u32 0,
//              i32 coordinates[n], char family[f], char style[s]
//     "GLYF" per glyph (36 bytes), ids strictly increasing: u32 glyph id, then first and count
//            of its vertices, triangles, glyphlets and boundary curves in the sections below
//     "VERT" per vertex (8 bytes): f32 x, y (glyph-local font units)
//     "TRIS" per triangle (4 bytes): the triangle word (gpu::packTriangle; local indices)
//     "GLTS" per glyphlet (16 bytes): GpuGlyphlet with vertexBase / triangleBase relative to
//            its glyph's first vertex / triangle
//     "BNDY" per boundary curve (24 bytes): f32 a.x, a.y, c.x, c.y, b.x, b.y
//
// A glyph is what buildSlotGlyph gives (GlyphletMesh): loading puts it into the tables with
// installGlyph, so a baked glyph's tables are the bytes of the same glyph built.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "meshtext/glyph.h"
#include "meshtext/glyph_tables.h"
#include "meshtext/text_system.h"

namespace meshtext {

constexpr uint32_t kBakedVersion = 1;
constexpr uint32_t kBakedSections = 6;

struct BakedGlyph {
  uint32_t id = 0;
  GlyphletMesh mesh;
};

struct BakedGlyphs {
  FontIdentity font;
  uint32_t unitsPerEm = 0, glyphCount = 0;
  MeshOptions options;
  std::vector<BakedGlyph> glyphs;  // ids strictly increasing
};

// The file's bytes for `baked` (its glyphs sorted by id, no id twice).
std::vector<uint8_t> writeBakedGlyphs(const BakedGlyphs& baked);

// Reads and checks a baked file: header, version, section table and checksums, the counts,
// every glyph's ranges inside its sections, glyphlet sizes (MT_GLYPHLET_MAX_*) and triangle
// words (indices inside their glyphlet, type 0-2, paint 0), finite coordinates; then, when
// `font` is given, its identity and units against the file's, and `options` against the
// file's. An Error "name: byte N: what" names the file (`name`), the byte offset and what
// was wrong; never a crash, whatever the bytes.
Expected<BakedGlyphs> readBakedGlyphs(std::span<const uint8_t> bytes, const std::string& name,
                                      const Font* font = nullptr, const MeshOptions* options = nullptr);

// Builds the listed glyphs of `font` (the glyph builder: not in a MESHTEXT_GLYPH_BUILDER=OFF
// build, where every glyph is an Error) for a baked file. A glyph that cannot be built is
// left out and reported in `errors`.
BakedGlyphs bakeGlyphs(const Font& font, const MeshOptions& options, std::span<const uint32_t> glyphIds,
                       std::vector<GlyphBuildError>* errors);

// Puts the baked glyphs into a slot of the glyph tables: those not built yet (state 0 or
// waiting) are installed as if built now; built or failed ones are left as they are. Returns
// how many went in.
uint32_t installBakedGlyphs(GlyphTables& tables, FontSlot& slot, const BakedGlyphs& baked);

// Reads `path` (readBakedGlyphs against the system's font and its build options) and installs
// its glyphs into the font's slot; the next prepareText uploads them. Glyphs the file lacks
// are built on first use as before (or, without the glyph builder, draw nothing and are
// reported by glyphBuildErrors). An Error names the file and what was wrong, and loads
// nothing. Returns the glyphs installed.
Expected<uint32_t> loadBakedGlyphs(TextSystem& system, FontId font, const std::string& path);

}  // namespace meshtext
