# Command-line tools for glyph building: checks and benchmarks (README "Tools"). Tools may use
# the test oracles of meshtext::reference; the product does not.
add_executable(meshtext-glyphcheck glyphcheck/main.cpp)
target_link_libraries(meshtext-glyphcheck PRIVATE meshtext::text meshtext::reference)
add_executable(meshtext-glyphbench glyphbench/main.cpp)
target_link_libraries(meshtext-glyphbench PRIVATE meshtext::text)
add_executable(meshtext-textbench textbench/main.cpp)
target_link_libraries(meshtext-textbench PRIVATE meshtext::text)
# Baked glyph files (meshtext/baked_glyphs.h): needs the glyph builder.
if(MESHTEXT_GLYPH_BUILDER)
  add_executable(meshtext-bake bake/main.cpp)
  target_link_libraries(meshtext-bake PRIVATE meshtext::text)
endif()

# The comparison paths only the benchmark (and its capture tests) use: (b) three draws per
# character, (d) a FreeType coverage atlas (docs/PERFORMANCE.md).
add_library(meshtext_bench_paths STATIC bench/vertex_baseline.cpp bench/atlas_text.cpp)
target_include_directories(meshtext_bench_paths PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/bench
                           PRIVATE ${PROJECT_SOURCE_DIR}/modules/text/src)
target_link_libraries(meshtext_bench_paths PUBLIC meshtext::text meshtext::scene PRIVATE Freetype::Freetype)
set(bench_shaders ${CMAKE_CURRENT_SOURCE_DIR}/bench/shaders)
set(text_shaders ${PROJECT_SOURCE_DIR}/modules/text/shaders ${PROJECT_SOURCE_DIR}/modules/text/include)
meshtext_shader(TARGET meshtext_bench_paths SOURCE ${bench_shaders}/baseline.vert.glsl INCLUDES ${text_shaders})
meshtext_shader(TARGET meshtext_bench_paths SOURCE ${bench_shaders}/baseline.frag.glsl INCLUDES ${text_shaders})
meshtext_shader(TARGET meshtext_bench_paths SOURCE ${bench_shaders}/baseline.frag.glsl INCLUDES ${text_shaders}
                NAME baseline_frag_mask DEFINES MT_SAMPLE_MASK=1)
meshtext_shader(TARGET meshtext_bench_paths SOURCE ${bench_shaders}/atlas.vert.glsl INCLUDES ${text_shaders})
meshtext_shader(TARGET meshtext_bench_paths SOURCE ${bench_shaders}/atlas.frag.glsl INCLUDES ${text_shaders})

# The four-path frame benchmark (docs/PERFORMANCE.md).
add_executable(meshtext-bench bench/main.cpp bench/analytic_census.cpp bench/chart.cpp bench/colr_bench.cpp bench/effects_bench.cpp
               bench/gradient_bench.cpp)
target_link_libraries(meshtext-bench PRIVATE meshtext_bench_paths meshtext::reference)
