# Install rules and the CMake package, so that out-of-tree code can use
#   find_package(ganglion REQUIRED)
#   target_link_libraries(my_plugin PRIVATE ganglion::runtime ganglion::robotics)
include(CMakePackageConfigHelpers)

install(EXPORT ganglionTargets
        NAMESPACE ganglion::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ganglion)

configure_package_config_file(
  ${PROJECT_SOURCE_DIR}/cmake/ganglionConfig.cmake.in
  ${PROJECT_BINARY_DIR}/ganglionConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ganglion)
write_basic_package_version_file(
  ${PROJECT_BINARY_DIR}/ganglionConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${PROJECT_BINARY_DIR}/ganglionConfig.cmake
  ${PROJECT_BINARY_DIR}/ganglionConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/GanglionPlugin.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ganglion)
