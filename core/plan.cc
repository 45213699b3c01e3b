#include "core/plan.h"

#include <algorithm>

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

bool apply_plan(TetMesh& mesh, const Plan& plan, std::int32_t step) {
    if (!plan.resolved() || plan.tets.empty() || step < 0) return false;
    // Check everything before changing anything: all or nothing.
    std::vector<TetId> sorted = plan.tets;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return false;
    for (TetId t : sorted)
        if (t.value() >= mesh.num_tets() || !mesh.alive(t)) return false;
    for (TetId t : sorted) mesh.remove(t, step);
    return true;
}

void undo_plan(TetMesh& mesh, const Plan& plan) {
    for (TetId t : plan.tets) mesh.restore(t);
}

}  // namespace cautery
