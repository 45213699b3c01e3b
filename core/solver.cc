#include "core/solver.h"

#include "core/candidate.h"
#include "core/edge_singularity.h"
#include "core/exact_solver.h"
#include "core/vertex_singularity.h"

namespace cautery {

ExactOptions fallback_exact_options(const SolverOptions& options) {
    ExactOptions eo;
    eo.bound = options.exact_bound;
    eo.node_limit = options.exact_node_limit;
    eo.restrict_to_target_vertices = options.restrict_to_target_vertices;
    return eo;
}

Plan solve_heuristics(const TetMesh& mesh, TetId target, const SolverOptions& options) {
    CAUTERY_ASSERT(mesh.alive(target), "solve() of a dead tet");
    Plan plan;
    plan.target = target;
    plan.classification = classify(mesh, target);
    const Classification& c = plan.classification;
    if (c.kind == SingularityKind::none) {
        plan.tets = {target};
        plan.strategy = Strategy::single;
        return plan;
    }

    BestCandidate best(mesh, options);
    switch (c.kind) {
        case SingularityKind::vertex:
            solve_vertex_singularity(mesh, target, c.vertex, options, best);
            break;
        case SingularityKind::edge:
            solve_edge_singularity(mesh, target, c.edge, options, best);
            break;
        case SingularityKind::multiple:
            // Beyond the paper: try the paper's remedy for each singular element; the set test
            // keeps only candidates that mend them all.
            if (options.mode == SolverMode::full) {
                for (const Edge& e : c.surface_edges)
                    solve_edge_singularity(mesh, target, e, options, best);
                for (VertexId v : c.surface_vertices)
                    solve_vertex_singularity(mesh, target, v, options, best);
            }
            break;
        case SingularityKind::none: break;
    }
    plan.candidates_tested = best.tested();
    plan.cut_short = best.cut_short();
    if (best.best()) {
        plan.tets = best.best()->tets.tets();
        plan.strategy = best.best()->strategy;
    }
    return plan;
}

bool exact_search_wanted(const Plan& plan, const SolverOptions& options) {
    return options.mode == SolverMode::full && options.exact_bound > 0 &&
           plan.classification.kind != SingularityKind::none && !plan.resolved();
}

void adopt_exact(Plan& plan, const ExactResult& exact) {
    plan.candidates_tested += exact.nodes;
    plan.exact_nodes += exact.nodes;
    if (exact.found && (!plan.resolved() || exact.tets.size() < plan.tets.size())) {
        plan.tets = exact.tets;
        plan.strategy = Strategy::exact;
    }
}

Plan solve(const TetMesh& mesh, TetId target, const SolverOptions& options) {
    Plan plan = solve_heuristics(mesh, target, options);
    if (exact_search_wanted(plan, options))
        adopt_exact(plan, solve_exact(mesh, target, fallback_exact_options(options)));
    return plan;
}

}  // namespace cautery
