#include "core/solver.h"

#include <algorithm>

#include "core/candidate_sink.h"
#include "core/edge_singularity.h"
#include "core/exact_solver.h"
#include "core/removability.h"
#include "core/set_removability.h"
#include "core/tet_set.h"
#include "core/vertex_singularity.h"

namespace cautery {

namespace {

// The solver's running best, the sink its remedies offer to: candidate sets are compared by
// the chosen criterion (3.4: minimum cardinality, or minimum volume as the paper's option);
// one that could improve is tested with 3.3.2 and kept when removable.
class BestCandidate final : public CandidateSink {
   public:
    BestCandidate(const TetMesh& mesh, const SolverOptions& options)
        : mesh_(mesh), options_(options) {}

    //! Past options.max_set_tests, nothing more is tested and stopped() turns true. A set is
    //! copied only when kept.
    bool consider(const TetSet& s, Strategy strategy) override {
        if (!could_improve(s)) return false;
        if (options_.max_set_tests > 0 && tested_ >= options_.max_set_tests) {
            cut_short_ = true;
            return false;
        }
        ++tested_;
        if (!is_removable_set(mesh_, s.tets())) return false;
        best_volume_ = set_volume(mesh_, s);
        best_tets_ = s;
        best_strategy_ = strategy;
        return true;
    }
    bool offer(TetSet s, Strategy strategy) override { return consider(s, strategy); }
    //! The cardinality criterion: no set of `size` tets or more beats the best.
    [[nodiscard]] bool settled_below(std::size_t size) const override {
        return found() && options_.criterion == Criterion::cardinality && size >= best_tets_.size();
    }
    //! A candidate was refused untested because the set-test cap was reached.
    [[nodiscard]] bool stopped() const override { return cut_short_; }

    [[nodiscard]] bool found() const { return best_strategy_ != Strategy::unresolved; }
    [[nodiscard]] std::size_t tested() const { return tested_; }
    //! Moves the best found (if any) and the work done into the plan.
    void fill(Plan& plan) {
        plan.candidates_tested = tested_;
        plan.cut_short = cut_short_;
        if (!found()) return;
        plan.tets = best_tets_.tets();
        plan.strategy = best_strategy_;
    }

   private:
    // Would a set of this size/volume beat the current best? (cheap: no set test)
    [[nodiscard]] bool could_improve(const TetSet& s) const {
        if (!found()) return true;
        if (options_.criterion == Criterion::cardinality) return s.size() < best_tets_.size();
        return set_volume(mesh_, s) < best_volume_;
    }

    const TetMesh& mesh_;
    const SolverOptions& options_;
    TetSet best_tets_;
    Strategy best_strategy_ = Strategy::unresolved;
    double best_volume_ = 0;
    std::size_t tested_ = 0;
    bool cut_short_ = false;
};

}  // namespace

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
    // The common case first, from the 3.3.1 case analysis alone: a removable target is its own
    // plan (classify() would add nothing but the face count).
    const SingleTetCase single = test_single_tet(mesh, target);
    if (single.removable) {
        plan.classification.surface_faces = single.surface_faces;
        plan.tets.push_back(target);
        plan.strategy = Strategy::single;
        return plan;
    }
    plan.classification = classify(mesh, target);
    const Classification& c = plan.classification;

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
    best.fill(plan);
    return plan;
}

ExactOptions exact_options_for(const Plan& plan, const SolverOptions& options) {
    ExactOptions eo = fallback_exact_options(options);
    if (plan.resolved() && !plan.tets.empty())
        eo.bound = std::min(eo.bound, static_cast<int>(plan.tets.size()) - 1);
    return eo;
}

bool exact_search_wanted(const Plan& plan, const SolverOptions& options) {
    if (options.mode != SolverMode::full || options.exact_bound <= 0 ||
        plan.classification.kind == SingularityKind::none)
        return false;
    if (!plan.resolved()) return true;
    // A large plan: the exact search looks for a smaller set.
    return options.exact_above > 0 && plan.tets.size() > options.exact_above;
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
    // A removable target (the common case) never asks the exact search: no call to find out.
    if (plan.strategy != Strategy::single && exact_search_wanted(plan, options))
        adopt_exact(plan, solve_exact(mesh, target, exact_options_for(plan, options)));
    return plan;
}

}  // namespace cautery
