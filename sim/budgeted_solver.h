// The solver's share of a simulator step, within a counted work budget, so that no step outlasts
// the haptic tick. Work is counted in units: one 3.3.2 set test, or one node of the exact search
// (a node is one set test). The cheap work, 3.3.1 and the paper's heuristics (3.4.2, 3.4.3),
// runs in the step that meets a target; the exact search (full mode's fallback) is resumable and
// goes on over later steps, a quota a step; a plan that took more than one step is applied only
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
//! against counted units; see bench/README "Calibration"). Conservative: a unit costs less.
inline constexpr double kWorkUnitsPerMicrosecond = 0.1;

//! The default budget: the solver's share of a 1 ms haptic tick, leaving room for physics.
inline constexpr double kDefaultStepBudgetUs = 250;

//! \brief The budget in units for `budget_us` microseconds of solver work (at least 1 for a
//! positive budget); 0 for 0 (no budget: every target is finished in the step that meets it).
[[nodiscard]] std::size_t budget_units(double budget_us);

//! \brief Runs the removals of a simulation on `mesh`, a step at a time, recording each counted
//! operation in a RunLog (see Operation there).
//!
//! A step first gives its budget to the deferred targets, oldest first: those whose heuristics
//! are still to run (they come first, so the oldest one always gets a whole budget and progress
//! is certain), then the exact searches, together at most half the budget. Then the step's new
//! targets, nearest first: the heuristics get what is left as their set-test cap; when the cap
//! cuts them short and was less than a whole budget, the target is deferred to run them again
//! with a fresh budget (with a whole budget, what they found stands, and in full mode the exact
//! search then looks for a smaller set). A target whose exact
//! search does not finish in what is left is deferred. Last, the deferred searches get what
//! remains. With a budget that never binds, every target is finished where it is met and the
//! removals are those of solve() target by target.
class BudgetedSolver {
   public:
    struct Options {
        SolverOptions solver;
        std::size_t budget_units = 0;  //!< per step; 0: no budget
        bool record_plans = false;     //!< keep every applied plan in the log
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
        Plan plan;
        std::unique_ptr<ExactSearch> search;
    };

    [[nodiscard]] bool limited() const { return options_.budget_units > 0; }
    [[nodiscard]] std::size_t left() const;
    void charge(std::size_t units);
    void run_queue(bool heuristics, std::size_t exact_quota);
    void start(TetId target, bool retry, std::size_t operation);
    //! Runs what `p` still needs within the budget; false when it stays deferred.
    bool work_on(Pending& p, std::size_t& exact_quota);
    void finish(Pending& p);
    void apply(const Pending& p);
    [[nodiscard]] bool needs_retry(TetId target, std::uint64_t last_epoch) const;
    void record(const Pending& p, const Plan& plan);

    TetMesh& mesh_;
    Options options_;
    RunLog& log_;
    std::int32_t step_ = 0;
    std::size_t used_ = 0;  //!< units this step
    const Point3* tip_ = nullptr;
    std::vector<TetId>* removed_ = nullptr;
    std::deque<Pending> queue_;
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
