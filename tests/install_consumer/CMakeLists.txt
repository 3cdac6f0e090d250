# An outside project using the installed meshtext package (tests/test_install.sh builds it).
cmake_minimum_required(VERSION 3.25)
project(meshtext_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(meshtext CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE meshtext::text)
