// Property 5 and the paper reference: with the paper's restriction every planned tet touches the
// target, and each strategy's plan has its shape (a path in the singular vertex's star, a fan
// around the singular edge); and the paper mode finds sets of the same size and strategy (of the
// same volume, under the volume criterion) as an independent implementation of 3.4 written from
// the paper (paper_reference.h).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/plan.h"
#include "core/solver.h"
#include "props/generators.h"
#include "props/judges.h"
#include "props/paper_reference.h"
#include "props/prop_runner.h"

namespace cautery::props {
namespace {

CAUTERY_PROP(Solver, PaperModeMatchesReference, 500, ()) {
    const Scenario s = *gen_scenario().as("scenario");
    Carver c = play(s);
    const SolverOptions o = *gen_paper_options().as("paper options");
    for (const Pick& pick : solver_targets(8)) {
        const auto chosen = c.choose(pick);
        if (!chosen) return;
        const std::uint32_t t = *chosen;
        const Plan plan = solve(c.mesh(), TetId(t), o);
        const ReferenceResult ref =
            paper_solve(c.model(), t, o.max_path_depth, o.extended_paths, true, o.criterion);
        count("reference strategies", to_string(ref.strategy));
        // By size: the same size and strategy, and the same set but for an extended path (the
        // reference orders the search as core documents it; the order among equal-sized extended
        // candidates is left open). By volume: the same volume (sets of equal volume may be found
        // in another order, and then with another strategy).
        bool same = plan.resolved() == ref.found;
        if (same && ref.found && o.criterion == Criterion::cardinality)
            same = plan.tets.size() == ref.tets.size() && plan.strategy == ref.strategy &&
                   (ref.strategy == Strategy::extended_path || ids_of(plan.tets) == ref.tets);
        if (same && ref.found && o.criterion == Criterion::volume) {
            const double want = reference_volume(c.model(), ref.tets);
            same = std::abs(reference_volume(c.model(), ids_of(plan.tets)) - want) <= 1e-9 * want;
        }
        if (!same)
            c.fail(
                "tet " + std::to_string(t) + " (" + ref.singularity + "): solve() gives " +
                    to_string(plan.strategy) + " " + ids_text(ids_of(plan.tets)) +
                    ", the paper reference " + to_string(ref.strategy) + " " + ids_text(ref.tets) +
                    (o.criterion == Criterion::volume
                         ? " (volumes " +
                               std::to_string(reference_volume(c.model(), ids_of(plan.tets))) +
                               " and " + std::to_string(reference_volume(c.model(), ref.tets)) + ")"
                         : std::string()),
                c.state(), t, o);
        if (*choice(0, 3) > 0) c.remove(t, o);
    }
}

CAUTERY_PROP(Solver, LocalAndShapedPlans, 100, ()) {
    const Scenario s = *gen_scenario().as("scenario");
    Carver c = play(s);
    const ReferenceMesh& m = c.model();
    for (const Pick& pick : solver_targets(8)) {
        const auto chosen = c.choose(pick);
        if (!chosen) return;
        const std::uint32_t t = *chosen;
        for (SolverMode mode : {SolverMode::paper, SolverMode::full}) {
            SolverOptions o = s.options;
            o.mode = mode;
            o.restrict_to_target_vertices = true;
            const Plan plan = solve(c.mesh(), TetId(t), o);
            count(mode == SolverMode::paper ? "paper-mode strategies" : "full-mode strategies",
                  to_string(plan.strategy));
            if (!plan.resolved()) continue;
            const Ids set = ids_of(plan.tets);
            std::string why = judge_plan(c.mesh(), m, t, plan, o);
            if (why.empty() && !m.manifold_after_removing(set))
                why = "plan " + ids_text(set) + " (" + to_string(plan.strategy) + ") for tet " +
                      std::to_string(t) + ": not removable:\n" +
                      m.report_after_removing(set).summary();
            if (!why.empty()) c.fail(why, c.state(), t, o);
        }
        if (*choice(0, 2)) c.remove(t, s.options);
    }
}

// The loop of the two cap properties below: up to six targets of a played scenario, each with
// the scenario's options less their work caps (max_work, max_set_tests), judged by `judge(c, t, o)`
// (a failure, or empty; it may set a cap in `o`, which the failure then reports), then removed or
// not at random.
template <class Judge>
void judge_capped_targets(Judge&& judge) {
    const Scenario s = *gen_scenario().as("scenario");
    Carver c = play(s);
    for (const Pick& pick : solver_targets(6)) {
        const auto chosen = c.choose(pick);
        if (!chosen) return;
        const std::uint32_t t = *chosen;
        SolverOptions o = s.options;
        o.max_work = 0;
        o.max_set_tests = 0;
        const std::string why = judge(c, t, o);
        if (!why.empty()) c.fail("tet " + std::to_string(t) + ": " + why, c.state(), t, o);
        if (*choice(0, 2)) c.remove(t, s.options);
    }
}

// What the validator says of a capped plan's tets: empty when their removal keeps the mesh
// manifold (or the plan is unresolved).
std::string capped_plan_not_removable(const Carver& c, const Plan& capped) {
    if (!capped.resolved() || c.model().manifold_after_removing(ids_of(capped.tets))) return {};
    return "capped plan " + ids_text(ids_of(capped.tets)) + " not removable:\n" +
           c.model().report_after_removing(ids_of(capped.tets)).summary();
}

// SolverOptions::max_work caps the heuristics' counted work: a plan never reports more, a cap at
// or above what the uncapped search spends changes nothing, and what a capped search keeps is
// removable by the validator (the cap cuts the search short, never the set test).
CAUTERY_PROP(Solver, MaxWorkCapsTheHeuristics, 100, ()) {
    judge_capped_targets([](const Carver& c, std::uint32_t t, SolverOptions& o) -> std::string {
        const Plan whole = solve_heuristics(c.mesh(), TetId(t), o);
        if (whole.work == 0) return {};
        o.max_work =
            static_cast<std::size_t>(*choice(1, static_cast<int>(whole.work) + 3).as("cap"));
        const Plan capped = solve_heuristics(c.mesh(), TetId(t), o);
        count("max_work against the uncapped work", o.max_work < whole.work    ? "below"
                                                    : o.max_work == whole.work ? "at"
                                                                               : "above");
        if (capped.work > o.max_work)
            return "work " + std::to_string(capped.work) + " past max_work " +
                   std::to_string(o.max_work);
        if (o.max_work >= whole.work && (capped.cut_short || capped.work != whole.work ||
                                         ids_of(capped.tets) != ids_of(whole.tets)))
            return "max_work " + std::to_string(o.max_work) + " at or above the uncapped work " +
                   std::to_string(whole.work) + " changes the plan";
        return capped_plan_not_removable(c, capped);
    });
}

// SolverOptions::max_plan_tets caps the heuristics' plans (the budgeted simulator asks only for
// plans a whole step's budget can apply): a capped plan never has more tets than the cap, is
// removable by the validator, and under the cardinality criterion a cap at or above the uncapped
// plan's size changes nothing (the sets it skips are larger than the minimum found anyway).
CAUTERY_PROP(Solver, MaxPlanTetsCapsThePlan, 100, ()) {
    judge_capped_targets([](const Carver& c, std::uint32_t t, SolverOptions& o) -> std::string {
        o.max_plan_tets = 0;
        const Plan whole = solve_heuristics(c.mesh(), TetId(t), o);
        if (!whole.resolved() || whole.tets.size() <= 1) return {};
        o.max_plan_tets = static_cast<std::size_t>(
            *choice(1, static_cast<int>(whole.tets.size()) + 2).as("max_plan_tets"));
        const Plan capped = solve_heuristics(c.mesh(), TetId(t), o);
        count("max_plan_tets against the uncapped plan",
              o.max_plan_tets < whole.tets.size()    ? "below"
              : o.max_plan_tets == whole.tets.size() ? "at"
                                                     : "above");
        if (capped.tets.size() > o.max_plan_tets)
            return "a plan of " + std::to_string(capped.tets.size()) + " tets past max_plan_tets " +
                   std::to_string(o.max_plan_tets);
        if (o.criterion == Criterion::cardinality && o.max_plan_tets >= whole.tets.size() &&
            ids_of(capped.tets) != ids_of(whole.tets))
            return "max_plan_tets " + std::to_string(o.max_plan_tets) +
                   " at or above the uncapped plan's " + std::to_string(whole.tets.size()) +
                   " tets changes the plan";
        return capped_plan_not_removable(c, capped);
    });
}

// revalidate_plan() after the mesh changed (another plan applied first) says what the validator
// says: true exactly when the plan's tets are all alive, hold its target, and their removal
// keeps the mesh manifold; the same tets named for a target they do not hold never pass.
CAUTERY_PROP(Plans, RevalidateMatchesTheValidator, 100, ()) {
    const Scenario s = *gen_scenario().as("scenario");
    Carver c = play(s);
    const ReferenceMesh& m = c.model();
    for (const Pick& pick : solver_targets(6)) {
        const auto chosen = c.choose(pick);
        if (!chosen) return;
        const std::uint32_t t = *chosen;
        const Plan plan = solve(c.mesh(), TetId(t), s.options);
        if (!plan.resolved()) continue;
        const Ids set = ids_of(plan.tets);
        // Another plan first, of a tet beside the target (its plan may take some of this one's).
        if (*choice(0, 3) > 0) {
            std::vector<std::uint32_t> near;
            for (std::uint32_t x : m.alive_tets())
                if (x != t && m.touches(x, t)) near.push_back(x);
            if (!near.empty())
                c.remove(near[static_cast<std::size_t>(*choice(0, static_cast<int>(near.size())))],
                         s.options);
        }
        const bool alive =
            std::all_of(set.begin(), set.end(), [&](std::uint32_t x) { return m.alive(x); });
        const bool want = alive && m.manifold_after_removing(set);
        const bool got = revalidate_plan(c.mesh(), plan);
        count("revalidated plans", want    ? "still removable"
                                   : alive ? "no longer removable"
                                           : "dead");
        if (got != want)
            c.fail("plan " + ids_text(set) + " for tet " + std::to_string(t) +
                       ": revalidate_plan says " + (got ? "true" : "false") + ", the validator " +
                       (want    ? "removable"
                        : alive ? "not removable"
                                : "a tet is dead"),
                   c.state(), t, s.options);
        // The same tets for a target outside them.
        for (std::uint32_t x : m.alive_tets()) {
            if (std::find(set.begin(), set.end(), x) != set.end()) continue;
            Plan other = plan;
            other.target = TetId(x);
            if (revalidate_plan(c.mesh(), other))
                c.fail("plan " + ids_text(set) + " passes revalidate_plan for tet " +
                           std::to_string(x) + ", which it does not hold",
                       c.state(), t, s.options);
            break;
        }
        if (m.alive(t) && *choice(0, 2)) c.remove(t, s.options);
    }
}

}  // namespace
}  // namespace cautery::props
