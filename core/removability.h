// Section 3.3 of the paper: may a tet, or a set of tets, be removed without making the mesh
// non-manifold? Both tests are local: they read only the stars of the vertices the tets touch.
// \pre the mesh is manifold before the (hypothetical) removal.
#pragma once

#include <span>
#include <vector>

#include "core/tet_mesh.h"

namespace cautery {

//! \brief 3.3.1: the single-tetrahedron test, by the number of faces of t on the surface.
//! 0 faces: removable iff no vertex of t is on the surface; 1 face: iff the vertex opposite it
//! is not on the surface; 2 faces: iff the edge opposite both is not on the surface; 3 or 4
//! faces: always. \pre alive(t).
[[nodiscard]] bool is_removable(const TetMesh& mesh, TetId t);

//! \brief What the set test found wrong: the vertices whose link would not be a disk or a
//! sphere, and the edges whose fan of tets would fall apart.
struct SetTestResult {
    bool removable = true;
    std::vector<VertexId> bad_vertices;
    std::vector<Edge> bad_edges;
};

//! \brief 3.3.2: would removing every tet of `set` keep the mesh manifold? Checks every edge of
//! the set (its remaining fan is connected) and every vertex of the set (its new surface
//! triangles form at most one edge-connected cycle). \pre tets alive and distinct.
[[nodiscard]] bool is_removable_set(const TetMesh& mesh, std::span<const TetId> set);

//! \brief As is_removable_set, but lists every failing vertex and edge.
[[nodiscard]] SetTestResult test_removable_set(const TetMesh& mesh, std::span<const TetId> set);

}  // namespace cautery
