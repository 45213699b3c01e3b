// The solver's running best: candidate sets are compared by the chosen criterion (3.4: minimum
// cardinality, or minimum volume as the paper's option) and only a better one is kept.
#pragma once

#include <optional>

#include "core/plan.h"
#include "core/removability.h"
#include "core/solver.h"
#include "core/tet_set.h"

namespace cautery {

struct Candidate {
    TetSet tets;
    Strategy strategy = Strategy::unresolved;
};

class BestCandidate {
   public:
    BestCandidate(const TetMesh& mesh, const SolverOptions& options)
        : mesh_(mesh), options_(options) {}

    //! Would a set of this size/volume beat the current best? (cheap: no set test)
    [[nodiscard]] bool could_improve(const TetSet& s) const {
        if (!best_) return true;
        if (options_.criterion == Criterion::cardinality) return s.size() < best_->tets.size();
        return set_volume(mesh_, s) < best_volume_;
    }
    //! Tests s with 3.3.2 if it could improve; keeps it when removable. Returns true if kept.
    //! Past options.max_set_tests, nothing more is tested and cut_short() turns true.
    bool offer(TetSet s, Strategy strategy) {
        if (!could_improve(s)) return false;
        if (options_.max_set_tests > 0 && tested_ >= options_.max_set_tests) {
            cut_short_ = true;
            return false;
        }
        ++tested_;
        if (!is_removable_set(mesh_, s.tets())) return false;
        best_volume_ = set_volume(mesh_, s);
        best_ = Candidate{std::move(s), strategy};
        return true;
    }
    //! True when no set of `size` tets or more can beat the best (cardinality criterion).
    [[nodiscard]] bool settled_below(std::size_t size) const {
        return best_ && options_.criterion == Criterion::cardinality && size >= best_->tets.size();
    }
    [[nodiscard]] const std::optional<Candidate>& best() const { return best_; }
    [[nodiscard]] std::size_t tested() const { return tested_; }
    //! A candidate was refused untested because the set-test cap was reached.
    [[nodiscard]] bool cut_short() const { return cut_short_; }

   private:
    const TetMesh& mesh_;
    const SolverOptions& options_;
    std::optional<Candidate> best_;
    double best_volume_ = 0;
    std::size_t tested_ = 0;
    bool cut_short_ = false;
};

//! True when every tet of s contains a vertex of the target (the paper's locality criterion).
inline bool is_local(const TetMesh& mesh, TetId target, const TetSet& s) {
    const auto tv = mesh.vertices(target);
    for (TetId t : s) {
        bool touches = false;
        for (VertexId v : tv) touches = touches || mesh.contains(t, v);
        if (!touches) return false;
    }
    return true;
}

}  // namespace cautery
