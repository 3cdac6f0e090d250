// Internal (not installed): the state behind the opaque TextSystem of meshtext/text_system.h.
#pragma once

#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "meshtext/text_system.h"
#include "meshtext/vector.h"

namespace meshtext {

struct SystemFont {
  FontSlot slot;
  ShapingFont shaping;
  std::vector<FontId> fallbacks;  // tried in order for characters this font lacks
};

struct CachedLayout {
  TextLayout layout;
  std::vector<uint32_t> globalGlyphs;  // per layout glyph: the global glyph index
  uint64_t glyphlets = 0;              // launched by the whole layout (statistics)
  uint64_t lastUsedFrame = 0;
  // What it was laid out for (components' memos compare against these).
  std::string utf8;
  FontId font;
  double wrapEm = 0;
  TextAlign align = TextAlign::Left;
};

// What a component was last laid out with: checked against the component before use.
struct LayoutMemo {
  CachedLayout* layout = nullptr;
  uint64_t generation = 0;            // TextSystem::cacheGeneration when it was stored
  uint32_t entityBits = 0xFFFFFFFFu;  // the entity (index and version) it belongs to
};

struct TextSystem {
  std::vector<std::unique_ptr<SystemFont>> fonts;
  std::vector<ArtSlot> arts;  // vector art (meshtext/vector.h)
  GlyphTables tables;
  GpuGlyphTables gpu;
  TextPipeline pipeline;
  bool linearColor = false;  // linearRunColors: colours are converted to linear
  std::unordered_map<std::string, CachedLayout> cache;
  uint64_t cacheGeneration = 1;  // bumped when entries are evicted (memos go stale)
  uint64_t frame = 0;
  // Per frame, reused (no allocation once warmed up).
  std::vector<gpu::GpuCharacter> characters;
  std::vector<gpu::GpuRun> runs;
  std::vector<std::pair<uint32_t, Entity>> worldOrder, worldScratch;  // (distance key, label): radix sort
  std::vector<std::pair<uint32_t, Entity>> artOrder;                  // (distance key, world vector art), likewise
  std::vector<uint32_t> pendingGlyphs;
  std::string key;
  // Per entity index: the cached layout its Text / Label3D used last (valid while the
  // entity's version and the cache generation match).
  std::vector<LayoutMemo> textMemos, labelMemos;
  TextStats stats;
};

}  // namespace meshtext
