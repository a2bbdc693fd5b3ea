cmake_minimum_required(VERSION 3.25)
project(avalon VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Hydrodynamics for Bullet rigid bodies, and a DSRV docking demo")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(AVALON_DOUBLE_PRECISION "Link Debian's *-float64 Bullet and define BT_USE_DOUBLE_PRECISION" OFF)
option(AVALON_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(AVALON_BUILD_DEMO "Build the docking demo and avalon-sim" ${PROJECT_IS_TOP_LEVEL})
option(AVALON_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(AVALON_BUILD_TOOLS "Build the asset generator" ${PROJECT_IS_TOP_LEVEL})
option(AVALON_BUILD_FUZZERS "Build the libFuzzer targets, sanitized (clang only; scripts/fuzz)" OFF)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(AvalonBullet)
include(AvalonWarnings)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(assimp REQUIRED)

if(AVALON_BUILD_TESTS OR AVALON_BUILD_BENCHMARKS)
  enable_testing()
endif()

# The fuzz build instruments every project source (tests/fuzz/CMakeLists.txt).
if(AVALON_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "AVALON_BUILD_FUZZERS needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(plugin)

if(AVALON_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(AVALON_BUILD_DEMO)
  add_subdirectory(demo)
endif()
if(AVALON_BUILD_TESTS OR AVALON_BUILD_BENCHMARKS)
  add_subdirectory(tests)
endif()
if(AVALON_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()
