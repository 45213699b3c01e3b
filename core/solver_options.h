// The solver's options (3.4): the criterion, the paper's limits, the locality criterion and the
// exact search's budget. Below the remedies (3.4.2, 3.4.3), which read their part of it.
#pragma once

#include <cstddef>

namespace cautery {

//! The paper's first criterion is minimum cardinality; minimum volume is its stated option.
enum class Criterion { cardinality, volume };

//! `paper`: the algorithm as published (3.4.2 for a single singular vertex, 3.4.3 for a single
//! singular edge, anything else unresolved). `full`: also the 0-surface-face cases with several
//! singularities, and the exact solver when the heuristics find nothing or a large set.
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
    //! Full mode: the exact search also runs when the heuristics' plan has more than this many
    //! tets, for a smaller set only (bound min(exact_bound, plan size - 1), the same node limit);
    //! 0: only when the heuristics find nothing.
    std::size_t exact_above = 3;
    //! The heuristics (3.4.2, 3.4.3): at most this many 3.3.2 set tests per solve, 0 for no cap.
    //! Counted work, never the clock. When the cap stops them, Plan::cut_short says so.
    std::size_t max_set_tests = 0;
    //! The heuristics: at most this much work (core/work_units.h: a set test of n tets costs
    //! n + 2 units, 3.4.2's walk a unit per 24 tets), 0 for no cap. A set test or a stretch of
    //! the walk that would go past it is not done: the heuristics stop there (Plan::cut_short).
    //! With max_set_tests, whichever binds first.
    std::size_t max_work = 0;
    //! The heuristics: candidate sets of more tets than this are not tested (not a cut: the
    //! search goes on), 0 for no limit. A budgeted caller uses it to find only plans it can
    //! apply within its budget.
    std::size_t max_plan_tets = 0;
};

//! The default options, one object: the solve functions' default argument (`= {}` built a
//! temporary at every call, ten stores a removable solve).
inline constexpr SolverOptions kDefaultSolverOptions{};

}  // namespace cautery
