// Drawings in the glyph tables and as HUD runs (vector.h): every shape is built like a glyph
// and drawn as one character of a run of its own (its colour, its depth slice).
#include <algorithm>
#include <cmath>

#include "meshtext/text_effects.h"
#include "meshtext/vector.h"
#include "vector/svg.h"

namespace meshtext {

ArtSlot addDrawing(GlyphTables& tables, const Drawing& drawing, const std::string& name,
                   std::vector<std::string>* errors) {
  ArtSlot art;
  art.viewBox = drawing.viewBox;
  MeshOptions options;
  options.tolerance = drawing.tolerance > 0 ? drawing.tolerance
                                            : std::max(drawing.viewBox[2], drawing.viewBox[3]) / 8000;
  std::vector<GlyphletMesh> meshes;
  meshes.reserve(drawing.shapes.size());
  std::vector<gpu::GpuPaintStop> stops;
  for (const VectorShape& shape : drawing.shapes) {
    // y up in the tables, like font units (the run transforms of text expect it).
    Outline flipped = shape.outline;
    for (Contour& c : flipped.contours)
      for (Segment& s : c.segments)
        for (Vec2& p : s.p) p.y = -p.y;
    Expected<GlyphMesh> mesh = buildGlyphMesh(flipped, options);
    if (!mesh) {
      if (errors)
        errors->push_back(name + ":" + std::to_string(shape.line) + ": " + (shape.stroke ? "stroke" : "fill") +
                          " not drawn: " + mesh.error());
      meshes.emplace_back();
    } else {
      meshes.push_back(buildGlyphlets(*mesh));
    }
    art.colors.push_back({shape.color[0], shape.color[1], shape.color[2], shape.color[3]});
    art.blurs.push_back(float(shape.blur));
    uint32_t paint = 0;
    if (shape.gradient) {
      const gpu::GpuPaint p = svg::gradientPaint(*shape.gradient, stops);  // fills `stops`
      paint = appendPaint(tables, p, stops);
    }
    art.paints.push_back(paint);
    art.glyphlets.push_back(uint32_t(meshes.back().glyphlets.size()));
  }
  art.base = appendFont(tables, meshes, uint32_t(meshes.size()), 1.0);
  return art;
}

ArtPlacement fitViewBox(const ArtSlot& art, uint32_t width, uint32_t height) {
  const auto& vb = art.viewBox;
  ArtPlacement p;
  p.scale = float(std::min(width / vb[2], height / vb[3]));
  p.x = float((width - p.scale * vb[2]) / 2 - p.scale * vb[0]);
  p.y = float((height - p.scale * vb[3]) / 2 - p.scale * vb[1]);
  return p;
}

void appendHudArt(const ArtSlot& art, const ArtPlacement& placement, const ArtPaint& paint, bool linearColor,
                  uint32_t width, uint32_t height, float depth, float depthStep,
                  std::vector<gpu::GpuCharacter>& characters, std::vector<gpu::GpuRun>& runs) {
  for (uint32_t k = 0; k < art.colors.size(); ++k) {
    if (art.glyphlets[k] == 0) continue;
    const std::array<float, 4>& c = art.colors[k];
    const float tinted[4] = {c[0] * paint.tint[0], c[1] * paint.tint[1], c[2] * paint.tint[2], c[3] * paint.tint[3]};
    const gpu::vec4 p = premultipliedColor(tinted, paint.opacity, linearColor);
    const float color[4] = {p.x, p.y, p.z, p.w};
    // The run's origin is user point (0, 0); its y is up, the tables' y is the SVG's negated.
    characters.push_back({{0, 0}, art.base + k, uint32_t(runs.size())});
    runs.push_back(hudRun(placement.x, placement.y, placement.scale, width, height, color,
                          depth - float(k) * depthStep));
    paintRun(runs.back(), art.paints[k], linearColor);
    clipRun(runs.back(), paint.clipPx);
    if (k < art.blurs.size() && art.blurs[k] > 0)
      runs.back().blurSigma = std::min(float(art.blurs[k] * placement.scale), kMaxShadowBlurPx / 2);
  }
}

float runBlurPx(const gpu::GpuRun& run, gpu::vec2 at, double sigma, uint32_t width, uint32_t height) {
  if (!(sigma > 0)) return 0;
  const float* m = run.transform.m;  // column-major: clip = m * (x, y, 0, 1)
  const double x = at.x, y = at.y;
  const double cx = m[0] * x + m[4] * y + m[12], cy = m[1] * x + m[5] * y + m[13], w = m[3] * x + m[7] * y + m[15];
  if (!(w > 1e-12)) return 0;
  // d(ndc)/du = (d(clip.xy)/du w - clip.xy dw/du) / w^2 for u = x, y; pixels are ndc * size / 2.
  const double jx0 = (m[0] * w - cx * m[3]) / (w * w), jy0 = (m[1] * w - cy * m[3]) / (w * w);
  const double jx1 = (m[4] * w - cx * m[7]) / (w * w), jy1 = (m[5] * w - cy * m[7]) / (w * w);
  const double area = std::abs(jx0 * jy1 - jx1 * jy0) * 0.25 * double(width) * double(height);
  const double px = sigma * std::sqrt(area);
  return std::isfinite(px) ? float(std::min(px, double(kMaxShadowBlurPx / 2))) : 0.0f;
}

void blurArtRuns(const ArtSlot& art, const GlyphTables& tables, std::span<gpu::GpuRun> runs, uint32_t width,
                 uint32_t height) {
  size_t r = 0;
  for (uint32_t k = 0; k < art.colors.size() && r < runs.size(); ++k) {
    if (art.glyphlets[k] == 0) continue;
    gpu::GpuRun& run = runs[r++];
    if (k >= art.blurs.size() || !(art.blurs[k] > 0)) continue;
    const gpu::vec4& b = tables.entries[art.base + k].bounds;  // user units, y up: the run's space
    run.blurSigma = runBlurPx(run, {0.5f * (b.x + b.z), 0.5f * (b.y + b.w)}, art.blurs[k], width, height);
  }
}

}  // namespace meshtext
