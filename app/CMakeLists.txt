# app: the `cautery` command (check, gen, remove, info, sim), built with CLI11 and nlohmann_json,
# and its end-to-end tests, which run the built binary on data/meshes/ and on bad inputs.
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json REQUIRED)

file(GLOB CAUTERY_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER CAUTERY_APP_SOURCES EXCLUDE REGEX "_test\\.cc$")
add_executable(cautery ${CAUTERY_APP_SOURCES})
target_include_directories(cautery PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(cautery PRIVATE
  cautery::core cautery::io cautery::geom cautery::gen cautery::sim
  CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(cautery PRIVATE CAUTERY_VERSION="${PROJECT_VERSION}")
install(TARGETS cautery RUNTIME DESTINATION bin)

if(CAUTERY_TESTS)
  # The tests drive the binary as a user would (exit codes, stdout, stderr), and judge the files
  # it writes with the libraries' readers and the independent validators.
  add_executable(app_tests ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_test.cc)
  target_include_directories(app_tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(app_tests PRIVATE
    cautery::core cautery::io cautery::geom GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(app_tests PRIVATE
    CAUTERY_DATA_DIR="${CAUTERY_DATA_DIR}"
    CAUTERY_BINARY="$<TARGET_FILE:cautery>"
    CAUTERY_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/test-tmp")
  add_dependencies(app_tests cautery)
  gtest_discover_tests(app_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endif()
