// Minimal geometry for core: a point type and floating-point volumes (used by the
// minimum-volume criterion). Exact predicates live outside core, in geom/.
#pragma once

#include <array>
#include <cmath>

namespace cautery {

struct Point3 {
    double x = 0, y = 0, z = 0;
    friend bool operator==(const Point3&, const Point3&) = default;
};

inline Point3 operator-(const Point3& a, const Point3& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Point3 operator+(const Point3& a, const Point3& b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline Point3 operator*(double s, const Point3& a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(const Point3& a, const Point3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Point3 cross(const Point3& a, const Point3& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double squared_distance(const Point3& a, const Point3& b) {
    const Point3 d = a - b;
    return dot(d, d);
}

//! \brief Signed volume of tetrahedron (a, b, c, d): positive when (b-a, c-a, d-a) is a
//! right-handed frame. Floating point; use geom/ for exact signs.
inline double signed_volume(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
    return dot(cross(b - a, c - a), d - a) / 6.0;
}

}  // namespace cautery
