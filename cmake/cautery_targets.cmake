# The two shapes every folder's CMakeLists repeats, written once.
#
# cautery_library(FOLDER [PUBLIC deps...] [PRIVATE deps...]): the static library cautery_FOLDER
# (alias cautery::FOLDER, export name FOLDER) from FOLDER's .cc files other than *_test.cc;
# C++20, position-independent, the repository root as its include directory (include/ once
# installed).
function(cautery_library folder)
  cmake_parse_arguments(arg "" "" "PUBLIC;PRIVATE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
  list(FILTER sources EXCLUDE REGEX "_test\\.cc$")
  set(target cautery_${folder})
  add_library(${target} ${sources})
  add_library(cautery::${folder} ALIAS ${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
  target_link_libraries(${target} PUBLIC ${arg_PUBLIC} PRIVATE ${arg_PRIVATE})
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${folder} POSITION_INDEPENDENT_CODE ON)
endfunction()

# cautery_unit_tests(FOLDER [PREFIX p] [EXCLUDE file...] LIBS libs...): FOLDER_tests from
# FOLDER's *_test.cc files (but the EXCLUDEd ones), linked with LIBS and gtest_main, told
# CAUTERY_DATA_DIR; each test a ctest of label unit, named PREFIX + its gtest name.
function(cautery_unit_tests folder)
  cmake_parse_arguments(arg "" "PREFIX" "EXCLUDE;LIBS" ${ARGN})
  file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
  foreach(file ${arg_EXCLUDE})
    list(REMOVE_ITEM tests ${CMAKE_CURRENT_SOURCE_DIR}/${file})
  endforeach()
  if(NOT tests)
    return()
  endif()
  add_executable(${folder}_tests ${tests})
  target_link_libraries(${folder}_tests PRIVATE ${arg_LIBS} GTest::gtest_main)
  target_compile_definitions(${folder}_tests PRIVATE CAUTERY_DATA_DIR="${CAUTERY_DATA_DIR}")
  cautery_gtests(${folder}_tests PREFIX "${arg_PREFIX}" LABEL unit)
endfunction()

# cautery_gtests(TARGET [PREFIX p] LABEL label [TIMEOUT s]): the ctests of a GoogleTest binary.
# By default one per gtest case (gtest_discover_tests, named PREFIX + its gtest name). With
# CAUTERY_TEST_SHARDS=N (the asan preset), N ctests TARGET.shardI/N instead, each running a
# GoogleTest shard of the cases in one process: a sanitized process costs ~0.1 s to start, and
# hundreds of short cases each in their own process made a third of the sanitized unit run.
set(CAUTERY_TEST_SHARDS 0 CACHE STRING
    "0: one ctest per GoogleTest case; N: N ctests per test binary, each a GoogleTest shard")
function(cautery_gtests target)
  cmake_parse_arguments(arg "" "PREFIX;LABEL;TIMEOUT" "" ${ARGN})
  set(timeout)
  if(arg_TIMEOUT)
    set(timeout TIMEOUT ${arg_TIMEOUT})
  endif()
  if(CAUTERY_TEST_SHARDS GREATER 0)
    math(EXPR last "${CAUTERY_TEST_SHARDS} - 1")
    foreach(i RANGE ${last})
      set(name ${target}.shard${i}/${CAUTERY_TEST_SHARDS})
      add_test(NAME ${name} COMMAND ${target})
      set_tests_properties(${name} PROPERTIES LABELS ${arg_LABEL} ${timeout} ENVIRONMENT
        "GTEST_TOTAL_SHARDS=${CAUTERY_TEST_SHARDS};GTEST_SHARD_INDEX=${i}")
    endforeach()
  else()
    set(prefix)
    if(arg_PREFIX)
      set(prefix TEST_PREFIX ${arg_PREFIX})
    endif()
    gtest_discover_tests(${target} ${prefix} PROPERTIES LABELS ${arg_LABEL} ${timeout}
                         DISCOVERY_TIMEOUT 60)
  endif()
endfunction()
