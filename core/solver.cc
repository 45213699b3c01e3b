#include "core/solver.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/candidate_sink.h"
#include "core/cut_links.h"
#include "core/edge_singularity.h"
#include "core/exact_solver.h"
#include "core/removability.h"
#include "core/set_removability.h"
#include "core/split_fans.h"
#include "core/tet_set.h"
#include "core/vertex_singularity.h"
#include "core/work_units.h"

namespace cautery {

namespace {

// The sets one solve has tested and found not removable. The mesh does not change during a
// solve, so a set offered again gets the same verdict without a second test (the 3.4.2
// extended paths of different paths often coincide: about one test in four of the removal
// fuzzer's). Found by a hash of the sorted tets, confirmed by comparing them. The thread keeps
// the buffers from one solve to the next (no allocation once grown).
class RefusedSets {
   public:
    void clear() {
        hashes_.clear();
        ends_.clear();
        tets_.clear();
        next_stamp();
    }
    [[nodiscard]] static std::uint64_t hash(std::span<const TetId> s) {
        std::uint64_t h = 0x9E3779B97F4A7C15ULL ^ s.size();
        for (TetId t : s) h = (h ^ t.value()) * 0xFF51AFD7ED558CCDULL;
        return h ^ (h >> 29);
    }
    [[nodiscard]] bool contains(std::span<const TetId> s, std::uint64_t h) const {
        if (table_.empty()) return false;
        const std::size_t mask = table_.size() - 1;
        for (std::size_t i = (h >> 32) & mask;; i = (i + 1) & mask) {
            const Slot& slot = table_[i];
            if (slot.stamp != stamp_) return false;
            if (hashes_[slot.index] != h) continue;
            const std::size_t begin = slot.index == 0 ? 0 : ends_[slot.index - 1];
            if (std::equal(s.begin(), s.end(), tets_.begin() + static_cast<std::ptrdiff_t>(begin),
                           tets_.begin() + static_cast<std::ptrdiff_t>(ends_[slot.index])))
                return true;
        }
    }
    void add(std::span<const TetId> s, std::uint64_t h) {
        hashes_.push_back(h);
        tets_.insert(tets_.end(), s.begin(), s.end());
        ends_.push_back(tets_.size());
        if (2 * hashes_.size() > table_.size()) {  // grow and place every set again
            table_.assign(std::max<std::size_t>(64, 2 * table_.size()), Slot{});
            stamp_ = 0;
            next_stamp();
            for (std::size_t k = 0; k < hashes_.size(); ++k) place(k);
        } else {
            place(hashes_.size() - 1);
        }
    }

   private:
    struct Slot {
        std::uint32_t stamp = 0;
        std::uint32_t index = 0;
    };
    void next_stamp() {
        if (++stamp_ == 0) {  // came round: forget every slot once
            for (Slot& slot : table_) slot.stamp = 0;
            stamp_ = 1;
        }
    }
    void place(std::size_t k) {
        const std::size_t mask = table_.size() - 1;
        std::size_t i = (hashes_[k] >> 32) & mask;
        while (table_[i].stamp == stamp_) i = (i + 1) & mask;
        table_[i] = {stamp_, static_cast<std::uint32_t>(k)};
    }
    std::vector<std::uint64_t> hashes_;
    std::vector<std::size_t> ends_;
    std::vector<TetId> tets_;
    std::vector<Slot> table_;
    std::uint32_t stamp_ = 0;
};

// The thread's RefusedSets, or a sink's own while the thread's are in use.
class BorrowedRefusedSets {
   public:
    BorrowedRefusedSets() {
        thread_local RefusedSets shared;
        thread_local bool busy = false;
        busy_ = busy ? nullptr : &busy;
        sets_ = busy ? &own_ : &shared;
        if (busy_) *busy_ = true;
        sets_->clear();
    }
    ~BorrowedRefusedSets() {
        if (busy_) *busy_ = false;
    }
    BorrowedRefusedSets(const BorrowedRefusedSets&) = delete;
    BorrowedRefusedSets& operator=(const BorrowedRefusedSets&) = delete;
    RefusedSets& operator*() const { return *sets_; }

   private:
    RefusedSets own_;
    RefusedSets* sets_;
    bool* busy_;
};

// The solver's running best, the sink its remedies offer to: candidate sets are compared by
// the chosen criterion (3.4: minimum cardinality, or minimum volume as the paper's option);
// one that could improve is tested with 3.3.2 and kept when removable.
class BestCandidate final : public CandidateSink {
   public:
    BestCandidate(const TetMesh& mesh, const SolverOptions& options)
        : mesh_(mesh), options_(options) {}

    //! Past options.max_set_tests, or a test that would take the work past options.max_work,
    //! nothing more is tested and stopped() turns true. A set is copied only when kept.
    bool consider(const TetSet& s, Strategy strategy) override {
        if (!could_improve(s)) return false;
        if (options_.max_plan_tets > 0 && s.size() > options_.max_plan_tets) return false;
        if (cut_short_ || (options_.max_set_tests > 0 && tested_ >= options_.max_set_tests)) {
            cut_short_ = true;
            return false;
        }
        // Its set test counts against options.max_work like a remedy's walk (charge()). A set
        // tested before counts again: the work counts do not depend on the cache.
        if (!charge(set_test_work(s.size()))) return false;
        ++tested_;
        const std::uint64_t h = RefusedSets::hash(s.tets());
        if ((*refused_).contains(s.tets(), h)) return false;
        // The verdict the set test would give, without it: the set splits the fan of an edge,
        // or cuts the link of a vertex, where a refused candidate did.
        if (split_fans_.splits(s.tets()) || cut_links_.cuts(s.tets())) return false;
        SetTestFailure failure;
        if (!is_removable_set(mesh_, s.tets(), failure)) {
            (*refused_).add(s.tets(), h);
            if (failure.edge.a.valid())
                split_fans_.add(mesh_, failure.edge);
            else if (failure.vertex.valid())
                cut_links_.add(mesh_, failure.vertex);
            return false;
        }
        best_volume_ = set_volume(mesh_, s);
        best_tets_ = s;
        best_strategy_ = strategy;
        return true;
    }
    //! The cardinality criterion: no set of `size` tets or more beats the best.
    [[nodiscard]] bool settled_below(std::size_t size) const override {
        return found() && options_.criterion == Criterion::cardinality && size >= best_tets_.size();
    }
    //! A candidate was refused untested because the set-test cap was reached, or a remedy's
    //! walk would have taken the work past options.max_work.
    [[nodiscard]] bool stopped() const override { return cut_short_; }
    //! A remedy's walk counts against options.max_work like the set tests.
    bool charge(std::size_t units) override {
        if (cut_short_ || (options_.max_work > 0 && work_ + units > options_.max_work)) {
            cut_short_ = true;
            return false;
        }
        work_ += units;
        return true;
    }

    [[nodiscard]] bool found() const { return best_strategy_ != Strategy::unresolved; }
    [[nodiscard]] std::size_t tested() const { return tested_; }
    //! Moves the best found (if any) and the work done into the plan.
    void fill(Plan& plan) {
        plan.candidates_tested = tested_;
        plan.work = work_;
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
    BorrowedRefusedSets refused_;
    SplitFans split_fans_;
    CutLinks cut_links_;
    TetSet best_tets_;
    Strategy best_strategy_ = Strategy::unresolved;
    double best_volume_ = 0;
    std::size_t tested_ = 0;
    std::size_t work_ = 0;
    bool cut_short_ = false;
};

// The common case of a solve, inline in solve() and solve_heuristics(): from the 3.3.1 case
// analysis alone, a removable target is its own plan (classify() would add nothing but the face
// count). The test runs before the plan is built, so that the compiler knows the plan's members
// when it fills them in: a handful of stores.
[[gnu::always_inline]] inline bool solve_single(const SingleTetCase& single, TetId target,
                                                Plan& plan) {
    plan.target = target;
    if (!single.removable) return false;
    plan.classification.surface_faces = single.surface_faces;
    plan.tets.push_back(target);
    plan.strategy = Strategy::single;
    return true;
}

// The rest of solve_heuristics() for a target that is not removable alone (out of line: the
// removable case does not pay for its frame).
[[gnu::noinline]] void solve_singular(const TetMesh& mesh, TetId target,
                                      const SolverOptions& options, Plan& plan) {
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
}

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
    const SingleTetCase single = test_single_tet(mesh, target);
    Plan plan;
    if (!solve_single(single, target, plan)) solve_singular(mesh, target, options, plan);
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
    plan.work += exact.nodes * kExactNodeWork;
    if (exact.found && (!plan.resolved() || exact.tets.size() < plan.tets.size())) {
        plan.tets = exact.tets;
        plan.strategy = Strategy::exact;
    }
}

Plan solve(const TetMesh& mesh, TetId target, const SolverOptions& options) {
    // solve_heuristics(), written out so that a removable target (the common case) costs its
    // 3.3.1 test and a few stores: no call to the heuristics, none to exact_search_wanted().
    CAUTERY_ASSERT(mesh.alive(target), "solve() of a dead tet");
    const SingleTetCase single = test_single_tet(mesh, target);
    Plan plan;
    if (solve_single(single, target, plan)) return plan;
    solve_singular(mesh, target, options, plan);
    if (exact_search_wanted(plan, options))
        adopt_exact(plan, solve_exact(mesh, target, exact_options_for(plan, options)));
    return plan;
}

}  // namespace cautery
