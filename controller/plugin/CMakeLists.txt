# The controller plugin SDK: the public header <wmrsim/controller_plugin.h>, the
# standard-library-only controller/ headers it includes, and the CMake package
# `wmrsim` whose imported target wmrsim::controller_plugin a plugin links against.
# Header-only: a plugin links no wmrsim library (tools/examples/README.md).
include(CMakePackageConfigHelpers)

add_library(wmr_controller_plugin INTERFACE)
# The same name in the source tree as from an installed package, so that the tests'
# plugins build like a user's.
add_library(wmrsim::controller_plugin ALIAS wmr_controller_plugin)
set_target_properties(wmr_controller_plugin PROPERTIES EXPORT_NAME controller_plugin)
# In the source tree <wmrsim/...> comes from this folder and "controller/..." from the
# root; installed, both live under include/wmrsim/.
target_include_directories(wmr_controller_plugin INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(wmr_controller_plugin INTERFACE cxx_std_17)

# What <wmrsim/controller_plugin.h> includes, and nothing else of controller/.
set(WMRSIM_PLUGIN_HEADERS
  ${PROJECT_SOURCE_DIR}/controller/body_velocity.h
  ${PROJECT_SOURCE_DIR}/controller/parameter_values.h
  ${PROJECT_SOURCE_DIR}/controller/pose.h
  ${PROJECT_SOURCE_DIR}/controller/reference_sample.h
  ${PROJECT_SOURCE_DIR}/controller/tracking_controller.h)

set(WMRSIM_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/wmrsim CACHE STRING
  "Where the wmrsim CMake package is installed, relative to the prefix")
install(FILES wmrsim/controller_plugin.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/wmrsim COMPONENT sdk)
install(FILES ${WMRSIM_PLUGIN_HEADERS}
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/wmrsim/controller COMPONENT sdk)
install(TARGETS wmr_controller_plugin EXPORT wmrsimTargets COMPONENT sdk)
install(EXPORT wmrsimTargets NAMESPACE wmrsim::
  DESTINATION ${WMRSIM_INSTALL_CMAKEDIR} COMPONENT sdk)
configure_package_config_file(wmrsimConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/wmrsimConfig.cmake
  INSTALL_DESTINATION ${WMRSIM_INSTALL_CMAKEDIR}
  PATH_VARS CMAKE_INSTALL_BINDIR)
# The plugin ABI is checked when a plugin loads; the package version only says which
# release's header a plugin was built with.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/wmrsimConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/wmrsimConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/wmrsimConfigVersion.cmake
  DESTINATION ${WMRSIM_INSTALL_CMAKEDIR} COMPONENT sdk)
