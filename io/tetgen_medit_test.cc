// TetGen .node/.ele and MEDIT .mesh readers, and read_mesh's file-level errors.
#include <gtest/gtest.h>

#include <string>

#include "io/mesh_io.h"
#include "io/test_helpers.h"

namespace cautery {
namespace {

using testing::data_path;
using testing::fails_with;
using Tet = std::array<std::uint32_t, 4>;

TEST(Tetgen, ZeroBasedWithAttributesMarkersAndComments) {
    const ReadResult r = read_mesh(data_path("io-tests/cube_0based.ele"));
    EXPECT_EQ(r.format, "tetgen");
    ASSERT_EQ(r.mesh.points.size(), 9u);
    EXPECT_EQ(r.mesh.points[8], (Point3{0.5, 0.5, 0.5}));
    EXPECT_EQ(r.mesh.tets,
              (std::vector<Tet>{{8, 0, 1, 2}, {8, 0, 2, 3}, {8, 4, 6, 5}, {8, 4, 7, 6}}));
    EXPECT_EQ(r.skipped_elements, 0u);
}

TEST(Tetgen, OneBasedSparseIdsShortHeadersAndTenNodeTets) {
    // Header "4" alone: dimension 3, no attributes, no markers. Mid-edge nodes 20..25.
    std::string node = "10\n1 0 0 0\n2 1 0 0\n5 0 1 0\n9 0 0 1\n";
    for (int id = 20; id < 26; ++id) node += std::to_string(id) + " 0.5 0.5 0.5\n";
    const ReadResult r =
        read_tetgen(node, "1 10\n1 9 5 2 1 20 21 22 23 24 25\n", "s.node", "s.ele");
    EXPECT_EQ(r.mesh.points.size(), 10u);
    EXPECT_EQ(r.mesh.tets, (std::vector<Tet>{{3, 2, 1, 0}}));
}

TEST(TetgenErrors, UnknownNodeDimensionAndExtraRecords) {
    const std::string node = "4 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n";
    EXPECT_TRUE(fails_with([&] { read_tetgen(node, "1 4 0\n1 0 1 2 3\n", "c.node", "c.ele"); }, 2,
                           "tetrahedron 1 references unknown node 0"));
    EXPECT_TRUE(fails_with([&] { read_tetgen("4 2 0 0\n", "", "c.node", "c.ele"); }, 1,
                           "dimension 2 is not supported"));
    EXPECT_TRUE(fails_with([&] { read_tetgen(node + "5 1 1 1\n", "0\n", "c.node", "c.ele"); }, 6,
                           "unexpected '5' after the 4 points declared"));
    EXPECT_TRUE(fails_with([&] { read_tetgen(node, "1 4 0\n1 1 2 3 4 0.5\n", "c.node", "c.ele"); },
                           2, "unexpected '0.5' after the tetrahedron"));
    EXPECT_TRUE(
        fails_with([&] { read_tetgen("4000000000 3 0 0\n1 0 0 0\n", "", "h.node", "h.ele"); }, 1,
                   "point count 4000000000 is more than the rest"));
}

// A point index given twice (a hostile or badly merged .node): refused at the second, in the
// consecutive numbering and in the sparse one. Accepted, the second point would hold an index
// no tet can name and shift every later point by one against its number (mutant 52).
TEST(TetgenErrors, DuplicatePointIndex) {
    const std::string ele = "1 4 0\n1 1 2 3 4\n";
    EXPECT_TRUE(fails_with(
        [&] {
            read_tetgen("5 3 0 0\n1 0 0 0\n2 1 0 0\n2 5 5 5\n3 0 1 0\n4 0 0 1\n", ele, "d.node",
                        "d.ele");
        },
        4, "duplicate point index 2"));
    EXPECT_TRUE(fails_with(
        [&] {
            read_tetgen("5 3 0 0\n1 0 0 0\n7 1 0 0\n3 0 1 0\n7 5 5 5\n4 0 0 1\n", ele, "s.node",
                        "s.ele");
        },
        5, "duplicate point index 7"));
}

// The .node boundary markers (header flag 1): one integer after the attributes, any sign. A
// marker that is not an integer is refused at its line; a flag other than 0 or 1 at the header.
TEST(TetgenErrors, BoundaryMarkersAreIntegersAfterTheAttributes) {
    const std::string ele = "1 4 0\n1 1 2 3 4\n";
    const ReadResult r = read_tetgen(
        "4 3 1 1\n1 0 0 0 0.25 -1\n2 1 0 0 0.5 0\n3 0 1 0 0.75 7\n4 0 0 1 1e3 2147483647\n", ele,
        "m.node", "m.ele");
    EXPECT_EQ(r.mesh.points, (std::vector<Point3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}));
    EXPECT_EQ(r.mesh.tets, (std::vector<Tet>{{0, 1, 2, 3}}));
    EXPECT_TRUE(fails_with(
        [&] {
            read_tetgen("4 3 0 1\n1 0 0 0 1\n2 1 0 0 1\n3 0 1 0 1.5\n4 0 0 1 1\n", ele, "m.node",
                        "m.ele");
        },
        4, "bad boundary marker '1.5' (expected an integer)"));
    EXPECT_TRUE(fails_with(
        [&] {
            read_tetgen("4 3 0 1\n1 0 0 0 1\n2 1 0 0 1e3\n3 0 1 0 1\n4 0 0 1 1\n", ele, "m.node",
                        "m.ele");
        },
        3, "bad boundary marker '1e3' (expected an integer)"));
    EXPECT_TRUE(fails_with([&] { read_tetgen("4 3 0 2\n1 0 0 0 1 1\n", ele, "m.node", "m.ele"); },
                           1, "boundary marker flag must be 0 or 1"));
}

TEST(TetgenErrors, ErrorsNameTheRightFile) {
    try {
        read_tetgen("1 3 0 0\n1 0 0 0\n", "1 4 0\n7 1 1 1   \n", "x.node", "x.ele");
        FAIL() << "no exception";
    } catch (const ParseError& e) {
        EXPECT_EQ(e.file(), "x.ele");
        EXPECT_EQ(e.line(), 2u);
        EXPECT_EQ(e.problem(), "missing node index");
    }
}

TEST(Medit, SkipsOtherKindsAndCountsElements) {
    const ReadResult r = read_mesh(data_path("io-tests/mixed.mesh"));
    EXPECT_EQ(r.format, "medit");
    ASSERT_EQ(r.mesh.points.size(), 5u);
    EXPECT_EQ(r.mesh.points[4], (Point3{1, 1, 1}));
    EXPECT_EQ(r.mesh.tets, (std::vector<Tet>{{0, 1, 2, 3}, {1, 2, 3, 4}}));
    EXPECT_EQ(r.skipped_elements, 3u);  // one edge, two triangles
}

// A prism is 6 vertices and a reference: skipped whole, the tetrahedron after it read as written.
TEST(Medit, PrismsAreSkippedWhole) {
    const ReadResult r = read_medit(
        "MeshVersionFormatted 2\nDimension 3\nVertices\n6\n0 0 0 0\n1 0 0 0\n0 1 0 0\n"
        "0 0 1 0\n1 1 0 0\n1 0 1 0\nPrisms\n2\n1 2 3 4 5 6 9\n2 3 4 5 6 1 9\n"
        "Tetrahedra\n1\n1 2 3 4 7\nEnd\n",
        "p.mesh");
    EXPECT_EQ(r.mesh.points.size(), 6u);
    EXPECT_EQ(r.mesh.tets, (std::vector<Tet>{{0, 1, 2, 3}}));
    EXPECT_EQ(r.mesh.labels, (std::vector<std::int32_t>{7}));
    EXPECT_EQ(r.skipped_elements, 2u);
}

// Every other MEDIT keyword is read past whole, its entry's size written here from the format
// (vertices then a reference for elements; the index lists and real lists by their own
// layout): two entries of it, then a tetrahedron that must read as written. One value short or
// over (mutant 84: a hexahedron as 8 values) reads the rest of the file out of step.
TEST(Medit, EveryOtherKindIsSkippedWhole) {
    struct Kind {
        const char* keyword;
        int values;
        bool element;
    };
    const Kind kinds[] = {{"Edges", 2 + 1, true},
                          {"Triangles", 3 + 1, true},
                          {"Quadrilaterals", 4 + 1, true},
                          {"Pyramids", 5 + 1, true},
                          {"Prisms", 6 + 1, true},
                          {"Hexahedra", 8 + 1, true},
                          {"EdgesP2", 3 + 1, true},
                          {"TrianglesP2", 6 + 1, true},
                          {"QuadrilateralsQ2", 9 + 1, true},
                          {"HexahedraQ2", 27 + 1, true},
                          {"Corners", 1, false},
                          {"RequiredVertices", 1, false},
                          {"Ridges", 1, false},
                          {"RequiredEdges", 1, false},
                          {"RequiredTriangles", 1, false},
                          {"RequiredQuadrilaterals", 1, false},
                          {"RequiredTetrahedra", 1, false},
                          {"NormalAtVertices", 2, false},
                          {"TangentAtVertices", 2, false},
                          {"NormalAtTriangleVertices", 3, false},
                          {"NormalAtQuadrilateralVertices", 3, false},
                          {"Normals", 3, false},
                          {"Tangents", 3, false}};
    std::string head = "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n";
    head += "0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n";
    for (const Kind& k : kinds) {
        SCOPED_TRACE(k.keyword);
        const bool reals =
            std::string(k.keyword) == "Normals" || std::string(k.keyword) == "Tangents";
        std::string text = head;
        (text += k.keyword) += "\n2\n";
        for (int e = 0; e < 2; ++e) {
            for (int i = 0; i < k.values; ++i) {
                if (i > 0) text += ' ';
                text += reals ? "0.5" : "1";
            }
            text += '\n';
        }
        text += "Tetrahedra\n1\n4 3 2 1 7\nEnd\n";
        const ReadResult r = read_medit(text, "k.mesh");
        EXPECT_EQ(r.mesh.tets, (std::vector<Tet>{{3, 2, 1, 0}}));
        EXPECT_EQ(r.mesh.labels, (std::vector<std::int32_t>{7}));
        EXPECT_EQ(r.skipped_elements, k.element ? 2u : 0u);
    }
}

TEST(Medit, TetrahedraBeforeVerticesAndFreeFormat) {
    const ReadResult r = read_medit(
        "MeshVersionFormatted 1 Dimension 3 Tetrahedra 1 4 3 2 1 0\r\n"
        "Vertices 4 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1 0 End trailing text is ignored",
        "f.mesh");
    EXPECT_EQ(r.mesh.tets, (std::vector<Tet>{{3, 2, 1, 0}}));
}

TEST(MeditErrors, MissingEndUnknownKeywordBadIndexDimension) {
    auto reading = [](std::string text) {
        return [text = std::move(text)] { read_medit(text, "m.mesh"); };
    };
    const std::string verts = "MeshVersionFormatted 2\nDimension 3\nVertices\n1\n0 0 0 0\n";
    EXPECT_TRUE(fails_with(reading(verts), 5, "missing End keyword"));
    EXPECT_TRUE(fails_with(reading(verts + "Hexagons 0\nEnd\n"), 6, "unknown keyword 'Hexagons'"));
    EXPECT_TRUE(fails_with(reading(verts + "Tetrahedra\n1\n1 1 1 0 0\nEnd\n"), 8,
                           "tetrahedron 1 references unknown vertex 0 (there are 1)"));
    EXPECT_TRUE(fails_with(reading("MeshVersionFormatted 2\nDimension 2\n"), 2,
                           "only 3-D meshes are supported (Dimension 2)"));
    EXPECT_TRUE(fails_with(reading(verts + "Triangles 1\n1 1 1\nEnd\n"), 8, "bad Triangles 'End'"));
    EXPECT_TRUE(fails_with(reading("Vertices 999999999\n0 0 0 0\nEnd\n"), 1,
                           "vertex count 999999999 is more than the rest"));
}

// A MEDIT reference is a 32-bit integer: 2^31 is refused, not wrapped to -2^31 (mutant 58).
TEST(MeditErrors, ReferenceOutside32Bits) {
    const std::string verts =
        "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n";
    EXPECT_TRUE(fails_with(
        [&] { read_medit(verts + "Tetrahedra\n1\n1 2 3 4 2147483648\nEnd\n", "r.mesh"); }, 11,
        "tetrahedron reference '2147483648' does not fit in 32 bits"));
    EXPECT_EQ(read_medit(verts + "Tetrahedra\n1\n1 2 3 4 2147483647\nEnd\n", "r.mesh").mesh.labels,
              (std::vector<std::int32_t>{2147483647}));
}

TEST(ReadMesh, FileLevelErrorsAreLineZero) {
    EXPECT_TRUE(fails_with([] { read_mesh(data_path("meshes/README.md")); }, 0,
                           "unknown mesh file extension 'md'"));
    EXPECT_TRUE(
        fails_with([] { read_mesh(data_path("io-tests/no_such_file.vtu")); }, 0, "cannot open"));
    EXPECT_TRUE(fails_with([] { read_mesh(data_path("meshes")); }, 0, "unknown mesh file"));
    EXPECT_TRUE(
        fails_with([] { read_mesh(data_path("io-tests/no_such_pair.node")); }, 0, "cannot open"));
}

TEST(ReadMesh, ExtensionIsCaseInsensitiveAndErrorsCarryThePath) {
    const std::string path = data_path("io-tests/no_such_file.MSH");
    try {
        read_mesh(path);
        FAIL() << "no exception";
    } catch (const ParseError& e) {
        EXPECT_EQ(e.file(), path);
        EXPECT_NE(e.problem().find("cannot open"), std::string::npos);
    }
}

}  // namespace
}  // namespace cautery
