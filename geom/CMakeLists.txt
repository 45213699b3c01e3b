# geom: exact geometric predicates (CGAL), and the geometric half of conformality
# (definition 2.1): non-zero volume, inner faces separating their two tets.
find_package(CGAL REQUIRED)

# CGAL stays private: the public headers only speak Point3 / MeshData, so consumers neither see
# CGAL headers nor inherit its compile flags (-frounding-math).
cautery_library(geom PUBLIC cautery::core PRIVATE CGAL::CGAL)

if(CAUTERY_TESTS)
  # Names are prefixed "geom." so that `ctest -R geom` selects them.
  cautery_unit_tests(geom PREFIX "geom." LIBS cautery::geom)
endif()
