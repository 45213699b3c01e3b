// Section 3.4.1: why a tet cannot be removed. The paper names tets with one surface face
// (vertex singularity at the opposite vertex) and two (edge singularity at the opposite edge).
// Beyond the paper, a tet with no surface face that touches the surface is classified too:
// at one vertex only it is a vertex singularity; at several it has several singularities.
#pragma once

#include <cstdint>

#include "core/fixed_list.h"
#include "core/tet_mesh.h"

namespace cautery {

enum class SingularityKind : std::uint8_t {
    none,      //!< removable on its own (3.3.1)
    vertex,    //!< one singular vertex (1 surface face, or 0 faces and one surface vertex)
    edge,      //!< one singular edge (2 surface faces)
    multiple,  //!< 0 surface faces touching the surface at several vertices or along an edge
};

[[nodiscard]] const char* to_string(SingularityKind k);

struct Classification {
    SingularityKind kind = SingularityKind::none;
    int surface_faces = 0;        //!< faces of the tet on the surface, 0..4
    VertexId vertex = kNoVertex;  //!< the singular vertex when kind == vertex
    Edge edge;                    //!< the singular edge when kind == edge
    //! For kind == multiple: the tet's vertices on the surface and its edges on the surface
    //! (held inline: a Classification, and the Plan that carries it, never allocates).
    FixedList<VertexId, 4> surface_vertices;
    FixedList<Edge, 6> surface_edges;
};

//! \pre mesh.alive(t).
[[nodiscard]] Classification classify(const TetMesh& mesh, TetId t);

}  // namespace cautery
