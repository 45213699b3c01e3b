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

//! \brief The plane spanned by two vectors u and w (through the origin), judging vectors d by a
//! floating-point det[u, w, d] and Shewchuk's error bound A on it (which also covers u, w and d
//! being rounded differences of points: pass b - a, c - a and d - a for orient(a, b, c, d)).
//! certain_side() answers only what that bound proves; 0 means "not proven", never "coplanar".
//! Cheap enough to build by the dozen per pair of tets. Precondition: all coordinates finite.
class FilteredPlane {
   public:
    FilteredPlane(const Point3& u, const Point3& w) {
        const double yz = u.y * w.z, zy = u.z * w.y, zx = u.z * w.x, xz = u.x * w.z, xy = u.x * w.y,
                     yx = u.y * w.x;
        n_ = {yz - zy, zx - xz, xy - yx};
        m_ = {std::fabs(yz) + std::fabs(zy), std::fabs(zx) + std::fabs(xz),
              std::fabs(xy) + std::fabs(yx)};
    }
    //! \brief +1 or -1 when the floating-point det[u, w, d] proves that sign; 0 otherwise.
    [[nodiscard]] int certain_side(const Point3& d) const {
        const double det = n_.x * d.x + n_.y * d.y + n_.z * d.z;
        const double bound =
            kBound * (m_.x * std::fabs(d.x) + m_.y * std::fabs(d.y) + m_.z * std::fabs(d.z));
        // Below kTiny the bound no longer covers underflow: nothing is proven.
        if (!(bound > kTiny)) return 0;
        if (det > bound) return 1;
        if (det < -bound) return -1;
        return 0;
    }

   private:
    //! Shewchuk's o3derrboundA, (7 + 56 eps) eps with eps = 2^-53, rounded up.
    static constexpr double kBound = 7.7715611723761e-16;
    static constexpr double kTiny = 1e-280;
    Point3 n_;  //!< u x w, in floating point
    Point3 m_;  //!< the permanent's factors: |u_y w_z| + |u_z w_y|, ...
};

//! \brief The oriented plane through a, b, c, for exact orientation_sign(a, b, c, d) of many d.
//! Precondition: all coordinates finite.
class FacePlane {
   public:
    FacePlane(const Point3& a, const Point3& b, const Point3& c)
        : a_(a), b_(b), c_(c), filter_(b - a, c - a) {}
    //! \brief orientation_sign(a, b, c, d), exactly.
    [[nodiscard]] int side(const Point3& d) const {
        const int s = filter_.certain_side(d - a_);
        return s != 0 ? s : exact(d);
    }

   private:
    [[nodiscard]] int exact(const Point3& d) const;
    Point3 a_, b_, c_;
    FilteredPlane filter_;
};

}  // namespace cautery
