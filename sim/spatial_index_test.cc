// The kd-tree index against brute force, before and while tets disappear (lazy rebuilds
// included), and the tissue contact depth on a box whose geometry is known.
#include "sim/spatial_index.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/random.h"
#include "sim/tissue_contact.h"
#include "testkit/grid_mesh.h"

namespace cautery::sim {
namespace {

std::vector<TetId> brute_within(const TetMesh& m, const Point3& p, double r) {
    std::vector<std::pair<double, TetId>> hits;
    for (std::uint32_t i = 0; i < m.num_tets(); ++i) {
        const TetId t(i);
        if (!m.alive(t)) continue;
        const auto v = m.vertices(t);
        Point3 c{0, 0, 0};
        for (VertexId x : v) c = c + m.point(x);
        c = 0.25 * c;
        const double d = std::sqrt(squared_distance(c, p));
        if (d <= r) hits.push_back({d, t});
    }
    std::sort(hits.begin(), hits.end());
    std::vector<TetId> out;
    for (const auto& h : hits) out.push_back(h.second);
    return out;
}

TEST(SpatialIndex, MatchesBruteForceWhileTetsDie) {
    const std::uint64_t seed = 4242;
    SCOPED_TRACE("seed " + std::to_string(seed));
    Random rng(seed);
    TetMesh mesh = TetMesh::build(testkit::grid_mesh(6, 5, 4));
    SpatialIndex index(mesh);
    std::size_t rounds = 0;
    while (mesh.num_alive_tets() > 20) {
        for (int q = 0; q < 20; ++q) {
            const Point3 p{rng.uniform(-1, 7), rng.uniform(-1, 6), rng.uniform(-1, 5)};
            const double r = rng.uniform(0.1, 2.0);
            std::vector<TetId> got;
            for (const TetHit& h : index.within(p, r)) got.push_back(h.tet);
            EXPECT_EQ(got, brute_within(mesh, p, r));
            const TetHit n = index.nearest(p);
            const auto all = brute_within(mesh, p, 100);
            ASSERT_FALSE(all.empty());
            ASSERT_TRUE(n.tet.valid());
            EXPECT_NEAR(n.distance, std::sqrt(squared_distance(centroid(mesh, all.front()), p)),
                        1e-12);
        }
        // Kill a tenth of what is alive (the index need not stay manifold-relevant here).
        for (std::uint32_t i = 0; i < mesh.num_tets(); ++i)
            if (mesh.alive(TetId(i)) && rng.chance(0.1)) mesh.remove(TetId(i), 0);
        ++rounds;
    }
    EXPECT_GT(index.rebuilds(), 0u) << "after " << rounds << " rounds";
}

TEST(SpatialIndex, FindsNothingOnceEveryTetIsGone) {
    TetMesh mesh = TetMesh::build(testkit::grid_mesh(1, 1, 1));
    SpatialIndex index(mesh);
    EXPECT_EQ(index.within({0.5, 0.5, 0.5}, 1.0).size(), 6u);
    for (std::uint32_t i = 0; i < mesh.num_tets(); ++i) mesh.remove(TetId(i), 0);
    EXPECT_TRUE(index.within({0.5, 0.5, 0.5}, 1.0).empty());  // rebuilt lazily, empty
    EXPECT_FALSE(index.nearest({0.5, 0.5, 0.5}).tet.valid());
    EXPECT_FALSE(tissue_contact(mesh, index, {0.5, 0.5, 0.5}, {0, 0, -1}).tet.valid());
}

TEST(TissueContact, DepthIsTheShaftLengthBelowTheSurface) {
    // A 4x4x3 box: the top is z = 3. A shaft coming straight down.
    TetMesh mesh = TetMesh::build(testkit::grid_mesh(4, 4, 3));
    SpatialIndex index(mesh);
    const Point3 down{0, 0, -1};
    const Contact in = tissue_contact(mesh, index, {1.3, 2.1, 2.25}, down);
    EXPECT_TRUE(in.tet.valid());
    EXPECT_NEAR(in.depth, 0.75, 1e-9);
    const Contact deep = tissue_contact(mesh, index, {2.7, 0.4, 0.5}, down);
    EXPECT_NEAR(deep.depth, 2.5, 1e-9);
    const Contact out = tissue_contact(mesh, index, {2.0, 2.0, 3.5}, down);
    EXPECT_FALSE(out.tet.valid());
    EXPECT_EQ(out.depth, 0.0);
    const Contact beside = tissue_contact(mesh, index, {5.0, 2.0, 1.0}, down);
    EXPECT_FALSE(beside.tet.valid());
    // A slanted shaft: the length inside is the vertical depth over the cosine.
    const Point3 slant = (1.0 / std::sqrt(2.0)) * Point3{1, 0, -1};
    const Contact s = tissue_contact(mesh, index, {2.0, 2.0, 2.0}, slant);
    EXPECT_NEAR(s.depth, std::sqrt(2.0), 1e-9);
    const Point3 f = penalty_force(s, slant, 2.0);
    EXPECT_NEAR(f.x, -2.0, 1e-9);  // pushes back up the shaft, stiffness * depth
    EXPECT_NEAR(f.z, 2.0, 1e-9);
    // Carve the cell under the tip: the tip is then in the cavity, outside the tissue.
    for (int k = 0; k < 6; ++k)
        mesh.remove(TetId(testkit::grid_cell_first_tet(4, 4, 1, 2, 2) + k), 0);
    const Contact cavity = tissue_contact(mesh, index, {1.3, 2.1, 2.25}, down);
    EXPECT_FALSE(cavity.tet.valid());
}

}  // namespace
}  // namespace cautery::sim
