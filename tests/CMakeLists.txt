find_package(GTest REQUIRED)

# Test support: the validated context, the command counter, the output folder.
add_library(meshtext_test_support STATIC support/vk_test.cpp support/coverage.cpp support/text_scene.cpp)
target_include_directories(meshtext_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meshtext_test_support PUBLIC meshtext::text GTest::gtest PRIVATE Freetype::Freetype)
target_compile_definitions(meshtext_test_support PRIVATE
  MESHTEXT_TEST_OUTPUT_DEFAULT="${CMAKE_BINARY_DIR}/test-output")

# One executable per test file; ctest sees each gtest case (gtest_discover_tests).
include(GoogleTest)
function(meshtext_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE meshtext::text meshtext_test_support GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    MESHTEXT_SPIRV_DIR="${CMAKE_BINARY_DIR}/spirv"
    MESHTEXT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}")
endfunction()

meshtext_test(test_device SOURCES test_device.cpp LABELS gpu)
meshtext_test(test_golden_paren SOURCES test_golden_paren.cpp LABELS gpu)
meshtext_test(test_frames SOURCES test_frames.cpp LABELS gpu)
meshtext_test(test_png SOURCES test_png.cpp LABELS cpu)
meshtext_test(test_winding SOURCES test_winding.cpp LABELS cpu)
meshtext_test(test_shader_layout SOURCES test_shader_layout.cpp LABELS cpu)
add_dependencies(test_shader_layout meshtext_text)
meshtext_test(test_text_renderer SOURCES test_text_renderer.cpp LABELS gpu)
meshtext_test(test_shaping SOURCES test_shaping.cpp LABELS cpu)
meshtext_test(test_text_quality SOURCES test_text_quality.cpp LABELS gpu)
# Frame-capture performance tests and the bench's --quick run (docs/PERFORMANCE.md).
meshtext_test(test_perf SOURCES test_perf.cpp LABELS perf)
add_dependencies(test_perf meshtext-bench)
target_compile_definitions(test_perf PRIVATE MESHTEXT_BENCH_EXE="$<TARGET_FILE:meshtext-bench>")
