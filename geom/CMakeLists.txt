# geom: exact geometric predicates (CGAL), and the geometric half of conformality
# (definition 2.1): non-zero volume, inner faces separating their two tets.
find_package(CGAL REQUIRED)

file(GLOB CAUTERY_GEOM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER CAUTERY_GEOM_SOURCES EXCLUDE REGEX "_test\\.cc$")
add_library(cautery_geom ${CAUTERY_GEOM_SOURCES})
add_library(cautery::geom ALIAS cautery_geom)
# CGAL stays private: the public headers only speak Point3 / MeshData, so consumers neither see
# CGAL headers nor inherit its compile flags (-frounding-math).
target_link_libraries(cautery_geom PUBLIC cautery::core PRIVATE CGAL::CGAL)
target_compile_features(cautery_geom PUBLIC cxx_std_20)
set_target_properties(cautery_geom PROPERTIES EXPORT_NAME geom POSITION_INDEPENDENT_CODE ON)

if(CAUTERY_TESTS)
  file(GLOB CAUTERY_GEOM_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
  if(CAUTERY_GEOM_TESTS)
    add_executable(geom_tests ${CAUTERY_GEOM_TESTS})
    target_link_libraries(geom_tests PRIVATE cautery::geom GTest::gtest_main)
    # Names are prefixed "geom." so that `ctest -R geom` selects them.
    gtest_discover_tests(geom_tests TEST_PREFIX "geom." PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
  endif()
endif()
