// What every mesh reader returns: the mesh, how many non-tetrahedral elements were skipped, how
// many higher-order tets were read by their corners, and which format (and variant) it was.
#pragma once

#include <cstddef>
#include <string>

#include "core/mesh_data.h"

namespace cautery {

//! \brief The result of reading a mesh file.
struct ReadResult {
    MeshData mesh;  //!< all vertices of the file, its tetrahedra, removed_at, labels, entities
    std::size_t skipped_elements = 0;  //!< elements that are not tetrahedra (lines, triangles...)
    //! Higher-order tetrahedra (10-node and up) among mesh.tets, read by their 4 corners; their
    //! other nodes stay in mesh.points, used by no tet. A caller decides whether to accept them.
    std::size_t higher_order_tets = 0;
    //! "gmsh-legacy", "gmsh-2.2", "gmsh-2.2-binary", "gmsh-4.1", "gmsh-4.1-binary",
    //! "vtk-ascii", "vtk-binary", "vtu-ascii", "vtu-binary", "vtu-zlib", "tetgen" or "medit".
    std::string format;
};

}  // namespace cautery
