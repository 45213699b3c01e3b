// Section 3.4: given a target tet, find a small set containing it whose removal keeps the
// mesh manifold. Returns a Plan; nothing is changed until apply_plan().
//
// A real-time caller splits a solve in two: solve_heuristics() (3.3.1 and the paper's
// heuristics, with a counted cap on set tests) inside its step, then, when
// exact_search_wanted() says so, an ExactSearch (exact_solver.h) advanced by a node quota per
// step, adopt_exact() to fold its result into the plan, and revalidate_plan() (plan.h) on the
// current mesh before apply_plan(). solve() is the same sequence run to the end at once.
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
    //! The heuristics (3.4.2, 3.4.3): at most this many 3.3.2 set tests per solve, 0 for no cap.
    //! Counted work, never the clock. When the cap stops them, Plan::cut_short says so.
    std::size_t max_set_tests = 0;
};

//! \brief The options of full mode's exact fallback (bound, node limit and restriction taken
//! from `options`): what solve() runs when the heuristics find nothing.
[[nodiscard]] ExactOptions fallback_exact_options(const SolverOptions& options);

//! \brief The cheap part of a solve: classification (3.4.1), the single-tet case (3.3.1) and the
//! paper's remedies (3.4.2, 3.4.3; in full mode also each element of a several-singularities
//! target), at most options.max_set_tests set tests. Never runs the exact search. The plan
//! carries the work done (`candidates_tested`) and whether the cap cut it short (`cut_short`).
//! \pre mesh is manifold and mesh.alive(target).
[[nodiscard]] Plan solve_heuristics(const TetMesh& mesh, TetId target,
                                    const SolverOptions& options = {});

//! \brief Would solve() ask the exact search after these heuristics? Full mode only, with
//! options.exact_bound > 0, for a singular target the heuristics left unresolved.
[[nodiscard]] bool exact_search_wanted(const Plan& heuristic_plan, const SolverOptions& options);

//! \brief Folds an exact search's result into a heuristic plan: its nodes are added to the
//! plan's work, and a found set replaces the plan when the plan is unresolved or larger.
void adopt_exact(Plan& plan, const ExactResult& exact);

//! \brief solve_heuristics(), then, when exact_search_wanted(), solve_exact() with
//! fallback_exact_options() and adopt_exact(): the whole solve in one call.
//! \pre mesh is manifold and mesh.alive(target).
[[nodiscard]] Plan solve(const TetMesh& mesh, TetId target, const SolverOptions& options = {});

}  // namespace cautery
