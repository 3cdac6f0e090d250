# meshtext::engine — Vulkan context, resources, frames in flight, pipelines, PNG, the ECS,
# transforms and cameras. It knows nothing of text (docs/DESIGN.md §5).
add_library(meshtext_engine ${MESHTEXT_LIBRARY_TYPE}
  src/context.cpp
  src/external.cpp
  src/resources.cpp
  src/frames.cpp
  src/pipelines.cpp
  src/png.cpp
  src/ecs.cpp
  src/transforms.cpp)
add_library(meshtext::engine ALIAS meshtext_engine)
target_include_directories(meshtext_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(meshtext_engine PUBLIC Vulkan::Headers glm::glm PRIVATE PNG::PNG ${CMAKE_DL_LIBS})
# Private: meshtext calls Vulkan only through its function table (vk_functions.h); the code of
# its users keeps vulkan.h's prototypes.
target_compile_definitions(meshtext_engine PRIVATE VK_NO_PROTOTYPES)
