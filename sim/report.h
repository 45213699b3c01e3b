// The paper's four result tables (section 4) computed from a run's counted operations, printed
// for people and written as JSON. Definitions (an operation is a target tet handed to the
// solver, counted once however often it is met; a target solved on a retry counts as solved,
// as classified then; see Operation):
//  - importance: fractions of the operations whose target was removable on its own (3.3.1),
//    had a vertex problem (one surface face, 3.4.1), an edge problem (two surface faces), or
//    another problem (no surface face yet touching the surface; not in the paper, so counted
//    apart to keep the paper's tables comparable). They sum to 1.
//  - vertex / edge: fractions of the vertex (edge) problems solved by each strategy or left
//    unresolved ("exact": the full solver's exhaustive fallback, beyond the paper); mean
//    cardinality over the solved ones.
//  - global: unsolved fraction and mean cardinality over all operations (removable ones count
//    1), then over the problems only (vertex + edge + other).
// A fraction whose denominator is zero, or a mean over nothing, is null in JSON and "-" on the
// terminal.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <ostream>
#include <span>
#include <string>

#include "sim/paper_results.h"
#include "sim/simulator.h"

namespace cautery::sim {

using Fraction = std::optional<double>;  //!< in [0, 1]; nullopt when undefined

struct Report {
    std::string name;    //!< mesh name
    std::string solver;  //!< "full" or "paper"
    std::size_t operations = 0;
    struct {
        Fraction removable, vertex_problems, edge_problems, other_problems;
    } importance;
    struct {
        std::size_t count = 0;
        Fraction simple_path, extended_path, exact, unresolved;
        std::optional<double> mean_cardinality;
    } vertex;
    struct {
        std::size_t count = 0;
        Fraction half_adjacency, whole_adjacency, exact, unresolved;
        std::optional<double> mean_cardinality;
    } edge;
    struct {
        std::size_t count = 0;
        Fraction resolved, unresolved;
        std::optional<double> mean_cardinality;
    } other;
    struct {
        Fraction unsolved;
        std::optional<double> mean_cardinality;
        Fraction problems_unsolved;
        std::optional<double> problems_mean_cardinality;
    } global;
    struct Tail {
        std::optional<double> p50, p99, p999, max;
    };
    Tail step_time_us;              //!< wall time, every step
    Tail unpreempted_step_time_us;  //!< wall time, the steps the machine did not preempt
    std::size_t steps_preempted = 0;
    std::size_t steps_over_budget = 0;   //!< steps whose counted work exceeded the budget
    std::size_t step_budget_units = 0;   //!< the budget, in work units (0: none)
    std::size_t search_quota_units = 0;  //!< the exact searches' share of it, in work units
    std::size_t deferred = 0;            //!< attempts finished on a later step than their first
    std::size_t taken = 0;               //!< deferred targets another target's plan removed
    std::size_t cut_short = 0;           //!< heuristics a whole budget cut short
    std::optional<bool> manifold_after_every_step;
    // Context, printed but not part of the paper's tables.
    std::size_t steps = 0, removed_tets = 0, first_unresolved = 0, retries = 0,
                retries_resolved = 0;
    double max_force = 0;
};

//! \brief The tables of one run.
[[nodiscard]] Report make_report(const RunLog& log, const std::string& name,
                                 const std::string& solver);

//! \brief The JSON object of one report: `operations`, `importance`, `vertex`, `edge`, `other`,
//! `global`, `step_time_us` (p50, p99, p999, max), `unpreempted_step_time_us` (the same over
//! the steps the machine did not preempt), `steps_preempted`, `steps_over_budget`,
//! `step_budget_units`, `deferred`, `taken`, `manifold_after_every_step`; with `name` and
//! `solver` first when
//! `with_name`. Indented with 2 spaces.
[[nodiscard]] std::string report_json(const Report& report, bool with_name = false);
//! \brief {"meshes": [report_json(r, true)...]}.
[[nodiscard]] std::string reports_json(std::span<const Report> reports);

//! \brief The four tables of one run, and the run's context, as terminal text.
void print_report(std::ostream& out, const Report& report);
//! \brief Our tables beside the paper's: for each of the paper's meshes, the paper's row and
//! ours for each solver. `ours[i]` holds the reports of paper mesh i (any number of solvers).
void print_paper_comparison(std::ostream& out, std::span<const std::vector<Report>> ours);
//! \brief The definitions above, for people (printed under the tables).
void print_definitions(std::ostream& out);

}  // namespace cautery::sim
