// CutLinks against two independent judges: a brute force over the raw arrays (the boundary of a
// vertex's link after the removal, in pieces, counted from the triangles of its alive tets), which
// it must equal, and the manifold validator, which must reject every vertex it says is cut. The
// set test's stage 3 failures must be cuts (what the solver keeps them for). Grids and carved
// grids, random sets from a printed seed; a double cone for the size limits.
#include "core/cut_links.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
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

// The pieces of the boundary of v's link once `set` is removed, from the raw arrays: each alive
// tet at v left gives its link triangle; an edge of one triangle only is on the boundary.
int boundary_pieces(const TetMesh& m, VertexId v, const std::vector<TetId>& set) {
    const MeshData d = m.to_data();
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
    for (std::uint32_t t = 0; t < d.tets.size(); ++t) {
        if (d.removed_at[t] >= 0 || std::count(set.begin(), set.end(), TetId(t)) > 0) continue;
        const auto& c = d.tets[t];
        if (std::find(c.begin(), c.end(), v.value()) == c.end()) continue;
        std::vector<std::uint32_t> tri;
        for (std::uint32_t x : c)
            if (x != v.value()) tri.push_back(x);
        for (int i = 0; i < 3; ++i) {
            const std::uint32_t a = tri[i], b = tri[(i + 1) % 3];
            ++uses[{std::min(a, b), std::max(a, b)}];
        }
    }
    std::map<std::uint32_t, std::uint32_t> parent;
    const auto root = [&](std::uint32_t x) {
        while (parent[x] != x) x = parent[x];
        return x;
    };
    for (const auto& [edge, n] : uses) {
        if (n != 1) continue;
        for (std::uint32_t x : {edge.first, edge.second}) parent.emplace(x, x);
        parent[root(edge.first)] = root(edge.second);
    }
    int pieces = 0;
    for (const auto& [x, p] : parent) pieces += root(x) == x ? 1 : 0;
    return pieces;
}

bool validator_rejects_vertex(const TetMesh& m, VertexId v, const std::vector<TetId>& set) {
    const ManifoldReport r = testkit::report_after_removing(m, set);
    return std::any_of(r.vertices.begin(), r.vertices.end(),
                       [&](const VertexProblem& p) { return p.vertex == v.value(); });
}

std::vector<TetMesh> meshes() {
    std::vector<TetMesh> out;
    out.push_back(TetMesh::build(testkit::grid_mesh(3, 3, 2)));
    for (unsigned s = 1; s <= 3; ++s) out.push_back(testkit::carved_grid(3, 3, 3, s, 25));
    return out;
}

TEST(CutLinks, OneVertexAtATimeAgreesWithTheRawArrays) {
    const unsigned seed = 20261228;
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    int cut = 0, whole = 0;
    const std::vector<TetMesh> all = meshes();
    for (std::size_t k = 0; k < all.size(); ++k) {
        const TetMesh& m = all[k];
        for (int trial = 0; trial < 60; ++trial) {
            const std::vector<TetId> set = testkit::random_tet_set(m, rng);
            if (set.empty()) continue;
            std::set<VertexId> near;
            for (TetId t : set)
                for (VertexId v : m.vertices(t)) {
                    near.insert(v);
                    for (TetId u : m.incident_tets(v))
                        for (VertexId w : m.vertices(u)) near.insert(w);
                }
            for (const VertexId v : near) {
                CutLinks links;
                const bool kept = links.add(m, v);
                bool alive_star = false;
                m.for_each_star_tet(v, [&](TetId) { alive_star = true; });
                ASSERT_EQ(kept, alive_star) << "vertex " << v.value();
                if (!kept) continue;
                const bool want = boundary_pieces(m, v, set) >= 2;
                ASSERT_EQ(links.cuts(set), want)
                    << "mesh " << k << " trial " << trial << " vertex " << v.value();
                if (want) {
                    EXPECT_TRUE(validator_rejects_vertex(m, v, set))
                        << "mesh " << k << " trial " << trial << " vertex " << v.value();
                    ++cut;
                } else {
                    ++whole;
                }
            }
        }
    }
    EXPECT_GT(cut, 50);
    EXPECT_GT(whole, 1000);
}

TEST(CutLinks, TheSetTestsVertexFailuresAreCuts) {
    const unsigned seed = 20261229;
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    int at_vertex = 0, several = 0;
    const std::vector<TetMesh> all = meshes();
    for (int trial = 0; trial < 2000; ++trial) {
        const TetMesh& m = all[static_cast<std::size_t>(trial) % all.size()];
        const std::vector<TetId> set = testkit::random_tet_set(m, rng);
        if (set.empty()) continue;
        SetTestFailure failure;
        if (is_removable_set(m, set, failure) || failure.edge.a.valid()) continue;
        ASSERT_TRUE(failure.vertex.valid()) << "trial " << trial;
        CutLinks links;
        ASSERT_TRUE(links.add(m, failure.vertex));
        EXPECT_TRUE(links.cuts(set)) << "trial " << trial << " vertex " << failure.vertex.value();
        EXPECT_TRUE(validator_rejects_vertex(m, failure.vertex, set)) << "trial " << trial;
        ++at_vertex;
        // Kept with other vertices (the set's others), it still refuses the set.
        for (TetId t : set)
            for (VertexId v : m.vertices(t)) links.add(m, v);
        EXPECT_TRUE(links.cuts(set));
        several += links.size() > 1 ? 1 : 0;
    }
    EXPECT_GT(at_vertex, 30);
    EXPECT_GT(several, 20);
}

TEST(CutLinks, KeepsAtMostItsLimits) {
    // testkit::double_cone(n): the star of the centre 0 has 2n tets.
    {
        const TetMesh m = TetMesh::build(testkit::double_cone(33));
        CutLinks links;
        EXPECT_FALSE(links.add(m, VertexId(0)));  // 66 tets
        EXPECT_TRUE(links.add(m, VertexId(1)));   // 33
        EXPECT_FALSE(links.add(m, VertexId(1)));  // kept once
        EXPECT_EQ(links.size(), 1u);
    }
    const TetMesh m = TetMesh::build(testkit::double_cone(32));
    CutLinks links;
    ASSERT_TRUE(links.add(m, VertexId(0)));  // 64 tets
    // A tet of the upper cone and one of the lower, apart: the link of 0 (a sphere) keeps two
    // holes. (Two of the upper cone would share the apex: holes touching at a link vertex.)
    const std::vector<TetId> two = {TetId(3), TetId(52)};
    const std::vector<TetId> pinched = {TetId(3), TetId(20)};
    EXPECT_EQ(boundary_pieces(m, VertexId(0), pinched), 1);
    EXPECT_FALSE(links.cuts(pinched));  // the validator's to reject: not a cut
    EXPECT_EQ(boundary_pieces(m, VertexId(0), two), 2);
    EXPECT_TRUE(links.cuts(two));
    const std::vector<TetId> beside = {TetId(3), TetId(4)};
    EXPECT_FALSE(links.cuts(beside));
    std::vector<TetId> every;
    for (std::uint32_t t = 0; t < 64; ++t) every.emplace_back(t);
    EXPECT_FALSE(links.cuts(every));  // the whole star: the vertex goes

    // No more than kMaxVertices, and none whose star is dead.
    TetMesh grid = TetMesh::build(testkit::grid_mesh(3, 3, 3));
    CutLinks many;
    std::size_t kept = 0;
    for (std::uint32_t v = 0; v < 20; ++v) kept += many.add(grid, VertexId(v)) ? 1 : 0;
    EXPECT_EQ(kept, CutLinks::kMaxVertices);
    CutLinks dead;
    for (TetId t : grid.incident_tets(VertexId(0))) grid.remove(t, 0);
    EXPECT_FALSE(dead.add(grid, VertexId(0)));
}

}  // namespace
}  // namespace cautery
