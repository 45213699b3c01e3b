// Tests for admit(): each finding of the independent validators makes the verdict, with meshes
// built by hand so the expected answer is known without running the checkers.
#include "geom/admission.h"

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace cautery {
namespace {

//! Two tets sharing the face (0, 1, 2), on opposite sides of it.
MeshData two_tets() {
    MeshData d;
    d.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.3, 0.3, -1}};
    d.tets = {{0, 1, 2, 3}, {2, 1, 0, 4}};
    return d;
}

//! Two tets touching at vertex 0 only: vertex 0's link has two pieces.
MeshData bowtie() {
    MeshData d;
    d.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
    d.tets = {{0, 1, 2, 3}, {0, 4, 6, 5}};  // both positively oriented
    return d;
}

TEST(Admission, ASoundMeshIsValid) {
    const AdmissionReport r = admit(two_tets());
    EXPECT_TRUE(r.valid()) << r.problems_text(100);
    EXPECT_EQ(r.verdict(), "valid");
    EXPECT_EQ(r.alive_tets, 2u);
    EXPECT_TRUE(r.problem_lines().empty());
}

TEST(Admission, NoTetIsNotValid) {
    MeshData d = two_tets();
    d.tets.clear();
    AdmissionReport r = admit(d);
    EXPECT_FALSE(r.valid());
    EXPECT_TRUE(r.empty());
    EXPECT_EQ(r.verdict(), "no tetrahedra");
    ASSERT_EQ(r.problem_lines().size(), 1u);
    // Every tet removed is no better: nothing is left to carve.
    d = two_tets();
    d.removed_at = {3, 5};
    r = admit(d);
    EXPECT_TRUE(r.empty());
    EXPECT_FALSE(r.valid());
}

TEST(Admission, APinchedVertexIsNotManifold) {
    const AdmissionReport r = admit(bowtie());
    EXPECT_FALSE(r.valid());
    EXPECT_TRUE(r.conformal_ok());
    EXPECT_EQ(r.verdict(), "not manifold");
    EXPECT_EQ(r.bad_vertices(), std::vector<std::uint32_t>{0});
    // One line for the vertex, however many of its tests failed.
    const auto lines = r.problem_lines();
    ASSERT_EQ(lines.size(), 1u) << r.problems_text(100);
    EXPECT_EQ(lines[0].rfind("vertex 0: ", 0), 0u) << lines[0];
}

// problems_text(max_lines): the first max_lines lines, then "... and N more" only when some
// were left out. The bow-tie has exactly one problem line (its pinched vertex), so a list of
// one line fits a limit of one with nothing after it (mutant 88 added "... and 0 more").
TEST(Admission, TheProblemListIsCutOnlyWhenLinesAreLeftOut) {
    const AdmissionReport r = admit(bowtie());
    const auto lines = r.problem_lines();
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_EQ(r.problems_text(1, "  "), "  " + lines[0] + "\n");
    EXPECT_EQ(r.problems_text(2, "  ", "(use --all)"), "  " + lines[0] + "\n");
    EXPECT_EQ(r.problems_text(0, "  "), "  ... and 1 more\n");
    EXPECT_EQ(r.problems_text(0, "  ", "(use --all)"), "  ... and 1 more (use --all)\n");
}

TEST(Admission, AnIndexOutOfRangeSkipsTheManifoldCheck) {
    MeshData d = two_tets();
    d.tets.push_back({0, 1, 3, 9});
    const AdmissionReport r = admit(d);
    EXPECT_FALSE(r.manifold_checked);
    EXPECT_FALSE(r.manifold_ok());
    EXPECT_FALSE(r.conformal_ok());
    EXPECT_EQ(r.verdict(), "not manifold and not conformal");
    EXPECT_NE(r.problems_text(100).find("tet 2: vertex index 9 out of range"), std::string::npos)
        << r.problems_text(100);
}

TEST(Admission, AFoldIsNotConformal) {
    MeshData d = two_tets();
    d.points[4] = {0.2, 0.2, 0.5};  // both opposite vertices above the shared face
    const AdmissionReport r = admit(d);
    EXPECT_EQ(r.verdict(), "not conformal and 1 inverted tet");  // the folded tet turned over
    EXPECT_NE(r.problems_text(100).find("tets 0, 1: on the same side"), std::string::npos)
        << r.problems_text(100);
}

TEST(Admission, InvertedTetsFailUnlessAllowed) {
    MeshData d = two_tets();
    std::swap(d.tets[0][1], d.tets[0][2]);  // tet 0 listed in the other orientation
    AdmissionReport r = admit(d);
    EXPECT_FALSE(r.valid());
    EXPECT_TRUE(r.conformal_ok()) << r.problems_text(100);  // the geometry is sound
    EXPECT_TRUE(r.manifold_ok());
    EXPECT_EQ(r.inverted, std::vector<std::uint32_t>{0});
    EXPECT_EQ(r.verdict(), "1 inverted tet");
    ASSERT_EQ(r.problem_lines().size(), 1u);
    EXPECT_EQ(r.problem_lines()[0], "1 inverted tet (negative orientation): 0");
    AdmissionOptions allow;
    allow.allow_inverted = true;
    r = admit(d, allow);
    EXPECT_TRUE(r.valid());
    EXPECT_EQ(r.inverted, std::vector<std::uint32_t>{0});  // still listed
    EXPECT_TRUE(r.problem_lines().empty());
    // All of them inverted: every tet counted, the first ten named.
    MeshData many;
    for (std::uint32_t k = 0; k < 12; ++k) {
        for (const Point3& p : two_tets().points) many.points.push_back({p.x + 3.0 * k, p.y, p.z});
        many.tets.push_back({5 * k, 5 * k + 2, 5 * k + 1, 5 * k + 3});
    }
    const AdmissionReport all = admit(many);
    EXPECT_EQ(all.inverted.size(), 12u);
    EXPECT_EQ(all.inverted_text(),
              "12 inverted tets (negative orientation): 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, ...");
}

TEST(Admission, ChecksAreAnnouncedInOrder) {
    std::vector<std::string> seen;
    AdmissionOptions options;
    options.on_check = [&](std::string_view c) { seen.emplace_back(c); };
    (void)admit(two_tets(), options);
    EXPECT_EQ(seen,
              (std::vector<std::string>{"conformal", "geometry", "manifold", "intersections"}));
}

TEST(Admission, TheTextIsCappedAndCountsTheRest) {
    MeshData d;
    for (std::uint32_t k = 0; k < 5; ++k) {  // five bowties far apart
        const MeshData b = bowtie();
        for (const Point3& p : b.points) d.points.push_back({p.x + 10.0 * k, p.y, p.z});
        for (auto t : b.tets) {
            for (auto& v : t) v += 7 * k;
            d.tets.push_back(t);
        }
    }
    const AdmissionReport r = admit(d);
    ASSERT_EQ(r.problem_lines().size(), 5u);
    const std::string text = r.problems_text(2, "> ", "(see the rest)");
    EXPECT_EQ(text, "> " + r.problem_lines()[0] + "\n> " + r.problem_lines()[1] +
                        "\n> ... and 3 more (see the rest)\n");
}

}  // namespace
}  // namespace cautery
