// orientation_sign and FacePlane: a floating-point determinant with a proven error bound, and
// CGAL's filtered exact predicate (interval arithmetic, then multiprecision) when it cannot
// decide.
#include "geom/orientation.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <stdexcept>

namespace cautery {
namespace {

using OrientationKernel = CGAL::Exact_predicates_inexact_constructions_kernel;

int cgal_orientation(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
    using P = OrientationKernel::Point_3;
    switch (
        CGAL::orientation(P(a.x, a.y, a.z), P(b.x, b.y, b.z), P(c.x, c.y, c.z), P(d.x, d.y, d.z))) {
        case CGAL::POSITIVE: return 1;
        case CGAL::NEGATIVE: return -1;
        default: return 0;
    }
}

}  // namespace

int FacePlane::exact(const Point3& d) const { return cgal_orientation(a_, b_, c_, d); }

int orientation_sign(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
    if (!is_finite(a) || !is_finite(b) || !is_finite(c) || !is_finite(d))
        throw std::invalid_argument("orientation_sign: non-finite coordinate");
    return FacePlane(a, b, c).side(d);
}

}  // namespace cautery
