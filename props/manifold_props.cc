// Properties 1 and 2: after every applied plan the mesh is manifold and conformal (the Carver
// checks each step with the independent validator, and the whole mesh at the end); a plan holds
// its target, a refused plan leaves the mesh bit-for-bit unchanged, applying is all or nothing.
#include <algorithm>
#include <string>

#include "core/plan.h"
#include "core/solver.h"
#include "props/generators.h"
#include "props/prop_runner.h"

namespace cautery::props {
namespace {

const char* mesh_kind(const MeshSpec& s) {
    switch (s.kind) {
        case MeshSpec::Kind::grid: return "grid";
        case MeshSpec::Kind::shape: return "gen";
        case MeshSpec::Kind::reference: return "data/meshes";
        case MeshSpec::Kind::small: return "small star";
    }
    return "?";
}

//! apply_plan must refuse `bad` and leave the mesh exactly as it was.
void expect_refused(TetMesh& mesh, const Plan& bad, std::int32_t step, const std::string& what) {
    const TetMesh before = mesh;
    const bool applied = apply_plan(mesh, bad, step);
    if (applied || !(mesh == before))
        throw CheckFailure("apply_plan of " + what + ": " +
                           (applied ? "returned true" : "returned false but changed the mesh"));
}

CAUTERY_PROP(Plans, AllOrNothing, 150, ()) {
    const Scenario s = *gen_scenario().as("scenario");
    Carver c = play(s);
    const auto picks = *rc::gen::container<std::vector<Pick>>(6, gen_pick(false)).as("targets");
    for (const Pick& pick : picks) {
        const auto target = c.choose(pick);
        if (!target) break;
        TetMesh& mesh = c.mutable_mesh();
        const Plan plan = solve(mesh, TetId(*target), s.options);
        if (!plan.resolved()) {
            expect_refused(mesh, plan, c.next_step(), "an unresolved plan");
            Plan forged = plan;
            forged.tets = {TetId(*target)};
            count("targets", "unresolved");
            expect_refused(mesh, forged, c.next_step(), "an unresolved plan with its target");
            continue;
        }
        if (plan.tets.size() == 1) count("targets", "single-tet plan");
        expect_refused(mesh, plan, -1, "a plan with a negative step");
        Plan dup = plan;
        dup.tets.push_back(plan.tets[*any_u32() % plan.tets.size()]);
        expect_refused(mesh, dup, c.next_step(), "a plan listing a tet twice");
        Plan out_of_range = plan;
        out_of_range.tets.push_back(TetId(static_cast<std::uint32_t>(mesh.num_tets() + 3)));
        expect_refused(mesh, out_of_range, c.next_step(), "a plan with a tet id out of range");
        Plan unresolved = plan;
        unresolved.strategy = Strategy::unresolved;
        expect_refused(mesh, unresolved, c.next_step(), "a resolved plan marked unresolved");
        if (plan.tets.size() >= 2) {
            // Stale: one of its tets (by default the last, so that a removal loop meets it
            // late) died meanwhile. remove + restore must also be an exact round trip.
            count("targets", "multi-tet plan");
            const std::size_t k =
                plan.tets.size() - 1 - *rc::gen::inRange<std::size_t>(0, plan.tets.size());
            const TetMesh pristine = mesh;
            mesh.remove(plan.tets[k], c.next_step());
            expect_refused(
                mesh, plan, c.next_step(),
                "a stale plan (tet " + std::to_string(plan.tets[k].value()) + " already dead)");
            mesh.restore(plan.tets[k]);
            if (!(mesh == pristine))
                throw CheckFailure("remove + restore of tet " +
                                   std::to_string(plan.tets[k].value()) +
                                   " did not give the mesh back");
        }
        // The real thing: only the plan's tets change, each stamped with the step.
        const MeshData before = mesh.to_data();
        const std::int32_t step = c.next_step();
        c.remove(*target, s.options);
        const MeshData after = c.mesh().to_data();
        for (std::uint32_t t = 0; t < before.tets.size(); ++t) {
            const bool planned = std::binary_search(plan.tets.begin(), plan.tets.end(), TetId(t));
            const std::int32_t want = planned ? step : before.removed_at[t];
            if (after.removed_at[t] != want)
                throw CheckFailure("after applying the plan for tet " + std::to_string(*target) +
                                   ", tet " + std::to_string(t) + " has stamp " +
                                   std::to_string(after.removed_at[t]) + ", not " +
                                   std::to_string(want));
        }
    }
}

CAUTERY_PROP(Manifold, AfterEveryPlan, 150, ()) {
    const Scenario s = *gen_scenario().as("scenario");
    const Carver c = play(s);
    c.check_all();
    // What ran: the strategies of the scenario's own steps, and the kinds of base mesh.
    for (const StepRecord& r : c.log())
        if (!r.undo) count("strategies of the checked steps", to_string(r.plan.strategy));
    count("base meshes", mesh_kind(s.mesh));
    count("alive tets at the end", c.mesh().num_alive_tets() < 100    ? "< 100"
                                   : c.mesh().num_alive_tets() < 1000 ? "100..999"
                                                                      : ">= 1000");
}

}  // namespace
}  // namespace cautery::props
