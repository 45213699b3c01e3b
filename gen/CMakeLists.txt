# gen: deterministic TetGen mesh generators (test shapes and livers). Depends on core and on
# TetGen 1.5 (Debian: libtet1.5-dev).
find_path(TETGEN_INCLUDE_DIR tetgen.h)
find_library(TETGEN_LIBRARY tet)
if(NOT TETGEN_INCLUDE_DIR OR NOT TETGEN_LIBRARY)
  message(FATAL_ERROR "gen/ needs TetGen 1.5 (tetgen.h and libtet; Debian: libtet1.5-dev)")
endif()

cautery_library(gen PUBLIC cautery::core PRIVATE ${TETGEN_LIBRARY})
# tetgen.h is not warning-clean: include it as a system header.
target_include_directories(cautery_gen SYSTEM PRIVATE ${TETGEN_INCLUDE_DIR})

# Measurements (timings, counts, sheet thickness); not installed.
add_executable(gen_measure ${CMAKE_CURRENT_SOURCE_DIR}/tools/gen_measure.cc)
target_link_libraries(gen_measure PRIVATE cautery::gen)

if(CAUTERY_TESTS)
  cautery_unit_tests(gen PREFIX "gen." LIBS cautery::gen)
endif()
