# core: the mesh, its surface, the paper's algorithm, the independent validators.
# Standard library only.
cautery_library(core)

# Installed with io/ by cmake/package.cmake (headers as <cautery/x.h>).

if(CAUTERY_TESTS)
  cautery_unit_tests(core LIBS cautery::core)
endif()
