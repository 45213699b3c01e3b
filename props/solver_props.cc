// Property 5 and the paper reference: with the paper's restriction every planned tet touches the
// target, and each strategy's plan has its shape (a path in the singular vertex's star, a fan
// around the singular edge); and the paper mode finds sets of the same size and strategy (of the
// same volume, under the volume criterion) as an independent implementation of 3.4 written from
// the paper (paper_reference.h).
#include <algorithm>
#include <cmath>
#include <string>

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

}  // namespace
}  // namespace cautery::props
