# gen: deterministic TetGen mesh generators (test shapes and livers). Depends on core and on
# TetGen 1.5 (Debian: libtet1.5-dev).
find_path(TETGEN_INCLUDE_DIR tetgen.h)
find_library(TETGEN_LIBRARY tet)
if(NOT TETGEN_INCLUDE_DIR OR NOT TETGEN_LIBRARY)
  message(FATAL_ERROR "gen/ needs TetGen 1.5 (tetgen.h and libtet; Debian: libtet1.5-dev)")
endif()

file(GLOB CAUTERY_GEN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER CAUTERY_GEN_SOURCES EXCLUDE REGEX "_test\\.cc$")
add_library(cautery_gen ${CAUTERY_GEN_SOURCES})
add_library(cautery::gen ALIAS cautery_gen)
target_include_directories(cautery_gen PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include>)
# tetgen.h is not warning-clean: include it as a system header.
target_include_directories(cautery_gen SYSTEM PRIVATE ${TETGEN_INCLUDE_DIR})
target_link_libraries(cautery_gen PUBLIC cautery::core PRIVATE ${TETGEN_LIBRARY})
target_compile_features(cautery_gen PUBLIC cxx_std_20)
set_target_properties(cautery_gen PROPERTIES EXPORT_NAME gen POSITION_INDEPENDENT_CODE ON)

# Measurements (timings, counts, sheet thickness); not installed.
add_executable(gen_measure ${CMAKE_CURRENT_SOURCE_DIR}/tools/gen_measure.cc)
target_link_libraries(gen_measure PRIVATE cautery::gen)

if(CAUTERY_TESTS)
  file(GLOB CAUTERY_GEN_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
  if(CAUTERY_GEN_TESTS)
    add_executable(gen_tests ${CAUTERY_GEN_TESTS})
    target_link_libraries(gen_tests PRIVATE cautery::gen GTest::gtest_main)
    target_compile_definitions(gen_tests PRIVATE CAUTERY_DATA_DIR="${CAUTERY_DATA_DIR}")
    gtest_discover_tests(gen_tests TEST_PREFIX "gen." PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
  endif()
endif()
