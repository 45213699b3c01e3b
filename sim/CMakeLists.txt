# sim: the surgery simulator (a simulated Laparoscopic Impulse Engine, the fixed-step cautery
# loop, the paper's tables), a library with no command line (`cautery sim` is app/cmd_sim.cc);
# its unit tests and its end-to-end tests (ctest label e2e).
find_package(nlohmann_json REQUIRED)

file(GLOB CAUTERY_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER CAUTERY_SIM_SOURCES EXCLUDE REGEX "_test\\.cc$")
add_library(cautery_sim ${CAUTERY_SIM_SOURCES})
add_library(cautery::sim ALIAS cautery_sim)
target_include_directories(cautery_sim PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(cautery_sim
  PUBLIC cautery::core cautery::io cautery::geom cautery::gen
  PRIVATE nlohmann_json::nlohmann_json)
target_compile_features(cautery_sim PUBLIC cxx_std_20)

if(CAUTERY_TESTS)
  add_executable(sim_tests
    ${CMAKE_CURRENT_SOURCE_DIR}/gesture_test.cc
    ${CMAKE_CURRENT_SOURCE_DIR}/device_test.cc
    ${CMAKE_CURRENT_SOURCE_DIR}/tissue_contact_test.cc
    ${CMAKE_CURRENT_SOURCE_DIR}/budgeted_solver_test.cc
    ${CMAKE_CURRENT_SOURCE_DIR}/report_test.cc)
  target_link_libraries(sim_tests PRIVATE cautery::sim nlohmann_json::nlohmann_json GTest::gtest_main)
  gtest_discover_tests(sim_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

  add_executable(sim_e2e_tests ${CMAKE_CURRENT_SOURCE_DIR}/e2e_test.cc)
  target_link_libraries(sim_e2e_tests PRIVATE cautery::sim nlohmann_json::nlohmann_json GTest::gtest_main)
  target_compile_definitions(sim_e2e_tests PRIVATE
    CAUTERY_DATA_DIR="${CAUTERY_DATA_DIR}"
    CAUTERY_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/test-tmp")
  if(CAUTERY_SANITIZE)
    # About five times slower: fewer steps keep the suite within its budget.
    target_compile_definitions(sim_e2e_tests PRIVATE CAUTERY_E2E_LIGHT=1)
  endif()
  gtest_discover_tests(sim_e2e_tests PROPERTIES LABELS e2e TIMEOUT 600 DISCOVERY_TIMEOUT 60)
endif()

