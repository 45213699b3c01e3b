#include "sim/simulator.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/invariants.h"
#include "core/manifold_validator.h"
#include "geom/conformal_geometry.h"
#include "sim/tissue_contact.h"

namespace cautery::sim {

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
      vertex_epoch_(mesh.num_vertices(), 0) {
    if (!(options_.radius > 0) || !std::isfinite(options_.radius))
        throw std::invalid_argument("the cautery radius must be a positive number");
    if (options_.validate) {
        log_.manifold_after_every_step = true;
        const ManifoldReport r = check_manifold(mesh_.to_data());
        if (!r.ok())
            fail_validation("before the first step: not manifold:\n" + r.summary());
        else if (const std::string c = conformal_summary(mesh_.to_data()); !c.empty())
            fail_validation("before the first step: not conformal:\n" + c);
    }
}

bool Simulator::needs_retry(TetId target, std::uint64_t last_epoch) const {
    // The solver only reads the stars of the target's vertices and the stars of their
    // vertices; a plan changes those only by removing a tet that contains one of the latter.
    for (VertexId v : mesh_.vertices(target))
        for (TetId t : mesh_.incident_tets(v))
            for (VertexId w : mesh_.vertices(t))
                if (vertex_epoch_[w.value()] > last_epoch) return true;
    return false;
}

void Simulator::attempt(TetId target, std::vector<TetId>& removed) {
    const auto known = unresolved_.find(target);
    const bool retry = known != unresolved_.end();
    if (retry && !needs_retry(target, known->second.epoch)) return;
    const Plan plan = solve(mesh_, target, options_.solver);
    Operation op;
    op.target = target;
    op.step = step_;
    op.kind = plan.classification.kind;
    op.surface_faces = plan.classification.surface_faces;
    op.strategy = plan.strategy;
    op.cardinality = plan.resolved() ? plan.tets.size() : 0;
    if (retry) {
        ++log_.retries;
        known->second.epoch = epoch_;
        if (!plan.resolved()) return;
        ++log_.retries_resolved;
        log_.operations[known->second.operation] = op;  // counted once: its last attempt
        unresolved_.erase(known);
    } else {
        log_.operations.push_back(op);
        if (!plan.resolved()) {
            ++log_.first_unresolved;
            unresolved_.emplace(target, Unresolved{epoch_, log_.operations.size() - 1});
            return;
        }
    }
    if (!apply_plan(mesh_, plan, step_))
        throw SimulationError("step " + std::to_string(step_) + ": the plan for tet " +
                              std::to_string(target.value()) + " could not be applied");
    ++epoch_;
    for (TetId t : plan.tets) {
        for (VertexId v : mesh_.vertices(t)) vertex_epoch_[v.value()] = epoch_;
        removed.push_back(t);
    }
    log_.removed_tets += plan.tets.size();
    if (options_.record_plans) log_.plans.push_back({step_, tip_, target, plan.tets, retry});
}

bool Simulator::step() {
    if (done_) return false;
    if ((options_.max_steps > 0 && log_.steps >= options_.max_steps) ||
        (options_.max_operations > 0 && log_.operations.size() >= options_.max_operations)) {
        done_ = true;
        return false;
    }
    const auto t0 = std::chrono::steady_clock::now();
    if (!device_.read(reading_)) {
        done_ = true;
        return false;
    }
    if (options_.record_readings) log_.readings.push_back(reading_);
    tip_ = trocar_.tip(reading_);
    const Point3 shaft = trocar_.direction(reading_.pitch, reading_.yaw);

    std::vector<TetId> removed;
    if (reading_.pedal) {
        if (own_index_) index_->rebuild_if_mostly_dead(mesh_);
        for (const TetHit& hit : index_->within(tip_, options_.radius, mesh_)) {
            if (options_.max_operations > 0 && log_.operations.size() >= options_.max_operations)
                break;
            if (mesh_.alive(hit.tet))
                attempt(hit.tet, removed);  // an earlier plan may have taken it
        }
    }
    const Contact contact = tissue_contact(mesh_, *index_, tip_, shaft);
    const Point3 force = penalty_force(contact, shaft, options_.stiffness);
    device_.command_force(force);
    log_.max_force = std::max(log_.max_force, std::sqrt(dot(force, force)));

    if (!removed.empty()) {
        const std::string broken = check_local_invariants(mesh_, removed);
        if (!broken.empty())
            throw SimulationError("step " + std::to_string(step_) +
                                  ": invariants broken: " + broken);
    }
    const auto t1 = std::chrono::steady_clock::now();
    log_.step_time_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());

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
