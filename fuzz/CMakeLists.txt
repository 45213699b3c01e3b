# fuzz/: libFuzzer targets and their replay executables, simdjson-style. With CAUTERY_FUZZ
# (clang) each target is fuzz_<name>; with CAUTERY_TESTS (any compiler) each is also built as
# replay_<name>, which ctest runs on every file of corpus/<name>/ (label fuzz-replay).
set(CAUTERY_FUZZ_ENGINE "-fsanitize=fuzzer" CACHE STRING
    "Link flags that bring the fuzzing engine (OSS-Fuzz: $LIB_FUZZING_ENGINE)")
# The fuzz builds' sanitizers: address, and undefined behaviour as OSS-Fuzz and ClusterFuzzLite
# check it (their UBSan flags: `undefined` less alignment, pointer-overflow, float-cast-overflow
# and nonnull-attribute; less unsigned-integer-overflow too, which they add: cautery's unsigned
# arithmetic wraps on purpose). Those four checks cost removal_fast a seventh of its executions
# (fuzz/README.md, "Throughput of removal_fast"); the whole of `undefined` stays in the asan
# preset, whose build replays every corpus in CI (ctest -L fuzz-replay).
set(CAUTERY_FUZZ_UBSAN_CHECKS
    "array-bounds,bool,builtin,enum,float-divide-by-zero,function,integer-divide-by-zero,null,object-size,return,returns-nonnull-attribute,shift,signed-integer-overflow,unreachable,vla-bound,vptr")
set(CAUTERY_FUZZ_SANITIZERS "address,${CAUTERY_FUZZ_UBSAN_CHECKS}" CACHE STRING
    "Sanitizers for the fuzz build; empty when CMAKE_CXX_FLAGS already carry them")
option(CAUTERY_FUZZ_TETGEN "Link TetGen into the fuzz targets (off: pre-generated meshes)" ON)

set(CAUTERY_FUZZ_CORPUS ${PROJECT_SOURCE_DIR}/corpus)
if(CAUTERY_FUZZ_TETGEN AND TARGET cautery_gen)
  set(CAUTERY_FUZZ_WITH_TETGEN ON)
else()
  set(CAUTERY_FUZZ_WITH_TETGEN OFF)
endif()

if(CAUTERY_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CAUTERY_FUZZ needs clang (libFuzzer); use the 'fuzz' preset")
  endif()
  set(fuzz_instrument -fsanitize=fuzzer-no-link -fno-omit-frame-pointer -g)
  # The standard library's out-of-line template code gets no coverage instrumentation
  # (coverage_ignorelist.txt: by mangled name; fuzz/README.md, "Throughput of removal_fast"). Its
  # digest is on the command line so that an edit of the list rebuilds, also through ccache
  # (which hashes the command line, not the files a flag names).
  set(fuzz_ignorelist ${CMAKE_CURRENT_SOURCE_DIR}/coverage_ignorelist.txt)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${fuzz_ignorelist})
  file(MD5 ${fuzz_ignorelist} fuzz_ignorelist_md5)
  list(APPEND fuzz_instrument -fsanitize-coverage-ignorelist=${fuzz_ignorelist}
       -DCAUTERY_COVERAGE_IGNORELIST_MD5=${fuzz_ignorelist_md5})
  # The judge (the harness, the mesh table, the readers' checks, the mutator): sanitizers, no
  # coverage instrumentation (see cautery_fuzz_support below).
  set(fuzz_judge -fno-omit-frame-pointer -g)
  set(fuzz_link ${CAUTERY_FUZZ_ENGINE})
  set(fuzz_tool_link "")  # tools have their own main(): sanitizer runtimes only
  set(fuzz_inline "")
  if(CAUTERY_FUZZ_SANITIZERS)
    list(APPEND fuzz_instrument -fsanitize=${CAUTERY_FUZZ_SANITIZERS} -fno-sanitize-recover=all)
    list(APPEND fuzz_judge -fsanitize=${CAUTERY_FUZZ_SANITIZERS} -fno-sanitize-recover=all)
    # UBSan's checks make core's one-line accessors cost more than clang's inline threshold of
    # 225 (-Rpass-missed=inline: TetMesh::vertex, alive, raw_neighbor 235, neighbor 490), so
    # under the sanitizers they stayed out of line, every call a call: a fifth of removal_fast's
    # ASan + UBSan time. core/ and the harness, where the removal targets spend their time, are
    # compiled with a threshold that inlines them again, checks and all.
    set(fuzz_inline "SHELL:-mllvm -inline-threshold=500")
    list(APPEND fuzz_judge ${fuzz_inline})
    list(APPEND fuzz_link -fsanitize=${CAUTERY_FUZZ_SANITIZERS})
    list(APPEND fuzz_tool_link -fsanitize=${CAUTERY_FUZZ_SANITIZERS})
  endif()
  # Coverage feedback needs the code under test instrumented too, not only the targets.
  foreach(lib cautery_core cautery_io cautery_gen cautery_geom)
    if(TARGET ${lib})
      target_compile_options(${lib} PRIVATE ${fuzz_instrument})
    endif()
  endforeach()
  target_compile_options(cautery_core PRIVATE ${fuzz_inline})
  # Comparison tracing pays off in parsers (io/) but costs a third of the removal targets' time
  # in core's tight loops over ids; core keeps edge coverage only. geom/ too: the sanitizers
  # keep core's small inline functions (TetMesh::vertex, alive, neighbor, std::find) out of
  # line, every object that uses one has a copy, and the linker takes the first it meets,
  # geom's (near_tip.cc, linked before core): traced, those copies were 5% of removal_fast.
  foreach(lib cautery_core cautery_geom)
    if(TARGET ${lib})
      target_compile_options(${lib} PRIVATE -fno-sanitize-coverage=trace-cmp)
    endif()
  endforeach()
endif()

# What the targets share: the mesh table and the removal harness (core, io, geom for the near-tip
# query; TetGen optional).
add_library(cautery_fuzz_support STATIC fuzz_meshes.cc removal_harness.cc removal_input.cc
  removal_mutator.cc reader_checks.cc)
target_link_libraries(cautery_fuzz_support PUBLIC cautery::core cautery::io cautery::geom)
target_compile_definitions(cautery_fuzz_support PRIVATE
  CAUTERY_FUZZ_CORPUS_MESH_DIR="${CAUTERY_FUZZ_CORPUS}/meshes"
  CAUTERY_DATA_DIR="${CAUTERY_DATA_DIR}")
if(CAUTERY_FUZZ_WITH_TETGEN)
  target_link_libraries(cautery_fuzz_support PUBLIC cautery::gen)
  target_compile_definitions(cautery_fuzz_support PRIVATE CAUTERY_FUZZ_HAVE_TETGEN)
endif()
if(CAUTERY_FUZZ)
  # The harness is the judge, not the code under test: its edges are no coverage feedback (its
  # loops over every tet, k-th alive and alive flags, gave features that only say how far into
  # the mesh an input's k reached, and every feature costs libFuzzer's entropic bookkeeping on
  # every execution), so it is compiled with the sanitizers and without coverage
  # instrumentation. (Its traced comparisons were a tenth of removal_sequence's time once.)
  # fuzz/README.md, "Throughput of removal_fast".
  target_compile_options(cautery_fuzz_support PRIVATE ${fuzz_judge})
endif()

if(CAUTERY_TESTS AND NOT CAUTERY_FUZZ)
  # The replays' main(), compiled once for all of them.
  add_library(cautery_fuzz_replay_main OBJECT replay_main.cc)
  target_compile_features(cautery_fuzz_replay_main PRIVATE cxx_std_20)
endif()
set(CAUTERY_FUZZ_TARGETS "")
# MUTATOR: the target links the structure-aware mutator's libFuzzer hooks (its libFuzzer build).
function(cautery_fuzz_target name)
  cmake_parse_arguments(F "MUTATOR" "" "LIBS" ${ARGN})
  if(CAUTERY_FUZZ)
    add_executable(fuzz_${name} ${name}.cc)
    if(F_MUTATOR)
      target_sources(fuzz_${name} PRIVATE removal_mutator_hooks.cc)
    endif()
    target_link_libraries(fuzz_${name} PRIVATE cautery_fuzz_support ${F_LIBS})
    target_compile_options(fuzz_${name} PRIVATE ${fuzz_instrument})
    target_link_options(fuzz_${name} PRIVATE ${fuzz_link})
  elseif(CAUTERY_TESTS)
    add_executable(replay_${name} ${name}.cc)
    target_link_libraries(replay_${name} PRIVATE cautery_fuzz_replay_main cautery_fuzz_support
                                                 ${F_LIBS})
    target_compile_definitions(replay_${name} PRIVATE CAUTERY_FUZZ_REPLAY)
    add_test(NAME fuzz_replay.${name} COMMAND replay_${name} ${CAUTERY_FUZZ_CORPUS}/${name})
    set_tests_properties(fuzz_replay.${name} PROPERTIES LABELS fuzz-replay TIMEOUT 900)
  endif()
  set(CAUTERY_FUZZ_TARGETS ${CAUTERY_FUZZ_TARGETS} ${name} PARENT_SCOPE)
endfunction()

cautery_fuzz_target(removal_fast MUTATOR)
cautery_fuzz_target(removal_sequence MUTATOR)
cautery_fuzz_target(differential_solver)
cautery_fuzz_target(read_gmsh)
cautery_fuzz_target(read_vtk)
cautery_fuzz_target(read_vtu)
cautery_fuzz_target(read_tetgen)
cautery_fuzz_target(read_medit)
if(CAUTERY_FUZZ_WITH_TETGEN AND TARGET cautery_geom)
  cautery_fuzz_target(tetgen_input LIBS cautery::gen cautery::geom)
endif()

if(CAUTERY_FUZZ_WITH_TETGEN AND CAUTERY_TESTS AND NOT CAUTERY_FUZZ)
  # The same removal corpus on the pre-generated meshes (the path OSS-Fuzz takes).
  add_test(NAME fuzz_replay.removal_sequence.pregenerated
           COMMAND replay_removal_sequence ${CAUTERY_FUZZ_CORPUS}/removal_sequence)
  set_tests_properties(fuzz_replay.removal_sequence.pregenerated PROPERTIES
    LABELS fuzz-replay TIMEOUT 900 ENVIRONMENT "CAUTERY_FUZZ_MESHES=files")
  add_test(NAME fuzz_replay.removal_fast.pregenerated
           COMMAND replay_removal_fast ${CAUTERY_FUZZ_CORPUS}/removal_fast)
  set_tests_properties(fuzz_replay.removal_fast.pregenerated PROPERTIES
    LABELS fuzz-replay TIMEOUT 900 ENVIRONMENT "CAUTERY_FUZZ_MESHES=files")
endif()

# The replays are the longest tests (about their seconds under ASan below, on the CI machine):
# on a fresh build ctest has no timings yet and starts the costliest first by COST, so that no
# long replay is left running alone at the end of a -j2 run.
if(CAUTERY_TESTS AND NOT CAUTERY_FUZZ)
  foreach(cost_pair tetgen_input:110 removal_sequence:58 differential_solver:45
                    removal_sequence.pregenerated:18 removal_fast:11 removal_fast.pregenerated:7)
    string(REPLACE ":" ";" cost_pair ${cost_pair})
    list(GET cost_pair 0 test_name)
    list(GET cost_pair 1 test_cost)
    if(TEST fuzz_replay.${test_name})
      set_tests_properties(fuzz_replay.${test_name} PROPERTIES COST ${test_cost})
    endif()
  endforeach()
endif()

if(CAUTERY_TESTS AND NOT CAUTERY_FUZZ)
  # The removal input format and the structure-aware mutator, on the corpora.
  add_executable(fuzz_tests removal_input_test.cc)
  target_link_libraries(fuzz_tests PRIVATE cautery_fuzz_support GTest::gtest_main)
  target_compile_definitions(fuzz_tests PRIVATE CAUTERY_FUZZ_CORPUS="${CAUTERY_FUZZ_CORPUS}")
  cautery_gtests(fuzz_tests PREFIX "fuzz." LABEL unit)

  # The checks can fail: with the solver bypassed (raw removal of each target) the harness
  # must report a broken manifold.
  add_test(NAME fuzz_replay.removal_sequence.sabotage_is_caught
           COMMAND replay_removal_sequence ${CAUTERY_FUZZ_CORPUS}/removal_sequence/seed-grid-sabotage.bin)
  set_tests_properties(fuzz_replay.removal_sequence.sabotage_is_caught PROPERTIES
    LABELS fuzz-replay
    ENVIRONMENT "CAUTERY_FUZZ_SABOTAGE=raw-remove;CAUTERY_FUZZ_EXIT_ON_FAILURE=1"
    PASS_REGULAR_EXPRESSION "invariant broken: manifold \\(independent validator")
endif()

if(CAUTERY_FUZZ_WITH_TETGEN)
  # Writes corpus/meshes/ (the TetGen families, for builds without TetGen).
  add_executable(fuzz_pregenerate_meshes tools/pregenerate_meshes.cc)
  target_link_libraries(fuzz_pregenerate_meshes PRIVATE cautery_fuzz_support)
  target_compile_definitions(fuzz_pregenerate_meshes PRIVATE CAUTERY_FUZZ_HAVE_TETGEN)
  if(CAUTERY_FUZZ)
    target_compile_options(fuzz_pregenerate_meshes PRIVATE ${fuzz_instrument})
  endif()
endif()

# Writes the reader seed corpora (real files, conversions, corrupted variants).
add_executable(fuzz_make_reader_seeds tools/make_reader_seeds.cc)
target_link_libraries(fuzz_make_reader_seeds PRIVATE cautery::io)
if(CAUTERY_FUZZ)
  target_compile_options(fuzz_make_reader_seeds PRIVATE ${fuzz_instrument})
endif()

if(CAUTERY_FUZZ AND fuzz_tool_link)
  # The libraries are instrumented, so every executable of the tree that is not a fuzz target
  # (the cautery command, gen_measure, the tools above, ...) needs the sanitizer runtimes too, or
  # `cmake --build --preset fuzz` fails to link it. The fuzz targets have them in ${fuzz_link}.
  string(REPLACE ";" "|" fuzz_target_regex "${CAUTERY_FUZZ_TARGETS}")
  get_property(tree_dirs DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTY SUBDIRECTORIES)
  list(APPEND tree_dirs ${CMAKE_CURRENT_SOURCE_DIR})  # this directory is not listed until it is done
  list(REMOVE_DUPLICATES tree_dirs)
  foreach(dir ${tree_dirs})
    get_property(dir_targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(t ${dir_targets})
      get_target_property(t_type ${t} TYPE)
      if(t_type STREQUAL "EXECUTABLE" AND NOT t MATCHES "^fuzz_(${fuzz_target_regex})$")
        target_link_options(${t} PRIVATE ${fuzz_tool_link})
      endif()
    endforeach()
  endforeach()
endif()

add_custom_target(cautery_fuzz_all)
foreach(name ${CAUTERY_FUZZ_TARGETS})
  if(CAUTERY_FUZZ)
    add_dependencies(cautery_fuzz_all fuzz_${name})
  elseif(CAUTERY_TESTS)
    add_dependencies(cautery_fuzz_all replay_${name})
  endif()
endforeach()
