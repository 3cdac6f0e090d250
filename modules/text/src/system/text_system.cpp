// The text system: Text (HUD) and Label3D (world) components, and the vector art components
// VectorArt (HUD) and VectorArt3D (world) -> per-frame characters and runs -> one
// mesh-shader draw (docs/DESIGN.md §2). World labels and world art come first, sorted back to
// front (translucent ones blend correctly), then HUD art and HUD text at the near plane, by
// layer, art before text, then creation order (text_system.h, "HUD draw order").
// Every vector-art shape is a run of its own: its colour, and a depth slice nearer than the
// shape before it, so shapes blend in document order (vector.h).
#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <span>
#include <tuple>

#include "meshtext/transforms.h"
#include "text_system_state.h"

namespace meshtext {

namespace {

constexpr uint64_t kCacheKeepFrames = 600;

void fontChain(const TextSystem& sys, FontId font, std::vector<LayoutFont>& chain, std::vector<uint32_t>& ids) {
  chain.clear();
  ids.clear();
  const SystemFont& f = *sys.fonts[font.index];
  chain.push_back({&f.shaping});
  ids.push_back(font.index);
  for (FontId fb : f.fallbacks) {
    if (!fb.valid() || fb.index >= sys.fonts.size()) continue;
    chain.push_back({&sys.fonts[fb.index]->shaping});
    ids.push_back(fb.index);
  }
}

// Analytic pipelines: the layout's glyphs with join variants where they overlap, once per layout
// (variants depend only on the glyphs and their offsets in em, not on size or placement).
void joinLayoutGlyphs(TextSystem& sys, CachedLayout& entry) {
  if (sys.pipeline.desc.antiAliasing != AntiAliasing::Analytic) return;
  std::vector<gpu::GpuCharacter>& chars = sys.joinScratch;
  chars.clear();
  for (size_t i = 0; i < entry.globalGlyphs.size(); ++i) {
    const GlyphPlacement& g = entry.layout.glyphs[i];
    chars.push_back({{float(g.x), float(g.y)}, entry.globalGlyphs[i], 0});
  }
  if (applyJoinVariants(sys.tables, sys.joins, chars) == 0) return;
  entry.joinedGlyphs.clear();
  for (const gpu::GpuCharacter& c : chars) entry.joinedGlyphs.push_back(c.glyph);
}

// Builds the glyphs a new layout needs that no earlier layout needed, and maps its glyphs to
// global glyph indices (chainIds: the system fonts of each of its chains).
void layoutGlyphs(TextSystem& sys, CachedLayout& entry, const std::vector<std::vector<uint32_t>>& chainIds) {
  for (uint32_t k = 0; k < chainIds.size(); ++k)
    for (uint32_t c = 0; c < chainIds[k].size(); ++c) {
      SystemFont& f = *sys.fonts[chainIds[k][c]];
      sys.pendingGlyphs.clear();
      for (const GlyphPlacement& g : entry.layout.glyphs)
        if (g.chain == k && g.font == c && !g.icon && g.glyphId < f.slot.state.size() &&
            !glyphSettled(f.slot.state[g.glyphId]))
          sys.pendingGlyphs.push_back(g.glyphId);
      if (!sys.pendingGlyphs.empty()) entry.complete &= requestGlyphs(sys, f.slot, sys.pendingGlyphs);
    }
  // Glyph ids past the font's entries would read another font's glyphs or past the tables
  // (here and in the task shader): HarfBuzz's glyph count (maxp) can exceed FreeType's (a
  // CFF font's charstrings), so those show the .notdef too. Icons name no glyph (0, unused).
  for (const GlyphPlacement& g : entry.layout.glyphs) {
    const FontSlot& slot = sys.fonts[chainIds[g.chain][g.font]]->slot;
    entry.globalGlyphs.push_back(g.icon ? 0 : slot.base + (g.glyphId < slot.state.size() ? g.glyphId : 0));
  }
  findColorGlyphs(sys, entry, chainIds);  // colour glyphs: their layers (color_glyphs.cpp)
}

// A layout made while some of its glyphs waited (glyph budget, glyph worker): once they are all
// built, its join variants and glyphlet count are made as for one that never waited.
void completeLayout(TextSystem& sys, CachedLayout& cl) {
  if (cl.complete) return;
  for (size_t i = 0; i < cl.layout.glyphs.size(); ++i) {
    if (cl.layout.glyphs[i].icon) continue;
    const uint32_t g = cl.globalGlyphs[i];
    for (const auto& f : sys.fonts)
      if (slotHolds(f->slot, g)) {
        if (!glyphSettled(f->slot.state[g - f->slot.base])) return;
        break;
      }
  }
  cl.complete = true;
  cl.joinedGlyphs.clear();
  if (!cl.rich) joinLayoutGlyphs(sys, cl);  // rich runs join per run (appendRichRuns)
  cl.glyphlets = 0;
  for (uint32_t g : cl.joinedGlyphs.empty() ? cl.globalGlyphs : cl.joinedGlyphs)
    cl.glyphlets += sys.tables.entries[g].glyphletCount;
}

// The cached layout of a string; lays it out (and builds its glyphs) on a miss.
CachedLayout& layoutFor(TextSystem& sys, FontId font, std::string_view utf8, double wrapEm, TextAlign align,
                        const RichInput& rich = {}) {
  std::string& key = sys.key;
  key.clear();
  key.append(reinterpret_cast<const char*>(&font.index), sizeof(font.index));
  key.append(reinterpret_cast<const char*>(&wrapEm), sizeof(wrapEm));
  key.push_back(char(align));
  if (!rich.plain()) appendRichKey(key, rich);
  key.append(utf8);
  if (!fontExists(sys, font)) return sys.emptyLayout;  // components are checked before (validate.cpp)
  auto it = sys.cache.find(key);
  if (it != sys.cache.end()) {
    it->second.lastUsedFrame = sys.frame;
    completeLayout(sys, it->second);
    return it->second;
  }
  thread_local std::vector<LayoutFont> chain;
  thread_local std::vector<uint32_t> ids;
  thread_local std::vector<std::vector<uint32_t>> chainIds;
  CachedLayout entry;
  LayoutOptions options;
  options.wrapWidthEm = wrapEm;
  options.align = align;
  if (rich.plain()) {
    fontChain(sys, font, chain, ids);
    layoutParagraphs(chain, utf8, options, entry.layout);
    chainIds.assign(1, ids);
  } else {
    layoutRich(sys, entry, font, utf8, options, rich, chainIds);
  }
  entry.lastUsedFrame = sys.frame;
  entry.utf8 = std::string(utf8);
  const size_t invalid = firstInvalidUtf8(utf8);
  entry.invalidByte = invalid == std::string_view::npos ? UINT32_MAX : uint32_t(invalid);
  entry.font = font;
  entry.wrapEm = wrapEm;
  entry.align = align;
  entry.globalGlyphs.reserve(entry.layout.glyphs.size());
  layoutGlyphs(sys, entry, chainIds);
  if (!entry.rich) joinLayoutGlyphs(sys, entry);  // rich runs join per run (appendRichRuns)
  for (uint32_t g : entry.joinedGlyphs.empty() ? entry.globalGlyphs : entry.joinedGlyphs)
    entry.glyphlets += sys.tables.entries[g].glyphletCount;
  sys.stats.shapedThisFrame++;
  return sys.cache.emplace(key, std::move(entry)).first->second;
}

// An item's layout: its memo when it still matches, else the cache (and a new memo).
template <class C>
const CachedLayout& itemLayout(TextSystem& sys, LayoutMemo& memo, const C& c, double wrapEm, TextAlign align,
                               const RichInput& rich) {
  CachedLayout* m = memo.layout;
  if (m && memo.generation == sys.cacheGeneration && m->font.index == c.font.index && m->wrapEm == wrapEm &&
      m->align == align && m->utf8 == c.utf8 && m->rich == !rich.plain() && (!m->rich || sameRichInput(*m, rich))) {
    m->lastUsedFrame = sys.frame;
    completeLayout(sys, *m);
    return *m;
  }
  CachedLayout& l = layoutFor(sys, c.font, c.utf8, wrapEm, align, rich);
  memo = {&l, sys.cacheGeneration};
  return l;
}

// Sorts (key, item) pairs by key, descending, in linear time (LSD radix, 8 bits a pass, stable):
// labels are ordered back to front every frame, for every label.
void radixSortDescending(std::vector<std::pair<uint32_t, uint32_t>>& v,
                         std::vector<std::pair<uint32_t, uint32_t>>& tmp) {
  tmp.resize(v.size());
  for (int shift = 0; shift < 32; shift += 8) {
    uint32_t count[257] = {};
    for (const auto& x : v) count[(~x.first >> shift & 0xFF) + 1]++;
    for (int i = 0; i < 256; ++i) count[i + 1] += count[i];
    for (const auto& x : v) tmp[count[~x.first >> shift & 0xFF]++] = x;
    v.swap(tmp);
  }
}

// Anchor point of a text block, em, in layout space (y up, first baseline at 0).
void anchorPoint(const TextLayout& l, double blockWidth, TextAnchor a, double& x, double& y) {
  const int col = int(a) % 3, row = int(a) / 3;
  x = col == 0 ? 0 : col == 1 ? blockWidth / 2 : blockWidth;
  const double top = l.ascender, bottom = l.ascender - l.height;
  y = row == 0 ? top : row == 1 ? (top + bottom) / 2 : bottom;
}

// A plane in the world: run-space point (x, y) -> p + s ((x - ax) right + (y - ay) up).
glm::mat4 planeToWorld(glm::vec3 p, glm::vec3 right, glm::vec3 up, float s, double ax, double ay) {
  glm::mat4 model(1.0f);
  model[0] = glm::vec4(right * s, 0);
  model[1] = glm::vec4(up * s, 0);
  model[2] = glm::vec4(glm::cross(right, up), 0);
  model[3] = glm::vec4(p - right * (s * float(ax)) - up * (s * float(ay)), 1);
  return model;
}

// The anchor point of a drawing's viewBox in table space (user units, y up).
void artAnchor(const ArtSlot& art, TextAnchor a, double& x, double& y) {
  const int col = int(a) % 3, row = int(a) / 3;
  x = art.viewBox[0] + art.viewBox[2] * col / 2;
  y = -(art.viewBox[1] + art.viewBox[3] * row / 2);
}

uint64_t artGlyphlets(const ArtSlot& art) {
  uint64_t n = 0;
  for (uint32_t g : art.glyphlets) n += g;
  return n;
}

const ArtSlot* artFor(const TextSystem& sys, ArtId id) {
  return id.valid() && id.index < sys.arts.size() ? &sys.arts[id.index] : nullptr;
}

}  // namespace

void joinCharacters(TextSystem& sys, std::span<gpu::GpuCharacter> chars, bool always) {
  if ((!always && sys.pipeline.desc.antiAliasing != AntiAliasing::Analytic) || chars.size() < 2) return;
  applyJoinVariants(sys.tables, sys.joins, chars);
}

void joinRunCharacters(TextSystem& sys, size_t first, bool always) {
  joinCharacters(sys, std::span(sys.characters).subspan(first), always);
}

double lineSnap(double baselineY, float originY, float sizePx) {
  const double row = std::round(originY - sizePx * baselineY);
  return (originY - row) / sizePx - baselineY;
}

void baselineSnaps(const TextLayout& layout, float originY, float sizePx, std::vector<double>& out) {
  out.assign(layout.glyphs.size(), 0.0);
  for (const LayoutLine& line : layout.lines) {
    const double snap = lineSnap(line.baselineY, originY, sizePx);
    const uint32_t end = std::min(line.firstGlyph + line.glyphCount, uint32_t(out.size()));
    for (uint32_t i = line.firstGlyph; i < end; ++i) out[i] = snap;
  }
}

void snapPens(TextSystem& sys, const TextLayout& layout, size_t first, uint32_t glyph, uint32_t count,
              std::span<const double> snaps, float slant) {
  if (snaps.empty() || count == 0) return;
  for (size_t block = first; block + count <= sys.characters.size(); block += count)
    for (uint32_t k = 0; k < count; ++k) {
      if (snaps[glyph + k] == 0) continue;  // made at that pen already (the first line: the origin rounded)
      const GlyphPlacement& g = layout.glyphs[glyph + k];
      gpu::vec2& pen = sys.characters[block + k].pen;
      pen.y = float((g.y + snaps[glyph + k]) / g.scale);
      if (slant != 0) pen.x = float(g.x / g.scale) - slant * pen.y;
    }
}

// A soft shadow (a blurred run, in any view) reads the band and curve tables in every mode:
// from the first item drawn with one they go to the GPU too (GpuGlyphTables::analytic).
void noteBlur(TextSystem& sys, const TextEffects& fx) {
  if (hasShadow(fx) && fx.shadowBlurPx > 0) sys.gpu.analytic = true;
}
// So does a drawing with blurred shapes (an SVG filter's Gaussian blur).
void noteBlur(TextSystem& sys, const ArtSlot& art) {
  if (std::any_of(art.blurs.begin(), art.blurs.end(), [](float b) { return b > 0; })) sys.gpu.analytic = true;
}

void TextSystemDeleter::operator()(TextSystem* system) const { delete system; }

void paintRun(gpu::GpuRun& run, uint32_t paint, bool linearColor) {
  run.paint = paint;
  run.flags = (run.flags & ~MT_RUN_LINEAR_PAINT) | (paint != 0 && linearColor ? MT_RUN_LINEAR_PAINT : 0u);
}

void clipRun(gpu::GpuRun& run, const std::optional<ClipRectPx>& clip) {
  if (clip) {
    run.clip = {clip->x0, clip->y0, clip->x1, clip->y1};
    run.flags |= MT_RUN_CLIP;
  } else {
    run.clip = {1, 1, 0, 0};
    run.flags &= ~MT_RUN_CLIP;
  }
}

Expected<TextSystemPtr> createTextSystem(const Context& ctx, const TextPipelineDesc& desc,
                                         const TextSystemOptions& options) {
  TextSystemPtr sys(new TextSystem);
  auto pipeline = createTextPipeline(ctx, desc);
  if (!pipeline) return Error{pipeline.error()};
  sys->pipeline = *pipeline;
  sys->linearColor = linearRunColors(desc.compositing, desc.colorFormat);
  sys->depth = depthSlices(desc);
  sys->tables.cellGrids = desc.analyticCellGrid;
  sys->tables.areaGrids = desc.blurAreaGrid;
  sys->gpu.analytic = sys->pipeline.desc.antiAliasing == AntiAliasing::Analytic;  // else from a blurred run on
  sys->glyphUploads = options.glyphUploads;
  if (options.glyphWorker) {
    sys->glyphBudget.perFrame = sys->glyphBudget.left = 0;  // the frames build nothing themselves
    startGlyphWorker(*sys);
  }
  return sys;
}

void destroyTextSystem(const Context& ctx, TextSystem& sys) {
  sys.worker.reset();        // stops and joins the glyph worker
  waitIdleForTeardown(ctx);  // frames in flight may still read the tables (also after a VulkanError)
  destroyTextPipeline(ctx, sys.pipeline);
  destroyGpuGlyphTables(ctx, sys.gpu);
  for (auto& f : sys.fonts) destroyShapingFont(f->shaping);
  sys.fonts.clear();
  sys.cache.clear();
}

namespace {

// addSystemFont and addSystemFontFromMemory once the font is loaded (`path`: its name).
Expected<FontId> addLoadedFont(TextSystem& sys, Expected<Font> font, const std::string& path,
                               const FontOptions& options, std::vector<FontId> fallbacks,
                               std::vector<std::string>* warnings) {
  if (!font) return Error{font.error()};
  auto f = std::make_unique<SystemFont>();
  Expected<ShapingFont> shaping = createShapingFont(fontBytes(*font), options.faceIndex, path);
  if (!shaping) return Error{shaping.error()};
  f->shaping = *shaping;
  if (!options.instance.empty())
    if (Status s = setShapingInstance(f->shaping, options.instance, path); !s) {
      destroyShapingFont(f->shaping);
      return Error{s.error()};
    }
  f->slot = addFont(sys.tables, *font);
  f->fallbacks = std::move(fallbacks);
  f->colors = readColorGlyphs(*font);
  if (warnings) warnings->insert(warnings->end(), f->colors.warnings.begin(), f->colors.warnings.end());
  sys.fonts.push_back(std::move(f));
  return FontId{uint32_t(sys.fonts.size() - 1)};
}

}  // namespace

Expected<FontId> addSystemFont(TextSystem& sys, const std::string& path, const FontOptions& options,
                               std::vector<FontId> fallbacks, std::vector<std::string>* warnings) {
  return addLoadedFont(sys, loadFont(path, options), path, options, std::move(fallbacks), warnings);
}

Expected<FontId> addSystemFontFromMemory(TextSystem& sys, std::vector<uint8_t> bytes, const std::string& name,
                                         const FontOptions& options, std::vector<FontId> fallbacks,
                                         std::vector<std::string>* warnings) {
  return addLoadedFont(sys, loadFontFromMemory(std::move(bytes), options, name), name, options, std::move(fallbacks),
                       warnings);
}

ArtId addSystemArt(TextSystem& sys, const Drawing& drawing, const std::string& name,
                   std::vector<std::string>* warnings) {
  if (warnings) warnings->insert(warnings->end(), drawing.warnings.begin(), drawing.warnings.end());
  sys.arts.push_back(addDrawing(sys.tables, drawing, name, warnings));
  return ArtId{uint32_t(sys.arts.size() - 1)};
}

Expected<ArtId> addSystemSvg(TextSystem& sys, const std::string& path, std::vector<std::string>* warnings) {
  Expected<Drawing> drawing = loadSvg(path);
  if (!drawing) return Error{drawing.error()};
  return addSystemArt(sys, *drawing, path, warnings);
}

const TextLayout& measureText(TextSystem& sys, FontId font, std::string_view utf8, float sizePx, float wrapWidthPx,
                              TextAlign align) {
  return layoutFor(sys, font, utf8, wrapWidthPx > 0 ? wrapWidthPx / sizePx : 0.0, align).layout;
}

const TextLayout& measureRichText(TextSystem& sys, const TextFields& text, std::string_view utf8,
                                  std::span<const TextSpan> spans) {
  TextItem t;
  static_cast<TextFields&>(t) = text;
  std::vector<InputProblem> problems;
  if (!checkText(sys, t, problems)) return sys.emptyLayout.layout;
  const double wrapEm = text.wrapWidthPx > 0 ? text.wrapWidthPx / text.sizePx : 0.0;
  return layoutFor(sys, text.font, utf8, wrapEm, text.align, RichInput{spans, text.paragraph, text.sizePx}).layout;
}

Expected<uint32_t> prewarmText(TextSystem& sys, FontId font, std::string_view utf8) {
  if (!fontExists(sys, font))
    return Error{"prewarmText: font " + std::to_string(font.index) + ": not one of the system's " +
                 std::to_string(sys.fonts.size()) + " fonts"};
  GlyphBudget& budget = sys.glyphBudget;
  const uint32_t left = budget.left, before = sys.stats.glyphsBuiltThisFrame;
  budget.left = UINT32_MAX;  // outside any frame's budget
  const CachedLayout& cl = layoutFor(sys, font, utf8, 0.0, TextAlign::Left);
  // A layout made earlier may have left glyphs waiting.
  thread_local std::vector<LayoutFont> chain;
  thread_local std::vector<uint32_t> ids;
  fontChain(sys, font, chain, ids);
  for (const GlyphPlacement& g : cl.layout.glyphs)
    requestGlyphs(sys, sys.fonts[ids[g.font]]->slot, std::span(&g.glyphId, 1));
  budget.left = left;
  return sys.stats.glyphsBuiltThisFrame - before;
}

Expected<uint32_t> prewarmFont(TextSystem& sys, FontId font) {
  if (!fontExists(sys, font))
    return Error{"prewarmFont: font " + std::to_string(font.index) + ": not one of the system's " +
                 std::to_string(sys.fonts.size()) + " fonts"};
  FontSlot& slot = sys.fonts[font.index]->slot;
  GlyphBudget& budget = sys.glyphBudget;
  const uint32_t left = budget.left, before = sys.stats.glyphsBuiltThisFrame;
  budget.left = UINT32_MAX;
  for (uint32_t id = 0; id < slot.state.size(); ++id) requestGlyphs(sys, slot, std::span(&id, 1));
  budget.left = left;
  return sys.stats.glyphsBuiltThisFrame - before;
}

Expected<TextMetricsPx> measureTextPx(TextSystem& sys, FontId font, std::string_view utf8, float sizePx,
                                      float wrapWidthPx, TextAlign align) {
  TextItem t;
  t.font = font;
  t.sizePx = sizePx;
  t.wrapWidthPx = wrapWidthPx;
  std::vector<InputProblem> problems;
  checkText(sys, t, problems);
  if (!problems.empty())
    return Error{"measureTextPx: " + std::string(problems[0].field) + " = " + problems[0].value + ": " +
                 problems[0].rule};
  TextMetricsPx out;
  measureLayoutPx(measureText(sys, font, utf8, sizePx, wrapWidthPx, align), sizePx, out);
  return out;
}

std::optional<TextBoundsPx> textBounds(const TextSystem& sys, Entity e) { return textBounds(sys, uint64_t(e.bits)); }

std::optional<TextBoundsPx> textBounds(const TextSystem& sys, uint64_t key) {
  const ItemTable& table = sys.items[int(TextComponent::Text)];
  const uint32_t slot = findItem(table, key);
  if (slot == kNoSlot) return std::nullopt;
  const HudPlacement& p = table.slots[slot].placement;
  if (p.frame != sys.frame || !p.layout) return std::nullopt;
  TextMetricsPx m;
  measureLayoutPx(p.layout->layout, p.sizePx, m);
  TextBoundsPx b;
  const float top = p.originY - m.ascender;  // block space y = 0 in framebuffer pixels
  b.x0 = b.y0 = 1e30f;
  b.x1 = b.y1 = -1e30f;
  for (size_t i = 0; i < m.lines.size(); ++i) {
    LineBoxPx L = m.lines[i];
    L.x += p.originX;
    L.y += top;
    const double baselineY = p.layout->layout.lines[i].baselineY;  // y up: the line drawn that much higher
    if (p.snapped) L.y -= float(p.sizePx * lineSnap(baselineY, p.originY, p.sizePx));
    b.x0 = std::min(b.x0, L.x), b.y0 = std::min(b.y0, L.y);
    b.x1 = std::max(b.x1, L.x + L.width), b.y1 = std::max(b.y1, L.y + L.height);
    b.lines.push_back(L);
  }
  if (b.lines.empty()) b.x0 = b.x1 = p.originX, b.y0 = b.y1 = top;
  return b;
}

ViewBasis viewBasis(const TextView& view) {
  const glm::mat4 viewProj = view.projection * view.view;
  const glm::mat4 cameraWorld = glm::inverse(view.view);
  const glm::vec3 cameraRight = glm::normalize(glm::vec3(cameraWorld[0]));
  const glm::vec3 cameraUp = glm::normalize(glm::vec3(cameraWorld[1]));
  const float p11 = std::abs(view.projection[1][1]);
  return {viewProj, cameraRight, cameraUp, p11};
}

bool labelPose(const LabelItem& label, const TextView& view, const ViewBasis& vb, LabelPose& pose) {
  const glm::mat4& world = *label.world;
  const glm::vec3 p = glm::vec3(world[3]) + label.offsetWorld;
  const float dist = glm::length(p - view.cameraPosition);
  const glm::vec4 clip = vb.viewProj * glm::vec4(p, 1.0f);
  if (clip.w <= 0) return false;  // behind the camera
  float fade = 1.0f;
  if (dist > label.fadeStartMeters)
    fade = std::clamp((label.fadeEndMeters - dist) / (label.fadeEndMeters - label.fadeStartMeters), 0.0f, 1.0f);
  if (fade <= 0) return false;
  glm::vec3 right = vb.cameraRight, up = vb.cameraUp;
  if (!label.billboard) {
    right = glm::normalize(glm::vec3(world[0]));
    up = glm::normalize(glm::vec3(world[1]));
    const glm::vec3 normal = glm::cross(right, up);
    if (glm::dot(normal, view.cameraPosition - p) < 0) {  // seen from behind
      if (label.hideFromBehind) return false;
      right = -right;  // turned to read correctly
    }
  }
  // Metres per em: constant screen size scales with the depth (clip w): 1 px at depth w is
  // 2 w / (H * P11) metres.
  const float s = label.constantScreenSize ? label.size * 2.0f * clip.w / (float(view.height) * vb.p11) : label.size;
  pose = {p, right, up, s, fade, clip};
  return true;
}

gpu::GpuRun labelRun(const TextSystem& sys, const LabelItem& label, const LabelPose& pose, const ViewBasis& vb,
                     double ax, double ay) {
  const glm::mat4 m = vb.viewProj * planeToWorld(pose.position, pose.right, pose.up, pose.metresPerEm, ax, ay);
  gpu::GpuRun run{};
  std::memcpy(run.transform.m, &m[0][0], sizeof(run.transform.m));
  run.color = premultipliedColor(label.color, pose.fade, sys.linearColor);
  run.clip = {1, 1, 0, 0};
  run.flags = MT_RUN_WORLD;
  const DepthSlices& d = sys.depth;
  const float z = pose.clip.z / pose.clip.w;  // the engine's convention already
  run.depth = !label.depthTested ? d.stored(d.alwaysVisible)
              : d.reversed       ? std::min(1.0f, z + d.bias)
                                 : std::max(0.0f, z - d.bias);
  return run;
}

namespace {

// World labels and world art that can be visible, each list sorted back to front (distance
// keys, descending). A non-negative float's bits order like the float, so distances sort as
// 32-bit keys.
void gatherWorld(TextSystem& sys, const TextFrameItems& items, const TextView& view) {
  std::vector<std::pair<uint32_t, uint32_t>>& labels = sys.worldOrder;
  labels.clear();
  const std::vector<uint32_t>& labelSlots = sys.items[int(TextComponent::Label3D)].frameSlots;
  for (uint32_t i = 0; i < items.labels.size(); ++i) {
    const LabelItem& label = items.labels[i];
    if (labelSlots[i] == kNoSlot) continue;  // a repeated key (reportDuplicates)
    sys.stats.components++;
    if (label.utf8.empty()) continue;
    if (!checkLabel(sys, label, sys.problems)) {
      reportProblems(sys, TextComponent::Label3D, labelSlots[i], sys.problems);
      continue;
    }
    const glm::vec3 p = glm::vec3((*label.world)[3]) + label.offsetWorld;
    const float dist = glm::length(p - view.cameraPosition);
    if ((sys.views.size() > 1 ? nearestCameraDistance(sys, p) : dist) >= label.fadeEndMeters) continue;
    uint32_t key;
    std::memcpy(&key, &dist, sizeof(key));
    labels.push_back({key, i});
  }
  radixSortDescending(labels, sys.worldScratch);
  std::vector<std::pair<uint32_t, uint32_t>>& arts = sys.artOrder;
  arts.clear();
  const std::vector<uint32_t>& artSlots = sys.items[int(TextComponent::VectorArt3D)].frameSlots;
  for (uint32_t i = 0; i < items.worldArts.size(); ++i) {
    const WorldArtItem& art = items.worldArts[i];
    if (artSlots[i] == kNoSlot) continue;
    sys.stats.components++;
    checkWorldArt(sys, art, sys.problems);
    const bool bad = !sys.problems.empty();
    reportProblems(sys, TextComponent::VectorArt3D, artSlots[i], sys.problems);
    if (bad || art.opacity <= 0) continue;
    const float dist = glm::length(glm::vec3((*art.world)[3]) + art.offsetWorld - view.cameraPosition);
    uint32_t key;
    std::memcpy(&key, &dist, sizeof(key));
    arts.push_back({key, i});
  }
  radixSortDescending(arts, sys.worldScratch);
}

// A rich label: its runs (a span's colour and size, an icon's shapes, decorations), each the
// label's run turned by its RichRun; pose null: culled in this view.
void emitRichLabel(TextSystem& sys, const LabelItem& label, uint32_t index, const CachedLayout& cl,
                   const LabelPose* pose, const ViewBasis& vb, double ax, double ay) {
  const gpu::GpuRun base = pose ? labelRun(sys, label, *pose, vb, ax, ay) : culledRun();
  const float fade = pose ? pose->fade : 1.0f;
  sys.stats.glyphlets += appendRichRuns(sys, cl, label.effects, base.color.w, fade,
                                        label.constantScreenSize ? label.size : 0.0f, sys.richRuns);
  // Effect passes a quarter of the bias apart (as plain labels'), the layers of each within it.
  const float bias = effectRuns(label.effects) ? sys.depth.bias / 4 : sys.depth.bias;
  const float step = richLayerStep(sys.richRuns, sys.depth.nearer(bias));
  for (const RichRun& r : sys.richRuns) {
    if (sys.views.size() > 1) {
      sys.labelSources.push_back({uint32_t(sys.runs.size()), index, ax, ay, uint32_t(sys.labelRich.size()), step,
                                  r.pass});
      sys.labelRich.push_back(r);
    }
    sys.runs.push_back(pose ? richPassRun(sys, base, r, label.effects, label.color, fade, step,
                                          sys.depth.nearer(sys.depth.bias / 4))
                            : base);
  }
}

// One world label as a run: placed in the camera's plane (billboard) or its entity's, faded by
// distance, sized in pixels or metres per em. Skipped when behind the camera or faded out in
// every view; a view where it is not drawn gets a culled run.
void emitLabel(TextSystem& sys, const TextFrameItems& items, const TextView& view, const ViewBasis& vb,
               uint32_t index) {
  const LabelItem& label = items.labels[index];
  LabelPose pose;
  const bool here = labelPose(label, view, vb, pose);
  if (!here && (sys.views.size() == 1 || !labelInLaterView(sys, label))) return;
  noteBlur(sys, label.effects);
  const uint32_t slot = sys.items[int(TextComponent::Label3D)].frameSlots[index];
  const RichInput rich{label.spans, label.paragraph, label.size};
  const CachedLayout& cl =
      itemLayout(sys, sys.items[int(TextComponent::Label3D)].slots[slot].layout, label, 0.0, TextAlign::Center, rich);
  checkUtf8(cl, sys.problems);
  checkSpanProblems(cl, sys.problems);
  reportProblems(sys, TextComponent::Label3D, slot, sys.problems);
  double ax, ay;
  anchorPoint(cl.layout, cl.layout.width, label.anchor, ax, ay);
  const size_t firstCharacter = sys.characters.size();
  if (cl.rich) {
    emitRichLabel(sys, label, index, cl, here ? &pose : nullptr, vb, ax, ay);
    return noteDrawn(sys, TextComponent::Label3D, slot, firstCharacter);
  }
  const size_t firstRun = sys.runs.size();
  // Darkened glyphs only at a known pixel size (constant screen size). Effects: runs before
  // the fill (effects.cpp), each a quarter of the depth bias farther.
  const gpu::GpuRun fill = here ? labelRun(sys, label, pose, vb, ax, ay) : culledRun();
  sys.stats.glyphlets += appendComponentRuns(sys, cl, label.effects, fill, pose.fade,
                                             label.constantScreenSize ? label.size : 0.0f,
                                             sys.depth.nearer(sys.depth.bias / 4));
  // Colour glyphs' layers: runs after the fill, within the depth bias nearer (as a rich
  // label's runs: a quarter of it is a single float step near the far plane).
  const size_t fillRun = sys.runs.size() - 1;
  float layerStep = 0;
  sys.stats.glyphlets +=
      appendPlainColorLayers(sys, cl, label.color, label.effects, pose.fade,
                             sys.depth.nearer(effectRuns(label.effects) ? sys.depth.bias / 4 : sys.depth.bias),
                             layerStep);
  for (size_t r = firstRun; r < sys.runs.size(); ++r) {
    if (!here) sys.runs[r] = culledRun();
    const EffectPass pass = passOfRun(label.effects, uint32_t(r - firstRun));
    if (sys.views.size() == 1) continue;
    uint32_t rich = UINT32_MAX;  // a layer run: its RichRun over the fill run (views.cpp)
    if (r > fillRun) {
      rich = uint32_t(sys.labelRich.size());
      sys.labelRich.push_back(sys.color.layers[r - fillRun]);
    }
    sys.labelSources.push_back({uint32_t(r), index, ax, ay, rich, layerStep, pass});
  }
  noteDrawn(sys, TextComponent::Label3D, slot, firstCharacter);
}

// World art in its entity's XY plane; depth from the transform, each shape nudged nearer
// than the one before (in NDC, by (k + 1) kLabelDepthBias) so that they blend in order.
void emitWorldArt(TextSystem& sys, const TextFrameItems& items, uint32_t index, const TextView& view,
                  const ViewBasis& vb) {
  const WorldArtItem& a = items.worldArts[index];
  const glm::mat4& world = *a.world;
  const ArtSlot& art = *artFor(sys, a.art);
  const glm::vec3 p = glm::vec3(world[3]) + a.offsetWorld;
  const glm::vec3 right = glm::normalize(glm::vec3(world[0])), up = glm::normalize(glm::vec3(world[1]));
  const float s = a.metresPerUnit;
  double ax, ay;
  artAnchor(art, a.anchor, ax, ay);
  const glm::mat4 model = planeToWorld(p, right, up, s, ax, ay);
  noteBlur(sys, art);
  const size_t first = sys.runs.size(), firstCharacter = sys.characters.size();
  const DepthSlices& d = sys.depth;
  ArtPaint paint;
  paint.opacity = a.opacity;
  std::copy(a.tint, a.tint + 4, paint.tint);
  appendHudArt(art, {}, paint, sys.linearColor, view.width, view.height, d.stored(d.alwaysVisible),
               d.nearer((d.alwaysVisible - d.alwaysVisibleArtNear) / float(art.colors.size() + 1)), sys.characters,
               sys.runs);
  for (size_t r = first; r < sys.runs.size(); ++r) {
    sys.runs[r].flags = (sys.runs[r].flags & MT_RUN_LINEAR_PAINT) | MT_RUN_WORLD |
                        (a.depthTested ? MT_RUN_DEPTH_FROM_TRANSFORM : 0u);
  }
  placeWorldArt(sys.depth, vb.viewProj * model, std::span(sys.runs).subspan(first));
  blurArtRuns(art, sys.tables, std::span(sys.runs).subspan(first), view.width, view.height);
  if (sys.views.size() > 1)
    sys.artSources.push_back({uint32_t(first), uint32_t(sys.runs.size() - first), model, a.art.index});
  sys.stats.shapes += uint32_t(sys.runs.size() - first);
  sys.stats.glyphlets += artGlyphlets(art);
  noteDrawn(sys, TextComponent::VectorArt3D, sys.items[int(TextComponent::VectorArt3D)].frameSlots[index],
            firstCharacter);
}

// Labels and art merged back to front (both lists are sorted by distance, descending).
void emitWorld(TextSystem& sys, const TextFrameItems& items, const TextView& view, const ViewBasis& vb) {
  const std::vector<std::pair<uint32_t, uint32_t>>& labels = sys.worldOrder;
  const std::vector<std::pair<uint32_t, uint32_t>>& arts = sys.artOrder;
  for (size_t li = 0, ai = 0; li < labels.size() || ai < arts.size();) {
    if (ai < arts.size() && (li == labels.size() || arts[ai].first > labels[li].first))
      emitWorldArt(sys, items, arts[ai++].second, view, vb);
    else {
      emitLabel(sys, items, view, vb, labels[li].second);
      ++li;
    }
  }
}

// The frame's HUD items in draw order (text_system.h, "HUD draw order"): layer, art before
// text, creation order. Already in order when nothing was removed and layers are equal, so the
// sort usually costs one pass. Items with a repeated key are left out.
void gatherHud(TextSystem& sys, const TextFrameItems& items) {
  sys.hudOrder.clear();
  const ItemTable& arts = sys.items[int(TextComponent::VectorArt)];
  for (uint32_t i = 0; i < items.arts.size(); ++i)
    if (arts.frameSlots[i] != kNoSlot)
      sys.hudOrder.push_back({items.arts[i].layer, kHudArt, arts.slots[arts.frameSlots[i]].sequence, i});
  const ItemTable& texts = sys.items[int(TextComponent::Text)];
  for (uint32_t i = 0; i < items.texts.size(); ++i)
    if (texts.frameSlots[i] != kNoSlot)
      sys.hudOrder.push_back({items.texts[i].layer, kHudText, texts.slots[texts.frameSlots[i]].sequence, i});
  auto before = [](const HudItem& a, const HudItem& b) {
    return std::tie(a.layer, a.kind, a.sequence) < std::tie(b.layer, b.kind, b.sequence);
  };
  if (!std::is_sorted(sys.hudOrder.begin(), sys.hudOrder.end(), before))
    std::sort(sys.hudOrder.begin(), sys.hudOrder.end(), before);
}

// Depth slices of the HUD (docs/DESIGN.md §2): slice k of n at kHudDepth (n - k) / (n + 1), so
// each later slice is nearer and passes LESS over the ones drawn before it.
struct HudSlices {
  const DepthSlices& d;
  size_t count = 0;
  float depth(size_t slice) const { return d.stored(d.hud * float(count - slice) / float(count + 1)); }
  float step() const { return d.nearer(d.hud / float(count + 1)); }
};

// One HUD drawing: its shapes from `slice` on, one run each.
void emitHudArt(TextSystem& sys, const TextView& view, uint32_t slot, const ArtItem& a, const HudSlices& slices,
                size_t slice) {
  if (!a.visible) return;
  checkArt(sys, a, sys.problems);
  const bool bad = !sys.problems.empty();
  reportProblems(sys, TextComponent::VectorArt, slot, sys.problems);
  if (bad || a.opacity <= 0) return;
  const ArtSlot& art = *artFor(sys, a.art);
  double ax, ay;
  artAnchor(art, a.anchor, ax, ay);  // y up: the pixel y of the anchor is position + scale * (-ay)
  const ArtPlacement placement{float(a.positionPx[0] - a.scale * ax), float(a.positionPx[1] + a.scale * ay), a.scale};
  ArtPaint paint;
  paint.opacity = a.opacity;
  std::copy(a.tint, a.tint + 4, paint.tint);
  paint.clipPx = a.clipPx;
  noteBlur(sys, art);
  const size_t before = sys.runs.size(), firstCharacter = sys.characters.size();
  appendHudArt(art, placement, paint, sys.linearColor, view.width, view.height, slices.depth(slice), slices.step(),
               sys.characters, sys.runs);
  sys.stats.shapes += uint32_t(sys.runs.size() - before);
  sys.stats.glyphlets += artGlyphlets(art);
  noteDrawn(sys, TextComponent::VectorArt, slot, firstCharacter);
}

// A rich HUD text: one run per RichRun, each `base` turned by it (all at the text's depth, so
// a translucent text blends once where its runs overlap). With snapBaseline every line moves
// onto a whole row as plain text's do (`originY` already rounded), and all that belongs to the
// line with it: the frame's characters are made so, while the cached layout stays as it is.
void emitRichHudText(TextSystem& sys, const TextItem& text, const CachedLayout& cl, const gpu::GpuRun& base,
                     float originY, float sliceStep) {
  std::vector<double>& snaps = sys.lineSnaps;
  snaps.clear();
  if (text.snapBaseline) baselineSnaps(cl.layout, originY, text.sizePx, snaps);
  sys.stats.glyphlets += appendRichRuns(sys, cl, text.effects, base.color.w, 1.0f, text.sizePx, sys.richRuns, snaps);
  const float step = richLayerStep(sys.richRuns, sliceStep);
  for (const RichRun& r : sys.richRuns)
    sys.runs.push_back(richPassRun(sys, base, r, text.effects, text.color, 1.0f, step, sliceStep));
}

// One HUD text as a run at `depth` (its slice).
void emitHudText(TextSystem& sys, const TextView& view, uint32_t slot, const TextItem& text, const HudSlices& slices,
                 size_t slice) {
  if (!text.visible || text.utf8.empty()) return;
  if (!checkText(sys, text, sys.problems)) return reportProblems(sys, TextComponent::Text, slot, sys.problems);
  noteBlur(sys, text.effects);
  const double wrapEm = text.wrapWidthPx > 0 ? text.wrapWidthPx / text.sizePx : 0.0;
  ItemState& state = sys.items[int(TextComponent::Text)].slots[slot];
  const CachedLayout& cl =
      itemLayout(sys, state.layout, text, wrapEm, text.align, RichInput{text.spans, text.paragraph, text.sizePx});
  checkUtf8(cl, sys.problems);
  checkSpanProblems(cl, sys.problems);
  reportProblems(sys, TextComponent::Text, slot, sys.problems);
  double ax, ay;
  anchorPoint(cl.layout, wrapEm > 0 ? wrapEm : cl.layout.width, text.anchor, ax, ay);
  const float originX = float(text.positionPx[0] - ax * text.sizePx);
  float originY = float(text.positionPx[1] + ay * text.sizePx);
  if (text.snapBaseline) originY = std::round(originY);
  state.placement = {sys.frame, &cl, text.sizePx, originX, originY, text.snapBaseline};
  // The fill takes the last of the component's slices; effect runs the ones before it.
  gpu::GpuRun run = hudRun(originX, originY, text.sizePx, view.width, view.height, text.color,
                           slices.depth(slice + effectRuns(text.effects)));
  run.color = premultipliedColor(text.color, 1.0f, sys.linearColor);
  clipRun(run, text.clipPx);
  if (cl.rich) return emitRichHudText(sys, text, cl, run, originY, slices.step());
  const size_t firstCharacter = sys.characters.size();
  sys.stats.glyphlets += appendComponentRuns(sys, cl, text.effects, run, 1.0f, text.sizePx, slices.step());
  if (text.snapBaseline) {  // each run of the component: the layout's glyphs in order
    baselineSnaps(cl.layout, originY, text.sizePx, sys.lineSnaps);
    snapPens(sys, cl.layout, firstCharacter, 0, uint32_t(cl.layout.glyphs.size()), sys.lineSnaps, text.effects.slant);
  }
  float layerStep;  // colour glyphs' layers: runs after the fill, within its slice
  sys.stats.glyphlets += appendPlainColorLayers(sys, cl, text.color, text.effects, 1.0f, slices.step(), layerStep);
}

// HUD art and text in draw order, every run a depth slice of its own, each later one nearer.
// A drawing takes one slice per shape whether drawn or not, a text one.
void emitHud(TextSystem& sys, const TextFrameItems& items, const TextView& view) {
  gatherHud(sys, items);
  HudSlices slices{sys.depth};
  for (const HudItem& item : sys.hudOrder) {
    const ArtSlot* art = item.kind == kHudArt ? artFor(sys, items.arts[item.index].art) : nullptr;
    slices.count += item.kind == kHudText ? 1 + effectRuns(items.texts[item.index].effects)
                    : art                 ? art->colors.size()
                                          : 0;
  }
  const std::vector<uint32_t>& textSlots = sys.items[int(TextComponent::Text)].frameSlots;
  const std::vector<uint32_t>& artSlots = sys.items[int(TextComponent::VectorArt)].frameSlots;
  size_t slice = 0;
  for (const HudItem& item : sys.hudOrder) {
    sys.stats.components++;
    if (item.kind == kHudText) {
      const TextItem& text = items.texts[item.index];
      emitHudText(sys, view, textSlots[item.index], text, slices, slice);
      slice += 1 + effectRuns(text.effects);
      continue;
    }
    const ArtItem& a = items.arts[item.index];
    emitHudArt(sys, view, artSlots[item.index], a, slices, slice);
    const ArtSlot* art = artFor(sys, a.art);
    slice += art ? art->colors.size() : 0;
  }
}

// Glyphs built this frame reach the GPU before the draw. When they cannot (VulkanError), the
// characters may name glyphs the GPU does not have yet: this frame draws nothing.
void uploadGlyphs(const Context& ctx, TextSystem& sys) {
  try {
    syncGlyphTables(ctx, sys.gpu, sys.tables);
  } catch (const VulkanError&) {
    sys.characters.clear();
    sys.runs.clear();
    sys.stats.runs = sys.stats.characters = 0;
    throw;
  }
}

// Evicts layouts unused for a while; when strings change every frame the cache would
// otherwise grow by one entry per component per frame, so past twice the components it keeps
// only what the last two frames used.
void evictLayouts(TextSystem& sys) {
  const size_t limit = 2 * size_t(sys.stats.components) + 4096;
  if (sys.cache.size() > limit || sys.frame % 256 == 0) {
    const uint64_t keep = sys.cache.size() > limit ? 2 : kCacheKeepFrames;
    if (std::erase_if(sys.cache, [&](const auto& kv) { return kv.second.lastUsedFrame + keep < sys.frame; }))
      sys.cacheGeneration++;  // components' memos may point at erased entries
  }
}

// Every item's state found (or made) by its key; repeated keys reported.
void resolveFrameItems(TextSystem& sys, const TextFrameItems& items) {
  auto resolve = [&](TextComponent c, auto span) {
    resolveItems(sys.items[int(c)], span, sys.frame, sys.nextHudSequence, sys.duplicates);
    reportDuplicates(sys, c);
  };
  resolve(TextComponent::VectorArt, items.arts);  // HUD kinds first: creation order as it always was
  resolve(TextComponent::Text, items.texts);
  resolve(TextComponent::Label3D, items.labels);
  resolve(TextComponent::VectorArt3D, items.worldArts);
}

// States of items not given for a while are dropped, like evictLayouts: keys that change
// every frame would otherwise grow the tables by one state per item per frame, so past twice
// the items they keep only what the last two frames gave.
void evictItemState(TextSystem& sys, const TextFrameItems& items) {
  const size_t given[4] = {items.texts.size(), items.labels.size(), items.arts.size(), items.worldArts.size()};
  for (int c = 0; c < 4; ++c) {
    ItemTable& t = sys.items[c];
    const size_t limit = 2 * given[c] + 4096;
    if (t.slots.size() <= limit && sys.frame % 256 != 0) continue;
    const uint64_t keep = t.slots.size() > limit ? 2 : kCacheKeepFrames;
    if (sys.frame > keep) dropItems(t, sys.frame - keep);
  }
}

void prepareItems(const Context& ctx, TextSystem& sys, const TextFrameItems& items, std::span<const TextView> views,
                  bool entityKeys) {
  assert(!views.empty() && "prepareText needs a view");
  sys.frame++;
  sys.stats = TextStats{};
  sys.stats.renderer = sys.pipeline.desc.renderer;
  sys.diagnostics.clear();
  sys.characters.clear();
  sys.runs.clear();
  sys.entityKeys = entityKeys;
  startGlyphBudget(sys);
  resolveFrameItems(sys, items);
  beginViews(sys, views);
  const TextView& view = views[0];
  const ViewBasis& vb = sys.viewBases[0];
  gatherWorld(sys, items, view);
  emitWorld(sys, items, view, vb);
  sys.firstHudRun = sys.runs.size();
  emitHud(sys, items, view);
  placeLaterViews(sys, items);
  noteGlyphsDrawn(sys);
  enforceGlyphTableBudget(sys);
  if (sys.glyphUploads == GlyphUploads::OneShot) uploadGlyphs(ctx, sys);
  evictLayouts(sys);
  evictItemState(sys, items);
  finishGlyphBudget(sys);
  sys.stats.runs = uint32_t(sys.runs.size());
  sys.stats.characters = uint32_t(sys.characters.size());
}

}  // namespace

void prepareText(const Context& ctx, TextSystem& sys, Registry& registry, const TextView& view) {
  prepareText(ctx, sys, registry, std::span(&view, 1));
}

void prepareText(const Context& ctx, TextSystem& sys, Registry& registry, std::span<const TextView> views) {
  gatherRegistryItems(registry, sys.registryItems);
  prepareItems(ctx, sys, sys.registryItems.items(), views, true);
}

void prepareText(const Context& ctx, TextSystem& sys, const TextFrameItems& items, const TextView& view) {
  prepareItems(ctx, sys, items, std::span(&view, 1), false);
}

void prepareText(const Context& ctx, TextSystem& sys, const TextFrameItems& items, std::span<const TextView> views) {
  prepareItems(ctx, sys, items, views, false);
}

const TextStats& textStats(const TextSystem& sys) { return sys.stats; }
std::span<const gpu::GpuCharacter> frameCharacters(const TextSystem& sys) { return sys.characters; }
std::span<const gpu::GpuRun> frameRuns(const TextSystem& sys, uint32_t view) {
  return view == 0 ? std::span<const gpu::GpuRun>(sys.runs) : std::span<const gpu::GpuRun>(sys.viewRuns.at(view - 1));
}
const GlyphTables& glyphTables(const TextSystem& sys) { return sys.tables; }
const GpuGlyphTables& gpuGlyphTables(const TextSystem& sys) { return sys.gpu; }
const TextPipeline& textPipeline(const TextSystem& sys) { return sys.pipeline; }
uint32_t systemArtCount(const TextSystem& sys) { return uint32_t(sys.arts.size()); }
const ArtSlot& systemArt(const TextSystem& sys, ArtId art) { return sys.arts.at(art.index); }
const FontSlot& fontSlot(const TextSystem& sys, FontId font) { return sys.fonts.at(font.index)->slot; }
const ColorGlyphs& fontColorGlyphs(const TextSystem& sys, FontId font) { return sys.fonts.at(font.index)->colors; }

}  // namespace meshtext
