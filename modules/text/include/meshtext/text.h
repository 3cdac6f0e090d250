// meshtext — the text module's umbrella header. Each header below holds one concern:
//
//   meshtext/glyph.h         outlines, fonts, cubics to quadratics, glyph meshes, glyphlets
//   meshtext/glyph_tables.h  the GPU glyph tables on the CPU; glyphs built on first use
//   meshtext/baked_glyphs.h  glyphs baked into files ahead of time, loaded without building
//   meshtext/layout.h        shaping and paragraph layout, carets, hit tests
//   meshtext/renderer.h      glyph tables on the GPU; the one-draw text pipelines
//   meshtext/text_system.h   Text / Label3D components and the text system
//   meshtext/text_items.h    the text system fed by any ECS: a frame's items as spans
//   meshtext/rich_text.h     spans of colour, font, size, decoration and icons; markup
//   meshtext/vector.h        vector art: SVG import, strokes, VectorArt components
//   meshtext/gpu_types.h     limits and GPU structs shared by C++ and GLSL
//
// docs/DESIGN.md is the map: the method, the data flow, the GPU tables, the invariants.
#pragma once

#include "meshtext/baked_glyphs.h"
#include "meshtext/glyph.h"
#include "meshtext/glyph_tables.h"
#include "meshtext/gpu_types.h"
#include "meshtext/layout.h"
#include "meshtext/renderer.h"
#include "meshtext/rich_text.h"
#include "meshtext/text_items.h"
#include "meshtext/text_system.h"
#include "meshtext/vector.h"
