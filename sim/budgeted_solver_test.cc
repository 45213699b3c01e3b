// The budgeted step, by counts (never the clock): no step does more work than its budget; a
// target whose exact search is fruitless is deferred and reported on a later step; one whose
// search succeeds is finished later with the plan solve() gives; random carving with a tight
// budget keeps the mesh manifold (the independent validator after every step) and the
// bookkeeping whole; with a budget that never binds the removals are exactly solve()'s.
#include "sim/budgeted_solver.h"

#include <gtest/gtest.h>

#include <numeric>
#include <random>

#include "core/manifold_validator.h"
#include "core/removability.h"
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
// must stay within the budget.
int drain(BudgetedSolver& solver, RunLog& log, std::int32_t& step, std::size_t budget,
          std::vector<TetId>& removed, int max = 100000) {
    int steps = 0;
    while (!solver.idle() && steps < max) {
        const std::size_t used = solver.step(step++, {}, 0, Point3{}, removed);
        EXPECT_LE(used, budget) << "step " << step - 1;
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
    for (const std::size_t budget : {std::size_t{1}, std::size_t{4}, std::size_t{25}}) {
        SCOPED_TRACE("budget " + std::to_string(budget));
        TetMesh m = mesh;
        RunLog log;
        BudgetedSolver solver(m, {full, budget, false}, log);
        std::vector<TetId> removed;
        std::int32_t step = 0;
        const auto first = hits_of({target});
        EXPECT_LE(solver.step(step++, first, 0, Point3{}, removed), budget);
        ASSERT_EQ(log.operations.size(), 1u);
        EXPECT_FALSE(solver.idle())
            << "a search of " << whole.exact_nodes << " nodes cannot fit a budget of " << budget;
        // Met again while deferred: not a new operation, not a second search.
        EXPECT_LE(solver.step(step++, first, 0, Point3{}, removed), budget);
        EXPECT_EQ(log.operations.size(), 1u);
        const int later = drain(solver, log, step, budget, removed);
        EXPECT_GT(later, 0);
        const Operation& op = log.operations[0];
        EXPECT_EQ(op.strategy, Strategy::unresolved);
        EXPECT_GT(op.finished_step, op.step);
        EXPECT_EQ(log.deferred, 1u);
        EXPECT_EQ(log.first_unresolved, 1u);
        EXPECT_TRUE(removed.empty());
        EXPECT_TRUE(m == mesh) << "a fruitless search must change nothing";
        // The work is the unbudgeted solve's with the heuristics capped at one budget, split.
        SolverOptions capped = full;
        capped.max_set_tests = budget;
        const std::size_t total =
            std::accumulate(log.step_work.begin(), log.step_work.end(), std::size_t{0});
        EXPECT_EQ(total, solve(mesh, target, capped).candidates_tested);
    }
}

// A carved grid's targets whose full solve needs the exact search with more nodes than `budget`
// and finds a set.
std::vector<std::pair<TetMesh, TetId>> exact_cases(std::size_t budget, std::size_t want) {
    std::vector<std::pair<TetMesh, TetId>> out;
    SolverOptions cheap;
    cheap.exact_bound = 0;
    for (unsigned seed = 1; seed <= 40 && out.size() < want; ++seed) {
        const TetMesh m = testkit::carved_grid(3, 3, 2, seed, 40, cheap);
        for (std::uint32_t i = 0; i < m.num_tets() && out.size() < want; ++i) {
            const TetId t(i);
            if (!m.alive(t) || is_removable(m, t)) continue;
            const Plan p = solve(m, t);
            if (p.strategy == Strategy::exact && p.exact_nodes > budget) out.emplace_back(m, t);
        }
    }
    return out;
}

TEST(BudgetedSolver, ADeferredSearchIsFinishedLaterWithSolvesPlan) {
    const std::size_t budget = 3;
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
        for (const std::size_t budget : {std::size_t{1}, std::size_t{5}}) {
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
