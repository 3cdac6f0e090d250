add_library(meshtext_text
  src/paren_example.cpp
  src/winding.cpp
  src/glyph_preview.cpp
  src/font.cpp
  src/outline.cpp
  src/classify.cpp
  src/resolve.cpp
  src/triangulate.cpp
  src/mesh.cpp
  src/glyphlets.cpp
  src/glyph_tables.cpp
  src/glyph_check.cpp
  src/glyph_cache.cpp)
add_library(meshtext::text ALIAS meshtext_text)
target_include_directories(meshtext_text PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(meshtext_text PUBLIC meshtext::engine PRIVATE Freetype::Freetype CGAL::CGAL)

meshtext_shader(TARGET meshtext_text SOURCE ${MESHTEXT_SHADER_DIR}/glyph_preview.mesh.glsl)
meshtext_shader(TARGET meshtext_text SOURCE ${MESHTEXT_SHADER_DIR}/glyph_preview.frag.glsl)
meshtext_shader(TARGET meshtext_text SOURCE ${MESHTEXT_SHADER_DIR}/glyph_preview.frag.glsl
                NAME glyph_preview_frag_bary DEFINES MT_BARYCENTRIC=1)

# The text pipeline: task + mesh + fragment, in both barycentric paths and both AA modes.
target_sources(meshtext_text PRIVATE src/text_renderer.cpp src/vertex_baseline.cpp)
meshtext_shader(TARGET meshtext_text SOURCE ${MESHTEXT_SHADER_DIR}/text.task.glsl)
meshtext_shader(TARGET meshtext_text SOURCE ${MESHTEXT_SHADER_DIR}/text.mesh.glsl)
meshtext_shader(TARGET meshtext_text SOURCE ${MESHTEXT_SHADER_DIR}/text.mesh.glsl
                NAME text_mesh_bary DEFINES MT_BARYCENTRIC=1)
meshtext_shader(TARGET meshtext_text SOURCE ${MESHTEXT_SHADER_DIR}/text.frag.glsl)
meshtext_shader(TARGET meshtext_text SOURCE ${MESHTEXT_SHADER_DIR}/text.frag.glsl
                NAME text_frag_bary DEFINES MT_BARYCENTRIC=1)
meshtext_shader(TARGET meshtext_text SOURCE ${MESHTEXT_SHADER_DIR}/text.frag.glsl
                NAME text_frag_mask DEFINES MT_SAMPLE_MASK=1)
meshtext_shader(TARGET meshtext_text SOURCE ${MESHTEXT_SHADER_DIR}/text.frag.glsl
                NAME text_frag_mask_bary DEFINES MT_SAMPLE_MASK=1 MT_BARYCENTRIC=1)
meshtext_shader(TARGET meshtext_text SOURCE ${MESHTEXT_SHADER_DIR}/baseline.vert.glsl)
meshtext_shader(TARGET meshtext_text SOURCE ${MESHTEXT_SHADER_DIR}/baseline.frag.glsl)
meshtext_shader(TARGET meshtext_text SOURCE ${MESHTEXT_SHADER_DIR}/baseline.frag.glsl
                NAME baseline_frag_mask DEFINES MT_SAMPLE_MASK=1)

# Shaping and layout.
target_sources(meshtext_text PRIVATE src/shaping.cpp src/layout.cpp src/text_system.cpp)
pkg_check_modules(FRIBIDI REQUIRED IMPORTED_TARGET fribidi)
pkg_check_modules(UNIBREAK REQUIRED IMPORTED_TARGET libunibreak)
target_link_libraries(meshtext_text PUBLIC meshtext::harfbuzz PRIVATE PkgConfig::FRIBIDI PkgConfig::UNIBREAK)

# Comparison paths for meshtext-bench (docs/PERFORMANCE.md): (c) one indirect vertex-pipeline
# draw, (d) a FreeType coverage atlas.
target_sources(meshtext_text PRIVATE src/indirect_baseline.cpp src/atlas_text.cpp)
meshtext_shader(TARGET meshtext_text SOURCE ${MESHTEXT_SHADER_DIR}/indirect.vert.glsl)
meshtext_shader(TARGET meshtext_text SOURCE ${MESHTEXT_SHADER_DIR}/indirect.frag.glsl)
meshtext_shader(TARGET meshtext_text SOURCE ${MESHTEXT_SHADER_DIR}/indirect.frag.glsl
                NAME indirect_frag_mask DEFINES MT_SAMPLE_MASK=1)
meshtext_shader(TARGET meshtext_text SOURCE ${MESHTEXT_SHADER_DIR}/atlas.vert.glsl)
meshtext_shader(TARGET meshtext_text SOURCE ${MESHTEXT_SHADER_DIR}/atlas.frag.glsl)

# Vector art (meshtext/vector.h): SVG import (tinyxml2), arcs, strokes, drawings in the tables.
target_sources(meshtext_text PRIVATE src/arc.cpp src/stroke.cpp src/svg_values.cpp src/svg_import.cpp src/vector_art.cpp)
target_link_libraries(meshtext_text PRIVATE tinyxml2::tinyxml2)
