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
  src/glyph_check.cpp)
add_library(meshtext::text ALIAS meshtext_text)
target_include_directories(meshtext_text PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(meshtext_text PUBLIC meshtext::engine PRIVATE Freetype::Freetype CGAL::CGAL)

meshtext_shader(TARGET meshtext_text SOURCE ${MESHTEXT_SHADER_DIR}/glyph_preview.mesh.glsl)
meshtext_shader(TARGET meshtext_text SOURCE ${MESHTEXT_SHADER_DIR}/glyph_preview.frag.glsl)
meshtext_shader(TARGET meshtext_text SOURCE ${MESHTEXT_SHADER_DIR}/glyph_preview.frag.glsl
                NAME glyph_preview_frag_bary DEFINES MT_BARYCENTRIC=1)
