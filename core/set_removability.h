// Section 3.3.2 of the paper: may a set of tets be removed at once without making the mesh
// non-manifold? Stage 2 tests every edge of the set (its remaining fan stays connected), stage 3
// every vertex of the set (its surface triangles after the removal form at most one cycle).
// The cost follows what the set touches: an edge is judged by the faces of the set's tets at it
// and, where they do not tell, by walking the part of its fan that stays through neighbor(); a
// vertex through the faces between the set and the rest and, when it was on the surface, the
// surface edges at it that those fans end in. No allocation once the per-thread buffers have
// grown.
// \pre the mesh is manifold before the (hypothetical) removal.
#pragma once

#include <span>
#include <vector>

#include "core/tet_mesh.h"

namespace cautery {

//! \brief What the set test found wrong: the vertices whose link would not be a disk or a
//! sphere, and the edges whose fan of tets would fall apart. Both sorted.
struct SetTestResult {
    bool removable = true;
    std::vector<VertexId> bad_vertices;
    std::vector<Edge> bad_edges;
};

//! \brief 3.3.2: would removing every tet of `set` keep the mesh manifold? Checks every edge of
//! the set (its remaining fan is connected) and every vertex of the set (its new surface
//! triangles form at most one edge-connected cycle). Stops at the first failure.
//! \pre tets alive and distinct; the mesh is manifold.
[[nodiscard]] bool is_removable_set(const TetMesh& mesh, std::span<const TetId> set);

//! \brief Where a set test said no first: an edge of the set whose fan of tets that stay would
//! fall into two runs or more (stage 2), else a vertex whose surface triangles after the removal
//! would not form one piece (stage 3). Invalid ids where it did not (what core/split_fans.h and
//! core/cut_links.h keep).
struct SetTestFailure {
    Edge edge;
    VertexId vertex;
};

//! \brief As is_removable_set, naming in `failure` where the answer was no.
[[nodiscard]] bool is_removable_set(const TetMesh& mesh, std::span<const TetId> set,
                                    SetTestFailure& failure);

//! \brief As is_removable_set, but lists every failing vertex and edge.
[[nodiscard]] SetTestResult test_removable_set(const TetMesh& mesh, std::span<const TetId> set);

//! \brief test_removable_set() into `out`, whose lists are reused (a search that tests many sets
//! allocates nothing for them once they have grown).
void test_removable_set(const TetMesh& mesh, std::span<const TetId> set, SetTestResult& out);

}  // namespace cautery
