# The sample as an outside project: installed with the package as
# share/meshtext/samples/hello_text/, it builds against the installed meshtext:
#   cmake -S <prefix>/share/meshtext/samples/hello_text -B build -DCMAKE_PREFIX_PATH=<prefix>
#   cmake --build build && ./build/meshtext-hello-text
# (meshtext's own build makes the same program from samples/CMakeLists.txt; tests/test_install.sh
# builds this one from the installed copy.)
cmake_minimum_required(VERSION 3.25)
project(meshtext_hello_text LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(meshtext CONFIG REQUIRED)
add_executable(meshtext-hello-text main.cpp)
target_link_libraries(meshtext-hello-text PRIVATE meshtext::text)
