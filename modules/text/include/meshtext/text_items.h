// meshtext text items — the text system's data-oriented entry point (system/text_system.cpp,
// system/item_state.cpp): a frame's text as spans of plain structs, for engines with an ECS of
// their own (EnTT, flecs, structure-of-arrays) that would otherwise copy their components into
// meshtext's Registry every frame. prepareText(ctx, system, registry, view) is a feeder of
// this entry point: it builds the spans from the Registry's pools and calls it.
//
// Each item is the fields of its component (meshtext/text_system.h, meshtext/vector.h) plus a
// 64-bit key the engine chooses, stable for as long as the thing it names lives (an entity id
// with its generation, a pointer's bits, a hash of a name). What meshtext remembers between
// frames is keyed by (kind of item, key) instead of by Entity: the layout an item used last,
// the diagnostics it reported (once per item and change), its place in the HUD's creation
// order and where it was drawn (textBounds). Keys must be unique within one kind of item in a
// frame; a text item and a label may share one. The Registry feeder's key of an entity is
// Entity::bits (index and version).
//
// Cost: an item points at the engine's string (std::string_view; it must stay valid until
// prepareText returns) and nothing is copied but the item itself; once warm (the same keys
// frame after frame) a frame allocates nothing (docs/CONTRIBUTING.md §7). Finding an item's
// state is one compare when the item is at the same position as last frame, else a hash
// lookup. State of keys not given for a while is dropped (text_system.cpp, evictItemState).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "meshtext/text_system.h"
#include "meshtext/vector.h"

namespace meshtext {

// HUD text, framebuffer pixels (y down): the fields of Text, its string as a view.
struct TextItem : TextFields {
  uint64_t key = 0;                 // the engine's, unique among the frame's TextItems
  std::string_view utf8;            // not copied; valid until prepareText returns
  std::span<const TextSpan> spans;  // Text::spans (meshtext/rich_text.h); likewise not copied
};

// A label in the world: the fields of Label3D and the world matrix that places it.
struct LabelItem : Label3DFields {
  uint64_t key = 0;  // unique among the frame's LabelItems
  std::string_view utf8;
  std::span<const TextSpan> spans;  // Label3D::spans, not copied
  // World from local, column-major (Transform::world); the label sits at its translation plus
  // offsetWorld. Null: the label is skipped and reported (field "Transform").
  const glm::mat4* world = nullptr;
};

// HUD vector art: the fields of VectorArt.
struct ArtItem : VectorArt {
  uint64_t key = 0;  // unique among the frame's ArtItems
};

// Vector art in the world: the fields of VectorArt3D and the world matrix that places it.
struct WorldArtItem : VectorArt3D {
  uint64_t key = 0;                  // unique among the frame's WorldArtItems
  const glm::mat4* world = nullptr;  // as LabelItem::world
};

// A frame's items. Order matters only where draw order does not decide: world items at equal
// distance are drawn in span order, and HUD items new in the same frame take their places in
// creation order in span order (text_system.h, "HUD draw order").
struct TextFrameItems {
  std::span<const TextItem> texts;
  std::span<const LabelItem> labels;
  std::span<const ArtItem> arts;
  std::span<const WorldArtItem> worldArts;
};

// prepareText of a frame given as items (the registry overload's contract otherwise: lays out
// what changed, builds new glyphs, fills the per-frame buffers; recordTextSystem then records
// the draw). Diagnostics (textDiagnostics) carry the item's key; their message names the key
// ("Text of key 42: ...") and their `entity` is kNullEntity. An item whose key repeats one of
// an earlier item of the same kind in the frame is skipped and reported (field "key").
void prepareText(const Context& ctx, TextSystem& system, const TextFrameItems& items, const TextView& view);
// The same for several views (prepareText of a Registry with views, meshtext/text_system.h).
void prepareText(const Context& ctx, TextSystem& system, const TextFrameItems& items, std::span<const TextView> views);

// textBounds of the TextItem with this key (the Registry overload: key = Entity::bits).
std::optional<TextBoundsPx> textBounds(const TextSystem& system, uint64_t key);
// labelBounds, artBounds and worldArtBounds of the item of this kind with this key.
std::optional<PixelBoundsPx> itemPixelBounds(const TextSystem& system, TextComponent component, uint64_t key,
                                             uint32_t view = 0);

// Vectors to build a frame's items in, kept from frame to frame so that building them
// allocates nothing once warm.
struct TextItemVectors {
  std::vector<TextItem> texts;
  std::vector<LabelItem> labels;
  std::vector<ArtItem> arts;
  std::vector<WorldArtItem> worldArts;
  TextFrameItems items() const { return {texts, labels, arts, worldArts}; }
};
// The items a Registry's components give (what prepareText(ctx, system, registry, view)
// draws), for engines moving from the Registry to items and for tests: pointers into the
// registry's pools (strings, Transform::world), valid until the registry changes. Replaces
// the contents of `out`.
void gatherRegistryItems(Registry& registry, TextItemVectors& out);

}  // namespace meshtext
