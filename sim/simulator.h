// The fixed-time-step surgery loop: one device reading per step; the tip from the trocar
// kinematics; with the pedal down, the alive tets within the cautery radius are handed to the
// solver nearest first and each resolved plan is applied (stamped with the step); a penalty
// force goes back to the device. After every step the cheap invariants must hold; with
// `validate` the independent validator also judges every step.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/classification.h"
#include "core/plan.h"
#include "core/solver.h"
#include "core/tet_mesh.h"
#include "geom/near_tip.h"
#include "sim/device.h"
#include "sim/trocar.h"

namespace cautery::sim {

//! \brief Thrown when a step breaks the mesh's invariants (a bug, never bad input).
class SimulationError : public std::runtime_error {
   public:
    using std::runtime_error::runtime_error;
};

struct SimOptions {
    double radius = 0;               //!< cautery radius, mesh units; must be > 0
    std::size_t max_steps = 0;       //!< 0: until the device's session ends
    std::size_t max_operations = 0;  //!< 0: no limit; else stop once this many are counted
    SolverOptions solver;
    //! Run the independent validator (core/manifold_validator.h) after every step that removed
    //! something, the full check at the start and the end, and geom's conformality check at
    //! the start and the end.
    bool validate = false;
    double stiffness = 1.0;        //!< penalty force per mesh unit of depth
    bool record_readings = false;  //!< keep every device reading (to write a gesture CSV)
    bool record_plans = false;     //!< keep every applied plan with the tip (for tests)
};

//! \brief One counted operation: an attempt at removing a given target tet. A target left
//! unresolved and met again is retried when its neighbourhood has changed, but counted once (as
//! in the paper): when a retry solves it, its operation takes the classification and plan of
//! that retry; see RunLog::retries.
struct Operation {
    TetId target;
    std::int32_t step = 0;
    SingularityKind kind = SingularityKind::none;
    int surface_faces = 0;
    Strategy strategy = Strategy::unresolved;
    std::size_t cardinality = 0;  //!< tets removed (0 when unresolved)
};

//! \brief A plan as applied, with where the tip was.
struct AppliedPlan {
    std::int32_t step = 0;
    Point3 tip;
    TetId target;
    std::vector<TetId> tets;
    bool retry = false;  //!< the plan of a retried (not counted) target
};

struct RunLog {
    std::vector<Operation> operations;
    std::size_t steps = 0;  //!< steps run
    std::size_t removed_tets = 0;
    std::size_t first_unresolved = 0;   //!< operations left unresolved by their first attempt
    std::size_t retries = 0;            //!< attempts at targets already counted as unresolved
    std::size_t retries_resolved = 0;   //!< of which a plan was found and applied
    std::vector<double> step_time_us;   //!< wall time of each step (validation excluded)
    std::size_t step_budget_units = 0;  //!< the work budget of a step (SimOptions), 0: none
    std::size_t steps_over_budget = 0;  //!< steps whose counted work exceeded it
    std::size_t deferred = 0;           //!< operations finished on a later step than their first
    double max_force = 0;
    //! nullopt without validation; else whether every check passed.
    std::optional<bool> manifold_after_every_step;
    std::string validation_failure;     //!< the first failed check, when there was one
    std::vector<DeviceState> readings;  //!< when record_readings
    std::vector<AppliedPlan> plans;     //!< when record_plans
};

//! \brief Runs the loop on `mesh` (which it carves) with readings from `device`.
class Simulator {
   public:
    //! \pre the mesh is manifold (the validator checks it first when options.validate).
    //! \throws std::invalid_argument for radius <= 0.
    Simulator(TetMesh& mesh, Device& device, const Trocar& trocar, const SimOptions& options);
    //! \brief The same with a near-tip index the caller owns (built on this mesh, holding every
    //! tet the run may reach), so that many short runs on one mesh share it (bench/). The
    //! simulator then never rebuilds it: a caller that restores tets between runs keeps it valid.
    Simulator(TetMesh& mesh, NearTipIndex& index, Device& device, const Trocar& trocar,
              const SimOptions& options);

    //! \brief Runs one step. Returns false, doing nothing, once the run is over: the device's
    //! session ended, max_steps or max_operations was reached, or validation failed.
    //! \throws SimulationError when the cheap invariants break.
    bool step();
    //! \brief Steps until the run is over, then finish(). `on_step` is called after each step.
    void run(const std::function<void(const Simulator&)>& on_step = {});
    //! \brief The end-of-run checks (full manifold and conformality when validating).
    void finish();

    [[nodiscard]] const RunLog& log() const { return log_; }
    [[nodiscard]] const TetMesh& mesh() const { return mesh_; }
    [[nodiscard]] const DeviceState& last_reading() const { return reading_; }
    [[nodiscard]] const Point3& tip() const { return tip_; }
    [[nodiscard]] bool done() const { return done_; }

   private:
    Simulator(TetMesh& mesh, std::unique_ptr<NearTipIndex> own, NearTipIndex* index, Device& device,
              const Trocar& trocar, const SimOptions& options);
    void attempt(TetId target, std::vector<TetId>& removed);
    bool needs_retry(TetId target, std::uint64_t last_epoch) const;
    void validate_step(const std::vector<TetId>& removed);
    void fail_validation(const std::string& what);

    TetMesh& mesh_;
    Device& device_;
    Trocar trocar_;
    SimOptions options_;
    std::unique_ptr<NearTipIndex> own_index_;  //!< when the simulator built its own
    NearTipIndex* index_;
    RunLog log_;
    DeviceState reading_;
    Point3 tip_;
    bool done_ = false;
    bool finished_ = false;
    std::int32_t step_ = 0;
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
