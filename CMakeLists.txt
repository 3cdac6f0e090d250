cmake_minimum_required(VERSION 3.25)
project(meshtext VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(CMAKE_PROJECT_NAME STREQUAL PROJECT_NAME)
  set(MESHTEXT_TOP_LEVEL ON)
else()
  set(MESHTEXT_TOP_LEVEL OFF)
endif()
option(MESHTEXT_BUILD_TESTS "Build meshtext's tests" ${MESHTEXT_TOP_LEVEL})
option(MESHTEXT_BUILD_SAMPLES "Build meshtext's samples" ${MESHTEXT_TOP_LEVEL})
option(MESHTEXT_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang; the fuzz preset)" OFF)
# meshtext::engine, meshtext::text and meshtext::scene as shared libraries (default: static;
# BUILD_SHARED_LIBS sets the default). Every symbol keeps the default visibility: the ECS's
# per-type ids (componentTypeId, a function-local static of a header template) must be one
# object across the libraries and the program, which hidden visibility would split.
# The glyph builder (outlines -> meshes; CGAL's CDT, with GMP and MPFR). OFF: a shipping build
# that draws only glyphs baked ahead of time (meshtext/baked_glyphs.h) and builds nothing.
option(MESHTEXT_GLYPH_BUILDER "Build meshtext's glyph builder (needs CGAL, GMP, MPFR)" ON)
option(MESHTEXT_SHARED "Build meshtext's libraries as shared libraries" ${BUILD_SHARED_LIBS})
if(MESHTEXT_SHARED)
  set(MESHTEXT_LIBRARY_TYPE SHARED)
else()
  set(MESHTEXT_LIBRARY_TYPE STATIC)
endif()
# Sanitizers for every target, e.g. "address,undefined" (the sanitize and fuzz presets). Any
# undefined behaviour aborts: a report that scrolls by in a passing test is no report.
set(MESHTEXT_SANITIZERS "" CACHE STRING "-fsanitize= list for every target (clang)")
if(MESHTEXT_SANITIZERS)
  add_compile_options(-fsanitize=${MESHTEXT_SANITIZERS} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${MESHTEXT_SANITIZERS})
endif()

if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra -Wno-missing-field-initializers)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(MeshtextShaders)

# Every dependency comes from a Debian package (scripts/setup.sh). Found here, at the top,
# so their imported targets are visible in every folder.
find_package(Vulkan REQUIRED)   # headers only: the engine loads libvulkan.so.1 itself
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
if(MESHTEXT_GLYPH_BUILDER)
  find_package(CGAL REQUIRED)   # header-only; used by modules/text/src/glyph/triangulate.cpp alone
endif()
find_package(PkgConfig REQUIRED)
find_package(glm REQUIRED)        # libglm-dev: glm::glm
find_package(glfw3 3.3 REQUIRED)  # libglfw3-dev: glfw
find_package(TinyGLTF REQUIRED)   # libtinygltf-dev: TinyGLTF::TinyGLTF (the library holds the implementation)
find_package(tinyxml2 REQUIRED)   # libtinyxml2-dev: tinyxml2::tinyxml2 (SVG import)
find_package(Threads REQUIRED)   # the glyph worker (std::thread)
add_subdirectory(third_party)
add_subdirectory(engine)          # meshtext::engine
add_subdirectory(scene)           # meshtext::scene (glTF, scene renderer, window, textures)
add_subdirectory(modules/text)    # meshtext::text, the product
add_subdirectory(modules/reference)  # meshtext::reference, test oracles (not installed)
add_subdirectory(tools)
include(MeshtextInstall)
if(MESHTEXT_BUILD_SAMPLES)
  add_subdirectory(samples)
endif()
if(MESHTEXT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MESHTEXT_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
