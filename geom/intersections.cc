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
#include "geom/orientation.h"

namespace cautery {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = Kernel::Point_3;

//! The box of one tet, for CGAL's box intersection (its Box_traits_d concept), with what judging
//! a pair needs of the tet: its corners and its orientation (the pairs come in box order, and
//! looking them up in the mesh's tet array would miss the cache on nearly every pair).
struct TetBox {
    using NT = float;
    using ID = std::size_t;
    std::array<float, 3> lo, hi;
    std::array<std::uint32_t, 4> v;  //!< the corners, in file order
    std::uint32_t tet;
    int sign;  //!< orientation of v[0..3]: +1 or -1 (flat tets have no box)
    static int dimension() { return 3; }
    [[nodiscard]] float min_coord(int d) const { return lo[static_cast<std::size_t>(d)]; }
    [[nodiscard]] float max_coord(int d) const { return hi[static_cast<std::size_t>(d)]; }
    [[nodiscard]] std::size_t id() const { return tet; }
};

//! The largest float <= x and the smallest float >= x.
float down(double x) {
    const auto f = static_cast<float>(x);
    return static_cast<double>(f) > x ? std::nextafter(f, -INFINITY) : f;
}
float up(double x) {
    const auto f = static_cast<float>(x);
    return static_cast<double>(f) < x ? std::nextafter(f, INFINITY) : f;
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
    explicit Judge(const MeshData& data) : pts_(data.points) {}

    int orient(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) const {
        return FacePlane(pts_[a], pts_[b], pts_[c]).side(pts_[d]);
    }

    //! Sharing no vertex: do the closed tets meet at all?
    bool meet(const TetBox& x, const TetBox& y) const {
        if (apart_by_a_face(x, y) || apart_by_a_face(y, x)) return false;
        const Kernel::Tetrahedron_3 tx(p(x.v[0]), p(x.v[1]), p(x.v[2]), p(x.v[3]));
        const Kernel::Tetrahedron_3 ty(p(y.v[0]), p(y.v[1]), p(y.v[2]), p(y.v[3]));
        return CGAL::do_intersect(tx, ty);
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
        const FacePlane pqa0(pts_[pp], pts_[q], pts_[a[0]]);
        const FacePlane pqa1(pts_[pp], pts_[q], pts_[a[1]]);
        const int turn_a = pqa0.side(pts_[a[1]]);
        const int turn_b = orient(pp, q, b[0], b[1]);
        // ab[i][j] = orient(p, q, a_i, b_j)
        const std::array<std::array<int, 2>, 2> ab = {
            {{pqa0.side(pts_[b[0]]), pqa0.side(pts_[b[1]])},
             {pqa1.side(pts_[b[0]]), pqa1.side(pts_[b[1]])}}};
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
        // Each face and the corner opposite; inside: the sign of that order, from x's own.
        static constexpr std::array<std::array<std::size_t, 4>, 4> kFaces = {
            {{1, 2, 3, 0}, {0, 2, 3, 1}, {0, 1, 3, 2}, {0, 1, 2, 3}}};
        for (const auto& f : kFaces) {
            const int inside = odd(f) ? -x.sign : x.sign;
            const FacePlane plane(pts_[x.v[f[0]]], pts_[x.v[f[1]]], pts_[x.v[f[2]]]);
            bool apart = true;
            for (std::size_t i = 0; i < 4 && apart; ++i)
                apart = plane.side(pts_[y.v[i]]) == -inside;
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
    const Judge judge(data);
    std::vector<TetBox> boxes;
    for (std::size_t t = 0; t < data.tets.size(); ++t) {
        if (!is_well_formed(data, t)) continue;
        const auto& tet = data.tets[t];
        if (!std::all_of(tet.begin(), tet.end(),
                         [&](std::uint32_t v) { return is_finite(data.points[v]); }))
            continue;
        const int sign = judge.orient(tet[0], tet[1], tet[2], tet[3]);
        if (sign == 0) continue;  // flat
        TetBox b{};
        b.tet = static_cast<std::uint32_t>(t);
        b.v = tet;
        b.sign = sign;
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
            b.lo[d] = down(lo);
            b.hi[d] = up(hi);
        }
        boxes.push_back(b);
    }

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
                const int sign_a = at_x % 2 ? -bx.sign : bx.sign;
                const int sign_b = at_y % 2 ? -by.sign : by.sign;
                meet = judge.meet_beyond_vertex(common[0], {a[0], a[1], a[2]}, {b[0], b[1], b[2]},
                                                sign_a, sign_b);
            } else {
                meet = judge.meet_beyond_edge(common[0], common[1], {a[0], a[1]}, {b[0], b[1]});
            }
        }
        if (!meet) return;
        ++report.found;
        const Pair key{std::min(bx.tet, by.tet), std::max(bx.tet, by.tet)};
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
