// Section 3.4.3: an edge singularity. The target sits inside the fan of tets around a surface
// edge; removing it alone would split the fan. Try the smaller side of the fan (target
// included), the other side, then the whole fan.
#pragma once

#include "core/candidate_sink.h"
#include "core/solver_options.h"
#include "core/tet_mesh.h"

namespace cautery {

//! \brief Offers to `sink` the side of e's fan that options.criterion prefers (fewer tets, or
//! less volume; the left one on a tie), each side being the target and the tets met walking
//! around e from it to the surface; if the sink refuses it, the other side; if refused too, the
//! whole fan. Reads options.criterion only.
//! \pre e is an edge of target and the target is not at either end of e's fan.
void solve_edge_singularity(const TetMesh& mesh, TetId target, Edge e, const SolverOptions& options,
                            CandidateSink& sink);

}  // namespace cautery
