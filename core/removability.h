// Section 3.3.1 of the paper: may a single tet be removed without making the mesh non-manifold?
// The test reads the tet's faces and the surface counters of its corners. Its case analysis is
// also what 3.4.1 classifies by (classification.h reads it, never recounts). The set test of
// 3.3.2 is in set_removability.h, included here for the callers that use both.
// \pre the mesh is manifold before the (hypothetical) removal.
#pragma once

#include <array>

#include "core/set_removability.h"
#include "core/tet_mesh.h"

namespace cautery {

//! The 3.3.1 case analysis of one tet: its faces on the surface and the verdict they lead to.
struct SingleTetCase {
    int surface_faces = 0;  //!< faces of the tet on the surface, 0..4
    //! The first `surface_faces` entries: the local indices of those faces, increasing (face f
    //! is opposite corner f).
    std::array<int, 4> faces{};
    bool removable = false;
};

//! \brief 3.3.1, by the number of faces of t on the surface. 0 faces: removable iff no vertex of
//! t is on the surface; 1 face: iff the vertex opposite it is not on the surface; 2 faces: iff
//! the edge opposite both is not on the surface; 3 or 4 faces: always. \pre alive(t).
[[nodiscard]] SingleTetCase test_single_tet(const TetMesh& mesh, TetId t);

//! \brief 3.3.1's verdict alone: test_single_tet(mesh, t).removable. \pre alive(t).
[[nodiscard]] bool is_removable(const TetMesh& mesh, TetId t);

}  // namespace cautery
