cmake_minimum_required(VERSION 3.25)
# C is needed because Cyclone's idlc emits C.
project(vtt VERSION 0.1.0 DESCRIPTION "Validated trajectory tracking for robots" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/tools/cmake")

option(VTT_BUILD_TESTS "Build the unit and integration tests" ON)
option(VTT_BUILD_BENCHMARKS "Build the benchmark programs" ON)

include(GNUInstallDirs)
include(VttWarnings)   # vtt::warnings INTERFACE target
include(VttTargets)    # vtt_add_library / vtt_add_executable helpers

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(fastcdr REQUIRED)
find_package(CycloneDDS REQUIRED)

if(VTT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()

add_subdirectory(idl)
add_subdirectory(components)
add_subdirectory(tools)
if(VTT_BUILD_TESTS)
  add_subdirectory(tests)
endif()

include(VttInstall)    # install(EXPORT) + find_package(vtt) config
