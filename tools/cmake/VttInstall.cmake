# Installs the libraries, their headers and a CMake package so another project can
#   find_package(vtt) and link vtt::core, vtt::dds, ...
include(CMakePackageConfigHelpers)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/components/
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vtt
  FILES_MATCHING PATTERN "*.hpp")
install(EXPORT vttTargets NAMESPACE vtt:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vtt)
configure_package_config_file(${PROJECT_SOURCE_DIR}/tools/cmake/vttConfig.cmake.in
  ${PROJECT_BINARY_DIR}/vttConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vtt)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/vttConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/vttConfig.cmake ${PROJECT_BINARY_DIR}/vttConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/vtt)
