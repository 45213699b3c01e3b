# io: mesh file readers and writers (Gmsh, VTK legacy, VTK XML .vtu, TetGen, MEDIT), and the
# atomic file writes everybody uses. The standard library and zlib (Debian zlib1g-dev, for
# vtkZLibDataCompressor); every reader works on an in-memory buffer so fuzzers can drive it.
find_package(ZLIB REQUIRED)
file(GLOB CAUTERY_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER CAUTERY_IO_SOURCES EXCLUDE REGEX "_test\\.cc$")
add_library(cautery_io ${CAUTERY_IO_SOURCES})
add_library(cautery::io ALIAS cautery_io)
target_link_libraries(cautery_io PUBLIC cautery::core PRIVATE ZLIB::ZLIB)
target_include_directories(cautery_io PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include>)
target_compile_features(cautery_io PUBLIC cxx_std_20)
set_target_properties(cautery_io PROPERTIES EXPORT_NAME io POSITION_INDEPENDENT_CODE ON)

# Installed with core/ by cmake/package.cmake (headers as <cautery/io/x.h>).

if(CAUTERY_TESTS)
  file(GLOB CAUTERY_IO_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
  if(CAUTERY_IO_TESTS)
    add_executable(io_tests ${CAUTERY_IO_TESTS})
    target_link_libraries(io_tests PRIVATE cautery::io GTest::gtest_main)
    target_compile_definitions(io_tests PRIVATE CAUTERY_DATA_DIR="${CAUTERY_DATA_DIR}")
    # The "io." prefix lets `ctest -R io` pick every io test.
    gtest_discover_tests(io_tests TEST_PREFIX "io." PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
  endif()
  # Round trips with meshio, Gmsh and VTK where Debian's packages are installed (python3-meshio,
  # gmsh, python3-vtk9); Debian's python sees them, not a pyenv one. Skipped (77) without them.
  add_executable(io_mesh_file_tool tools/mesh_file_tool.cc)
  target_link_libraries(io_mesh_file_tool PRIVATE cautery::io)
  if(EXISTS /usr/bin/python3)
    add_test(NAME io.real_clients
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/clients/real_clients.py
                     $<TARGET_FILE:io_mesh_file_tool> ${CAUTERY_DATA_DIR})
    set_tests_properties(io.real_clients PROPERTIES LABELS "unit;clients" SKIP_RETURN_CODE 77
                                                    TIMEOUT 600)
  endif()
endif()
