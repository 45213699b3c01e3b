// Exact orientation: the sign of det[b-a, c-a, d-a], taken as the exact values of the doubles.
// A floating-point evaluation decides whenever its error bound (Shewchuk's orient3d bound A,
// from the permanent of the same terms) proves the sign; otherwise CGAL's filtered exact
// predicate does. FacePlane keeps the plane's cross product for the many points judged against
// one face (the intersection search asks about a face a dozen times).
#pragma once

#include <cmath>

#include "core/geometry.h"

namespace cautery {

//! \brief Whether all three coordinates are finite.
[[nodiscard]] inline bool is_finite(const Point3& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

//! \brief Exact sign of the orientation determinant det[b-a, c-a, d-a]: +1 when d lies on the
//! positive side of the plane through a, b, c (the same sign convention as signed_volume()),
//! -1 on the negative side, 0 when the four points are exactly coplanar. The coordinates are
//! taken as the exact values of their doubles. Throws std::invalid_argument when a coordinate
//! is not finite.
[[nodiscard]] int orientation_sign(const Point3& a, const Point3& b, const Point3& c,
                                   const Point3& d);

//! \brief The oriented plane through a, b, c, for exact orientation_sign(a, b, c, d) of many d.
//! Precondition: all coordinates finite.
class FacePlane {
   public:
    FacePlane(const Point3& a, const Point3& b, const Point3& c) : a_(a), b_(b), c_(c) {
        const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z;
        const double wx = c.x - a.x, wy = c.y - a.y, wz = c.z - a.z;
        const double yz = uy * wz, zy = uz * wy, zx = uz * wx, xz = ux * wz, xy = ux * wy,
                     yx = uy * wx;
        n_ = {yz - zy, zx - xz, xy - yx};
        m_ = {std::fabs(yz) + std::fabs(zy), std::fabs(zx) + std::fabs(xz),
              std::fabs(xy) + std::fabs(yx)};
    }
    //! \brief orientation_sign(a, b, c, d), exactly.
    [[nodiscard]] int side(const Point3& d) const {
        const double dx = d.x - a_.x, dy = d.y - a_.y, dz = d.z - a_.z;
        const double det = n_.x * dx + n_.y * dy + n_.z * dz;
        const double bound =
            kBound * (m_.x * std::fabs(dx) + m_.y * std::fabs(dy) + m_.z * std::fabs(dz));
        // Below kTiny the bound no longer covers underflow: the exact predicate decides.
        if (bound > kTiny) {
            if (det > bound) return 1;
            if (det < -bound) return -1;
        }
        return exact(d);
    }

   private:
    [[nodiscard]] int exact(const Point3& d) const;
    //! Shewchuk's o3derrboundA, (7 + 56 eps) eps with eps = 2^-53, rounded up.
    static constexpr double kBound = 7.7715611723761e-16;
    static constexpr double kTiny = 1e-280;
    Point3 a_, b_, c_;
    Point3 n_;  //!< (b - a) x (c - a), in floating point
    Point3 m_;  //!< the permanent's factors: |u_y w_z| + |u_z w_y|, ...
};

}  // namespace cautery
