add_library(meshtext_engine
  src/context.cpp
  src/resources.cpp
  src/frames.cpp
  src/pipelines.cpp
  src/png.cpp
  src/ecs.cpp
  src/transforms.cpp
  src/gltf.cpp
  src/scene_renderer.cpp
  src/window.cpp
  src/textures.cpp)
add_library(meshtext::engine ALIAS meshtext_engine)
target_include_directories(meshtext_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${MESHTEXT_SHADER_DIR}>
  $<INSTALL_INTERFACE:include>
  $<INSTALL_INTERFACE:include/meshtext>)
target_link_libraries(meshtext_engine PUBLIC Vulkan::Headers glm::glm
  PRIVATE PNG::PNG TinyGLTF::TinyGLTF glfw ${CMAKE_DL_LIBS})
target_compile_definitions(meshtext_engine PUBLIC VK_NO_PROTOTYPES)

# The sample scene's lit mesh pipeline (scene_renderer.cpp).
meshtext_shader(TARGET meshtext_engine SOURCE ${MESHTEXT_SHADER_DIR}/scene.vert.glsl)
meshtext_shader(TARGET meshtext_engine SOURCE ${MESHTEXT_SHADER_DIR}/scene.frag.glsl)
