cmake_minimum_required(VERSION 3.22)
project(cautery VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(CAUTERY_WERROR "Treat warnings as errors" OFF)
option(CAUTERY_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(CAUTERY_FUZZ "Build libFuzzer targets (clang only)" OFF)
option(CAUTERY_BENCH "Build Google Benchmark targets" ON)
option(CAUTERY_TESTS "Build tests" ON)
option(CAUTERY_TOOLS "Build the measuring and corpus-writing tools (gen_measure, props_gap_report, fuzz tools)" ON)
option(CAUTERY_UNITY "Compile the test harness and the command line as unity (jumbo) sources" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(CAUTERY_WERROR)
  add_compile_options(-Werror)
endif()
if(CAUTERY_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the shipped data lives (reference meshes, the liver surface), for tests and tools.
set(CAUTERY_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

if(CAUTERY_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

include(cmake/cautery_targets.cmake)

# Layers: core depends on nothing; everything else depends on core.
foreach(dir core io geom gen sim app props fuzz bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# The installable package (find_package(cautery): cautery::core, cautery::io) and its test.
include(cmake/package.cmake)

# Unity builds where the same templates (RapidCheck's, GoogleTest's, nlohmann_json's, CLI11's)
# were instantiated and optimised once per file: props_tests' ten files take a quarter of their
# CPU time compiled together (ASan, clang -O1: 127 -> 34 s). Only harness and command-line
# targets: the libraries the benchmarks time keep one object per file. The targets below have no
# clashing file-local names; a new clash fails the build (then rename, or list the file in
# SKIP_UNITY_BUILD_INCLUSION). Batches of 8 files in listed order (GoogleTest's order kept).
if(CAUTERY_UNITY)
  foreach(target props_tests cautery_props_support core_tests sim_tests cautery)
    if(TARGET ${target})
      set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
    endif()
  endforeach()
endif()

# Tools no test runs: left out of `all` when CAUTERY_TOOLS is off (the asan preset), so the
# sanitizer build compiles only what the tests need.
if(NOT CAUTERY_TOOLS)
  foreach(tool gen_measure props_gap_report fuzz_make_reader_seeds fuzz_pregenerate_meshes)
    if(TARGET ${tool})
      set_target_properties(${tool} PROPERTIES EXCLUDE_FROM_ALL ON)
    endif()
  endforeach()
endif()
