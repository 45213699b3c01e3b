// Tests for exact orientation and the geometric conformality check.
#include "geom/conformal_geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace cautery {
namespace {

__extension__ typedef __int128 Int128;  // exact reference determinants for integer points

using Tet = std::array<std::uint32_t, 4>;

int sign_of(double x) { return (x > 0) - (x < 0); }
int sign_of(Int128 x) { return (x > 0) - (x < 0); }

//! Exact det[b-a, c-a, d-a] for points with integer coordinates below 2^41 in magnitude.
Int128 exact_det(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
    auto i = [](double x) { return static_cast<Int128>(static_cast<std::int64_t>(x)); };
    const Int128 ux = i(b.x) - i(a.x), uy = i(b.y) - i(a.y), uz = i(b.z) - i(a.z);
    const Int128 vx = i(c.x) - i(a.x), vy = i(c.y) - i(a.y), vz = i(c.z) - i(a.z);
    const Int128 wx = i(d.x) - i(a.x), wy = i(d.y) - i(a.y), wz = i(d.z) - i(a.z);
    return (uy * vz - uz * vy) * wx + (uz * vx - ux * vz) * wy + (ux * vy - uy * vx) * wz;
}

//! Four integer points with det = 2 + delta exactly: a Vandermonde-like family whose entries
//! reach M^2, so that a double evaluation of the determinant rounds away the answer.
std::array<Point3, 4> near_coplanar(std::int64_t m, std::int64_t delta, std::int64_t shift = 0) {
    auto p = [&](std::int64_t x, std::int64_t y, std::int64_t z) {
        return Point3{double(x + shift), double(y + shift), double(z + shift)};
    };
    return {p(0, 0, 0), p(1, m, m * m), p(1, m + 1, (m + 1) * (m + 1)),
            p(1, m + 2, (m + 2) * (m + 2) + delta)};
}

MeshData mesh(std::vector<Point3> points, std::vector<Tet> tets) {
    MeshData d;
    d.points = std::move(points);
    d.tets = std::move(tets);
    return d;
}

//! n x n x n unit cubes, 6 Kuhn tets each; vertex (i,j,k) is i + (n+1)*(j + (n+1)*k).
MeshData kuhn_grid(int n) {
    MeshData d;
    auto id = [n](int i, int j, int k) {
        return static_cast<std::uint32_t>(i + (n + 1) * (j + (n + 1) * k));
    };
    for (int k = 0; k <= n; ++k)
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) d.points.push_back({double(i), double(j), double(k)});
    const std::array<std::array<int, 3>, 6> perms = {
        {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
                for (const auto& p : perms) {
                    std::array<int, 3> c = {i, j, k};
                    Tet t{};
                    t[0] = id(c[0], c[1], c[2]);
                    for (std::size_t s = 0; s < 3; ++s) {
                        ++c[static_cast<std::size_t>(p[s])];
                        t[s + 1] = id(c[0], c[1], c[2]);
                    }
                    d.tets.push_back(t);
                }
    return d;
}

bool has_problem(const GeometryReport& r, const std::vector<std::uint32_t>& tets,
                 const std::string& why_part) {
    return std::any_of(r.problems.begin(), r.problems.end(), [&](const ConformalProblem& p) {
        return p.tets == tets && p.why.find(why_part) != std::string::npos;
    });
}

TEST(Orientation, SignConventionMatchesSignedVolume) {
    const Point3 o{0, 0, 0}, x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
    EXPECT_EQ(orientation_sign(o, x, y, z), 1);
    EXPECT_GT(signed_volume(o, x, y, z), 0);
    EXPECT_EQ(orientation_sign(o, y, x, z), -1);
    EXPECT_EQ(orientation_sign(o, x, y, Point3{0.25, 0.5, 0}), 0);
    // Well-conditioned random points: exact and floating point agree.
    std::mt19937 rng(12345);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 1000; ++i) {
        const Point3 a{u(rng), u(rng), u(rng)}, b{u(rng), u(rng), u(rng)},
            c{u(rng), u(rng), u(rng)}, d{u(rng), u(rng), u(rng)};
        const double v = signed_volume(a, b, c, d);
        if (std::abs(v) < 1e-6) continue;
        ASSERT_EQ(orientation_sign(a, b, c, d), sign_of(v)) << i;
    }
}

TEST(Orientation, NearlyCoplanarIntegerPointsAreJudgedExactly) {
    // m = 1000003: floating point calls all three negative; m = 1594323: all three positive.
    for (std::int64_t m : {std::int64_t{1000003}, std::int64_t{1594323}}) {
        int naive_wrong = 0;
        for (std::int64_t delta : {-1, -2, -3}) {
            const auto p = near_coplanar(m, delta);
            ASSERT_EQ(exact_det(p[0], p[1], p[2], p[3]), 2 + delta);
            const int expected = sign_of(Int128{2 + delta});
            EXPECT_EQ(orientation_sign(p[0], p[1], p[2], p[3]), expected) << m << " " << delta;
            EXPECT_EQ(orientation_sign(p[1], p[0], p[2], p[3]), -expected) << m << " " << delta;
            if (sign_of(signed_volume(p[0], p[1], p[2], p[3])) != expected) ++naive_wrong;
        }
        // The point of the test: the double evaluation gets (at least) two of three wrong.
        EXPECT_GE(naive_wrong, 2) << m;
    }
}

TEST(Orientation, AgreesWithInt128OnRandomNearDegenerateCases) {
    std::mt19937_64 rng(7);
    std::uniform_int_distribution<std::int64_t> ms(1 << 18, 1 << 20), deltas(-6, 2),
        shifts(-(1 << 30), 1 << 30);
    int naive_wrong = 0;
    for (int i = 0; i < 2000; ++i) {
        const auto p = near_coplanar(ms(rng), deltas(rng), shifts(rng));
        const int expected = sign_of(exact_det(p[0], p[1], p[2], p[3]));
        ASSERT_EQ(orientation_sign(p[0], p[1], p[2], p[3]), expected) << i;
        ASSERT_EQ(orientation_sign(p[3], p[1], p[2], p[0]), -expected) << i;
        if (sign_of(signed_volume(p[0], p[1], p[2], p[3])) != expected) ++naive_wrong;
    }
    EXPECT_GT(naive_wrong, 100);  // these really are hard cases for doubles
}

//! Exact value of x * 2^56 for a double that is a multiple of 2^-56 in [0, 2).
std::int64_t fixed56(double x) {
    const double scaled = std::ldexp(x, 56);
    EXPECT_EQ(scaled, std::floor(scaled));
    return static_cast<std::int64_t>(scaled);
}

TEST(Orientation, TinyVolumesOnATiltedPlane) {
    // a, b, c span the plane x + y + z = 1 and det[b-a, c-a, d-a] = dx + dy + dz - 1. With
    // decimal coordinates that doubles cannot hold exactly, the true value is ~1e-17 or exactly
    // zero, and the floating-point evaluation is wrong in sign for several of these.
    const Point3 a{1, 0, 0}, b{0, 1, 0}, c{0, 0, 1};
    const std::vector<Point3> ds = {{0.1, 0.2, 0.7},  {0.7, 0.2, 0.1}, {0.3, 0.3, 0.4},
                                    {0.1, 0.1, 0.8},  {0.2, 0.3, 0.5}, {0.6, 0.3, 0.1},
                                    {0.5, 0.25, 0.25}};
    int naive_wrong = 0;
    for (const auto& d : ds) {
        const std::int64_t exact =
            fixed56(d.x) + fixed56(d.y) + fixed56(d.z) - (std::int64_t{1} << 56);
        const int expected = (exact > 0) - (exact < 0);
        EXPECT_EQ(orientation_sign(a, b, c, d), expected) << d.x << " " << d.y << " " << d.z;
        if (sign_of(signed_volume(a, b, c, d)) != expected) ++naive_wrong;
    }
    EXPECT_GE(naive_wrong, 3);
    // (0.1, 0.2, 0.7) is just below the plane, (0.3, 0.3, 0.4) exactly on it.
    EXPECT_EQ(orientation_sign(a, b, c, Point3{0.1, 0.2, 0.7}), -1);
    EXPECT_EQ(orientation_sign(a, b, c, Point3{0.3, 0.3, 0.4}), 0);
    EXPECT_EQ(orientation_sign(a, b, c, Point3{0.1, 0.1, 0.8}), 1);
}

TEST(Orientation, NonFiniteCoordinatesThrow) {
    const Point3 o{0, 0, 0}, x{1, 0, 0}, y{0, 1, 0};
    EXPECT_THROW(
        (void)orientation_sign(o, x, y, Point3{0, 0, std::numeric_limits<double>::quiet_NaN()}),
        std::invalid_argument);
    EXPECT_THROW(
        (void)orientation_sign(o, x, y, Point3{std::numeric_limits<double>::infinity(), 0, 1}),
        std::invalid_argument);
}

TEST(Geometry, FlatTetIsReported) {
    const MeshData d = mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}, {{0, 1, 2, 3}});
    const GeometryReport r = check_geometry(d);
    ASSERT_EQ(r.problems.size(), 1u) << r.summary();
    EXPECT_TRUE(has_problem(r, {0}, "zero volume")) << r.summary();
    EXPECT_FALSE(is_conformal(d));
    EXPECT_EQ(r.summary(), "tet 0: zero volume (its four points are coplanar)\n");
}

TEST(Geometry, NearlyFlatTetsAreJudgedExactly) {
    // Exactly coplanar although doubles say volume 11.3; and volume 1/6 although doubles say
    // it is negative.
    const auto flat = near_coplanar(1594323, -2);
    const auto thin = near_coplanar(1000003, -1);
    ASSERT_NE(signed_volume(flat[0], flat[1], flat[2], flat[3]), 0.0);
    ASSERT_LT(signed_volume(thin[0], thin[1], thin[2], thin[3]), 0.0);
    const GeometryReport rf = check_geometry(mesh({flat.begin(), flat.end()}, {{0, 1, 2, 3}}));
    EXPECT_TRUE(has_problem(rf, {0}, "zero volume")) << rf.summary();
    const GeometryReport rt = check_geometry(mesh({thin.begin(), thin.end()}, {{0, 1, 2, 3}}));
    EXPECT_TRUE(rt.ok()) << rt.summary();

    const GeometryReport tilted =
        check_geometry(mesh({{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.3, 0.3, 0.4}, {0.1, 0.2, 0.7}},
                            {{0, 1, 2, 3}, {0, 1, 2, 4}}));
    ASSERT_EQ(tilted.problems.size(), 1u) << tilted.summary();
    EXPECT_TRUE(has_problem(tilted, {0}, "zero volume")) << tilted.summary();
}

TEST(Geometry, ProperTwoTetMeshPasses) {
    const MeshData d = mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.3, 0.3, -1}},
                            {{0, 1, 2, 3}, {2, 1, 0, 4}});
    const GeometryReport r = check_geometry(d);
    EXPECT_TRUE(r.ok()) << r.summary();
    EXPECT_TRUE(is_conformal(d)) << conformal_summary(d);
    EXPECT_EQ(conformal_summary(d), "");
}

TEST(Geometry, FoldedTwoTetMeshIsReported) {
    // Both opposite vertices above the shared face (0, 1, 2).
    MeshData d = mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.2, 0.2, 0.5}},
                      {{0, 1, 2, 3}, {2, 1, 0, 4}});
    const GeometryReport r = check_geometry(d);
    ASSERT_EQ(r.problems.size(), 1u) << r.summary();
    EXPECT_TRUE(has_problem(r, {0, 1}, "on the same side of their shared face (0,1,2)"))
        << r.summary();
    EXPECT_FALSE(is_conformal(d));
    // Each tet alone is fine; with one removed there is no inner face left.
    d.removed_at = {-1, 4};
    EXPECT_TRUE(check_geometry(d).ok()) << check_geometry(d).summary();
    EXPECT_TRUE(is_conformal(d));
}

TEST(Geometry, OppositeVertexExactlyOnTheFacePlaneIsAFlatTet) {
    const MeshData d =
        mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {2, 2, 0}}, {{0, 1, 2, 3}, {2, 1, 0, 4}});
    const GeometryReport r = check_geometry(d);
    ASSERT_EQ(r.problems.size(), 1u) << r.summary();
    EXPECT_TRUE(has_problem(r, {1}, "zero volume")) << r.summary();
}

TEST(Geometry, SubdividedCubesPass) {
    for (int n : {1, 2, 3}) {
        const MeshData d = kuhn_grid(n);
        const GeometryReport r = check_geometry(d);
        EXPECT_TRUE(r.ok()) << n << "\n" << r.summary();
        EXPECT_TRUE(is_conformal(d)) << conformal_summary(d);
    }
    const MeshData five = mesh(
        {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}},
        {{0, 1, 2, 4}, {3, 1, 2, 7}, {5, 1, 4, 7}, {6, 2, 4, 7}, {1, 2, 4, 7}});
    EXPECT_TRUE(is_conformal(five)) << conformal_summary(five);
}

TEST(Geometry, MovingTheCentreVertexOutsideFoldsTheMesh) {
    MeshData d = kuhn_grid(2);
    const std::uint32_t centre = 13;  // (1,1,1)
    ASSERT_EQ(d.points[centre], (Point3{1, 1, 1}));
    d.points[centre] = {1, 1, 2.5};
    const GeometryReport r = check_geometry(d);
    EXPECT_FALSE(r.ok());
    // Every problem involves a tet around the centre.
    for (const auto& p : r.problems) {
        const bool touches = std::any_of(p.tets.begin(), p.tets.end(), [&](std::uint32_t t) {
            return std::find(d.tets[t].begin(), d.tets[t].end(), centre) != d.tets[t].end();
        });
        EXPECT_TRUE(touches) << p.why;
    }
    // Slightly off centre is still fine.
    d.points[centre] = {1.1, 0.9, 1.05};
    EXPECT_TRUE(check_geometry(d).ok()) << check_geometry(d).summary();
}

TEST(Geometry, MalformedInputIsHandled) {
    MeshData d = mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
                      {{0, 1, 2, 3}, {0, 1, 2, 7}, {0, 0, 1, 2}});
    GeometryReport r = check_geometry(d);
    ASSERT_EQ(r.problems.size(), 1u) << r.summary();  // the out-of-range tet is not judged here
    EXPECT_TRUE(has_problem(r, {2}, "zero volume (repeated vertex)")) << r.summary();
    const ConformalReport all = check_conformal(d);
    EXPECT_EQ(all.problems.size(), 3u) << all.summary();
    EXPECT_NE(conformal_summary(d).find("tet 1: vertex index 7 out of range"), std::string::npos);

    d.tets.resize(1);
    d.points[3].z = std::numeric_limits<double>::quiet_NaN();
    r = check_geometry(d);
    ASSERT_EQ(r.problems.size(), 1u) << r.summary();
    EXPECT_TRUE(has_problem(r, {0}, "vertex 3 has a non-finite coordinate")) << r.summary();
}

TEST(Geometry, CombinatorialProblemsMakeItNonConformal) {
    // Three tets on one face: geometry alone does not judge that face; the combination does.
    const MeshData d =
        mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.2, 0.2, -1}, {0.1, 0.1, 2}},
             {{0, 1, 2, 3}, {2, 1, 0, 4}, {0, 1, 2, 5}});
    EXPECT_TRUE(check_geometry(d).ok()) << check_geometry(d).summary();
    EXPECT_FALSE(is_conformal(d));
    EXPECT_NE(conformal_summary(d).find("face (0,1,2) in 3 tets"), std::string::npos)
        << conformal_summary(d);
}

}  // namespace
}  // namespace cautery
