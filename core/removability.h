// Section 3.3.1 of the paper: may a single tet be removed without making the mesh non-manifold?
// The test reads the tet's faces and the surface counters of its corners. The set test of
// 3.3.2 is in set_removability.h, included here for the callers that use both.
// \pre the mesh is manifold before the (hypothetical) removal.
#pragma once

#include "core/set_removability.h"
#include "core/tet_mesh.h"

namespace cautery {

//! \brief 3.3.1: the single-tetrahedron test, by the number of faces of t on the surface.
//! 0 faces: removable iff no vertex of t is on the surface; 1 face: iff the vertex opposite it
//! is not on the surface; 2 faces: iff the edge opposite both is not on the surface; 3 or 4
//! faces: always. \pre alive(t).
[[nodiscard]] bool is_removable(const TetMesh& mesh, TetId t);

}  // namespace cautery
