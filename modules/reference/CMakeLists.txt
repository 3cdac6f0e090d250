# meshtext::reference — test oracles for tests, tools and fuzzers (not installed): the exact
# winding number, glyph checks, the ')' example, the GPU counts a frame must produce, FreeType's
# exact-area coverage of placed outlines and the edge error of an image of text against it;
# the COLR/CPAL sfnt writer and colour test font (meshtext/colr_font.h) of tests and the sample.
add_library(meshtext_reference STATIC
  src/winding.cpp
  src/glyph_check.cpp
  src/paren_example.cpp
  src/expected_counts.cpp
  src/area_coverage.cpp
  src/edge_error.cpp
  src/freetype_compare.cpp
  src/colr_font.cpp)
add_library(meshtext::reference ALIAS meshtext_reference)
target_include_directories(meshtext_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(meshtext_reference PUBLIC meshtext::text PRIVATE Freetype::Freetype)
