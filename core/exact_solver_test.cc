// The exact search (beyond the paper) as a resumable object: split into node quotas it gives
// exactly what one run gives, a quota is never exceeded, and a mesh changed between calls is read
// as it is now. Its sets are judged by the independent validator.
#include "core/exact_solver.h"

#include <gtest/gtest.h>

#include "core/plan.h"
#include "core/removability.h"
#include "core/solver.h"
#include "testkit/carving.h"
#include "testkit/grid_mesh.h"
#include "testkit/remedies.h"

namespace cautery {
namespace {

using testkit::grid_mesh;

// A grid carved by `steps` random solver removals (no exact fallback: cheap), so that singular
// targets of every kind exist.
TetMesh carved(int nx, int ny, int nz, unsigned seed, int steps) {
    SolverOptions o;
    o.exact_bound = 0;
    return testkit::carved_grid(nx, ny, nz, seed, steps, o);
}

std::vector<TetId> singular_targets(const TetMesh& m) {
    std::vector<TetId> out;
    for (std::uint32_t i = 0; i < m.num_tets(); ++i)
        if (m.alive(TetId(i)) && !is_removable(m, TetId(i))) out.push_back(TetId(i));
    return out;
}

// Figure 3's situation (see solver_test.cc): tet 70 of this carved 2x3x2 grid has no removable
// set within the stars of its vertices, so its exact search is fruitless.
TetMesh no_local_solution_mesh() { return TetMesh::build(testkit::figure3_grid()); }

void expect_same(const ExactResult& a, const ExactResult& b, const std::string& where) {
    EXPECT_EQ(a.found, b.found) << where;
    EXPECT_EQ(a.complete, b.complete) << where;
    EXPECT_EQ(a.nodes, b.nodes) << where;
    EXPECT_EQ(a.tets, b.tets) << where;
}

TEST(ExactSearch, SmallQuotasGiveExactlyTheOneRunResult) {
    int targets = 0, found = 0, gave_up = 0, multi_advance = 0;
    for (unsigned seed = 1; seed <= 5; ++seed) {
        const TetMesh m = carved(3, 3, 2, seed, 40);
        for (TetId t : singular_targets(m)) {
            for (const auto& [bound, limit] :
                 std::vector<std::pair<int, std::size_t>>{{6, 3000}, {3, 200}, {6, 40}}) {
                ExactOptions eo;
                eo.bound = bound;
                eo.node_limit = limit;
                const ExactResult whole = solve_exact(m, t, eo);
                for (std::size_t quota : {std::size_t{1}, std::size_t{3}, std::size_t{17}}) {
                    ExactSearch search(m, t, eo);
                    int advances = 0;
                    while (!search.advance(quota)) {
                        ++advances;
                        ASSERT_LT(advances, 100000) << "the search never ends";
                    }
                    multi_advance += advances > 0 ? 1 : 0;
                    expect_same(search.result(), whole,
                                "seed " + std::to_string(seed) + " tet " +
                                    std::to_string(t.value()) + " quota " + std::to_string(quota));
                }
                ++targets;
                found += whole.found ? 1 : 0;
                gave_up += !whole.complete ? 1 : 0;
                if (whole.found) {
                    EXPECT_TRUE(testkit::report_after_removing(m, whole.tets).ok());
                }
            }
        }
    }
    // The comparison covered found sets, searches cut by the node limit, and real resumption.
    EXPECT_GT(targets, 50);
    EXPECT_GT(found, 20);
    EXPECT_GT(gave_up, 5);
    EXPECT_GT(multi_advance, 50);
}

TEST(ExactSearch, AFruitlessSearchNeverExceedsItsQuota) {
    const TetMesh m = no_local_solution_mesh();
    const TetId target(70);
    ASSERT_TRUE(m.alive(target));
    ExactOptions eo;
    eo.node_limit = 1000;
    const ExactResult whole = solve_exact(m, target, eo);
    ASSERT_FALSE(whole.found);
    for (std::size_t quota : {std::size_t{1}, std::size_t{7}, std::size_t{64}}) {
        ExactSearch search(m, target, eo);
        std::size_t before = 0;
        int advances = 0;
        for (bool done = false; !done;) {
            done = search.advance(quota);
            ++advances;
            ASSERT_LE(search.nodes() - before, quota) << "advance " << advances;
            before = search.nodes();
            if (!done) {
                EXPECT_FALSE(search.result().found);
                EXPECT_FALSE(search.result().complete);
            }
        }
        EXPECT_GE(advances, static_cast<int>(whole.nodes / quota));
        expect_same(search.result(), whole, "quota " + std::to_string(quota));
        // A finished search stays finished and does no more work.
        EXPECT_TRUE(search.advance(quota));
        EXPECT_EQ(search.nodes(), whole.nodes);
    }
    // A zero quota evaluates nothing.
    ExactSearch idle(m, target, eo);
    EXPECT_FALSE(idle.advance(0));
    EXPECT_EQ(idle.nodes(), 0u);
}

TEST(ExactSearch, AMeshChangedBetweenAdvancesIsReadAsItIsNow) {
    int changed_runs = 0, found_after_change = 0;
    for (unsigned seed = 1; seed <= 6; ++seed) {
        TetMesh m = carved(3, 3, 2, seed, 30);
        for (TetId t : singular_targets(m)) {
            if (!m.alive(t)) continue;
            ExactOptions eo;
            eo.node_limit = 3000;
            ExactSearch search(m, t, eo);
            if (search.advance(2)) continue;  // finished before anything could change
            // Another plan goes meanwhile: a removable tet near the target, if any.
            Plan other;
            for (VertexId v : m.vertices(t))
                for (TetId n : m.incident_tets(v))
                    if (!other.resolved() && n != t && m.alive(n) && is_removable(m, n))
                        other = solve(m, n);
            if (!other.resolved() || !apply_plan(m, other, 1)) continue;
            ++changed_runs;
            search.run();
            const ExactResult& r = search.result();
            if (m.alive(t)) {
                if (r.found) {
                    ++found_after_change;
                    for (TetId x : r.tets) EXPECT_TRUE(m.alive(x));
                    Plan p;
                    p.target = t;
                    p.tets = r.tets;
                    p.strategy = Strategy::exact;
                    EXPECT_TRUE(revalidate_plan(m, p));
                    EXPECT_TRUE(testkit::report_after_removing(m, r.tets).ok());
                }
            } else {
                EXPECT_FALSE(r.found);
                EXPECT_FALSE(r.complete);
            }
            EXPECT_TRUE(search.finished());
        }
    }
    EXPECT_GT(changed_runs, 10);
    EXPECT_GT(found_after_change, 3);
}

TEST(ExactSearch, ATargetThatDiedEndsTheSearch) {
    TetMesh m = carved(3, 3, 2, 2, 30);
    const auto targets = singular_targets(m);
    ASSERT_FALSE(targets.empty());
    const TetId t = targets.front();
    ExactSearch search(m, t);
    m.remove(t, 0);
    EXPECT_TRUE(search.advance(1000));
    EXPECT_FALSE(search.result().found);
    EXPECT_FALSE(search.result().complete);
    EXPECT_EQ(search.nodes(), 0u);
}

TEST(ExactSearch, FindsTheMinimumOfFigure2Edge) {
    // Figure 2, left: one Kuhn cube with one tet of its diagonal's fan removed. The tet opposite
    // in the fan splits it: the smallest removable sets are one side of the fan (3 tets) and,
    // next to an end, 2 tets. Brute force over all subsets of the cube gives the minimum.
    TetMesh m = TetMesh::build(grid_mesh(1, 1, 1));
    m.remove(TetId(0), 0);
    for (std::uint32_t i = 1; i < 6; ++i) {
        const TetId t(i);
        const ExactResult r = solve_exact(m, t);
        ASSERT_TRUE(r.complete);
        ASSERT_TRUE(r.found);
        std::size_t brute = 99;
        for (std::uint32_t mask = 0; mask < 64; ++mask) {
            if (!(mask & (1u << i)) || (mask & 1u)) continue;
            std::vector<TetId> set;
            for (std::uint32_t b = 1; b < 6; ++b)
                if (mask & (1u << b)) set.push_back(TetId(b));
            if (set.size() < brute && testkit::report_after_removing(m, set).ok())
                brute = set.size();
        }
        EXPECT_EQ(r.tets.size(), brute) << "tet " << i;
        EXPECT_TRUE(testkit::report_after_removing(m, r.tets).ok());
    }
}

// The search prunes a set that cannot be extended within the bound (its last tet must mend every
// failing element; failing elements with disjoint choices need a tet each). Nothing it prunes
// may hide a set: on carved grids, with bound 3, what it finds is the smallest of every set of
// up to 3 tets around the target that passes the set test (tried one by one), and a complete
// search that finds nothing means there is none.
TEST(ExactSearch, PruningLosesNoSetWithinTheBound) {
    int found = 0, none = 0;
    for (unsigned seed = 1; seed <= 4; ++seed) {
        const TetMesh m = carved(3, 3, 2, seed, 40);
        for (TetId t : singular_targets(m)) {
            ExactOptions eo;
            eo.bound = 3;
            const ExactResult r = solve_exact(m, t, eo);
            ASSERT_TRUE(r.complete);
            const std::vector<TetId> local = testkit::tets_around(m, t);
            std::size_t smallest = 99;
            for (std::size_t a = 0; a < local.size() && smallest > 2; ++a) {
                const TetId two[] = {std::min(t, local[a]), std::max(t, local[a])};
                if (is_removable_set(m, two)) smallest = 2;
            }
            for (std::size_t a = 0; a < local.size() && smallest > 3; ++a)
                for (std::size_t b = a + 1; b < local.size() && smallest > 3; ++b) {
                    std::vector<TetId> three{t, local[a], local[b]};
                    std::sort(three.begin(), three.end());
                    if (is_removable_set(m, three)) smallest = 3;
                }
            if (smallest == 99) {
                EXPECT_FALSE(r.found) << "target " << t.value();
                ++none;
                continue;
            }
            ASSERT_TRUE(r.found) << "target " << t.value() << ": a set of " << smallest;
            EXPECT_EQ(r.tets.size(), smallest) << "target " << t.value();
            EXPECT_TRUE(testkit::report_after_removing(m, r.tets).ok());
            ++found;
        }
    }
    EXPECT_GT(found, 20);
    EXPECT_GT(none, 5);
}

}  // namespace
}  // namespace cautery
