// 3.3.1 and 3.3.2 against brute force: remove, then ask the independent validator.
#include "core/removability.h"

#include <gtest/gtest.h>

#include <map>
#include <random>

#include "core/manifold_validator.h"
#include "core/plan.h"
#include "core/solver.h"
#include "testkit/carving.h"
#include "testkit/grid_mesh.h"

namespace cautery {
namespace {

using testkit::grid_mesh;

bool brute_force_removable(const TetMesh& mesh, std::span<const TetId> set) {
    return testkit::report_after_removing(mesh, set).ok();
}

// Carves a grid with the solver so that the surface gets complicated, checking every step.
TetMesh carved_grid(int nx, int ny, int nz, unsigned seed, int steps) {
    return testkit::carved_grid(nx, ny, nz, seed, steps, {}, [&](const TetMesh& m) {
        EXPECT_TRUE(check_manifold(m.to_data()).ok()) << "seed " << seed;
    });
}

TEST(SingleTetTest, AgreesWithBruteForceInEveryCase) {
    // (surface faces, verdict) -> times seen
    std::map<std::pair<int, bool>, int> seen;
    for (unsigned seed = 1; seed <= 6; ++seed) {
        const TetMesh m = carved_grid(4, 3, 2 + static_cast<int>(seed % 2), seed,
                                      10 * static_cast<int>(seed - 1));
        ASSERT_TRUE(check_manifold(m.to_data()).ok());
        for (std::uint32_t i = 0; i < m.num_tets(); ++i) {
            const TetId t(i);
            if (!m.alive(t)) continue;
            const TetId one[] = {t};
            const bool fast = is_removable(m, t);
            ASSERT_EQ(fast, brute_force_removable(m, one))
                << "seed " << seed << " tet " << i << " faces " << m.surface_face_count(t);
            EXPECT_EQ(fast, is_removable_set(m, one));
            ++seen[{m.surface_face_count(t), fast}];
        }
    }
    for (int k = 0; k <= 2; ++k) {
        EXPECT_GT((seen[{k, true}]), 0) << k << " surface faces, removable";
        EXPECT_GT((seen[{k, false}]), 0) << k << " surface faces, not removable";
    }
    EXPECT_GT((seen[{3, true}]), 0);
    EXPECT_EQ((seen[{3, false}]), 0);
}

TEST(SingleTetTest, FloatingTetAndPyramid) {
    MeshData d;
    d.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
    d.tets = {{0, 1, 2, 3}};
    EXPECT_TRUE(is_removable(TetMesh::build(d), TetId(0)));  // 4 surface faces
    d.tets = {{0, 1, 2, 3}, {1, 2, 3, 4}};
    const TetMesh two = TetMesh::build(d);
    EXPECT_EQ(two.surface_face_count(TetId(0)), 3);
    EXPECT_TRUE(is_removable(two, TetId(0)));
}

TEST(SetTest, AgreesWithBruteForceOnRandomSets) {
    std::mt19937 rng(99);
    int removable = 0, not_removable = 0;
    for (unsigned seed = 1; seed <= 4; ++seed) {
        const TetMesh m = carved_grid(3, 3, 3, seed, 20);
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
            ASSERT_EQ(fast, brute_force_removable(m, set)) << "seed " << seed << " trial " << trial;
            const SetTestResult full = test_removable_set(m, set);
            EXPECT_EQ(full.removable, fast);
            EXPECT_EQ(full.removable, full.bad_edges.empty() && full.bad_vertices.empty());
            (fast ? removable : not_removable)++;
        }
    }
    EXPECT_GT(removable, 20);
    EXPECT_GT(not_removable, 20);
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
        MeshData d = m.to_data();
        for (TetId t : set) d.removed_at[t.value()] = 0;
        const ManifoldReport brute = check_manifold(d);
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
