#include "sim/budgeted_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/classification.h"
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

std::size_t min_search_quota_units(const SolverOptions& options) {
    const std::size_t exact_plan =
        set_test_work(static_cast<std::size_t>(std::max(options.exact_bound, 1)));
    return std::max(kExactNodeWork, exact_plan);
}

namespace {

// The least a new target needs: its 3.3.1 test, then its removal or its classification.
constexpr std::size_t kEntryWork = kSingleTestWork + std::max(apply_work(1), kClassifyWork);

// The most a plan of `tets` tets can cost once found: its fresh set test and its application,
// with the classification of every other tet (each could be a deferred target it takes).
constexpr std::size_t plan_work(std::size_t tets) {
    return set_test_work(tets) + apply_work(tets) + tets * kClassifyWork;
}

// The largest plan a budget of `units` can test afresh and apply (at least 1 tet).
std::size_t max_plan_tets(std::size_t units) {
    constexpr std::size_t fixed = plan_work(0), per_tet = plan_work(1) - plan_work(0);
    static_assert(plan_work(2) - plan_work(1) == per_tet, "plan_work() is linear");
    return units < fixed + per_tet ? 1 : (units - fixed) / per_tet;
}

}  // namespace

std::size_t min_budget_units(const SolverOptions& options) {
    const std::size_t bound = static_cast<std::size_t>(std::max(options.exact_bound, 1));
    return std::max({min_search_quota_units(options), plan_work(bound), kEntryWork + meet_work(1)});
}

BudgetedSolver::BudgetedSolver(TetMesh& mesh, const Options& options, RunLog& log)
    : mesh_(mesh), options_(options), log_(log), vertex_epoch_(mesh.num_vertices(), 0) {
    if (limited()) {
        options_.budget_units = std::max(options_.budget_units, min_budget_units(options.solver));
        std::size_t& quota = options_.search_quota_units;
        if (quota == 0 || quota > options_.budget_units) quota = options_.budget_units;
        quota = std::max(quota, min_search_quota_units(options.solver));
        max_plan_ = max_plan_tets(options_.budget_units);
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

bool BudgetedSolver::fits(std::size_t units) const {
    // A cost above any budget is paid as the first work of a step (that step is over budget),
    // so that nothing waits forever.
    return left() >= units || (units > options_.budget_units && used_ == met_);
}

std::size_t BudgetedSolver::apply_cost(const Plan& plan) const {
    std::size_t units = apply_work(plan.tets.size());
    for (TetId t : plan.tets)  // deferred targets it takes are classified first (see apply())
        if (t != plan.target && deferred_.contains(t)) units += kClassifyWork;
    return units;
}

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
    // Meeting the hits (each checked below, and recorded when it must wait) comes first, so
    // that the step's whole work is within its budget however many tets the tip reaches.
    met_ = meet_work(hits.size());
    charge(met_);
    // The oldest deferred targets first: heuristics still to run and plans still to apply,
    // then the searches under way (within the search quota, which the new targets' searches
    // share).
    whole_cap_ = limited() && left() > kSingleTestWork + kClassifyWork
                     ? left() - kSingleTestWork - kClassifyWork
                     : 0;
    run_queue(true);
    run_queue(false);
    for (const TetHit& hit : hits) {
        if (max_operations > 0 && log_.operations.size() >= max_operations) break;
        const TetId t = hit.tet;
        if (!mesh_.alive(t) || deferred_.contains(t)) continue;  // taken, or under way
        if (const auto known = unresolved_.find(t); known != unresolved_.end()) {
            // With no room to check, it waits to be met again (it is counted already).
            if (limited() && left() < kRetryCheckWork) continue;
            charge(kRetryCheckWork);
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
    // place (pushed back in the order met). Once nothing more fits the step, the rest are not
    // looked at (not even whether they are still alive) and only move behind, in order.
    const std::size_t n = queue_.size();
    for (std::size_t i = 0; i < n; ++i) {
        std::unique_ptr<Pending> p = std::move(queue_.front());
        queue_.pop_front();
        // The first pass: targets still to solve and plans still to apply; the second: the
        // searches under way.
        const bool mine = heuristics == !p->search;
        const bool room = !limited() || left() >= (heuristics ? kEntryWork : 1);
        if (!mine || !room || !work_on(*p)) {
            queue_.push_back(std::move(p));
            continue;
        }
        deferred_.erase(p->target);
    }
}

void BudgetedSolver::start(TetId target, bool retry, std::size_t operation) {
    auto p = std::make_unique<Pending>();
    p->target = target;
    p->operation = operation;
    p->retry = retry;
    p->first_step = step_;
    p->tip = *tip_;
    p->start_epoch = epoch_;
    if (work_on(*p)) return;
    // Deferred. Its operation shows its classification meanwhile when it has one (a first
    // attempt's outcome stays unresolved until it is finished); one deferred before its 3.3.1
    // test is classified only if another plan takes it (apply()).
    if (!retry) {
        Operation& op = log_.operations[operation];
        op.target = target;
        op.step = step_;
        if (p->classified) {
            op.kind = p->classification.kind;
            op.surface_faces = p->classification.surface_faces;
        }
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
        // The 3.3.1 test, then the removal of a target removable alone, or its classification
        // and the heuristics with what is left: with no room for the least of these, deferred.
        // The heuristics get a unit at least: their 3.4.2 walk is charged from its first tet,
        // so a cap of one unit (max_work 0 is no cap) would take the step past its budget.
        if (limited() && left() < std::max(kEntryWork, kSingleTestWork + kClassifyWork + 1))
            return false;
        const std::size_t cap = limited() ? left() - kSingleTestWork - kClassifyWork : 0;
        SolverOptions o = options_.solver;
        o.max_set_tests = 0;
        o.max_work = limited() ? std::max<std::size_t>(cap, 1) : 0;
        // Only plans a whole budget can apply (so no step need go over it).
        o.max_plan_tets = max_plan_;
        Plan plan = solve_heuristics(mesh_, p.target, o);
        charge(kSingleTestWork);
        if (plan.strategy != Strategy::single) charge(kClassifyWork + plan.work);
        p.classification = plan.classification;
        p.classified = true;
        // Cut short with less than a whole budget (all a step has after meeting its hits):
        // run them again with one on a later step. With a whole budget, what they found stands.
        if (plan.cut_short && cap < whole_cap_) return false;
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
    // A resolved plan is applied (finish()), within the budget: its tets (apply_cost()).
    const std::size_t applying = p.plan.resolved() ? apply_cost(p.plan) : 0;
    if (p.plan.resolved() && p.plan_epoch != epoch_) {
        // Other plans were applied while this one was being found: a fresh set test on the
        // mesh as it is now. It finishes a deferred search, so it comes out of the search quota
        // too, unless the plan is too large ever to fit one (then out of the budget alone).
        const std::size_t cost = set_test_work(p.plan.tets.size());
        const bool from_quota = limited() && cost <= options_.search_quota_units;
        if (limited() && (!fits(cost + applying) || (from_quota && search_left_ < cost)))
            return false;
        charge(cost);
        if (from_quota) search_left_ -= cost;
        if (!revalidate_plan(mesh_, p.plan)) {
            ++log_.stale_plans;
            p.heuristics_done = false;  // solved again, from the heuristics
            p.plan = Plan{};
            return work_on(p);
        }
    } else if (limited() && !fits(applying)) {
        return false;  // found, applied on a later step (after a fresh set test if need be)
    }
    charge(applying);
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
    for (TetId t : plan.tets) {
        if (t == p.target || !deferred_.contains(t)) continue;
        // A deferred target taken by this plan: it is finished when its turn comes, with this
        // plan's strategy and its own classification, taken now if it has none yet (paid for
        // in apply_cost()).
        const auto take = [&](const std::unique_ptr<Pending>& q) {
            if (q->target != t || q->retry) return;
            Operation& op = log_.operations[q->operation];
            op.strategy = plan.strategy;
            if (!q->classified) {
                const Classification c = classify(mesh_, t);
                op.kind = c.kind;
                op.surface_faces = c.surface_faces;
            }
        };
        std::for_each(queue_.begin(), queue_.end(), take);
    }
    if (!apply_plan(mesh_, plan, step_))
        throw SimulationError("step " + std::to_string(step_) + ": the plan for tet " +
                              std::to_string(p.target.value()) + " could not be applied");
    ++epoch_;
    for (TetId t : plan.tets) {
        for (VertexId v : mesh_.vertices(t)) vertex_epoch_[v.value()] = epoch_;
        removed_->push_back(t);
    }
    log_.removed_tets += plan.tets.size();
    if (options_.record_plans) log_.plans.push_back({step_, p.tip, p.target, plan.tets, p.retry});
}

}  // namespace cautery::sim
