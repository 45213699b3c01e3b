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

}  // namespace
}  // namespace cautery
