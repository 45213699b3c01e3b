#include "core/plan.h"

#include <algorithm>

#include "core/removability.h"

namespace cautery {

const char* to_string(Strategy s) {
    switch (s) {
        case Strategy::single: return "single";
        case Strategy::simple_path: return "simple path";
        case Strategy::extended_path: return "extended path";
        case Strategy::half_adjacency: return "half adjacency";
        case Strategy::whole_adjacency: return "whole adjacency";
        case Strategy::exact: return "exact";
        case Strategy::unresolved: return "unresolved";
    }
    return "?";
}

namespace {

// A plan given out of order: distinct once sorted (out of line: plans from solve() are sorted).
[[gnu::noinline]] bool distinct_once_sorted(const TetList& tets) {
    TetList sorted = tets;
    std::sort(sorted.begin(), sorted.end());
    return std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
}

// A resolved plan whose tets are distinct, in range and alive. Plans from solve() are sorted,
// so strictly increasing ids (no duplicates) are checked in the same pass as the rest; others
// are sorted first.
bool distinct_and_alive(const TetMesh& mesh, const Plan& plan) {
    if (!plan.resolved() || plan.tets.empty()) return false;
    const std::size_t n = mesh.num_tets();
    if (plan.tets.size() == 1) return plan.tets[0].value() < n && mesh.alive(plan.tets[0]);
    bool increasing = true;
    TetId previous = kNoTet;
    for (TetId t : plan.tets) {
        if (t.value() >= n || !mesh.alive(t)) return false;
        increasing = increasing && (!previous.valid() || previous < t);
        previous = t;
    }
    return increasing || distinct_once_sorted(plan.tets);
}

// apply_plan() for a plan of several tets (out of line: the one-tet case needs no frame).
[[gnu::noinline]] bool apply_plan_of_many(TetMesh& mesh, const Plan& plan, std::int32_t step) {
    if (!distinct_and_alive(mesh, plan)) return false;
    for (TetId t : plan.tets) mesh.remove(t, step);
    return true;
}

}  // namespace

bool apply_plan(TetMesh& mesh, const Plan& plan, std::int32_t step) {
    // Check everything before changing anything: all or nothing.
    if (step < 0 || !plan.resolved()) return false;
    if (plan.tets.size() != 1) return apply_plan_of_many(mesh, plan, step);
    // A removable target's plan (the common case): its one tet alive, no loop.
    const TetId t = plan.tets[0];
    if (t.value() >= mesh.num_tets() || !mesh.alive(t)) return false;
    mesh.remove(t, step);
    return true;
}

bool revalidate_plan(const TetMesh& mesh, const Plan& plan) {
    if (!distinct_and_alive(mesh, plan)) return false;
    if (std::find(plan.tets.begin(), plan.tets.end(), plan.target) == plan.tets.end()) return false;
    return is_removable_set(mesh, plan.tets);
}

void undo_plan(TetMesh& mesh, const Plan& plan) {
    for (TetId t : plan.tets) mesh.restore(t);
}

}  // namespace cautery
