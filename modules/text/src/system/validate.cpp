// Checks of the components' input (meshtext/text_system.h, "Bad input in components"): ids,
// sizes, positions and colours that cannot be drawn are reported and the component skipped;
// invalid UTF-8 (RFC 3629) is reported with its byte offset and drawn as U+FFFD. A component
// reports once per change: the hash of its problems is kept per entity and component type.
#include <cmath>
#include <cstdio>

#include "text_system_state.h"

namespace meshtext {

namespace {

// A float as text: "NaN", "inf", "-inf", else the shortest %g form.
std::string floatText(float v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char b[32];
  std::snprintf(b, sizeof b, "%g", double(v));
  return b;
}

// Field names of the arrays checked element by element (InputProblem::field: static storage).
constexpr const char* kPositionPx[] = {"positionPx[0]", "positionPx[1]"};
constexpr const char* kColor[] = {"color[0]", "color[1]", "color[2]", "color[3]"};
constexpr const char* kOffsetWorld[] = {"offsetWorld[0]", "offsetWorld[1]", "offsetWorld[2]"};
constexpr const char* kWorldTranslation[] = {"Transform::world[3][0]", "Transform::world[3][1]",
                                             "Transform::world[3][2]"};
constexpr const char* kTint[] = {"tint[0]", "tint[1]", "tint[2]", "tint[3]"};
constexpr const char* kOutlineColor[] = {"effects.outlineColor[0]", "effects.outlineColor[1]",
                                         "effects.outlineColor[2]", "effects.outlineColor[3]"};
constexpr const char* kShadowColor[] = {"effects.shadowColor[0]", "effects.shadowColor[1]", "effects.shadowColor[2]",
                                        "effects.shadowColor[3]"};
constexpr const char* kShadowOffset[] = {"effects.shadowOffsetEm[0]", "effects.shadowOffsetEm[1]"};
constexpr const char* kClipPx[] = {"clipPx.x0", "clipPx.y0", "clipPx.x1", "clipPx.y1"};

template <size_t N>
void finite(const char* const (&fields)[N], const float* v, std::vector<InputProblem>& out) {
  for (size_t i = 0; i < N; ++i)
    if (!std::isfinite(v[i])) out.push_back({fields[i], floatText(v[i]), "must be finite"});
}

void positive(const char* field, float v, std::vector<InputProblem>& out) {
  if (!(std::isfinite(v) && v > 0)) out.push_back({field, floatText(v), "must be finite and above 0"});
}

void notNan(const char* field, float v, std::vector<InputProblem>& out) {
  if (std::isnan(v)) out.push_back({field, floatText(v), "must not be NaN"});
}

void font(const TextSystem& sys, FontId id, std::vector<InputProblem>& out) {
  if (fontExists(sys, id)) return;
  const std::string have = " (the system has " + std::to_string(sys.fonts.size()) + " fonts)";
  out.push_back({"font", (id.valid() ? std::to_string(id.index) : std::string("not set")) + have,
                 "must be a FontId from addSystemFont"});
}

void art(const TextSystem& sys, ArtId id, std::vector<InputProblem>& out) {
  if (id.valid() && id.index < sys.arts.size()) return;
  const std::string have = " (the system has " + std::to_string(sys.arts.size()) + " drawings)";
  out.push_back({"art", (id.valid() ? std::to_string(id.index) : std::string("not set")) + have,
                 "must be an ArtId from addSystemArt or addSystemSvg"});
}

// A clip rectangle: finite corners, x1 >= x0 and y1 >= y0 (equal: nothing is kept).
// The paragraph style (rich_text.h): finite letter spacing, a finite line height above 0.
void paragraph(const ParagraphStyle& p, std::vector<InputProblem>& out) {
  if (!std::isfinite(p.letterSpacingEm))
    out.push_back({"paragraph.letterSpacingEm", floatText(p.letterSpacingEm), "must be finite"});
  positive("paragraph.lineHeight", p.lineHeight, out);
}

void clip(const std::optional<ClipRectPx>& rect, std::vector<InputProblem>& out) {
  if (!rect) return;
  const float v[4] = {rect->x0, rect->y0, rect->x1, rect->y1};
  const size_t first = out.size();
  finite(kClipPx, v, out);
  if (out.size() != first) return;
  if (rect->x1 < rect->x0)
    out.push_back({"clipPx.x1", floatText(rect->x1), "must not be below clipPx.x0 = " + floatText(rect->x0)});
  if (rect->y1 < rect->y0)
    out.push_back({"clipPx.y1", floatText(rect->y1), "must not be below clipPx.y0 = " + floatText(rect->y0)});
}

// Text effects (meshtext/text_effects.h): finite colours and offsets, growths in
// [0, kEffectMaxGrowthEm] together, a slant within [-1, 1] (45 degrees), a shadow blur within
// [0, kMaxShadowBlurPx].
void effects(const TextEffects& fx, std::vector<InputProblem>& out) {
  finite(kOutlineColor, fx.outlineColor, out);
  finite(kShadowColor, fx.shadowColor, out);
  finite(kShadowOffset, fx.shadowOffsetEm, out);
  // (A warm frame allocates nothing: messages are made only for a problem.)
  if (!(std::isfinite(fx.outlineEm) && fx.outlineEm >= 0))
    out.push_back({"effects.outlineEm", floatText(fx.outlineEm), "must be finite and not negative"});
  if (!(std::isfinite(fx.boldEm) && fx.boldEm >= 0))
    out.push_back({"effects.boldEm", floatText(fx.boldEm), "must be finite and not negative"});
  else if (std::isfinite(fx.outlineEm) && double(fx.outlineEm) + fx.boldEm > kEffectMaxGrowthEm * (1 + 1e-6))
    out.push_back({"effects.outlineEm", floatText(fx.outlineEm),
                   "plus effects.boldEm = " + floatText(fx.boldEm) + " must be at most " +
                       floatText(float(kEffectMaxGrowthEm)) + " em"});
  if (!(std::abs(fx.slant) <= 1)) out.push_back({"effects.slant", floatText(fx.slant), "must be within [-1, 1]"});
  if (!(fx.shadowBlurPx >= 0 && fx.shadowBlurPx <= kMaxShadowBlurPx))
    out.push_back({"effects.shadowBlurPx", floatText(fx.shadowBlurPx),
                   "must be within [0, " + floatText(kMaxShadowBlurPx) + "] px"});
}

// A world component's entity must have a Transform (an item its world matrix): it places the
// component.
bool placed(const char* component, const glm::mat4* world, std::vector<InputProblem>& out) {
  if (world) return true;
  out.push_back({"Transform", "missing",
                 std::string("a ") + component + " is placed by its entity's Transform (add one; updateTransforms " +
                     "computes its world matrix)"});
  return false;
}

bool drawable(const std::vector<InputProblem>& problems, size_t first) {
  for (size_t i = first; i < problems.size(); ++i)
    if (problems[i].skip) return false;
  return true;
}

// FNV-1a (64 bits) over each problem's field and value; never 0 (0: no problems).
uint64_t problemsHash(const std::vector<InputProblem>& problems) {
  uint64_t h = 14695981039346656037ull;
  auto mix = [&](std::string_view s) {
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    h = (h ^ 0xFF) * 1099511628211ull;  // separator: "ab"+"c" differs from "a"+"bc"
  };
  for (const InputProblem& p : problems) {
    mix(p.field);
    mix(p.value);
  }
  return h | 1;
}

// "Text of entity 3 (version 0)" (the Registry feeder) or "Text of key 42".
std::string itemName(const TextSystem& sys, TextComponent component, uint64_t key) {
  const Entity e{uint32_t(key)};
  return std::string(componentName(component)) +
         (sys.entityKeys
              ? " of entity " + std::to_string(entityIndex(e)) + " (version " + std::to_string(entityVersion(e)) + ")"
              : " of key " + std::to_string(key));
}

TextDiagnostic diagnostic(const TextSystem& sys, uint64_t key, TextComponent component, const InputProblem& p) {
  TextDiagnostic d;
  d.key = key;
  d.entity = sys.entityKeys ? Entity{uint32_t(key)} : kNullEntity;
  d.component = component;
  d.field = p.field;
  d.value = p.value;
  d.byteOffset = p.byte;
  d.skipped = p.skip;
  d.message = itemName(sys, component, key) + ": " + p.field + " = " + p.value + ": " + p.rule +
              (p.skip   ? "; the component is not drawn"
               : p.done ? std::string("; ") + p.done
                        : "; drawn with U+FFFD in its place");
  return d;
}

}  // namespace

const char* componentName(TextComponent component) {
  switch (component) {
    case TextComponent::Text: return "Text";
    case TextComponent::Label3D: return "Label3D";
    case TextComponent::VectorArt: return "VectorArt";
    case TextComponent::VectorArt3D: return "VectorArt3D";
  }
  return "component";
}

bool fontExists(const TextSystem& sys, FontId id) { return id.valid() && id.index < sys.fonts.size(); }

bool checkText(const TextSystem& sys, const TextItem& text, std::vector<InputProblem>& out) {
  const size_t first = out.size();
  font(sys, text.font, out);
  positive("sizePx", text.sizePx, out);
  finite(kPositionPx, text.positionPx, out);
  finite(kColor, text.color, out);
  if (!(std::isfinite(text.wrapWidthPx) && text.wrapWidthPx >= 0))
    out.push_back({"wrapWidthPx", floatText(text.wrapWidthPx), "must be finite and not negative (0: no wrapping)"});
  clip(text.clipPx, out);
  paragraph(text.paragraph, out);
  effects(text.effects, out);
  return drawable(out, first);
}

bool checkLabel(const TextSystem& sys, const LabelItem& label, std::vector<InputProblem>& out) {
  const size_t first = out.size();
  font(sys, label.font, out);
  positive("size", label.size, out);
  finite(kOffsetWorld, &label.offsetWorld[0], out);
  if (placed("Label3D", label.world, out)) finite(kWorldTranslation, &(*label.world)[3][0], out);
  finite(kColor, label.color, out);
  notNan("fadeStartMeters", label.fadeStartMeters, out);
  notNan("fadeEndMeters", label.fadeEndMeters, out);
  paragraph(label.paragraph, out);
  effects(label.effects, out);
  return drawable(out, first);
}

bool checkArt(const TextSystem& sys, const ArtItem& a, std::vector<InputProblem>& out) {
  const size_t first = out.size();
  art(sys, a.art, out);
  positive("scale", a.scale, out);
  finite(kPositionPx, a.positionPx, out);
  notNan("opacity", a.opacity, out);
  finite(kTint, a.tint, out);
  clip(a.clipPx, out);
  return drawable(out, first);
}

bool checkWorldArt(const TextSystem& sys, const WorldArtItem& a, std::vector<InputProblem>& out) {
  const size_t first = out.size();
  art(sys, a.art, out);
  positive("metresPerUnit", a.metresPerUnit, out);
  finite(kOffsetWorld, &a.offsetWorld[0], out);
  if (placed("VectorArt3D", a.world, out)) finite(kWorldTranslation, &(*a.world)[3][0], out);
  notNan("opacity", a.opacity, out);
  finite(kTint, a.tint, out);
  return drawable(out, first);
}

void checkUtf8(const CachedLayout& layout, std::vector<InputProblem>& out) {
  if (layout.invalidByte == UINT32_MAX) return;
  char b[64];
  std::snprintf(b, sizeof b, "invalid UTF-8 at byte %u (0x%02X)", layout.invalidByte,
                unsigned(static_cast<unsigned char>(layout.utf8[layout.invalidByte])));
  out.push_back({"utf8", b, "must be valid UTF-8 (RFC 3629)", false, layout.invalidByte});
}

void reportProblems(TextSystem& sys, TextComponent component, uint32_t slot, std::vector<InputProblem>& problems) {
  ItemState& item = sys.items[int(component)].slots[slot];
  if (problems.empty()) {
    item.problemsHash = 0;  // fixed: a later problem is reported again
    return;
  }
  sys.stats.invalidComponents++;
  const uint64_t hash = problemsHash(problems);
  if (item.problemsHash != hash) {
    for (const InputProblem& p : problems) sys.diagnostics.push_back(diagnostic(sys, item.key, component, p));
    sys.stats.diagnostics += uint32_t(problems.size());
    item.problemsHash = hash;
  }
  problems.clear();
}

void reportDuplicates(TextSystem& sys, TextComponent component) {
  ItemTable& table = sys.items[int(component)];
  for (uint64_t key : sys.duplicates) {
    sys.stats.components++;
    sys.stats.invalidComponents++;
    ItemState& first = table.slots[findItem(table, key)];
    if (first.duplicateReported) continue;  // this streak of frames with the key repeated
    first.duplicateReported = true;
    const InputProblem p{"key", std::to_string(key),
                         std::string("must be unique among the frame's ") + componentName(component) +
                             " items (an earlier item has it)"};
    sys.diagnostics.push_back(diagnostic(sys, key, component, p));
    sys.stats.diagnostics++;
  }
  sys.duplicates.clear();
}

std::span<const TextDiagnostic> textDiagnostics(const TextSystem& sys) { return sys.diagnostics; }

}  // namespace meshtext
