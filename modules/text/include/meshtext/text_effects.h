// meshtext text effects — outline, hard shadow, faux bold and slant of a Text or Label3D
// (system/effects.cpp, docs/DESIGN.md §2 "Text effects"). Every effect is drawn from the glyph
// outlines themselves, in the frame's one draw: an effect is a run of its own (its colour, its
// transform, its depth slice), drawn before the text's own run, so it lies under the fill.
//
//   runs of one component, in draw order:   shadow   outline   fill
//                                            (farthest slice ... nearest slice)
//
// Lengths are in em of the component's size (pixels per em for Text and constant-size labels,
// metres per em otherwise), so an effect scales with the text and works under perspective.
// A shadow's blur is in pixels on screen (CSS text-shadow's blur radius), also for world labels.
// A component with outline, shadow or faux bold is drawn without stem darkening. Colour (COLR)
// glyphs cast the shadow of their layers' union and are outlined by it, grown; rich text's
// underlines and strikethroughs get both (the line grown), inline icons the shadow only.
#pragma once

#include <cmath>
#include <cstdint>

namespace meshtext {

// Grown glyphs (outline, faux bold) are built per (font, growth) with growths quantised to
// steps of 1/256 em: at 64 px per em a step is 1/4 px. A growth is the distance every edge
// of the glyph moves out (the outline's width, the bold strength per side).
constexpr double kEffectStepEm = 1.0 / 256;
// The largest growth (outline + bold), em: past half an em the grown glyphs of neighbouring
// characters reach beyond the next four characters that overlaps are resolved against.
constexpr double kEffectMaxGrowthEm = 0.25;
// The steps of a growth (em), rounded to the nearest; 0 for none (or a growth below half a step).
inline uint32_t effectSteps(double growthEm) {
  return growthEm > 0 ? uint32_t(std::lround(std::fmin(growthEm, kEffectMaxGrowthEm) / kEffectStepEm)) : 0;
}

struct TextEffects {
  // Outline: the glyphs grown by this width (every edge moved out by it), drawn under the
  // fill in `outlineColor`. 0: none. At most kEffectMaxGrowthEm together with boldEm.
  float outlineEm = 0;
  float outlineColor[4] = {0, 0, 0, 1};  // sRGB, straight alpha
  // Hard shadow: a copy of the text (outline included) moved by this offset, x right and y
  // down as seen by the viewer (CSS text-shadow), in `shadowColor`, under everything else.
  // shadowColor[3] = 0: none.
  float shadowOffsetEm[2] = {0.05f, 0.05f};
  float shadowColor[4] = {0, 0, 0, 0};  // sRGB, straight alpha
  // Soft shadow: CSS text-shadow's blur radius, pixels on screen (under perspective too): the
  // shadow's coverage is that of the hard shadow convolved with a Gaussian of standard
  // deviation shadowBlurPx / 2. 0: hard-edged. At most kMaxShadowBlurPx. Drawn soft in every
  // anti-aliasing mode and by both renderers, in the frame's one draw (docs/DESIGN.md §2).
  float shadowBlurPx = 0;
  // Faux bold: the glyphs grown by this strength on every side (the fill of a family without
  // a bold face), advances unchanged. 0: none.
  float boldEm = 0;
  // Faux slant: each glyph sheared about its own baseline, x += slant * y (y up), 0.2 ~ 11.3
  // degrees; advances and line positions unchanged, the ink leans right for slant > 0. 0: none.
  float slant = 0;
};

// Rich text spans asking for a bold or italic face the family lacks (TextSpan::fauxBold,
// fauxItalic; markup's <b>, <i>) are drawn with their glyphs grown by kFauxBoldEm on every side
// (FreeType's FT_GlyphSlot_Embolden strength, em / 24 in all) and sheared by kFauxItalicSlant
// (about 12 degrees, as FT_GlyphSlot_Oblique), added to the component's own boldEm and slant.
constexpr float kFauxBoldEm = 1.0f / 48;
constexpr float kFauxItalicSlant = 0.2126f;

// The largest shadow blur radius, px (a blurred glyph's pixels grow with its square).
constexpr float kMaxShadowBlurPx = 64;

inline bool hasOutline(const TextEffects& fx) { return effectSteps(fx.outlineEm) > 0; }
inline bool hasShadow(const TextEffects& fx) { return fx.shadowColor[3] > 0; }
// Runs a component with these effects draws besides its own: 0, 1 or 2.
inline uint32_t effectRuns(const TextEffects& fx) { return uint32_t(hasOutline(fx)) + uint32_t(hasShadow(fx)); }

}  // namespace meshtext
