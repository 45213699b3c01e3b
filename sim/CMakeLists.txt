# sim: the surgery simulator (a simulated Laparoscopic Impulse Engine, the fixed-step cautery
# loop, the paper's tables), a library with no command line (`cautery sim` is app/cmd_sim.cc);
# its unit tests and its end-to-end tests (ctest label e2e).
find_package(nlohmann_json REQUIRED)

cautery_library(sim PUBLIC cautery::core cautery::io cautery::geom cautery::gen
  PRIVATE nlohmann_json::nlohmann_json)

if(CAUTERY_TESTS)
  cautery_unit_tests(sim EXCLUDE e2e_test.cc LIBS cautery::sim nlohmann_json::nlohmann_json)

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

