// Property 10 (definition 2.1, the global half): admit()'s verdict is the same whether the absence
// of intersections is proved from the boundary surface (geom/embedding.h) or searched pair by pair
// (find_intersections), on arrangements of base meshes rotated, scaled and placed so that they
// overlap, touch exactly, nest or stay apart; a mesh the proof passes has no intersecting pair;
// and a valid mesh of pieces whose boxes are apart is proved (no fall back to the search).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "geom/admission.h"
#include "geom/orientation.h"
#include "props/generators.h"
#include "props/prop_runner.h"

namespace cautery::props {
namespace {

//! One piece of an arrangement: a base mesh, a rotation, a scale and a shift.
struct Piece {
    MeshSpec spec;
    int rotation = 0;            //!< 0-23: the rotations of the cube (exact); 24+: a generic one
    int scale = 0;               //!< 2^(scale - 2), exact
    std::array<int, 3> shift{};  //!< in quarters of the first piece's box
};

void showValue(const Piece& p, std::ostream& os) {
    os << to_code(p.spec) << " rotation " << p.rotation << " scale 2^" << p.scale - 2 << " shift "
       << p.shift[0] << "," << p.shift[1] << "," << p.shift[2] << " (quarters)";
}

rc::Gen<Piece> gen_piece() {
    return rc::gen::apply(
        [](MeshSpec spec, int rotation, int scale, int x, int y, int z) {
            return Piece{std::move(spec), rotation, scale, {x, y, z}};
        },
        gen_mesh_spec(), choice(0, 30), choice(0, 4), choice(-4, 4), choice(-4, 4), choice(-4, 4));
}

//! The rotation `r` of p: 0-23 the cube's (signed permutations of determinant +1), else the
//! rotation of a unit quaternion of small integers (rounded: any doubles will do).
Point3 rotate(const Point3& p, int r) {
    const std::array<double, 3> c = {p.x, p.y, p.z};
    if (r < 24) {
        static const std::array<std::array<int, 3>, 6> perms = {
            {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}}};
        const auto& perm = perms[static_cast<std::size_t>(r % 6)];
        const int odd = r % 6 >= 3 ? 1 : 0;
        const int flips = r / 6;  // two of the signs; the third keeps the determinant +1
        const std::array<int, 3> sign = {flips & 1 ? -1 : 1, flips & 2 ? -1 : 1,
                                         ((flips & 1) ^ ((flips >> 1) & 1) ^ odd) ? -1 : 1};
        return {sign[0] * c[static_cast<std::size_t>(perm[0])],
                sign[1] * c[static_cast<std::size_t>(perm[1])],
                sign[2] * c[static_cast<std::size_t>(perm[2])]};
    }
    const double w = 1 + r % 3, x = 1 + r % 5, y = 2 - r % 4, z = 3 - r % 7;
    const double n = std::sqrt(w * w + x * x + y * y + z * z);
    const double a = w / n, b = x / n, cq = y / n, d = z / n;
    const double m[3][3] = {
        {a * a + b * b - cq * cq - d * d, 2 * (b * cq - a * d), 2 * (b * d + a * cq)},
        {2 * (b * cq + a * d), a * a - b * b + cq * cq - d * d, 2 * (cq * d - a * b)},
        {2 * (b * d - a * cq), 2 * (cq * d + a * b), a * a - b * b - cq * cq + d * d}};
    return {m[0][0] * c[0] + m[0][1] * c[1] + m[0][2] * c[2],
            m[1][0] * c[0] + m[1][1] * c[1] + m[1][2] * c[2],
            m[2][0] * c[0] + m[2][1] * c[1] + m[2][2] * c[2]};
}

struct Placed {
    MeshData mesh;
    std::vector<std::array<Point3, 2>> boxes;  //!< each piece's box, as placed
};

//! The pieces in turn: each rotated and scaled about its box's low corner, then (all but the
//! first) moved so that its low corner is at the first piece's plus `shift` quarters of the first
//! piece's box: they overlap, touch, nest or stay apart. Tets listed in negative order get two
//! corners swapped (a relabelling: the geometry is the arrangement's).
Placed arrange(const std::vector<Piece>& pieces) {
    Placed out;
    Point3 anchor{0, 0, 0}, first_size{1, 1, 1};
    for (std::size_t k = 0; k < pieces.size(); ++k) {
        const Piece& piece = pieces[k];
        const MeshData& base = *base_mesh(piece.spec);
        Point3 lo = base.points.front();
        for (const Point3& p : base.points)
            lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        const double s = std::ldexp(1.0, piece.scale - 2);
        std::vector<Point3> moved;
        Point3 mlo{INFINITY, INFINITY, INFINITY}, mhi = -1.0 * mlo;
        for (const Point3& p : base.points) {
            const Point3 q = s * rotate(p - lo, piece.rotation);
            moved.push_back(q);
            mlo = {std::min(mlo.x, q.x), std::min(mlo.y, q.y), std::min(mlo.z, q.z)};
            mhi = {std::max(mhi.x, q.x), std::max(mhi.y, q.y), std::max(mhi.z, q.z)};
        }
        if (k == 0) {
            anchor = lo;
            first_size = mhi - mlo;
        }
        const Point3 at = k == 0 ? anchor
                                 : anchor + Point3{0.25 * piece.shift[0] * first_size.x,
                                                   0.25 * piece.shift[1] * first_size.y,
                                                   0.25 * piece.shift[2] * first_size.z};
        const auto offset = static_cast<std::uint32_t>(out.mesh.points.size());
        for (const Point3& q : moved) out.mesh.points.push_back(q - mlo + at);
        for (auto t : base.tets) {
            for (auto& v : t) v += offset;
            const auto& P = out.mesh.points;
            if (orientation_sign(P[t[0]], P[t[1]], P[t[2]], P[t[3]]) < 0) std::swap(t[0], t[1]);
            out.mesh.tets.push_back(t);
        }
        const bool any_removed = !out.mesh.removed_at.empty() || !base.removed_at.empty();
        if (any_removed) {
            out.mesh.removed_at.resize(out.mesh.tets.size() - base.tets.size(), -1);
            if (base.removed_at.empty())
                out.mesh.removed_at.resize(out.mesh.tets.size(), -1);
            else
                out.mesh.removed_at.insert(out.mesh.removed_at.end(), base.removed_at.begin(),
                                           base.removed_at.end());
        }
        out.boxes.push_back({at, at + (mhi - mlo)});
    }
    return out;
}

bool boxes_apart(const std::vector<std::array<Point3, 2>>& boxes) {
    for (std::size_t i = 0; i < boxes.size(); ++i)
        for (std::size_t j = i + 1; j < boxes.size(); ++j) {
            const auto &a = boxes[i], &b = boxes[j];
            const bool overlap = a[0].x <= b[1].x && b[0].x <= a[1].x && a[0].y <= b[1].y &&
                                 b[0].y <= a[1].y && a[0].z <= b[1].z && b[0].z <= a[1].z;
            if (overlap) return false;
        }
    return true;
}

}  // namespace

CAUTERY_PROP(Admission, TheProofAndThePairSearchAgree, 60, ()) {
    const auto pieces = *rc::gen::container<std::vector<Piece>>(
                             static_cast<std::size_t>(*choice(1, 4).as("pieces")), gen_piece())
                             .as("pieces");
    const Placed placed = arrange(pieces);
    AdmissionOptions forced;
    forced.pair_search = true;
    const AdmissionReport proof = admit(placed.mesh);
    const AdmissionReport search = admit(placed.mesh, forced);
    RC_ASSERT(search.pairs_searched);
    RC_ASSERT(proof.valid() == search.valid());
    RC_ASSERT(proof.verdict() == search.verdict());
    if (proof.embedding.proved) {
        RC_ASSERT(search.intersecting_pairs == 0u);
        RC_ASSERT(!proof.pairs_searched);
    } else {
        RC_ASSERT(proof.intersecting_pairs == search.intersecting_pairs);
    }
    // Pieces apart and sound (the transforms round, so a sliver could fold: then the other checks
    // decide): the proof must hold, so that `check` does not fall back to the search.
    if (boxes_apart(placed.boxes) && search.valid()) RC_ASSERT(proof.embedding.proved);
    count("arrangements", proof.embedding.proved ? "proved" : "not proved");
    count("pieces", std::to_string(pieces.size()));
    if (!proof.embedding.proved)
        count("not proved", proof.embedding.why_not.empty() ? "not tried: " + proof.verdict()
                                                            : proof.embedding.why_not);
    count("arrangements", search.intersecting_pairs > 0 ? "intersecting" : "no intersecting pair");
}

}  // namespace cautery::props
