# core: the mesh, its surface, the paper's algorithm, the independent validators.
# Standard library only.
file(GLOB CAUTERY_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER CAUTERY_CORE_SOURCES EXCLUDE REGEX "_test\\.cc$")
add_library(cautery_core ${CAUTERY_CORE_SOURCES})
add_library(cautery::core ALIAS cautery_core)
target_include_directories(cautery_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include>)
target_compile_features(cautery_core PUBLIC cxx_std_20)
set_target_properties(cautery_core PROPERTIES EXPORT_NAME core POSITION_INDEPENDENT_CODE ON)

# Installed with io/ by cmake/package.cmake (headers as <cautery/x.h>).

if(CAUTERY_TESTS)
  file(GLOB CAUTERY_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
  if(CAUTERY_CORE_TESTS)
    add_executable(core_tests ${CAUTERY_CORE_TESTS})
    target_link_libraries(core_tests PRIVATE cautery::core GTest::gtest_main)
    target_compile_definitions(core_tests PRIVATE CAUTERY_DATA_DIR="${CAUTERY_DATA_DIR}")
    gtest_discover_tests(core_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
  endif()
endif()
