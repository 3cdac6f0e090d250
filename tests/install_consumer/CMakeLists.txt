# An outside project using the installed meshtext package (tests/test_install.sh builds it).
# `consumer` asks for the core package only: it must build without GLFW or tinygltf being
# found, and calls a Vulkan prototype itself (the package must not impose VK_NO_PROTOTYPES);
# `scene_consumer` asks for the scene component too.
cmake_minimum_required(VERSION 3.25)
project(meshtext_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(meshtext CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE meshtext::text Vulkan::Vulkan)  # the loader, for its own calls
if(TARGET meshtext::scene OR TARGET glfw)
  message(FATAL_ERROR "the core package brought the scene component or GLFW along")
endif()
find_package(meshtext CONFIG REQUIRED COMPONENTS scene)
add_executable(scene_consumer scene_main.cpp)
target_link_libraries(scene_consumer PRIVATE meshtext::scene)
