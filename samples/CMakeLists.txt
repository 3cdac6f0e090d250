# One helper for samples (docs/CONTRIBUTING.md §11).
function(meshtext_sample name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE meshtext::text)
endfunction()

meshtext_sample(meshtext-demo demo/main.cpp)
# README.md's integration example (its core is the README's snippet); installed with the package.
meshtext_sample(meshtext-hello-text hello_text/main.cpp)
meshtext_sample(meshtext-render render/main.cpp render/markup.cpp)
target_link_libraries(meshtext-render PRIVATE meshtext::reference)  # --compare-freetype

# The town square: lit glTF scene, orbit camera, window or headless capture.
meshtext_sample(meshtext-scene-labels scene_labels/main.cpp)
# meshtext::reference: the colour font writer (meshtext/colr_font.h) the HUD's colour glyphs use.
target_link_libraries(meshtext-scene-labels PRIVATE meshtext::scene meshtext::reference)
target_compile_definitions(meshtext-scene-labels PRIVATE
  MESHTEXT_SCENE_LABELS_ASSETS="${CMAKE_CURRENT_SOURCE_DIR}/scene_labels/assets")
