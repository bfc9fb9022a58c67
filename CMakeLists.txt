cmake_minimum_required(VERSION 3.20)
project(SpiralCool VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The step plugin (a shared library) holds copies of the static libraries below it.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(SPIRALCOOL_TESTS "Build the test suite" ON)
option(SPIRALCOOL_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SPIRALCOOL_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(SPIRALCOOL_WERROR "Treat warnings in SpiralCool's own code as errors (on in CI)" OFF)
option(SPIRALCOOL_FUZZ "Build the libFuzzer targets (clang), everything instrumented" OFF)

# Warnings apply to our own targets only; the libraries' headers are included as SYSTEM headers.
set(SPIRALCOOL_WARNINGS -Wall -Wextra -Wpedantic)
if(SPIRALCOOL_WERROR)
  list(APPEND SPIRALCOOL_WARNINGS -Werror)
endif()
if(SPIRALCOOL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SPIRALCOOL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SPIRALCOOL_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage for libFuzzer's guidance in every library, and the sanitizers that turn a silent
  # memory error into a finding; the targets alone link libFuzzer's main (tests/fuzz).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nanoflann REQUIRED)
# Debian ships OpenVDB's find module (in the library directory), not a config file.
find_file(SPIRALCOOL_FIND_OPENVDB FindOpenVDB.cmake
  PATH_SUFFIXES lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB lib/cmake/OpenVDB lib64/cmake/OpenVDB
  DOC "OpenVDB's FindOpenVDB.cmake")
if(NOT SPIRALCOOL_FIND_OPENVDB)
  message(FATAL_ERROR "FindOpenVDB.cmake not found: install libopenvdb-dev or set SPIRALCOOL_FIND_OPENVDB")
endif()
get_filename_component(SPIRALCOOL_OPENVDB_MODULE_DIR "${SPIRALCOOL_FIND_OPENVDB}" DIRECTORY)
list(APPEND CMAKE_MODULE_PATH "${SPIRALCOOL_OPENVDB_MODULE_DIR}")
find_package(OpenVDB REQUIRED)
find_package(TBB REQUIRED)
# COIN-OR CLP: the linear programs of the standoff lift (core/surface/axis_fairing.cpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)
# OpenCASCADE's config checks the exact version: ask without one, then check the minor.
find_package(OpenCASCADE REQUIRED NO_MODULE)
if(OpenCASCADE_MAJOR_VERSION LESS 7 OR (OpenCASCADE_MAJOR_VERSION EQUAL 7 AND OpenCASCADE_MINOR_VERSION LESS 6))
  message(FATAL_ERROR "OpenCASCADE 7.6 or later is needed, found ${OpenCASCADE_VERSION}")
endif()

# Floors, each using only those above it in this list (docs/architecture.md).
add_subdirectory(core)
add_subdirectory(bending)
add_subdirectory(export)
add_subdirectory(step)
add_subdirectory(cli)
add_subdirectory(examples)

if(SPIRALCOOL_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(SPIRALCOOL_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
