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
#include <vector>

#include "core/classification.h"
#include "core/plan.h"
#include "core/solver.h"
#include "core/tet_mesh.h"
#include "geom/near_tip.h"
#include "sim/budgeted_solver.h"
#include "sim/device.h"
#include "sim/run_log.h"
#include "sim/trocar.h"

namespace cautery::sim {

struct SimOptions {
    double radius = 0;               //!< cautery radius, mesh units; must be > 0
    std::size_t max_steps = 0;       //!< 0: until the device's session ends
    std::size_t max_operations = 0;  //!< 0: no limit; else stop once this many are counted
    SolverOptions solver;
    //! The solver's work budget per step, in microseconds, converted to counted work units
    //! (budget_units()); 0: no budget (every target finished in the step that meets it).
    double step_budget_us = kDefaultStepBudgetUs;
    //! Of that budget, the exact searches' share per step (all of them together), in
    //! microseconds, converted likewise; 0: the whole budget.
    double search_quota_us = kDefaultSearchQuotaUs;
    //! Run the independent validator (core/manifold_validator.h) after every step that removed
    //! something, the full check at the start and the end, and geom's conformality check at
    //! the start and the end.
    bool validate = false;
    double stiffness = 1.0;        //!< penalty force per mesh unit of depth
    bool record_readings = false;  //!< keep every device reading (to write a gesture CSV)
    bool record_plans = false;     //!< keep every applied plan with the tip (for tests)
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

    //! \brief Runs one step. Once the device's session has ended, or max_steps or max_operations
    //! was reached, steps go on without readings (drain steps: no new target, no force) while
    //! deferred targets remain. Returns false, doing nothing, once the run is over: that, and
    //! nothing deferred, or validation failed.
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
    bool session_over_ = false;  //!< no more readings: only deferred work is left
    BudgetedSolver solver_;
    std::vector<TetHit> hits_;    //!< scratch: this step's targets
    std::vector<TetId> removed_;  //!< scratch: the tets this step removed
};

}  // namespace cautery::sim
