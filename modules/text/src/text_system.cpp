// The text system: Text (HUD) and Label3D (world) components -> per-frame characters and
// runs -> one mesh-shader draw (DESIGN.md §2). World labels come first, sorted back to
// front (translucent labels blend correctly), then HUD text at the near plane.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "meshtext/text.h"

namespace meshtext {

namespace {

// Depth slices (NDC, standard Z with LESS): HUD runs below kHudDepth, later runs nearer
// (so drawn on top); labels that ignore depth just behind them; depth-tested labels at
// their anchor's depth.
constexpr float kHudDepth = 1e-3f;
constexpr float kAlwaysVisibleDepth = 2e-3f;
constexpr float kLabelDepthBias = 1e-6f;  // towards the camera, so a label at a wall stays in front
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

// The cached layout of a string; lays it out (and builds its glyphs) on a miss.
const CachedLayout& layoutFor(TextSystem& sys, FontId font, std::string_view utf8, double wrapEm, TextAlign align) {
  std::string& key = sys.key;
  key.clear();
  key.append(reinterpret_cast<const char*>(&font.index), sizeof(font.index));
  key.append(reinterpret_cast<const char*>(&wrapEm), sizeof(wrapEm));
  key.push_back(char(align));
  key.append(utf8);
  auto it = sys.cache.find(key);
  if (it != sys.cache.end()) {
    it->second.lastUsedFrame = sys.frame;
    return it->second;
  }
  thread_local std::vector<LayoutFont> chain;
  thread_local std::vector<uint32_t> ids;
  fontChain(sys, font, chain, ids);
  CachedLayout entry;
  LayoutOptions options;
  options.wrapWidthEm = wrapEm;
  options.align = align;
  layoutParagraphs(chain, utf8, options, entry.layout);
  entry.lastUsedFrame = sys.frame;
  entry.utf8 = std::string(utf8);
  entry.font = font;
  entry.wrapEm = wrapEm;
  entry.align = align;
  entry.globalGlyphs.reserve(entry.layout.glyphs.size());
  // Build the glyphs this layout needs that no earlier layout needed.
  for (uint32_t c = 0; c < ids.size(); ++c) {
    SystemFont& f = *sys.fonts[ids[c]];
    sys.pendingGlyphs.clear();
    for (const GlyphPlacement& g : entry.layout.glyphs)
      if (g.font == c && g.glyphId < f.slot.state.size() && f.slot.state[g.glyphId] == 0)
        sys.pendingGlyphs.push_back(g.glyphId);
    if (!sys.pendingGlyphs.empty())
      sys.stats.glyphsBuiltThisFrame += buildGlyphs(sys.tables, f.slot, sys.pendingGlyphs, nullptr);
  }
  // Glyph ids past the font's entries would read another font's glyphs or past the tables
  // (here and in the task shader): HarfBuzz's glyph count (maxp) can exceed FreeType's (a
  // CFF font's charstrings), so those show the .notdef too.
  for (const GlyphPlacement& g : entry.layout.glyphs) {
    const FontSlot& slot = sys.fonts[ids[g.font]]->slot;
    entry.globalGlyphs.push_back(slot.base + (g.glyphId < slot.state.size() ? g.glyphId : 0));
  }
  for (uint32_t g : entry.globalGlyphs) {
    gpu::GpuGlyphEntry e;
    std::memcpy(&e, sys.tables.entries.data() + size_t(g) * sizeof(e), sizeof(e));
    entry.glyphlets += e.glyphletCount;
  }
  sys.stats.shapedThisFrame++;
  return sys.cache.emplace(key, std::move(entry)).first->second;
}

// A component's layout: its memo when it still matches, else the cache (and a new memo).
template <class C>
const CachedLayout& componentLayout(TextSystem& sys, C& c, double wrapEm, TextAlign align) {
  const CachedLayout* m = c.cachedLayout;
  if (m && c.cachedGeneration == sys.cacheGeneration && m->font.index == c.font.index && m->wrapEm == wrapEm &&
      m->align == align && m->utf8 == c.utf8) {
    const_cast<CachedLayout*>(m)->lastUsedFrame = sys.frame;
    return *m;
  }
  const CachedLayout& l = layoutFor(sys, c.font, c.utf8, wrapEm, align);
  c.cachedLayout = &l;
  c.cachedGeneration = sys.cacheGeneration;
  return l;
}

// Sorts (key, entity) pairs by key, descending, in linear time (LSD radix, 8 bits a pass):
// labels are ordered back to front every frame, for every label.
void radixSortDescending(std::vector<std::pair<uint32_t, Entity>>& v, std::vector<std::pair<uint32_t, Entity>>& tmp) {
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

gpu::vec4 runColor(const TextSystem& sys, const float srgb[4], float alphaScale) {
  const float a = srgb[3] * alphaScale;
  auto c = [&](float v) { return (sys.linearColor ? srgbToLinear(v) : v) * a; };
  return {c(srgb[0]), c(srgb[1]), c(srgb[2]), a};
}

void appendCharacters(TextSystem& sys, const CachedLayout& cl, uint32_t run) {
  const auto& glyphs = cl.layout.glyphs;
  for (size_t i = 0; i < glyphs.size(); ++i)
    sys.characters.push_back({{float(glyphs[i].x), float(glyphs[i].y)}, cl.globalGlyphs[i], run});
}

}  // namespace

Expected<std::unique_ptr<TextSystem>> createTextSystem(const Context& ctx, const TextPipelineDesc& desc) {
  auto sys = std::make_unique<TextSystem>();
  auto pipeline = createTextPipeline(ctx, desc);
  if (!pipeline) return Error{pipeline.error()};
  sys->pipeline = *pipeline;
  sys->linearColor = desc.colorFormat == VK_FORMAT_R8G8B8A8_SRGB || desc.colorFormat == VK_FORMAT_B8G8R8A8_SRGB;
  return sys;
}

void destroyTextSystem(const Context& ctx, TextSystem& sys) {
  destroyTextPipeline(ctx, sys.pipeline);
  destroyGpuGlyphTables(ctx, sys.gpu);
  for (auto& f : sys.fonts) destroyShapingFont(f->shaping);
  sys.fonts.clear();
  sys.cache.clear();
}

Expected<FontId> addSystemFont(TextSystem& sys, const std::string& path, const FontOptions& options,
                               std::vector<FontId> fallbacks) {
  Expected<Font> font = loadFont(path, options);
  if (!font) return Error{font.error()};
  auto f = std::make_unique<SystemFont>();
  Expected<ShapingFont> shaping = createShapingFont(fontBytes(*font), options.faceIndex, path);
  if (!shaping) return Error{shaping.error()};
  f->shaping = *shaping;
  f->slot = addFont(sys.tables, *font);
  f->fallbacks = std::move(fallbacks);
  sys.fonts.push_back(std::move(f));
  return FontId{uint32_t(sys.fonts.size() - 1)};
}

const TextLayout& measureText(TextSystem& sys, FontId font, std::string_view utf8, float sizePx, float wrapWidthPx,
                              TextAlign align) {
  return layoutFor(sys, font, utf8, wrapWidthPx > 0 ? wrapWidthPx / sizePx : 0.0, align).layout;
}

void prepareText(const Context& ctx, TextSystem& sys, Registry& registry, const TextView& view) {
  sys.frame++;
  sys.stats = TextStats{};
  sys.characters.clear();
  sys.runs.clear();
  sys.worldOrder.clear();
  const glm::mat4 viewProj = view.projection * view.view;
  const glm::mat4 cameraWorld = glm::inverse(view.view);
  const glm::vec3 cameraRight = glm::normalize(glm::vec3(cameraWorld[0]));
  const glm::vec3 cameraUp = glm::normalize(glm::vec3(cameraWorld[1]));
  const float p11 = std::abs(view.projection[1][1]);

  // World labels: visible ones, back to front. A non-negative float's bits order like the
  // float, so distances sort as 32-bit keys.
  std::vector<std::pair<uint32_t, Entity>>& labels = sys.worldOrder;
  ::meshtext::view<Label3D, Transform>(registry).each([&](Entity e, Label3D& label, Transform& t) {
    sys.stats.components++;
    if (label.utf8.empty() || !label.font.valid()) return;
    const glm::vec3 p = glm::vec3(t.world[3]) + label.offsetWorld;
    const float dist = glm::length(p - view.cameraPosition);
    if (dist >= label.fadeEndMeters) return;
    uint32_t key;
    std::memcpy(&key, &dist, sizeof(key));
    labels.push_back({key, e});
  });
  radixSortDescending(labels, sys.worldScratch);

  for (const auto& [key, e] : labels) {
    float dist;
    std::memcpy(&dist, &key, sizeof(dist));
    Label3D& label = get<Label3D>(registry, e);
    const Transform& t = get<Transform>(registry, e);
    const glm::vec3 p = glm::vec3(t.world[3]) + label.offsetWorld;
    const glm::vec4 clip = viewProj * glm::vec4(p, 1.0f);
    if (clip.w <= 0) continue;  // behind the camera
    float fade = 1.0f;
    if (dist > label.fadeStartMeters)
      fade = std::clamp((label.fadeEndMeters - dist) / (label.fadeEndMeters - label.fadeStartMeters), 0.0f, 1.0f);
    if (fade <= 0) continue;
    glm::vec3 right = cameraRight, up = cameraUp;
    if (!label.billboard) {
      right = glm::normalize(glm::vec3(t.world[0]));
      up = glm::normalize(glm::vec3(t.world[1]));
      const glm::vec3 normal = glm::cross(right, up);
      if (glm::dot(normal, view.cameraPosition - p) < 0) {  // seen from behind
        if (label.hideFromBehind) continue;
        right = -right;  // turned to read correctly
      }
    }
    // Metres per em: constant screen size scales with the depth (clip w): 1 px at depth w is
    // 2 w / (H * P11) metres.
    const float s = label.constantScreenSize ? label.size * 2.0f * clip.w / (float(view.height) * p11) : label.size;
    const CachedLayout& cl = componentLayout(sys, label, 0.0, TextAlign::Center);
    double ax, ay;
    anchorPoint(cl.layout, cl.layout.width, label.anchor, ax, ay);
    glm::mat4 model(1.0f);
    model[0] = glm::vec4(right * s, 0);
    model[1] = glm::vec4(up * s, 0);
    model[2] = glm::vec4(glm::cross(right, up), 0);
    model[3] = glm::vec4(p - right * (s * float(ax)) - up * (s * float(ay)), 1);
    const glm::mat4 m = viewProj * model;
    gpu::GpuRun run{};
    std::memcpy(run.transform.m, &m[0][0], sizeof(run.transform.m));
    run.color = runColor(sys, label.color, fade);
    run.clip = {1, 1, 0, 0};
    run.flags = MT_RUN_WORLD;
    run.depth = label.depthTested ? std::max(0.0f, clip.z / clip.w - kLabelDepthBias) : kAlwaysVisibleDepth;
    appendCharacters(sys, cl, uint32_t(sys.runs.size()));
    sys.stats.glyphlets += cl.glyphlets;
    sys.runs.push_back(run);
  }

  // HUD text, in component order, each later run nearer.
  const size_t hudCount = componentCount<Text>(registry);
  size_t hudIndex = 0;
  ::meshtext::view<Text>(registry).each([&](Entity, Text& text) {
    sys.stats.components++;
    const size_t k = hudIndex++;
    if (!text.visible || text.utf8.empty() || !text.font.valid()) return;
    const double wrapEm = text.wrapWidthPx > 0 ? text.wrapWidthPx / text.sizePx : 0.0;
    const CachedLayout& cl = componentLayout(sys, text, wrapEm, text.align);
    double ax, ay;
    anchorPoint(cl.layout, wrapEm > 0 ? wrapEm : cl.layout.width, text.anchor, ax, ay);
    const float depth = kHudDepth * float(hudCount - k) / float(hudCount + 1);
    gpu::GpuRun run = hudRun(float(text.positionPx[0] - ax * text.sizePx), float(text.positionPx[1] + ay * text.sizePx),
                             text.sizePx, view.width, view.height, text.color, depth);
    run.color = runColor(sys, text.color, 1.0f);
    appendCharacters(sys, cl, uint32_t(sys.runs.size()));
    sys.stats.glyphlets += cl.glyphlets;
    sys.runs.push_back(run);
  });

  // Glyphs built this frame reach the GPU before the draw; old layouts leave the cache.
  syncGlyphTables(ctx, sys.gpu, sys.tables);
  // Evict layouts unused for a while; when strings change every frame the cache would
  // otherwise grow by one entry per component per frame, so past twice the components it
  // keeps only what the last two frames used.
  const size_t limit = 2 * size_t(sys.stats.components) + 4096;
  if (sys.cache.size() > limit || sys.frame % 256 == 0) {
    const uint64_t keep = sys.cache.size() > limit ? 2 : kCacheKeepFrames;
    if (std::erase_if(sys.cache, [&](const auto& kv) { return kv.second.lastUsedFrame + keep < sys.frame; }))
      sys.cacheGeneration++;  // components' memos may point at erased entries
  }

  sys.stats.runs = uint32_t(sys.runs.size());
  sys.stats.characters = uint32_t(sys.characters.size());
}

void recordTextSystem(const Context& ctx, Frame& frame, TextSystem& sys, const TextView& view) {
  const TextDrawInfo info =
      recordText(ctx, frame, sys.pipeline, sys.gpu, sys.characters, sys.runs, view.width, view.height);
  sys.stats.draws = info.characters ? 1 : 0;
}

}  // namespace meshtext
