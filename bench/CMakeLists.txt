# bench: Google Benchmark of the per-step cost, its growth with mesh size, the baselines, mesh
# build speed and memory per tet. Not part of the test run; scripts/bench drives it.
if(NOT CAUTERY_BENCH)
  return()
endif()
if(NOT TARGET cautery::gen OR NOT TARGET cautery::sim)
  message(STATUS "bench: skipped (needs gen/ for the TetGen meshes and sim/ for the step)")
  return()
endif()
find_package(benchmark REQUIRED)

add_executable(cautery_bench
  ${CMAKE_CURRENT_SOURCE_DIR}/alloc_counter.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/lattice_mesh.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh_cache.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/workload.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/bench_main.cc)
target_link_libraries(cautery_bench PRIVATE cautery::core cautery::gen cautery::geom cautery::sim
  benchmark::benchmark)
# Meshes are generated once and kept here (under build/, so never in git); override with
# --cautery_cache=DIR or the CAUTERY_BENCH_CACHE environment variable.
target_compile_definitions(cautery_bench PRIVATE
  CAUTERY_BENCH_DEFAULT_CACHE="${PROJECT_SOURCE_DIR}/build/bench-cache")
