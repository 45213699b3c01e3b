// Boxes in floats for CGAL's box intersection: each double bound rounded outwards, so that a box
// holds its exact points and half the memory of doubles goes through the scan.
#pragma once

#include <cmath>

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

}  // namespace cautery
