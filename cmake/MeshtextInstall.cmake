# `cmake --install` exports a CMake package: an outside project does
#   find_package(meshtext CONFIG REQUIRED)                    # meshtext::engine, meshtext::text
#   find_package(meshtext CONFIG REQUIRED COMPONENTS scene)   # also meshtext::scene
#   target_link_libraries(app PRIVATE meshtext::text)
# Static libraries (the default) bring their private dependencies along as link-only entries,
# so meshtextConfig.cmake finds every one of them again (all Debian packages), GLFW and tinygltf
# only for the scene component. With MESHTEXT_SHARED the libraries go to lib/ as .so files
# (LIBRARY) and the consumer links only them and their public dependencies.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set_target_properties(meshtext_engine PROPERTIES EXPORT_NAME engine)
set_target_properties(meshtext_text PROPERTIES EXPORT_NAME text)
set_target_properties(meshtext_harfbuzz PROPERTIES EXPORT_NAME harfbuzz)
set_target_properties(meshtext_scene PROPERTIES EXPORT_NAME scene)
# Shared: each installed library finds the others beside it (a program's RUNPATH does not reach
# the dependencies of the libraries it loads).
if(MESHTEXT_SHARED)
  set_target_properties(meshtext_engine meshtext_text meshtext_scene PROPERTIES INSTALL_RPATH "$ORIGIN")
endif()
install(TARGETS meshtext_engine meshtext_text meshtext_harfbuzz EXPORT meshtextTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS meshtext_scene EXPORT meshtextSceneTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# Public headers; meshtext/gpu_types.h is the header the shaders share with C++.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/engine/include/meshtext ${PROJECT_SOURCE_DIR}/modules/text/include/meshtext
                  ${PROJECT_SOURCE_DIR}/scene/include/meshtext
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT meshtextTargets NAMESPACE meshtext:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meshtext)
install(EXPORT meshtextSceneTargets NAMESPACE meshtext:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meshtext)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/meshtextConfig.cmake.in
  ${PROJECT_BINARY_DIR}/meshtextConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meshtext)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/meshtextConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/meshtextConfig.cmake ${PROJECT_BINARY_DIR}/meshtextConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meshtext)
# README.md's integration example as a project of its own (samples/hello_text/CMakeLists.txt).
install(FILES ${PROJECT_SOURCE_DIR}/samples/hello_text/main.cpp ${PROJECT_SOURCE_DIR}/samples/hello_text/CMakeLists.txt
        DESTINATION ${CMAKE_INSTALL_DATADIR}/meshtext/samples/hello_text)
