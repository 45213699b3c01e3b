# app: the `cautery` command (check, gen, remove, info, sim), built with CLI11 and nlohmann_json,
# and its end-to-end tests, which run the built binary on data/meshes/ and on bad inputs.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

file(GLOB CAUTERY_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER CAUTERY_APP_SOURCES EXCLUDE REGEX "_test\\.cc$")
add_executable(cautery ${CAUTERY_APP_SOURCES})
target_include_directories(cautery PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(cautery PRIVATE
  cautery::core cautery::io cautery::geom cautery::gen cautery::sim
  CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(cautery PRIVATE CAUTERY_VERSION="${PROJECT_VERSION}")
install(TARGETS cautery RUNTIME DESTINATION bin)

if(CAUTERY_TESTS)
  # The tests drive the binary as a user would (exit codes, stdout, stderr), and judge the files
  # it writes with the libraries' readers and the independent validators. app_tests are quick
  # (label unit); app_sim_tests run the simulator (label e2e).
  function(cautery_cli_test name source label)
    add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/tests/${source})
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(${name} PRIVATE
      cautery::core cautery::io cautery::geom GTest::gtest_main nlohmann_json::nlohmann_json)
    target_compile_definitions(${name} PRIVATE
      CAUTERY_DATA_DIR="${CAUTERY_DATA_DIR}"
      CAUTERY_BINARY="$<TARGET_FILE:cautery>"
      CAUTERY_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/test-tmp")
    add_dependencies(${name} cautery)
    cautery_gtests(${name} LABEL ${label} TIMEOUT 600)
  endfunction()
  cautery_cli_test(app_tests cli_test.cc unit)
  cautery_cli_test(app_sim_tests sim_cli_test.cc e2e)
  if(CAUTERY_SANITIZE)
    # About five times slower: fewer steps keep the suite within its budget.
    target_compile_definitions(app_sim_tests PRIVATE CAUTERY_E2E_LIGHT=1)
  endif()
endif()
