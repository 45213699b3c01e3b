#include "sim/budgeted_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/classification.h"
#include "core/removability.h"
#include "core/work_units.h"

namespace cautery::sim {

namespace {

constexpr std::size_t kNoLimit = std::numeric_limits<std::size_t>::max();

}  // namespace

std::size_t budget_units(double budget_us) {
    if (!(budget_us > 0)) return 0;
    const double units = std::floor(budget_us * kWorkUnitsPerMicrosecond);
    return units < 1 ? 1 : static_cast<std::size_t>(units);
}

std::size_t min_budget_units(const SolverOptions& options) {
    const std::size_t exact_plan =
        set_test_work(static_cast<std::size_t>(std::max(options.exact_bound, 1)));
    return std::max(kExactNodeWork, exact_plan);
}

BudgetedSolver::BudgetedSolver(TetMesh& mesh, const Options& options, RunLog& log)
    : mesh_(mesh), options_(options), log_(log), vertex_epoch_(mesh.num_vertices(), 0) {
    if (limited()) {
        options_.budget_units = std::max(options_.budget_units, min_budget_units(options.solver));
        std::size_t& quota = options_.search_quota_units;
        if (quota == 0 || quota > options_.budget_units) quota = options_.budget_units;
        quota = std::max(quota, min_budget_units(options.solver));
    }
    log_.step_budget_units = options_.budget_units;
    log_.search_quota_units = options_.search_quota_units;
}

BudgetedSolver::~BudgetedSolver() = default;

std::size_t BudgetedSolver::left() const {
    if (!limited()) return kNoLimit;
    return used_ >= options_.budget_units ? 0 : options_.budget_units - used_;
}

void BudgetedSolver::charge(std::size_t units) { used_ += units; }

bool BudgetedSolver::needs_retry(TetId target, std::uint64_t last_epoch) const {
    // The solver only reads the stars of the target's vertices and the stars of their
    // vertices; a plan changes those only by removing a tet that contains one of the latter.
    for (VertexId v : mesh_.vertices(target))
        for (TetId t : mesh_.incident_tets(v))
            for (VertexId w : mesh_.vertices(t))
                if (vertex_epoch_[w.value()] > last_epoch) return true;
    return false;
}

std::size_t BudgetedSolver::step(std::int32_t step, std::span<const TetHit> hits,
                                 std::size_t max_operations, const Point3& tip,
                                 std::vector<TetId>& removed) {
    step_ = step;
    used_ = 0;
    search_left_ = limited() ? options_.search_quota_units : kNoLimit;
    tip_ = &tip;
    removed_ = &removed;
    // The oldest deferred targets first: heuristics still to run, then the searches under way
    // (within the search quota, which the new targets' searches share).
    run_queue(true);
    run_queue(false);
    for (const TetHit& hit : hits) {
        if (max_operations > 0 && log_.operations.size() >= max_operations) break;
        const TetId t = hit.tet;
        if (!mesh_.alive(t) || deferred_.contains(t)) continue;  // taken, or under way
        if (const auto known = unresolved_.find(t); known != unresolved_.end()) {
            if (!needs_retry(t, known->second.epoch)) continue;
            ++log_.retries;
            start(t, true, known->second.operation);
        } else {
            log_.operations.push_back({});
            start(t, false, log_.operations.size() - 1);
        }
    }
    log_.step_work.push_back(static_cast<std::uint32_t>(std::min<std::size_t>(used_, UINT32_MAX)));
    if (limited() && used_ > options_.budget_units) ++log_.steps_over_budget;
    tip_ = nullptr;
    removed_ = nullptr;
    return used_;
}

void BudgetedSolver::run_queue(bool heuristics) {
    // One pass over the entries of the given kind, in order; the unfinished ones keep their
    // place (pushed back in the order met).
    const std::size_t n = queue_.size();
    for (std::size_t i = 0; i < n; ++i) {
        Pending p = std::move(queue_.front());
        queue_.pop_front();
        const bool mine = p.heuristics_done != heuristics;
        if (!mine || !work_on(p)) {
            queue_.push_back(std::move(p));
            continue;
        }
        deferred_.erase(p.target);
    }
}

void BudgetedSolver::start(TetId target, bool retry, std::size_t operation) {
    Pending p;
    p.target = target;
    p.operation = operation;
    p.retry = retry;
    p.first_step = step_;
    p.tip = *tip_;
    p.start_epoch = epoch_;
    if (work_on(p)) return;
    // Deferred. Its operation shows its classification meanwhile (a first attempt's outcome
    // stays unresolved until it is finished).
    if (!retry) {
        Operation& op = log_.operations[operation];
        const Classification c =
            p.heuristics_done ? p.plan.classification : classify(mesh_, target);
        op.target = target;
        op.step = step_;
        op.kind = c.kind;
        op.surface_faces = c.surface_faces;
    }
    deferred_.insert(target);
    queue_.push_back(std::move(p));
}

bool BudgetedSolver::work_on(Pending& p) {
    if (!mesh_.alive(p.target)) {  // another target's plan took it while it was deferred
        if (step_ != p.first_step) ++log_.deferred;
        if (p.retry) return true;  // stays counted unresolved, as any unresolved target taken
        Operation& op = log_.operations[p.operation];
        op.taken = true;  // its strategy is the taking plan's (set by apply())
        op.cardinality = 0;
        op.finished_step = step_;
        ++log_.taken;
        return true;
    }
    if (!p.heuristics_done) {
        // 3.3.1 costs no unit: a target removable alone is never deferred.
        const std::size_t cap = left();
        if (cap == 0 && !is_removable(mesh_, p.target)) return false;
        SolverOptions o = options_.solver;
        o.max_set_tests = 0;
        o.max_work = limited() ? std::max<std::size_t>(cap, 1) : 0;
        Plan plan = solve_heuristics(mesh_, p.target, o);
        charge(plan.work);
        // Cut short with less than a whole budget: run them again with one on a later step.
        // With a whole budget, what they found stands.
        if (plan.cut_short && cap < options_.budget_units) return false;
        if (plan.cut_short) ++log_.cut_short;
        p.plan = std::move(plan);
        p.heuristics_done = true;
        p.plan_epoch = epoch_;
        // Cut short, what the heuristics found may not be the smallest: in full mode the exact
        // search looks for a smaller set (adopt_exact keeps the heuristics' unless it is).
        const bool may_be_larger = p.plan.cut_short && options_.solver.mode == SolverMode::full &&
                                   options_.solver.exact_bound > 0;
        if (exact_search_wanted(p.plan, options_.solver) || may_be_larger)
            p.search = std::make_unique<ExactSearch>(mesh_, p.target,
                                                     exact_options_for(p.plan, options_.solver));
    }
    if (p.search) {
        // Nodes at kExactNodeWork units each, within the search quota and the budget.
        const std::size_t room = std::min(left(), search_left_);
        const std::size_t nodes = room == kNoLimit ? kNoLimit : room / kExactNodeWork;
        if (nodes == 0) return false;
        const std::size_t before = p.search->nodes();
        p.search->advance(nodes);
        const std::size_t done = (p.search->nodes() - before) * kExactNodeWork;
        charge(done);
        if (search_left_ != kNoLimit) search_left_ -= std::min(search_left_, done);
        if (!p.search->finished()) return false;
        adopt_exact(p.plan, p.search->result());
        p.search.reset();
    }
    if (p.plan.resolved() && p.plan_epoch != epoch_) {
        // Other plans were applied while this one was being found: a fresh set test on the
        // mesh as it is now. It finishes a deferred search, so it comes out of the search quota
        // too, unless the plan is too large ever to fit one (then out of the budget alone).
        const std::size_t cost = set_test_work(p.plan.tets.size());
        const bool from_quota = limited() && cost <= options_.search_quota_units;
        if (left() < cost || (from_quota && search_left_ < cost)) return false;
        charge(cost);
        if (from_quota) search_left_ -= cost;
        if (!revalidate_plan(mesh_, p.plan)) {
            ++log_.stale_plans;
            p.heuristics_done = false;  // solved again, from the heuristics
            p.plan = Plan{};
            return work_on(p);
        }
    }
    finish(p);
    return true;
}

void BudgetedSolver::record(const Pending& p, const Plan& plan) {
    Operation& op = log_.operations[p.operation];
    op.target = p.target;
    op.step = p.first_step;
    op.finished_step = step_;
    op.kind = plan.classification.kind;
    op.surface_faces = plan.classification.surface_faces;
    op.strategy = plan.strategy;
    op.cardinality = plan.resolved() ? plan.tets.size() : 0;
    op.taken = false;
}

void BudgetedSolver::finish(Pending& p) {
    const Plan& plan = p.plan;
    if (step_ != p.first_step) ++log_.deferred;
    // An unresolved target is retried once a plan has changed its neighbourhood since its
    // attempt began.
    if (p.retry) {
        unresolved_.at(p.target).epoch = p.start_epoch;
        if (!plan.resolved()) return;
        ++log_.retries_resolved;
        record(p, plan);  // counted once: its last attempt
        unresolved_.erase(p.target);
    } else {
        record(p, plan);
        if (!plan.resolved()) {
            ++log_.first_unresolved;
            unresolved_.emplace(p.target, Unresolved{p.start_epoch, p.operation});
            return;
        }
    }
    apply(p);
}

void BudgetedSolver::apply(const Pending& p) {
    const Plan& plan = p.plan;
    if (!apply_plan(mesh_, plan, step_))
        throw SimulationError("step " + std::to_string(step_) + ": the plan for tet " +
                              std::to_string(p.target.value()) + " could not be applied");
    ++epoch_;
    for (TetId t : plan.tets) {
        for (VertexId v : mesh_.vertices(t)) vertex_epoch_[v.value()] = epoch_;
        removed_->push_back(t);
        if (t != p.target && deferred_.contains(t)) {
            // A deferred target taken by this plan: it is finished when its turn comes (it
            // takes this plan's strategy).
            for (Pending& q : queue_)
                if (q.target == t && !q.retry)
                    log_.operations[q.operation].strategy = plan.strategy;
        }
    }
    log_.removed_tets += plan.tets.size();
    if (options_.record_plans) log_.plans.push_back({step_, p.tip, p.target, plan.tets, p.retry});
}

}  // namespace cautery::sim
