// The solver's share of a simulator step, within a counted work budget, so that no step outlasts
// the haptic tick. Work is counted in the units of core/work_units.h, which follow cost: a 3.3.2
// set test by the size of its set, an exact-search node at a fixed price, and what grows with
// the hits: meeting them, each 3.3.1 test, classification and retry check, each tet removed. The
// cheap work, 3.3.1 and the paper's heuristics (3.4.2, 3.4.3), runs in the step that meets a
// target while the budget lasts (a target removable alone waits too once it is spent); the exact
// search (full mode's fallback) is resumable and goes on over later steps within a search quota
// a step, smaller than the budget; a plan that took more than one step is applied only
// after a fresh 3.3.2 test on the mesh as it is then. A target not finished is deferred, never
// dropped. Nothing here reads the clock, so a run replays exactly on any machine; the
// microseconds a unit costs are calibrated in bench/ (kWorkUnitsPerMicrosecond).
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <span>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "core/exact_solver.h"
#include "core/plan.h"
#include "core/solver.h"
#include "core/tet_mesh.h"
#include "geom/near_tip.h"
#include "sim/run_log.h"

namespace cautery::sim {

//! Work units a microsecond of solver work does (bench/: the sim_step family's fit of step time
//! against counted units, `us_per_work_unit`; see bench/README "Calibration"). Conservative: on
//! the 1M meshes a unit costs less.
inline constexpr double kWorkUnitsPerMicrosecond = 1.5;

//! The default budget: the solver's share of a 1 ms haptic tick, leaving room for physics.
inline constexpr double kDefaultStepBudgetUs = 100;

//! The default search quota: the exact searches' share of a step (all of them together, those
//! under way and any a new target starts), well under the budget so that the steps that only
//! advance deferred searches stay short (bench/README, 2026-12-21 core2).
inline constexpr double kDefaultSearchQuotaUs = 25;

//! \brief The budget in units for `budget_us` microseconds of solver work (at least 1 for a
//! positive budget); 0 for 0 (no budget: every target is finished in the step that meets it).
//! The solver raises a budget below min_budget_units() to it.
[[nodiscard]] std::size_t budget_units(double budget_us);

//! \brief The smallest budget the solver works with: one exact-search node, the fresh set
//! test and the application of a plan the exact search found (at most options.exact_bound
//! tets), and a new target's least work, so that the oldest deferred target always progresses
//! within a whole budget.
[[nodiscard]] std::size_t min_budget_units(const SolverOptions& options);

//! \brief The smallest search quota: one exact-search node, and the fresh set test of a plan
//! the exact search found.
[[nodiscard]] std::size_t min_search_quota_units(const SolverOptions& options);

//! \brief Runs the removals of a simulation on `mesh`, a step at a time, recording each counted
//! operation in a RunLog (see Operation there).
//!
//! A step first pays for meeting its hits (meet_work()), then gives what is left to the
//! deferred targets whose heuristics or plan are still to run, oldest first (so the oldest one
//! always gets a whole budget and progress is certain), then to
//! the exact searches under way, oldest first, and then to the step's new targets, nearest
//! first: the heuristics get what is left as their work cap (SolverOptions::max_work); when the
//! cap cuts them short and was less than a whole budget, the target is deferred to run them
//! again with a fresh budget (with a whole budget, what they found stands, and in full mode the
//! exact search then looks for a smaller set). All the exact-search work of a step, the
//! searches under way and those the new targets start, and the fresh set test of the plans
//! they found, shares the search quota (and what is left of the budget); a search that does not
//! finish within it is deferred. A target starts only with room for its 3.3.1 test and its
//! removal or classification; a plan found is applied only with room for its tets
//! (apply_work()), else on a later step after a fresh set test; the heuristics look only for
//! plans a whole budget can apply, so no step goes over it. With a budget that never binds,
//! every target is finished where it is met and the removals are those of solve() target by
//! target.
class BudgetedSolver {
   public:
    struct Options {
        SolverOptions solver;
        //! Per step, in work units (core/work_units.h); 0: no budget (and no quota). Raised to
        //! min_budget_units() when smaller.
        std::size_t budget_units = 0;
        bool record_plans = false;  //!< keep every applied plan in the log
        //! The exact searches' work per step, all together (with the fresh set test of the
        //! plans they found), in units; 0: the whole budget. Raised to
        //! min_search_quota_units() when smaller; at most the budget.
        std::size_t search_quota_units = 0;
    };

    BudgetedSolver(TetMesh& mesh, const Options& options, RunLog& log);
    ~BudgetedSolver();
    BudgetedSolver(const BudgetedSolver&) = delete;
    BudgetedSolver& operator=(const BudgetedSolver&) = delete;

    //! \brief One step's removals: the deferred work, then the targets `hits` (nearest first;
    //! dead ones are skipped, as are targets already deferred and unresolved targets whose
    //! neighbourhood has not changed since their last attempt), no new operation once the log
    //! holds `max_operations` (0: no limit). Plans are stamped with `step`; their tets are
    //! appended to `removed`. Returns the units of work done (also logged per step).
    //! \throws SimulationError when a checked plan cannot be applied (a bug).
    std::size_t step(std::int32_t step, std::span<const TetHit> hits, std::size_t max_operations,
                     const Point3& tip, std::vector<TetId>& removed);

    //! True when no target is deferred.
    [[nodiscard]] bool idle() const { return queue_.empty(); }
    [[nodiscard]] std::size_t deferred_now() const { return queue_.size(); }

   private:
    //! A deferred target: its heuristics still to run (no plan), or its exact search under way.
    struct Pending {
        TetId target;
        std::size_t operation = 0;      //!< in log.operations
        bool retry = false;             //!< an attempt at a target already counted unresolved
        std::int32_t first_step = 0;    //!< the step that began this attempt
        Point3 tip;                     //!< where the tip was then
        std::uint64_t start_epoch = 0;  //!< plans applied when it began
        std::uint64_t plan_epoch = 0;   //!< plans applied when its heuristics ran
        bool heuristics_done = false;
        bool classified = false;  //!< its 3.3.1 test (and classification) ran
        Classification classification;
        Plan plan;
        std::unique_ptr<ExactSearch> search;
    };

    [[nodiscard]] bool limited() const { return options_.budget_units > 0; }
    [[nodiscard]] std::size_t left() const;
    void charge(std::size_t units);
    //! Is there room for `units` more this step?
    [[nodiscard]] bool fits(std::size_t units) const;
    //! The units of applying `plan` now (core/work_units.h apply_work(), and the classification
    //! of the deferred targets it takes).
    [[nodiscard]] std::size_t apply_cost(const Plan& plan) const;
    void run_queue(bool heuristics);
    void start(TetId target, bool retry, std::size_t operation);
    //! Runs what `p` still needs within the budget and the search quota; false when it stays
    //! deferred.
    bool work_on(Pending& p);
    void finish(Pending& p);
    void apply(const Pending& p);
    [[nodiscard]] bool needs_retry(TetId target, std::uint64_t last_epoch) const;
    void record(const Pending& p, const Plan& plan);

    TetMesh& mesh_;
    Options options_;
    RunLog& log_;
    std::int32_t step_ = 0;
    std::size_t used_ = 0;         //!< units this step
    std::size_t met_ = 0;          //!< of which meeting its hits
    std::size_t whole_cap_ = 0;    //!< the heuristics' cap of a target first in the step
    std::size_t max_plan_ = 0;     //!< the largest plan the budget can apply (0: no budget)
    std::size_t search_left_ = 0;  //!< of the search quota, this step
    const Point3* tip_ = nullptr;
    std::vector<TetId>* removed_ = nullptr;
    std::deque<std::unique_ptr<Pending>> queue_;
    std::unordered_set<TetId> deferred_;  //!< the targets in queue_
    //! Plans applied so far; each vertex remembers the epoch of the last plan that touched it.
    std::uint64_t epoch_ = 0;
    std::vector<std::uint64_t> vertex_epoch_;
    //! Targets counted as unresolved: the epoch of their last attempt, and their operation.
    struct Unresolved {
        std::uint64_t epoch;
        std::size_t operation;
    };
    std::unordered_map<TetId, Unresolved> unresolved_;
};

}  // namespace cautery::sim
