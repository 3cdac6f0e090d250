// Real-font scenes for GPU tests: a string laid out with HarfBuzz, its glyphs built into
// glyph tables, rendered through the mesh path (any AA mode / barycentric path) or the
// vertex baseline, and the independent references it is measured against:
//  - the exact point-in-outline test of the ORIGINAL glyph outlines (cubics included) at any
//    sample position, through the inverse of the run transform (perspective too);
//  - FreeType's exact-area anti-aliasing of the same unhinted outlines at the same HarfBuzz
//    positions (affine runs only).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "baselines.h"
#include "meshtext/text.h"

namespace meshtext::test {

// A named string in a font, for tests that loop over several.
struct TextCase {
  const char* name;
  const char* font;
  const char* text;
};

struct TextScene {
  Context* ctx = nullptr;
  Font font;
  ShapingFont shaping;
  GlyphTables tables;
  FontSlot slot;
  GpuGlyphTables gpu;
  BaselineTables baseline;
  struct {
    TextLayout layout;                          // layoutParagraphs with the scene's one font
    std::vector<gpu::GpuCharacter> characters;  // the layout as run 0
    std::vector<uint32_t> glyphIds;             // the font's glyph id of each character
  } text;
  JoinVariants joins;                     // the join variants renderTextScene made (analytic runs)
  std::vector<gpu::GpuCharacter> joined;  // scratch: text.characters with join variants
  std::vector<GlyphOutline> outlines;     // by glyph id, loaded for the glyphs the text uses
  std::vector<gpu::GpuRun> runs;          // runs[0]: the string's placement
  uint32_t width = 0, height = 0;
};

// A text system with DejaVu Sans (its id in `font`) for tests of the text system; a failure
// fails the calling test and gives null.
TextSystemPtr createTestTextSystem(Context& ctx, FontId& font, const TextPipelineDesc& desc = {});
// The one frame of a text-system test: `target` cleared to opaque black, `system`'s draw
// recorded (prepareText already called), read back (RGBA8, top row first).
std::vector<uint8_t> drawTextSystem(Context& ctx, TextSystem& system, const TextView& view, RenderTarget& target);

// Loads `fontPath`, lays out `utf8` and builds its glyphs (mesh and baseline). The run
// transform is set by placeHud or placePerspective.
bool loadTextScene(Context& ctx, TextScene& scene, const std::string& fontPath, const std::string& utf8);
void destroyTextScene(TextScene& scene);

// Pixel-space HUD run: size px/em, first baseline origin at (16, 16 + ascender); sets the
// canvas to the text plus 16 px margins.
void placeHud(TextScene& scene, double sizePx);
// The string on a plane tilted away from the camera, under a perspective projection.
void placePerspective(TextScene& scene, uint32_t width, uint32_t height);

struct RenderOptions {
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_4_BIT;
  BarycentricPath path = BarycentricPath::Emulated;
  AntiAliasing antiAliasing = AntiAliasing::SampleShading;
  bool vertexBaseline = false;
  bool packGlyphlets = true;      // TextPipelineDesc::packGlyphlets
  bool cellGrid = false;          // TextPipelineDesc::analyticCellGrid (analytic: the fast path)
  float shiftX = 0, shiftY = 0;   // whole image shifted by this many pixels (sub-pixel sampling)
  float color[4] = {0, 0, 0, 1};  // premultiplied linear
  bool depth = true;              // false: no depth attachment (every fragment blends)
  VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
  Compositing compositing = Compositing::Srgb;
  // Analytic: the characters drawn with join variants (applyJoinVariants), as the text system
  // draws them; false: the plain glyphs (overlaps counted twice).
  bool joinVariants = true;
  float background = 1;  // grey level of the clear colour (0 or 1 read the same in any encoding)
  // The mesh path unless asked: the suites of tests/gpu measure it. Indirect: the culling
  // pass recorded before the rendering pass, then the indirect draw.
  Renderer renderer = Renderer::Mesh;
};
// Black text on white into an UNORM target; returns the red channel (255 = background).
std::vector<uint8_t> renderTextScene(TextScene& scene, const RenderOptions& options);
// The same for any characters and runs over glyph tables already on the GPU (the baseline
// tables are read only with options.vertexBaseline).
std::vector<uint8_t> renderText(Context& ctx, const GpuGlyphTables& gpu, const BaselineTables& baseline,
                                std::span<const gpu::GpuCharacter> characters, std::span<const gpu::GpuRun> runs,
                                uint32_t width, uint32_t height, const RenderOptions& options);

// Exact: is the sample at pixel position (x, y) (y down, pixel centres at +0.5) inside any
// glyph of the scene?
bool exactlyCovered(const TextScene& scene, double x, double y);
// Distance in pixels from (x, y) to the nearest outline edge of any glyph (flattened finely).
double distanceToOutline(const TextScene& scene, double x, double y);

// Exact resolved coverage at the standard sample locations (255 = background), like
// exactCoverage in coverage.h but for the scene's glyphs and transform.
std::vector<uint8_t> exactSceneCoverage(const TextScene& scene, VkSampleCountFlagBits samples);
// samplesNearOutline (coverage.h) for the scene's glyphs and transform.
std::vector<uint8_t> sceneSamplesNearOutline(const TextScene& scene, VkSampleCountFlagBits samples,
                                             const std::vector<uint8_t>& exact);

// FreeType's anti-aliased rendering (exact area coverage) of the scene's glyphs at the same
// positions, 255 = background: areaCoverage (meshtext/reference.h) at 16x, so overlapping
// glyphs give the area of their union. HUD runs only.
std::vector<uint8_t> freetypeCoverage(const TextScene& scene);
// The same for the run placed at pixel origin (originX, originY), sizePx per em, turned
// `radians` counter-clockwise on screen (reference::placeRun); any affine run.
std::vector<uint8_t> freetypeCoverage(const TextScene& scene, double sizePx, double originX, double originY,
                                      double radians);

// Mean absolute coverage difference (0..1) over edge pixels: pixels that either image has
// neither empty nor full. Returns {mean, edge pixel count}.
std::pair<double, uint32_t> meanEdgeError(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b);

}  // namespace meshtext::test
