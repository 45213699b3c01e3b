// What every mesh reader returns: the mesh, how many non-tetrahedral elements were skipped,
// and which format (and variant) the file was in.
#pragma once

#include <cstddef>
#include <string>

#include "core/mesh_data.h"

namespace cautery {

//! \brief The result of reading a mesh file.
struct ReadResult {
    MeshData mesh;                     //!< all vertices of the file, its tetrahedra, removed_at
    std::size_t skipped_elements = 0;  //!< elements that are not tetrahedra (lines, triangles...)
    //! "gmsh-legacy", "gmsh-2.2", "gmsh-4.1", "vtk-ascii", "vtk-binary", "vtu-ascii",
    //! "vtu-binary", "tetgen" or "medit".
    std::string format;
};

}  // namespace cautery
