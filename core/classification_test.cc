// 3.4.1 on its own: classify() against the surface read from the raw arrays by brute force and
// against the independent validator's verdict on removing the tet alone, on the paper's figure 2
// (the six tets around a cube's diagonal), on a whole grid (the cases with no surface face) and
// on carved grids (every case of 3.3.1).
#include "core/classification.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "core/removability.h"
#include "testkit/carving.h"
#include "testkit/grid_mesh.h"
#include "testkit/remedies.h"

namespace cautery {
namespace {

using RawFace = std::array<std::uint32_t, 3>;

// What the raw arrays say about tet t: its faces on the surface (by the corner opposite each),
// its corners on the surface, its edges on the surface, all in local corner order.
struct RawCorners {
    std::vector<int> face_opposite;
    std::vector<std::uint32_t> vertices;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
};

RawCorners raw_corners(const MeshData& d, const std::set<RawFace>& surface, std::uint32_t t) {
    std::set<std::uint32_t> on_surface;
    std::set<std::pair<std::uint32_t, std::uint32_t>> surface_edges;
    for (const RawFace& f : surface) {
        on_surface.insert(f.begin(), f.end());
        surface_edges.insert({f[0], f[1]});
        surface_edges.insert({f[0], f[2]});
        surface_edges.insert({f[1], f[2]});
    }
    const auto& c = d.tets[t];
    RawCorners r;
    for (int skip = 0; skip < 4; ++skip) {
        RawFace f{};
        int k = 0;
        for (int i = 0; i < 4; ++i)
            if (i != skip) f[static_cast<std::size_t>(k++)] = c[static_cast<std::size_t>(i)];
        std::sort(f.begin(), f.end());
        if (surface.count(f)) r.face_opposite.push_back(skip);
    }
    for (std::uint32_t v : c)
        if (on_surface.count(v)) r.vertices.push_back(v);
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j) {
            const std::uint32_t a = c[static_cast<std::size_t>(i)],
                                b = c[static_cast<std::size_t>(j)];
            if (surface_edges.count({std::min(a, b), std::max(a, b)})) r.edges.emplace_back(a, b);
        }
    return r;
}

bool names_vertex(const ManifoldReport& r, VertexId v) {
    for (const auto& p : r.vertices)
        if (p.vertex == v.value()) return true;
    return false;
}

bool names_edge(const ManifoldReport& r, Edge e) {
    for (const auto& p : r.edges)
        if (p.a == e.a.value() && p.b == e.b.value()) return true;
    return false;
}

// Checks classify() on every alive tet of m; counts (surface faces, kind) seen.
void classify_every_tet(const TetMesh& m, std::map<std::pair<int, SingularityKind>, int>& seen) {
    const MeshData d = m.to_data();
    const std::set<RawFace> surface = testkit::raw_surface_faces(d);
    for (std::uint32_t i = 0; i < m.num_tets(); ++i) {
        const TetId t(i);
        if (!m.alive(t)) continue;
        const Classification c = classify(m, t);
        RawCorners raw = raw_corners(d, surface, i);
        const TetId one[] = {t};
        const ManifoldReport alone = testkit::report_after_removing(m, one);
        SCOPED_TRACE("tet " + std::to_string(i) + ": " + to_string(c.kind));
        ASSERT_EQ(c.surface_faces, static_cast<int>(raw.face_opposite.size()));
        ASSERT_EQ(c.kind == SingularityKind::none, alone.ok()) << alone.summary();
        EXPECT_EQ(is_removable(m, t), alone.ok());
        ++seen[{c.surface_faces, c.kind}];
        switch (c.kind) {
            case SingularityKind::none: break;
            case SingularityKind::vertex:
                if (c.surface_faces == 1) {
                    // The corner opposite the surface face.
                    EXPECT_EQ(c.vertex.value(),
                              d.tets[i][static_cast<std::size_t>(raw.face_opposite[0])]);
                } else {
                    ASSERT_EQ(c.surface_faces, 0);
                    ASSERT_EQ(raw.vertices.size(), 1u);
                    EXPECT_EQ(c.vertex.value(), raw.vertices[0]);
                }
                EXPECT_TRUE(names_vertex(alone, c.vertex)) << alone.summary();
                break;
            case SingularityKind::edge: {
                ASSERT_EQ(c.surface_faces, 2);
                // The edge in neither surface face joins the corners opposite them.
                const Edge want(
                    VertexId(d.tets[i][static_cast<std::size_t>(raw.face_opposite[0])]),
                    VertexId(d.tets[i][static_cast<std::size_t>(raw.face_opposite[1])]));
                EXPECT_EQ(c.edge, want);
                EXPECT_TRUE(names_edge(alone, c.edge)) << alone.summary();
                break;
            }
            case SingularityKind::multiple: {
                ASSERT_EQ(c.surface_faces, 0);
                EXPECT_GE(raw.vertices.size(), 2u);
                std::vector<std::uint32_t> vs;
                for (VertexId v : c.surface_vertices) vs.push_back(v.value());
                EXPECT_EQ(vs, raw.vertices);
                std::vector<std::pair<std::uint32_t, std::uint32_t>> es;
                for (const Edge& e : c.surface_edges) es.emplace_back(e.a.value(), e.b.value());
                for (auto& [a, b] : es)
                    if (a > b) std::swap(a, b);
                for (auto& [a, b] : raw.edges)
                    if (a > b) std::swap(a, b);
                EXPECT_EQ(es, raw.edges);
                break;
            }
        }
    }
}

// Figure 2 (left): the six Kuhn tets around a cube's diagonal. Whole, each has two faces on the
// cube's sides and the diagonal inside: removable. With one gone the diagonal is on the surface;
// its two neighbours in the fan have three surface faces (removable), the three opposite ones
// split the fan if removed alone: edge singularities at the diagonal.
TEST(Classification, TheFanAroundACubesDiagonal) {
    TetMesh m = TetMesh::build(testkit::grid_mesh(1, 1, 1));
    const std::array<std::array<int, 3>, 6> ring = {
        {{0, 1, 2}, {0, 2, 1}, {2, 0, 1}, {2, 1, 0}, {1, 2, 0}, {1, 0, 2}}};
    std::array<TetId, 6> fan{};
    for (int i = 0; i < 6; ++i) fan[i] = testkit::kuhn_tet(m, 1, 1, {0, 0, 0}, ring[i]);
    const Edge diagonal(VertexId(testkit::grid_vertex(1, 1, 0, 0, 0)),
                        VertexId(testkit::grid_vertex(1, 1, 1, 1, 1)));
    std::map<std::pair<int, SingularityKind>, int> seen;
    for (TetId t : fan) {
        const Classification c = classify(m, t);
        EXPECT_EQ(c.surface_faces, 2);
        EXPECT_EQ(c.kind, SingularityKind::none);
    }
    classify_every_tet(m, seen);
    m.remove(fan[0], 0);
    classify_every_tet(m, seen);
    for (int i : {1, 5}) {
        EXPECT_EQ(classify(m, fan[i]).surface_faces, 3);
        EXPECT_EQ(classify(m, fan[i]).kind, SingularityKind::none);
    }
    for (int i : {2, 3, 4}) {
        const Classification c = classify(m, fan[i]);
        ASSERT_EQ(c.kind, SingularityKind::edge) << i;
        EXPECT_EQ(c.edge, diagonal);
    }
}

// Seed 0 is the whole 3x3x3 grid: tets inside (removable), with one corner on a side (a vertex
// singularity with no surface face), with two (several singularities); carving adds the rest.
TEST(Classification, EveryCaseOnCarvedGrids) {
    std::map<std::pair<int, SingularityKind>, int> seen;
    for (unsigned seed = 0; seed <= 6; ++seed) {
        const TetMesh m = testkit::carved_grid(3, 3, 3, seed, 8 * static_cast<int>(seed));
        classify_every_tet(m, seen);
    }
    for (auto [faces, kind] : {std::pair{0, SingularityKind::none},
                               {0, SingularityKind::vertex},
                               {0, SingularityKind::multiple},
                               {1, SingularityKind::none},
                               {1, SingularityKind::vertex},
                               {2, SingularityKind::none},
                               {2, SingularityKind::edge},
                               {3, SingularityKind::none}})
        EXPECT_GT((seen[{faces, kind}]), 0) << faces << " faces, " << to_string(kind);
}

TEST(Classification, AFloatingTetIsRemovable) {
    MeshData d;
    d.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    d.tets = {{0, 1, 2, 3}};
    const Classification c = classify(TetMesh::build(d), TetId(0));
    EXPECT_EQ(c.surface_faces, 4);
    EXPECT_EQ(c.kind, SingularityKind::none);
    EXPECT_TRUE(c.surface_vertices.empty());
}

}  // namespace
}  // namespace cautery
