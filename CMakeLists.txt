cmake_minimum_required(VERSION 3.22)
project(gengrasp VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GENGRASP_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(GENGRASP_BUILD_TESTS "Build tests and benchmarks" ON)
option(GENGRASP_FUZZ "Build only core, render (no window), hardware and the libFuzzer targets, with clang (make fuzz)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GengraspOptions)
include(GengraspDependencies)

# Project sources include each other as "core/...", "render/...", "hardware/...".
set(GENGRASP_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
# Third-party data (hands, scans, YCB meshes) for the tests that use it; they skip
# where it is absent. -DGENGRASP_SHARED_DIR=/path points them elsewhere.
get_filename_component(_default_shared ${CMAKE_CURRENT_SOURCE_DIR}/../shared ABSOLUTE)
set(GENGRASP_SHARED_DIR ${_default_shared} CACHE PATH "Folder of third-party test data (assets/hands, assets/scans, assets/objects/ycb)")

add_subdirectory(core)
if(GENGRASP_FUZZ)
  add_subdirectory(render)
  add_subdirectory(hardware)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(render)
add_subdirectory(hardware)
add_subdirectory(app)

if(GENGRASP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
