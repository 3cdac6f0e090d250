// Join variants: a character's glyph minus the glyphs of the next characters of its run that
// overlap it (meshtext/glyph_tables.h, docs/DESIGN.md §1 "Overlapping glyphs").
//
//   A overlaps B            A' = A \ B                 A' + B = A u B, and A' and B are disjoint
//   +------+                +----+                     (the analytic path sums their areas)
//   |  A +-+----+           |  A'|+-----+
//   |    | |  B |    ->     |    ||  B  |
//   +----+-+    |           +----+|     |
//        +------+                 +-----+
//
// The difference is resolved like any glyph (fill-region resolution, CDT, glyphlets): A's
// resolved boundary plus B's reversed, filled where the winding number is above 0. Both
// boundaries bound regions of winding 0 or 1, so the sum is 1 exactly in A and not in B.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "meshtext/glyph_tables.h"

namespace meshtext {

namespace {

using Neighbour = GlyphOperand;

bool hasInk(const gpu::GpuGlyphEntry& e) { return e.bandCount != 0 && e.bounds.z > e.bounds.x; }

// Whether b's bounds, placed by n, overlap a's with some area (bounds that only touch do not).
bool boundsOverlap(const gpu::GpuGlyphEntry& a, const gpu::GpuGlyphEntry& b, const Neighbour& n) {
  const float x0 = n.offset.x + n.scale * b.bounds.x, x1 = n.offset.x + n.scale * b.bounds.z;
  const float y0 = n.offset.y + n.scale * b.bounds.y, y1 = n.offset.y + n.scale * b.bounds.w;
  return x0 < a.bounds.z && x1 > a.bounds.x && y0 < a.bounds.w && y1 > a.bounds.y;
}

template <class T>
void appendBits(std::string& key, const T& v) {
  key.append(reinterpret_cast<const char*>(&v), sizeof(v));
}

Segment quadraticSegment(gpu::vec2 a, gpu::vec2 c, gpu::vec2 b) {
  Segment s;
  s.kind = Segment::Quadratic;
  s.p[0] = {a.x, a.y};
  s.p[1] = {c.x, c.y};
  s.p[2] = {b.x, b.y};
  return s;
}

// The pieces as an outline of one-segment contours (the resolver and the area need no chains).
Outline piecesOutline(const std::vector<BoundaryCurve>& curves) {
  Outline o;
  for (const BoundaryCurve& c : curves) o.contours.push_back({{quadraticSegment(c.a, c.c, c.b)}});
  return o;
}

}  // namespace

Expected<GlyphletMesh> glyphDifference(const GlyphTables& tables, uint32_t glyph, std::span<const GlyphOperand> minus,
                                       bool& overlapped) {
  thread_local std::vector<BoundaryCurve> curves;
  glyphBoundary(tables, glyph, curves);
  Outline o = piecesOutline(curves);
  const double before = outlineArea(o);
  o.fill = FillRule::Positive;
  for (const Neighbour& n : minus) {
    glyphBoundary(tables, n.glyph, curves);
    auto at = [&](gpu::vec2 p) { return gpu::vec2{n.offset.x + n.scale * p.x, n.offset.y + n.scale * p.y}; };
    for (const BoundaryCurve& c : curves) o.contours.push_back({{quadraticSegment(at(c.b), at(c.c), at(c.a))}});
  }
  const double unitsPerEm = 1.0 / double(tables.entries[glyph].invUnitsPerEm);
  MeshOptions options;
  options.tolerance = curveToleranceUnits(unitsPerEm);
  Expected<GlyphMesh> mesh = buildGlyphMesh(o, options);
  if (!mesh) return Error{mesh.error()};
  const double after = outlineArea(piecesOutline(mesh->boundary));
  overlapped = before - after > 1e-5 * before;
  return buildGlyphlets(*mesh);
}

void glyphBoundary(const GlyphTables& tables, uint32_t globalIndex, std::vector<BoundaryCurve>& out) {
  out.clear();
  const gpu::GpuGlyphEntry& e = tables.entries[globalIndex];
  // A curve is listed in every band it reaches, twice (by right end, by left end), and records
  // the lowest: take it from that band's first list.
  for (uint32_t b = 0; b < e.bandCount; ++b) {
    const gpu::GpuBand& band = tables.bands[e.firstBand + b];
    for (uint32_t k = 0; k < band.curveCount; ++k) {
      const gpu::GpuCurve& c = tables.curves[band.firstCurve + k];
      if (c.firstBand == b) out.push_back({c.a, c.c, c.b});
    }
  }
}

uint32_t applyJoinVariants(GlyphTables& tables, JoinVariants& variants, std::span<gpu::GpuCharacter> characters) {
  uint32_t changed = 0;
  Neighbour minus[MT_ANALYTIC_NEIGHBOURS];
  for (size_t i = 0; i < characters.size(); ++i) {
    gpu::GpuCharacter& ci = characters[i];
    const gpu::GpuGlyphEntry a = tables.entries[ci.glyph];
    if (!hasInk(a)) continue;
    uint32_t count = 0;
    for (size_t j = i + 1; j <= i + MT_ANALYTIC_NEIGHBOURS && j < characters.size(); ++j) {
      const gpu::GpuCharacter& cj = characters[j];
      const gpu::GpuGlyphEntry& b = tables.entries[cj.glyph];
      if (!hasInk(b)) continue;
      const Neighbour n{cj.glyph,
                        {(cj.pen.x - ci.pen.x) / a.invUnitsPerEm, (cj.pen.y - ci.pen.y) / a.invUnitsPerEm},
                        b.invUnitsPerEm / a.invUnitsPerEm};
      if (boundsOverlap(a, b, n)) minus[count++] = n;
    }
    if (count == 0) continue;
    std::string& key = variants.key;
    key.clear();
    appendBits(key, ci.glyph);
    for (uint32_t k = 0; k < count; ++k) {
      appendBits(key, minus[k].glyph);
      appendBits(key, minus[k].offset.x);
      appendBits(key, minus[k].offset.y);
      appendBits(key, minus[k].scale);
    }
    auto it = variants.byKey.find(key);
    if (it == variants.byKey.end()) {
      bool overlapped = false;
      Expected<GlyphletMesh> g = glyphDifference(tables, ci.glyph, {minus, count}, overlapped);
      uint32_t index = ci.glyph;
      if (!g) {
        variants.failed++;  // the plain glyph: the overlap counted twice, as without variants
      } else if (overlapped) {
        const gpu::GpuGlyphEntry e = appendGlyphData(tables, *g, 1.0 / double(a.invUnitsPerEm));
        if (!variants.freeEntries.empty()) {  // an evicted variant's entry
          index = variants.freeEntries.back();
          variants.freeEntries.pop_back();
          setGlyphEntry(tables, index, e);
        } else {
          index = uint32_t(tables.entries.size());
          tables.entries.push_back(e);
        }
        variants.built++;
      }
      it = variants.byKey.emplace(key, index).first;
    }
    if (it->second != ci.glyph) {
      ci.glyph = it->second;
      changed++;
    }
  }
  return changed;
}

}  // namespace meshtext
