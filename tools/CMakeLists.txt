# Command-line tools for glyph building: checks and benchmarks (README "Tools").
add_executable(meshtext-glyphcheck glyphcheck/main.cpp)
target_link_libraries(meshtext-glyphcheck PRIVATE meshtext::text)
add_executable(meshtext-glyphbench glyphbench/main.cpp)
target_link_libraries(meshtext-glyphbench PRIVATE meshtext::text)
add_executable(meshtext-textbench textbench/main.cpp)
target_link_libraries(meshtext-textbench PRIVATE meshtext::text)
# The four-path frame benchmark (docs/PERFORMANCE.md).
add_executable(meshtext-bench bench/main.cpp bench/chart.cpp)
target_link_libraries(meshtext-bench PRIVATE meshtext::text)
