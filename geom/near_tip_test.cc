// The near-tip query against a brute-force scan written here (every tet, the centroid, the
// squared distance, sorted by (squared distance, id)), before and while tets die, with lazy
// rebuilds, with the caller's own liveness, and on the ties of a Kuhn grid.
#include "geom/near_tip.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "testkit/grid_mesh.h"

namespace cautery {
namespace {

template <class Alive>
std::vector<TetId> brute_within(const MeshData& d, const Point3& p, double r, Alive alive) {
    std::vector<std::pair<double, std::uint32_t>> hits;
    for (std::uint32_t i = 0; i < d.tets.size(); ++i) {
        if (!alive(i)) continue;
        const auto& v = d.tets[i];
        const Point3 c = 0.25 * (d.points[v[0]] + d.points[v[1]] + d.points[v[2]] + d.points[v[3]]);
        const double d2 = squared_distance(c, p);
        if (d2 <= r * r) hits.emplace_back(d2, i);
    }
    std::sort(hits.begin(), hits.end());
    std::vector<TetId> out;
    for (const auto& h : hits) out.push_back(TetId(h.second));
    return out;
}

std::vector<TetId> ids(const std::vector<TetHit>& hits) {
    std::vector<TetId> out;
    for (const TetHit& h : hits) out.push_back(h.tet);
    return out;
}

// Query points on and off the lattice (cell centres, vertices, edge midpoints: many ties) and
// radii across one to several cells.
std::vector<Point3> probes() {
    std::vector<Point3> p;
    for (int i = -1; i <= 13; ++i)
        for (int j = -1; j <= 9; j += 2)
            for (int k = -1; k <= 7; k += 3)
                p.push_back({0.5 * i, 0.5 * j + 0.25 * (i % 2), 0.5 * k});
    // Far from every centroid: nearest() must go past its bounded first tries.
    for (double far : {9.0, 40.0, 1e4}) {
        p.push_back({far, 2.5, 2.0});
        p.push_back({-far, -far, far});
    }
    return p;
}

TEST(NearTip, MatchesBruteForceWhileTetsDie) {
    const MeshData data = testkit::grid_mesh(6, 5, 4);
    TetMesh mesh = TetMesh::build(data);
    NearTipIndex index(mesh);
    const auto points = probes();
    std::size_t round = 0, checked = 0;
    while (mesh.num_alive_tets() > 20) {
        index.rebuild_if_mostly_dead(mesh);
        EXPECT_LE(2 * (index.indexed() - mesh.num_alive_tets()), index.indexed());
        for (std::size_t q = 0; q < points.size(); ++q) {
            const Point3& p = points[q];
            const double r = 0.3 + 0.45 * static_cast<double>((q + round) % 5);
            const auto alive = [&](std::uint32_t t) { return mesh.alive(TetId(t)); };
            const std::vector<TetHit> got = index.within(p, r, mesh);
            ASSERT_EQ(ids(got), brute_within(data, p, r, alive))
                << "round " << round << " query " << q;
            for (const TetHit& h : got)
                EXPECT_DOUBLE_EQ(h.distance,
                                 std::sqrt(squared_distance(tet_centroid(mesh, h.tet), p)));
            const auto all = brute_within(data, p, 1e9, alive);
            const TetHit n = index.nearest(p, mesh);
            ASSERT_FALSE(all.empty());
            EXPECT_EQ(n.tet, all.front()) << "round " << round << " query " << q;
            EXPECT_DOUBLE_EQ(n.distance, std::sqrt(squared_distance(tet_centroid(mesh, n.tet), p)));
            ++checked;
        }
        // Kill about a tenth of what is alive (the query does not need a manifold mesh).
        for (std::uint32_t i = 0; i < mesh.num_tets(); ++i)
            if (mesh.alive(TetId(i)) && (i * 7919u + round * 104729u) % 10 == 0)
                mesh.remove(TetId(i), 0);
        ++round;
    }
    EXPECT_GT(index.rebuilds(), 0u) << "after " << round << " rounds";
    EXPECT_GT(checked, 1000u);
}

TEST(NearTip, TheCallersOwnLivenessAndMeshData) {
    MeshData data = testkit::grid_mesh(4, 3, 3);
    data.removed_at.assign(data.tets.size(), -1);
    for (std::uint32_t t = 0; t < data.tets.size(); t += 3) data.removed_at[t] = 0;
    NearTipIndex index(data);
    EXPECT_EQ(index.indexed(), data.tets.size() - (data.tets.size() + 2) / 3);
    std::vector<char> alive(data.tets.size(), 1);
    for (std::uint32_t t = 0; t < data.tets.size(); ++t) alive[t] = data.removed_at[t] < 0;
    for (std::uint32_t t = 1; t < data.tets.size(); t += 5) alive[t] = 0;  // the caller's removals
    const auto is_alive = [&](std::uint32_t t) { return alive[t] != 0; };
    std::vector<TetHit> out{{TetId(0), 42}};  // replaced, not appended to
    for (const Point3& p : probes()) {
        index.within(
            p, 1.1, [&](TetId t) { return alive[t.value()] != 0; }, out);
        EXPECT_EQ(ids(out), brute_within(data, p, 1.1, is_alive));
    }
    EXPECT_EQ(tet_centroid(data, 7).x, index.centroid(TetId(7)).x);
}

//! Tets whose corners are random points of a cloud of the given shape (the query needs no valid
//! mesh): a box, a flat sheet, a line, a dense cluster with far outliers, a tiny cloud far from
//! the origin, and one point repeated.
MeshData cloud(int shape, std::mt19937_64& rng, std::size_t tets) {
    std::uniform_real_distribution<double> u(0, 1);
    MeshData d;
    for (std::size_t i = 0; i < 4 * tets; ++i) {
        const double x = u(rng), y = u(rng), z = u(rng);
        switch (shape) {
            case 0: d.points.push_back({4 * x, 3 * y, 2 * z}); break;
            case 1: d.points.push_back({4 * x, 3 * y, 0.5}); break;
            case 2: d.points.push_back({4 * x, 1, 1}); break;
            case 3:
                d.points.push_back(i % 50 == 0 ? Point3{100 * x, -100 * y, 50 * z}
                                               : Point3{1e-3 * x, 1e-3 * y, 1e-3 * z});
                break;
            case 4: d.points.push_back({1e8 + 1e-4 * x, -3e7 + 1e-4 * y, 1e-4 * z}); break;
            default: d.points.push_back({0.25, 0.5, 0.75}); break;
        }
    }
    for (std::uint32_t t = 0; t < tets; ++t)
        d.tets.push_back({4 * t, 4 * t + 1, 4 * t + 2, 4 * t + 3});
    return d;
}

TEST(NearTip, MatchesBruteForceOnUnevenClouds) {
    const std::uint64_t seed = 7001;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-0.2, 1.2);
    std::size_t checked = 0;
    for (int shape = 0; shape < 6; ++shape) {
        const MeshData data = cloud(shape, rng, 300);
        NearTipIndex index(data);
        std::vector<char> alive(data.tets.size(), 1);
        const auto is_alive = [&](std::uint32_t t) { return alive[t] != 0; };
        const NearTipIndex::Alive alive_fn = [&](TetId t) { return alive[t.value()] != 0; };
        Point3 lo = data.points[0], hi = lo;
        for (const Point3& p : data.points) {
            lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
            hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
        }
        const Point3 size = hi - lo;
        for (int round = 0; round < 4; ++round) {
            for (int q = 0; q < 60; ++q) {
                SCOPED_TRACE(testing::Message() << "seed " << seed << " shape " << shape
                                                << " round " << round << " query " << q);
                // Inside and around the cloud's box, or on one of its centroids.
                Point3 p{lo.x + u(rng) * size.x, lo.y + u(rng) * size.y, lo.z + u(rng) * size.z};
                if (q % 7 == 0) p = tet_centroid(data, static_cast<std::uint32_t>(rng() % 300));
                const double widest = std::max({size.x, size.y, size.z, 1e-300});
                const double r = widest * std::ldexp(1.0, -static_cast<int>(rng() % 8));
                EXPECT_EQ(ids(index.within(p, r, alive_fn)), brute_within(data, p, r, is_alive));
                const auto all = brute_within(data, p, 1e300, is_alive);
                const TetHit n = index.nearest(p, alive_fn);
                if (all.empty()) {
                    EXPECT_FALSE(n.tet.valid());
                } else {
                    EXPECT_EQ(n.tet, all.front());
                }
                ++checked;
            }
            for (std::size_t t = 0; t < alive.size(); ++t)  // most die: long ring searches
                if (rng() % 3 != 0) alive[t] = 0;
        }
    }
    EXPECT_EQ(checked, 6u * 4 * 60);
}

TEST(NearTip, NothingForNoRadiusOrNoTet) {
    TetMesh mesh = TetMesh::build(testkit::grid_mesh(1, 1, 1));
    NearTipIndex index(mesh);
    EXPECT_EQ(index.within({0.5, 0.5, 0.5}, 1.0, mesh).size(), 6u);
    EXPECT_TRUE(index.within({0.5, 0.5, 0.5}, 0.0, mesh).empty());
    EXPECT_TRUE(index.within({0.5, 0.5, 0.5}, -1.0, mesh).empty());
    for (std::uint32_t i = 0; i < mesh.num_tets(); ++i) mesh.remove(TetId(i), 0);
    EXPECT_TRUE(index.within({0.5, 0.5, 0.5}, 1.0, mesh).empty());
    EXPECT_FALSE(index.nearest({0.5, 0.5, 0.5}, mesh).tet.valid());
    EXPECT_TRUE(index.rebuild_if_mostly_dead(mesh));
    EXPECT_EQ(index.indexed(), 0u);
    EXPECT_TRUE(index.within({0.5, 0.5, 0.5}, 1.0, mesh).empty());
    EXPECT_FALSE(index.nearest({0.5, 0.5, 0.5}, mesh).tet.valid());
}

}  // namespace
}  // namespace cautery
