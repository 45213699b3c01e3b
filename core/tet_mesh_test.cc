#include "core/tet_mesh.h"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>
#include <vector>

#include "testkit/grid_mesh.h"

namespace cautery {
namespace {

using testkit::grid_mesh;

// Independent recount: a face is on the surface when exactly one alive tet has it.
std::map<std::uint32_t, std::uint32_t> recount_vertex_surface(const TetMesh& m) {
    std::map<std::set<std::uint32_t>, int> faces;
    for (std::uint32_t t = 0; t < m.num_tets(); ++t) {
        if (!m.alive(TetId(t))) continue;
        const auto v = m.vertices(TetId(t));
        for (int skip = 0; skip < 4; ++skip) {
            std::set<std::uint32_t> f;
            for (int i = 0; i < 4; ++i)
                if (i != skip) f.insert(v[i].value());
            ++faces[f];
        }
    }
    std::map<std::uint32_t, std::uint32_t> per_vertex;
    for (const auto& [f, n] : faces)
        if (n == 1)
            for (auto v : f) ++per_vertex[v];
    return per_vertex;
}

void expect_bookkeeping_fresh(const TetMesh& m) {
    const auto expected = recount_vertex_surface(m);
    std::size_t total = 0;
    for (std::uint32_t v = 0; v < m.num_vertices(); ++v) {
        const auto it = expected.find(v);
        const std::uint32_t want = it == expected.end() ? 0 : it->second;
        EXPECT_EQ(m.vertex_surface_face_count(VertexId(v)), want) << "vertex " << v;
        total += want;
    }
    EXPECT_EQ(3 * m.num_surface_faces(), total);
}

TEST(TetMesh, SingleTetIsAllSurface) {
    MeshData d;
    d.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    d.tets = {{0, 1, 2, 3}};
    const TetMesh m = TetMesh::build(d);
    EXPECT_EQ(m.num_alive_tets(), 1u);
    EXPECT_EQ(m.num_surface_faces(), 4u);
    EXPECT_EQ(m.surface_face_count(TetId(0)), 4);
    for (int i = 0; i < 4; ++i) {
        EXPECT_FALSE(m.neighbor(TetId(0), i).valid());
        EXPECT_TRUE(m.is_surface_vertex(VertexId(static_cast<std::uint32_t>(i))));
        EXPECT_EQ(m.vertex_surface_face_count(VertexId(static_cast<std::uint32_t>(i))), 3u);
    }
}

TEST(TetMesh, GridAdjacencyIsSymmetricAndSurfaceIsTheBoxBoundary) {
    const TetMesh m = TetMesh::build(grid_mesh(2, 2, 2));
    ASSERT_EQ(m.num_tets(), 48u);
    // 6 sides x 4 unit squares x 2 triangles.
    EXPECT_EQ(m.num_surface_faces(), 48u);
    for (std::uint32_t t = 0; t < m.num_tets(); ++t)
        for (int f = 0; f < 4; ++f) {
            const TetId n = m.neighbor(TetId(t), f);
            if (!n.valid()) continue;
            int back = 0;
            for (int g = 0; g < 4; ++g) back += m.neighbor(n, g) == TetId(t) ? 1 : 0;
            EXPECT_EQ(back, 1);
            // Neighbours share exactly the three vertices of the face.
            int shared = 0;
            for (VertexId v : m.vertices(TetId(t))) shared += m.contains(n, v) ? 1 : 0;
            EXPECT_EQ(shared, 3);
        }
    const VertexId centre(testkit::grid_vertex(2, 2, 1, 1, 1));
    EXPECT_FALSE(m.is_surface_vertex(centre));
    EXPECT_EQ(m.incident_tets(centre).size(), 24u);
    expect_bookkeeping_fresh(m);
}

// The remedies look tets up in a star by binary search: each vertex's incidence is exactly the
// tets that have it as a corner, in increasing id order.
TEST(TetMesh, IncidenceListsEveryTetOfAVertexInIdOrder) {
    const MeshData d = grid_mesh(3, 2, 2);
    const TetMesh m = TetMesh::build(d);
    std::map<std::uint32_t, std::vector<TetId>> want;
    for (std::uint32_t t = 0; t < d.tets.size(); ++t)
        for (auto v : d.tets[t]) want[v].push_back(TetId(t));
    for (std::uint32_t v = 0; v < m.num_vertices(); ++v) {
        const auto got = m.incident_tets(VertexId(v));
        EXPECT_EQ(std::vector<TetId>(got.begin(), got.end()), want[v]) << "vertex " << v;
    }
}

TEST(TetMesh, RemoveAndRestoreKeepTheSurfaceCurrent) {
    TetMesh m = TetMesh::build(grid_mesh(3, 2, 2));
    const TetMesh original = m;
    std::mt19937 rng(7);
    std::vector<TetId> removed;
    for (int i = 0; i < 40; ++i) {
        const TetId t(static_cast<std::uint32_t>(rng() % m.num_tets()));
        if (!m.alive(t)) continue;
        m.remove(t, i);
        removed.push_back(t);
        EXPECT_EQ(m.removed_at(t), i);
        expect_bookkeeping_fresh(m);
    }
    EXPECT_EQ(m.num_alive_tets(), m.num_tets() - removed.size());
    for (auto it = removed.rbegin(); it != removed.rend(); ++it) m.restore(*it);
    EXPECT_TRUE(m == original);
}

TEST(TetMesh, SurfaceEdgeQuery) {
    const TetMesh m = TetMesh::build(grid_mesh(2, 2, 2));
    auto v = [](int x, int y, int z) { return VertexId(testkit::grid_vertex(2, 2, x, y, z)); };
    EXPECT_TRUE(m.is_surface_edge(Edge(v(0, 0, 0), v(1, 0, 0))));
    EXPECT_TRUE(m.is_surface_edge(Edge(v(1, 1, 0), v(2, 2, 0))));   // a diagonal on the bottom
    EXPECT_FALSE(m.is_surface_edge(Edge(v(1, 1, 1), v(2, 2, 2))));  // from the centre
    EXPECT_FALSE(m.is_surface_edge(Edge(v(1, 0, 0), v(1, 1, 1))));  // surface to centre
}

TEST(TetMesh, BuildRejectsBrokenTets) {
    MeshData d;
    d.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}, {-1, -1, -1}};
    d.tets = {{0, 1, 2, 9}};
    EXPECT_THROW((void)TetMesh::build(d), MeshBuildError);
    d.tets = {{0, 1, 1, 3}};
    EXPECT_THROW((void)TetMesh::build(d), MeshBuildError);
    d.tets = {{0, 1, 2, 3}, {0, 1, 2, 4}, {0, 1, 2, 5}};  // face (0,1,2) in three tets
    try {
        (void)TetMesh::build(d);
        FAIL() << "expected MeshBuildError";
    } catch (const MeshBuildError& e) {
        EXPECT_NE(std::string(e.what()).find("shared by 3 tets"), std::string::npos) << e.what();
    }
}

TEST(TetMesh, CompactionKeepsOnlyAliveTets) {
    TetMesh m = TetMesh::build(grid_mesh(2, 1, 1));
    for (std::uint32_t t = 0; t < 6; ++t) m.remove(TetId(t), 0);
    const TetMesh c = m.compacted();
    EXPECT_EQ(c.num_tets(), 6u);
    EXPECT_EQ(c.num_alive_tets(), 6u);
    EXPECT_EQ(c.num_vertices(), 8u);
    EXPECT_EQ(c.num_surface_faces(), 12u);
}

TEST(TetMesh, DataRoundTripKeepsRemovalStamps) {
    TetMesh m = TetMesh::build(grid_mesh(2, 2, 1));
    m.remove(TetId(3), 5);
    const MeshData d = m.to_data();
    EXPECT_EQ(d.removed_at[3], 5);
    EXPECT_EQ(d.removed_at[2], -1);
    const TetMesh back = TetMesh::build(d);
    EXPECT_TRUE(back == m);
}

}  // namespace
}  // namespace cautery

#include "core/invariants.h"

namespace cautery {
namespace {

TEST(Invariants, HoldAfterRemovals) {
    TetMesh m = TetMesh::build(testkit::grid_mesh(2, 2, 2));
    EXPECT_EQ(check_all_invariants(m), "");
    for (std::uint32_t t = 0; t < 10; ++t) {
        m.remove(TetId(t * 3), 1);
        const TetId one[] = {TetId(t * 3)};
        EXPECT_EQ(check_local_invariants(m, one), "");
    }
    EXPECT_EQ(check_all_invariants(m), "");
    EXPECT_EQ(m.num_alive_tets(), 48u - 10u);
}

}  // namespace
}  // namespace cautery
