# io: mesh file readers and writers (Gmsh, VTK legacy, VTK XML .vtu, TetGen, MEDIT), and the
# atomic file writes everybody uses. The standard library and zlib (Debian zlib1g-dev, for
# vtkZLibDataCompressor); every reader works on an in-memory buffer so fuzzers can drive it.
find_package(ZLIB REQUIRED)
cautery_library(io PUBLIC cautery::core PRIVATE ZLIB::ZLIB)

# Installed with core/ by cmake/package.cmake (headers as <cautery/io/x.h>).

if(CAUTERY_TESTS)
  # The "io." prefix lets `ctest -R io` pick every io test.
  cautery_unit_tests(io PREFIX "io." LIBS cautery::io)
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
