// The shipped reference meshes (data/meshes/) load with the counts data/meshes/README.md
// gives, through read_mesh and its extension dispatch.
#include <gtest/gtest.h>

#include <array>
#include <cctype>
#include <set>

#include "io/mesh_io.h"
#include "io/test_helpers.h"

namespace cautery {
namespace {

using testing::data_path;

struct Reference {
    const char* file;
    std::size_t vertices, tets, skipped;
    const char* format;
};

// Skipped counts read off the files: msh4_cube.msh has 8 points, 12 lines and 24 triangles
// besides its 24 tets; the others hold tets only.
constexpr Reference kReferences[] = {
    {"liver.msh", 181, 596, 0, "gmsh-legacy"},
    {"cylinder.msh", 510, 2430, 0, "gmsh-legacy"},
    {"cube_low_res.msh", 26, 44, 0, "gmsh-2.2"},
    {"msh4_cube.msh", 14, 24, 44, "gmsh-4.1"},
    {"single_tetra.msh", 4, 1, 0, "gmsh-2.2"},
    {"6_tetra_bad.msh", 17, 6, 0, "gmsh-2.2"},
    {"Armadillo_Tetra_4406.vtu", 1446, 4406, 0, "vtu-ascii"},
};

class ReferenceMesh : public ::testing::TestWithParam<Reference> {};

TEST_P(ReferenceMesh, LoadsWithDocumentedCounts) {
    const Reference& ref = GetParam();
    const ReadResult r = read_mesh(data_path(std::string("meshes/") + ref.file));
    EXPECT_EQ(r.mesh.points.size(), ref.vertices);
    EXPECT_EQ(r.mesh.tets.size(), ref.tets);
    EXPECT_EQ(r.skipped_elements, ref.skipped);
    EXPECT_EQ(r.format, ref.format);
    EXPECT_TRUE(r.mesh.removed_at.empty());
    for (const auto& tet : r.mesh.tets) {
        const std::set<std::uint32_t> distinct(tet.begin(), tet.end());
        EXPECT_EQ(distinct.size(), 4u);
        for (const std::uint32_t v : tet) ASSERT_LT(v, r.mesh.points.size());
    }
}

INSTANTIATE_TEST_SUITE_P(DataMeshes, ReferenceMesh, ::testing::ValuesIn(kReferences),
                         [](const auto& info) {
                             std::string n = info.param.file;
                             for (char& c : n)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return n;
                         });

TEST(ReferenceMeshContent, LiverFirstNodeAndTet) {
    const ReadResult r = read_mesh(data_path("meshes/liver.msh"));
    EXPECT_EQ(r.mesh.points[0], (Point3{-0.979259, 2.23512, 2.61245}));
    // "1 4 1 1 4 128 141 138 142": 1-based node numbers.
    EXPECT_EQ(r.mesh.tets[0], (std::array<std::uint32_t, 4>{127, 140, 137, 141}));
}

TEST(ReferenceMeshContent, CylinderHasCrlfAndThreeDigitExponents) {
    const std::string text = read_file(data_path("meshes/cylinder.msh"));
    ASSERT_NE(text.find("\r\n"), std::string::npos);
    const ReadResult r = read_gmsh(text, "cylinder.msh");
    EXPECT_EQ(r.mesh.points[6], (Point3{-0.05, 6.12323e-018, 0}));
    EXPECT_EQ(r.mesh.tets[0], (std::array<std::uint32_t, 4>{61, 51, 52, 0}));
}

TEST(ReferenceMeshContent, SingleTetraVersion2AndThreeTags) {
    const ReadResult r = read_mesh(data_path("meshes/single_tetra.msh"));
    EXPECT_EQ(r.mesh.points[3], (Point3{2.5, 3.5, -3.0}));
    EXPECT_EQ(r.mesh.tets[0], (std::array<std::uint32_t, 4>{0, 1, 2, 3}));
}

TEST(ReferenceMeshContent, Msh4CubeNodeTagsAcrossEntityBlocks) {
    const ReadResult r = read_mesh(data_path("meshes/msh4_cube.msh"));
    EXPECT_EQ(r.mesh.points[8], (Point3{0, 0.5, 0.5}));  // node 9, on surface entity 1
    EXPECT_EQ(r.mesh.points[13], (Point3{0.5, 0.5, 1}));
    // "45 11 12 10 13"
    EXPECT_EQ(r.mesh.tets[0], (std::array<std::uint32_t, 4>{10, 11, 9, 12}));
}

TEST(ReferenceMeshContent, SixTetraBadRepeatsElementIds) {
    // Every element of this file is numbered 44; ids of elements are not keys.
    const ReadResult r = read_mesh(data_path("meshes/6_tetra_bad.msh"));
    EXPECT_EQ(r.mesh.tets[0], (std::array<std::uint32_t, 4>{7, 1, 10, 8}));
    EXPECT_EQ(r.mesh.tets[5], (std::array<std::uint32_t, 4>{15, 4, 16, 14}));
}

TEST(ReferenceMeshContent, ArmadilloFloat32PointsAndFirstCell) {
    const ReadResult r = read_mesh(data_path("meshes/Armadillo_Tetra_4406.vtu"));
    EXPECT_EQ(r.mesh.points[0], (Point3{3.14075, -3.05075, 1.16338}));
    EXPECT_EQ(r.mesh.tets[0], (std::array<std::uint32_t, 4>{337, 1374, 50, 349}));
}

}  // namespace
}  // namespace cautery
