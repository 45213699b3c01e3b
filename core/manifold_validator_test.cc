// Tests for the independent manifold validator, on small hand-built meshes.
#include "core/manifold_validator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "testkit/grid_mesh.h"

namespace cautery {
namespace {

using Tet = std::array<std::uint32_t, 4>;

//! A mesh from tets alone; points are placeholders (the manifold check is combinatorial).
MeshData from_tets(std::vector<Tet> tets) {
    MeshData d;
    std::uint32_t n = 0;
    for (const auto& t : tets)
        for (auto v : t) n = std::max(n, v + 1);
    for (std::uint32_t i = 0; i < n; ++i)
        d.points.push_back({double(i), double(i * i % 7), double(i % 3)});
    d.tets = std::move(tets);
    return d;
}

//! An n x n x n grid of unit cubes, each split into the 6 Kuhn tets along its main diagonal
//! (consistent across cells, so the result is conformal). Vertex (i,j,k) has index
//! i + (n+1)*(j + (n+1)*k).
struct Grid {
    int n;
    MeshData data;
    [[nodiscard]] std::uint32_t id(int i, int j, int k) const {
        return static_cast<std::uint32_t>(i + (n + 1) * (j + (n + 1) * k));
    }
    [[nodiscard]] std::array<int, 3> coords(std::uint32_t v) const {
        const int m = n + 1, x = static_cast<int>(v);
        return {x % m, (x / m) % m, x / (m * m)};
    }
    [[nodiscard]] bool on_surface(std::uint32_t v) const {
        for (int c : coords(v))
            if (c == 0 || c == n) return true;
        return false;
    }
    //! Whether all the given vertices lie in one boundary plane of the big cube.
    [[nodiscard]] bool in_one_boundary_plane(const std::vector<std::uint32_t>& vs) const {
        for (int axis = 0; axis < 3; ++axis)
            for (int side : {0, n}) {
                bool all = true;
                for (auto v : vs) all = all && coords(v)[static_cast<std::size_t>(axis)] == side;
                if (all) return true;
            }
        return false;
    }
};

Grid make_grid(int n) { return Grid{n, testkit::grid_mesh(n, n, n)}; }

//! The unit cube split into 5 tets (corner index x + 2y + 4z).
MeshData five_tet_cube() {
    return from_tets({{0, 1, 2, 4}, {3, 1, 2, 7}, {5, 1, 4, 7}, {6, 2, 4, 7}, {1, 2, 4, 7}});
}

MeshData cone(const std::vector<std::array<std::uint32_t, 3>>& surface, std::uint32_t apex) {
    std::vector<Tet> tets;
    for (const auto& t : surface) tets.push_back({apex, t[0], t[1], t[2]});
    return from_tets(tets);
}

void kill(MeshData& d, std::uint32_t t) {
    if (d.removed_at.empty()) d.removed_at.assign(d.tets.size(), -1);
    d.removed_at[t] = 0;
}

bool vertex_reported(const ManifoldReport& r, std::uint32_t v, const std::string& why_part = "") {
    return std::any_of(r.vertices.begin(), r.vertices.end(), [&](const VertexProblem& p) {
        return p.vertex == v && p.why.find(why_part) != std::string::npos;
    });
}
bool edge_reported(const ManifoldReport& r, std::uint32_t a, std::uint32_t b,
                   const std::string& why_part = "") {
    return std::any_of(r.edges.begin(), r.edges.end(), [&](const EdgeProblem& p) {
        return p.a == a && p.b == b && p.why.find(why_part) != std::string::npos;
    });
}
std::vector<std::uint32_t> reported_vertices(const ManifoldReport& r) {
    std::vector<std::uint32_t> vs;
    for (const auto& p : r.vertices)
        if (std::find(vs.begin(), vs.end(), p.vertex) == vs.end()) vs.push_back(p.vertex);
    std::sort(vs.begin(), vs.end());
    return vs;
}

int common_vertices(const Tet& x, const Tet& y) {
    int n = 0;
    for (auto a : x) n += std::count(y.begin(), y.end(), a) > 0 ? 1 : 0;
    return n;
}
std::string cat_ids(std::uint32_t a, std::uint32_t b) {
    return "tets " + std::to_string(a) + " and " + std::to_string(b);
}

TEST(manifold_validator, EmptyMeshIsManifold) {
    EXPECT_TRUE(check_manifold(MeshData{}).ok());
    EXPECT_EQ(describe_link(MeshData{}, 0).kind, LinkKind::empty);
}

TEST(manifold_validator, SingleTetHasFourDiskLinks) {
    const MeshData d = from_tets({{0, 1, 2, 3}});
    const ManifoldReport r = check_manifold(d);
    EXPECT_TRUE(r.ok()) << r.summary();
    for (std::uint32_t v = 0; v < 4; ++v) {
        const LinkSummary s = describe_link(d, v);
        EXPECT_EQ(s.kind, LinkKind::disk) << v;
        EXPECT_EQ(s.vertices, 3);
        EXPECT_EQ(s.edges, 3);
        EXPECT_EQ(s.triangles, 1);
        EXPECT_EQ(s.boundary_edges, 3);
        EXPECT_EQ(s.euler(), 1);
        EXPECT_EQ(s.components, 1);
    }
    EXPECT_EQ(describe_link(d, 7).kind, LinkKind::empty);
}

TEST(manifold_validator, TwoTetsSharingAFace) {
    const MeshData d = from_tets({{0, 1, 2, 3}, {1, 2, 0, 4}});
    const ManifoldReport r = check_manifold(d);
    EXPECT_TRUE(r.ok()) << r.summary();
    const LinkSummary s = describe_link(d, 0);
    EXPECT_EQ(s.kind, LinkKind::disk);
    EXPECT_EQ(s.triangles, 2);
    EXPECT_EQ(s.vertices, 4);
    EXPECT_EQ(s.edges, 5);
    EXPECT_EQ(s.boundary_edges, 4);
    EXPECT_EQ(r.summary(), "");
}

TEST(manifold_validator, TwoTetsSharingOnlyAnEdge) {
    const MeshData d = from_tets({{0, 1, 2, 3}, {4, 1, 5, 0}});
    const ManifoldReport r = check_manifold(d);
    ASSERT_FALSE(r.ok());
    ASSERT_EQ(r.edges.size(), 1u) << r.summary();
    EXPECT_TRUE(edge_reported(r, 0, 1, "fan of 2 tets falls into 2 pieces")) << r.summary();
    // Each end vertex has a link of two triangles touching only at the other end.
    EXPECT_TRUE(vertex_reported(r, 0, "link has 2 components (touching only at vertices)"))
        << r.summary();
    EXPECT_TRUE(vertex_reported(r, 1, "link has 2 components")) << r.summary();
    EXPECT_TRUE(vertex_reported(r, 0, "link vertex 1 is pinched")) << r.summary();
    EXPECT_TRUE(vertex_reported(r, 1, "link vertex 0 is pinched")) << r.summary();
    EXPECT_TRUE(vertex_reported(r, 0, "link boundary is not a single cycle")) << r.summary();
    EXPECT_EQ(reported_vertices(r), (std::vector<std::uint32_t>{0, 1})) << r.summary();
    EXPECT_EQ(describe_link(d, 0).kind, LinkKind::other);
    EXPECT_EQ(describe_link(d, 0).components, 2);
    EXPECT_EQ(describe_link(d, 2).kind, LinkKind::disk);
}

TEST(manifold_validator, TwoTetsSharingOnlyAVertex) {
    const MeshData d = from_tets({{0, 1, 2, 3}, {4, 5, 0, 6}});
    const ManifoldReport r = check_manifold(d);
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(r.edges.empty()) << r.summary();
    EXPECT_EQ(reported_vertices(r), (std::vector<std::uint32_t>{0})) << r.summary();
    EXPECT_TRUE(vertex_reported(r, 0, "link has 2 components")) << r.summary();
    // Two disjoint disks: Euler characteristic 2, which must not pass for a sphere.
    EXPECT_EQ(describe_link(d, 0).euler(), 2);
    EXPECT_EQ(describe_link(d, 0).kind, LinkKind::other);
    EXPECT_TRUE(vertex_reported(r, 0, "link Euler characteristic 2 (expected 1 for a disk)"))
        << r.summary();
}

TEST(manifold_validator, FiveTetCube) {
    const MeshData d = five_tet_cube();
    const ManifoldReport r = check_manifold(d);
    EXPECT_TRUE(r.ok()) << r.summary();
    for (std::uint32_t v = 0; v < 8; ++v) EXPECT_EQ(describe_link(d, v).kind, LinkKind::disk) << v;
}

TEST(manifold_validator, SixTetCube) {
    const Grid g = make_grid(1);
    ASSERT_EQ(g.data.tets.size(), 6u);
    const ManifoldReport r = check_manifold(g.data);
    EXPECT_TRUE(r.ok()) << r.summary();
    for (std::uint32_t v = 0; v < 8; ++v)
        EXPECT_EQ(describe_link(g.data, v).kind, LinkKind::disk) << v;
}

TEST(manifold_validator, SubdividedCubeCentreHasSphereLink) {
    const Grid g = make_grid(2);
    ASSERT_EQ(g.data.tets.size(), 48u);
    const ManifoldReport r = check_manifold(g.data);
    EXPECT_TRUE(r.ok()) << r.summary();
    const std::uint32_t centre = g.id(1, 1, 1);
    const LinkSummary s = describe_link(g.data, centre);
    EXPECT_EQ(s.kind, LinkKind::sphere);
    EXPECT_EQ(s.euler(), 2);
    EXPECT_EQ(s.triangles, 24);
    EXPECT_EQ(s.vertices, 14);
    EXPECT_EQ(s.edges, 36);
    EXPECT_EQ(s.boundary_edges, 0);
    for (std::uint32_t v = 0; v < 27; ++v)
        if (v != centre) {
            EXPECT_EQ(describe_link(g.data, v).kind, LinkKind::disk) << v;
        }
}

TEST(manifold_validator, RemovingATetWithASurfaceFaceOpposite_TheCentreStaysManifold) {
    Grid g = make_grid(2);
    const std::uint32_t centre = g.id(1, 1, 1);
    // Every tet around the centre has its other three vertices on the surface; the one in
    // cell (0,0,0) going x, y, z has its face (000, 100, 110) on the plane z = 0.
    const Tet t0 = {g.id(0, 0, 0), g.id(1, 0, 0), g.id(1, 1, 0), centre};
    const auto it = std::find(g.data.tets.begin(), g.data.tets.end(), t0);
    ASSERT_NE(it, g.data.tets.end());
    kill(g.data, static_cast<std::uint32_t>(it - g.data.tets.begin()));
    const ManifoldReport r = check_manifold(g.data);
    EXPECT_TRUE(r.ok()) << r.summary();
    EXPECT_EQ(describe_link(g.data, centre).kind, LinkKind::disk);
    EXPECT_EQ(describe_link(g.data, centre).triangles, 23);
}

TEST(manifold_validator, RemovingAnInnerTetLeavesACavity) {
    Grid g = make_grid(3);
    // The middle cell has all 8 corners inside; its tets touch no surface vertex.
    std::optional<std::uint32_t> inner;
    for (std::uint32_t t = 0; t < g.data.tets.size() && !inner; ++t) {
        const Tet& tet = g.data.tets[t];
        if (std::none_of(tet.begin(), tet.end(), [&](std::uint32_t v) { return g.on_surface(v); }))
            inner = t;
    }
    ASSERT_TRUE(inner.has_value());
    EXPECT_EQ(describe_link(g.data, g.data.tets[*inner][0]).kind, LinkKind::sphere);
    kill(g.data, *inner);
    const ManifoldReport r = check_manifold(g.data);
    EXPECT_TRUE(r.ok()) << r.summary();
    for (auto v : g.data.tets[*inner])
        EXPECT_EQ(describe_link(g.data, v).kind, LinkKind::disk) << v;
}

TEST(manifold_validator, RemovingATetTouchingTheSurfaceAtOneVertexPinchesIt) {
    Grid g = make_grid(3);
    std::optional<std::uint32_t> found;
    std::uint32_t pinched = 0;
    for (std::uint32_t t = 0; t < g.data.tets.size() && !found; ++t) {
        const Tet& tet = g.data.tets[t];
        const auto n =
            std::count_if(tet.begin(), tet.end(), [&](std::uint32_t v) { return g.on_surface(v); });
        if (n != 1) continue;
        found = t;
        for (auto v : tet)
            if (g.on_surface(v)) pinched = v;
    }
    ASSERT_TRUE(found.has_value());
    EXPECT_TRUE(check_manifold(g.data).ok());
    kill(g.data, *found);
    const ManifoldReport r = check_manifold(g.data);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(reported_vertices(r), (std::vector<std::uint32_t>{pinched})) << r.summary();
    EXPECT_TRUE(r.edges.empty()) << r.summary();
    // The disk link loses an interior triangle: an annulus.
    EXPECT_TRUE(vertex_reported(r, pinched, "link Euler characteristic 0")) << r.summary();
    EXPECT_TRUE(vertex_reported(r, pinched, "link boundary is not a single cycle (2 pieces)"))
        << r.summary();
    EXPECT_EQ(describe_link(g.data, pinched).euler(), 0);
    EXPECT_EQ(describe_link(g.data, pinched).kind, LinkKind::other);
    // The touched-region check sees it too, and only there.
    EXPECT_FALSE(check_manifold_around(g.data, {pinched}).ok());
    std::vector<std::uint32_t> others;
    for (auto v : g.data.tets[*found])
        if (v != pinched) others.push_back(v);
    EXPECT_TRUE(check_manifold_around(g.data, others).ok())
        << check_manifold_around(g.data, others).summary();
}

TEST(manifold_validator, RemovingATetWithASurfaceEdgeButNoSurfaceFaceSplitsTheEdge) {
    Grid g = make_grid(3);
    std::optional<std::uint32_t> found;
    std::array<std::uint32_t, 2> edge{};
    for (std::uint32_t t = 0; t < g.data.tets.size() && !found; ++t) {
        const Tet& tet = g.data.tets[t];
        std::vector<std::uint32_t> surf;
        for (auto v : tet)
            if (g.on_surface(v)) surf.push_back(v);
        if (surf.size() == 2 && g.in_one_boundary_plane(surf)) {
            found = t;
            edge = {std::min(surf[0], surf[1]), std::max(surf[0], surf[1])};
        }
    }
    ASSERT_TRUE(found.has_value());
    kill(g.data, *found);
    const ManifoldReport r = check_manifold(g.data);
    ASSERT_FALSE(r.ok());
    ASSERT_EQ(r.edges.size(), 1u) << r.summary();
    EXPECT_TRUE(edge_reported(r, edge[0], edge[1], "falls into 2 pieces")) << r.summary();
    EXPECT_TRUE(vertex_reported(r, edge[0], "is pinched")) << r.summary();
    EXPECT_TRUE(vertex_reported(r, edge[1], "is pinched")) << r.summary();
    EXPECT_EQ(reported_vertices(r), (std::vector<std::uint32_t>{edge[0], edge[1]})) << r.summary();
}

TEST(manifold_validator, ConeOverAnAnnulusHasAnAnnulusLink) {
    // Inner square 1..4, outer square 5..8 in a plane, apex 0 above: the apex's neighbourhood
    // is a pinched solid torus.
    std::vector<std::array<std::uint32_t, 3>> annulus;
    for (std::uint32_t i = 0; i < 4; ++i) {
        const std::uint32_t a = 1 + i, b = 1 + (i + 1) % 4, A = 5 + i, B = 5 + (i + 1) % 4;
        annulus.push_back({a, b, A});
        annulus.push_back({b, B, A});
    }
    const MeshData d = cone(annulus, 0);
    const ManifoldReport r = check_manifold(d);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(reported_vertices(r), (std::vector<std::uint32_t>{0})) << r.summary();
    EXPECT_TRUE(r.edges.empty()) << r.summary();
    EXPECT_TRUE(vertex_reported(r, 0, "link Euler characteristic 0 (expected 1 for a disk)"))
        << r.summary();
    EXPECT_TRUE(vertex_reported(r, 0, "link boundary is not a single cycle (2 pieces)"))
        << r.summary();
    EXPECT_FALSE(vertex_reported(r, 0, "components")) << r.summary();
    EXPECT_FALSE(vertex_reported(r, 0, "pinched")) << r.summary();
    const LinkSummary s = describe_link(d, 0);
    EXPECT_EQ(s.components, 1);
    EXPECT_EQ(s.euler(), 0);
}

TEST(manifold_validator, ConeOverAMobiusBandFailsOnlyTheEulerCheck) {
    // Triangles (i, i+1, i+2) mod 5: a Moebius band whose boundary is the single 5-cycle of
    // edges (i, i+2). Connected, unpinched, one boundary cycle, but chi = 0.
    std::vector<std::array<std::uint32_t, 3>> band;
    for (std::uint32_t i = 0; i < 5; ++i) band.push_back({1 + i, 1 + (i + 1) % 5, 1 + (i + 2) % 5});
    const MeshData d = cone(band, 0);
    const ManifoldReport r = check_manifold(d);
    ASSERT_EQ(r.vertices.size(), 1u) << r.summary();
    EXPECT_TRUE(r.edges.empty()) << r.summary();
    EXPECT_EQ(r.vertices[0].vertex, 0u);
    EXPECT_EQ(r.vertices[0].why, "link Euler characteristic 0 (expected 1 for a disk)");
}

TEST(manifold_validator, ConeOverATorusFailsOnlyTheEulerCheck) {
    // The 7-vertex torus: triangles (i, i+1, i+3) and (i, i+2, i+3) mod 7.
    std::vector<std::array<std::uint32_t, 3>> torus;
    for (std::uint32_t i = 0; i < 7; ++i) {
        torus.push_back({1 + i, 1 + (i + 1) % 7, 1 + (i + 3) % 7});
        torus.push_back({1 + i, 1 + (i + 2) % 7, 1 + (i + 3) % 7});
    }
    const MeshData d = cone(torus, 0);
    const ManifoldReport r = check_manifold(d);
    ASSERT_EQ(r.vertices.size(), 1u) << r.summary();
    EXPECT_TRUE(r.edges.empty()) << r.summary();
    EXPECT_EQ(r.vertices[0].vertex, 0u);
    EXPECT_EQ(r.vertices[0].why, "link Euler characteristic 0 (expected 2 for a sphere)");
}

TEST(manifold_validator, ConeOverAProjectivePlaneFailsOnlyTheEulerCheck) {
    // The 6-vertex projective plane: closed, connected, unpinched, chi = 1.
    const std::vector<std::array<std::uint32_t, 3>> rp2 = {
        {1, 2, 3}, {1, 3, 4}, {1, 4, 5}, {1, 5, 6}, {1, 6, 2},
        {2, 3, 5}, {3, 4, 6}, {4, 5, 2}, {5, 6, 3}, {6, 2, 4}};
    const MeshData d = cone(rp2, 0);
    const ManifoldReport r = check_manifold(d);
    ASSERT_EQ(r.vertices.size(), 1u) << r.summary();
    EXPECT_TRUE(r.edges.empty()) << r.summary();
    EXPECT_EQ(r.vertices[0].why, "link Euler characteristic 1 (expected 2 for a sphere)");
}

TEST(manifold_validator, FaceInThreeTets) {
    const MeshData d = from_tets({{0, 1, 2, 3}, {0, 1, 2, 4}, {2, 1, 0, 5}});
    const ManifoldReport r = check_manifold(d);
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(vertex_reported(r, 0, "link edge (1,2) in 3 triangles")) << r.summary();
    EXPECT_TRUE(vertex_reported(r, 1, "link edge (0,2) in 3 triangles")) << r.summary();
    EXPECT_TRUE(vertex_reported(r, 2, "link edge (0,1) in 3 triangles")) << r.summary();
    EXPECT_FALSE(vertex_reported(r, 3)) << r.summary();
    // Removing the third tet repairs it.
    MeshData fixed = d;
    fixed.removed_at = {-1, -1, 7};
    EXPECT_TRUE(check_manifold(fixed).ok()) << check_manifold(fixed).summary();
}

TEST(manifold_validator, DuplicateTetsAreNotASphere) {
    // Two copies of one tet: each link is a doubled triangle, which alone would count as a
    // closed surface with chi = 2.
    const MeshData d = from_tets({{0, 1, 2, 3}, {3, 2, 1, 0}});
    const ManifoldReport r = check_manifold(d);
    ASSERT_FALSE(r.ok());
    for (std::uint32_t v = 0; v < 4; ++v) {
        EXPECT_TRUE(vertex_reported(r, v, "appears 2 times")) << r.summary();
        EXPECT_NE(describe_link(d, v).kind, LinkKind::sphere);
    }
}

TEST(manifold_validator, RepeatedVertexIsReportedNotFatal) {
    const MeshData d = from_tets({{0, 1, 2, 3}, {0, 0, 1, 2}});
    const ManifoldReport r = check_manifold(d);
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(vertex_reported(r, 0, "in tet 1, which repeats a vertex")) << r.summary();
    EXPECT_TRUE(vertex_reported(r, 1, "in tet 1")) << r.summary();
    EXPECT_FALSE(vertex_reported(r, 3)) << r.summary();
    EXPECT_EQ(describe_link(d, 0).kind, LinkKind::other);
    EXPECT_EQ(describe_link(d, 3).kind, LinkKind::disk);
}

TEST(manifold_validator, OnlyAliveTetsCount) {
    // Tet 1 joins tet 0 along an edge only; marking it removed (any step >= 0) fixes the mesh,
    // while -1 or an empty removed_at keeps it alive.
    MeshData d = from_tets({{0, 1, 2, 3}, {0, 1, 4, 5}});
    EXPECT_FALSE(check_manifold(d).ok());
    d.removed_at = {-1, -1};
    EXPECT_FALSE(check_manifold(d).ok());
    d.removed_at = {-1, 0};
    EXPECT_TRUE(check_manifold(d).ok()) << check_manifold(d).summary();
    EXPECT_EQ(describe_link(d, 4).kind, LinkKind::empty);
    d.removed_at = {3, 5};
    EXPECT_TRUE(check_manifold(d).ok());
    EXPECT_EQ(describe_link(d, 0).kind, LinkKind::empty);
}

TEST(manifold_validator, AroundChecksOnlyTheListedVerticesAndTheirEdges) {
    const MeshData d = from_tets({{0, 1, 2, 3}, {4, 1, 5, 0}});
    EXPECT_TRUE(check_manifold_around(d, {}).ok());
    EXPECT_TRUE(check_manifold_around(d, {2, 3, 4, 5}).ok())
        << check_manifold_around(d, {2, 3, 4, 5}).summary();
    EXPECT_TRUE(check_manifold_around(d, {99}).ok());

    const ManifoldReport r0 = check_manifold_around(d, {0});
    EXPECT_EQ(reported_vertices(r0), (std::vector<std::uint32_t>{0})) << r0.summary();
    EXPECT_TRUE(edge_reported(r0, 0, 1, "falls into 2 pieces")) << r0.summary();

    const ManifoldReport r1 = check_manifold_around(d, {1, 1});
    EXPECT_EQ(reported_vertices(r1), (std::vector<std::uint32_t>{1})) << r1.summary();
    EXPECT_EQ(r1.edges.size(), 1u) << r1.summary();

    const ManifoldReport both = check_manifold_around(d, {1, 0});
    const ManifoldReport all = check_manifold(d);
    EXPECT_EQ(both.summary(), all.summary());
}

TEST(manifold_validator, AfterAChangeEqualsTheWholeCheckOnEveryRemovalOfAGrid) {
    // Every single removal from a 3x3x3 grid, judged both ways: the region check after the
    // change must give the whole check's verdict and problems (the grid is manifold before).
    const Grid g = make_grid(3);
    std::size_t broken = 0;
    for (std::uint32_t t = 0; t < g.data.tets.size(); ++t) {
        MeshData d = g.data;
        d.removed_at.assign(d.tets.size(), -1);
        d.removed_at[t] = 0;
        const std::uint32_t changed[] = {t};
        const ManifoldReport after = check_manifold_after(d, changed);
        const ManifoldReport whole = check_manifold(d);
        ASSERT_EQ(after.summary(), whole.summary()) << "tet " << t;
        broken += whole.ok() ? 0 : 1;
        // Restoring it is a change too: the region check sees the manifold grid again.
        d.removed_at[t] = -1;
        EXPECT_TRUE(check_manifold_after(d, changed).ok()) << "tet " << t;
    }
    EXPECT_GT(broken, 0u);  // some single removals do break the grid: the check can fail
}

TEST(manifold_validator, AfterAChangeLooksOnlyAtTheChangedTetsCorners) {
    // Two tets sharing only vertex 0 and edge (0, 1): broken at 0 and 1, fine elsewhere.
    const MeshData d = from_tets({{0, 1, 2, 3}, {4, 1, 5, 0}, {6, 7, 8, 9}});
    const std::uint32_t far[] = {2};
    EXPECT_TRUE(check_manifold_after(d, far).ok());
    const std::uint32_t near[] = {0};
    EXPECT_EQ(check_manifold_after(d, near).summary(), check_manifold(d).summary());
    EXPECT_TRUE(check_manifold_after(d, {}).ok());
    const std::uint32_t bad[] = {3};
    EXPECT_THROW((void)check_manifold_after(d, bad), std::out_of_range);
}

TEST(manifold_validator, SummaryHasOneLinePerProblem) {
    const MeshData d = from_tets({{0, 1, 2, 3}, {4, 1, 5, 0}});
    const ManifoldReport r = check_manifold(d);
    const std::string s = r.summary();
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')),
              r.vertices.size() + r.edges.size());
    EXPECT_NE(s.find("vertex 0: link has 2 components"), std::string::npos) << s;
    EXPECT_NE(s.find("edge (0,1): fan of 2 tets falls into 2 pieces"), std::string::npos) << s;
}

TEST(manifold_validator, SummaryOfATwoTetEdgeContactWordForWord) {
    // Two tets sharing only the edge (0, 1). The link of 0 is the triangles (1,2,3) and
    // (1,4,5), which meet only at 1: two components that touch at a vertex, 1 pinched between
    // two fans, and 1 on four of the six boundary edges (one piece). Likewise for 1. Every
    // other link is one triangle (a disk). The edge's two tets share no face: two pieces.
    const MeshData d = from_tets({{0, 1, 2, 3}, {4, 1, 5, 0}});
    EXPECT_EQ(check_manifold(d).summary(),
              "vertex 0: link has 2 components (touching only at vertices)\n"
              "vertex 0: link vertex 1 is pinched (2 fans)\n"
              "vertex 0: link boundary is not a single cycle (1 piece, link vertex 1 on 4 "
              "boundary edges)\n"
              "vertex 1: link has 2 components (touching only at vertices)\n"
              "vertex 1: link vertex 0 is pinched (2 fans)\n"
              "vertex 1: link boundary is not a single cycle (1 piece, link vertex 0 on 4 "
              "boundary edges)\n"
              "edge (0,1): fan of 2 tets falls into 2 pieces\n");
}

//! Whether the verdict alone (is_manifold_after) is the report's, for `changed` in `d`.
void expect_verdict_is_the_reports(const MeshData& d, std::span<const std::uint32_t> changed,
                                   const std::string& what) {
    const ManifoldReport r = check_manifold_after(d, changed);
    EXPECT_EQ(is_manifold_after(d, changed), r.ok()) << what << "\n" << r.summary();
}

TEST(manifold_validator, TheVerdictAloneIsTheReportsOnEverySingleAndPairRemovalOfAGrid) {
    // The verdict without words must be the report's, both ways: every single removal and every
    // removal of two tets sharing a vertex from a 2x2x2 grid (and each restored), plus the
    // hand-made non-manifold meshes above, judged whole.
    const Grid g = make_grid(2);
    const auto n = static_cast<std::uint32_t>(g.data.tets.size());
    std::size_t rejected = 0, accepted = 0;
    for (std::uint32_t a = 0; a < n; ++a)
        for (std::uint32_t b = a; b < n; ++b) {
            if (a != b && common_vertices(g.data.tets[a], g.data.tets[b]) == 0) continue;
            MeshData d = g.data;
            d.removed_at.assign(n, -1);
            d.removed_at[a] = d.removed_at[b] = 0;
            const std::vector<std::uint32_t> changed =
                a == b ? std::vector<std::uint32_t>{a} : std::vector<std::uint32_t>{a, b};
            const bool ok = check_manifold_after(d, changed).ok();
            (ok ? accepted : rejected) += 1;
            expect_verdict_is_the_reports(d, changed, cat_ids(a, b));
            d.removed_at[a] = d.removed_at[b] = -1;
            EXPECT_TRUE(is_manifold_after(d, changed)) << cat_ids(a, b) << " restored";
        }
    EXPECT_GT(rejected, 0u);
    EXPECT_GT(accepted, 0u);
    std::vector<std::array<std::uint32_t, 3>> torus;
    for (std::uint32_t i = 0; i < 7; ++i) {
        torus.push_back({1 + i, 1 + (i + 1) % 7, 1 + (i + 3) % 7});
        torus.push_back({1 + i, 1 + (i + 2) % 7, 1 + (i + 3) % 7});
    }
    const std::vector<std::pair<std::string, MeshData>> odd = {
        {"edge contact", from_tets({{0, 1, 2, 3}, {4, 1, 5, 0}})},
        {"vertex contact", from_tets({{0, 1, 2, 3}, {0, 4, 5, 6}})},
        {"face in three tets", from_tets({{0, 1, 2, 3}, {0, 1, 2, 4}, {2, 1, 0, 5}})},
        {"duplicate tets", from_tets({{0, 1, 2, 3}, {3, 2, 1, 0}})},
        {"repeated vertex", from_tets({{0, 1, 2, 3}, {0, 0, 1, 2}})},
        {"cone over a torus", cone(torus, 0)},
        {"five-tet cube", five_tet_cube()},
    };
    for (const auto& [name, d] : odd) {
        std::vector<std::uint32_t> all(d.tets.size());
        for (std::uint32_t t = 0; t < all.size(); ++t) all[t] = t;
        expect_verdict_is_the_reports(d, all, name);
        EXPECT_EQ(is_manifold_after(d, all), check_manifold(d).ok()) << name;
    }
    const MeshData one = from_tets({{0, 1, 2, 3}});
    const std::uint32_t bad[] = {1};
    EXPECT_THROW((void)is_manifold_after(one, bad), std::out_of_range);
    EXPECT_TRUE(is_manifold_after(one, {}));
}

TEST(manifold_validator, LabelsBeyondThePointsAreJudgedAsLabels) {
    // Vertex indices are plain labels, also where no point has them (the checker numbers them by
    // a search, not by its per-point marks): the edge contact above with 0 and 1 relabelled
    // 7000000 and 5000000 gives the same words under those labels, whole and after a change,
    // with the points of 2..5 kept and with none at all.
    MeshData d = from_tets({{0, 1, 2, 3}, {4, 1, 5, 0}});
    for (auto& t : d.tets)
        for (auto& v : t) v = v == 0 ? 7000000 : v == 1 ? 5000000 : v;
    const std::string words =
        "vertex 5000000: link has 2 components (touching only at vertices)\n"
        "vertex 5000000: link vertex 7000000 is pinched (2 fans)\n"
        "vertex 5000000: link boundary is not a single cycle (1 piece, link vertex 7000000 on 4 "
        "boundary edges)\n"
        "vertex 7000000: link has 2 components (touching only at vertices)\n"
        "vertex 7000000: link vertex 5000000 is pinched (2 fans)\n"
        "vertex 7000000: link boundary is not a single cycle (1 piece, link vertex 5000000 on 4 "
        "boundary edges)\n"
        "edge (5000000,7000000): fan of 2 tets falls into 2 pieces\n";
    const std::uint32_t both[] = {0, 1};
    for (const bool points : {true, false}) {
        if (!points) d.points.clear();
        EXPECT_EQ(check_manifold(d).summary(), words) << points;
        EXPECT_EQ(check_manifold_after(d, both).summary(), words) << points;
        EXPECT_FALSE(is_manifold_after(d, both)) << points;
        const LinkSummary link = describe_link(d, 2);  // the triangle (3, 5000000, 7000000)
        EXPECT_EQ(link.kind, LinkKind::disk) << points;
        EXPECT_EQ(link.vertices, 3) << points;
    }

    // The same contact with only 1 relabelled (5000000): 0, the smallest label of a mesh whose
    // labels are too sparse to index, is judged after a change as the whole check judges it.
    MeshData low = from_tets({{0, 1, 2, 3}, {4, 1, 5, 0}});
    for (auto& t : low.tets)
        for (auto& v : t) v = v == 1 ? 5000000 : v;
    const std::string low_words = check_manifold(low).summary();
    ASSERT_NE(low_words.find("vertex 0: link vertex 5000000 is pinched (2 fans)"),
              std::string::npos)
        << low_words;
    EXPECT_EQ(check_manifold_after(low, both).summary(), low_words);

    // A 2x2x2 grid with its odd vertices relabelled beyond the points (its centre, 13, among
    // them): every single removal is judged as in the grid itself, and every link is described
    // the same.
    const Grid g = make_grid(2);
    MeshData far = g.data;
    const auto relabel = [](std::uint32_t v) { return v % 2 == 1 ? 4000000 + v : v; };
    for (auto& t : far.tets)
        for (auto& v : t) v = relabel(v);
    const auto n = static_cast<std::uint32_t>(g.data.tets.size());
    for (std::uint32_t t = 0; t < n; ++t) {
        MeshData near = g.data;
        near.removed_at.assign(n, -1);
        near.removed_at[t] = 0;
        far.removed_at = near.removed_at;
        const std::uint32_t changed[] = {t};
        const ManifoldReport a = check_manifold_after(near, changed),
                             b = check_manifold_after(far, changed);
        EXPECT_EQ(a.vertices.size(), b.vertices.size()) << "tet " << t;
        EXPECT_EQ(a.edges.size(), b.edges.size()) << "tet " << t;
        EXPECT_EQ(is_manifold_after(far, changed), a.ok()) << "tet " << t;
        for (std::uint32_t v = 0; v < 27; ++v) {
            const LinkSummary x = describe_link(near, v), y = describe_link(far, relabel(v));
            EXPECT_EQ(x.kind, y.kind) << "tet " << t << " vertex " << v;
            EXPECT_EQ(std::tuple(x.vertices, x.edges, x.triangles, x.boundary_edges, x.components),
                      std::tuple(y.vertices, y.edges, y.triangles, y.boundary_edges, y.components))
                << "tet " << t << " vertex " << v;
        }
    }
}

TEST(manifold_validator, TheTetsAroundEachVertexAreKeptOnlyForTheSameTets) {
    // check_manifold_after() keeps the tets around each vertex from one call to the next while
    // it is given the same tets (it compares them, all of them, with those it kept). A 2x2x2
    // grid, then the grid with its last tet turned into a copy of its first (a duplicate: the
    // links of tet 0's corners each repeat a triangle), in fresh storage and in the same storage
    // changed in place, judged in turns: each time as the whole-mesh incidence of
    // check_manifold_around() judges the same corners.
    const Grid g = make_grid(2);
    MeshData twin = g.data;
    twin.tets.back() = twin.tets.front();
    const std::uint32_t first[] = {0};
    const std::vector<std::uint32_t> corners(g.data.tets[0].begin(), g.data.tets[0].end());
    const std::string grid_words = check_manifold_around(g.data, corners).summary();
    const std::string twin_words = check_manifold_around(twin, corners).summary();
    ASSERT_EQ(grid_words, "");
    ASSERT_NE(twin_words.find("appears 2 times (duplicate tets)"), std::string::npos) << twin_words;
    MeshData same = g.data;  // one storage for both meshes
    for (int round = 0; round < 2; ++round) {
        EXPECT_EQ(check_manifold_after(g.data, first).summary(), grid_words) << round;
        EXPECT_TRUE(is_manifold_after(g.data, first)) << round;
        EXPECT_EQ(check_manifold_after(twin, first).summary(), twin_words) << round;
        EXPECT_FALSE(is_manifold_after(twin, first)) << round;
        same.tets.back() = g.data.tets.back();
        EXPECT_TRUE(is_manifold_after(same, first)) << round;
        same.tets.back() = twin.tets.back();
        EXPECT_FALSE(is_manifold_after(same, first)) << round;
        EXPECT_EQ(check_manifold_after(same, first).summary(), twin_words) << round;
        same.tets.back() = g.data.tets.back();
        EXPECT_EQ(check_manifold_after(same, first).summary(), grid_words) << round;
    }
}

}  // namespace
}  // namespace cautery
