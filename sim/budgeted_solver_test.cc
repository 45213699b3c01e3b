// The budgeted step, by counts (never the clock; work in the units of core/work_units.h): no
// step does more work than its budget, and no step more exact-search work than its search
// quota; a target whose exact search is fruitless is deferred and reported on a later step; one
// whose search succeeds is finished later with the plan solve() gives; random carving with a
// tight budget keeps the mesh manifold (the independent validator after every step) and the
// bookkeeping whole; with a budget that never binds the removals are exactly solve()'s.
#include "sim/budgeted_solver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <span>

#include "core/manifold_validator.h"
#include "core/removability.h"
#include "core/work_units.h"
#include "testkit/carving.h"
#include "testkit/grid_mesh.h"

namespace cautery::sim {
namespace {

std::vector<TetHit> hits_of(std::initializer_list<TetId> tets) {
    std::vector<TetHit> h;
    for (TetId t : tets) h.push_back({t, 0});
    return h;
}

// Steps with no new target until nothing is deferred (at most `max` steps); every step's work
// must stay within `limit` (the budget, or the search quota when only searches remain).
int drain(BudgetedSolver& solver, RunLog& log, std::int32_t& step, std::size_t limit,
          std::vector<TetId>& removed, int max = 100000) {
    int steps = 0;
    while (!solver.idle() && steps < max) {
        const std::size_t used = solver.step(step++, {}, 0, Point3{}, removed);
        EXPECT_LE(used, limit) << "step " << step - 1;
        ++steps;
    }
    EXPECT_TRUE(solver.idle());
    EXPECT_EQ(log.steps_over_budget, 0u);
    return steps;
}

TEST(BudgetedSolver, AFruitlessExactSearchNeverExceedsTheQuotaAndIsReportedLater) {
    // Figure 3: no removable set within the stars of the target's vertices, so its exact
    // search is fruitless.
    TetMesh mesh = TetMesh::build(testkit::figure3_grid());
    const TetId target(testkit::kFigure3Target);
    ASSERT_TRUE(mesh.alive(target));
    SolverOptions full;
    const Plan whole = solve(mesh, target, full);  // the unbudgeted reference
    ASSERT_FALSE(whole.resolved());
    ASSERT_GT(whole.exact_nodes, 0u);
    // Budgets from the smallest the solver takes (min_budget_units) up; each with a search
    // quota of one node, of a few, and the whole budget (0).
    const std::size_t smallest = min_budget_units(full);
    const std::size_t smallest_quota = min_search_quota_units(full);
    for (const std::size_t budget : {smallest, smallest + 5, std::size_t{150}})
        for (const std::size_t quota : {kExactNodeWork, 3 * kExactNodeWork + 2, std::size_t{0}}) {
            SCOPED_TRACE("budget " + std::to_string(budget) + ", quota " + std::to_string(quota));
            TetMesh m = mesh;
            RunLog log;
            BudgetedSolver solver(m, {full, budget, false, quota}, log);
            EXPECT_EQ(log.step_budget_units, budget);
            const std::size_t search_quota =
                std::max(quota == 0 ? budget : std::min(quota, budget), smallest_quota);
            EXPECT_EQ(log.search_quota_units, search_quota);
            std::vector<TetId> removed;
            std::int32_t step = 0;
            const auto first = hits_of({target});
            EXPECT_LE(solver.step(step++, first, 0, Point3{}, removed), budget);
            ASSERT_EQ(log.operations.size(), 1u);
            EXPECT_FALSE(solver.idle()) << "a search of " << whole.exact_nodes
                                        << " nodes cannot fit a budget of " << budget;
            // Met again while deferred: not a new operation, not a second search.
            EXPECT_LE(solver.step(step++, first, 0, Point3{}, removed), budget);
            EXPECT_EQ(log.operations.size(), 1u);
            // Only the search is left: no step does more than the search quota.
            const int later = drain(solver, log, step, search_quota, removed);
            EXPECT_GT(later, 0);
            const Operation& op = log.operations[0];
            EXPECT_EQ(op.strategy, Strategy::unresolved);
            EXPECT_GT(op.finished_step, op.step);
            EXPECT_EQ(log.deferred, 1u);
            EXPECT_EQ(log.first_unresolved, 1u);
            EXPECT_TRUE(removed.empty());
            EXPECT_TRUE(m == mesh) << "a fruitless search must change nothing";
            // The work is the unbudgeted solve's with the heuristics capped at what a budget
            // leaves after meeting the target and its 3.3.1 test and classification, split, plus
            // meeting it again on the second step.
            const std::size_t entry = meet_work(1) + kSingleTestWork + kClassifyWork;
            SolverOptions capped = full;
            capped.max_work = budget - entry;
            const std::size_t total =
                std::accumulate(log.step_work.begin(), log.step_work.end(), std::size_t{0});
            EXPECT_EQ(total, entry + meet_work(1) + solve(mesh, target, capped).work);
            // The second step on was the search alone (and meeting the target again on the
            // second), a whole number of nodes within the quota.
            for (std::size_t k = 1; k < log.step_work.size(); ++k) {
                const std::size_t nodes = log.step_work[k] - (k == 1 ? meet_work(1) : 0);
                EXPECT_LE(nodes, search_quota) << "step " << k;
                EXPECT_EQ(nodes % kExactNodeWork, 0u) << "step " << k;
            }
        }
}

// A target whose attempt ends unresolved after a plan changed its neighbourhood while the
// attempt was under way (its fruitless exact search spread over steps, a tet sharing one of its
// neighbourhood removed meanwhile) is retried when met again: the verdict was reached on a mesh
// partly gone. Judged from outside the solver: the test removes a tet with a vertex in the
// stars of the target's vertices' stars, so its neighbourhood changed after the attempt began,
// whatever epochs the solver keeps (mutant 47 remembered the epoch the attempt ended at, and the
// target was never tried again).
TEST(BudgetedSolver, ATargetUnresolvedAfterItsNeighbourhoodChangedMeanwhileIsRetried) {
    const TetMesh mesh = TetMesh::build(testkit::figure3_grid());
    const TetId target(testkit::kFigure3Target);
    const SolverOptions full;
    const std::size_t budget = 150;
    std::size_t tried = 0, resolved_on_retry = 0;
    for (std::uint32_t i = 0; i < mesh.num_tets() && tried < 4; ++i) {
        const TetId near(i);
        if (near == target || !mesh.alive(near) || !is_removable(mesh, near)) continue;
        // Its neighbourhood: the stars of its vertices and of their vertices (what the solver
        // reads, budgeted_solver.h); `near` has a vertex in it.
        std::vector<VertexId> ring;
        for (VertexId v : mesh.vertices(target))
            for (TetId t : mesh.incident_tets(v))
                for (VertexId w : mesh.vertices(t)) ring.push_back(w);
        const auto nv = mesh.vertices(near);
        if (std::none_of(nv.begin(), nv.end(), [&](VertexId v) {
                return std::find(ring.begin(), ring.end(), v) != ring.end();
            }))
            continue;
        SCOPED_TRACE("near tet " + std::to_string(i));
        TetMesh m = mesh;
        RunLog log;
        BudgetedSolver solver(m, {full, budget, false, kExactNodeWork}, log);
        std::vector<TetId> removed;
        std::int32_t step = 0;
        solver.step(step++, hits_of({target}), 0, Point3{}, removed);
        ASSERT_FALSE(solver.idle()) << "the target's search must take more than a step";
        solver.step(step++, hits_of({near}), 0, Point3{}, removed);
        ASSERT_FALSE(m.alive(near)) << "the tet beside the target is removed while it waits";
        drain(solver, log, step, budget, removed);
        if (log.first_unresolved != 1) continue;  // the change let the search find a set
        ++tried;
        EXPECT_EQ(log.retries, 0u);
        solver.step(step++, hits_of({target}), 0, Point3{}, removed);
        drain(solver, log, step, budget, removed);
        EXPECT_EQ(log.retries, 1u) << "met again after its neighbourhood changed: not retried";
        EXPECT_EQ(log.operations.size(), 2u);
        // The retry resolved it exactly when the target is gone now.
        EXPECT_EQ(log.retries_resolved, m.alive(target) ? 0u : 1u);
        // Still there: the tets at its corners go, one solve at a time, and it is met again after
        // each, until a retry resolves it (the target gone when met) or another tet's plan takes
        // it (gone before it is met: no retry of it resolved).
        bool by_retry = false;
        for (std::uint32_t j = 0; j < m.num_tets() && m.alive(target); ++j) {
            const TetId t(j);
            if (t == target || !m.alive(t)) continue;
            const auto tv = m.vertices(t);
            if (std::none_of(tv.begin(), tv.end(),
                             [&](VertexId v) { return m.contains(target, v); }))
                continue;
            solver.step(step++, hits_of({t}), 0, Point3{}, removed);
            drain(solver, log, step, budget, removed);
            if (!m.alive(target)) break;
            solver.step(step++, hits_of({target}), 0, Point3{}, removed);
            drain(solver, log, step, budget, removed);
            by_retry = !m.alive(target);
        }
        EXPECT_EQ(log.retries_resolved, by_retry ? 1u : 0u);
        resolved_on_retry += by_retry ? 1 : 0;
    }
    EXPECT_GT(tried, 0u) << "no tet beside the target leaves it unresolved";
    EXPECT_GT(resolved_on_retry, 0u) << "no retry resolved its target";
}

// A carved grid's targets whose full solve needs the exact search with more work than `units`
// and finds a set.
std::vector<std::pair<TetMesh, TetId>> exact_cases(std::size_t units, std::size_t want) {
    std::vector<std::pair<TetMesh, TetId>> out;
    SolverOptions cheap;
    cheap.exact_bound = 0;
    for (unsigned seed = 1; seed <= 40 && out.size() < want; ++seed) {
        const TetMesh m = testkit::carved_grid(3, 3, 2, seed, 40, cheap);
        for (std::uint32_t i = 0; i < m.num_tets() && out.size() < want; ++i) {
            const TetId t(i);
            if (!m.alive(t) || is_removable(m, t)) continue;
            const Plan p = solve(m, t);
            if (p.strategy == Strategy::exact && p.exact_nodes * kExactNodeWork > units)
                out.emplace_back(m, t);
        }
    }
    return out;
}

// A step whose only work is deferred searches does at most the search quota (and the
// application of the plans they found, out of the budget), however many searches wait, and the
// searches still end as solve()'s do; a budget below the smallest the solver works with is
// raised to it.
TEST(BudgetedSolver, AStepOfDeferredSearchesOnlyDoesAtMostTheSearchQuota) {
    const std::size_t budget = 60, quota = 2 * kExactNodeWork + 1;  // two nodes a step
    const std::size_t limit = quota + apply_work(6);  // an exact plan has at most 6 tets
    const auto cases = exact_cases(quota, 4);
    ASSERT_GE(cases.size(), 2u) << "too few carved grid targets need a long exact search";
    std::size_t search_steps = 0;
    for (const auto& [mesh, target] : cases) {
        SCOPED_TRACE("target " + std::to_string(target.value()));
        TetMesh m = mesh;
        const Plan expected = solve(mesh, target);
        RunLog log;
        BudgetedSolver solver(m, {SolverOptions{}, budget, true, quota}, log);
        std::vector<TetId> removed;
        std::int32_t step = 0;
        EXPECT_LE(solver.step(step++, hits_of({target}), 0, Point3{}, removed), budget);
        ASSERT_FALSE(solver.idle());
        search_steps += static_cast<std::size_t>(drain(solver, log, step, limit, removed));
        EXPECT_EQ(log.steps_over_budget, 0u);
        ASSERT_EQ(log.plans.size(), 1u);
        EXPECT_EQ(log.plans[0].tets, expected.tets);
    }
    EXPECT_GT(search_steps, cases.size());
    // Several searches at once on one mesh: together they still do at most the quota a step
    // (the quota is the step's, not each search's).
    const auto more = exact_cases(quota, 40);
    bool together = false;
    for (std::size_t i = 0; i < more.size() && !together; ++i) {
        std::vector<TetHit> hits;
        for (std::size_t j = i; j < more.size() && more[j].first == more[i].first; ++j)
            hits.push_back({more[j].second, 0});
        if (hits.size() < 2) continue;
        TetMesh m = more[i].first;
        RunLog log;
        BudgetedSolver solver(m, {SolverOptions{}, 1000, false, quota}, log);
        std::vector<TetId> removed;
        std::int32_t step = 0;
        EXPECT_LE(solver.step(step++, hits, 0, Point3{}, removed), 1000u);
        if (solver.deferred_now() < 2) continue;
        together = true;
        drain(solver, log, step, limit, removed);
        std::vector<std::uint32_t> changed;
        for (TetId t : removed) changed.push_back(t.value());
        EXPECT_TRUE(check_manifold_after(m.to_data(), changed).ok());
    }
    EXPECT_TRUE(together) << "no carved grid with two long searches at once";
    RunLog log;
    TetMesh m = cases[0].first;
    const BudgetedSolver raised(m, {SolverOptions{}, 1, false, 1}, log);
    EXPECT_EQ(log.step_budget_units, min_budget_units(SolverOptions{}));
    EXPECT_EQ(log.search_quota_units, min_search_quota_units(SolverOptions{}));
    EXPECT_GE(min_search_quota_units(SolverOptions{}), set_test_work(6));
    EXPECT_GE(min_budget_units(SolverOptions{}),
              set_test_work(6) + apply_work(6) + 6 * kClassifyWork);
}

TEST(BudgetedSolver, ADeferredSearchIsFinishedLaterWithSolvesPlan) {
    const std::size_t budget = min_budget_units(SolverOptions{});
    const auto cases = exact_cases(budget, 6);
    ASSERT_FALSE(cases.empty()) << "no carved grid target needs a long exact search";
    for (const auto& [mesh, target] : cases) {
        SCOPED_TRACE("target " + std::to_string(target.value()));
        TetMesh m = mesh;
        const Plan expected = solve(mesh, target);
        RunLog log;
        BudgetedSolver solver(m, {SolverOptions{}, budget, true}, log);
        std::vector<TetId> removed;
        std::int32_t step = 0;
        EXPECT_LE(solver.step(step++, hits_of({target}), 0, Point3{}, removed), budget);
        EXPECT_FALSE(solver.idle());
        drain(solver, log, step, budget, removed);
        ASSERT_EQ(log.operations.size(), 1u);
        const Operation& op = log.operations[0];
        EXPECT_EQ(op.strategy, Strategy::exact);
        EXPECT_EQ(op.cardinality, expected.tets.size());
        ASSERT_EQ(log.plans.size(), 1u);
        EXPECT_EQ(log.plans[0].tets, expected.tets);  // the mesh did not change meanwhile
        EXPECT_GT(log.plans[0].step, 0);
        EXPECT_EQ(log.deferred, 1u);
        std::vector<std::uint32_t> changed;
        for (TetId t : removed) changed.push_back(t.value());
        EXPECT_TRUE(check_manifold_after(m.to_data(), changed).ok());
    }
}

// Random carving of grids with a tight budget: the targets of a step are the alive tets near a
// random point, nearest first. The independent validator judges every step; at the end every
// operation is settled and the tets removed are exactly the operations' (a taken target owns
// none).
TEST(BudgetedSolver, TightBudgetsKeepTheMeshManifoldAndTheBookkeepingWhole) {
    std::size_t deferred = 0, taken = 0, stale = 0, runs = 0;
    for (unsigned seed = 1; seed <= 12; ++seed)
        for (const std::size_t budget : {min_budget_units(SolverOptions{}), std::size_t{48}}) {
            SCOPED_TRACE("seed " + std::to_string(seed) + ", budget " + std::to_string(budget));
            TetMesh m = TetMesh::build(testkit::grid_mesh(4, 3, 3));
            const NearTipIndex index(m);
            RunLog log;
            BudgetedSolver solver(m, {SolverOptions{}, budget, false}, log);
            std::mt19937 rng(seed);
            std::uniform_real_distribution<double> x(0, 4), y(0, 3), z(0, 3);
            std::int32_t step = 0;
            std::vector<TetHit> hits;
            for (int k = 0; k < 60; ++k) {
                index.within({x(rng), y(rng), z(rng)}, 1.2, alive_in(m), hits);
                std::vector<TetId> removed;
                EXPECT_LE(solver.step(step++, hits, 0, Point3{}, removed), budget);
                std::vector<std::uint32_t> changed;
                for (TetId t : removed) changed.push_back(t.value());
                const ManifoldReport r = check_manifold_after(m.to_data(), changed);
                ASSERT_TRUE(r.ok()) << "after step " << step - 1 << ":\n" << r.summary();
            }
            std::vector<TetId> removed;
            drain(solver, log, step, budget, removed);
            ASSERT_TRUE(check_manifold(m.to_data()).ok());
            std::size_t owned = 0;
            for (const Operation& op : log.operations) {
                owned += op.cardinality;
                EXPECT_GE(op.finished_step, op.step);
                if (op.taken) {
                    EXPECT_EQ(op.cardinality, 0u);
                    EXPECT_NE(op.strategy, Strategy::unresolved);
                    EXPECT_FALSE(m.alive(op.target));
                } else if (op.strategy != Strategy::unresolved) {
                    EXPECT_FALSE(m.alive(op.target));
                    EXPECT_GT(op.cardinality, 0u);
                }
            }
            EXPECT_EQ(owned, log.removed_tets);
            EXPECT_EQ(m.num_tets() - m.num_alive_tets(), log.removed_tets);
            deferred += log.deferred;
            taken += log.taken;
            stale += log.stale_plans;
            ++runs;
        }
    // The runs must exercise what they are here for.
    EXPECT_GT(deferred, 0u);
    EXPECT_GT(taken, 0u);
    RecordProperty("deferred", static_cast<int>(deferred));
    RecordProperty("taken", static_cast<int>(taken));
    RecordProperty("stale", static_cast<int>(stale));
}

// Many targets removable alone hit at once (a tip entering fresh tissue): the step's 3.3.1
// tests and removals are counted work too, so one step removes no more than its budget pays
// for; the rest wait, and are removed on later steps with no hits at all (the tip gone).
TEST(BudgetedSolver, ManyRemovableTargetsAtOnceStayWithinTheBudget) {
    const TetMesh fresh = TetMesh::build(testkit::grid_mesh(6, 6, 6));
    std::vector<TetHit> hits;
    for (std::uint32_t i = 0; i < fresh.num_tets() && hits.size() < 80; ++i)
        if (is_removable(fresh, TetId(i))) hits.push_back({TetId(i), 0});
    ASSERT_EQ(hits.size(), 80u);
    for (const std::size_t budget :
         {min_budget_units(SolverOptions{}), std::size_t{60}, std::size_t{150}}) {
        SCOPED_TRACE("budget " + std::to_string(budget));
        TetMesh m = fresh;
        RunLog log;
        BudgetedSolver solver(m, {SolverOptions{}, budget, false}, log);
        std::vector<TetId> removed;
        std::int32_t step = 0;
        EXPECT_LE(solver.step(step++, hits, 0, Point3{}, removed), budget);
        // Counted from outside the solver: meeting the hits and removing what it removed.
        EXPECT_LE(meet_work(hits.size()) + apply_work(removed.size()), budget);
        EXPECT_LT(removed.size(), hits.size());
        EXPECT_FALSE(solver.idle());
        // No more hits: the deferred targets are finished all the same.
        for (int k = 0; k < 1000 && !solver.idle(); ++k) {
            const std::size_t before = removed.size();
            EXPECT_LE(solver.step(step++, {}, 0, Point3{}, removed), budget);
            EXPECT_LE(apply_work(removed.size() - before), budget);
        }
        ASSERT_TRUE(solver.idle());
        EXPECT_EQ(log.steps_over_budget, 0u);
        EXPECT_GT(log.deferred, 0u);
        // Every target is settled: removed (by its own plan or another's), or reported
        // unresolved; none was dropped.
        ASSERT_EQ(log.operations.size(), hits.size());
        for (std::size_t i = 0; i < hits.size(); ++i) {
            const Operation& op = log.operations[i];
            EXPECT_EQ(op.target, hits[i].tet);
            EXPECT_GE(op.finished_step, op.step);
            EXPECT_EQ(op.strategy == Strategy::unresolved, m.alive(op.target)) << i;
        }
        std::vector<std::uint32_t> changed;
        for (TetId t : removed) changed.push_back(t.value());
        EXPECT_TRUE(check_manifold_after(m.to_data(), changed).ok());
        EXPECT_EQ(m.num_tets() - m.num_alive_tets(), log.removed_tets);
    }
}

// The same seed gives the same removals, in the same order, on the same steps, whatever the
// budget as long as it never binds (none, or one far above any step's work).
TEST(BudgetedSolver, SameSeedSameRemovalsAcrossBudgetsThatNeverBind) {
    for (unsigned seed = 1; seed <= 4; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        std::vector<std::vector<AppliedPlan>> runs;
        for (const std::size_t budget :
             {std::size_t{0}, std::size_t{1} << 30, std::size_t{1} << 40, std::size_t{0}}) {
            TetMesh m = TetMesh::build(testkit::grid_mesh(4, 3, 3));
            const NearTipIndex index(m);
            RunLog log;
            BudgetedSolver solver(m, {SolverOptions{}, budget, true}, log);
            std::mt19937 rng(seed);
            std::uniform_real_distribution<double> x(0, 4), y(0, 3), z(0, 3);
            std::vector<TetHit> hits;
            std::vector<TetId> removed;
            for (std::int32_t step = 0; step < 40; ++step) {
                index.within({x(rng), y(rng), z(rng)}, 1.2, alive_in(m), hits);
                solver.step(step, hits, 0, Point3{}, removed);
                EXPECT_TRUE(solver.idle()) << "step " << step;
            }
            EXPECT_EQ(log.deferred, 0u);
            runs.push_back(log.plans);
        }
        ASSERT_FALSE(runs[0].empty());
        for (std::size_t r = 1; r < runs.size(); ++r) {
            ASSERT_EQ(runs[r].size(), runs[0].size()) << "run " << r;
            for (std::size_t i = 0; i < runs[0].size(); ++i) {
                EXPECT_EQ(runs[r][i].step, runs[0][i].step);
                EXPECT_EQ(runs[r][i].target, runs[0][i].target);
                EXPECT_EQ(runs[r][i].tets, runs[0][i].tets);
            }
        }
    }
}

TEST(BudgetedSolver, ABudgetThatNeverBindsGivesSolvesRemovals) {
    // Carve with the plain solver and with the budgeted one (a budget far above any work),
    // target by target in the same order: the same plans, no deferral.
    for (unsigned seed = 1; seed <= 6; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        TetMesh plain = TetMesh::build(testkit::grid_mesh(3, 3, 3));
        TetMesh budgeted = plain;
        RunLog log;
        BudgetedSolver solver(budgeted, {SolverOptions{}, std::size_t{1} << 40, true}, log);
        std::mt19937 rng(seed);
        std::vector<std::vector<TetId>> expected;
        for (std::int32_t s = 0; s < 80; ++s) {
            const TetId t(static_cast<std::uint32_t>(rng() % plain.num_tets()));
            if (!plain.alive(t)) continue;
            std::vector<TetId> removed;
            solver.step(s, hits_of({t}), 0, Point3{}, removed);
            const Plan p = solve(plain, t);
            if (apply_plan(plain, p, s)) expected.push_back(p.tets);
        }
        ASSERT_EQ(log.plans.size(), expected.size());
        for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(log.plans[i].tets, expected[i]);
        EXPECT_TRUE(plain == budgeted);
        EXPECT_EQ(log.deferred, 0u);
        EXPECT_EQ(log.cut_short, 0u);
    }
}

// Meeting the hits is paid whatever they turn out to be: a unit for every 4 hits, a group of 4
// begun counting whole (core/work_units.h). A step whose hits are all dead tets does that and
// nothing else; the counts are written out here, not read from meet_work() (mutant 59 rounded
// down: a step of 1 to 3 hits paid nothing for them).
TEST(BudgetedSolver, MeetingTheHitsCostsAUnitForEveryFourBegun) {
    TetMesh m = TetMesh::build(testkit::grid_mesh(3, 3, 3));
    std::vector<TetHit> dead;
    for (std::uint32_t i = 0; i < 9; ++i) {
        m.remove(TetId(i), 0);
        dead.push_back({TetId(i), 0});
    }
    const std::size_t expected[] = {0, 1, 1, 1, 1, 2, 2, 2, 2, 3};
    for (const std::size_t budget : {std::size_t{0}, std::size_t{150}})
        for (std::size_t n = 0; n <= dead.size(); ++n) {
            SCOPED_TRACE("budget " + std::to_string(budget) + ", " + std::to_string(n) + " hits");
            RunLog log;
            BudgetedSolver solver(m, {SolverOptions{}, budget, false}, log);
            std::vector<TetId> removed;
            const std::span<const TetHit> hits(dead.data(), n);
            EXPECT_EQ(solver.step(0, hits, 0, Point3{}, removed), expected[n]);
            ASSERT_EQ(log.step_work.size(), 1u);
            EXPECT_EQ(log.step_work[0], expected[n]);
            EXPECT_TRUE(removed.empty());
            EXPECT_TRUE(log.operations.empty());
        }
}

TEST(BudgetedSolver, BudgetUnitsFromMicroseconds) {
    EXPECT_EQ(budget_units(0), 0u);
    EXPECT_EQ(budget_units(1e-9), 1u);  // a positive budget is at least one unit
    for (const double us : {250.0, 1000.0, 12345.0}) {
        const double exact = us * kWorkUnitsPerMicrosecond;
        EXPECT_LE(static_cast<double>(budget_units(us)), exact) << us;
        EXPECT_GT(static_cast<double>(budget_units(us)), exact - 1) << us;
    }
}

}  // namespace
}  // namespace cautery::sim
