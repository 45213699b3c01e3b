// Tests for find_intersections: pairs of tets built by hand whose answer is known from their
// coordinates (sharing nothing, a vertex or an edge; apart, touching, overlapping, crossing),
// conforming grids with none, and grids folded or laid over each other.
#include "geom/intersections.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "geom/conformal_geometry.h"
#include "testkit/grid_mesh.h"

namespace cautery {
namespace {

using Tet = std::array<std::uint32_t, 4>;

MeshData mesh(std::vector<Point3> points, std::vector<Tet> tets) {
    MeshData d;
    d.points = std::move(points);
    d.tets = std::move(tets);
    return d;
}

//! The unit corner tet o, x, y, z, shifted by (dx, dy, dz) and scaled by s.
std::vector<Point3> corner(double dx, double dy, double dz, double s = 1) {
    return {{dx, dy, dz}, {dx + s, dy, dz}, {dx, dy + s, dz}, {dx, dy, dz + s}};
}

MeshData two(std::vector<Point3> a, std::vector<Point3> b) {
    a.insert(a.end(), b.begin(), b.end());
    return mesh(a, {{0, 1, 2, 3}, {4, 5, 6, 7}});
}

//! `g` and a copy of it shifted by half a cell along the diagonal, the copy's tets after g's.
MeshData laid_over(const MeshData& g) {
    MeshData d = g;
    const auto offset = static_cast<std::uint32_t>(d.points.size());
    for (const Point3& p : g.points) d.points.push_back({p.x + 0.5, p.y + 0.5, p.z + 0.5});
    for (auto t : g.tets) {
        for (auto& v : t) v += offset;
        d.tets.push_back(t);
    }
    return d;
}

TEST(Intersections, TetsSharingNothing) {
    EXPECT_TRUE(find_intersections(two(corner(0, 0, 0), corner(5, 0, 0))).ok());
    // Boxes overlap, tets do not: the second sits beyond the first's slanted face x+y+z = 1.
    EXPECT_TRUE(find_intersections(two(corner(0, 0, 0), corner(0.5, 0.5, 0.5, 0.4))).ok());
    const IntersectionReport overlap =
        find_intersections(two(corner(0, 0, 0), corner(0.1, 0.1, 0.1)));
    ASSERT_EQ(overlap.found, 1u);
    EXPECT_EQ(overlap.pairs[0].a, 0u);
    EXPECT_EQ(overlap.pairs[0].b, 1u);
    EXPECT_EQ(overlap.pairs[0].shared, 0);
    // One inside the other, no boundaries crossing.
    EXPECT_EQ(find_intersections(two(corner(0, 0, 0), corner(0.1, 0.1, 0.1, 0.2))).found, 1u);
    // A corner touching the other's slanted face at one point is a touch: not conformal.
    EXPECT_EQ(find_intersections(two(corner(0, 0, 0), corner(1.0 / 3, 1.0 / 3, 1.0 / 3))).found,
              1u);
    // Just beyond that point, apart.
    EXPECT_TRUE(find_intersections(two(corner(0, 0, 0), corner(0.34, 1.0 / 3, 1.0 / 3))).ok());
}

TEST(Intersections, TetsSharingOneVertex) {
    // Vertex 0 is shared. Apart: the mirror image through the origin.
    MeshData d =
        mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}},
             {{0, 1, 2, 3}, {0, 4, 5, 6}});
    EXPECT_TRUE(find_intersections(d).ok());
    // Touching along a ray (the second tet's edge on the first's edge): they share a segment.
    d.points[4] = {2, 0, 0};
    EXPECT_EQ(find_intersections(d).found, 1u);
    // A ray of one inside the other's cone.
    d.points[4] = {1, 0.2, 0.2};
    const IntersectionReport inside = find_intersections(d);
    ASSERT_EQ(inside.found, 1u);
    EXPECT_EQ(inside.pairs[0].shared, 1);
    // Two thin cones crossing like the arms of a plus sign: no edge of one lies in the other,
    // yet both hold the points t * (1, 0.015, 0) for small t.
    const MeshData cross = mesh({{0, 0, 0},
                                 {1, 1, 0.01},
                                 {1, -1, 0.01},
                                 {1, -1, -0.02},
                                 {1, 0.01, 1},
                                 {1, 0.01, -1},
                                 {1, 0.02, 0.5}},
                                {{0, 1, 2, 3}, {0, 4, 5, 6}});
    EXPECT_EQ(find_intersections(cross).found, 1u);
    // The same arms moved apart in y: they no longer meet.
    MeshData apart = cross;
    for (std::size_t v = 4; v < 7; ++v) apart.points[v].y += 2.0;
    EXPECT_TRUE(find_intersections(apart).ok());
}

TEST(Intersections, TetsSharingAnEdge) {
    // Edge (0, 1) along x; the wedges point to +y and to -y: apart.
    MeshData d =
        mesh({{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0.1}, {0.5, 1, -0.1}, {0.5, -1, 0.1}, {0.5, -1, -0.1}},
             {{0, 1, 2, 3}, {0, 1, 4, 5}});
    EXPECT_TRUE(find_intersections(d).ok());
    // The second wedge turned to overlap the first.
    d.points[4] = {0.5, 1, 0.05};
    d.points[5] = {0.5, 1, -0.3};
    const IntersectionReport r = find_intersections(d);
    ASSERT_EQ(r.found, 1u);
    EXPECT_EQ(r.pairs[0].shared, 2);
    // Coplanar faces on the same side share a piece of plane: they meet.
    d.points[4] = {0.5, 1, 0.1};
    d.points[5] = {0.5, 2, 0.4};
    EXPECT_EQ(find_intersections(d).found, 1u);
}

//! `d` with the first two corners of every tet swapped: the same tets, each negatively oriented
//! when it was positive (the search stores each tet in a positive order of its own).
MeshData flipped(MeshData d) {
    for (auto& t : d.tets) std::swap(t[0], t[1]);
    return d;
}

//! `d` with every coordinate multiplied by `s` (a power of two: exactly).
MeshData scaled(MeshData d, double s) {
    for (Point3& p : d.points) p = {p.x * s, p.y * s, p.z * s};
    return d;
}

// Sharing a vertex, a face plane through it is tried first with floating-point signs alone: it
// may dismiss a pair only when the signs are proven. Here they cannot be: a ray of one tet lies
// exactly on the other's edge ray (2 * a is exact), with coordinates whose products round, so
// the floating-point determinant is a rounding error, not a sign; and the same pairs at 2^-500,
// where the products underflow and the filter proves nothing.
TEST(Intersections, TheFilteredVertexTestDismissesNoExactTouch) {
    const Point3 a1{1.0 / 3, 1.0 / 7, 1.0 / 11}, a2{-1.0 / 9, 1.0 / 3, 1.0 / 13},
        a3{1.0 / 17, -1.0 / 19, 1.0 / 3};
    // y shares the ray to a1 (its corner 2 * a1 lies on it) and points away elsewhere.
    const MeshData touch =
        mesh({{0, 0, 0}, a1, a2, a3, 2.0 * a1, -1.0 * a2, -1.0 * a3}, {{0, 1, 2, 3}, {0, 4, 5, 6}});
    // y's corners mirrored through the vertex but for one pushed into x's cone.
    const MeshData overlap =
        mesh({{0, 0, 0}, a1, a2, a3, 0.5 * (a1 + a2) + 0.25 * a3, -1.0 * a2, -1.0 * a3},
             {{0, 1, 2, 3}, {0, 4, 5, 6}});
    const MeshData apart = mesh({{0, 0, 0}, a1, a2, a3, -1.0 * a1, -1.0 * a2, -1.0 * a3},
                                {{0, 1, 2, 3}, {0, 4, 5, 6}});
    for (double s : {1.0, std::ldexp(1.0, -500)}) {
        // Each corner of either tet in each place (rotations of the three corners beyond the
        // vertex keep the orientation).
        for (std::size_t r = 0; r < 9; ++r) {
            MeshData d = scaled(touch, s);
            std::rotate(d.tets[0].begin() + 1, d.tets[0].begin() + 1 + r % 3, d.tets[0].end());
            std::rotate(d.tets[1].begin() + 1, d.tets[1].begin() + 1 + r / 3, d.tets[1].end());
            for (const MeshData& e : {d, flipped(d)}) {
                const IntersectionReport got = find_intersections(e);
                ASSERT_EQ(got.found, 1u) << s << " " << r;
                EXPECT_EQ(got.pairs[0].shared, 1);
            }
        }
        EXPECT_EQ(find_intersections(scaled(overlap, s)).found, 1u) << s;
        EXPECT_EQ(find_intersections(flipped(scaled(overlap, s))).found, 1u) << s;
        EXPECT_TRUE(find_intersections(scaled(apart, s)).ok()) << s;
        EXPECT_TRUE(find_intersections(flipped(scaled(apart, s))).ok()) << s;
    }
}

// Sharing no vertex, a plane across the line between the centroids is tried first with
// floating-point dot products and their error bounds: a corner of one tet exactly on the
// other's slanted face (x + y + z = 1) is a touch it must leave to the exact test, at scale 1,
// 2^-530 (products underflow) and shifted far from the origin; just beyond the face, apart.
TEST(Intersections, TheCentroidPlaneDismissesNoExactTouch) {
    for (double s : {1.0, std::ldexp(1.0, -530)}) {
        for (double shift : {0.0, 1024.0}) {
            const double o = shift * s;
            const MeshData touch =
                two(corner(o, o, o, s), corner(o + 0.25 * s, o + 0.5 * s, o + 0.25 * s, s));
            const MeshData apart =
                two(corner(o, o, o, s), corner(o + 0.26 * s, o + 0.5 * s, o + 0.25 * s, s));
            for (const MeshData& d : {touch, flipped(touch)}) {
                const IntersectionReport r = find_intersections(d);
                ASSERT_EQ(r.found, 1u) << s << " " << shift;
                EXPECT_EQ(r.pairs[0].shared, 0);
            }
            EXPECT_TRUE(find_intersections(apart).ok()) << s << " " << shift;
            EXPECT_TRUE(find_intersections(flipped(apart)).ok()) << s << " " << shift;
        }
    }
}

// Sharing an edge, the six signs come from the floating-point filter when it proves them and
// from the exact predicate otherwise: a face of y exactly in the plane of a face of x, on the
// same side of the edge (2 * a0 is exact), with rounding coordinates, is a meeting.
TEST(Intersections, TheFilteredEdgeTestDismissesNoExactTouch) {
    const Point3 q{1.0 / 3, 1.0 / 5, 1.0 / 7}, a0{1.0 / 11, 1.0 / 3, -1.0 / 13},
        a1{1.0 / 17, 1.0 / 19, 1.0 / 3};
    // y's face (p, q, 2 a0) holds x's face (p, q, a0); y's fourth corner away from a1.
    const MeshData touch =
        mesh({{0, 0, 0}, q, a0, a1, 2.0 * a0, -1.0 * a1}, {{0, 1, 2, 3}, {0, 1, 4, 5}});
    const MeshData apart = mesh({{0, 0, 0}, q, a0, a1, -1.0 * a0, -1.0 * a1 + (-1.0) * a0},
                                {{0, 1, 2, 3}, {0, 1, 4, 5}});
    for (double s : {1.0, std::ldexp(1.0, -500)}) {
        for (const MeshData& d : {scaled(touch, s), flipped(scaled(touch, s))}) {
            const IntersectionReport r = find_intersections(d);
            ASSERT_EQ(r.found, 1u) << s;
            EXPECT_EQ(r.pairs[0].shared, 2);
        }
        EXPECT_TRUE(find_intersections(scaled(apart, s)).ok()) << s;
        EXPECT_TRUE(find_intersections(flipped(scaled(apart, s))).ok()) << s;
    }
}

TEST(Intersections, ConformingGridsHaveNone) {
    for (int n : {1, 2, 4}) {
        const MeshData d = testkit::grid_mesh(n, n, n);
        const IntersectionReport r = find_intersections(d);
        EXPECT_TRUE(r.ok()) << n << ": " << r.pairs.front().a << " " << r.pairs.front().b;
        EXPECT_GT(r.candidates, d.tets.size()) << "neighbours' boxes touch";
        EXPECT_TRUE(is_conformal(d)) << conformal_summary(d);
    }
}

TEST(Intersections, GridsLaidOverEachOtherAreFound) {
    // Two 2x2x2 grids, the second shifted by half a cell: every overlap shares no vertex, and the
    // face test across shared faces (check_geometry) sees nothing.
    const MeshData g = testkit::grid_mesh(2, 2, 2);
    MeshData d = laid_over(g);
    EXPECT_TRUE(check_geometry(d).ok()) << check_geometry(d).summary();
    const IntersectionReport r = find_intersections(d);
    EXPECT_GT(r.found, 0u);
    for (const auto& p : r.pairs) {
        EXPECT_LT(p.a, g.tets.size());
        EXPECT_GE(p.b, g.tets.size());
        EXPECT_EQ(p.shared, 0);
    }
    EXPECT_FALSE(is_conformal(d));
    // Removing the second grid's tets (removed_at) removes the overlaps.
    d.removed_at.assign(d.tets.size(), -1);
    for (std::size_t t = g.tets.size(); t < d.tets.size(); ++t) d.removed_at[t] = 0;
    EXPECT_TRUE(find_intersections(d).ok());
}

TEST(Intersections, AFoldFarFromItsFacesIsFound) {
    // A 4x1x1 bar whose far end is bent back over its start: tets that share no face overlap.
    MeshData d = testkit::grid_mesh(4, 1, 1);
    for (Point3& p : d.points)
        if (p.x > 2.5) p = {5.5 - p.x, p.y, p.z + 0.3};  // x = 3 -> 2.5, x = 4 -> 1.5
    const IntersectionReport r = find_intersections(d);
    EXPECT_GT(r.found, 0u);
    EXPECT_FALSE(is_conformal(d));
}

TEST(Intersections, KeepsTheSmallestPairsAndCountsThemAll) {
    const MeshData d = laid_over(testkit::grid_mesh(2, 2, 2));
    const IntersectionReport all = find_intersections(d, 1'000'000);
    const IntersectionReport few = find_intersections(d, 3);
    ASSERT_GT(all.found, 3u);
    EXPECT_EQ(few.found, all.found);
    ASSERT_EQ(few.pairs.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(few.pairs[i].a, all.pairs[i].a);
        EXPECT_EQ(few.pairs[i].b, all.pairs[i].b);
    }
    EXPECT_TRUE(std::is_sorted(
        all.pairs.begin(), all.pairs.end(),
        [](const auto& x, const auto& y) { return std::pair(x.a, x.b) < std::pair(y.a, y.b); }));
}

TEST(Intersections, UnjudgeableTetsAreLeftToTheOtherChecks) {
    // A flat tet, a repeated vertex, an index out of range: skipped, not reported here.
    const MeshData d = mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 0, 1}},
                            {{0, 1, 2, 3}, {0, 0, 1, 4}, {0, 1, 2, 9}, {0, 1, 2, 4}});
    EXPECT_TRUE(find_intersections(d).ok());
}

}  // namespace
}  // namespace cautery
