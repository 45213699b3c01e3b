#include "sim/simulator.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/invariants.h"
#include "core/manifold_validator.h"
#include "geom/conformal_geometry.h"
#include "sim/preemption.h"
#include "sim/tissue_contact.h"

namespace cautery::sim {

namespace {

//! Room for `n` more entries in a log vector, made before a step's clock starts: a vector that
//! grows inside a step would be timed as the step's work (the step-work log doubling to 512 KB
//! at step 65536 was a 900 us step).
template <class V>
void make_room(V& v, std::size_t n) {
    if (v.capacity() - v.size() < n) v.reserve(2 * v.capacity() + n);
}

}  // namespace

Simulator::Simulator(TetMesh& mesh, Device& device, const Trocar& trocar, const SimOptions& options)
    : Simulator(mesh, std::make_unique<NearTipIndex>(mesh), nullptr, device, trocar, options) {}

Simulator::Simulator(TetMesh& mesh, NearTipIndex& index, Device& device, const Trocar& trocar,
                     const SimOptions& options)
    : Simulator(mesh, nullptr, &index, device, trocar, options) {}

Simulator::Simulator(TetMesh& mesh, std::unique_ptr<NearTipIndex> own, NearTipIndex* index,
                     Device& device, const Trocar& trocar, const SimOptions& options)
    : mesh_(mesh),
      device_(device),
      trocar_(trocar),
      options_(options),
      own_index_(std::move(own)),
      index_(own_index_ ? own_index_.get() : index),
      solver_(mesh,
              {options.solver, budget_units(options.step_budget_us), options.record_plans,
               budget_units(options.search_quota_us)},
              log_) {
    if (!(options_.radius > 0) || !std::isfinite(options_.radius))
        throw std::invalid_argument("the cautery radius must be a positive number");
    if (!(options_.step_budget_us >= 0) || !std::isfinite(options_.step_budget_us))
        throw std::invalid_argument("the step budget must be a non-negative number");
    if (!(options_.search_quota_us >= 0) || !std::isfinite(options_.search_quota_us))
        throw std::invalid_argument("the search quota must be a non-negative number");
    if (options_.validate) {
        log_.manifold_after_every_step = true;
        const ManifoldReport r = check_manifold(mesh_.to_data());
        if (!r.ok())
            fail_validation("before the first step: not manifold:\n" + r.summary());
        else if (const std::string c = conformal_summary(mesh_.to_data()); !c.empty())
            fail_validation("before the first step: not conformal:\n" + c);
    }
}

bool Simulator::step() {
    if (done_) return false;
    if ((options_.max_steps > 0 && log_.steps >= options_.max_steps) ||
        (options_.max_operations > 0 && log_.operations.size() >= options_.max_operations))
        session_over_ = true;
    // Whether the machine ran something else during the step (read outside the clock reads):
    // such a step's wall time says more about the machine than about the step.
    make_room(log_.step_work, 1);
    make_room(log_.operations, 256);  // targets a step may count; more only grow it in-step
    if (options_.record_readings) make_room(log_.readings, 1);
    const long switches = involuntary_switches();
    const double cpu0 = thread_cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    if (!session_over_ && !device_.read(reading_)) session_over_ = true;
    if (session_over_ && solver_.idle()) {
        done_ = true;
        return false;
    }
    std::vector<TetId>& removed = removed_;  // scratch: no allocation once grown
    removed.clear();
    hits_.clear();
    if (!session_over_) {
        if (options_.record_readings) log_.readings.push_back(reading_);
        tip_ = trocar_.tip(reading_);
        if (reading_.pedal) {
            if (own_index_) index_->rebuild_if_mostly_dead(mesh_);
            index_->within(tip_, options_.radius, alive_in(mesh_), hits_);
        }
    }
    solver_.step(step_, hits_, options_.max_operations, tip_, removed);
    if (!session_over_) {
        const Point3 shaft = trocar_.direction(reading_.pitch, reading_.yaw);
        const Contact contact = tissue_contact(mesh_, *index_, tip_, shaft);
        const Point3 force = penalty_force(contact, shaft, options_.stiffness);
        device_.command_force(force);
        log_.max_force = std::max(log_.max_force, std::sqrt(dot(force, force)));
    } else {
        ++log_.drain_steps;
    }

    if (!removed.empty()) {
        const std::string broken = check_local_invariants(mesh_, removed);
        if (!broken.empty())
            throw SimulationError("step " + std::to_string(step_) +
                                  ": invariants broken: " + broken);
    }
    const auto t1 = std::chrono::steady_clock::now();
    const double wall_us = std::chrono::duration<double, std::micro>(t1 - t0).count();
    const double cpu_seconds = thread_cpu_seconds() - cpu0;
    const long switched = involuntary_switches() - switches;
    log_.step_time_us.push_back(wall_us);
    log_.step_preempted.push_back(preempted(switched, 1e-6 * wall_us, cpu_seconds) ? 1 : 0);

    if (options_.validate && !removed.empty()) validate_step(removed);
    ++log_.steps;
    ++step_;
    return !done_;
}

void Simulator::validate_step(const std::vector<TetId>& removed) {
    // The validator's own post-removal check, on the raw arrays: with the full check before the
    // first step, this is the full check after every step.
    std::vector<std::uint32_t> changed;
    changed.reserve(removed.size());
    for (TetId t : removed) changed.push_back(t.value());
    const ManifoldReport r = check_manifold_after(mesh_.to_data(), changed);
    if (!r.ok())
        fail_validation("after step " + std::to_string(step_) + ": not manifold:\n" + r.summary());
}

void Simulator::fail_validation(const std::string& what) {
    if (log_.validation_failure.empty()) log_.validation_failure = what;
    log_.manifold_after_every_step = false;
    done_ = true;
}

void Simulator::run(const std::function<void(const Simulator&)>& on_step) {
    while (step())
        if (on_step) on_step(*this);
    finish();
}

void Simulator::finish() {
    if (finished_) return;
    finished_ = true;
    done_ = true;
    if (!options_.validate || log_.manifold_after_every_step == false) return;
    const MeshData data = mesh_.to_data();
    const ManifoldReport r = check_manifold(data);
    if (!r.ok()) {
        fail_validation("after the last step: not manifold:\n" + r.summary());
        return;
    }
    if (const std::string c = conformal_summary(data); !c.empty())
        fail_validation("after the last step: not conformal:\n" + c);
}

}  // namespace cautery::sim
