// Section 3.4: given a target tet, find a small set containing it whose removal keeps the
// mesh manifold. Returns a Plan; nothing is changed until apply_plan().
#pragma once

#include <cstddef>

#include "core/exact_solver.h"
#include "core/plan.h"
#include "core/tet_mesh.h"

namespace cautery {

//! The paper's first criterion is minimum cardinality; minimum volume is its stated option.
enum class Criterion { cardinality, volume };

//! `paper`: the algorithm as published (3.4.2 for a single singular vertex, 3.4.3 for a single
//! singular edge, anything else unresolved). `full`: also the 0-surface-face cases with several
//! singularities, and the exact solver as a fallback when the heuristics find nothing.
enum class SolverMode { paper, full };

struct SolverOptions {
    SolverMode mode = SolverMode::full;
    Criterion criterion = Criterion::cardinality;
    int max_path_depth = 10;                  //!< 3.4.2: BFS depth limit, in tets
    bool restrict_to_target_vertices = true;  //!< 3.4: every planned tet contains a vertex of T
    bool extended_paths = true;               //!< 3.4.2: the extended-path heuristic
    int exact_bound = 6;                      //!< exact solver: largest set size searched
    //! Exact fallback: search nodes before giving up. Every success seen on carved grids took
    //! <= 4334 nodes, while a fruitless search runs to the limit, so a failure costs ~the limit
    //! (about 1 us a node): 5000 keeps the haptic step bounded.
    std::size_t exact_node_limit = 5000;
};

//! \brief The options of full mode's exact fallback (bound, node limit and restriction taken
//! from `options`): what solve() runs when the heuristics find nothing.
[[nodiscard]] ExactOptions fallback_exact_options(const SolverOptions& options);

//! \pre mesh is manifold and mesh.alive(target).
[[nodiscard]] Plan solve(const TetMesh& mesh, TetId target, const SolverOptions& options = {});

}  // namespace cautery
