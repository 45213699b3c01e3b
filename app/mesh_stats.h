// What `cautery info` reports about a mesh: counts, surface size, face-connected components,
// regions and bounding box. Computed from the raw arrays alone (faces matched by core's
// grouped_faces), so it also describes meshes that are not manifold or not conformal (where
// TetMesh::build would refuse).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>

#include "core/geometry.h"
#include "core/mesh_data.h"

namespace cautery::app {

struct RegionCount {
    std::size_t tets = 0;   //!< every tet with this label
    std::size_t alive = 0;  //!< of which alive
};

struct MeshStats {
    std::size_t points = 0;            //!< every vertex of the file
    std::size_t tets = 0;              //!< every tet of the file, removed ones included
    std::size_t alive_tets = 0;        //!< removed_at < 0 (all when there is no removed_at)
    std::size_t removed_tets = 0;      //!< removed_at >= 0
    std::size_t bad_tets = 0;          //!< alive tets with a vertex index out of range or repeated
                                       //!< (ignored below)
    std::size_t used_vertices = 0;     //!< vertices of some alive tet
    std::size_t surface_faces = 0;     //!< faces of exactly one alive tet
    std::size_t surface_vertices = 0;  //!< vertices of some surface face
    std::size_t overfull_faces = 0;    //!< faces of more than two alive tets (not conformal)
    std::size_t components = 0;        //!< alive tets connected through shared faces
    //! Tets per region label (empty when the file has no labels; 0 is unlabelled).
    std::map<std::int32_t, RegionCount> regions;
    bool has_points = false;  //!< false: the bounding box is meaningless
    Point3 lo, hi;            //!< bounding box of the used vertices
};

//! \brief Linear in the size of the mesh.
[[nodiscard]] MeshStats compute_stats(const MeshData& data);

}  // namespace cautery::app
