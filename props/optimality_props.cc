// Property 6: the heuristic's plan is never smaller than the exact solver's minimum (the exact
// set itself checked removable by brute force, and its minimality for sizes up to 2), and when the
// minimum is the target alone the heuristic finds exactly that. The gap is counted and printed.
#include <algorithm>
#include <string>
#include <vector>

#include "core/exact_solver.h"
#include "core/solver.h"
#include "props/generators.h"
#include "props/judges.h"
#include "props/prop_runner.h"

namespace cautery::props {
namespace {

// The exact search of the properties below: small enough to stay cheap when no small set exists
// (the search then runs to its limit).
ExactOptions cheap_exact_options() {
    ExactOptions eo;
    eo.bound = 4;
    eo.node_limit = 3000;
    return eo;
}

CAUTERY_PROP(Optimality, NeverBelowExactMinimum, 80, ()) {
    const Scenario s = *gen_scenario().as("scenario");
    Carver c = play(s);
    const ReferenceMesh& m = c.model();
    const ExactOptions eo = cheap_exact_options();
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

// ExactSearch resumed: split into any quotas (0 included) on an unchanged mesh, each advance()
// evaluates at most its quota and the whole gives exactly solve_exact()'s result; resumed after
// another plan changed the mesh around the target, a set it finds is alive, holds the target
// and is removable by the validator, and a dead target ends it with nothing found.
CAUTERY_PROP(Exact, ResumedSearchKeepsItsContract, 60, ()) {
    const Scenario s = *gen_scenario().as("scenario");
    Carver c = play(s);
    const ReferenceMesh& m = c.model();
    const ExactOptions eo = cheap_exact_options();
    // Quotas of 0 to 5 nodes, the last at least 1 so that the search moves on (inRange would
    // give only 0 at size 0).
    auto quotas = *rc::gen::container<std::vector<int>>(8, choice(0, 6)).as("quotas");
    quotas.back() = std::max(quotas.back(), 1);
    for (const Pick& pick : solver_targets(4)) {
        const auto chosen = c.choose(pick);
        if (!chosen) return;
        const std::uint32_t t = *chosen;
        auto bad = [&](const std::string& why) {
            c.fail("tet " + std::to_string(t) + ", exact search resumed: " + why, c.state(), t,
                   s.options);
        };
        const ExactResult one = solve_exact(c.mesh(), TetId(t), eo);
        ExactSearch split(c.mesh(), TetId(t), eo);
        for (std::size_t k = 0; !split.finished(); ++k) {
            const auto q = static_cast<std::size_t>(quotas[k % quotas.size()]);
            const std::size_t before = split.nodes();
            (void)split.advance(q);
            if (split.nodes() - before > q)
                bad("advance(" + std::to_string(q) + ") evaluated " +
                    std::to_string(split.nodes() - before) + " nodes");
        }
        const ExactResult& r = split.result();
        if (r.found != one.found || r.complete != one.complete || r.nodes != one.nodes ||
            ids_of(r.tets) != ids_of(one.tets))
            bad("split into quotas: " + (r.found ? ids_text(ids_of(r.tets)) : "none") + " in " +
                std::to_string(r.nodes) + " nodes, in one run " +
                (one.found ? ids_text(ids_of(one.tets)) : "none") + " in " +
                std::to_string(one.nodes));
        // Resumed after a plan of a tet beside the target went first.
        std::vector<std::uint32_t> near;
        for (std::uint32_t x : m.alive_tets())
            if (x != t && m.touches(x, t)) near.push_back(x);
        if (near.empty()) continue;
        ExactSearch resumed(c.mesh(), TetId(t), eo);
        (void)resumed.advance(static_cast<std::size_t>(*choice(1, 30)));
        if (resumed.finished()) continue;
        c.remove(near[static_cast<std::size_t>(*choice(0, static_cast<int>(near.size())))],
                 s.options);
        resumed.run();
        const ExactResult& after = resumed.result();
        count("resumed searches", !m.alive(t)      ? "target gone"
                                  : after.found    ? "found"
                                  : after.complete ? "none (complete)"
                                                   : "none");
        if (!m.alive(t)) {
            if (after.found || after.complete)
                bad("a dead target's search found or proved something");
            continue;
        }
        if (!after.found) continue;
        const Ids got = ids_of(after.tets);
        if (std::find(got.begin(), got.end(), t) == got.end()) bad("the set misses its target");
        for (std::uint32_t x : got)
            if (!m.alive(x))
                bad("the set " + ids_text(got) + " holds dead tet " + std::to_string(x));
        if (!m.manifold_after_removing(got))
            bad("the set " + ids_text(got) + " is not removable:\n" +
                m.report_after_removing(got).summary());
    }
}

}  // namespace
}  // namespace cautery::props
