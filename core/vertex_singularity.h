// Section 3.4.2: a vertex singularity. Removing the target would punch a hole in the link
// ("planisphere") of the singular vertex; a path of tets from the target out to the surface,
// found breadth first inside the vertex's star, turns the hole into a notch. The extended-path
// heuristic adds one component of a vertex star that the path splits in two.
#pragma once

#include "core/candidate.h"

namespace cautery {

//! \brief Offers to `best` every simple path (BFS order, depth <= options.max_path_depth) from
//! target to a tet with a surface face at v, and, for paths that fail, the extended paths.
void solve_vertex_singularity(const TetMesh& mesh, TetId target, VertexId v,
                              const SolverOptions& options, BestCandidate& best);

}  // namespace cautery
