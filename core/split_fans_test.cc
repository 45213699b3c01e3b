// SplitFans against the independent validator: a kept edge is split by a set exactly when the
// validator, after the set's removal, finds that edge's fan in two pieces or more. On grids and
// carved grids (fans of 1 to 6 tets, chains and cycles, random sets from a printed seed) and on a
// double cone (one fan of 64 tets, a cycle or a chain; larger ones are not kept).
#include "core/split_fans.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "core/manifold_validator.h"
#include "core/set_removability.h"
#include "testkit/carving.h"
#include "testkit/grid_mesh.h"

namespace cautery {
namespace {

std::vector<Edge> edges_of(const TetMesh& m, std::span<const TetId> tets) {
    std::set<Edge> edges;
    for (TetId t : tets) {
        const auto v = m.vertices(t);
        for (int i = 0; i < 4; ++i)
            for (int j = i + 1; j < 4; ++j) edges.insert(Edge(v[i], v[j]));
    }
    return {edges.begin(), edges.end()};
}

// The edges the validator finds in pieces once `set` is removed.
std::set<Edge> split_by_validator(const TetMesh& m, std::span<const TetId> set) {
    std::set<Edge> out;
    for (const EdgeProblem& p : testkit::report_after_removing(m, set).edges)
        out.insert(Edge(VertexId(p.a), VertexId(p.b)));
    return out;
}

TEST(SplitFans, OneEdgeAtATimeAgreesWithTheValidator) {
    const unsigned seed = 20261225;
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    std::vector<TetMesh> meshes;
    meshes.push_back(TetMesh::build(testkit::grid_mesh(3, 3, 2)));
    for (unsigned s = 1; s <= 3; ++s) meshes.push_back(testkit::carved_grid(3, 3, 3, s, 25));
    int split = 0, kept = 0, closed_split = 0;
    for (std::size_t k = 0; k < meshes.size(); ++k) {
        const TetMesh& m = meshes[k];
        for (int trial = 0; trial < 120; ++trial) {
            const std::vector<TetId> set = testkit::random_tet_set(m, rng);
            if (set.empty()) continue;
            const std::set<Edge> brute = split_by_validator(m, set);
            // The set's edges (only they can be split) and the edges of tets beside it.
            std::vector<TetId> near = set;
            for (TetId t : set)
                for (int f = 0; f < 4; ++f)
                    if (const TetId n = m.neighbor(t, f); n.valid()) near.push_back(n);
            for (const Edge& e : edges_of(m, near)) {
                SplitFans fans;
                ASSERT_TRUE(fans.add(m, e))
                    << "mesh " << k << " edge " << e.a.value() << "-" << e.b.value();
                const bool want = brute.count(e) > 0;
                ASSERT_EQ(fans.splits(set), want) << "mesh " << k << " trial " << trial << " edge "
                                                  << e.a.value() << "-" << e.b.value();
                (want ? split : kept)++;
                if (want && !m.is_surface_edge(e)) ++closed_split;
            }
        }
    }
    EXPECT_GT(split, 100);
    EXPECT_GT(closed_split, 10);  // cycles (inner edges) split as well as chains
    EXPECT_GT(kept, 1000);
}

TEST(SplitFans, ManyEdgesSplitWhenOneDoes) {
    const unsigned seed = 20261226;
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    const TetMesh m = testkit::carved_grid(4, 3, 3, 5, 30);
    int split = 0, whole = 0;
    for (int trial = 0; trial < 300; ++trial) {
        // Up to kMaxFans edges of a random set, then another random set judged against all.
        std::vector<Edge> edges = edges_of(m, testkit::random_tet_set(m, rng));
        std::shuffle(edges.begin(), edges.end(), rng);
        SplitFans fans;
        std::set<Edge> kept;
        for (const Edge& e : edges)
            if (fans.add(m, e)) kept.insert(e);
        ASSERT_EQ(kept.size(), std::min(edges.size(), SplitFans::kMaxFans));
        ASSERT_EQ(fans.size(), kept.size());
        const std::vector<TetId> set = testkit::random_tet_set(m, rng);
        if (set.empty()) continue;
        bool want = false;
        for (const Edge& e : split_by_validator(m, set)) want = want || kept.count(e) > 0;
        ASSERT_EQ(fans.splits(set), want) << "trial " << trial;
        (want ? split : whole)++;
    }
    EXPECT_GT(split, 20);
    EXPECT_GT(whole, 20);
}

std::vector<TetId> ids(std::initializer_list<std::uint32_t> v) {
    std::vector<TetId> out;
    for (std::uint32_t t : v) out.emplace_back(t);
    std::sort(out.begin(), out.end());
    return out;
}

// On testkit::double_cone(n), the edge (0, 1) has a cycle of tets 0..n-1 around it.
TEST(SplitFans, AFanOfSixtyFourTetsIsKeptAndALargerOneIsNot) {
    const Edge axis(VertexId(0), VertexId(1));
    {
        const TetMesh m = TetMesh::build(testkit::double_cone(65));
        SplitFans fans;
        EXPECT_FALSE(fans.add(m, axis));
        EXPECT_EQ(fans.size(), 0u);
    }
    const TetMesh cycle = TetMesh::build(testkit::double_cone(64));
    SplitFans fans;
    ASSERT_TRUE(fans.add(cycle, axis));
    EXPECT_FALSE(fans.add(cycle, axis));  // kept once
    const auto check = [&](const TetMesh& m, const std::vector<TetId>& set) {
        EXPECT_EQ(fans.splits(set), split_by_validator(m, set).count(axis) > 0)
            << set.size() << " tets from " << set.front().value();
    };
    for (const auto& set : {ids({0}), ids({0, 32}), ids({0, 63}), ids({5, 6, 7}), ids({1, 62}),
                            ids({63}), ids({0, 1, 2, 40})})
        check(cycle, set);
    EXPECT_TRUE(fans.splits(ids({0, 32})));
    EXPECT_FALSE(fans.splits(ids({0, 63})));    // the run that stays goes through neither end
    EXPECT_FALSE(fans.splits(ids({70, 100})));  // the lower cone: not in the fan

    // A chain of 64: the cone of 65 with tet 64 removed (the axis fan opens there).
    TetMesh chain = TetMesh::build(testkit::double_cone(65));
    chain.remove(TetId(64), 0);
    chain.remove(TetId(129), 0);
    SplitFans open;
    ASSERT_TRUE(open.add(chain, axis));
    for (const auto& set :
         {ids({0}), ids({63}), ids({0, 1}), ids({30}), ids({0, 63}), ids({10, 50})}) {
        EXPECT_EQ(open.splits(set), split_by_validator(chain, set).count(axis) > 0)
            << set.size() << " tets from " << set.front().value();
    }
    EXPECT_TRUE(open.splits(ids({30})));
    EXPECT_FALSE(open.splits(ids({0, 1})));
}

TEST(SplitFans, TheSetTestNamesTheEdgeItFailsAt) {
    // Whenever the set test says no at an edge, that edge is one the validator finds split, and
    // SplitFans holding it refuses the set too.
    const unsigned seed = 20261227;
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    int named = 0, at_vertex = 0;
    for (unsigned s = 1; s <= 3; ++s) {
        const TetMesh m = testkit::carved_grid(3, 3, 3, s, 20);
        for (int trial = 0; trial < 150; ++trial) {
            const std::vector<TetId> set = testkit::random_tet_set(m, rng);
            if (set.empty()) continue;
            SetTestFailure failure{Edge(VertexId(7), VertexId(9)), VertexId(3)};
            const bool removable = is_removable_set(m, set, failure);
            ASSERT_EQ(removable, is_removable_set(m, set));
            const std::set<Edge> brute = split_by_validator(m, set);
            const Edge e = failure.edge;
            if (removable || !e.a.valid()) {
                EXPECT_FALSE(e.a.valid() || e.b.valid());
                // No, and not at an edge: at a vertex (core/cut_links_test.cc).
                EXPECT_EQ(failure.vertex.valid(), !removable);
                if (!removable) {
                    EXPECT_TRUE(brute.empty()) << "trial " << trial;  // stage 2 passed every edge
                    ++at_vertex;
                }
                continue;
            }
            EXPECT_FALSE(failure.vertex.valid());  // the first failure only
            ASSERT_EQ(brute.count(e), 1u) << "trial " << trial;
            SplitFans fans;
            ASSERT_TRUE(fans.add(m, e));
            EXPECT_TRUE(fans.splits(set));
            ++named;
        }
    }
    EXPECT_GT(named, 50);
    EXPECT_GT(at_vertex, 5);
}

}  // namespace
}  // namespace cautery
