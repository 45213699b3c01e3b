// Tests for the combinatorial conformality check.
#include "core/conformal_validator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace cautery {
namespace {

using Tet = std::array<std::uint32_t, 4>;

MeshData with_points(std::uint32_t n, std::vector<Tet> tets) {
    MeshData d;
    for (std::uint32_t i = 0; i < n; ++i)
        d.points.push_back({double(i), double(i % 2), double(i % 3)});
    d.tets = std::move(tets);
    return d;
}

//! The problem whose reason contains `why_part`, or nullptr.
const ConformalProblem* find(const ConformalReport& r, const std::string& why_part) {
    for (const auto& p : r.problems)
        if (p.why.find(why_part) != std::string::npos) return &p;
    return nullptr;
}

TEST(conformal_validator, GoodMeshesPass) {
    EXPECT_TRUE(check_conformal_combinatorial(MeshData{}).ok());
    EXPECT_TRUE(check_conformal_combinatorial(with_points(4, {{0, 1, 2, 3}})).ok());
    const MeshData cube =
        with_points(8, {{0, 1, 2, 4}, {3, 1, 2, 7}, {5, 1, 4, 7}, {6, 2, 4, 7}, {1, 2, 4, 7}});
    const ConformalReport r = check_conformal_combinatorial(cube);
    EXPECT_TRUE(r.ok()) << r.summary();
    EXPECT_EQ(r.summary(), "");
    // Sharing only an edge or a vertex is conformal (just not manifold).
    EXPECT_TRUE(
        check_conformal_combinatorial(with_points(7, {{0, 1, 2, 3}, {0, 1, 4, 5}, {0, 6, 4, 5}}))
            .ok());
}

TEST(conformal_validator, VertexIndexOutOfRange) {
    const ConformalReport r =
        check_conformal_combinatorial(with_points(5, {{0, 1, 2, 3}, {0, 1, 2, 5}}));
    ASSERT_EQ(r.problems.size(), 1u) << r.summary();
    EXPECT_EQ(r.problems[0].tets, (std::vector<std::uint32_t>{1}));
    EXPECT_EQ(r.problems[0].why, "vertex index 5 out of range (5 points)");
}

TEST(conformal_validator, RepeatedVertex) {
    const ConformalReport r =
        check_conformal_combinatorial(with_points(4, {{0, 1, 2, 3}, {2, 1, 2, 3}}));
    ASSERT_EQ(r.problems.size(), 1u) << r.summary();
    EXPECT_EQ(r.problems[0].tets, (std::vector<std::uint32_t>{1}));
    EXPECT_EQ(r.problems[0].why, "repeated vertex 2");
    // A vertex three times is one problem; two different repeats are two.
    EXPECT_EQ(check_conformal_combinatorial(with_points(4, {{1, 1, 1, 3}})).problems.size(), 1u);
    EXPECT_EQ(check_conformal_combinatorial(with_points(4, {{1, 3, 1, 3}})).problems.size(), 2u);
}

TEST(conformal_validator, DuplicateTetsInAnyOrder) {
    const ConformalReport r = check_conformal_combinatorial(
        with_points(6, {{0, 1, 2, 3}, {1, 2, 3, 4}, {3, 0, 2, 1}, {5, 1, 2, 3}}));
    ASSERT_FALSE(r.ok());
    const ConformalProblem* dup = find(r, "duplicate");
    ASSERT_NE(dup, nullptr) << r.summary();
    EXPECT_EQ(dup->tets, (std::vector<std::uint32_t>{0, 2}));
    EXPECT_NE(dup->why.find("(0,1,2,3)"), std::string::npos) << dup->why;
}

TEST(conformal_validator, FaceInThreeTets) {
    const ConformalReport r =
        check_conformal_combinatorial(with_points(6, {{0, 1, 2, 3}, {1, 2, 0, 4}, {5, 2, 1, 0}}));
    ASSERT_EQ(r.problems.size(), 1u) << r.summary();
    EXPECT_EQ(r.problems[0].tets, (std::vector<std::uint32_t>{0, 1, 2}));
    EXPECT_EQ(r.problems[0].why, "face (0,1,2) in 3 tets");
}

TEST(conformal_validator, OnlyAliveTetsCount) {
    MeshData d =
        with_points(6, {{0, 1, 2, 3}, {1, 2, 0, 4}, {5, 2, 1, 0}, {3, 2, 1, 0}, {0, 0, 1, 2}});
    EXPECT_EQ(check_conformal_combinatorial(d).problems.size(), 3u)
        << check_conformal_combinatorial(d).summary();
    d.removed_at = {-1, -1, 2, 0, 1};
    const ConformalReport r = check_conformal_combinatorial(d);
    EXPECT_TRUE(r.ok()) << r.summary();
    d.removed_at = {-1, -1, -1, 0, 1};
    EXPECT_NE(find(check_conformal_combinatorial(d), "in 3 tets"), nullptr);
}

TEST(conformal_validator, RemovedAtOfTheWrongLength) {
    MeshData d = with_points(4, {{0, 1, 2, 3}});
    d.removed_at = {-1, -1};
    const ConformalReport r = check_conformal_combinatorial(d);
    ASSERT_EQ(r.problems.size(), 1u);
    EXPECT_TRUE(r.problems[0].tets.empty());
    EXPECT_EQ(r.summary(), "mesh: removed_at has 2 entries for 1 tets\n");
}

TEST(conformal_validator, SummaryHasOneLinePerProblem) {
    const ConformalReport r = check_conformal_combinatorial(
        with_points(6, {{0, 1, 2, 3}, {1, 2, 0, 4}, {5, 2, 1, 0}, {3, 2, 1, 0}, {0, 0, 1, 9}}));
    const std::string s = r.summary();
    EXPECT_EQ(static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')), r.problems.size());
    EXPECT_GE(r.problems.size(), 4u) << s;
    EXPECT_NE(s.find("tet 4: vertex index 9 out of range"), std::string::npos) << s;
    EXPECT_NE(s.find("tet 4: repeated vertex 0"), std::string::npos) << s;
    EXPECT_NE(s.find("tets 0, 3: duplicate tets"), std::string::npos) << s;
}

//! Odd number of inversions: the test's own parity, by counting, not by sorting swaps.
bool odd_permutation(const std::array<std::uint32_t, 4>& order,
                     const std::array<std::uint32_t, 4>& of) {
    std::array<std::size_t, 4> position{};  // where each of order's entries sits in `of`
    for (std::size_t i = 0; i < 4; ++i)
        position[i] =
            static_cast<std::size_t>(std::find(of.begin(), of.end(), order[i]) - of.begin());
    int inversions = 0;
    for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = i + 1; j < 4; ++j) inversions += position[i] > position[j] ? 1 : 0;
    return inversions % 2 == 1;
}

TEST(conformal_validator, GroupedFacesHoldEveryFaceOnceGroupedWithItsParity) {
    // Every order of the corners of two tets sharing the face (1, 2, 3), and a third tet far off.
    std::array<std::uint32_t, 4> a = {0, 1, 2, 3};
    do {
        const MeshData d = with_points(9, {a, {4, 3, 2, 1}, {5, 6, 7, 8}});
        const std::vector<TetFace> faces = grouped_faces(d);
        ASSERT_EQ(faces.size(), 12u);
        std::size_t groups = 0, shared = 0;
        for_each_face_group(faces, [&](const TetFace* first, const TetFace* last) {
            ++groups;
            if (last - first == 2) {
                ++shared;
                EXPECT_EQ(first->v, (std::array<std::uint32_t, 3>{1, 2, 3}));
                EXPECT_EQ(first[0].tet, 0u);  // by tet id within a group
                EXPECT_EQ(first[1].tet, 1u);
            }
        });
        EXPECT_EQ(groups, 11u);
        EXPECT_EQ(shared, 1u);
        for (std::size_t i = 1; i < faces.size(); ++i) EXPECT_LE(faces[i - 1].v, faces[i].v);
        for (const TetFace& f : faces) {
            const auto& tet = d.tets[f.tet];
            EXPECT_TRUE(std::is_sorted(f.v.begin(), f.v.end()));
            EXPECT_EQ(std::count(tet.begin(), tet.end(), f.opposite), 1);
            const std::array<std::uint32_t, 4> order = {f.v[0], f.v[1], f.v[2], f.opposite};
            EXPECT_EQ(f.odd, odd_permutation(order, tet)) << f.tet << " " << f.opposite;
        }
    } while (std::next_permutation(a.begin(), a.end()));
}

TEST(conformal_validator, GroupedFacesLeaveOutWhatCannotBeMatched) {
    MeshData d = with_points(5, {{0, 1, 2, 3}, {0, 1, 1, 2}, {0, 1, 2, 7}, {1, 2, 3, 4}});
    d.removed_at = {-1, -1, -1, 5};  // removed
    const std::vector<TetFace> faces = grouped_faces(d);
    ASSERT_EQ(faces.size(), 4u);
    for (const TetFace& f : faces) EXPECT_EQ(f.tet, 0u);
    EXPECT_TRUE(is_well_formed(d, 0));
    EXPECT_FALSE(is_well_formed(d, 1));
    EXPECT_FALSE(is_well_formed(d, 2));
    EXPECT_FALSE(is_well_formed(d, 3));
}

TEST(conformal_validator, ManyDuplicatesAndCrowdedFacesAreEachReportedOnce) {
    // Three copies of one tet (in different orders) and a fourth tet on one of its faces.
    const ConformalReport r = check_conformal_combinatorial(
        with_points(5, {{0, 1, 2, 3}, {3, 2, 1, 0}, {1, 0, 3, 2}, {0, 1, 2, 4}}));
    std::size_t duplicates = 0, crowded = 0;
    for (const auto& p : r.problems) {
        if (p.why.find("duplicate tets: 3 tets with vertices (0,1,2,3)") != std::string::npos) {
            ++duplicates;
            EXPECT_EQ(p.tets, (std::vector<std::uint32_t>{0, 1, 2}));
        }
        if (p.why.find(" in 3 tets") != std::string::npos) ++crowded;
        if (p.why.find("face (0,1,2) in 4 tets") != std::string::npos) ++crowded;
    }
    EXPECT_EQ(duplicates, 1u) << r.summary();
    EXPECT_EQ(crowded, 4u) << r.summary();  // (0,1,2) in 4; (0,1,3), (0,2,3), (1,2,3) in 3
    EXPECT_EQ(r.problems.size(), 5u) << r.summary();
}

}  // namespace
}  // namespace cautery
