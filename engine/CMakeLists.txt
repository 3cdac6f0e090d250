add_library(meshtext_engine
  src/context.cpp
  src/resources.cpp
  src/frames.cpp
  src/pipelines.cpp
  src/png.cpp
  src/textures.cpp)
add_library(meshtext::engine ALIAS meshtext_engine)
target_include_directories(meshtext_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${MESHTEXT_SHADER_DIR}>)
target_link_libraries(meshtext_engine PUBLIC Vulkan::Headers PRIVATE PNG::PNG ${CMAKE_DL_LIBS})
target_compile_definitions(meshtext_engine PUBLIC VK_NO_PROTOTYPES)
