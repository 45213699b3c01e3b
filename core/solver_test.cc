// The solver (3.4) on hand-built situations and on carved grids, judged by the independent
// validator and by the exact solver.
#include "core/solver.h"

#include <gtest/gtest.h>

#include <map>
#include <random>

#include "core/exact_solver.h"
#include "core/manifold_validator.h"
#include "core/removability.h"
#include "core/work_units.h"
#include "testkit/carving.h"
#include "testkit/grid_mesh.h"
#include "testkit/remedies.h"

namespace cautery {
namespace {

using testkit::grid_mesh;
using testkit::grid_vertex;

using testkit::kuhn_tet;

ManifoldReport validate_after(const TetMesh& m, std::span<const TetId> removed) {
    return testkit::report_after_removing(m, removed);
}

void expect_valid_plan(const TetMesh& m, const Plan& p) {
    ASSERT_TRUE(p.resolved());
    EXPECT_TRUE(std::find(p.tets.begin(), p.tets.end(), p.target) != p.tets.end());
    const auto tv = m.vertices(p.target);
    for (TetId t : p.tets) {
        bool local = false;
        for (VertexId v : tv) local = local || m.contains(t, v);
        EXPECT_TRUE(local) << "tet " << t.value() << " touches no vertex of the target";
    }
    const ManifoldReport r = validate_after(m, p.tets);
    EXPECT_TRUE(r.ok()) << r.summary();
}

TEST(Solver, RemovableTetIsASinglePlan) {
    const TetMesh m = TetMesh::build(grid_mesh(3, 3, 3));
    const TetId t = kuhn_tet(m, 3, 3, {1, 1, 1}, {0, 1, 2});  // all corners inside
    ASSERT_TRUE(t.valid());
    const Plan p = solve(m, t);
    EXPECT_EQ(p.strategy, Strategy::single);
    EXPECT_EQ(p.tets, std::vector<TetId>{t});
    EXPECT_EQ(p.classification.kind, SingularityKind::none);
    EXPECT_EQ(p.classification.surface_faces, 0);
}

// Figure 2, right: a tet with one face on the top of a 2x2x1 slab whose opposite corner is the
// centre of the bottom. Removing it alone would pierce the link of that corner.
TEST(Solver, VertexSingularityFigure2) {
    const TetMesh m = TetMesh::build(grid_mesh(2, 2, 1));
    const TetId t = kuhn_tet(m, 2, 2, {1, 1, 0}, {2, 0, 1});
    ASSERT_TRUE(t.valid());
    const VertexId bottom_centre(grid_vertex(2, 2, 1, 1, 0));
    const Classification c = classify(m, t);
    EXPECT_EQ(c.surface_faces, 1);
    ASSERT_EQ(c.kind, SingularityKind::vertex);
    EXPECT_EQ(c.vertex, bottom_centre);
    const TetId one[] = {t};
    const ManifoldReport naive = validate_after(m, one);
    ASSERT_FALSE(naive.ok());
    bool names_vertex = false;
    for (const auto& vp : naive.vertices)
        names_vertex = names_vertex || vp.vertex == bottom_centre.value();
    EXPECT_TRUE(names_vertex) << naive.summary();

    for (SolverMode mode : {SolverMode::paper, SolverMode::full}) {
        SolverOptions o;
        o.mode = mode;
        const Plan p = solve(m, t, o);
        expect_valid_plan(m, p);
        EXPECT_TRUE(p.strategy == Strategy::simple_path || p.strategy == Strategy::extended_path)
            << to_string(p.strategy);
        // Every planned tet is in the star of the singular vertex for a simple path.
        if (p.strategy == Strategy::simple_path) {
            for (TetId x : p.tets) EXPECT_TRUE(m.contains(x, bottom_centre));
        }
        const ExactResult ex = solve_exact(m, t);
        ASSERT_TRUE(ex.found && ex.complete);
        EXPECT_GE(p.tets.size(), ex.tets.size());
    }
}

// Figure 2, left: the six Kuhn tets of one cube share its diagonal. Remove one: the diagonal
// becomes a surface edge, and the tet opposite in the fan can no longer go alone.
TEST(Solver, EdgeSingularityFigure2) {
    TetMesh m = TetMesh::build(grid_mesh(1, 1, 1));
    // Around the diagonal: (012) (021) (201) (210) (120) (102), cyclically.
    const std::array<std::array<int, 3>, 6> ring = {
        {{0, 1, 2}, {0, 2, 1}, {2, 0, 1}, {2, 1, 0}, {1, 2, 0}, {1, 0, 2}}};
    std::array<TetId, 6> fan{};
    for (int i = 0; i < 6; ++i) fan[i] = kuhn_tet(m, 1, 1, {0, 0, 0}, ring[i]);
    const Edge diagonal(VertexId(grid_vertex(1, 1, 0, 0, 0)), VertexId(grid_vertex(1, 1, 1, 1, 1)));
    EXPECT_TRUE(is_removable(m, fan[0]));
    m.remove(fan[0], 0);
    EXPECT_TRUE(m.is_surface_edge(diagonal));

    const TetId middle = fan[3];
    const Classification c = classify(m, middle);
    EXPECT_EQ(c.surface_faces, 2);
    ASSERT_EQ(c.kind, SingularityKind::edge);
    EXPECT_EQ(c.edge, diagonal);
    const TetId one[] = {middle};
    const ManifoldReport naive = validate_after(m, one);
    ASSERT_FALSE(naive.ok());
    bool names_edge = false;
    for (const auto& ep : naive.edges)
        names_edge = names_edge || (ep.a == diagonal.a.value() && ep.b == diagonal.b.value());
    EXPECT_TRUE(names_edge) << naive.summary();

    const Plan p = solve(m, middle);
    expect_valid_plan(m, p);
    EXPECT_EQ(p.strategy, Strategy::half_adjacency);
    // Either side of the split fan: {1, 2, 3} or {3, 4, 5}.
    std::vector<TetId> side_a{fan[1], fan[2], fan[3]}, side_b{fan[3], fan[4], fan[5]};
    std::sort(side_a.begin(), side_a.end());
    std::sort(side_b.begin(), side_b.end());
    EXPECT_TRUE(p.tets == side_a || p.tets == side_b);

    // Next to the end of the fan the sides are 2 and 4 tets: the smaller one is taken.
    const Plan q = solve(m, fan[2]);
    expect_valid_plan(m, q);
    EXPECT_EQ(q.tets.size(), 2u);
}

// Beyond the paper: no surface face, yet corners on the surface.
TEST(Solver, ZeroSurfaceFaceCases) {
    const TetMesh m = TetMesh::build(grid_mesh(3, 3, 3));
    // One corner on the x = 0 side: the same vertex singularity as 3.4.2.
    const TetId one_vertex = kuhn_tet(m, 3, 3, {0, 1, 1}, {0, 1, 2});
    const Classification c1 = classify(m, one_vertex);
    EXPECT_EQ(c1.surface_faces, 0);
    ASSERT_EQ(c1.kind, SingularityKind::vertex);
    EXPECT_EQ(c1.vertex, VertexId(grid_vertex(3, 3, 0, 1, 1)));
    expect_valid_plan(m, solve(m, one_vertex));

    // An edge on the x = 0 side: several singularities at once.
    const TetId along_edge = kuhn_tet(m, 3, 3, {0, 1, 1}, {1, 0, 2});
    const Classification c2 = classify(m, along_edge);
    EXPECT_EQ(c2.surface_faces, 0);
    ASSERT_EQ(c2.kind, SingularityKind::multiple);
    EXPECT_EQ(c2.surface_vertices.size(), 2u);
    ASSERT_EQ(c2.surface_edges.size(), 1u);
    EXPECT_EQ(c2.surface_edges[0],
              Edge(VertexId(grid_vertex(3, 3, 0, 1, 1)), VertexId(grid_vertex(3, 3, 0, 2, 1))));
    SolverOptions paper;
    paper.mode = SolverMode::paper;
    EXPECT_FALSE(solve(m, along_edge, paper).resolved());
    expect_valid_plan(m, solve(m, along_edge));
}

TEST(Solver, ApplyIsAllOrNothing) {
    TetMesh m = TetMesh::build(grid_mesh(2, 2, 1));
    const TetMesh before = m;
    const TetId t = kuhn_tet(m, 2, 2, {1, 1, 0}, {2, 0, 1});
    Plan p = solve(m, t);
    ASSERT_TRUE(p.resolved());
    ASSERT_GE(p.tets.size(), 2u);
    // Stale: one tet of the plan died meanwhile. Nothing else may change.
    TetMesh stale = m;
    stale.remove(p.tets[p.tets.size() - 1], 0);
    const TetMesh stale_before = stale;
    EXPECT_FALSE(apply_plan(stale, p, 1));
    EXPECT_TRUE(stale == stale_before);
    // Duplicates and unresolved plans are refused too.
    Plan dup = p;
    dup.tets.push_back(dup.tets[0]);
    EXPECT_FALSE(apply_plan(m, dup, 1));
    Plan none = p;
    none.strategy = Strategy::unresolved;
    EXPECT_FALSE(apply_plan(m, none, 1));
    EXPECT_TRUE(m == before);
    // A good plan applies whole, in any order, and undoes exactly.
    Plan reversed = p;
    std::reverse(reversed.tets.begin(), reversed.tets.end());
    EXPECT_TRUE(apply_plan(m, reversed, 4));
    undo_plan(m, reversed);
    EXPECT_TRUE(m == before);
    EXPECT_TRUE(apply_plan(m, p, 4));
    for (TetId x : p.tets) EXPECT_EQ(m.removed_at(x), 4);
    undo_plan(m, p);
    EXPECT_TRUE(m == before);
}

struct CarveStats {
    std::map<Strategy, int> strategies;
    int steps = 0, unresolved = 0, gap_checked = 0;
};

void carve_and_check(TetMesh& m, unsigned seed, int steps, SolverMode mode, CarveStats& stats) {
    std::mt19937 rng(seed);
    SolverOptions o;
    o.mode = mode;
    for (int s = 0; s < steps && m.num_alive_tets() > 0; ++s) {
        const TetId t(static_cast<std::uint32_t>(rng() % m.num_tets()));
        if (!m.alive(t)) continue;
        const Plan p = solve(m, t, o);
        ++stats.steps;
        ++stats.strategies[p.strategy];
        if (!p.resolved()) {
            ++stats.unresolved;
            const TetMesh before = m;
            EXPECT_FALSE(apply_plan(m, p, s));
            EXPECT_TRUE(m == before);
            continue;
        }
        if (p.strategy != Strategy::single) {
            const ExactResult ex = solve_exact(m, t);
            if (ex.complete) {
                ++stats.gap_checked;
                // A complete search proves there is no removable set within its bound (6).
                if (p.tets.size() <= 6) {
                    ASSERT_TRUE(ex.found) << "heuristic found a set the exact search missed";
                }
                if (ex.found) {
                    EXPECT_GE(p.tets.size(), ex.tets.size());
                }
            }
        }
        expect_valid_plan(m, p);
        ASSERT_TRUE(apply_plan(m, p, s));
    }
}

TEST(Solver, CarvingGridsStaysManifold) {
    CarveStats stats;
    for (unsigned seed = 1; seed <= 8; ++seed) {
        TetMesh m = TetMesh::build(grid_mesh(3 + static_cast<int>(seed % 2), 3, 2));
        carve_and_check(m, seed, 60, seed % 3 == 0 ? SolverMode::paper : SolverMode::full, stats);
    }
    EXPECT_GT(stats.strategies[Strategy::single], 0);
    EXPECT_GT(stats.strategies[Strategy::simple_path], 0);
    EXPECT_GT(
        stats.strategies[Strategy::half_adjacency] + stats.strategies[Strategy::whole_adjacency],
        0);
    EXPECT_GT(stats.gap_checked, 0);
}

}  // namespace
}  // namespace cautery

namespace cautery {
namespace {

// Figure 3: a target with no local solution. This carved 2x3x2 grid (the removed tets are
// data, found once by a seeded search) leaves tet 70 with an edge singularity that no set of
// tets within the stars of its vertices can mend. Brute force over every such set, judged by
// the independent validator, proves it; the solver must then return an unresolved plan.
TEST(Solver, NoLocalSolutionFigure3) {
    const MeshData d = testkit::figure3_grid();
    ASSERT_TRUE(check_manifold(d).ok());
    const TetMesh m = TetMesh::build(d);
    const TetId target(70);
    ASSERT_TRUE(m.alive(target));
    EXPECT_FALSE(is_removable(m, target));

    const std::vector<TetId> local = testkit::tets_around(m, target);
    ASSERT_LE(local.size(), 12u);
    int removable_sets = 0;
    for (std::uint32_t mask = 0; mask < (1u << local.size()); ++mask) {
        MeshData trial = d;
        trial.removed_at[target.value()] = 1;
        for (std::size_t b = 0; b < local.size(); ++b)
            if (mask & (1u << b)) trial.removed_at[local[b].value()] = 1;
        removable_sets += check_manifold(trial).ok() ? 1 : 0;
    }
    EXPECT_EQ(removable_sets, 0);

    const Plan p = solve(m, target);
    EXPECT_FALSE(p.resolved());
    EXPECT_TRUE(p.tets.empty());
    TetMesh copy = m;
    EXPECT_FALSE(apply_plan(copy, p, 1));
    EXPECT_TRUE(copy == m);
}

TEST(Solver, FallbackExactOptionsAreTheSolversOwn) {
    SolverOptions o;
    o.exact_bound = 3;
    o.exact_node_limit = 1234;
    o.restrict_to_target_vertices = false;
    const ExactOptions e = fallback_exact_options(o);
    EXPECT_EQ(e.bound, 3);
    EXPECT_EQ(e.node_limit, 1234u);
    EXPECT_FALSE(e.restrict_to_target_vertices);
    o.restrict_to_target_vertices = true;
    EXPECT_TRUE(fallback_exact_options(o).restrict_to_target_vertices);
}

}  // namespace
}  // namespace cautery

namespace cautery {
namespace {

// Singular targets of carved grids, each with the mesh it is singular in.
template <class F>
void for_each_singular_target(F&& f) {
    testkit::for_each_carved_singular_target(
        6, 40, [&](const TetMesh& m, TetId t, const Classification&) { f(m, t); });
}

TEST(Solver, TheSetTestCapIsCountedAndSaysWhenItCut) {
    int cut = 0, uncut = 0;
    for_each_singular_target([&](const TetMesh& m, TetId t) {
        for (SolverMode mode : {SolverMode::paper, SolverMode::full}) {
            SolverOptions o;
            o.mode = mode;
            const Plan whole = solve_heuristics(m, t, o);
            EXPECT_FALSE(whole.cut_short);
            EXPECT_EQ(whole.exact_nodes, 0u);
            for (std::size_t cap : {1u, 2u, 4u}) {
                o.max_set_tests = cap;
                const Plan p = solve_heuristics(m, t, o);
                EXPECT_EQ(p.candidates_tested, std::min(cap, whole.candidates_tested));
                EXPECT_EQ(p.cut_short, whole.candidates_tested > cap);
                if (!p.cut_short) {
                    EXPECT_EQ(p.tets, whole.tets);
                    EXPECT_EQ(p.strategy, whole.strategy);
                }
                if (p.resolved()) {
                    expect_valid_plan(m, p);
                }
                (p.cut_short ? cut : uncut)++;
            }
            o.max_set_tests = 0;
        }
    });
    EXPECT_GT(cut, 20);
    EXPECT_GT(uncut, 20);
}

// The work cap counts a set test by its size (core/work_units.h): a solve never goes past it,
// stops at the first test that would, and below the cap finds what the uncapped solve finds.
TEST(Solver, TheWorkCapCountsSetTestsBySizeAndSaysWhenItCut) {
    int cut = 0, uncut = 0, larger = 0;
    for_each_singular_target([&](const TetMesh& m, TetId t) {
        SolverOptions o;
        const Plan whole = solve_heuristics(m, t, o);
        // Every test costs its tets + 2, and a set of one tet is never offered twice.
        EXPECT_GE(whole.work, 3 * whole.candidates_tested);
        larger += whole.work > 3 * whole.candidates_tested ? 1 : 0;
        std::size_t previous = 0;
        for (std::size_t cap : {3u, 8u, 20u, 60u}) {
            o.max_work = cap;
            const Plan p = solve_heuristics(m, t, o);
            EXPECT_LE(p.work, cap);
            EXPECT_GE(p.work, previous);  // a larger cap tests a longer prefix
            previous = p.work;
            EXPECT_LE(p.candidates_tested, whole.candidates_tested);
            EXPECT_EQ(p.cut_short, whole.work > cap);
            if (!p.cut_short) {
                EXPECT_EQ(p.work, whole.work);
                EXPECT_EQ(p.tets, whole.tets);
                EXPECT_EQ(p.strategy, whole.strategy);
            } else {
                EXPECT_LT(p.work, whole.work);
            }
            if (p.resolved()) {
                expect_valid_plan(m, p);
            }
            (p.cut_short ? cut : uncut)++;
        }
    });
    EXPECT_GT(cut, 20);
    EXPECT_GT(uncut, 20);
    EXPECT_GT(larger, 20) << "the sets tested must not all be of one tet";
}

TEST(Solver, SolveIsTheHeuristicsThenTheResumedExactSearch) {
    int exact_runs = 0;
    for_each_singular_target([&](const TetMesh& m, TetId t) {
        SolverOptions o;
        o.exact_node_limit = 600;
        const Plan whole = solve(m, t, o);
        Plan p = solve_heuristics(m, t, o);
        if (exact_search_wanted(p, o)) {
            ++exact_runs;
            ExactSearch search(m, t, exact_options_for(p, o));
            while (!search.advance(5)) {
            }
            adopt_exact(p, search.result());
        }
        EXPECT_EQ(p.tets, whole.tets);
        EXPECT_EQ(p.strategy, whole.strategy);
        EXPECT_EQ(p.candidates_tested, whole.candidates_tested);
        EXPECT_EQ(p.exact_nodes, whole.exact_nodes);
        EXPECT_EQ(p.work, whole.work);
        EXPECT_EQ(whole.work - solve_heuristics(m, t, o).work, kExactNodeWork * whole.exact_nodes);
        if (whole.resolved()) {
            EXPECT_TRUE(revalidate_plan(m, whole));
        }
        SolverOptions paper = o;
        paper.mode = SolverMode::paper;
        EXPECT_FALSE(exact_search_wanted(solve_heuristics(m, t, paper), paper));
    });
    EXPECT_GT(exact_runs, 5);
}

// Full mode asks the exact search for a set smaller than a large heuristic plan (more than
// exact_above tets): the plan is then the exact search's set, a proven minimum when that search
// is complete; plans of exact_above tets or fewer are the heuristics' own, and paper mode never
// searches.
TEST(Solver, ALargeHeuristicPlanMeetsTheExactSearch) {
    int improved = 0, kept = 0, small = 0;
    for_each_singular_target([&](const TetMesh& m, TetId t) {
        SolverOptions o;
        o.exact_above = 2;
        const Plan h = solve_heuristics(m, t, o);
        const Plan p = solve(m, t, o);
        if (!h.resolved()) return;
        SolverOptions never = o;
        never.exact_above = 0;
        EXPECT_FALSE(exact_search_wanted(h, never));
        SolverOptions paper = o;
        paper.mode = SolverMode::paper;
        EXPECT_FALSE(exact_search_wanted(h, paper));
        if (h.tets.size() <= o.exact_above) {
            EXPECT_FALSE(exact_search_wanted(h, o));
            EXPECT_EQ(p.tets, h.tets);
            EXPECT_EQ(p.exact_nodes, 0u);
            ++small;
            return;
        }
        ASSERT_TRUE(exact_search_wanted(h, o));
        const ExactOptions eo = exact_options_for(h, o);
        EXPECT_EQ(eo.bound, std::min(o.exact_bound, static_cast<int>(h.tets.size()) - 1));
        const ExactResult ex = solve_exact(m, t, eo);
        EXPECT_GT(p.exact_nodes, 0u);
        expect_valid_plan(m, p);
        if (ex.found) {
            EXPECT_EQ(p.strategy, Strategy::exact);
            EXPECT_EQ(p.tets, ex.tets);
            EXPECT_LT(p.tets.size(), h.tets.size());
            ++improved;
        } else {
            EXPECT_EQ(p.tets, h.tets);
            EXPECT_EQ(p.strategy, h.strategy);
            ++kept;
        }
        // A complete reference search with the full bound finds no smaller set than the plan.
        ExactOptions reference = fallback_exact_options(o);
        reference.node_limit = 200000;
        const ExactResult min = solve_exact(m, t, reference);
        if (min.complete && min.found && ex.complete) {
            EXPECT_EQ(p.tets.size(), std::min(h.tets.size(), min.tets.size()));
        }
    });
    EXPECT_GT(improved, 0);
    EXPECT_GT(kept, 0);
    EXPECT_GT(small, 0);
}

TEST(Solver, RevalidatePlanChecksTheCurrentMesh) {
    TetMesh m = TetMesh::build(grid_mesh(2, 2, 1));
    const TetId t = kuhn_tet(m, 2, 2, {1, 1, 0}, {2, 0, 1});  // figure 2, right
    const Plan p = solve(m, t);
    ASSERT_TRUE(p.resolved());
    ASSERT_GE(p.tets.size(), 2u);
    EXPECT_TRUE(revalidate_plan(m, p));
    // Without the target, or with the target alone, the set is not the plan or not removable.
    Plan no_target = p;
    const auto at = std::find(no_target.tets.begin(), no_target.tets.end(), t);
    no_target.tets.erase(at, at + 1);
    EXPECT_FALSE(revalidate_plan(m, no_target));
    Plan alone = p;
    alone.tets = {t};
    EXPECT_FALSE(revalidate_plan(m, alone));
    Plan unresolved = p;
    unresolved.strategy = Strategy::unresolved;
    EXPECT_FALSE(revalidate_plan(m, unresolved));
    // Another plan took one of its tets: stale.
    TetMesh changed = m;
    for (TetId x : p.tets)
        if (x != t) {
            changed.remove(x, 0);
            break;
        }
    EXPECT_FALSE(revalidate_plan(changed, p));
    // Another change makes the set non-removable though all its tets live: the fresh set test
    // sees it. Removing a tet that shares only the singular vertex with the plan can do that;
    // the validator is the judge of which verdict is right.
    const VertexId v = classify(m, t).vertex;
    int judged = 0;
    for (TetId x : m.incident_tets(v)) {
        if (std::find(p.tets.begin(), p.tets.end(), x) != p.tets.end() || !is_removable(m, x))
            continue;
        TetMesh other = m;
        other.remove(x, 0);
        const ManifoldReport r = validate_after(other, p.tets);
        EXPECT_EQ(revalidate_plan(other, p), r.ok()) << "after removing " << x.value();
        ++judged;
    }
    EXPECT_GT(judged, 0);
}

}  // namespace
}  // namespace cautery
