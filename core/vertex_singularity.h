// Section 3.4.2: a vertex singularity. Removing the target would punch a hole in the link
// ("planisphere") of the singular vertex; a path of tets from the target out to the surface,
// found breadth first inside the vertex's star, turns the hole into a notch. The extended-path
// heuristic adds one component of a vertex star that the path splits in two.
#pragma once

#include "core/candidate_sink.h"
#include "core/solver_options.h"
#include "core/tet_mesh.h"

namespace cautery {

//! \brief Offers to `sink` every simple path (BFS order, so by non-decreasing size; depth <=
//! options.max_path_depth) from target to a tet with a surface face at v, within v's star, and,
//! after each path the sink refuses and when options.extended_paths, that path extended with
//! each component of a vertex star it splits (options.restrict_to_target_vertices: only the
//! extensions that stay local). Stops when the sink is stopped() or settled_below() the next
//! path's size. Reads options.max_path_depth, extended_paths and restrict_to_target_vertices.
void solve_vertex_singularity(const TetMesh& mesh, TetId target, VertexId v,
                              const SolverOptions& options, CandidateSink& sink);

}  // namespace cautery
