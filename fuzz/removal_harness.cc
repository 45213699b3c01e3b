// The removal engine of the fuzz targets. Everything it judges with is independent of the
// fast path: the record of which tets are alive is its own (raw arrays, updated tet by tet), and
// the verdict is core/manifold_validator.h's check_manifold_after on that record.
#include "fuzz/removal_harness.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <utility>

#include "core/classification.h"
#include "core/invariants.h"
#include "core/removability.h"
#include "core/text.h"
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

const char* kind_name(OpKind k) {
    switch (k) {
        case OpKind::remove_kth: return "remove";
        case OpKind::cautery: return "cautery";
        case OpKind::batch: return "batch";
        case OpKind::single: return "single";
        case OpKind::undo: return "undo";
    }
    return "?";
}

//! The centre and radius a cautery operation's bytes mean on a mesh's bounding box.
std::pair<Point3, double> cautery_sphere(const FuzzMesh& base, const RemovalOp& op) {
    const double fx = op.xyzr[0] / 255.0, fy = op.xyzr[1] / 255.0, fz = op.xyzr[2] / 255.0;
    const double fr = (1 + op.xyzr[3]) / 256.0;
    const Point3 d = base.hi - base.lo;
    const Point3 c{base.lo.x + fx * d.x, base.lo.y + fy * d.y, base.lo.z + fz * d.z};
    return {c, fr * 0.25 * std::sqrt(dot(d, d))};
}

}  // namespace

FullCheck full_check_from_env(FullCheck fallback) {
    const char* env = std::getenv("CAUTERY_FUZZ_FULL_CHECK");
    if (env == nullptr) return fallback;
    const std::string v(env);
    if (v == "whole") return FullCheck::whole;
    if (v == "region") return FullCheck::region;
    if (v == "local") return FullCheck::local;
    return fallback;
}

bool explain_rejections(std::span<const std::uint8_t> input, bool replay) {
    static const int forced = [] {  // 1: all, 0: none, -1: the build's default
        const char* env = std::getenv("CAUTERY_FUZZ_EXPLAIN");
        if (env == nullptr) return -1;
        const std::string v(env);
        return v == "all" ? 1 : v == "none" ? 0 : -1;
    }();
    if (forced >= 0) return forced == 1;
    if (replay) return true;
    std::uint32_t h = 2166136261u;  // FNV-1a
    for (const std::uint8_t b : input) h = (h ^ b) * 16777619u;
    return h % 8 == 0;
}

SolverOptions solver_options_from_byte(std::uint8_t b, bool exact) {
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
    o.exact_bound = exact ? kBounds[(b >> 6) & 3] : 0;
    // Without the exact search the same bits give the solve the counted budgets a real-time
    // caller gives it (sim/budgeted_solver.h): none; the simulator's default step budget as the
    // work cap (100 us at 1.5 units a microsecond, SolverOptions::max_work); two set tests
    // (max_set_tests); a small work cap with ten set tests and plans of at most six tets
    // (max_plan_tets), the three caps at once.
    if (!exact) {
        struct Caps {
            std::size_t work, set_tests, plan_tets;
        };
        static constexpr Caps kCaps[4] = {{0, 0, 0}, {150, 0, 0}, {0, 2, 0}, {40, 10, 6}};
        const Caps& c = kCaps[(b >> 6) & 3];
        o.max_work = c.work;
        o.max_set_tests = c.set_tests;
        o.max_plan_tets = c.plan_tets;
    }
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
           " exact_nodes=" + std::to_string(o.exact_node_limit) +
           " max_set_tests=" + std::to_string(o.max_set_tests) +
           " max_work=" + std::to_string(o.max_work) +
           " max_plan_tets=" + std::to_string(o.max_plan_tets);
}

void RemovalHarness::reset(const FuzzMesh& base, FullCheck full_check) {
    base_ = &base;
    full_check_ = full_check;
    limits_ = {};
    mesh_ = base.mesh;  // copy-assignment: the vectors keep their storage
    record_.points = base.data.points;
    record_.tets = base.data.tets;
    record_.removed_at.assign(base.data.tets.size(), -1);
    alive_count_ = base.data.tets.size();
    applied_tets_.clear();
    applied_ends_.clear();
    touched_.clear();
    deferred_.clear();
    deferring_ = false;
    step_ = 0;
    op_index_ = 0;
    unresolved_ = 0;
    explain_ = false;
    cross_checks_ = false;
    const char* sabotage = std::getenv("CAUTERY_FUZZ_SABOTAGE");
    sabotage_ = sabotage != nullptr && std::string(sabotage) == "raw-remove";
}

void RemovalHarness::begin_op(const char* label, const RemovalOp& op, std::span<const TetId> tets) {
    LoggedOp& entry = log_[op_index_ % kLogCapacity];
    ++op_index_;
    entry.label = label;
    entry.op = op;
    entry.num_tets = static_cast<std::uint8_t>(std::min(tets.size(), kMaxBatch));
    std::copy_n(tets.begin(), entry.num_tets, entry.tets.begin());
}

SolverOptions RemovalHarness::options_of(const RemovalOp& op) const {
    return solver_options_from_byte(op.options, limits_.exact);
}

std::string RemovalHarness::describe_op(const LoggedOp& e) const {
    const RemovalOp& op = e.op;
    std::string s = e.label;
    const auto tets = [&] {
        std::string t;
        for (std::size_t i = 0; i < e.num_tets; ++i) {
            if (i > 0) t += ',';
            t += std::to_string(e.tets[i].value());
        }
        return t;
    };
    if (std::string(e.label) == "final full check" || std::string(e.label) == "undo") return s;
    switch (op.kind) {
        case OpKind::remove_kth:
            s += " alive tet #" + std::to_string(op.k[0]) + " (tet " + tets() + ") with " +
                 describe(options_of(op));
            break;
        case OpKind::cautery: {
            const auto [c, r] = cautery_sphere(*base_, op);
            s += " at (" + std::to_string(c.x) + "," + std::to_string(c.y) + "," +
                 std::to_string(c.z) + ") radius " + std::to_string(r) + " with " +
                 describe(options_of(op));
            break;
        }
        case OpKind::batch:
            s += " of alive tets #";
            for (std::size_t i = 0; i < op.count; ++i) {
                if (i > 0) s += ',';
                s += std::to_string(op.k[i]);
            }
            s += " (tets " + tets() + ")";
            break;
        case OpKind::single:
            s += " alive tet #" + std::to_string(op.k[0]) + " (tet " + tets() + ")";
            break;
        case OpKind::undo: break;
    }
    return s;
}

void RemovalHarness::fail(const std::string& invariant, const std::string& detail) const {
    std::string ops;
    const std::size_t first = op_index_ > kLogCapacity ? op_index_ - kLogCapacity : 0;
    if (first > 0) ops += "  (" + std::to_string(first) + " earlier operations not kept)\n";
    for (std::size_t i = first; i + 1 < op_index_; ++i)
        ops += "  #" + std::to_string(i + 1) + " " + describe_op(log_[i % kLogCapacity]) + "\n";
    const std::string current = op_index_ == 0
                                    ? std::string("(none)")
                                    : "#" + std::to_string(op_index_) + ": " +
                                          describe_op(log_[(op_index_ - 1) % kLogCapacity]);
    report_and_abort("invariant broken: " + invariant + "\nmesh: " + base_->name + " (" +
                     std::to_string(base_->data.tets.size()) + " tets, " +
                     std::to_string(alive_count_) + " alive; TetGen families from " +
                     mesh_source() + ")\noperations before it:\n" + ops + "operation " + current +
                     "\n" + detail);
}

std::string RemovalHarness::summary() const {
    return base_->name + ": " + std::to_string(op_index_) + " operations, " +
           std::to_string(base_->data.tets.size() - alive_count_) + " of " +
           std::to_string(base_->data.tets.size()) + " tets removed, " +
           std::to_string(unresolved_) + " unresolved solves, " +
           std::to_string(applied_ends_.size()) + " removals in effect";
}

TetId RemovalHarness::kth_alive(std::size_t k) const {
    if (alive_count_ == 0) return kNoTet;
    k %= alive_count_;
    const auto& removed = record_.removed_at;
    for (std::size_t t = 0; t < removed.size(); ++t)
        if (removed[t] < 0 && k-- == 0) return TetId(static_cast<std::uint32_t>(t));
    return kNoTet;
}

void RemovalHarness::set_alive(TetId t, bool alive) {
    std::int32_t& r = record_.removed_at[t.value()];
    if ((r < 0) == alive)
        fail("harness record",
             "tet " + std::to_string(t.value()) + " is already " + (alive ? "alive" : "dead"));
    r = alive ? -1 : step_;
    alive_count_ = alive ? alive_count_ + 1 : alive_count_ - 1;
}

bool RemovalHarness::validates(std::span<const TetId> tets) {
    changed_.clear();
    for (TetId t : tets) changed_.push_back(t.value());
    return is_manifold_after(record_, changed_);
}

ManifoldReport RemovalHarness::validate(std::span<const TetId> tets) {
    changed_.clear();
    for (TetId t : tets) changed_.push_back(t.value());
    return check_manifold_after(record_, changed_);
}

void RemovalHarness::check_local(std::span<const TetId> tets, const char* what) {
    for (TetId t : tets) {
        if (mesh_.alive(t) != alive_in_record(t))
            fail("alive flags",
                 std::string(what) + ": TetMesh says tet " + std::to_string(t.value()) + " is " +
                     (mesh_.alive(t) ? "alive" : "dead") + ", the harness says otherwise");
        // The stamp: the step the harness removed it at (apply_plan and remove take the step;
        // the record keeps the same one), kAlive once restored.
        const std::int32_t stamp = record_.removed_at[t.value()];
        if (mesh_.removed_at(t) != (stamp < 0 ? TetMesh::kAlive : stamp))
            fail("removal stamps", cat(what, ": TetMesh stamps tet ", t.value(), " with ",
                                       mesh_.removed_at(t), ", the harness's record with ", stamp));
    }
    if (mesh_.num_alive_tets() != alive_count_)
        fail("alive count", std::string(what) + ": TetMesh counts " +
                                std::to_string(mesh_.num_alive_tets()) + ", the harness " +
                                std::to_string(alive_count_));
    if (auto e = check_local_invariants(mesh_, tets); !e.empty())
        fail("local invariants (core/invariants.h)",
             std::string(what) + " " + tet_list(tets) + ": " + e);
}

void RemovalHarness::check_after_change(std::span<const TetId> tets, const char* what,
                                        bool judged) {
    check_local(tets, what);
    if (!judged && deferring_) {
        deferred_.insert(deferred_.end(), tets.begin(), tets.end());
    } else if (!judged && !validates(tets)) {
        fail("manifold (independent validator, touched region)",
             std::string(what) + " " + tet_list(tets) + " left:\n" + validate(tets).summary());
    }
    if (full_check_ != FullCheck::local)
        for (TetId t : tets) touched_.push_back(t.value());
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

void RemovalHarness::push_applied(std::span<const TetId> tets) {
    applied_tets_.insert(applied_tets_.end(), tets.begin(), tets.end());
    applied_ends_.push_back(applied_tets_.size());
}

void RemovalHarness::check_plan(const Plan& plan, TetId target, const SolverOptions& options) {
    // Put into words only when a check fails.
    const auto where = [&] {
        return "solve(" + std::to_string(target.value()) + ", " + describe(options) + ") -> " +
               to_string(plan.strategy) + " " + tet_list(plan.tets);
    };
    if (plan.target != target) fail("plan target", where());
    // The counted budgets: never exceeded, and "cut short" only when one of them stopped the
    // search (the set-test cap reached, or a test or walk refused for the work cap).
    if (options.max_set_tests > 0 && plan.candidates_tested > options.max_set_tests)
        fail("a solve makes at most max_set_tests set tests",
             where() + ": " + std::to_string(plan.candidates_tested) + " tested");
    if (options.max_work > 0 && plan.work > options.max_work)
        fail("a solve's counted work stays within max_work",
             cat(where(), ": ", plan.work, " units"));
    if (options.max_plan_tets > 0 && plan.tets.size() > options.max_plan_tets)
        fail("a plan has at most max_plan_tets tets", where());
    if (plan.cut_short && options.max_work == 0 &&
        (options.max_set_tests == 0 || plan.candidates_tested != options.max_set_tests))
        fail("a plan is cut short only when a counted budget stopped it",
             where() + ": " + std::to_string(plan.candidates_tested) + " tested");
    // A budget that did not bind changes nothing: the same solve without the work and set-test
    // caps (and no more work than the capped one did) gives the same plan.
    if (cross_checks_ && !plan.cut_short && (options.max_work > 0 || options.max_set_tests > 0)) {
        SolverOptions uncapped = options;
        uncapped.max_work = 0;
        uncapped.max_set_tests = 0;
        const Plan same = solve(mesh_, target, uncapped);
        if (same.strategy != plan.strategy || same.work != plan.work ||
            same.candidates_tested != plan.candidates_tested ||
            !std::equal(same.tets.begin(), same.tets.end(), plan.tets.begin(), plan.tets.end()))
            fail("a budget that does not bind changes no plan",
                 cat(where(), "; without the caps: ", to_string(same.strategy), " ",
                     tet_list(same.tets), ", ", same.work, " units, ", same.candidates_tested,
                     " tested (capped: ", plan.work, ", ", plan.candidates_tested, ")"));
    }
    const bool single_ok = is_removable(mesh_, target);
    if ((plan.classification.kind == SingularityKind::none) != single_ok)
        fail("classification agrees with 3.3.1",
             where() + ": classified " + to_string(plan.classification.kind) + ", is_removable " +
                 (single_ok ? "yes" : "no"));
    if (!plan.resolved()) {
        if (!plan.tets.empty()) fail("unresolved plan is empty", where());
        if (single_ok) fail("a removable tet is resolved", where());
        return;
    }
    if (plan.tets.empty()) fail("resolved plan is not empty", where());
    if (!std::is_sorted(plan.tets.begin(), plan.tets.end()) ||
        std::adjacent_find(plan.tets.begin(), plan.tets.end()) != plan.tets.end())
        fail("plan tets sorted and distinct", where());
    if (!std::binary_search(plan.tets.begin(), plan.tets.end(), target))
        fail("plan contains its target", where());
    for (TetId t : plan.tets)
        if (t.value() >= record_.tets.size() || !alive_in_record(t))
            fail("plan tets are alive", where() + ": tet " + std::to_string(t.value()));
    if (options.restrict_to_target_vertices) {
        const auto& tv = record_.tets[target.value()];
        for (TetId t : plan.tets) {
            const auto& tt = record_.tets[t.value()];
            const bool near = std::any_of(tt.begin(), tt.end(), [&](std::uint32_t v) {
                return std::find(tv.begin(), tv.end(), v) != tv.end();
            });
            if (!near)
                fail("plan restricted to the target's vertices (3.4)",
                     where() + ": tet " + std::to_string(t.value()) +
                         " shares no vertex with the target");
        }
    }
    if (options.mode == SolverMode::paper && plan.strategy == Strategy::exact)
        fail("paper mode never uses the exact solver", where());
    if (options.exact_bound == 0 && plan.strategy == Strategy::exact)
        fail("no exact plan without an exact bound", where());
    if (plan.strategy == Strategy::single && (plan.tets.size() != 1 || !single_ok))
        fail("a 'single' plan is the removable target alone", where());
    // A fresh plan revalidates (what a caller holding a plan across steps relies on): its tets
    // distinct, alive, with the target, and passing the 3.3.2 set test; in any order (a caller
    // may keep its tets in its own order). A cross-check of revalidate_plan() against the solve,
    // sampled with the others (every input of a replay): whether the plan keeps the mesh manifold
    // is the validator's to judge, after every operation.
    if (!cross_checks_) return;
    if (!revalidate_plan(mesh_, plan))
        fail("a fresh plan revalidates (revalidate_plan: 3.3.2 set test)", where());
    if (plan.tets.size() > 1) {
        reversed_.tets.assign(plan.tets.begin(), plan.tets.end());
        std::reverse(reversed_.tets.begin(), reversed_.tets.end());
        reversed_.target = plan.target;
        reversed_.strategy = plan.strategy;
        if (!revalidate_plan(mesh_, reversed_))
            fail("a fresh plan revalidates in reverse order", where());
    }
}

bool RemovalHarness::remove_with_solver(TetId target, const SolverOptions& options) {
    if (sabotage_) {  // self-test: remove the target alone, whatever it breaks
        const TetId one[1] = {target};
        remove_raw(one);
        check_after_change(one, "sabotaged removal");
        push_applied(one);
        return true;
    }
    const Plan plan = solve(mesh_, target, options);
    check_plan(plan, target, options);
    if (!plan.resolved()) {
        ++unresolved_;
        return false;
    }
    if (!apply_plan(mesh_, plan, step_))
        fail("apply_plan applies a fresh resolved plan", tet_list(plan.tets));
    for (TetId t : plan.tets) set_alive(t, false);
    ++step_;
    check_after_change(plan.tets, "plan");
    push_applied(plan.tets);
    return true;
}

void RemovalHarness::cautery(const Point3& centre, double radius, const SolverOptions& options,
                             std::size_t max_tets) {
    // The shared near-tip query (geom/near_tip.h) with the record's liveness: nearest first,
    // ties by lower id.
    base_->near_tip->within(centre, radius, alive_in_record_, hits_);
    if (hits_.size() > max_tets) hits_.resize(max_tets);
    // One operation: the plans are checked one by one (plan, local invariants, alive record),
    // the independent validator runs once over everything the step removed.
    deferred_.clear();
    deferring_ = true;
    for (const TetHit& hit : hits_)
        if (alive_in_record(hit.tet)) remove_with_solver(hit.tet, options);
    deferring_ = false;
    if (!deferred_.empty() && !validates(deferred_))
        fail("manifold (independent validator, touched region)",
             "the cautery step's plans " + tet_list(deferred_) + " left:\n" +
                 validate(deferred_).summary());
}

void RemovalHarness::judge_trial(std::span<const TetId> tets, bool removable, const char* test) {
    remove_raw(tets);
    // TetMesh's side of the removal (alive flags, stamps, local invariants) before the verdict.
    check_local(tets, "removal");
    const bool accepted = validates(tets);
    if (removable && !accepted)
        fail(cat(test, " agrees with the validator"),
             cat(test, " ", tet_list(tets), " says yes, but the removal leaves:\n",
                 validate(tets).summary()));
    if (!removable && accepted)
        fail(cat(test, " agrees with the validator"),
             cat(test, " ", tet_list(tets), " says no, but the validator accepts the removal"));
    if (removable) {
        // Judged, and TetMesh checked above: what check_after_change() would run again.
        if (full_check_ != FullCheck::local)
            for (TetId t : tets) touched_.push_back(t.value());
        push_applied(tets);
    } else {
        if (explain_) explain_rejection(tets, test);
        restore_raw(tets);  // the record is as it was before this operation: judged already
        check_after_change(tets, "trial removal undone", true);
    }
}

void RemovalHarness::explain_rejection(std::span<const TetId> tets, const char* test) {
    const ManifoldReport report = validate(tets);
    const SetTestResult& named = set_detail_;
    const auto words = [&] {
        std::string s = cat(test, " ", tet_list(tets), ": the set test names edges {");
        for (const Edge& e : named.bad_edges) s += cat("(", e.a.value(), ",", e.b.value(), ")");
        s += "} and vertices {";
        for (VertexId v : named.bad_vertices) s += cat(" ", v.value());
        return s + " }; the validator reports:\n" + report.summary();
    };
    // The edges: the same list (the validator's is sorted by (a, b) and has each edge once).
    bool same = report.edges.size() == named.bad_edges.size();
    for (std::size_t i = 0; same && i < report.edges.size(); ++i)
        same = report.edges[i].a == named.bad_edges[i].a.value() &&
               report.edges[i].b == named.bad_edges[i].b.value();
    if (!same) fail("the set test and the validator name the same broken edges", words());
    // The vertices (the validator's in ascending order, several problems each).
    for (VertexId v : named.bad_vertices)
        if (std::none_of(report.vertices.begin(), report.vertices.end(),
                         [&](const VertexProblem& p) { return p.vertex == v.value(); }))
            fail("every vertex the set test names, the validator reports",
                 cat("vertex ", v.value(), ": ", words()));
    for (const VertexProblem& p : report.vertices) {
        const VertexId v(p.vertex);
        const bool named_vertex =
            std::binary_search(named.bad_vertices.begin(), named.bad_vertices.end(), v);
        const bool edge_end = std::any_of(named.bad_edges.begin(), named.bad_edges.end(),
                                          [&](const Edge& e) { return e.a == v || e.b == v; });
        if (!named_vertex && !edge_end)
            fail(
                "every vertex the validator reports, the set test names (or an end of a named "
                "edge)",
                cat("vertex ", p.vertex, ": ", words()));
    }
}

void RemovalHarness::remove_single(TetId t) {
    const TetId one[1] = {t};
    const bool removable = is_removable(mesh_, t);
    if (explain_) {
        // 3.3.1 on one tet is 3.3.2 on the set of that tet alone.
        test_removable_set(mesh_, one, set_detail_);
        if (set_detail_.removable != removable)
            fail("3.3.1 agrees with the set test on the tet alone",
                 cat("tet ", t.value(), ": is_removable ", removable ? "yes" : "no",
                     ", test_removable_set ", set_detail_.removable ? "yes" : "no"));
    }
    judge_trial(one, removable, "3.3.1 is_removable");
}

void RemovalHarness::remove_batch(std::span<const TetId> tets) {
    set_.assign(tets.begin(), tets.end());
    std::sort(set_.begin(), set_.end());
    set_.erase(std::unique(set_.begin(), set_.end()), set_.end());
    if (set_.empty()) return;
    const bool removable = is_removable_set(mesh_, set_);
    test_removable_set(mesh_, set_, set_detail_);
    const SetTestResult& detail = set_detail_;
    if (detail.removable != removable)
        fail("is_removable_set agrees with test_removable_set", "set " + tet_list(set_));
    if (!removable && detail.bad_vertices.empty() && detail.bad_edges.empty())
        fail("a rejected set names what fails", "set " + tet_list(set_));
    judge_trial(set_, removable, "3.3.2 is_removable_set");
}

void RemovalHarness::undo() {
    if (applied_ends_.empty()) return;
    const std::size_t end = applied_ends_.back();
    applied_ends_.pop_back();
    const std::size_t begin = applied_ends_.empty() ? 0 : applied_ends_.back();
    undo_plan_.tets.assign(applied_tets_.begin() + static_cast<std::ptrdiff_t>(begin),
                           applied_tets_.begin() + static_cast<std::ptrdiff_t>(end));
    applied_tets_.resize(begin);
    undo_plan(mesh_, undo_plan_);
    for (TetId t : undo_plan_.tets) set_alive(t, true);
    check_after_change(undo_plan_.tets, "undo");
}

void RemovalHarness::check_compacted() {
    // The alive tets alone, renumbered (what the tools write out): a mesh TetMesh::build takes,
    // with every tet alive, the alive count, and the vertices the alive tets use (counted here
    // from the record).
    std::vector<char> used(record_.points.size(), 0);
    std::size_t used_count = 0;
    for (std::size_t t = 0; t < record_.tets.size(); ++t)
        if (record_.removed_at[t] < 0)
            for (std::uint32_t v : record_.tets[t]) used_count += used[v]++ == 0 ? 1 : 0;
    TetMesh compact;
    try {
        compact = mesh_.compacted();
    } catch (const MeshBuildError& e) {
        fail("the compacted mesh builds", e.what());
    }
    if (compact.num_tets() != alive_count_ || compact.num_alive_tets() != alive_count_ ||
        compact.num_vertices() != used_count)
        fail("compacted keeps the alive tets and their vertices",
             cat(compact.num_tets(), " tets (", compact.num_alive_tets(), " alive), ",
                 compact.num_vertices(), " vertices; the record has ", alive_count_,
                 " alive tets using ", used_count, " vertices"));
    if (auto e = check_all_invariants(compact); !e.empty())
        fail("all invariants of the compacted mesh", e);
}

bool RemovalHarness::validator_accepts_removal(std::span<const TetId> tets) {
    remove_raw(tets);
    const bool ok = validates(tets);
    restore_raw(tets);
    if (auto e = check_local_invariants(mesh_, tets); !e.empty())
        fail("local invariants (core/invariants.h)",
             "after a trial removal of " + tet_list(tets) + ": " + e);
    return ok;
}

void RemovalHarness::run(const RemovalOp& op, const RemovalLimits& limits) {
    limits_ = limits;
    switch (op.kind) {
        case OpKind::remove_kth: {
            const TetId t = kth_alive(op.k[0]);
            begin_op(kind_name(op.kind), op, {&t, 1});
            if (t.valid()) (void)remove_with_solver(t, options_of(op));
            break;
        }
        case OpKind::cautery: {
            begin_op(kind_name(op.kind), op);
            const auto [c, r] = cautery_sphere(*base_, op);
            cautery(c, r, options_of(op), limits.max_cautery_tets);
            break;
        }
        case OpKind::batch: {
            std::array<TetId, kMaxBatch> tets{};
            std::size_t n = 0;
            for (std::size_t i = 0; i < op.count && i < kMaxBatch; ++i)
                if (const TetId t = kth_alive(op.k[i]); t.valid()) tets[n++] = t;
            begin_op(kind_name(op.kind), op, {tets.data(), n});
            remove_batch({tets.data(), n});
            break;
        }
        case OpKind::single: {
            const TetId t = kth_alive(op.k[0]);
            begin_op(kind_name(op.kind), op, {&t, 1});
            if (t.valid()) remove_single(t);
            break;
        }
        case OpKind::undo:
            begin_op(kind_name(op.kind), op);
            undo();
            break;
    }
}

void RemovalHarness::finish() {
    begin_op("final full check");
    full_check(true);
    // Everything the input removed and did not undo, as one set on the mesh it started from:
    // the validator accepted every state on the way, so the end is manifold, and 3.3.2 on the
    // base mesh must agree (sets far larger than any one plan, up to every tet removed). A
    // cross-check of the set test, sampled with the others (every input of a replay).
    if (!cross_checks_) return;
    set_.clear();
    for (std::size_t t = 0; t < record_.removed_at.size(); ++t)
        if (record_.removed_at[t] >= 0) set_.push_back(TetId(static_cast<std::uint32_t>(t)));
    if (!set_.empty() && !is_removable_set(base_->mesh, set_))
        fail("3.3.2 on the base mesh accepts every removal still in effect, as one set",
             cat(set_.size(), " tets ", tet_list(set_),
                 ": the validator accepted each state on the way"));
}

void RemovalHarness::full_check(bool final_check) {
    const std::size_t n = record_.tets.size();
    for (std::size_t t = 0; t < n; ++t)
        if (mesh_.alive(TetId(static_cast<std::uint32_t>(t))) != (record_.removed_at[t] < 0))
            fail("alive flags",
                 "full check: tet " + std::to_string(t) + " differs from the harness's record");
    if (mesh_.num_alive_tets() != alive_count_) fail("alive count", "full check");
    if (full_check_ == FullCheck::local) return;
    // O(n); in region mode the local checks after each operation already covered every
    // touched tet, so the whole-mesh pass runs once, at the end.
    if (final_check || full_check_ == FullCheck::whole)
        if (auto e = check_all_invariants(mesh_); !e.empty())
            fail("all invariants (core/invariants.h check_all_invariants)", e);
    if (full_check_ == FullCheck::whole) {
        const MeshData data = mesh_.to_data();
        if (data.tets != record_.tets || data.removed_at.size() != n)
            fail("to_data keeps every tet", "full check");
        for (std::size_t t = 0; t < n; ++t)
            if ((data.removed_at[t] < 0) != (record_.removed_at[t] < 0))
                fail("to_data removed_at",
                     "tet " + std::to_string(t) + " differs from the harness's record");
        const ManifoldReport report = check_manifold(data);
        if (!report.ok()) fail("manifold (independent validator, whole mesh)", report.summary());
        if (final_check) check_compacted();
    } else if (final_check && !touched_.empty()) {
        // Every tet changed during the input, as one region. (In between, the checks after
        // each operation have validated every vertex after its last change already.)
        if (!is_manifold_after(record_, touched_))
            fail("manifold (independent validator, all touched regions)",
                 check_manifold_after(record_, touched_).summary());
    }
    if (final_check || full_check_ == FullCheck::whole) touched_.clear();
}

}  // namespace cautery::fuzz
