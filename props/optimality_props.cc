// Property 6: the heuristic's plan is never smaller than the exact solver's minimum (the exact
// set itself checked removable by brute force, and its minimality for sizes up to 2), and when the
// minimum is the target alone the heuristic finds exactly that. The gap is counted and printed.
#include <algorithm>
#include <string>

#include "core/exact_solver.h"
#include "core/solver.h"
#include "props/generators.h"
#include "props/judges.h"
#include "props/prop_runner.h"

namespace cautery::props {
namespace {

CAUTERY_PROP(Optimality, NeverBelowExactMinimum, 80, ()) {
    const Scenario s = *gen_scenario().as("scenario");
    Carver c = play(s);
    const ReferenceMesh& m = c.model();
    // Small enough to stay cheap when no small set exists (the search then runs to its limit).
    ExactOptions eo;
    eo.bound = 4;
    eo.node_limit = 3000;
    for (const Pick& pick : solver_targets(6)) {
        const auto chosen = c.choose(pick);
        if (!chosen) return;
        const std::uint32_t t = *chosen;
        const ExactResult exact = solve_exact(c.mesh(), TetId(t), eo);
        auto bad = [&](const std::string& why, const SolverOptions& o) {
            c.fail("tet " + std::to_string(t) + ", exact " +
                       (exact.found ? ids_text(ids_of(exact.tets)) : std::string("none")) +
                       (exact.complete ? " (complete)" : " (incomplete)") + ": " + why,
                   c.state(), t, o);
        };
        const Ids min = ids_of(exact.tets);
        if (exact.found) {
            if (std::find(min.begin(), min.end(), t) == min.end())
                bad("the exact set misses its target", {});
            for (std::uint32_t x : min)
                if (!m.touches(x, t)) bad("the exact set leaves the target's stars", {});
            if (!m.manifold_after_removing(min)) bad("the exact set is not removable", {});
        }
        if (!exact.complete) {
            count("exact search", "incomplete");
            continue;
        }
        // A complete search proves minimality; check the small cases by brute force.
        const std::size_t k = exact.found ? min.size() : static_cast<std::size_t>(eo.bound) + 1;
        if (k >= 2 && m.manifold_after_removing(Ids{t})) bad("the target could go alone", {});
        if (k >= 3) {
            for (std::uint32_t x : m.alive_tets())
                if (x != t && m.touches(x, t) &&
                    m.manifold_after_removing(Ids{std::min(t, x), std::max(t, x)}))
                    bad("{target, " + std::to_string(x) + "} is removable", {});
        }
        for (SolverMode mode : {SolverMode::paper, SolverMode::full}) {
            SolverOptions o = s.options;
            o.mode = mode;
            o.criterion = Criterion::cardinality;
            o.restrict_to_target_vertices = true;
            const Plan plan = solve(c.mesh(), TetId(t), o);
            const char* name = mode == SolverMode::paper ? "paper-mode gap to the minimum"
                                                         : "full-mode gap to the minimum";
            if (!exact.found) {
                count(name, plan.resolved() ? "minimum > bound, plan found" : "minimum > bound");
                if (plan.resolved() && plan.tets.size() <= static_cast<std::size_t>(eo.bound))
                    bad("the plan is smaller than the proven minimum", o);
                continue;
            }
            if (!plan.resolved()) {
                count(name, "unresolved (minimum " + std::to_string(k) + ")");
                // Full mode promises only what its own fallback, with its own bound and node
                // limit, finds; the reference search above may have a larger budget.
                if (mode == SolverMode::full && k <= static_cast<std::size_t>(o.exact_bound)) {
                    if (solve_exact(c.mesh(), TetId(t), fallback_exact_options(o)).found)
                        bad("full mode gave up although its exact fallback finds a set", o);
                }
                continue;
            }
            if (plan.tets.size() < k) bad("the plan is smaller than the proven minimum", o);
            if (k == 1 && (plan.tets.size() != 1 || plan.strategy != Strategy::single))
                bad("the minimum is the target alone but the plan is not", o);
            count(name, "gap " + std::to_string(plan.tets.size() - k));
        }
        if (*choice(0, 2)) c.remove(t, s.options);
    }
}

}  // namespace
}  // namespace cautery::props
