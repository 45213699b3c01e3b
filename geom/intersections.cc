// find_intersections: CGAL's box intersection proposes the pairs whose bounding boxes touch
// (boxes of floats rounded outwards: half the memory, never a pair missed); each pair is judged
// by the vertices it shares, with exact predicates only:
//  * none: a face plane of one tet with the other strictly beyond it proves them apart (the
//    common case, a few predicates); otherwise CGAL's exact tetrahedron-tetrahedron test.
//  * one vertex v: near v each tet is the cone spanned by its edges at v, and the tets meet
//    only at v exactly when the cones meet only at v, i.e. when the origin is not in the convex
//    hull of A's edge vectors and the negated edge vectors of B. By Caratheodory that hull holds
//    the origin exactly when four of the six vectors, spanning space, have a linear dependency
//    with coefficients of one sign; the coefficients are 3x3 determinants of edge vectors at v,
//    which are orientations of four mesh points (a face plane through v separating the two
//    cones is tried first).
//  * an edge (p, q): around the edge each tet is a wedge, an angular sector smaller than a
//    half turn; the tets meet only along the edge exactly when neither sector holds a boundary
//    ray of the other (orientations of p, q and two more points).
#include "geom/intersections.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <queue>

#include "core/conformal_validator.h"
#include "core/text.h"
#include "geom/float_box.h"
#include "geom/orientation.h"

namespace cautery {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = Kernel::Point_3;

//! The box of one tet, for CGAL's box intersection (its Box_traits_d concept): floats rounded
//! outwards, with what judging a pair needs of the tet: its corners and its orientation (the
//! pairs come in box order, and looking them up elsewhere would miss the cache on nearly every
//! pair). The judged tets are stored in the order of a Morton curve through their box centres,
//! their corners renumbered into a copy of the points in first-use order along that curve, so
//! that the points of a pair are near each other in memory too. 44 bytes, no sign: the corners are
//! stored in a positive order.
struct TetBox : FloatBox3 {
    //! The corners as indices of the copy, in file order, but for the first two swapped when
    //! that order is negatively oriented: (v[0], .., v[3]) is always positively oriented.
    std::array<std::uint32_t, 4> v;
    std::uint32_t place;  //!< the box's place on the curve

    [[nodiscard]] std::size_t id() const { return place; }
};

//! The bits of x (below 2^21) spread to every third bit.
std::uint64_t spread3(std::uint64_t x) {
    x &= 0x1fffff;
    x = (x | x << 32) & 0x1f00000000ffffULL;
    x = (x | x << 16) & 0x1f0000ff0000ffULL;
    x = (x | x << 8) & 0x100f00f00f00f00fULL;
    x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
    x = (x | x << 2) & 0x1249249249249249ULL;
    return x;
}

//! Whether (v[i[0]], .., v[i[3]]) is an odd permutation of (v[0], .., v[3]).
constexpr bool odd(const std::array<std::size_t, 4>& i) {
    int inversions = 0;
    for (std::size_t a = 0; a < 4; ++a)
        for (std::size_t b = a + 1; b < 4; ++b) inversions += i[a] > i[b] ? 1 : 0;
    return inversions % 2 == 1;
}

class Judge {
   public:
    explicit Judge(const std::vector<Point3>& points) : pts_(points) {}

    int orient(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) const {
        return FacePlane(pts_[a], pts_[b], pts_[c]).side(pts_[d]);
    }

    //! Sharing no vertex: do the closed tets meet at all?
    bool meet(const TetBox& x, const TetBox& y) const {
        if (apart_along_the_centroids(x, y)) return false;
        if (apart_by_a_face(x, y) || apart_by_a_face(y, x)) return false;
        const Kernel::Tetrahedron_3 tx(p(x.v[0]), p(x.v[1]), p(x.v[2]), p(x.v[3]));
        const Kernel::Tetrahedron_3 ty(p(y.v[0]), p(y.v[1]), p(y.v[2]), p(y.v[3]));
        return CGAL::do_intersect(tx, ty);
    }

    //! Sharing only v, the shortcut taken first: a face plane through v of one tet with the
    //! other's three other corners strictly beyond it, every sign proven by the floating-point
    //! filter alone. true: apart beyond v; false: not proven (meet_beyond_vertex decides).
    //! Cheap (edge vectors at v, up to six cross products and eighteen dot products, no exact
    //! arithmetic, no memo) and enough for nearly every pair of a sound mesh sharing a vertex.
    bool apart_at_vertex_filtered(std::uint32_t v, const std::array<std::uint32_t, 3>& a,
                                  const std::array<std::uint32_t, 3>& b, int sign_a,
                                  int sign_b) const {
        const Point3& o = pts_[v];
        const std::array<Point3, 3> ea = {pts_[a[0]] - o, pts_[a[1]] - o, pts_[a[2]] - o};
        const std::array<Point3, 3> eb = {pts_[b[0]] - o, pts_[b[1]] - o, pts_[b[2]] - o};
        if (apart_by_the_mean_directions(ea, eb)) return true;
        // det[own[k+1], own[k+2], own[k]] is the cone's orientation (a cyclic order): the other
        // cone is beyond that plane when each of its edge vectors has the opposite sign.
        auto beyond_a_face = [](const std::array<Point3, 3>& own, int sign,
                                const std::array<Point3, 3>& other) {
            for (std::size_t k = 0; k < 3; ++k) {
                const FilteredPlane plane(own[(k + 1) % 3], own[(k + 2) % 3]);
                if (plane.certain_side(other[0]) == -sign &&
                    plane.certain_side(other[1]) == -sign && plane.certain_side(other[2]) == -sign)
                    return true;
            }
            return false;
        };
        return beyond_a_face(ea, sign_a, eb) || beyond_a_face(eb, sign_b, ea);
    }

    //! Sharing no vertex, the shortcut taken first: whether along n = (y's centroid) - (x's),
    //! times 4, every corner of x is strictly below every corner of y, proven in floating
    //! point. As below, n is any vector; each dot product with a corner (taken from x's first
    //! corner o) is within 4 eps sum |n_k| |e_k| of the exact one, plus an absolute 1e-300 for
    //! products that underflow. Cheaper than the face planes that would follow.
    bool apart_along_the_centroids(const TetBox& x, const TetBox& y) const {
        const Point3& o = pts_[x.v[0]];
        std::array<Point3, 4> ex, ey;
        for (std::size_t i = 0; i < 4; ++i) {
            ex[i] = pts_[x.v[i]] - o;
            ey[i] = pts_[y.v[i]] - o;
        }
        const Point3 n = (ey[0] + ey[1] + ey[2] + ey[3]) - (ex[0] + ex[1] + ex[2] + ex[3]);
        auto along = [&](const Point3& e, double& error) {
            error = 1e-15 * (std::fabs(n.x * e.x) + std::fabs(n.y * e.y) + std::fabs(n.z * e.z)) +
                    1e-300;
            return n.x * e.x + n.y * e.y + n.z * e.z;
        };
        double top = -INFINITY, bottom = INFINITY;
        for (std::size_t i = 0; i < 4; ++i) {
            double error = 0;
            const double dx = along(ex[i], error);
            top = std::max(top, dx + error);
            const double dy = along(ey[i], error);
            bottom = std::min(bottom, dy - error);
        }
        return top < bottom;  // false for NaN too
    }

    //! Sharing only v, with the edge vectors ea of one tet and eb of the other at v: whether
    //! the plane through v normal to n = (the mean direction of ea) - (that of eb) has every ea
    //! strictly on its positive side and every eb strictly on its negative side, each sign
    //! proven in floating point. n is any vector (a plane through v separates the cones however
    //! it was chosen); only the six dot products with it must be right: each computed value
    //! is within 4 eps sum |n_k| |e_k| of the exact one for the exact differences (the rounding
    //! of e = p - v and of the dot product; 1e-15 covers it, and sums below 1e-250, where
    //! products could underflow, prove nothing). Cheaper than any face plane (no cross product).
    static bool apart_by_the_mean_directions(const std::array<Point3, 3>& ea,
                                             const std::array<Point3, 3>& eb) {
        auto mean = [](const std::array<Point3, 3>& e) {
            const Point3 sum = e[0] + e[1] + e[2];
            const double norm = std::fabs(sum.x) + std::fabs(sum.y) + std::fabs(sum.z);
            return (1.0 / norm) * sum;
        };
        const Point3 n = mean(ea) - mean(eb);
        auto proven = [&](const Point3& e, double side) {
            const double d = side * (n.x * e.x + n.y * e.y + n.z * e.z);
            const double sum = std::fabs(n.x * e.x) + std::fabs(n.y * e.y) + std::fabs(n.z * e.z);
            return sum > 1e-250 && d > 1e-15 * sum;  // false for NaN too
        };
        return proven(ea[0], 1) && proven(ea[1], 1) && proven(ea[2], 1) && proven(eb[0], -1) &&
               proven(eb[1], -1) && proven(eb[2], -1);
    }

    //! Sharing only v: x's other vertices a, y's other vertices b. Do they meet beyond v?
    //! Every predicate is an orientation of v and three of the six others: the twenty of them
    //! are computed once each, when first needed.
    //! sign_a, sign_b: the orientations of (v, a[0], a[1], a[2]) and (v, b[0], b[1], b[2]).
    bool meet_beyond_vertex(std::uint32_t v, const std::array<std::uint32_t, 3>& a,
                            const std::array<std::uint32_t, 3>& b, int sign_a, int sign_b) const {
        const std::array<std::uint32_t, 6> pt = {a[0], a[1], a[2], b[0], b[1], b[2]};
        std::array<signed char, 64> memo;  // by the bit set {i, j, k}; 2: not computed yet
        memo.fill(2);
        memo[0b000111] = static_cast<signed char>(sign_a);
        memo[0b111000] = static_cast<signed char>(sign_b);
        // orient(v, pt[i], pt[j], pt[k]) for i < j < k.
        auto sorted_orient = [&](std::size_t i, std::size_t j, std::size_t k) -> int {
            signed char& m = memo[(1u << i) | (1u << j) | (1u << k)];
            if (m == 2) m = static_cast<signed char>(orient(v, pt[i], pt[j], pt[k]));
            return m;
        };
        // orient(v, pt[i], pt[j], pt[k]) for any distinct i, j, k.
        auto o = [&](std::size_t i, std::size_t j, std::size_t k) {
            const bool flip = ((i > j) + (j > k) + (i > k)) % 2 == 1;  // odd inversions
            const std::size_t lo = std::min({i, j, k}), hi = std::max({i, j, k});
            const int s = sorted_orient(lo, i + j + k - lo - hi, hi);
            return flip ? -s : s;
        };
        // A plane through v and an edge of one cone with the other cone strictly beyond it.
        // (Its side of the cone's own third vertex is the cone's orientation: a cyclic order.)
        // One FacePlane per plane answers its three questions (kept in memo for later).
        for (std::size_t side = 0; side < 2; ++side) {
            const std::size_t own = 3 * side, other = 3 - own;
            for (std::size_t k = 0; k < 3; ++k) {
                const std::size_t i = own + (k + 1) % 3, j = own + (k + 2) % 3;
                const int inside = o(i, j, own + k);
                const FacePlane plane(pts_[v], pts_[pt[i]], pts_[pt[j]]);
                auto beyond = [&](std::size_t m) {
                    signed char& slot = memo[(1u << i) | (1u << j) | (1u << m)];
                    const bool flip = ((i > j) + (j > m) + (i > m)) % 2 == 1;
                    if (slot == 2) {
                        const int got = plane.side(pts_[pt[m]]);
                        slot = static_cast<signed char>(flip ? -got : got);
                        return got == -inside;
                    }
                    return (flip ? -slot : slot) == -inside;
                };
                if (beyond(other) && beyond(other + 1) && beyond(other + 2)) return false;
            }
        }
        // The origin in the convex hull of w[0..2] = a_m - v and w[3..5] = -(b_m - v): four of
        // them (Caratheodory) with a linear dependency sum_m (-1)^m det(the other three) w_m = 0
        // whose coefficients, not all zero, share one sign. det(w_i, w_j, w_k) is the
        // orientation of v, pt[i], pt[j], pt[k], negated once for each of b's among them.
        auto det = [&](std::size_t i, std::size_t j, std::size_t k) {
            const int s = sorted_orient(i, j, k);
            return ((i >= 3) + (j >= 3) + (k >= 3)) % 2 ? -s : s;
        };
        for (std::size_t i = 0; i < 6; ++i)
            for (std::size_t j = i + 1; j < 6; ++j)
                for (std::size_t k = j + 1; k < 6; ++k)
                    for (std::size_t l = k + 1; l < 6; ++l) {
                        const std::array<int, 4> mu = {-det(j, k, l), det(i, k, l), -det(i, j, l),
                                                       det(i, j, k)};
                        const bool any = mu[0] || mu[1] || mu[2] || mu[3];
                        const bool non_negative =
                            mu[0] >= 0 && mu[1] >= 0 && mu[2] >= 0 && mu[3] >= 0;
                        const bool non_positive =
                            mu[0] <= 0 && mu[1] <= 0 && mu[2] <= 0 && mu[3] <= 0;
                        if (any && (non_negative || non_positive)) return true;
                    }
        return false;
    }

    //! Sharing only the edge (p, q): x's other vertices a, y's other vertices b. Around the
    //! edge each tet is a sector smaller than a half turn; they overlap exactly when one holds a
    //! boundary ray of the other. Six orientations of p, q and two more points decide it.
    bool meet_beyond_edge(std::uint32_t pp, std::uint32_t q, const std::array<std::uint32_t, 2>& a,
                          const std::array<std::uint32_t, 2>& b) const {
        // Every sign is orient(p, q, s, t) = det[q - p, s - p, t - p]: the floating-point filter's
        // when it proves it, else the exact predicate's.
        const Point3& o = pts_[pp];
        const Point3 u = pts_[q] - o;
        const std::array<Point3, 2> ea = {pts_[a[0]] - o, pts_[a[1]] - o};
        const std::array<Point3, 2> eb = {pts_[b[0]] - o, pts_[b[1]] - o};
        const FilteredPlane pqa0(u, ea[0]), pqa1(u, ea[1]), pqb0(u, eb[0]);
        auto sign = [&](const FilteredPlane& plane, std::uint32_t s, std::uint32_t t,
                        const Point3& et) {
            const int got = plane.certain_side(et);
            return got != 0 ? got : orient(pp, q, s, t);
        };
        const int turn_a = sign(pqa0, a[0], a[1], ea[1]);
        const int turn_b = sign(pqb0, b[0], b[1], eb[1]);
        // ab[i][j] = orient(p, q, a_i, b_j)
        const std::array<std::array<int, 2>, 2> ab = {
            {{sign(pqa0, a[0], b[0], eb[0]), sign(pqa0, a[0], b[1], eb[1])},
             {sign(pqa1, a[1], b[0], eb[0]), sign(pqa1, a[1], b[1], eb[1])}}};
        // The ray to a_i in b's closed sector: orient(p, q, b0, a_i) and orient(p, q, a_i, b1)
        // both of turn_b's sign (or zero); b_j in a's: orient(p, q, a0, b_j), orient(p, q, b_j,
        // a1) of turn_a's.
        for (std::size_t i = 0; i < 2; ++i)
            if (-ab[i][0] * turn_b >= 0 && ab[i][1] * turn_b >= 0) return true;
        for (std::size_t j = 0; j < 2; ++j)
            if (ab[0][j] * turn_a >= 0 && -ab[1][j] * turn_a >= 0) return true;
        return false;
    }

   private:
    P3 p(std::uint32_t v) const {
        const Point3& x = pts_[v];
        return {x.x, x.y, x.z};
    }

    //! Some face plane of x has all of y strictly on the side away from x.
    bool apart_by_a_face(const TetBox& x, const TetBox& y) const {
        // Each face and the corner opposite; inside: the sign of that order (x's own is positive).
        static constexpr std::array<std::array<std::size_t, 4>, 4> kFaces = {
            {{1, 2, 3, 0}, {0, 2, 3, 1}, {0, 1, 3, 2}, {0, 1, 2, 3}}};
        for (const auto& f : kFaces) {
            const int inside = odd(f) ? -1 : 1;  // x is positive
            const Point3& o = pts_[x.v[f[0]]];
            const FilteredPlane plane(pts_[x.v[f[1]]] - o, pts_[x.v[f[2]]] - o);
            bool apart = true;
            for (std::size_t i = 0; i < 4 && apart; ++i) {
                int side = plane.certain_side(pts_[y.v[i]] - o);
                if (side == 0) side = orient(x.v[f[0]], x.v[f[1]], x.v[f[2]], y.v[i]);
                apart = side == -inside;
            }
            if (apart) return true;
        }
        return false;
    }

    const std::vector<Point3>& pts_;
};

}  // namespace

void IntersectionReport::append_to(ConformalReport& report) const {
    for (const auto& p : pairs) report.problems.push_back({{p.a, p.b}, p.why});
    if (found > pairs.size())
        report.problems.push_back(
            {{}, cat(found - pairs.size(), " more intersecting pairs of tets")});
}

IntersectionReport find_intersections(const MeshData& data, std::size_t max_pairs) {
    IntersectionReport report;
    // The judged tets (well-formed, finite, not flat) with their orientations and boxes.
    struct Judged {
        std::uint32_t tet;
        int sign;
        std::array<float, 3> lo, hi;
    };
    std::vector<Judged> judged;
    {
        const Judge on_mesh(data.points);
        for (std::size_t t = 0; t < data.tets.size(); ++t) {
            if (!is_well_formed(data, t)) continue;
            const auto& tet = data.tets[t];
            if (!std::all_of(tet.begin(), tet.end(),
                             [&](std::uint32_t v) { return is_finite(data.points[v]); }))
                continue;
            const int sign = on_mesh.orient(tet[0], tet[1], tet[2], tet[3]);
            if (sign == 0) continue;  // flat
            Judged j{static_cast<std::uint32_t>(t), sign, {}, {}};
            for (std::size_t d = 0; d < 3; ++d) {
                auto coord = [&](std::uint32_t v) {
                    const Point3& x = data.points[v];
                    return d == 0 ? x.x : d == 1 ? x.y : x.z;
                };
                double lo = coord(tet[0]), hi = lo;
                for (std::size_t i = 1; i < 4; ++i) {
                    lo = std::min(lo, coord(tet[i]));
                    hi = std::max(hi, coord(tet[i]));
                }
                j.lo[d] = float_below(lo);
                j.hi[d] = float_above(hi);
            }
            judged.push_back(j);
        }
    }
    // Their order along a Morton curve through the box centres (ties by tet id), on a grid of
    // 2^21 cells a side over the boxes' span: only the memory order, never the answer.
    std::vector<std::pair<std::uint64_t, std::uint32_t>> order(judged.size());
    {
        std::array<double, 3> lo{}, scale{};
        for (std::size_t d = 0; d < 3; ++d) {
            double a = INFINITY, b = -INFINITY;
            for (const Judged& j : judged) {
                a = std::min(a, static_cast<double>(j.lo[d]));
                b = std::max(b, static_cast<double>(j.hi[d]));
            }
            lo[d] = a;
            const double span = b - a;
            // A span that is not finite and positive (one tet, or huge coordinates) gives scale 0.
            scale[d] = span > 0 && std::isfinite(span) ? 2097151.0 / span : 0.0;
        }
        for (std::size_t i = 0; i < judged.size(); ++i) {
            std::uint64_t key = 0;
            for (std::size_t d = 0; d < 3; ++d) {
                const double centre = 0.5 * (static_cast<double>(judged[i].lo[d]) +
                                             static_cast<double>(judged[i].hi[d]));
                const double cell = std::clamp((centre - lo[d]) * scale[d], 0.0, 2097151.0);
                key |= spread3(static_cast<std::uint64_t>(cell)) << d;
            }
            order[i] = {key, static_cast<std::uint32_t>(i)};
        }
        std::sort(order.begin(), order.end());
    }
    // The boxes in that order, the corners renumbered in first-use order; their tets' ids.
    std::vector<TetBox> boxes(judged.size());
    std::vector<std::uint32_t> tet_of(judged.size());
    std::vector<Point3> points;
    {
        constexpr std::uint32_t kUnused = 0xffffffffu;
        std::vector<std::uint32_t> local(data.points.size(), kUnused);
        for (std::size_t k = 0; k < order.size(); ++k) {
            const Judged& j = judged[order[k].second];
            TetBox& box = boxes[k];
            box.lo = j.lo;
            box.hi = j.hi;
            for (std::size_t c = 0; c < 4; ++c) {
                const std::uint32_t v = data.tets[j.tet][c];
                if (local[v] == kUnused) {
                    local[v] = static_cast<std::uint32_t>(points.size());
                    points.push_back(data.points[v]);
                }
                box.v[c] = local[v];
            }
            if (j.sign < 0) std::swap(box.v[0], box.v[1]);
            box.place = static_cast<std::uint32_t>(k);
            tet_of[k] = j.tet;
        }
    }
    judged = {};
    order = {};
    const Judge judge(points);

    using Pair = std::pair<std::uint32_t, std::uint32_t>;
    std::priority_queue<Pair> kept;  // the smallest pairs, largest on top
    auto on_pair = [&](const TetBox& bx, const TetBox& by) {
        ++report.candidates;
        const auto& x = bx.v;
        const auto& y = by.v;
        // The shared corners, and the others of each (in file order).
        std::array<std::uint32_t, 4> common{}, a{}, b{};
        std::size_t n = 0, na = 0, nb = 0;
        std::size_t at_x = 0;  // where x holds the first shared corner
        for (std::size_t i = 0; i < 4; ++i) {
            const std::uint32_t u = x[i];
            if (u == y[0] || u == y[1] || u == y[2] || u == y[3]) {
                if (n == 0) at_x = i;
                common[n++] = u;
            } else {
                a[na++] = u;
            }
        }
        if (n >= 3) return;  // a shared face (check_geometry's) or a duplicate (core's)
        bool meet = false;
        if (n == 0) {
            meet = judge.meet(bx, by);
        } else {
            std::size_t at_y = 0;
            for (std::size_t i = 0; i < 4; ++i) {
                const std::uint32_t u = y[i];
                if (u == common[0])
                    at_y = i;
                else if (n < 2 || u != common[1])
                    b[nb++] = u;
            }
            if (n == 1) {
                // Moving the shared corner from position k to the front takes k swaps.
                const int sign_a = at_x % 2 ? -1 : 1;
                const int sign_b = at_y % 2 ? -1 : 1;
                const std::array<std::uint32_t, 3> oa = {a[0], a[1], a[2]};
                const std::array<std::uint32_t, 3> ob = {b[0], b[1], b[2]};
                meet = !judge.apart_at_vertex_filtered(common[0], oa, ob, sign_a, sign_b) &&
                       judge.meet_beyond_vertex(common[0], oa, ob, sign_a, sign_b);
            } else {
                meet = judge.meet_beyond_edge(common[0], common[1], {a[0], a[1]}, {b[0], b[1]});
            }
        }
        if (!meet) return;
        ++report.found;
        const std::uint32_t tx = tet_of[bx.id()], ty = tet_of[by.id()];
        const Pair key{std::min(tx, ty), std::max(tx, ty)};
        if (kept.size() < max_pairs) {
            kept.push(key);
        } else if (max_pairs > 0 && key < kept.top()) {
            kept.pop();
            kept.push(key);
        }
    };
    // Below `cutoff` boxes CGAL compares all pairs instead of splitting further. Tets in a mesh
    // are small and even: a cutoff of 1000 took a third less time than the default 10 at 1M tets.
    constexpr std::ptrdiff_t kCutoff = 1000;
    CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), on_pair, kCutoff);

    std::vector<Pair> pairs;
    while (!kept.empty()) {
        pairs.push_back(kept.top());
        kept.pop();
    }
    std::reverse(pairs.begin(), pairs.end());
    for (const auto& [a, b] : pairs) {
        const auto& x = data.tets[a];
        const auto& y = data.tets[b];
        std::vector<std::uint32_t> common;
        for (auto u : x)
            if (std::find(y.begin(), y.end(), u) != y.end()) common.push_back(u);
        std::string why;
        if (common.empty())
            why = "intersect, sharing no vertex";
        else if (common.size() == 1)
            why = cat("overlap beyond their one shared vertex ", common[0]);
        else
            why = cat("overlap beyond their shared edge (", std::min(common[0], common[1]), ",",
                      std::max(common[0], common[1]), ")");
        report.pairs.push_back({a, b, static_cast<int>(common.size()), why});
    }
    return report;
}

}  // namespace cautery
