// The removal engine of the fuzz targets. Everything it judges with is independent of the
// fast path: the alive record is its own, the region handed to the validator is cut from the
// raw arrays with its own incidence, and the verdict is core/manifold_validator.h's.
#include "fuzz/removal_harness.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <utility>

#include "core/classification.h"
#include "core/invariants.h"
#include "core/manifold_validator.h"
#include "core/removability.h"
#include "fuzz/failure.h"

namespace cautery::fuzz {

namespace {

std::string tet_list(std::span<const TetId> tets) {
    std::string s = "{";
    for (std::size_t i = 0; i < tets.size(); ++i) {
        if (i > 0) s += ",";
        if (i == 12) {
            s += "... " + std::to_string(tets.size()) + " tets";
            break;
        }
        s += std::to_string(tets[i].value());
    }
    return s + "}";
}

}  // namespace

FullCheck full_check_from_env(FullCheck fallback) {
    const char* env = std::getenv("CAUTERY_FUZZ_FULL_CHECK");
    if (env == nullptr) return fallback;
    const std::string v(env);
    if (v == "whole") return FullCheck::whole;
    if (v == "region") return FullCheck::region;
    return fallback;
}

SolverOptions solver_options_from_byte(std::uint8_t b) {
    static constexpr int kDepths[4] = {10, 1, 3, 30};
    // Exact fallback off by default: it dominates the cost of an unresolvable tet, and
    // differential_solver is where the exact search is exercised.
    static constexpr int kBounds[4] = {0, 2, 4, 6};
    SolverOptions o;
    o.mode = (b & 1) ? SolverMode::paper : SolverMode::full;
    o.criterion = (b & 2) ? Criterion::volume : Criterion::cardinality;
    o.extended_paths = (b & 4) == 0;
    o.restrict_to_target_vertices = (b & 8) == 0;
    o.max_path_depth = kDepths[(b >> 4) & 3];
    o.exact_bound = kBounds[(b >> 6) & 3];
    o.exact_node_limit = 300;  // enough for small sets; an unresolvable tet stays cheap
    return o;
}

SolverOptions default_fuzz_options() { return solver_options_from_byte(0); }

std::string describe(const SolverOptions& o) {
    return std::string("mode=") + (o.mode == SolverMode::paper ? "paper" : "full") +
           " criterion=" + (o.criterion == Criterion::volume ? "volume" : "cardinality") +
           " extended_paths=" + (o.extended_paths ? "1" : "0") +
           " restrict=" + (o.restrict_to_target_vertices ? "1" : "0") +
           " depth=" + std::to_string(o.max_path_depth) +
           " exact_bound=" + std::to_string(o.exact_bound) +
           " exact_nodes=" + std::to_string(o.exact_node_limit);
}

RemovalHarness::RemovalHarness(const FuzzMesh& base, FullCheck full_check)
    : base_(base), full_check_(full_check), mesh_(base.mesh) {
    alive_.assign(base_.data.tets.size(), 1);
    alive_count_ = base_.data.tets.size();
    scratch_.points = base_.data.points;
    tet_mark_.assign(base_.data.tets.size(), 0);
    vertex_mark_.assign(base_.data.points.size(), 0);
    const char* sabotage = std::getenv("CAUTERY_FUZZ_SABOTAGE");
    sabotage_ = sabotage != nullptr && std::string(sabotage) == "raw-remove";
}

void RemovalHarness::begin_op(std::string description) {
    ++op_index_;
    op_ = std::move(description);
}

void RemovalHarness::fail(const std::string& invariant, const std::string& detail) const {
    report_and_abort("invariant broken: " + invariant + "\nmesh: " + base_.name + " (" +
                     std::to_string(base_.data.tets.size()) + " tets, " +
                     std::to_string(alive_count_) + " alive; TetGen families from " +
                     mesh_source() + ")\noperation #" + std::to_string(op_index_) + ": " + op_ +
                     "\n" + detail);
}

std::string RemovalHarness::summary() const {
    return base_.name + ": " + std::to_string(op_index_) + " operations, " +
           std::to_string(base_.data.tets.size() - alive_count_) + " of " +
           std::to_string(base_.data.tets.size()) + " tets removed, " +
           std::to_string(unresolved_) + " unresolved solves, " + std::to_string(applied_.size()) +
           " removals in effect";
}

TetId RemovalHarness::kth_alive(std::size_t k) const {
    if (alive_count_ == 0) return kNoTet;
    k %= alive_count_;
    for (std::size_t t = 0; t < alive_.size(); ++t)
        if (alive_[t] && k-- == 0) return TetId(static_cast<std::uint32_t>(t));
    return kNoTet;
}

void RemovalHarness::set_alive(TetId t, bool alive) {
    char& a = alive_[t.value()];
    if (static_cast<bool>(a) == alive)
        fail("harness record",
             "tet " + std::to_string(t.value()) + " is already " + (alive ? "alive" : "dead"));
    a = alive ? 1 : 0;
    alive_count_ = alive ? alive_count_ + 1 : alive_count_ - 1;
}

void RemovalHarness::next_epoch() {
    if (++epoch_ == 0) {  // wrapped: clear the stamps
        std::fill(tet_mark_.begin(), tet_mark_.end(), 0);
        std::fill(vertex_mark_.begin(), vertex_mark_.end(), 0);
        epoch_ = 1;
    }
}

std::string RemovalHarness::region_problems(std::span<const TetId> tets) {
    next_epoch();
    std::vector<std::uint32_t> vertices;
    for (TetId t : tets)
        for (std::uint32_t v : base_.data.tets[t.value()])
            if (vertex_mark_[v] != epoch_) {
                vertex_mark_[v] = epoch_;
                vertices.push_back(v);
            }
    return region_problems_at(vertices);
}

std::string RemovalHarness::region_problems_at(const std::vector<std::uint32_t>& vertices) {
    next_epoch();
    // Every alive tet around those vertices: all a vertex's link and its edges' fans depend on.
    scratch_.tets.clear();
    for (std::uint32_t v : vertices)
        for (std::uint32_t t : base_.tets_of_vertex[v])
            if (alive_[t] && tet_mark_[t] != epoch_) {
                tet_mark_[t] = epoch_;
                scratch_.tets.push_back(base_.data.tets[t]);
            }
    const ManifoldReport report = check_manifold_around(scratch_, vertices);
    return report.ok() ? std::string() : report.summary();
}

void RemovalHarness::check_after_change(std::span<const TetId> tets, const char* what,
                                        bool region_checked) {
    for (TetId t : tets)
        if (mesh_.alive(t) != static_cast<bool>(alive_[t.value()]))
            fail("alive flags",
                 std::string(what) + ": TetMesh says tet " + std::to_string(t.value()) + " is " +
                     (mesh_.alive(t) ? "alive" : "dead") + ", the harness says otherwise");
    if (mesh_.num_alive_tets() != alive_count_)
        fail("alive count", std::string(what) + ": TetMesh counts " +
                                std::to_string(mesh_.num_alive_tets()) + ", the harness " +
                                std::to_string(alive_count_));
    if (auto e = check_local_invariants(mesh_, tets); !e.empty())
        fail("local invariants (core/invariants.h)",
             std::string(what) + " " + tet_list(tets) + ": " + e);
    if (!region_checked && deferred_region_ != nullptr)
        deferred_region_->insert(deferred_region_->end(), tets.begin(), tets.end());
    else if (!region_checked)
        if (auto r = region_problems(tets); !r.empty())
            fail("manifold (independent validator, touched region)",
                 std::string(what) + " " + tet_list(tets) + " left:\n" + r);
    for (TetId t : tets)
        for (std::uint32_t v : base_.data.tets[t.value()]) touched_since_full_.push_back(v);
}

void RemovalHarness::remove_raw(std::span<const TetId> tets) {
    for (TetId t : tets) {
        mesh_.remove(t, step_);
        set_alive(t, false);
    }
    ++step_;
}

void RemovalHarness::restore_raw(std::span<const TetId> tets) {
    for (TetId t : tets) {
        mesh_.restore(t);
        set_alive(t, true);
    }
}

void RemovalHarness::check_plan(const Plan& plan, TetId target, const SolverOptions& options) {
    const std::string where = "solve(" + std::to_string(target.value()) + ", " + describe(options) +
                              ") -> " + to_string(plan.strategy) + " " + tet_list(plan.tets);
    if (plan.target != target) fail("plan target", where);
    const bool single_ok = is_removable(mesh_, target);
    if ((plan.classification.kind == SingularityKind::none) != single_ok)
        fail("classification agrees with 3.3.1",
             where + ": classified " + to_string(plan.classification.kind) + ", is_removable " +
                 (single_ok ? "yes" : "no"));
    if (!plan.resolved()) {
        if (!plan.tets.empty()) fail("unresolved plan is empty", where);
        if (single_ok) fail("a removable tet is resolved", where);
        return;
    }
    if (plan.tets.empty()) fail("resolved plan is not empty", where);
    if (!std::is_sorted(plan.tets.begin(), plan.tets.end()) ||
        std::adjacent_find(plan.tets.begin(), plan.tets.end()) != plan.tets.end())
        fail("plan tets sorted and distinct", where);
    if (!std::binary_search(plan.tets.begin(), plan.tets.end(), target))
        fail("plan contains its target", where);
    for (TetId t : plan.tets)
        if (t.value() >= alive_.size() || !alive_[t.value()])
            fail("plan tets are alive", where + ": tet " + std::to_string(t.value()));
    if (options.restrict_to_target_vertices) {
        const auto& tv = base_.data.tets[target.value()];
        for (TetId t : plan.tets) {
            const auto& tt = base_.data.tets[t.value()];
            const bool near = std::any_of(tt.begin(), tt.end(), [&](std::uint32_t v) {
                return std::find(tv.begin(), tv.end(), v) != tv.end();
            });
            if (!near)
                fail("plan restricted to the target's vertices (3.4)",
                     where + ": tet " + std::to_string(t.value()) +
                         " shares no vertex with the target");
        }
    }
    if (options.mode == SolverMode::paper && plan.strategy == Strategy::exact)
        fail("paper mode never uses the exact solver", where);
    if (plan.strategy == Strategy::single && (plan.tets.size() != 1 || !single_ok))
        fail("a 'single' plan is the removable target alone", where);
    if (!is_removable_set(mesh_, plan.tets)) fail("plan passes the 3.3.2 set test", where);
}

Plan RemovalHarness::remove_with_solver(TetId target, const SolverOptions& options) {
    if (sabotage_) {  // self-test: remove the target alone, whatever it breaks
        const TetId one[1] = {target};
        remove_raw(one);
        check_after_change(one, "sabotaged removal");
        applied_.push_back({target});
        return {};
    }
    Plan plan = solve(mesh_, target, options);
    check_plan(plan, target, options);
    if (!plan.resolved()) {
        ++unresolved_;
        return plan;
    }
    if (!apply_plan(mesh_, plan, step_))
        fail("apply_plan applies a fresh resolved plan", tet_list(plan.tets));
    for (TetId t : plan.tets) set_alive(t, false);
    ++step_;
    check_after_change(plan.tets, (std::string("plan (") + to_string(plan.strategy) + ")").c_str());
    applied_.push_back(plan.tets);
    return plan;
}

void RemovalHarness::cautery(const Point3& centre, double radius, const SolverOptions& options,
                             std::size_t max_tets) {
    // Brute force over every alive tet: the centroid within the radius.
    std::vector<std::pair<double, std::uint32_t>> hit;
    const double r2 = radius * radius;
    const auto& pts = base_.data.points;
    for (std::size_t t = 0; t < alive_.size(); ++t) {
        if (!alive_[t]) continue;
        const auto& v = base_.data.tets[t];
        const Point3 c = 0.25 * (pts[v[0]] + pts[v[1]] + pts[v[2]] + pts[v[3]]);
        const double d2 = squared_distance(c, centre);
        if (d2 <= r2) hit.emplace_back(d2, static_cast<std::uint32_t>(t));
    }
    std::sort(hit.begin(), hit.end());
    if (hit.size() > max_tets) hit.resize(max_tets);
    // One operation: the plans are checked one by one (plan, local invariants, alive record),
    // the independent validator runs once over everything the step removed.
    std::vector<TetId> removed;
    deferred_region_ = &removed;
    for (const auto& [d2, t] : hit)
        if (alive_[t]) remove_with_solver(TetId(t), options);
    deferred_region_ = nullptr;
    if (!removed.empty())
        if (auto r = region_problems(removed); !r.empty())
            fail("manifold (independent validator, touched region)",
                 "the cautery step's plans " + tet_list(removed) + " left:\n" + r);
}

void RemovalHarness::remove_single(TetId t) {
    const bool removable = is_removable(mesh_, t);
    const TetId one[1] = {t};
    remove_raw(one);
    if (auto e = check_local_invariants(mesh_, one); !e.empty())
        fail("local invariants (core/invariants.h)",
             "single removal of " + std::to_string(t.value()) + ": " + e);
    const std::string verdict = region_problems(one);
    if (removable && !verdict.empty())
        fail("3.3.1 is_removable agrees with the validator",
             "is_removable(" + std::to_string(t.value()) + ") = yes, but the removal leaves:\n" +
                 verdict);
    if (!removable && verdict.empty())
        fail("3.3.1 is_removable agrees with the validator",
             "is_removable(" + std::to_string(t.value()) +
                 ") = no, but the validator accepts the removal");
    if (removable) {
        check_after_change(one, "single removal", true);
        applied_.push_back({t});
    } else {
        restore_raw(one);
        check_after_change(one, "single removal undone");
    }
}

void RemovalHarness::remove_batch(std::vector<TetId> tets) {
    std::sort(tets.begin(), tets.end());
    tets.erase(std::unique(tets.begin(), tets.end()), tets.end());
    if (tets.empty()) return;
    const bool removable = is_removable_set(mesh_, tets);
    const SetTestResult detail = test_removable_set(mesh_, tets);
    const std::string what = "set " + tet_list(tets);
    if (detail.removable != removable)
        fail("is_removable_set agrees with test_removable_set", what);
    if (!removable && detail.bad_vertices.empty() && detail.bad_edges.empty())
        fail("a rejected set names what fails", what);
    remove_raw(tets);
    if (auto e = check_local_invariants(mesh_, tets); !e.empty())
        fail("local invariants (core/invariants.h)", "batch removal of " + what + ": " + e);
    const std::string verdict = region_problems(tets);
    if (removable && !verdict.empty())
        fail("3.3.2 is_removable_set agrees with the validator",
             what + ": the set test says removable, but the removal leaves:\n" + verdict);
    if (!removable && verdict.empty())
        fail("3.3.2 is_removable_set agrees with the validator",
             what + ": the set test says not removable, but the validator accepts the removal");
    if (removable) {
        check_after_change(tets, "batch removal", true);
        applied_.push_back(std::move(tets));
    } else {
        restore_raw(tets);
        check_after_change(tets, "batch removal undone");
    }
}

void RemovalHarness::undo() {
    if (applied_.empty()) return;
    Plan plan;
    plan.tets = std::move(applied_.back());
    applied_.pop_back();
    undo_plan(mesh_, plan);
    for (TetId t : plan.tets) set_alive(t, true);
    check_after_change(plan.tets, "undo");
}

bool RemovalHarness::validator_accepts_removal(std::span<const TetId> tets) {
    remove_raw(tets);
    const bool ok = region_problems(tets).empty();
    restore_raw(tets);
    if (auto e = check_local_invariants(mesh_, tets); !e.empty())
        fail("local invariants (core/invariants.h)",
             "after a trial removal of " + tet_list(tets) + ": " + e);
    return ok;
}

void RemovalHarness::full_check(bool final_check) {
    for (std::size_t t = 0; t < alive_.size(); ++t)
        if (mesh_.alive(TetId(static_cast<std::uint32_t>(t))) != static_cast<bool>(alive_[t]))
            fail("alive flags",
                 "full check: tet " + std::to_string(t) + " differs from the harness's record");
    if (mesh_.num_alive_tets() != alive_count_) fail("alive count", "full check");
    // O(n); in region mode the local checks after each operation already covered every
    // touched tet, so the whole-mesh pass runs once, at the end.
    if (final_check || full_check_ == FullCheck::whole)
        if (auto e = check_all_invariants(mesh_); !e.empty())
            fail("all invariants (core/invariants.h check_all_invariants)", e);
    if (full_check_ == FullCheck::whole) {
        const MeshData data = mesh_.to_data();
        if (data.tets != base_.data.tets || data.removed_at.size() != alive_.size())
            fail("to_data keeps every tet", "full check");
        for (std::size_t t = 0; t < alive_.size(); ++t)
            if ((data.removed_at[t] < 0) != static_cast<bool>(alive_[t]))
                fail("to_data removed_at",
                     "tet " + std::to_string(t) + " differs from the harness's record");
        const ManifoldReport report = check_manifold(data);
        if (!report.ok()) fail("manifold (independent validator, whole mesh)", report.summary());
    } else if (final_check && !touched_since_full_.empty()) {
        // Every vertex touched during the input, as one region. (In between, the checks after
        // each operation have validated every vertex after its last change already.)
        std::sort(touched_since_full_.begin(), touched_since_full_.end());
        touched_since_full_.erase(
            std::unique(touched_since_full_.begin(), touched_since_full_.end()),
            touched_since_full_.end());
        if (auto r = region_problems_at(touched_since_full_); !r.empty())
            fail("manifold (independent validator, all touched regions)", r);
    }
    if (final_check || full_check_ == FullCheck::whole) touched_since_full_.clear();
}

}  // namespace cautery::fuzz
