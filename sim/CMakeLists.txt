# sim: the surgery simulator (a simulated Laparoscopic Impulse Engine, the fixed-step cautery
# loop, the paper's tables) and the `cautery sim` subcommand the app links in; its unit tests and
# its end-to-end tests (ctest label e2e).
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json REQUIRED)

file(GLOB CAUTERY_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER CAUTERY_SIM_SOURCES EXCLUDE REGEX "_test\\.cc$")
add_library(cautery_sim ${CAUTERY_SIM_SOURCES})
add_library(cautery::sim ALIAS cautery_sim)
target_include_directories(cautery_sim PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(cautery_sim
  PUBLIC cautery::core cautery::io cautery::geom cautery::gen CLI11::CLI11
  PRIVATE nlohmann_json::nlohmann_json)
target_compile_features(cautery_sim PUBLIC cxx_std_20)

if(CAUTERY_TESTS)
  add_executable(sim_tests
    ${CMAKE_CURRENT_SOURCE_DIR}/gesture_test.cc
    ${CMAKE_CURRENT_SOURCE_DIR}/device_test.cc
    ${CMAKE_CURRENT_SOURCE_DIR}/tissue_contact_test.cc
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

# The same checks through the `cautery` binary, when app/ is part of the build. Deferred to the
# end of the top-level directory: app/ is added after sim/.
function(cautery_sim_binary_tests)
  if(NOT CAUTERY_TESTS OR NOT TARGET cautery)
    return()
  endif()
  set(check ${PROJECT_SOURCE_DIR}/sim/check_binary.cmake)
  set(meshes ${CAUTERY_DATA_DIR}/meshes)
  # name | exit code | output regex | arguments ('|'-separated)
  set(cases
    "default_scenario;0;Global figures;sim|--steps|3000"
    "bad_radius;2;--radius must be a positive number;sim|--shape|cube|--radius|0"
    "missing_mesh;2;missing[.]msh:0: cannot open;sim|--mesh|${meshes}/missing.msh"
    "non_manifold_mesh;1;not a manifold mesh;sim|--mesh|${meshes}/6_tetra_bad.msh"
    "malformed_gesture;2;malformed_gesture[.]csv:3: yaw;sim|--shape|cube|--gesture|${PROJECT_SOURCE_DIR}/sim/testdata/malformed_gesture.csv")
  list(LENGTH cases n)
  math(EXPR last "${n} / 4 - 1")
  foreach(i RANGE ${last})
    math(EXPR k "${i} * 4")
    list(GET cases ${k} name)
    math(EXPR k "${k} + 1")
    list(GET cases ${k} code)
    math(EXPR k "${k} + 1")
    list(GET cases ${k} regex)
    math(EXPR k "${k} + 1")
    list(GET cases ${k} args)
    add_test(NAME sim_binary.${name}
      COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:cautery> "-DARGS=${args}" -DCODE=${code}
              "-DREGEX=${regex}" -P ${check})
    set_tests_properties(sim_binary.${name} PROPERTIES LABELS e2e TIMEOUT 300)
  endforeach()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL cautery_sim_binary_tests)
