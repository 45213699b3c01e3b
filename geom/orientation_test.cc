// Tests for the orientation filter's edges: scales where the floating-point bound cannot be
// trusted (overflow, underflow) go to the exact predicate, and FacePlane agrees with the exact
// sign for points on, just off and far from its plane.
#include "geom/orientation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace cautery {
namespace {

Point3 scaled(const Point3& p, double s) { return {p.x * s, p.y * s, p.z * s}; }

TEST(OrientationFilter, ExtremeScalesKeepTheSign) {
    const Point3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
    for (double s : {1.0, 1e-150, 1e-300, 1e150, 1e300}) {
        EXPECT_EQ(orientation_sign(scaled(a, s), scaled(b, s), scaled(c, s), scaled({0, 0, 1}, s)),
                  1)
            << s;
        EXPECT_EQ(orientation_sign(scaled(a, s), scaled(b, s), scaled(c, s), scaled({0, 0, -1}, s)),
                  -1)
            << s;
        EXPECT_EQ(orientation_sign(scaled(a, s), scaled(b, s), scaled(c, s), scaled({3, 5, 0}, s)),
                  0)
            << s;
    }
}

TEST(OrientationFilter, PointsAtTheLastBitOfThePlane) {
    // The plane x + y + z = 1 through three exact points; d on it, and one ulp to either side
    // along z. The float determinant is of the order of its rounding error there.
    const Point3 a{1, 0, 0}, b{0, 1, 0}, c{0, 0, 1};
    const FacePlane plane(a, b, c);
    for (double x : {0.1, 0.3, 1.0 / 3, 0.7, 1e-9}) {
        const double y = 0.25;
        const double z = 1.0 - x - y;  // rounded: on, above or below the plane
        const Point3 d{x, y, z};
        const int exact = orientation_sign(a, b, c, d);
        EXPECT_EQ(plane.side(d), exact) << x;
        const Point3 up{x, y, std::nextafter(z, 2.0)}, down{x, y, std::nextafter(z, -2.0)};
        EXPECT_EQ(plane.side(up), orientation_sign(a, b, c, up)) << x;
        EXPECT_EQ(plane.side(down), orientation_sign(a, b, c, down)) << x;
        // Moving d away from the origin side never lowers the sign.
        EXPECT_GE(plane.side(up), exact) << x;
        EXPECT_LE(plane.side(down), exact) << x;
    }
    // The side of the origin is known without arithmetic: (1,0,0), (0,1,0), (0,0,1) turn
    // counterclockwise seen from the origin's far side.
    EXPECT_EQ(plane.side({0, 0, 0}), -1);
    EXPECT_EQ(plane.side({1, 1, 1}), 1);
}

TEST(OrientationFilter, NonFiniteIsRefused) {
    EXPECT_THROW((void)orientation_sign({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, INFINITY}),
                 std::invalid_argument);
    EXPECT_THROW((void)orientation_sign({NAN, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}),
                 std::invalid_argument);
}

}  // namespace
}  // namespace cautery
