// prove_embedding(): the boundary triangles, their pairwise test (CGAL's box intersection, exact
// predicates), the components' enclosed volumes and the rays between components. See the header
// for why these suffice.
#include "geom/embedding.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <utility>

#include "core/text.h"
#include "geom/float_box.h"
#include "geom/orientation.h"

namespace cautery {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = Kernel::Point_3;

//! A boundary triangle, oriented away from its tet: orientation_sign(v[0], v[1], v[2], x) > 0
//! for x on the outer side. Its box is in floats rounded outwards, for CGAL's box intersection.
struct Triangle : FloatBox3 {
    std::array<std::uint32_t, 3> v;
    std::uint32_t index;
    [[nodiscard]] std::size_t id() const { return index; }
};

class Judge {
   public:
    explicit Judge(const std::vector<Point3>& points) : pts_(points) {}

    [[nodiscard]] P3 p(std::uint32_t v) const { return {pts_[v].x, pts_[v].y, pts_[v].z}; }
    [[nodiscard]] int orient(std::uint32_t a, std::uint32_t b, std::uint32_t c,
                             std::uint32_t d) const {
        return orientation_sign(pts_[a], pts_[b], pts_[c], pts_[d]);
    }

    //! Whether the two closed triangles meet outside the vertices they share.
    [[nodiscard]] bool meet(const std::array<std::uint32_t, 3>& xv,
                            const std::array<std::uint32_t, 3>& yv) const {
        std::array<std::uint32_t, 3> shared{}, ox{}, oy{};
        std::size_t n = 0, nx = 0, ny = 0;
        for (const std::uint32_t u : xv) {
            if (std::find(yv.begin(), yv.end(), u) != yv.end())
                shared[n++] = u;
            else
                ox[nx++] = u;
        }
        for (const std::uint32_t u : yv)
            if (std::find(xv.begin(), xv.end(), u) == xv.end()) oy[ny++] = u;
        if (n == 3) return true;  // one face twice on the boundary: never in a sound mesh
        if (apart_filtered(n, shared, ox, oy)) return false;
        if (n == 2) {
            // Planes through the shared edge meet only along it, unless they are one plane:
            // then the third corners must lie on opposite sides of the edge.
            const std::uint32_t a = shared[0], b = shared[1], c = ox[0], d = oy[0];
            if (orient(a, b, c, d) != 0) return false;
            return CGAL::coplanar_orientation(p(a), p(b), p(c), p(d)) != CGAL::NEGATIVE;
        }
        if (n == 1) {
            const std::uint32_t a = shared[0];
            // Their intersection is convex and holds a: if it holds more, one of its ends is on
            // an edge of one triangle opposite a, or the intersection runs along an edge at a.
            if (CGAL::do_intersect(Kernel::Segment_3(p(ox[0]), p(ox[1])),
                                   Kernel::Triangle_3(p(a), p(oy[0]), p(oy[1]))))
                return true;
            if (CGAL::do_intersect(Kernel::Segment_3(p(oy[0]), p(oy[1])),
                                   Kernel::Triangle_3(p(a), p(ox[0]), p(ox[1]))))
                return true;
            return edge_in_corner(a, ox[0], oy) || edge_in_corner(a, ox[1], oy) ||
                   edge_in_corner(a, oy[0], ox) || edge_in_corner(a, oy[1], ox);
        }
        return CGAL::do_intersect(Kernel::Triangle_3(p(xv[0]), p(xv[1]), p(xv[2])),
                                  Kernel::Triangle_3(p(yv[0]), p(yv[1]), p(yv[2])));
    }

   private:
    //! The shortcuts, in floating point with error bounds: true only when they prove the two
    //! triangles apart beyond what they share (a plane through the shared vertices with each
    //! triangle's other corners strictly on its own side); false when not proven. Most pairs of
    //! a sound surface, flat parts included, where the exact tests would meet zero signs.
    [[nodiscard]] bool apart_filtered(std::size_t n, const std::array<std::uint32_t, 3>& shared,
                                      const std::array<std::uint32_t, 3>& ox,
                                      const std::array<std::uint32_t, 3>& oy) const {
        if (n == 2) {
            // The plane through the shared edge along the triangles' mean normal.
            const Point3& a = pts_[shared[0]];
            const Point3 u = pts_[shared[1]] - a, c = pts_[ox[0]] - a, d = pts_[oy[0]] - a;
            const Point3 w = unit1(cross(u, c)) + unit1(cross(d, u));
            const FilteredPlane plane(u, w);
            const int sc = plane.certain_side(c), sd = plane.certain_side(d);
            return sc != 0 && sd == -sc;
        }
        // Along n, the difference of the corners' mean directions from the shared vertex (or
        // the centroids' difference when none is shared), every corner of x strictly above
        // every corner of y. Each dot product of a rounded difference is within 1e-15 of the
        // sum of its terms' magnitudes of the exact one.
        const Point3& o = n == 1 ? pts_[shared[0]] : pts_[ox[0]];
        const std::size_t k = 3 - n;
        std::array<Point3, 3> ex{}, ey{};
        Point3 mx{0, 0, 0}, my{0, 0, 0};
        for (std::size_t i = 0; i < k; ++i) {
            ex[i] = pts_[ox[i]] - o;
            ey[i] = pts_[oy[i]] - o;
            mx = mx + (n == 1 ? unit1(ex[i]) : ex[i]);
            my = my + (n == 1 ? unit1(ey[i]) : ey[i]);
        }
        const Point3 dir = mx - my;
        double low_x = INFINITY, high_y = -INFINITY;
        for (std::size_t i = 0; i < k; ++i) {
            for (const auto& [e, is_x] : {std::pair{ex[i], true}, std::pair{ey[i], false}}) {
                const double dot = dir.x * e.x + dir.y * e.y + dir.z * e.z;
                const double error = 1e-15 * (std::fabs(dir.x * e.x) + std::fabs(dir.y * e.y) +
                                              std::fabs(dir.z * e.z)) +
                                     1e-300;
                if (is_x)
                    low_x = std::min(low_x, dot - error);
                else
                    high_y = std::max(high_y, dot + error);
            }
        }
        // Sharing a vertex, o itself is on the plane: both sides must be strict.
        if (n == 1) return low_x > 0 && high_y < 0;
        return low_x > high_y;  // false for NaN too
    }

    static Point3 cross(const Point3& u, const Point3& v) {
        return {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
    }
    //! v divided by its 1-norm (any vector is fine here: only the signs are proven).
    static Point3 unit1(const Point3& v) {
        const double norm = std::fabs(v.x) + std::fabs(v.y) + std::fabs(v.z);
        return norm > 0 ? (1.0 / norm) * v : v;
    }

    //! Whether the edge (a, b) runs into the triangle (a, d, e) beyond a: b in its plane, in the
    //! closed corner at a between the rays towards d and towards e.
    [[nodiscard]] bool edge_in_corner(std::uint32_t a, std::uint32_t b,
                                      const std::array<std::uint32_t, 3>& de) const {
        const std::uint32_t d = de[0], e = de[1];
        if (orient(a, d, e, b) != 0) return false;
        return CGAL::coplanar_orientation(p(a), p(d), p(e), p(b)) != CGAL::NEGATIVE &&
               CGAL::coplanar_orientation(p(a), p(e), p(d), p(b)) != CGAL::NEGATIVE;
    }

    const std::vector<Point3>& pts_;
};

//! One connected piece of the boundary surface.
struct Component {
    std::vector<std::uint32_t> triangles;  //!< indices into the triangle list
    std::array<double, 3> lo{}, hi{};      //!< the exact box of its vertices
    int volume_sign = 0;                   //!< of the volume it encloses, 0 when not proven
};

//! The sign of the volume enclosed by the triangles (oriented outwards), when the floating-point
//! sum proves it: sum of det[a - o, b - o, c - o] / 6, o a vertex of the piece, against an error
//! bound of (n + 16) eps times the sum of the determinants' permanents. 0 when not proven.
int enclosed_volume_sign(const std::vector<Point3>& pts, const std::vector<Triangle>& tris,
                         const std::vector<std::uint32_t>& piece) {
    const Point3 o = pts[tris[piece.front()].v[0]];
    double sum = 0, permanents = 0;
    for (const std::uint32_t t : piece) {
        const Point3 a = pts[tris[t].v[0]] - o, b = pts[tris[t].v[1]] - o,
                     c = pts[tris[t].v[2]] - o;
        sum += a.x * (b.y * c.z - b.z * c.y) + a.y * (b.z * c.x - b.x * c.z) +
               a.z * (b.x * c.y - b.y * c.x);
        permanents += std::fabs(a.x) * (std::fabs(b.y * c.z) + std::fabs(b.z * c.y)) +
                      std::fabs(a.y) * (std::fabs(b.z * c.x) + std::fabs(b.x * c.z)) +
                      std::fabs(a.z) * (std::fabs(b.x * c.y) + std::fabs(b.y * c.x));
    }
    constexpr double kEps = std::numeric_limits<double>::epsilon();
    const double bound = (static_cast<double>(piece.size()) + 16) * kEps * permanents;
    if (!std::isfinite(sum) || !std::isfinite(bound) || !(bound > 1e-280)) return 0;
    if (sum > bound) return 1;
    if (sum < -bound) return -1;
    return 0;
}

//! The crossing of the segment from v to r (r beyond every triangle in x) with the
//! triangle t: +1 leaving its inner side, -1 entering it, 0 none; `degenerate` when the segment
//! touches t anywhere but in one point of its interior, crossing.
int crossing(const Judge& judge, const std::vector<Point3>& pts, const Triangle& t, const Point3& v,
             const Point3& r, bool& degenerate) {
    const Point3 &a = pts[t.v[0]], &b = pts[t.v[1]], &c = pts[t.v[2]];
    const int ov = orientation_sign(a, b, c, v), orr = orientation_sign(a, b, c, r);
    if (ov == 0 || orr == 0) {
        const P3 pv(v.x, v.y, v.z), pr(r.x, r.y, r.z);
        if (CGAL::do_intersect(
                Kernel::Segment_3(pv, pr),
                Kernel::Triangle_3(judge.p(t.v[0]), judge.p(t.v[1]), judge.p(t.v[2]))))
            degenerate = true;
        return 0;
    }
    if (ov == orr) return 0;
    // The line through v and r crosses the plane inside t when it passes every edge on the
    // same side; on an edge's line (a zero) with the others agreeing, it hits t's boundary.
    const std::array<int, 3> s = {orientation_sign(v, r, a, b), orientation_sign(v, r, b, c),
                                  orientation_sign(v, r, c, a)};
    const bool pos = std::any_of(s.begin(), s.end(), [](int x) { return x > 0; });
    const bool neg = std::any_of(s.begin(), s.end(), [](int x) { return x < 0; });
    if (pos && neg) return 0;
    if (std::any_of(s.begin(), s.end(), [](int x) { return x == 0; })) {
        degenerate = true;
        return 0;
    }
    return orr > 0 ? 1 : -1;
}

}  // namespace

bool triangles_meet(const std::vector<Point3>& points, const std::array<std::uint32_t, 3>& x,
                    const std::array<std::uint32_t, 3>& y) {
    return Judge(points).meet(x, y);
}

EmbeddingProof prove_embedding(const MeshData& data, const std::vector<TetFace>& faces) {
    EmbeddingProof proof;
    const std::vector<Point3>& pts = data.points;
    auto fail = [&](std::string why) {
        proof.proved = false;
        proof.why_not = std::move(why);
        return proof;
    };

    // The boundary triangles, oriented away from their tets.
    std::vector<Triangle> tris;
    bool three = false;
    for_each_face_group(faces, [&](const TetFace* first, const TetFace* last) {
        if (last - first > 2) three = true;
        if (last - first != 1) return;
        const TetFace& f = *first;
        Triangle t;
        t.v = f.v;
        const int side = orientation_sign(pts[t.v[0]], pts[t.v[1]], pts[t.v[2]], pts[f.opposite]);
        if (side == 0) {
            three = true;  // a flat tet: outside the precondition
            return;
        }
        if (side > 0) std::swap(t.v[1], t.v[2]);
        for (std::size_t d = 0; d < 3; ++d) {
            double lo = std::numeric_limits<double>::infinity(), hi = -lo;
            for (const std::uint32_t u : t.v) {
                const double x = d == 0 ? pts[u].x : d == 1 ? pts[u].y : pts[u].z;
                lo = std::min(lo, x);
                hi = std::max(hi, x);
            }
            t.lo[d] = float_below(lo);
            t.hi[d] = float_above(hi);
        }
        t.index = static_cast<std::uint32_t>(tris.size());
        tris.push_back(t);
    });
    proof.boundary_triangles = tris.size();
    if (three) return fail("a face of more than two tets, or a flat tet");
    if (tris.empty()) return fail("no boundary face");

    // Every pair of boundary triangles whose boxes touch meets only where they share vertices.
    const Judge judge(pts);
    {
        std::vector<Triangle> boxes = tris;  // CGAL reorders its boxes; tris keeps our order
        bool touch = false;
        auto on_pair = [&](const Triangle& x, const Triangle& y) {
            ++proof.triangle_pairs;
            if (!touch && judge.meet(x.v, y.v)) touch = true;
        };
        constexpr std::ptrdiff_t kCutoff = 1000;  // as find_intersections
        CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), on_pair, kCutoff);
        if (touch) return fail("two boundary triangles meet outside their shared vertices");
    }

    // The surface's own topology, checked here rather than taken from the manifold check: each
    // edge in exactly two triangles, once in each direction (closed, coherently oriented), and
    // the triangles at each vertex one cycle through those edges (no pinched vertex). Then its
    // pieces, joined through edges, are closed surfaces, as the argument needs.
    std::vector<std::array<std::uint32_t, 3>> across(tris.size());  // neighbour opposite v[k]
    {
        struct DirectedEdge {
            std::uint64_t key;  // (min, max) of the ends
            std::uint32_t tri;
            std::uint8_t slot;  // the triangle's corner opposite the edge
            bool forward;       // from the smaller end to the larger
        };
        std::vector<DirectedEdge> edges;
        edges.reserve(3 * tris.size());
        for (std::uint32_t i = 0; i < tris.size(); ++i)
            for (std::uint8_t k = 0; k < 3; ++k) {
                const std::uint32_t from = tris[i].v[(k + 1) % 3], to = tris[i].v[(k + 2) % 3];
                const std::uint64_t lo = std::min(from, to), hi = std::max(from, to);
                edges.push_back({lo << 32 | hi, i, k, from < to});
            }
        std::sort(edges.begin(), edges.end(), [](const DirectedEdge& x, const DirectedEdge& y) {
            return x.key < y.key || (x.key == y.key && x.tri < y.tri);
        });
        for (std::size_t e = 0; e < edges.size(); e += 2) {
            if (e + 1 >= edges.size() || edges[e + 1].key != edges[e].key ||
                (e + 2 < edges.size() && edges[e + 2].key == edges[e].key))
                return fail("a boundary edge not in exactly two boundary triangles");
            if (edges[e].forward == edges[e + 1].forward)
                return fail("two boundary triangles oriented alike across their edge");
            across[edges[e].tri][edges[e].slot] = edges[e + 1].tri;
            across[edges[e + 1].tri][edges[e + 1].slot] = edges[e].tri;
        }
    }
    {
        std::vector<std::uint32_t> degree(pts.size(), 0), first(pts.size(), 0);
        for (std::uint32_t i = 0; i < tris.size(); ++i)
            for (const std::uint32_t u : tris[i].v) {
                if (degree[u]++ == 0) first[u] = i;
            }
        for (std::uint32_t u = 0; u < pts.size(); ++u) {
            if (degree[u] == 0) continue;
            // Around u: from a triangle, across its edge from u to the next corner.
            std::uint32_t t = first[u], steps = 0;
            do {
                const auto& v = tris[t].v;
                const std::size_t j = v[0] == u ? 0 : v[1] == u ? 1 : 2;
                t = across[t][(j + 2) % 3];
                ++steps;
            } while (t != first[u] && steps <= degree[u]);
            if (steps != degree[u])
                return fail(cat("the boundary surface is pinched at vertex ", u));
        }
    }
    std::vector<Component> pieces;
    {
        constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
        std::vector<std::uint32_t> piece_of(tris.size(), kNone), stack;
        for (std::uint32_t seed = 0; seed < tris.size(); ++seed) {
            if (piece_of[seed] != kNone) continue;
            const auto k = static_cast<std::uint32_t>(pieces.size());
            Component c;
            const Point3& q = pts[tris[seed].v[0]];
            c.lo = c.hi = {q.x, q.y, q.z};
            piece_of[seed] = k;
            stack.push_back(seed);
            while (!stack.empty()) {
                const std::uint32_t i = stack.back();
                stack.pop_back();
                c.triangles.push_back(i);
                for (const std::uint32_t u : tris[i].v) {
                    const std::array<double, 3> x = {pts[u].x, pts[u].y, pts[u].z};
                    for (std::size_t d = 0; d < 3; ++d) {
                        c.lo[d] = std::min(c.lo[d], x[d]);
                        c.hi[d] = std::max(c.hi[d], x[d]);
                    }
                }
                for (const std::uint32_t n : across[i])
                    if (piece_of[n] == kNone) {
                        piece_of[n] = k;
                        stack.push_back(n);
                    }
            }
            pieces.push_back(std::move(c));
        }
    }
    proof.components = pieces.size();
    // Each piece's rays look at every other piece's box: quadratic in their number. Past a few
    // thousand pieces (a cloud of loose tets), the pair search is the quicker judge.
    constexpr std::size_t kMaxPieces = 2000;
    if (pieces.size() > kMaxPieces)
        return fail(cat("more than ", kMaxPieces, " boundary pieces (", pieces.size(), ")"));
    double max_x = -std::numeric_limits<double>::infinity();
    for (Component& c : pieces) {
        c.volume_sign = enclosed_volume_sign(pts, tris, c.triangles);
        if (c.volume_sign == 0)
            return fail("the sign of a boundary piece's enclosed volume is not proven");
        max_x = std::max(max_x, c.hi[0]);
    }
    const double far_x = max_x + std::max(1.0, std::fabs(max_x));
    if (!std::isfinite(far_x) || !(far_x > max_x)) return fail("coordinates too large");

    // Just outside each piece, the count of tets is 0: the other pieces' winding numbers at one
    // of its vertices, plus its own on its outer side (-1 for a cavity's boundary).
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        const Component& own = pieces[i];
        const int outer = own.volume_sign > 0 ? 0 : -1;
        bool settled = false;
        // A ray that grazes an edge proves nothing: try other vertices and other slopes (rays
        // along an axis would graze the edges of lattice meshes all the time).
        constexpr std::size_t kTries = 8;
        constexpr std::array<std::array<double, 2>, kTries> kSlopes = {
            {{0.31830988618, 0.57721566490},
             {-0.41421356237, 0.27182818284},
             {0.61803398875, -0.14142135624},
             {-0.22360679775, -0.69314718056},
             {0.12345678901, 0.98765432109},
             {-0.86602540378, 0.35355339059},
             {0.44721359550, -0.52359877560},
             {-0.05772156649, -0.31415926536}}};
        for (std::size_t attempt = 0; attempt < kTries && !settled; ++attempt) {
            const std::size_t at = attempt * own.triangles.size() / kTries;
            const Point3 v = pts[tris[own.triangles[at]].v[attempt % 3]];
            const double run = far_x - v.x;
            const Point3 r{far_x, v.y + kSlopes[attempt][0] * run, v.z + kSlopes[attempt][1] * run};
            if (!is_finite(r) || !(r.x > max_x)) continue;
            const std::array<double, 3> seg_lo = {v.x, std::min(v.y, r.y), std::min(v.z, r.z)};
            const std::array<double, 3> seg_hi = {r.x, std::max(v.y, r.y), std::max(v.z, r.z)};
            int winding = 0;
            bool degenerate = false;
            for (std::size_t j = 0; j < pieces.size() && !degenerate; ++j) {
                if (j == i) continue;
                const Component& other = pieces[j];
                // Outside a piece's box its winding number is 0.
                if (v.x < other.lo[0] || v.x > other.hi[0] || v.y < other.lo[1] ||
                    v.y > other.hi[1] || v.z < other.lo[2] || v.z > other.hi[2])
                    continue;
                for (const std::uint32_t t : other.triangles) {
                    const Triangle& tri = tris[t];
                    // Boxes apart (the segment's, and the triangle's, rounded outwards): no
                    // crossing.
                    bool apart = false;
                    for (std::size_t d = 0; d < 3; ++d)
                        apart = apart || static_cast<double>(tri.hi[d]) < seg_lo[d] ||
                                static_cast<double>(tri.lo[d]) > seg_hi[d];
                    if (apart) continue;
                    winding += crossing(judge, pts, tri, v, r, degenerate);
                    if (degenerate) break;
                }
            }
            if (degenerate) continue;
            settled = true;
            if (winding + outer != 0)
                return fail(cat("a boundary piece lies inside another part of the mesh (",
                                winding + outer, " tets just outside it)"));
        }
        if (!settled) return fail("every ray tried from a boundary piece grazed an edge");
    }
    proof.proved = true;
    return proof;
}

}  // namespace cautery
