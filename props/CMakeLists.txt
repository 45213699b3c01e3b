# props: RapidCheck property tests (label `props`), judged by the independent validators; the
# liver gap report (props_gap_report). Needs librapidcheck-dev (CMake package `rapidcheck`).
if(NOT CAUTERY_TESTS)
  return()
endif()
foreach(dep cautery::core cautery::io cautery::geom cautery::gen)
  if(NOT TARGET ${dep})
    message(WARNING "props/ needs ${dep}; the property tests are not built")
    return()
  endif()
endforeach()
find_package(rapidcheck REQUIRED)

# The harness: generators, the carver, the independent reference surface and search.
add_library(cautery_props_support STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/carver.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/judges.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh_pool.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/paper_reference.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/reference_mesh.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/set_shapes.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/small_meshes.cc)
target_include_directories(cautery_props_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cautery_props_support PUBLIC cautery::core cautery::io cautery::geom cautery::gen)
target_compile_definitions(cautery_props_support PRIVATE CAUTERY_DATA_DIR="${CAUTERY_DATA_DIR}")

# Listed, not globbed: GoogleTest runs the files in this order, and the quick, sharp properties
# come first so that scripts/mutation-check (which stops at the first failure) kills fast.
set(CAUTERY_PROPS_SOURCES removability_props.cc solver_props.cc io_props.cc numbering_props.cc
                          manifold_props.cc surface_props.cc optimality_props.cc stateful_props.cc
                          admission_props.cc)
list(TRANSFORM CAUTERY_PROPS_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
add_executable(props_tests ${CAUTERY_PROPS_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/prop_runner.cc)
target_link_libraries(props_tests PRIVATE cautery_props_support rapidcheck rapidcheck_gtest
                                          GTest::gtest_main)
if(CAUTERY_SANITIZE)
  # Fewer cases by default under the sanitizers (see prop_runner.cc and README.md).
  target_compile_definitions(props_tests PRIVATE CAUTERY_PROPS_SANITIZED=1)
endif()
# Fast to fail: every property's smoke pass (a few small cases each, seconds in all) runs first,
# as one test; the properties with their full counts wait for it and do not run if it fails.
# Not under the sanitizers, whose full counts are a quarter and whose run's budget is tight.
# The gen/ base meshes are made by TetGen once per ctest run, not once per process: the first
# process to need one keeps it in props-meshes/ (props/mesh_pool.cc), which a setup test empties
# first (gen/ may have changed since the last run).
set(CAUTERY_PROPS_MESH_CACHE ${CMAKE_CURRENT_BINARY_DIR}/props-meshes)
add_test(NAME props_mesh_cache COMMAND ${CMAKE_COMMAND} -E rm -rf ${CAUTERY_PROPS_MESH_CACHE})
set_tests_properties(props_mesh_cache PROPERTIES LABELS props FIXTURES_SETUP props_meshes)
if(CAUTERY_SANITIZE)
  gtest_discover_tests(props_tests PROPERTIES LABELS props FIXTURES_REQUIRED props_meshes
                                              ENVIRONMENT CAUTERY_PROPS_MESH_CACHE=${CAUTERY_PROPS_MESH_CACHE}
                                              DISCOVERY_TIMEOUT 60)
else()
  add_test(NAME props_smoke COMMAND props_tests)
  set_tests_properties(props_smoke PROPERTIES LABELS props
    ENVIRONMENT "CAUTERY_PROPS_SMOKE=1;CAUTERY_PROPS_MESH_CACHE=${CAUTERY_PROPS_MESH_CACHE}"
    FIXTURES_SETUP props_smoke FIXTURES_REQUIRED props_meshes)
  gtest_discover_tests(props_tests PROPERTIES LABELS props FIXTURES_REQUIRED props_smoke
                                              ENVIRONMENT CAUTERY_PROPS_MESH_CACHE=${CAUTERY_PROPS_MESH_CACHE}
                                              DISCOVERY_TIMEOUT 60)
endif()

# Bounded exhaustive checking of the small meshes (label `exhaustive`; scripts/exhaustive runs
# it deeper).
add_executable(props_exhaustive ${CMAKE_CURRENT_SOURCE_DIR}/exhaustive.cc)
target_link_libraries(props_exhaustive PRIVATE cautery_props_support)
if(CAUTERY_SANITIZE)
  target_compile_definitions(props_exhaustive PRIVATE CAUTERY_PROPS_SANITIZED=1)
endif()
# Two shards, so that ctest -j2 runs them side by side.
foreach(shard 0 1)
  add_test(NAME exhaustive.shard${shard} COMMAND props_exhaustive --shard ${shard}/2)
  set_tests_properties(exhaustive.shard${shard} PROPERTIES LABELS exhaustive)
endforeach()

# The gap between the paper's heuristics and the exact minimum on the livers (for the note).
add_executable(props_gap_report ${CMAKE_CURRENT_SOURCE_DIR}/tools/gap_report.cc)
target_link_libraries(props_gap_report PRIVATE cautery_props_support)
