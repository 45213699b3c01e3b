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
#include "core/solver_options.h"
#include "core/tet_mesh.h"

namespace cautery {

//! \brief The options of full mode's exact search (bound, node limit and restriction taken
//! from `options`): what solve() runs when the heuristics find nothing.
[[nodiscard]] ExactOptions fallback_exact_options(const SolverOptions& options);

//! \brief The exact search solve() runs after these heuristics: fallback_exact_options(), and
//! for a resolved plan a bound below its size (only a smaller set can replace it).
[[nodiscard]] ExactOptions exact_options_for(const Plan& heuristic_plan,
                                             const SolverOptions& options);

//! \brief The cheap part of a solve: classification (3.4.1), the single-tet case (3.3.1) and the
//! paper's remedies (3.4.2, 3.4.3; in full mode also each element of a several-singularities
//! target), at most options.max_set_tests set tests and options.max_work units of work
//! (core/work_units.h). Never runs the exact search. The plan carries the work done
//! (`candidates_tested`, `work`) and whether a cap cut it short (`cut_short`).
//! \pre mesh is manifold and mesh.alive(target).
[[nodiscard]] Plan solve_heuristics(const TetMesh& mesh, TetId target,
                                    const SolverOptions& options = kDefaultSolverOptions);

//! \brief Would solve() ask the exact search after these heuristics? Full mode only, with
//! options.exact_bound > 0, for a singular target the heuristics left unresolved, or resolved
//! with more than options.exact_above tets (when exact_above > 0).
[[nodiscard]] bool exact_search_wanted(const Plan& heuristic_plan, const SolverOptions& options);

//! \brief Folds an exact search's result into a heuristic plan: its nodes are added to the
//! plan's work (`candidates_tested`, `exact_nodes`, and `work` at kExactNodeWork a node), and a
//! found set replaces the plan when the plan is unresolved or larger.
void adopt_exact(Plan& plan, const ExactResult& exact);

//! \brief solve_heuristics(), then, when exact_search_wanted(), solve_exact() with
//! exact_options_for() and adopt_exact(): the whole solve in one call.
//! \pre mesh is manifold and mesh.alive(target).
[[nodiscard]] Plan solve(const TetMesh& mesh, TetId target,
                         const SolverOptions& options = kDefaultSolverOptions);

}  // namespace cautery
