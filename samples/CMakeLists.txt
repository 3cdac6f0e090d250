# One helper for samples (STYLE.md §11).
function(meshtext_sample name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE meshtext::text)
endfunction()

meshtext_sample(meshtext-demo demo/main.cpp)
meshtext_sample(meshtext-render render/main.cpp)
