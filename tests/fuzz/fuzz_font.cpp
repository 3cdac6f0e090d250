// libFuzzer target: font bytes -> FreeType face -> the first glyphs built (outline, fill-region
// resolution, CDT, glyphlets), and the same bytes through HarfBuzz (createShapingFont, a
// line laid out), and its COLRv0 colour glyphs read and checked. The input is a font file as it is, so a crashing input opens in
// meshtext-glyphcheck too.
//
// Expected outcomes: a font or glyph rejected with an Error that names the font. Bugs (the
// process stops, libFuzzer keeps the input): a crash or sanitizer report, an Error that does
// not name the font, glyphlets the GPU could not read safely (glyphlet_invariants.h), a run
// over libFuzzer's -timeout.
//
// Work per input is bounded so one stays fast: the first kFirstGlyphs glyph ids and a few
// mapped characters, each only when its outline has at most kMaxSegments segments (real Latin
// glyphs have under 200; resolution is quadratic in the worst case).
#include "fuzz/fuzz_checks.h"
#include "fuzz/glyphlet_invariants.h"
#include "meshtext/reference.h"
#include "meshtext/text.h"

namespace {

using namespace meshtext;

constexpr uint32_t kFirstGlyphs = 6;
constexpr size_t kMaxSegments = 400;
const char* const kName = "fuzz-font";

using fuzz::bug;

void expectNamed(const std::string& error) { fuzz::expectNamed(error, std::string(kName) + ": "); }

size_t segmentCount(const Outline& o) {
  size_t n = 0;
  for (const Contour& c : o.contours) n += c.segments.size();
  return n;
}

void buildOne(const Font& font, uint32_t id) {
  Expected<GlyphOutline> outline = loadGlyphOutline(font, id);
  if (!outline) return expectNamed(outline.error());
  if (segmentCount(outline->outline) > kMaxSegments) return;
  Expected<Glyph> glyph = buildGlyph(font, id);
  if (!glyph) return expectNamed(glyph.error());
  const std::string problem = test::glyphletProblem(glyph->glyphlets);
  if (!problem.empty()) bug("glyph " + std::to_string(id) + ": " + problem);
}

void buildFirstGlyphs(const Font& font) {
  for (uint32_t id = 0; id < font.glyphCount && id < kFirstGlyphs; ++id) buildOne(font, id);
  for (char32_t c : {U'A', U'g', U'\u00E9', U'\u0628'}) {
    const uint32_t id = glyphForCodepoint(font, c);
    if (id >= kFirstGlyphs) buildOne(font, id);
  }
}

// COLRv0 layers (glyph/color.cpp): whatever the tables hold, every layer read back names a glyph
// of the font and a colour of the palette (or the text's), the index is consistent, warnings
// name the font; the first colour glyphs' layers are built like any glyph.
void colorGlyphs(const Font& font) {
  const ColorGlyphs c = readColorGlyphs(font);
  for (const std::string& w : c.warnings) expectNamed(w);
  if (!c.any()) return;
  if (c.layerStart.size() != size_t(font.glyphCount) + 1 || c.layerStart.back() != c.layers.size())
    bug("colour glyphs: layer index of " + std::to_string(c.layerStart.size()) + " entries for " +
        std::to_string(font.glyphCount) + " glyphs");
  for (size_t g = 0; g + 1 < c.layerStart.size(); ++g)
    if (c.layerStart[g] > c.layerStart[g + 1])
      bug("colour glyphs: layer index decreases at glyph " + std::to_string(g));
  for (const ColorLayer& l : c.layers)
    if (l.glyph >= font.glyphCount || (l.colorIndex != kForegroundColor && l.colorIndex >= c.palette.size()))
      bug("colour glyphs: layer glyph " + std::to_string(l.glyph) + " colour " + std::to_string(l.colorIndex) +
          " out of range");
  for (size_t k = 0; k < c.layers.size() && k < kFirstGlyphs; ++k) buildOne(font, c.layers[k].glyph);
}

void shape(const Font& font) {
  Expected<ShapingFont> shaping = createShapingFont(fontBytes(font), 0, kName);
  if (!shaping) return expectNamed(shaping.error());
  const LayoutFont chain[1] = {{&*shaping}};
  TextLayout text;
  layoutParagraphs(chain, "Office AVAWAY \xC3\xA9\xCC\x81 \xD8\xA8\xD9\x90\xD8\xB3\xD9\x92\n12", {}, text);
  destroyShapingFont(*shaping);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Expected<Font> font = loadFontFromMemory(std::vector<uint8_t>(data, data + size), {}, kName);
  if (!font) {
    expectNamed(font.error());
    return 0;
  }
  buildFirstGlyphs(*font);
  colorGlyphs(*font);
  shape(*font);
  if (font->variable) {
    // An instance away from the default: gvar / CFF2 blending, HVAR.
    FontOptions bold;
    bold.instance = "wght=700";
    Expected<Font> instance = loadFontFromMemory(std::vector<uint8_t>(data, data + size), bold, kName);
    if (instance) buildFirstGlyphs(*instance);
    else expectNamed(instance.error());
  }
  return 0;
}
