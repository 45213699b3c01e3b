// Tests for the embedding proof: triangle pairs built by hand whose answer is known from their
// coordinates (under exact symmetries, scalings and shifts), meshes whose boundary pieces sit
// apart, touch, overlap, nest and hollow each other out, and a seeded differential check against
// the pair search (find_intersections): a mesh the proof passes has no intersecting pair, and
// admit() gives the same verdict with and without the proof.
#include "geom/embedding.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

#include "core/conformal_validator.h"
#include "geom/admission.h"
#include "geom/intersections.h"
#include "geom/orientation.h"
#include "testkit/grid_mesh.h"

namespace cautery {
namespace {

using Tri = std::array<std::uint32_t, 3>;

struct TriangleCase {
    const char* name;
    std::vector<Point3> points;
    Tri x, y;
    bool meet;
};

std::vector<TriangleCase> triangle_cases() {
    const Point3 o{0, 0, 0}, ex{1, 0, 0}, ey{0, 1, 0};
    return {
        // Sharing the edge (0, 1).
        {"edge, one plane, opposite sides", {o, ex, ey, {0, -1, 0}}, {0, 1, 2}, {0, 1, 3}, false},
        {"edge, one plane, same side", {o, ex, ey, {1, 1, 0}}, {0, 1, 2}, {0, 1, 3}, true},
        {"edge, one plane, nested", {o, ex, ey, {0.25, 0.25, 0}}, {0, 1, 2}, {0, 1, 3}, true},
        {"edge, two planes", {o, ex, ey, {0, 0, 1}}, {0, 1, 2}, {0, 1, 3}, false},
        {"edge, two planes, folded", {o, ex, ey, {0.5, 0.5, 0.25}}, {0, 1, 2}, {0, 1, 3}, false},
        // Sharing the vertex 0.
        {"vertex, one plane, opposite corners",
         {o, ex, ey, {-1, 0, 0}, {0, -1, 0}},
         {0, 1, 2},
         {0, 3, 4},
         false},
        {"vertex, one plane, corners overlap",
         {o, ex, ey, {1, 1, 0}, {-1, 1, 0}},
         {0, 1, 2},
         {0, 3, 4},
         true},
        {"vertex, one plane, along one ray",
         {o, ex, ey, {2, 0, 0}, {0, -1, 0}},
         {0, 1, 2},
         {0, 3, 4},
         true},
        {"vertex, one plane, beside each other",
         {o, ex, ey, {-1, 1, 0}, {-1, 0.5, 0}},
         {0, 1, 2},
         {0, 3, 4},
         false},
        {"vertex, two planes, apart",
         {o, ex, ey, {0, 0, 1}, {-1, 0, 1}},
         {0, 1, 2},
         {0, 3, 4},
         false},
        {"vertex, an edge pierces the other",
         {o, ex, ey, {0.25, 0.25, 1}, {0.25, 0.25, -1}},
         {0, 1, 2},
         {0, 3, 4},
         true},
        {"vertex, an edge in the other's corner",
         {o, ex, ey, {0.5, 0.5, 0}, {0, 0, 1}},
         {0, 1, 2},
         {0, 3, 4},
         true},
        {"vertex, an edge beside the other's corner",
         {o, ex, ey, {-0.5, 0.5, 0}, {0, 0, 1}},
         {0, 1, 2},
         {0, 3, 4},
         false},
        {"vertex, an edge along the other's edge",
         {o, ex, ey, {0, 2, 0}, {0, 0, 1}},
         {0, 1, 2},
         {0, 3, 4},
         true},
        {"vertex, opposite edge touches the other",
         {o, ex, ey, {0.5, 0.5, 1}, {0.5, 0.5, -1}},
         {0, 1, 2},
         {0, 3, 4},
         true},
        {"vertex, a fan just outside the other",
         {o, ex, ey, {-0x1p-30, 1, 1}, {-0x1p-30, 1, -1}},
         {0, 1, 2},
         {0, 3, 4},
         false},
        {"vertex, a fan along the other's edge",
         {o, ex, ey, {0, 1, 1}, {0, 1, -1}},
         {0, 1, 2},
         {0, 3, 4},
         true},
        // Sharing nothing.
        {"none, crossing",
         {o, ex, ey, {0.25, 0.25, -1}, {0.25, 0.25, 1}, {3, 3, 3}},
         {0, 1, 2},
         {3, 4, 5},
         true},
        {"none, a corner on the other's inside",
         {o, ex, ey, {0.25, 0.25, 0}, {0.25, 0.25, 1}, {1, 1, 1}},
         {0, 1, 2},
         {3, 4, 5},
         true},
        {"none, parallel planes",
         {o, ex, ey, {0, 0, 0x1p-20}, {1, 0, 0x1p-20}, {0, 1, 0x1p-20}},
         {0, 1, 2},
         {3, 4, 5},
         false},
        {"none, one plane, overlapping",
         {o, ex, ey, {0.25, 0.25, 0}, {2, 0.25, 0}, {0.25, 2, 0}},
         {0, 1, 2},
         {3, 4, 5},
         true},
        {"none, one plane, apart",
         {o, ex, ey, {1, 1, 0}, {2, 1, 0}, {1, 2, 0}},
         {0, 1, 2},
         {3, 4, 5},
         false},
        {"none, one plane, touching at a corner",
         {o, ex, ey, {0.5, 0.5, 0}, {2, 1, 0}, {1, 2, 0}},
         {0, 1, 2},
         {3, 4, 5},
         true},
    };
}

//! p with its coordinates permuted by `perm`, each negated where `flips` has its bit, scaled by
//! 2^scale and shifted by `shift`: exact for these cases' coordinates.
Point3 moved(const Point3& p, const std::array<int, 3>& perm, int flips, int scale, double shift) {
    const std::array<double, 3> c = {p.x, p.y, p.z};
    std::array<double, 3> q{};
    for (std::size_t k = 0; k < 3; ++k) {
        const double v = c[static_cast<std::size_t>(perm[k])] * ((flips >> k) & 1 ? -1.0 : 1.0);
        q[k] = std::ldexp(v, scale) + shift;
    }
    return {q[0], q[1], q[2]};
}

TEST(Embedding, TrianglePairsUnderExactSymmetries) {
    int checked = 0;
    for (const TriangleCase& c : triangle_cases()) {
        std::array<int, 3> perm = {0, 1, 2};
        do {
            for (int flips = 0; flips < 8; ++flips) {
                for (const auto& [scale, shift] :
                     std::vector<std::pair<int, double>>{{0, 0}, {-40, 0}, {3, 64}, {0, -1024}}) {
                    std::vector<Point3> pts;
                    for (const Point3& p : c.points)
                        pts.push_back(moved(p, perm, flips, scale, shift));
                    SCOPED_TRACE(testing::Message()
                                 << c.name << ", permutation " << perm[0] << perm[1] << perm[2]
                                 << ", flips " << flips << ", scale 2^" << scale << ", shift "
                                 << shift);
                    EXPECT_EQ(triangles_meet(pts, c.x, c.y), c.meet);
                    EXPECT_EQ(triangles_meet(pts, c.y, c.x), c.meet);
                    // The corners' order within each triangle does not matter.
                    EXPECT_EQ(
                        triangles_meet(pts, {c.x[2], c.x[0], c.x[1]}, {c.y[1], c.y[0], c.y[2]}),
                        c.meet);
                    ++checked;
                }
            }
        } while (std::next_permutation(perm.begin(), perm.end()));
    }
    EXPECT_EQ(checked, static_cast<int>(triangle_cases().size()) * 6 * 8 * 4);
}

//! Swaps two corners of each negatively oriented tet, so that every tet is positive.
MeshData positively(MeshData d) {
    for (auto& t : d.tets)
        if (orientation_sign(d.points[t[0]], d.points[t[1]], d.points[t[2]], d.points[t[3]]) < 0)
            std::swap(t[0], t[1]);
    return d;
}

//! Appends `g` scaled by `s` and shifted by `shift`, with its own vertices.
void add(MeshData& d, const MeshData& g, double s, Point3 shift) {
    const auto offset = static_cast<std::uint32_t>(d.points.size());
    for (const Point3& p : g.points)
        d.points.push_back({p.x * s + shift.x, p.y * s + shift.y, p.z * s + shift.z});
    for (auto t : g.tets) {
        for (auto& v : t) v += offset;
        d.tets.push_back(t);
    }
    if (!g.removed_at.empty() || !d.removed_at.empty()) {
        d.removed_at.resize(d.tets.size() - g.tets.size(), -1);
        if (g.removed_at.empty())
            d.removed_at.resize(d.tets.size(), -1);
        else
            d.removed_at.insert(d.removed_at.end(), g.removed_at.begin(), g.removed_at.end());
    }
}

//! An n^3 grid whose one cell at (c, c, c) is removed: a shell around a cubic cavity.
MeshData shell(int n, int c) {
    MeshData d = testkit::grid_mesh(n, n, n);
    d.removed_at.assign(d.tets.size(), -1);
    const std::uint32_t first = testkit::grid_cell_first_tet(n, n, c, c, c);
    for (std::uint32_t k = 0; k < 6; ++k) d.removed_at[first + k] = 0;
    return positively(d);
}

struct Verdicts {
    AdmissionReport proof;   //!< admit() as `cautery check` runs it
    AdmissionReport search;  //!< with the pair search forced
};

//! Both admissions, and what must hold between them whatever the mesh.
Verdicts judge(const MeshData& d) {
    AdmissionOptions forced;
    forced.pair_search = true;
    Verdicts v{admit(d), admit(d, forced)};
    EXPECT_TRUE(v.search.pairs_searched);
    EXPECT_EQ(v.proof.valid(), v.search.valid());
    EXPECT_EQ(v.proof.embedding.proved, v.search.embedding.proved);
    if (v.proof.embedding.proved) {
        EXPECT_EQ(v.search.intersecting_pairs, 0u) << "proved, yet the pair search found pairs";
        EXPECT_FALSE(v.proof.pairs_searched);
    } else {
        EXPECT_TRUE(v.proof.pairs_searched);
        EXPECT_EQ(v.proof.intersecting_pairs, v.search.intersecting_pairs);
    }
    return v;
}

TEST(Embedding, OneGridIsProvedWithoutSearching) {
    const Verdicts v = judge(positively(testkit::grid_mesh(3, 4, 2)));
    EXPECT_TRUE(v.proof.valid());
    EXPECT_TRUE(v.proof.embedding.proved) << v.proof.embedding.why_not;
    EXPECT_EQ(v.proof.embedding.components, 1u);
    // 2 * (3*4 + 4*2 + 3*2) cells on the surface, two triangles each.
    EXPECT_EQ(v.proof.embedding.boundary_triangles, 4u * (12 + 8 + 6));
    EXPECT_EQ(v.proof.intersection_candidates, 0u);
}

TEST(Embedding, PiecesApartAreProved) {
    MeshData d;
    add(d, testkit::grid_mesh(2, 2, 2), 1, {0, 0, 0});
    add(d, testkit::grid_mesh(1, 2, 1), 1, {2 + 0x1p-40, 0, 0});  // just clear of the first
    add(d, testkit::grid_mesh(1, 1, 1), 0.5, {0.5, 0.5, 3});
    const Verdicts v = judge(positively(d));
    EXPECT_TRUE(v.proof.valid());
    EXPECT_TRUE(v.proof.embedding.proved) << v.proof.embedding.why_not;
    EXPECT_EQ(v.proof.embedding.components, 3u);
}

TEST(Embedding, OverlappingPiecesAreNotProved) {
    MeshData d;
    add(d, testkit::grid_mesh(2, 2, 2), 1, {0, 0, 0});
    add(d, testkit::grid_mesh(2, 2, 2), 1, {0.5, 0.5, 0.5});
    const Verdicts v = judge(positively(d));
    EXPECT_FALSE(v.proof.valid());
    EXPECT_FALSE(v.proof.embedding.proved);
    EXPECT_GT(v.proof.intersecting_pairs, 0u);
}

TEST(Embedding, TouchingPiecesAreNotProved) {
    for (const Point3 shift : {Point3{2, 0, 0}, Point3{2, 2, 2}, Point3{2, 0.5, 0.25},
                               Point3{1, 1, 2}, Point3{0.5, 0.5, 2}}) {
        SCOPED_TRACE(testing::Message() << "shift " << shift.x << " " << shift.y << " " << shift.z);
        MeshData d;
        add(d, testkit::grid_mesh(2, 2, 2), 1, {0, 0, 0});
        add(d, testkit::grid_mesh(1, 1, 1), 1, shift);  // a face, a corner or an edge on it
        const Verdicts v = judge(positively(d));
        EXPECT_FALSE(v.proof.valid());
        EXPECT_FALSE(v.proof.embedding.proved);
        EXPECT_GT(v.proof.intersecting_pairs, 0u);
    }
}

TEST(Embedding, APieceInsideTheSolidIsNotProved) {
    // No boundary triangles meet: only the count just outside the small piece (1) shows it.
    MeshData d;
    add(d, testkit::grid_mesh(4, 4, 4), 1, {0, 0, 0});
    add(d, testkit::grid_mesh(1, 1, 1), 0.25, {1.3, 1.4, 1.5});
    const Verdicts v = judge(positively(d));
    EXPECT_FALSE(v.proof.valid());
    EXPECT_FALSE(v.proof.embedding.proved);
    EXPECT_NE(v.proof.embedding.why_not.find("inside"), std::string::npos)
        << v.proof.embedding.why_not;
    EXPECT_GT(v.proof.intersecting_pairs, 0u);
}

TEST(Embedding, ACavityAndAPieceInItAreProved) {
    const MeshData hollow = shell(5, 2);
    const Verdicts alone = judge(hollow);
    EXPECT_TRUE(alone.proof.valid());
    EXPECT_TRUE(alone.proof.embedding.proved) << alone.proof.embedding.why_not;
    EXPECT_EQ(alone.proof.embedding.components, 2u);  // the outside and the cavity's wall

    MeshData d = hollow;  // a small cube floating in the cavity, [2, 3]^3
    add(d, testkit::grid_mesh(1, 1, 1), 0.5, {2.25, 2.25, 2.25});
    const Verdicts floating = judge(positively(d));
    EXPECT_TRUE(floating.proof.valid());
    EXPECT_TRUE(floating.proof.embedding.proved) << floating.proof.embedding.why_not;
    EXPECT_EQ(floating.proof.embedding.components, 3u);

    MeshData e = hollow;  // the same cube in the shell's solid part instead
    add(e, testkit::grid_mesh(1, 1, 1), 0.5, {0.25, 3.25, 1.25});
    const Verdicts buried = judge(positively(e));
    EXPECT_FALSE(buried.proof.valid());
    EXPECT_FALSE(buried.proof.embedding.proved);
    EXPECT_GT(buried.proof.intersecting_pairs, 0u);

    MeshData f = hollow;  // a cube filling the cavity exactly: it touches the wall everywhere
    add(f, testkit::grid_mesh(1, 1, 1), 1, {2, 2, 2});
    const Verdicts filled = judge(positively(f));
    EXPECT_FALSE(filled.proof.valid());
    EXPECT_FALSE(filled.proof.embedding.proved);
}

TEST(Embedding, NestedShellsAreProvedAndBuriedOnesAreNot) {
    // A shell inside another shell's cavity, with a cube in the inner cavity: five pieces.
    MeshData d = shell(3, 1);                                                 // cavity [1, 2]^3
    add(d, shell(3, 1), 0.25, {1.125, 1.125, 1.125});                         // inner shell in it
    add(d, testkit::grid_mesh(1, 1, 1), 0.125, {1.40625, 1.40625, 1.40625});  // in the inner cavity
    const Verdicts v = judge(positively(d));
    EXPECT_TRUE(v.proof.valid());
    EXPECT_TRUE(v.proof.embedding.proved) << v.proof.embedding.why_not;
    EXPECT_EQ(v.proof.embedding.components, 5u);
    // The smallest cube moved into the inner shell's solid.
    MeshData e = shell(3, 1);
    add(e, shell(3, 1), 0.25, {1.125, 1.125, 1.125});
    add(e, testkit::grid_mesh(1, 1, 1), 0.0625, {1.15625, 1.15625, 1.15625});
    const Verdicts w = judge(positively(e));
    EXPECT_FALSE(w.proof.valid());
    EXPECT_FALSE(w.proof.embedding.proved);
}

//! Two unit cubes, the second shifted by `shift`, with the corners listed in `merge` (the second
//! cube's vertex, the first's) made one vertex: outside the proof's precondition on purpose.
MeshData two_cubes_merged(Point3 shift,
                          const std::vector<std::pair<std::uint32_t, std::uint32_t>>& merge) {
    MeshData d;
    add(d, testkit::grid_mesh(1, 1, 1), 1, {0, 0, 0});
    add(d, testkit::grid_mesh(1, 1, 1), 1, shift);
    for (auto& t : d.tets)
        for (auto& v : t)
            for (const auto& [second, first] : merge)
                if (v == 8 + second) v = first;
    return positively(d);
}

TEST(Embedding, ChecksTheBoundarysTopologyItself) {
    // Corner to corner: the pinch is the manifold check's finding, and the proof's own.
    const MeshData corner = two_cubes_merged({1, 1, 1}, {{0, 7}});
    const EmbeddingProof p = prove_embedding(corner, grouped_faces(corner));
    EXPECT_FALSE(p.proved);
    EXPECT_NE(p.why_not.find("pinched"), std::string::npos) << p.why_not;
    EXPECT_FALSE(admit(corner).manifold_ok());
    // Edge to edge: that edge is in four boundary triangles.
    const MeshData edge = two_cubes_merged({1, 1, 0}, {{0, 3}, {4, 7}});
    const EmbeddingProof q = prove_embedding(edge, grouped_faces(edge));
    EXPECT_FALSE(q.proved);
    EXPECT_NE(q.why_not.find("exactly two"), std::string::npos) << q.why_not;
    // Apart, the same two cubes are proved.
    const MeshData apart = two_cubes_merged({1.5, 1.5, 0}, {});
    EXPECT_TRUE(prove_embedding(apart, grouped_faces(apart)).proved);
    // A tet listed in negative order is the orientation check's finding; the triangles are
    // oriented by where each tet lies, not by its listing, so the geometry is proved as before.
    MeshData flipped = positively(testkit::grid_mesh(2, 2, 2));
    std::swap(flipped.tets[0][0], flipped.tets[0][1]);
    EXPECT_TRUE(prove_embedding(flipped, grouped_faces(flipped)).proved);
    EXPECT_EQ(admit(flipped).inverted.size(), 1u);
}

TEST(Embedding, ManyLoosePiecesAreLeftToThePairSearch) {
    MeshData d;  // 2100 unit cubes in a row with gaps: sound, but too many pieces for the rays
    for (int k = 0; k < 2100; ++k) add(d, testkit::grid_mesh(1, 1, 1), 1, {2.0 * k, 0, 0});
    d = positively(d);
    const EmbeddingProof p = prove_embedding(d, grouped_faces(d));
    EXPECT_FALSE(p.proved);
    EXPECT_EQ(p.components, 2100u);
    EXPECT_TRUE(find_intersections(d).ok());
}

TEST(Embedding, NotTriedWhenAnotherCheckFails) {
    MeshData d = testkit::grid_mesh(2, 2, 2);  // about half the Kuhn tets are negative
    const Verdicts v = judge(d);
    EXPECT_FALSE(v.proof.inverted.empty());
    EXPECT_FALSE(v.proof.embedding.proved);
    EXPECT_TRUE(v.proof.pairs_searched);
}

//! Seeded: random pieces (grids, shells) of random sizes on a coarse lattice of offsets, so that
//! they overlap, touch exactly, nest or stay apart. Whatever the proof says must agree with the
//! pair search; both outcomes must occur.
TEST(Embedding, AgreesWithThePairSearchOnRandomPieces) {
    const std::uint64_t seed = 20261221;
    std::mt19937_64 rng(seed);
    std::printf("embedding_test seed %llu\n", static_cast<unsigned long long>(seed));
    int proved = 0, refuted = 0;
    for (int trial = 0; trial < 120; ++trial) {
        SCOPED_TRACE(testing::Message() << "seed " << seed << ", trial " << trial);
        MeshData d;
        const int pieces = 1 + static_cast<int>(rng() % 3);
        for (int k = 0; k < pieces; ++k) {
            const double s = std::ldexp(1.0, static_cast<int>(rng() % 3) - 1);  // 0.5, 1, 2
            const Point3 at{0.5 * static_cast<double>(rng() % 13),
                            0.5 * static_cast<double>(rng() % 13),
                            0.5 * static_cast<double>(rng() % 13)};
            if (rng() % 3 == 0)
                add(d, shell(3, 1), s, at);
            else
                add(d,
                    testkit::grid_mesh(1 + static_cast<int>(rng() % 2),
                                       1 + static_cast<int>(rng() % 2), 1),
                    s, at);
        }
        const Verdicts v = judge(positively(d));
        if (v.proof.embedding.proved) ++proved;
        if (v.search.intersecting_pairs > 0) ++refuted;
        // A valid mesh of these pieces is always proved (the rays never all graze an edge).
        if (v.search.valid()) {
            EXPECT_TRUE(v.proof.embedding.proved) << v.proof.embedding.why_not;
        }
    }
    EXPECT_GT(proved, 20);
    EXPECT_GT(refuted, 20);
}

}  // namespace
}  // namespace cautery
