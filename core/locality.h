// Section 3.4's second criterion: every tet of the removable set contains (is adjacent to) one
// of the four vertices of the target, so the cut stays around the target.
#pragma once

#include <span>

#include "core/tet_mesh.h"
#include "core/tet_set.h"

namespace cautery {

//! True when every tet of `tets` contains a vertex of the target (locality holds tet by tet, so
//! a union of local sets is local).
[[nodiscard]] inline bool is_local(const TetMesh& mesh, TetId target, std::span<const TetId> tets) {
    const auto tv = mesh.vertices(target);
    for (TetId t : tets) {
        bool touches = false;
        for (VertexId v : tv) touches = touches || mesh.contains(t, v);
        if (!touches) return false;
    }
    return true;
}

//! True when every tet of s contains a vertex of the target.
[[nodiscard]] inline bool is_local(const TetMesh& mesh, TetId target, const TetSet& s) {
    return is_local(mesh, target, std::span<const TetId>(s.begin(), s.end()));
}

}  // namespace cautery
