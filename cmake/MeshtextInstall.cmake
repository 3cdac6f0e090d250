# `cmake --install` exports a CMake package: an outside project does
#   find_package(meshtext CONFIG REQUIRED)
#   target_link_libraries(app PRIVATE meshtext::text)
# The libraries are static, so their private dependencies come along as link-only entries;
# meshtextConfig.cmake finds every one of them again (all Debian packages).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set_target_properties(meshtext_engine PROPERTIES EXPORT_NAME engine)
set_target_properties(meshtext_text PROPERTIES EXPORT_NAME text)
set_target_properties(meshtext_harfbuzz PROPERTIES EXPORT_NAME harfbuzz)
install(TARGETS meshtext_engine meshtext_text meshtext_harfbuzz EXPORT meshtextTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/engine/include/meshtext ${PROJECT_SOURCE_DIR}/modules/text/include/meshtext
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${MESHTEXT_SHADER_DIR}/shared.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/meshtext)
install(EXPORT meshtextTargets NAMESPACE meshtext:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meshtext)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/meshtextConfig.cmake.in
  ${PROJECT_BINARY_DIR}/meshtextConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meshtext)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/meshtextConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/meshtextConfig.cmake ${PROJECT_BINARY_DIR}/meshtextConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/meshtext)
