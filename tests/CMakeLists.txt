find_package(GTest REQUIRED)

# Test support: the validated context, the command counter, the output folder.
add_library(meshtext_test_support STATIC support/vk_test.cpp support/coverage.cpp support/text_scene.cpp
            support/font_file.cpp support/freetype_embolden.cpp support/svg_compare.cpp)
target_include_directories(meshtext_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meshtext_test_support PUBLIC meshtext::text meshtext::reference meshtext::scene meshtext_bench_paths
                      GTest::gtest PRIVATE Freetype::Freetype)
target_compile_definitions(meshtext_test_support PRIVATE
  MESHTEXT_TEST_OUTPUT_DEFAULT="${CMAKE_BINARY_DIR}/test-output")

# One executable per test file; ctest sees each gtest case (gtest_discover_tests). Labels: cpu,
# gpu, fonts, perf; sanitize-ci marks what CI runs under ASan + UBSan (README "Sanitizers and
# fuzzing": the glyph builder, shaping and layout, SVG import, GPU tests, the fuzz replays).
include(GoogleTest)
# CASES: one ctest per listed gtest case instead of discovery.
# The programs of the tests labelled sanitize-ci: `make sanitize SANITIZE_TESTS=sanitize-ci`
# (what CI runs) builds only these in build-asan/, not the whole tree.
add_custom_target(meshtext-sanitize-ci)
function(meshtext_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LABELS;CASES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  if("sanitize-ci" IN_LIST T_LABELS)
    add_dependencies(meshtext-sanitize-ci ${name})
  endif()
  target_link_libraries(${name} PRIVATE meshtext_test_support GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    MESHTEXT_SPIRV_DIR="${CMAKE_BINARY_DIR}/spirv"
    MESHTEXT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(NOT T_CASES)
    # One label "gpu,sanitize-ci": CMake 3.25's gtest_discover_tests splits a list into separate
    # properties, and ctest -L matches a regular expression, so -L gpu and -L sanitize-ci both
    # find it.
    string(REPLACE ";" "," label "${T_LABELS}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${label}")
  endif()
  foreach(case IN LISTS T_CASES)
    add_test(NAME ${case} COMMAND ${name} --gtest_filter=${case})
    set_tests_properties(${case} PROPERTIES LABELS "${T_LABELS}" TIMEOUT 300)
  endforeach()
endfunction()

meshtext_test(test_device SOURCES engine/test_device.cpp LABELS gpu sanitize-ci)
meshtext_test(test_golden_paren SOURCES gpu/test_golden_paren.cpp LABELS gpu sanitize-ci)
meshtext_test(test_frames SOURCES engine/test_frames.cpp LABELS gpu)
meshtext_test(test_allocators SOURCES engine/test_allocators.cpp LABELS gpu sanitize-ci)
meshtext_test(test_png SOURCES engine/test_png.cpp LABELS cpu)
meshtext_test(test_winding SOURCES reference/test_winding.cpp LABELS cpu)
meshtext_test(test_area_coverage SOURCES reference/test_area_coverage.cpp LABELS cpu)
target_link_libraries(test_area_coverage PRIVATE Freetype::Freetype)
meshtext_test(test_shader_layout SOURCES gpu/test_shader_layout.cpp LABELS cpu)
add_dependencies(test_shader_layout meshtext_text)
meshtext_test(test_text_renderer SOURCES gpu/test_text_renderer.cpp LABELS gpu)
meshtext_test(test_shaping SOURCES layout/test_shaping.cpp LABELS cpu sanitize-ci)
meshtext_test(test_paragraph SOURCES layout/test_paragraph.cpp LABELS cpu sanitize-ci)
meshtext_test(test_rich_layout SOURCES layout/test_rich_layout.cpp LABELS cpu sanitize-ci)
target_link_libraries(test_rich_layout PRIVATE Freetype::Freetype)
meshtext_test(test_markup SOURCES layout/test_markup.cpp LABELS cpu sanitize-ci)
meshtext_test(test_text_quality SOURCES gpu/test_text_quality.cpp LABELS gpu)
meshtext_test(test_analytic SOURCES gpu/test_analytic.cpp LABELS gpu)

# ECS, transforms, cameras, glTF scenes, the scene renderer, the window .
meshtext_test(test_ecs SOURCES engine/test_ecs.cpp LABELS cpu)
meshtext_test(test_scene_cpu SOURCES scene/test_scene_cpu.cpp LABELS cpu)
meshtext_test(test_scene_render SOURCES scene/test_scene_render.cpp LABELS gpu)
if(TARGET meshtext-scene-labels)
  meshtext_test(test_scene_window SOURCES scene/test_scene_window.cpp LABELS gpu)
  target_compile_definitions(test_scene_window PRIVATE
    MESHTEXT_SCENE_LABELS_EXE="$<TARGET_FILE:meshtext-scene-labels>")
  add_dependencies(test_scene_window meshtext-scene-labels)
endif()
meshtext_test(test_text_system SOURCES system/test_text_system.cpp LABELS gpu sanitize-ci)
meshtext_test(test_hud_snapping SOURCES system/test_hud_snapping.cpp LABELS gpu)
meshtext_test(test_diagnostics SOURCES system/test_diagnostics.cpp LABELS gpu sanitize-ci)
meshtext_test(test_hud SOURCES system/test_hud.cpp LABELS gpu sanitize-ci)
meshtext_test(test_pixel_bounds SOURCES system/test_pixel_bounds.cpp LABELS gpu)
# Baked glyph files. Linked with the validated context alone (not the test support library, its
# oracles and benchmark paths), so that a build without the glyph builder
# (scripts/check-no-builder.sh) builds little more than the library for it.
add_executable(test_baked system/test_baked.cpp support/vk_test.cpp)
target_include_directories(test_baked PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_baked PRIVATE meshtext::text GTest::gtest GTest::gtest_main)
target_compile_definitions(test_baked PRIVATE MESHTEXT_TEST_OUTPUT_DEFAULT="${CMAKE_BINARY_DIR}/test-output")
gtest_discover_tests(test_baked DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "gpu,sanitize-ci")
add_dependencies(meshtext-sanitize-ci test_baked)
meshtext_test(test_rich_text SOURCES system/test_rich_text.cpp LABELS gpu sanitize-ci)
target_link_libraries(test_rich_text PRIVATE Freetype::Freetype)
meshtext_test(test_effects SOURCES system/test_effects.cpp LABELS gpu)
target_link_libraries(test_effects PRIVATE Freetype::Freetype)
meshtext_test(test_color_glyphs_gpu SOURCES system/test_color_glyphs.cpp LABELS gpu)
meshtext_test(test_renderers SOURCES system/test_renderers.cpp LABELS gpu)
# Not in sanitize-ci: alloc_count.cpp replaces operator new and delete, which ASan's own
# allocator reports as alloc-dealloc-mismatch.
meshtext_test(test_items SOURCES system/test_items.cpp system/alloc_count.cpp LABELS gpu)
meshtext_test(test_glyph_budget SOURCES system/test_glyph_budget.cpp LABELS gpu sanitize-ci)
meshtext_test(test_glyph_eviction SOURCES system/test_glyph_eviction.cpp LABELS gpu sanitize-ci)
meshtext_test(test_glyph_worker SOURCES system/test_glyph_worker.cpp LABELS gpu sanitize-ci)
# The engine's own instance, device and command buffers, made with libvulkan's prototypes (a
# second instance in the process: not in sanitize-ci until it has run under ASan and LSan).
meshtext_test(test_external_vulkan SOURCES system/test_external_vulkan.cpp LABELS gpu)
target_link_libraries(test_external_vulkan PRIVATE Vulkan::Vulkan)
meshtext_test(test_depth_views SOURCES system/test_depth_views.cpp LABELS gpu sanitize-ci)
# README.md's integration example: the README's lines are the sample's, and the sample runs.
add_test(NAME readme_matches_hello_text COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_snippet.sh
         ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/samples/hello_text/main.cpp)
set_tests_properties(readme_matches_hello_text PROPERTIES LABELS cpu)
# README.md's "Existing Vulkan" example: lines of test_external_vulkan, which runs them.
foreach(part external_setup external_frame)
  add_test(NAME readme_matches_${part} COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_snippet.sh
           ${PROJECT_SOURCE_DIR}/README.md ${CMAKE_CURRENT_SOURCE_DIR}/system/test_external_vulkan.cpp ${part})
  set_tests_properties(readme_matches_${part} PROPERTIES LABELS cpu)
endforeach()
if(TARGET meshtext-hello-text)
  meshtext_test(test_hello_text SOURCES system/test_hello_text.cpp LABELS gpu)
  target_compile_definitions(test_hello_text PRIVATE MESHTEXT_HELLO_TEXT_EXE="$<TARGET_FILE:meshtext-hello-text>")
  add_dependencies(test_hello_text meshtext-hello-text)
endif()

# cmake --install exports a package an outside project finds with find_package(meshtext CONFIG).
add_test(NAME InstallAndConsume
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer)
set_tests_properties(InstallAndConsume PROPERTIES LABELS cpu TIMEOUT 300)
# The same with the libraries shared (MESHTEXT_SHARED), in a build of its own (build/install-shared).
add_test(NAME InstallAndConsumeShared
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_install_shared.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer)
set_tests_properties(InstallAndConsumeShared PROPERTIES LABELS cpu TIMEOUT 900)
if(TARGET meshtext-scene-labels)
  meshtext_test(test_scene_labels SOURCES scene/test_scene_labels.cpp LABELS gpu)
  target_compile_definitions(test_scene_labels PRIVATE MESHTEXT_SCENE_LABELS_EXE="$<TARGET_FILE:meshtext-scene-labels>")
  add_dependencies(test_scene_labels meshtext-scene-labels)
  # The sample scene's text options reach the text system: analytic anti-aliasing at 1 sample
  # draws validation-clean, and --darken on changes the image (heavier HUD text and labels).
  add_test(NAME scene_labels_darken_changes_the_image
           COMMAND sh -c "mkdir -p '${CMAKE_BINARY_DIR}/test-output' && \
                          '$<TARGET_FILE:meshtext-scene-labels>' --frames 3 --msaa 1 --aa analytic --validation \
                          --capture '${CMAKE_BINARY_DIR}/test-output/scene_plain.png' > /dev/null && \
                          '$<TARGET_FILE:meshtext-scene-labels>' --frames 3 --msaa 1 --aa analytic --darken on \
                          --validation --capture '${CMAKE_BINARY_DIR}/test-output/scene_dark.png' > /dev/null && \
                          ! cmp -s '${CMAKE_BINARY_DIR}/test-output/scene_plain.png' \
                          '${CMAKE_BINARY_DIR}/test-output/scene_dark.png'")
  set_tests_properties(scene_labels_darken_changes_the_image PROPERTIES LABELS gpu)
endif()
meshtext_test(test_glyphs SOURCES glyph/test_glyphs.cpp LABELS cpu sanitize-ci)
# The analytic cell grid against the exact winding test of the glyphs' boundaries.
meshtext_test(test_cell_grid SOURCES glyph/test_cell_grid.cpp LABELS cpu)
# Emboldening and stem darkening against FreeType's FT_Outline_EmboldenXY.
meshtext_test(test_embolden SOURCES glyph/test_embolden.cpp LABELS cpu)
# COLRv0 colour glyphs read back from a colour font the test writes (FreeType reads it too).
meshtext_test(test_color_glyphs SOURCES glyph/test_color_glyphs.cpp LABELS cpu sanitize-ci)
target_link_libraries(test_color_glyphs PRIVATE Freetype::Freetype)
# Stem darkening drawn by the text system: ink against FreeType's darkening of the same amount.
meshtext_test(test_darkening SOURCES glyph/test_darkening.cpp LABELS gpu)
# Vector art: SVG import, strokes, goldens against rsvg-convert, text + art in one draw.
meshtext_test(test_vector SOURCES vector/test_vector.cpp LABELS gpu sanitize-ci)
meshtext_test(test_svg_corpus SOURCES vector/test_svg_corpus.cpp LABELS gpu)
# Clip paths and group opacity: exact areas and point tests against the specifications.
meshtext_test(test_svg_clip SOURCES vector/test_svg_clip.cpp LABELS cpu sanitize-ci)
# Gradients: evaluation from the definitions, the importer, both renderers and AA paths against rsvg-convert.
meshtext_test(test_svg_gradients SOURCES vector/test_svg_gradients.cpp LABELS gpu sanitize-ci)
# Real icons: a fixed sample of breeze-icon-theme (tests/data/breeze-sample.txt) against rsvg-convert.
meshtext_test(test_svg_breeze SOURCES vector/test_svg_breeze.cpp LABELS gpu)
# The meshtext-render tests, to the endif() below (the samples are optional:
# MESHTEXT_BUILD_SAMPLES); not indented, so that the block reads as before.
if(TARGET meshtext-render)
# meshtext-render --outline / --shadow: shadow, outline and fill, 3 runs of 6 glyphs ("ff" is a
# ligature) in one
# draw; a blur radius is refused with what to do (exit 2).
add_test(NAME render_effects
         COMMAND meshtext-render --font /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf --size 40 --text Effects
                 --color ffffffff --outline 3:202020ff --shadow 4,3:00000080 --stats --validation
                 -o ${CMAKE_BINARY_DIR}/test-output/render_effects.png)
set_tests_properties(render_effects PROPERTIES LABELS gpu PASS_REGULAR_EXPRESSION "^draws=1 runs=3 characters=18 ")
# A blurred shadow (CSS blur radius 6 px) draws in the same one draw; a fourth number is refused
# with what to do (exit 2). On a 4x target the default --aa takes a per-sample mode, which draws
# the blur soft too: one draw, no diagnostic on stderr, exit 0.
add_test(NAME render_shadow_blur
         COMMAND meshtext-render --font /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf --size 40 --text Effects
                 --color ffffffff --outline 3:202020ff --shadow 4,3,6:00000080 --stats --validation
                 -o ${CMAKE_BINARY_DIR}/test-output/render_shadow_blur.png)
set_tests_properties(render_shadow_blur PROPERTIES LABELS gpu PASS_REGULAR_EXPRESSION "^draws=1 runs=3 characters=18 ")
add_test(NAME render_shadow_blur_refused
         COMMAND sh -c "out=$(\"$0\" --font x.ttf --size 20 --text a --shadow 1,1,4,2 -o x.png 2>&1); rc=$?; echo \"$out\" | head -n 1; echo exit=$rc"
                 $<TARGET_FILE:meshtext-render>)
set_tests_properties(render_shadow_blur_refused PROPERTIES LABELS cpu PASS_REGULAR_EXPRESSION
  "--shadow wants DX,DY.,BLUR...RRGGBBAA. .at most three numbers., got '1,1,4,2'\nexit=2")
add_test(NAME render_shadow_blur_msaa
         COMMAND sh -c "\"$0\" --font /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf --size 40 --text Hi --shadow 4,4,6 --msaa 4 --stats --validation -o \"$1\" >\"$1.out\" 2>\"$1.err\"; rc=$?; cat \"$1.out\"; echo \"stderr=[$(cat \"$1.err\")] exit=$rc\""
                 $<TARGET_FILE:meshtext-render> ${CMAKE_BINARY_DIR}/test-output/render_shadow_blur_msaa.png)
set_tests_properties(render_shadow_blur_msaa PROPERTIES LABELS gpu PASS_REGULAR_EXPRESSION
  "^draws=1 runs=2 characters=4 glyphlets=[0-9]+ aa=(shading|mask)\nstderr=\\[\\] exit=0")
# meshtext-render --svg: one draw for a drawing and a string; a malformed file names its line
# and fails; invalid values and bad path data are warnings on stderr, and the file is drawn
# (exit 0: the sh wrapper prints exit=0 only then).
add_test(NAME render_svg_with_text
         COMMAND meshtext-render --svg ${CMAKE_CURRENT_SOURCE_DIR}/svg/strokes.svg --width 200 --height 200
                 --font /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf --size 24 --text Strokes --stats --validation
                 -o ${CMAKE_BINARY_DIR}/test-output/render_svg.png)
set_tests_properties(render_svg_with_text PROPERTIES LABELS gpu PASS_REGULAR_EXPRESSION "^draws=1 characters=20 ")
# Gradients through meshtext-render: the paint table in the same one draw, no validation message.
add_test(NAME render_svg_gradients
         COMMAND meshtext-render --svg ${CMAKE_CURRENT_SOURCE_DIR}/svg/gradient-radial.svg --stats --validation
                 -o ${CMAKE_BINARY_DIR}/test-output/render_svg_gradients.png)
set_tests_properties(render_svg_gradients PROPERTIES LABELS gpu PASS_REGULAR_EXPRESSION "^draws=1 characters=4 ")
add_test(NAME render_svg_malformed
         COMMAND meshtext-render --svg ${CMAKE_CURRENT_SOURCE_DIR}/svg/malformed.svg -o ${CMAKE_BINARY_DIR}/test-output/x.png)
set_tests_properties(render_svg_malformed PROPERTIES LABELS cpu
                     PASS_REGULAR_EXPRESSION "malformed.svg:6: malformed XML")
add_test(NAME render_svg_path_data_error
         COMMAND sh -c "\"$0\" --svg \"$1\" -o \"$2\" && echo exit=0" $<TARGET_FILE:meshtext-render>
                 ${CMAKE_CURRENT_SOURCE_DIR}/svg/path-data-error.svg ${CMAKE_BINARY_DIR}/test-output/render_svg_path.png)
set_tests_properties(render_svg_path_data_error PROPERTIES LABELS gpu PASS_REGULAR_EXPRESSION
  "path-data-error.svg:5: d: bad path data at the end: expected a number for .C., drawn up to the last segment before it\n.*exit=0")
add_test(NAME render_svg_invalid_values
         COMMAND sh -c "\"$0\" --svg \"$1\" -o \"$2\" 2> \"$2.log\"; rc=$?; cat \"$2.log\";
                        echo warnings=$(grep -c 'invalid-values.svg:[0-9]*: ' \"$2.log\") exit=$rc"
                 $<TARGET_FILE:meshtext-render> ${CMAKE_CURRENT_SOURCE_DIR}/svg/invalid-values.svg
                 ${CMAKE_BINARY_DIR}/test-output/render_svg_invalid.png)
set_tests_properties(render_svg_invalid_values PROPERTIES LABELS gpu PASS_REGULAR_EXPRESSION "warnings=14 exit=0")

# meshtext-render --markup: spans from tags in one draw (runs: the colour change, the underline);
# bad markup is listed with its byte offset, drawn as text, and exits 3.
add_test(NAME render_markup
         COMMAND meshtext-render --font /usr/share/fonts/truetype/inter-vf/Inter.var.ttf --size 32 --markup --stats
                 --text "Score <color=#c00000><b>42</b></color> <u>gold</u>" --validation
                 -o ${CMAKE_BINARY_DIR}/test-output/render_markup.png)
set_tests_properties(render_markup PROPERTIES LABELS gpu
                     PASS_REGULAR_EXPRESSION "^draws=1 characters=14 runs=4 spans=2 markup_errors=0\n$"
                     FAIL_REGULAR_EXPRESSION "meshtext-render:|VUID")
add_test(NAME render_markup_errors
         COMMAND sh -c "\"$0\" --font \"$1\" --size 24 --markup --text 'a <blink>b</blink> <b>c' -o \"$2\"; echo exit=$?"
                 $<TARGET_FILE:meshtext-render> /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf
                 ${CMAKE_BINARY_DIR}/test-output/render_markup_errors.png)
set_tests_properties(render_markup_errors PROPERTIES LABELS gpu PASS_REGULAR_EXPRESSION
  "byte 2: unknown tag '<blink>'; drawn as text\n.*byte 19: '<b>' is never closed; drawn as text\n.*exit=3")

# meshtext-render --compare-freetype: the one line of figures (printed in the test output for
# DejaVu Sans at 12, 16 and 24 px) and an ink ratio within 0.5..1.5. The tool's sRGB target
# blends in linear light, which makes small text lighter than the reference composited in
# sRGB-encoded values, so the ratio sits below 1.
foreach(size 12 16 24)
  add_test(NAME render_compare_freetype_${size}px
           COMMAND meshtext-render --font /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf --size ${size}
                   --text "The quick brown fox jumps over the lazy dog" --compare-freetype --validation
                   -o ${CMAKE_BINARY_DIR}/test-output/render_compare_${size}px.png)
  set_tests_properties(render_compare_freetype_${size}px PROPERTIES LABELS gpu
    PASS_REGULAR_EXPRESSION
      "^mae_edge=[01]\\.[0-9]+ p99=[01]\\.[0-9]+ max=[01]\\.[0-9]+ ink_ratio=(0\\.[5-9]|1\\.[0-4])[0-9]+ edge_pixels=[1-9][0-9]*\n$"
    FAIL_REGULAR_EXPRESSION "meshtext-render:|VUID")
endforeach()

# meshtext-render --darken: 10 px DejaVu Sans with the analytic mode against FreeType's plain
# outlines: off, the same ink; on, the 1.374 times of FreeType's own darkening of the same
# amount (test_darkening measures that ratio).
foreach(darken off on)
  add_test(NAME render_darken_${darken}_10px
           COMMAND meshtext-render --font /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf --size 10 --aa analytic
                   --text "The quick brown fox jumps over the lazy dog" --darken ${darken} --compare-freetype
                   --validation -o ${CMAKE_BINARY_DIR}/test-output/render_darken_${darken}_10px.png)
  set_tests_properties(render_darken_${darken}_10px PROPERTIES LABELS gpu FAIL_REGULAR_EXPRESSION "meshtext-render:|VUID")
endforeach()
set_tests_properties(render_darken_off_10px PROPERTIES PASS_REGULAR_EXPRESSION " ink_ratio=(0\\.99|1\\.00)[0-9]* ")
set_tests_properties(render_darken_on_10px PROPERTIES PASS_REGULAR_EXPRESSION " ink_ratio=1\\.3[6-8][0-9]* ")
endif()  # TARGET meshtext-render

# Whole fonts through meshtext-glyphcheck (label `fonts`, part of the default run): every
# glyph built and checked against its outline (CJK: 3,500 glyphs of 65,535 in four ranges,
# Latin, kana and ideographs). Sample counts keep the suite around a minute on 2 cores.
function(meshtext_glyphcheck name font)
  add_test(NAME glyphcheck_${name} COMMAND meshtext-glyphcheck ${font} ${ARGN})
  set_tests_properties(glyphcheck_${name} PROPERTIES LABELS "fonts;cpu")
endfunction()
set(FONTS /usr/share/fonts)
meshtext_glyphcheck(DejaVuSans ${FONTS}/truetype/dejavu/DejaVuSans.ttf --samples 512)
meshtext_glyphcheck(DejaVuSerif ${FONTS}/truetype/dejavu/DejaVuSerif.ttf --samples 1024)
meshtext_glyphcheck(DejaVuSansMono ${FONTS}/truetype/dejavu/DejaVuSansMono.ttf --samples 1024)
meshtext_glyphcheck(LiberationSans ${FONTS}/truetype/liberation/LiberationSans-Regular.ttf --samples 1024)
meshtext_glyphcheck(LiberationSerif ${FONTS}/truetype/liberation/LiberationSerif-Regular.ttf --samples 1024)
meshtext_glyphcheck(NotoSans ${FONTS}/truetype/noto/NotoSans-Regular.ttf --samples 1024)
meshtext_glyphcheck(SourceSans3 ${FONTS}/opentype/sourcesans3/SourceSans3-Regular.otf --samples 1024)
meshtext_glyphcheck(InterVariable ${FONTS}/truetype/inter-vf/Inter.var.ttf --samples 1024)
meshtext_glyphcheck(InterVariableBold ${FONTS}/truetype/inter-vf/Inter.var.ttf --instance Bold --samples 256)
meshtext_glyphcheck(NotoSansCJK ${FONTS}/opentype/noto/NotoSansCJK-Regular.ttc --face 0
                    --glyphs 0-1500,14000-15000,30000-31000,60000-60500 --samples 256)
# The tool's contract: the exact summary line, and non-zero exits with a message for bad input.
add_test(NAME glyphcheck_summary_line
         COMMAND meshtext-glyphcheck ${FONTS}/truetype/dejavu/DejaVuSans.ttf --glyphs 36,37,40-45 --samples 64)
set_tests_properties(glyphcheck_summary_line PROPERTIES LABELS cpu PASS_REGULAR_EXPRESSION
  "glyphs=8 built=8 failed=0 mismatched=0 points=[0-9]+ mismatch_rate=0 us_per_glyph=[0-9.]+\n$")
add_test(NAME glyphcheck_unreadable_font COMMAND meshtext-glyphcheck ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt)
add_test(NAME glyphcheck_bad_arguments COMMAND meshtext-glyphcheck ${FONTS}/truetype/dejavu/DejaVuSans.ttf --glyphs x)
set_tests_properties(glyphcheck_unreadable_font glyphcheck_bad_arguments PROPERTIES LABELS cpu WILL_FAIL TRUE)
# Every program's --help: the usage on stdout, its first line "usage: NAME" (help_*; the regex
# ignores the exit code), and check_help.sh for the rest (help_exit_*): exit 0, nothing on
# stderr, -h the same text, a bad argument the same text on stderr under the problem, exit 2.
# meshtext-bench with no arguments prints the help too, rather than starting the full run.
foreach(program meshtext-render meshtext-demo meshtext-hello-text meshtext-scene-labels meshtext-glyphcheck meshtext-glyphbench
        meshtext-textbench meshtext-bench meshtext-bake)
  if(NOT TARGET ${program})  # the samples are optional (MESHTEXT_BUILD_SAMPLES)
    continue()
  endif()
  string(REPLACE "-" "_" name ${program})
  add_test(NAME help_${name} COMMAND ${program} --help)
  set_tests_properties(help_${name} PROPERTIES LABELS cpu PASS_REGULAR_EXPRESSION "^usage: ${program}")
  set(bare "")
  if(program STREQUAL "meshtext-bench")
    set(bare --no-arguments)
  endif()
  add_test(NAME help_exit_${name}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_help.sh $<TARGET_FILE:${program}> ${program} ${bare})
  # 60 s at most: a help that regressed into a real run (the bench's takes minutes) fails fast.
  set_tests_properties(help_${name} help_exit_${name} PROPERTIES TIMEOUT 60)
  set_tests_properties(help_exit_${name} PROPERTIES LABELS cpu)
endforeach()
add_test(NAME help_meshtext_bench_no_arguments COMMAND meshtext-bench)
set_tests_properties(help_meshtext_bench_no_arguments PROPERTIES LABELS cpu TIMEOUT 60 PASS_REGULAR_EXPRESSION
                     "^usage: meshtext-bench")
# meshtext-render's help explains every flag its parser takes, each on a line of its own, in
# kUsage's order: a flag dropped from the help fails here (add new flags to both).
if(TARGET meshtext-render)
  string(CONCAT every_option "\n  --font .*\n  --face .*\n  --size .*\n  --text .*\n  --markup .*\n  --svg .*"
         "\n  --width W --height H .*\n  --msaa .*\n  --color .*\n  --path .*\n  --aa .*\n  --compositing .*\n  --darken .*\n  --barycentrics .*"
         "\n  --frames .*\n  --stats .*\n  --compare-freetype .*\n  --validation .*\n  -o .*\n  -h, --help ")
  add_test(NAME help_meshtext_render_lists_every_option COMMAND meshtext-render --help)
  set_tests_properties(help_meshtext_render_lists_every_option PROPERTIES LABELS cpu
                       PASS_REGULAR_EXPRESSION "${every_option}")
endif()
# meshtext-textbench measures frames after the first: one frame is a usage error, not a read
# past its timings.
add_test(NAME textbench_rejects_one_frame COMMAND meshtext-textbench --frames 1)
set_tests_properties(textbench_rejects_one_frame PROPERTIES LABELS cpu TIMEOUT 60
                     PASS_REGULAR_EXPRESSION "--frames wants a whole number from 2, got '1'")
# A sample count that is not one is a usage error (atoi used to turn it into 0 samples).
foreach(program meshtext-demo meshtext-scene-labels)
  if(TARGET ${program})
    string(REPLACE "-" "_" name ${program})
    add_test(NAME ${name}_rejects_bad_msaa COMMAND ${program} --msaa x)
    set_tests_properties(${name}_rejects_bad_msaa PROPERTIES LABELS cpu TIMEOUT 60
                         PASS_REGULAR_EXPRESSION "--msaa is 1, 2, 4 or 8, got 'x'")
  endif()
endforeach()
# Frame-capture performance tests and the bench's --quick run (docs/PERFORMANCE.md).
meshtext_test(test_perf SOURCES perf/test_perf.cpp LABELS perf)
add_dependencies(test_perf meshtext-bench)
target_compile_definitions(test_perf PRIVATE MESHTEXT_BENCH_EXE="$<TARGET_FILE:meshtext-bench>")
# Limits (label `limits`, in the default run): each case in a process of its own, so
# the host RSS peak it prints is its own; about 15 s in all on lavapipe.
meshtext_test(test_limits SOURCES gpu/test_limits.cpp LABELS "gpu;limits"
  CASES Limits.TenMillionCharactersInOneFrame Limits.HundredThousandLabels Limits.TenThousandCjkGlyphs
        Limits.GlyphOfFiveThousandTriangles)
# Device loss and out-of-memory injected through the function table (label `faults`); a
# hang fails by the timeout.
meshtext_test(test_faults SOURCES system/test_faults.cpp LABELS "gpu;faults;sanitize-ci"
  CASES Faults.DeviceLostAtSubmitIsReportedAndNothingWaits Faults.DeviceLostWhileWaitingForAFrameShutsDownCleanly
        Faults.OutOfMemoryGrowingTheUploadArenaKeepsTheFrameUsable
        Faults.OutOfMemoryGrowingTheGlyphTablesKeepsWhatWasUploaded Faults.DeviceLostGrowingTheGlyphTablesLeaksNothing)

# Robustness: about 1,000 truncated and bit-flipped variants of real fonts, each
# rendered or rejected with a clear error, all accepted glyphs in one validated frame.
meshtext_test(test_malformed_fonts SOURCES glyph/test_malformed_fonts.cpp LABELS gpu sanitize-ci)

# The fuzz targets' checks on their committed regression inputs (tests/fuzz/replay.cpp), in
# every build; the fuzzers themselves are the fuzz preset's (tests/fuzz/CMakeLists.txt).
foreach(target font shaping svg baked)
  meshtext_test(test_fuzz_replay_${target} SOURCES fuzz/replay.cpp fuzz/fuzz_${target}.cpp LABELS cpu sanitize-ci)
  target_compile_definitions(test_fuzz_replay_${target} PRIVATE
    MESHTEXT_REPLAY_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/${target}"
    MESHTEXT_FONT_DIR="/usr/share/fonts")
endforeach()
