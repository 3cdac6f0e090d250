# libFuzzer targets (README "Fuzzing"): built by the fuzz preset only (clang, with ASan,
# UBSan and coverage on every target), run by `make fuzz`. Each is linked with
# -fsanitize=fuzzer, which brings libFuzzer's main.
add_custom_target(meshtext-fuzzers)
function(meshtext_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE meshtext::text meshtext::reference)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(meshtext-fuzzers ${name})
endfunction()

meshtext_fuzzer(fuzz_font)
meshtext_fuzzer(fuzz_shaping)
meshtext_fuzzer(fuzz_svg)
meshtext_fuzzer(fuzz_baked)
target_compile_definitions(fuzz_shaping PRIVATE MESHTEXT_FONT_DIR="/usr/share/fonts")
