// What a simulation run records: its counted operations (the unit of the paper's tables), the
// plans it applied, the work and time of every step. Written by the simulator and its budgeted
// solver, read by the report.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/classification.h"
#include "core/geometry.h"
#include "core/plan.h"
#include "sim/device.h"

namespace cautery::sim {

//! \brief Thrown when a step breaks the mesh's invariants (a bug, never bad input).
class SimulationError : public std::runtime_error {
   public:
    using std::runtime_error::runtime_error;
};

//! \brief One counted operation: an attempt at removing a given target tet. A target left
//! unresolved and met again is retried when its neighbourhood has changed, but counted once (as
//! in the paper): when a retry solves it, its operation takes the classification and plan of
//! that retry; see RunLog::retries. A target whose work spans several steps (deferred) is
//! counted by its final outcome. One that another target's plan removes while it is deferred is
//! `taken`: solved (the tet is gone and the mesh manifold), with that plan's strategy, but no
//! tets of its own (cardinality 0, left out of the mean cardinalities).
struct Operation {
    TetId target;
    std::int32_t step = 0;           //!< the step that first met it
    std::int32_t finished_step = 0;  //!< the step that settled its outcome
    SingularityKind kind = SingularityKind::none;
    int surface_faces = 0;
    Strategy strategy = Strategy::unresolved;
    std::size_t cardinality = 0;  //!< tets removed (0 when unresolved or taken)
    bool taken = false;
};

//! \brief A plan as applied (at `step`), with where the tip was when its target was met (a
//! deferred target's plan is applied on a later step).
struct AppliedPlan {
    std::int32_t step = 0;
    Point3 tip;
    TetId target;
    std::vector<TetId> tets;
    bool retry = false;  //!< the plan of a retried (not counted) target
};

struct RunLog {
    std::vector<Operation> operations;
    std::size_t steps = 0;        //!< steps run (drain steps included)
    std::size_t drain_steps = 0;  //!< steps after the session, finishing deferred targets
    std::size_t removed_tets = 0;
    std::size_t first_unresolved = 0;  //!< operations left unresolved by their first attempt
    std::size_t retries = 0;           //!< attempts at targets already counted as unresolved
    std::size_t retries_resolved = 0;  //!< of which a plan was found and applied
    std::vector<double> step_time_us;  //!< wall time of each step (validation excluded)
    //! Per step: whether the machine took the CPU away from the thread during it: another
    //! process ran (an involuntary context switch), or the thread's CPU time fell short of the
    //! step's wall time by more than 50 us (a VM's vCPU descheduled, which no switch shows).
    std::vector<char> step_preempted;
    std::vector<std::uint32_t> step_work;  //!< counted work units of each step
    std::size_t step_budget_units = 0;     //!< the work budget of a step (SimOptions), 0: none
    std::size_t search_quota_units = 0;    //!< of which the exact searches' (0: no budget)
    std::size_t steps_over_budget = 0;     //!< steps whose counted work exceeded it
    std::size_t deferred = 0;  //!< attempts finished on a later step than the one that began them
    std::size_t taken = 0;     //!< deferred targets removed meanwhile by another target's plan
    std::size_t stale_plans = 0;  //!< deferred plans refused by the fresh check (solved again)
    //! Targets whose heuristics a whole step's budget cut short: what they had found stands (a
    //! set that passed 3.3.2, maybe larger than the minimum), or the exact search follows.
    std::size_t cut_short = 0;
    double max_force = 0;
    //! nullopt without validation; else whether every check passed.
    std::optional<bool> manifold_after_every_step;
    std::string validation_failure;     //!< the first failed check, when there was one
    std::vector<DeviceState> readings;  //!< when record_readings
    std::vector<AppliedPlan> plans;     //!< when record_plans
};

}  // namespace cautery::sim
