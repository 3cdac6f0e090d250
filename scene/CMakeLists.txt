# meshtext::scene — glTF scenes (tinygltf), the lit scene renderer, the GLFW window and
# swapchain, sampled textures: what the samples, tests and benchmark draw around the text.
# Its own target and package component, so a headless consumer of meshtext::text needs
# neither GLFW nor tinygltf.
add_library(meshtext_scene ${MESHTEXT_LIBRARY_TYPE}
  src/gltf.cpp
  src/scene_renderer.cpp
  src/window.cpp
  src/textures.cpp)
add_library(meshtext::scene ALIAS meshtext_scene)
target_include_directories(meshtext_scene PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(meshtext_scene PUBLIC meshtext::engine PRIVATE TinyGLTF::TinyGLTF glfw)
target_compile_definitions(meshtext_scene PRIVATE VK_NO_PROTOTYPES)  # Vulkan through ctx.vk only

# The lit mesh pipeline (scene_renderer.cpp).
meshtext_shader(TARGET meshtext_scene SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/shaders/scene.vert.glsl)
meshtext_shader(TARGET meshtext_scene SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/shaders/scene.frag.glsl)
