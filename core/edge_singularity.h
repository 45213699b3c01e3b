// Section 3.4.3: an edge singularity. The target sits inside the fan of tets around a surface
// edge; removing it alone would split the fan. Try the smaller side of the fan (target
// included), the other side, then the whole fan.
#pragma once

#include "core/candidate.h"

namespace cautery {

//! \pre e is an edge of target and the target is not at either end of e's fan.
void solve_edge_singularity(const TetMesh& mesh, TetId target, Edge e, const SolverOptions& options,
                            BestCandidate& best);

}  // namespace cautery
