# meshtext::text — the product: glyph building, glyph tables, shaping and layout, vector
# art, the one-draw text pipelines and the text system. A folder per stage (docs/DESIGN.md §5).
add_library(meshtext_text ${MESHTEXT_LIBRARY_TYPE}
  # glyph/: outline -> fill-region resolution -> curve splitting -> CDT -> glyphlets
  src/glyph/font.cpp
  src/glyph/outline.cpp
  src/glyph/pieces.cpp
  src/glyph/resolve.cpp
  src/glyph/split.cpp
  src/glyph/mesh.cpp
  src/glyph/glyphlets.cpp
  src/glyph/embolden.cpp
  src/glyph/color.cpp
  # layout/: shaping (HarfBuzz), paragraphs (FriBidi, libunibreak)
  src/layout/shaping.cpp
  src/layout/measure.cpp
  src/layout/paragraph.cpp
  src/layout/spans.cpp
  src/layout/markup.cpp
  src/layout/decorations.cpp
  # vector/: SVG import (tinyxml2), arcs, strokes, drawings in the glyph tables
  src/vector/arc.cpp
  src/vector/stroke.cpp
  src/vector/svg_values.cpp
  src/vector/svg_viewport.cpp
  src/vector/svg_css.cpp
  src/vector/svg_xml.cpp
  src/vector/dash.cpp
  src/vector/regions.cpp
  src/vector/svg_import.cpp
  src/vector/paint.cpp
  src/vector/drawing.cpp
  # gpu/: glyph tables (CPU and GPU), the mesh-shader pipeline, the indirect vertex path
  src/gpu/glyph_tables.cpp
  src/gpu/cell_grid.cpp
  src/gpu/glyph_cache.cpp
  src/gpu/joins.cpp
  src/gpu/baked_glyphs.cpp
  src/gpu/gpu_tables.cpp
  src/gpu/mesh_renderer.cpp
  src/gpu/indirect_renderer.cpp
  src/gpu/indirect_text.cpp
  # system/: components -> per-frame characters and runs -> one draw
  src/system/text_system.cpp
  src/system/glyph_budget.cpp
  src/system/glyph_eviction.cpp
  src/system/glyph_worker.cpp
  src/system/item_state.cpp
  src/system/registry_items.cpp
  src/system/views.cpp
  src/system/pixel_bounds.cpp
  src/system/baked.cpp
  src/system/depth.cpp
  src/system/recording.cpp
  src/system/validate.cpp
  src/system/darkening.cpp
  src/system/span_runs.cpp
  src/system/effects.cpp
  src/system/color_glyphs.cpp)
add_library(meshtext::text ALIAS meshtext_text)
target_include_directories(meshtext_text PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(meshtext_text PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
pkg_check_modules(FRIBIDI REQUIRED IMPORTED_TARGET fribidi)
pkg_check_modules(UNIBREAK REQUIRED IMPORTED_TARGET libunibreak)
target_link_libraries(meshtext_text PUBLIC meshtext::engine meshtext::harfbuzz
  PRIVATE Freetype::Freetype PkgConfig::FRIBIDI PkgConfig::UNIBREAK tinyxml2::tinyxml2 Threads::Threads)
target_compile_definitions(meshtext_text PRIVATE VK_NO_PROTOTYPES)  # Vulkan through ctx.vk only
# The glyph builder's CDT, the one user of CGAL (and through it GMP and MPFR). Without it
# (MESHTEXT_GLYPH_BUILDER=OFF) buildGlyphMesh is an Error and only baked glyphs are drawn.
if(MESHTEXT_GLYPH_BUILDER)
  target_sources(meshtext_text PRIVATE src/glyph/triangulate.cpp)
  target_link_libraries(meshtext_text PRIVATE CGAL::CGAL)
  target_compile_definitions(meshtext_text PRIVATE MESHTEXT_GLYPH_BUILDER=1)
else()
  target_compile_definitions(meshtext_text PRIVATE MESHTEXT_GLYPH_BUILDER=0)
endif()

# The text pipeline: task + mesh + fragment, in both barycentric paths and both AA modes;
# the indirect vertex path in both AA modes.
set(shaders ${CMAKE_CURRENT_SOURCE_DIR}/shaders)
set(include ${CMAKE_CURRENT_SOURCE_DIR}/include)
meshtext_shader(TARGET meshtext_text SOURCE ${shaders}/text.task.glsl INCLUDES ${include})
meshtext_shader(TARGET meshtext_text SOURCE ${shaders}/text.mesh.glsl INCLUDES ${include})
meshtext_shader(TARGET meshtext_text SOURCE ${shaders}/text.mesh.glsl INCLUDES ${include}
                NAME text_mesh_bary DEFINES MT_BARYCENTRIC=1)
meshtext_shader(TARGET meshtext_text SOURCE ${shaders}/text.mesh.glsl INCLUDES ${include}
                NAME text_mesh_analytic DEFINES MT_ANALYTIC=1)
meshtext_shader(TARGET meshtext_text SOURCE ${shaders}/text_analytic.frag.glsl INCLUDES ${include})
meshtext_shader(TARGET meshtext_text SOURCE ${shaders}/text.frag.glsl INCLUDES ${include})
meshtext_shader(TARGET meshtext_text SOURCE ${shaders}/text.frag.glsl INCLUDES ${include}
                NAME text_frag_bary DEFINES MT_BARYCENTRIC=1)
meshtext_shader(TARGET meshtext_text SOURCE ${shaders}/text.frag.glsl INCLUDES ${include}
                NAME text_frag_mask DEFINES MT_SAMPLE_MASK=1)
meshtext_shader(TARGET meshtext_text SOURCE ${shaders}/text.frag.glsl INCLUDES ${include}
                NAME text_frag_mask_bary DEFINES MT_SAMPLE_MASK=1 MT_BARYCENTRIC=1)
# Renderer::Indirect: the culling pass's three steps, the vertex shader (Loop-Blinn, analytic)
# and the fragment shaders above compiled for flat vertex outputs.
meshtext_shader(TARGET meshtext_text SOURCE ${shaders}/text_cull.comp.glsl INCLUDES ${include}
                NAME text_cull_count DEFINES MT_CULL_STEP=0)
meshtext_shader(TARGET meshtext_text SOURCE ${shaders}/text_cull.comp.glsl INCLUDES ${include}
                NAME text_cull_scan DEFINES MT_CULL_STEP=1)
meshtext_shader(TARGET meshtext_text SOURCE ${shaders}/text_cull.comp.glsl INCLUDES ${include}
                NAME text_cull_compact DEFINES MT_CULL_STEP=2)
meshtext_shader(TARGET meshtext_text SOURCE ${shaders}/text_indirect.vert.glsl INCLUDES ${include})
meshtext_shader(TARGET meshtext_text SOURCE ${shaders}/text_indirect.vert.glsl INCLUDES ${include}
                NAME text_indirect_vert_analytic DEFINES MT_ANALYTIC=1)
meshtext_shader(TARGET meshtext_text SOURCE ${shaders}/text.frag.glsl INCLUDES ${include}
                NAME text_frag_vertex DEFINES MT_VERTEX_PATH=1)
meshtext_shader(TARGET meshtext_text SOURCE ${shaders}/text.frag.glsl INCLUDES ${include}
                NAME text_frag_mask_vertex DEFINES MT_SAMPLE_MASK=1 MT_VERTEX_PATH=1)
meshtext_shader(TARGET meshtext_text SOURCE ${shaders}/text_analytic.frag.glsl INCLUDES ${include}
                NAME text_analytic_frag_vertex DEFINES MT_VERTEX_PATH=1)
meshtext_shader(TARGET meshtext_text SOURCE ${shaders}/indirect.vert.glsl INCLUDES ${include})
meshtext_shader(TARGET meshtext_text SOURCE ${shaders}/indirect.frag.glsl INCLUDES ${include})
meshtext_shader(TARGET meshtext_text SOURCE ${shaders}/indirect.frag.glsl INCLUDES ${include}
                NAME indirect_frag_mask DEFINES MT_SAMPLE_MASK=1)
