cmake_minimum_required(VERSION 3.22)
project(wmrsim VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The libraries also go into the Python module, a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# `cmake --install` lays out bin/, include/wmrsim/ and lib/cmake/wmrsim/ (the plugin SDK).
include(GNUInstallDirs)
option(WMRSIM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(WMRSIM_WERROR "Treat compiler warnings as errors" OFF)
option(WMRSIM_FUZZ "Build the libFuzzer targets (clang only)" OFF)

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
if(WMRSIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(WMRSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
