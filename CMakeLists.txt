cmake_minimum_required(VERSION 3.22)
project(wmrsim VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The libraries also go into the Python module, a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# `cmake --install` lays out bin/, lib/wmrsim/, include/wmrsim/ and lib/cmake/wmrsim/ (the
# plugin SDK).
include(GNUInstallDirs)
option(WMRSIM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(WMRSIM_WERROR "Treat compiler warnings as errors" OFF)
option(WMRSIM_FUZZ "Build the libFuzzer targets (clang only)" OFF)
# The project's libraries as shared objects, so that a touched source file relinks its
# own library and nothing else: executables do not relink when a library they load
# changes (its interface is in headers, whose changes recompile the dependents anyway).
# `cmake --install` puts them in lib/wmrsim/, found through each binary's RUNPATH.
# Sanitizer and fuzzing builds stay static (the asan preset sets it OFF): one instrumented
# binary per target, as they have always been run.
option(WMRSIM_SHARED_LIBS "Build wmrsim's own libraries as shared objects" ON)
if(WMRSIM_FUZZ)
  set(WMRSIM_SHARED_LIBS OFF)
endif()
set(BUILD_SHARED_LIBS ${WMRSIM_SHARED_LIBS})
set(CMAKE_LINK_DEPENDS_NO_SHARED ${WMRSIM_SHARED_LIBS})
# Inline functions (templates and header bodies) stay private to each object: fewer
# exported symbols, so the loader binds fewer at start-up.
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
if(WMRSIM_SHARED_LIBS)
  # A library's calls into itself are bound when it is linked, not looked up at run time
  # through every loaded library; and a binary names only the libraries it uses. Together
  # these keep a run's start-up within 3 ms of a statically linked wmrsim's.
  add_link_options($<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,SHARED_LIBRARY>:LINKER:-Bsymbolic-functions>
                   LINKER:--as-needed)
endif()
set(WMRSIM_INSTALL_LIBDIR ${CMAKE_INSTALL_LIBDIR}/wmrsim)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${WMRSIM_INSTALL_LIBDIR}")
# All in one folder of the build tree too: a binary's RUNPATH is then one folder, not one
# per library that the loader would search for every system library as well.
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

# Strict warnings for the project's own targets only.
add_library(wmrsim_warnings INTERFACE)
target_compile_options(wmrsim_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
  -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual
  $<$<BOOL:${WMRSIM_WERROR}>:-Werror>)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
# Double-precision Bullet only: never mix with the single-precision libraries.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)

if(WMRSIM_FUZZ)
  # Coverage for libFuzzer plus address and undefined-behaviour checks on our code.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(controller)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(tools)
add_subdirectory(tools/python)
if(WMRSIM_SHARED_LIBS)
  set(WMRSIM_LIBRARIES wmr_controller wmr_io wmr_plant wmr_run wmr_run_outputs wmr_robot
      wmr_drive wmr_world wmr_bullet wmr_scenario wmr_execution wmr_tools wmr_render)
  # Installed side by side: each finds the others in its own folder.
  set_target_properties(${WMRSIM_LIBRARIES} PROPERTIES INSTALL_RPATH "$ORIGIN")
  install(TARGETS ${WMRSIM_LIBRARIES} LIBRARY DESTINATION ${WMRSIM_INSTALL_LIBDIR} COMPONENT runtime)
endif()
if(WMRSIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(WMRSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
