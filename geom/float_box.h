// Boxes in floats for CGAL's box intersection: each double bound rounded outwards, so that a box
// holds its exact points and half the memory of doubles goes through the scan.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

namespace cautery {

//! The largest float <= x.
[[nodiscard]] inline float float_below(double x) {
    const auto f = static_cast<float>(x);
    return static_cast<double>(f) > x ? std::nextafter(f, -INFINITY) : f;
}

//! The smallest float >= x.
[[nodiscard]] inline float float_above(double x) {
    const auto f = static_cast<float>(x);
    return static_cast<double>(f) < x ? std::nextafter(f, INFINITY) : f;
}

//! The box part of CGAL's Box_traits_d concept in floats; a box type adds what it carries and
//! its id().
struct FloatBox3 {
    using NT = float;
    using ID = std::size_t;
    std::array<float, 3> lo, hi;

    static int dimension() { return 3; }
    [[nodiscard]] float min_coord(int d) const { return lo[static_cast<std::size_t>(d)]; }
    [[nodiscard]] float max_coord(int d) const { return hi[static_cast<std::size_t>(d)]; }
};

}  // namespace cautery
