// 3.3.2, the set test, on the paper's situations built by hand from Kuhn grids (figure 2's fan,
// figure 4's planisphere, 3.1's pierce-through and separate components, sets that touch only at
// a vertex or an edge) and on random sets, judged by the independent validator.
#include "core/set_removability.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <set>

#include "core/manifold_validator.h"
#include "core/removability.h"
#include "testkit/carving.h"
#include "testkit/grid_mesh.h"

namespace cautery {
namespace {

using testkit::grid_mesh;
using testkit::grid_vertex;
using testkit::kuhn_tet;
using testkit::report_after_removing;

VertexId gv(int n, int x, int y, int z) { return VertexId(grid_vertex(n, n, x, y, z)); }

std::vector<TetId> star(const TetMesh& m, VertexId v) {
    std::vector<TetId> s;
    m.for_each_star_tet(v, [&](TetId t) { s.push_back(t); });
    return s;
}

int shared_vertices(const TetMesh& m, TetId a, TetId b) {
    int n = 0;
    for (VertexId v : m.vertices(a)) n += m.contains(b, v) ? 1 : 0;
    return n;
}

// A vertex at L-infinity distance >= 2 from the surface of a 5x5x5 grid: its star is inside
// and so is every vertex of its link.
TEST(SetTest, TheStarOfADeepVertexGoesWhole) {
    const TetMesh m = TetMesh::build(grid_mesh(5, 5, 5));
    const auto s = star(m, gv(5, 2, 2, 2));
    ASSERT_EQ(s.size(), 24u);  // the Kuhn star of an inner grid vertex
    const SetTestResult r = test_removable_set(m, s);
    EXPECT_TRUE(r.removable);
    EXPECT_TRUE(r.bad_vertices.empty());
    EXPECT_TRUE(r.bad_edges.empty());
    EXPECT_TRUE(report_after_removing(m, s).ok());
}

// The star of a corner of a 3x3x3 grid is its corner cube: removing it leaves a cube with a
// notch, a manifold; so does removing the star of a corner of the notch (the next cube).
TEST(SetTest, CornerCubesGoWhole) {
    TetMesh m = TetMesh::build(grid_mesh(3, 3, 3));
    const auto corner = star(m, gv(3, 0, 0, 0));
    ASSERT_EQ(corner.size(), 6u);
    EXPECT_TRUE(is_removable_set(m, corner));
    EXPECT_TRUE(report_after_removing(m, corner).ok());
    for (TetId t : corner) m.remove(t, 0);
    const auto next = star(m, gv(3, 1, 0, 0));  // what is left of it: cell (1, 0, 0)
    EXPECT_EQ(next.size(), 6u);
    EXPECT_TRUE(is_removable_set(m, next));
    EXPECT_TRUE(report_after_removing(m, next).ok());
}

// Two inner tets that share only a vertex (a bow-tie): each alone leaves a ball-shaped hole,
// both leave v's link a sphere with two holes.
TEST(SetTest, ABowTieBreaksItsCentreOnly) {
    const TetMesh m = TetMesh::build(grid_mesh(5, 5, 5));
    const VertexId v = gv(5, 2, 2, 2);
    const auto s = star(m, v);
    int cases = 0;
    for (TetId a : s)
        for (TetId b : s) {
            if (!(a < b) || shared_vertices(m, a, b) != 1) continue;
            const TetId pair[] = {a, b};
            const SetTestResult r = test_removable_set(m, pair);
            EXPECT_FALSE(r.removable);
            EXPECT_EQ(r.bad_vertices, std::vector<VertexId>{v});
            EXPECT_TRUE(r.bad_edges.empty());
            EXPECT_FALSE(report_after_removing(m, pair).ok());
            ++cases;
        }
    EXPECT_GT(cases, 10);
}

// Two inner tets that share only an edge: its fan falls in two pieces. At the edge's ends the
// new surface triangles still meet (through the edge), so the vertex test passes there; the
// broken fan is what the set test names.
TEST(SetTest, TwoTetsSharingOnlyAnEdgeBreakThatEdge) {
    const TetMesh m = TetMesh::build(grid_mesh(5, 5, 5));
    const auto s = star(m, gv(5, 2, 2, 2));
    int cases = 0;
    for (TetId a : s)
        for (TetId b : s) {
            if (!(a < b) || shared_vertices(m, a, b) != 2) continue;
            std::vector<VertexId> common;
            for (VertexId x : m.vertices(a))
                if (m.contains(b, x)) common.push_back(x);
            const TetId pair[] = {a, b};
            const SetTestResult r = test_removable_set(m, pair);
            EXPECT_FALSE(r.removable);
            EXPECT_EQ(r.bad_edges, std::vector<Edge>{Edge(common[0], common[1])});
            EXPECT_TRUE(r.bad_vertices.empty());
            EXPECT_FALSE(report_after_removing(m, pair).ok());
            ++cases;
        }
    EXPECT_GT(cases, 10);
}

// The same on the surface: two of the six tets of a slab's corner cube that share only its
// diagonal, an inner edge with both ends on the surface. Its fan falls in two pieces (for the
// vertex test's sake the whole fan is walked, and comes back to its start), and so do the fans
// of the surface edges the pair leaves hanging, as the validator says; the new surface triangles
// at every vertex still meet through those edges (at the slab's corner, the two notches in its
// link meet at the diagonal's other end), so no vertex is named.
TEST(SetTest, TwoCornerTetsSharingOnlyTheDiagonalBreakIt) {
    const TetMesh m = TetMesh::build(grid_mesh(3, 3, 1));
    const VertexId corner(grid_vertex(3, 3, 0, 0, 0)), far(grid_vertex(3, 3, 1, 1, 1));
    ASSERT_TRUE(m.is_surface_vertex(corner));
    ASSERT_TRUE(m.is_surface_vertex(far));
    const auto s = star(m, corner);
    ASSERT_EQ(s.size(), 6u);
    int cases = 0;
    for (TetId a : s)
        for (TetId b : s) {
            if (!(a < b) || shared_vertices(m, a, b) != 2) continue;
            const TetId pair[] = {a, b};
            const SetTestResult r = test_removable_set(m, pair);
            EXPECT_FALSE(r.removable);
            EXPECT_FALSE(is_removable_set(m, pair));
            const ManifoldReport brute = report_after_removing(m, pair);
            EXPECT_FALSE(brute.ok());
            std::vector<Edge> brute_edges;
            for (const auto& e : brute.edges)
                brute_edges.emplace_back(VertexId(e.a), VertexId(e.b));
            std::sort(brute_edges.begin(), brute_edges.end());
            EXPECT_EQ(r.bad_edges, brute_edges);
            EXPECT_EQ(std::count(r.bad_edges.begin(), r.bad_edges.end(), Edge(corner, far)), 1);
            EXPECT_TRUE(r.bad_vertices.empty());
            ++cases;
        }
    EXPECT_EQ(cases, 9);  // around the diagonal's cycle of six: 6 pairs two apart, 3 opposite
}

// Figure 2, left: the six Kuhn tets of a cube around its diagonal, one removed. The one opposite
// splits the fan; one side of it, or the whole rest, goes.
TEST(SetTest, Figure2TheSplitFanAndItsSides) {
    TetMesh m = TetMesh::build(grid_mesh(1, 1, 1));
    const std::array<std::array<int, 3>, 6> ring = {
        {{0, 1, 2}, {0, 2, 1}, {2, 0, 1}, {2, 1, 0}, {1, 2, 0}, {1, 0, 2}}};
    std::array<TetId, 6> fan{};
    for (int i = 0; i < 6; ++i) fan[i] = kuhn_tet(m, 1, 1, {0, 0, 0}, ring[i]);
    m.remove(fan[0], 0);
    const Edge diagonal(gv(1, 0, 0, 0), gv(1, 1, 1, 1));
    const TetId middle[] = {fan[3]};
    const SetTestResult r = test_removable_set(m, middle);
    EXPECT_FALSE(r.removable);
    EXPECT_EQ(r.bad_edges, std::vector<Edge>{diagonal});
    const TetId side[] = {fan[1], fan[2], fan[3]};
    EXPECT_TRUE(is_removable_set(m, side));
    const TetId rest[] = {fan[1], fan[2], fan[3], fan[4], fan[5]};
    EXPECT_TRUE(is_removable_set(m, rest));
    const TetId ends[] = {fan[1], fan[5]};  // both ends of the chain: the middle stays whole
    EXPECT_TRUE(is_removable_set(m, ends));
    const TetId gaps[] = {fan[2], fan[4]};  // two holes in the chain: three pieces
    EXPECT_EQ(test_removable_set(m, gaps).bad_edges, std::vector<Edge>{diagonal});
    for (const auto& set : {std::vector<TetId>(std::begin(side), std::end(side)),
                            std::vector<TetId>(std::begin(ends), std::end(ends))})
        EXPECT_TRUE(report_after_removing(m, set).ok());
}

// Figure 4: the planisphere of the bottom centre of a 2x2x1 slab. The tet with a face on the top
// whose fourth corner is that vertex punches a hole in it: the vertex's new surface is the hole's
// rim plus the bottom's old rim, two cycles. The tet's edges keep their fans.
TEST(SetTest, Figure4AHoleInThePlanisphere) {
    const TetMesh m = TetMesh::build(grid_mesh(2, 2, 1));
    const TetId t = kuhn_tet(m, 2, 2, {1, 1, 0}, {2, 0, 1});
    const VertexId centre = VertexId(grid_vertex(2, 2, 1, 1, 0));
    ASSERT_TRUE(m.contains(t, centre));
    const TetId one[] = {t};
    const SetTestResult r = test_removable_set(m, one);
    EXPECT_FALSE(r.removable);
    EXPECT_EQ(r.bad_vertices, std::vector<VertexId>{centre});
    EXPECT_TRUE(r.bad_edges.empty());
    // The verdict alone: the centre has this one tet of the set, whose only surface face is the
    // one opposite it (the shortcut for a vertex with one tet must not count that face).
    EXPECT_FALSE(is_removable_set(m, one));
}

// 3.1: removing one tet at a time can neither pierce a slab nor cut a bar in two without a
// singular step, but the whole cell goes at once. For each order of the cell's six tets, some
// step fails the set test; the whole cell passes (a slab with a square hole; two cubes).
void expect_only_the_whole_cell_goes(const TetMesh& mesh, std::uint32_t first_tet) {
    std::vector<TetId> cell;
    for (std::uint32_t i = 0; i < 6; ++i) cell.emplace_back(first_tet + i);
    EXPECT_TRUE(is_removable_set(mesh, cell));
    EXPECT_TRUE(report_after_removing(mesh, cell).ok());
    std::vector<int> order = {0, 1, 2, 3, 4, 5};
    int orders = 0;
    do {
        TetMesh m = mesh;
        bool blocked = false;
        for (int k : order) {
            const TetId t = cell[static_cast<std::size_t>(k)];
            const TetId one[] = {t};
            if (!is_removable_set(m, one)) {
                blocked = true;
                break;
            }
            m.remove(t, 0);
        }
        EXPECT_TRUE(blocked);
        ++orders;
    } while (std::next_permutation(order.begin(), order.end()));
    EXPECT_EQ(orders, 720);
}

TEST(SetTest, PierceThroughASlabOnlyAtOnce) {
    expect_only_the_whole_cell_goes(TetMesh::build(grid_mesh(3, 3, 1)),
                                    testkit::grid_cell_first_tet(3, 3, 1, 1, 0));
}

TEST(SetTest, SeparateTwoComponentsOnlyAtOnce) {
    expect_only_the_whole_cell_goes(TetMesh::build(grid_mesh(3, 1, 1)),
                                    testkit::grid_cell_first_tet(3, 1, 1, 0, 0));
}

// Two notches in the surface around a top vertex of a 4x4x2 slab, far apart in its link: the
// link stays a disk (the surface cycle around the vertex is cut in two places and rejoined by
// the notches' rims), so the pair goes; the set test follows the surface between them.
TEST(SetTest, TwoNotchesAroundOneSurfaceVertex) {
    const TetMesh m = TetMesh::build(grid_mesh(4, 4, 2));
    const VertexId v(grid_vertex(4, 4, 2, 2, 2));
    std::vector<TetId> notches;  // tets with a face on the top at v
    for (TetId t : star(m, v))
        if (m.surface_face_count(t) == 1) notches.push_back(t);
    int cases = 0;
    for (TetId a : notches)
        for (TetId b : notches) {
            if (!(a < b) || shared_vertices(m, a, b) != 1) continue;
            const TetId pair[] = {a, b};
            EXPECT_TRUE(is_removable_set(m, pair));
            EXPECT_TRUE(report_after_removing(m, pair).ok());
            ++cases;
        }
    EXPECT_GT(cases, 2);
}

TEST(SetTest, AgreesWithBruteForceOnRandomSets) {
    std::mt19937 rng(99);
    int removable = 0, not_removable = 0;
    for (unsigned seed = 1; seed <= 4; ++seed) {
        const TetMesh m = testkit::carved_grid(3, 3, 3, seed, 20);
        for (int trial = 0; trial < 150; ++trial) {
            // A random face-connected set of 2..6 tets (the interesting ones), or a scattered set.
            std::vector<TetId> set;
            TetId t(static_cast<std::uint32_t>(rng() % m.num_tets()));
            if (!m.alive(t)) continue;
            set.push_back(t);
            const std::size_t want = 2 + rng() % 5;
            for (int guard = 0; guard < 50 && set.size() < want; ++guard) {
                const TetId from = set[rng() % set.size()];
                const TetId n = (trial % 5 == 0)
                                    ? TetId(static_cast<std::uint32_t>(rng() % m.num_tets()))
                                    : m.neighbor(from, static_cast<int>(rng() % 4));
                if (n.valid() && m.alive(n) && std::find(set.begin(), set.end(), n) == set.end())
                    set.push_back(n);
            }
            const bool fast = is_removable_set(m, set);
            ASSERT_EQ(fast, testkit::report_after_removing(m, set).ok())
                << "seed " << seed << " trial " << trial;
            const SetTestResult full = test_removable_set(m, set);
            EXPECT_EQ(full.removable, fast);
            EXPECT_EQ(full.removable, full.bad_edges.empty() && full.bad_vertices.empty());
            (fast ? removable : not_removable)++;
        }
    }
    EXPECT_GT(removable, 20);
    EXPECT_GT(not_removable, 20);
}

// Large sets judged by the validator: boxes of 2 to 5 cells a side (cut at the grid) in a 7x7x7
// grid (a cavity, a notch or a cut through; now and then one tet left out), and sets of 20 to 150
// tets grown breadth-first (every other one ragged: some neighbours skipped) in carved 7x7x7 grids
// and in a small 3x3x3 one in turn. The set test looks tets and vertices up in per-thread marks
// sized to the largest mesh seen, and finds the edges of a set of more than 64 vertices another way
// than those of a smaller one.
TEST(SetTest, AgreesWithBruteForceOnLargeSets) {
    std::mt19937 rng(7);
    constexpr int n = 7;
    const TetMesh box_mesh = TetMesh::build(grid_mesh(n, n, n));
    const TetMesh small = testkit::carved_grid(3, 3, 3, 1, 10);
    int removable = 0, not_removable = 0, many_vertices = 0;
    for (unsigned seed = 1; seed <= 3; ++seed) {
        const TetMesh big = testkit::carved_grid(n, n, n, seed, 60);
        for (int trial = 0; trial < 60; ++trial) {
            const TetMesh& m = trial % 3 == 1 ? box_mesh : trial % 4 == 3 ? small : big;
            std::vector<TetId> set;
            if (&m == &box_mesh) {
                int lo[3], hi[3];
                for (int a = 0; a < 3; ++a) {
                    lo[a] = static_cast<int>(rng() % n);
                    hi[a] = std::min(n, lo[a] + 2 + static_cast<int>(rng() % 4));
                }
                for (int z = lo[2]; z < hi[2]; ++z)
                    for (int y = lo[1]; y < hi[1]; ++y)
                        for (int x = lo[0]; x < hi[0]; ++x)
                            for (std::uint32_t k = 0; k < 6; ++k)
                                set.push_back(
                                    TetId(testkit::grid_cell_first_tet(n, n, x, y, z) + k));
                if (trial % 5 == 0 && set.size() > 1) set.erase(set.begin() + rng() % set.size());
            } else {
                const TetId seed_tet(static_cast<std::uint32_t>(rng() % m.num_tets()));
                if (!m.alive(seed_tet)) continue;
                set.push_back(seed_tet);
                const std::size_t want = 20 + rng() % 131;
                for (std::size_t head = 0; head < set.size() && set.size() < want; ++head)
                    for (int f = 0; f < 4 && set.size() < want; ++f) {
                        const TetId t = m.neighbor(set[head], f);
                        if (t.valid() && (trial % 2 == 0 || rng() % 4 != 0) &&
                            std::find(set.begin(), set.end(), t) == set.end())
                            set.push_back(t);
                    }
            }
            std::set<VertexId> vertices;
            for (TetId t : set)
                for (VertexId v : m.vertices(t)) vertices.insert(v);
            many_vertices += vertices.size() > 64 ? 1 : 0;
            const bool fast = is_removable_set(m, set);
            ASSERT_EQ(fast, report_after_removing(m, set).ok())
                << "seed " << seed << " trial " << trial << ", " << set.size() << " tets";
            EXPECT_EQ(test_removable_set(m, set).removable, fast);
            (fast ? removable : not_removable)++;
        }
    }
    EXPECT_GT(removable, 10);
    EXPECT_GT(not_removable, 10);
    EXPECT_GT(many_vertices, 20);
    std::printf("large sets: %d removable, %d not, %d of more than 64 vertices\n", removable,
                not_removable, many_vertices);
}

TEST(SetTest, ReportsTheBrokenEdgeAndVertex) {
    // 2x1x1 grid: removing the whole left cell but one tet leaves it hanging by an edge or a
    // vertex; the diagnostic lists what the brute-force validator lists.
    const TetMesh m = TetMesh::build(grid_mesh(2, 2, 1));
    std::mt19937 rng(3);
    int checked = 0;
    for (int trial = 0; trial < 200; ++trial) {
        std::vector<TetId> set;
        for (int i = 0; i < 3; ++i) {
            const TetId t(static_cast<std::uint32_t>(rng() % m.num_tets()));
            if (std::find(set.begin(), set.end(), t) == set.end()) set.push_back(t);
        }
        const SetTestResult r = test_removable_set(m, set);
        const ManifoldReport brute = testkit::report_after_removing(m, set);
        std::vector<Edge> brute_edges;
        for (const auto& e : brute.edges) brute_edges.emplace_back(VertexId(e.a), VertexId(e.b));
        std::sort(brute_edges.begin(), brute_edges.end());
        std::vector<Edge> fast_edges = r.bad_edges;
        std::sort(fast_edges.begin(), fast_edges.end());
        EXPECT_EQ(fast_edges, brute_edges) << "trial " << trial;
        for (const auto& v : brute.vertices) {
            // A vertex the validator rejects is either reported, or sits on a reported edge.
            const VertexId id(v.vertex);
            const bool listed =
                std::find(r.bad_vertices.begin(), r.bad_vertices.end(), id) != r.bad_vertices.end();
            bool on_edge = false;
            for (const Edge& e : r.bad_edges) on_edge = on_edge || e.a == id || e.b == id;
            EXPECT_TRUE(listed || on_edge) << "trial " << trial << " vertex " << v.vertex;
        }
        ++checked;
    }
    EXPECT_EQ(checked, 200);
}

}  // namespace
}  // namespace cautery
