// StarSplitter against the raw arrays: the components of star(u) minus a set, found by brute
// force (testkit::raw_star_components), in the order of their first tet and each in id order. Small
// stars (bit masks) on grids, large ones (lists) on a double cone; random sets and dead tets from a
// printed seed.
#include "core/star_split.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "testkit/grid_mesh.h"
#include "testkit/remedies.h"

namespace cautery {
namespace {

using Components = std::vector<std::vector<std::uint32_t>>;

Components got_components(const StarComponents& c) {
    Components result;
    for (std::size_t i = 0; i < c.size(); ++i) {
        std::vector<std::uint32_t> ids;
        for (TetId t : c.component(i)) ids.push_back(t.value());
        result.push_back(ids);
    }
    return result;
}

// Splits the star of every vertex by `rounds` random subsets of it (and, first, by nothing),
// with one splitter per mesh state (reset once: the stars are read once and reused), against a
// brute-force split of the raw arrays. Returns how many splits gave two components or more.
int check_every_star(const TetMesh& m, std::mt19937& rng, int rounds) {
    const MeshData d = m.to_data();
    StarSplitter splitter;
    splitter.reset(m);
    StarComponents out;
    int split = 0;
    for (std::uint32_t u = 0; u < m.num_vertices(); ++u) {
        const VertexId v(u);
        const auto star = m.incident_tets(v);
        for (int r = 0; r <= rounds; ++r) {
            std::vector<TetId> removed;
            std::set<std::uint32_t> ids;
            const double keep = r == 0 ? 0.0 : std::uniform_real_distribution<>(0.05, 0.6)(rng);
            for (TetId t : star)
                if (std::bernoulli_distribution(keep)(rng))
                    removed.push_back(t), ids.insert(t.value());
            // One more, anywhere: a tet outside the star is ignored.
            removed.push_back(TetId(static_cast<std::uint32_t>(rng() % m.num_tets())));
            ids.insert(removed.back().value());
            std::shuffle(removed.begin(), removed.end(), rng);
            splitter.split(m, v, removed, out);
            const Components want = testkit::raw_star_components(d, u, ids);
            EXPECT_EQ(got_components(out), want) << "vertex " << u << ", round " << r;
            split += want.size() >= 2 ? 1 : 0;
        }
    }
    return split;
}

// Kills some tets at random (the splits must leave dead tets out).
void kill_some(TetMesh& m, std::mt19937& rng, double p) {
    for (std::uint32_t t = 0; t < m.num_tets(); ++t)
        if (std::bernoulli_distribution(p)(rng)) m.remove(TetId(t), 1);
}

TEST(StarSplit, SmallStarsOfAGridAgainstTheRawArrays) {
    const unsigned seed = 20261225;
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    TetMesh m = TetMesh::build(testkit::grid_mesh(3, 3, 2));
    EXPECT_GT(check_every_star(m, rng, 6), 50);
    kill_some(m, rng, 0.2);
    EXPECT_GT(check_every_star(m, rng, 6), 50);
}

TEST(StarSplit, LargeStarsOfADoubleConeAgainstTheRawArrays) {
    const unsigned seed = 20261226;
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    for (const std::uint32_t n : {31u, 32u, 33u, 40u, 70u}) {
        SCOPED_TRACE("ring of " + std::to_string(n));
        TetMesh m = TetMesh::build(testkit::double_cone(n));
        ASSERT_EQ(m.incident_tets(VertexId(0)).size(), 2 * n);
        EXPECT_GT(check_every_star(m, rng, 8), 10);
        kill_some(m, rng, 0.15);
        EXPECT_GT(check_every_star(m, rng, 8), 10);
    }
}

// The splitter keeps what it read until reset(): after the mesh changes, reset() makes it read
// the stars again.
TEST(StarSplit, ResetReadsTheChangedMesh) {
    for (const std::uint32_t n : {20u, 40u}) {
        TetMesh m = TetMesh::build(testkit::double_cone(n));
        StarSplitter splitter;
        StarComponents out;
        splitter.reset(m);
        splitter.split(m, VertexId(1), {}, out);  // star(a): the upper ring, one piece
        ASSERT_EQ(out.size(), 1u);
        EXPECT_EQ(out.component(0).size(), n);
        m.remove(TetId(0), 1);
        m.remove(TetId(n / 2), 1);  // two gaps in the upper ring: two pieces
        splitter.reset(m);
        splitter.split(m, VertexId(1), {}, out);
        const Components want = testkit::raw_star_components(m.to_data(), 1);
        ASSERT_EQ(want.size(), 2u);
        EXPECT_EQ(got_components(out), want);
    }
}

}  // namespace
}  // namespace cautery
