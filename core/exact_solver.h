// Beyond the paper: the true minimum-cardinality removable set containing a target, searched
// exhaustively (with pruning) among the tets that contain a vertex of the target.
#pragma once

#include <cstddef>
#include <vector>

#include "core/tet_mesh.h"

namespace cautery {

struct ExactOptions {
    int bound = 6;                            //!< largest set size searched
    std::size_t node_limit = 200000;          //!< search nodes before giving up
    bool restrict_to_target_vertices = true;  //!< search the stars of the target's vertices only
};

struct ExactResult {
    std::vector<TetId> tets;  //!< a minimum removable set (sorted), empty if none found
    bool found = false;
    //! True when the search finished: `found == false` then proves no set of size <= bound
    //! exists, and `found == true` proves the set is minimum.
    bool complete = false;
    std::size_t nodes = 0;
};

//! \pre mesh is manifold and mesh.alive(target).
[[nodiscard]] ExactResult solve_exact(const TetMesh& mesh, TetId target,
                                      const ExactOptions& options = {});

}  // namespace cautery
