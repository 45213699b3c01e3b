// Gmsh reader: the three ASCII dialects, the sections it skips, non-contiguous node ids,
// CRLF, and its error reports (line and message) for broken files.
#include "io/gmsh.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "io/mesh_io.h"
#include "io/test_helpers.h"

namespace cautery {
namespace {

using testing::data_path;
using testing::fails_with;
using Tet = std::array<std::uint32_t, 4>;

const std::string kHead = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";  // lines 1-3
const std::string kFourNodes =
    "$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n$EndNodes\n";  // lines 4-10

auto reading(std::string text) {
    return [text = std::move(text)] { read_gmsh(text, "t.msh"); };
}

TEST(Gmsh, V22SkipsSectionsAndMapsSparseIds) {
    const ReadResult r = read_mesh(data_path("io-tests/gmsh22_mixed.msh"));  // CRLF file
    EXPECT_EQ(r.format, "gmsh-2.2");
    ASSERT_EQ(r.mesh.points.size(), 5u);
    EXPECT_EQ(r.mesh.points[4], (Point3{1, 1, 1}));  // node 30
    EXPECT_EQ(r.mesh.tets, (std::vector<Tet>{{0, 1, 2, 3}, {1, 2, 3, 4}}));
    EXPECT_EQ(r.skipped_elements, 3u);  // a point, a line, a triangle
    EXPECT_TRUE(r.mesh.removed_at.empty());
}

TEST(Gmsh, V41ParametricNodesAndMixedBlocks) {
    const ReadResult r = read_mesh(data_path("io-tests/gmsh41_parametric.msh"));
    EXPECT_EQ(r.format, "gmsh-4.1");
    ASSERT_EQ(r.mesh.points.size(), 5u);
    EXPECT_EQ(r.mesh.points[1], (Point3{1, 0, 0}));  // tag 300, parametric (u, v) dropped
    EXPECT_EQ(r.mesh.tets, (std::vector<Tet>{{0, 1, 2, 3}, {1, 2, 3, 4}}));
    EXPECT_EQ(r.skipped_elements, 1u);
}

TEST(Gmsh, LegacyWithOtherElements) {
    const ReadResult r = read_gmsh(
        "$NOD\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n$ENDNOD\n"
        "$ELM\n3\n1 2 1 1 3 1 2 3\n2 4 1 1 4 4 3 2 1\n3 15 1 1 1 4\n$ENDELM\n",
        "l.msh");
    EXPECT_EQ(r.format, "gmsh-legacy");
    EXPECT_EQ(r.mesh.tets, (std::vector<Tet>{{3, 2, 1, 0}}));
    EXPECT_EQ(r.skipped_elements, 2u);
}

TEST(Gmsh, VersionTwoWithoutMinorAndTrailingBlanks) {
    const ReadResult r = read_gmsh("$MeshFormat\n2 0 8\n$EndMeshFormat\n" + kFourNodes +
                                       "$Elements  \n1\n7 4 0 1 2 3 4   \n$EndElements",
                                   "t.msh");
    EXPECT_EQ(r.mesh.tets, (std::vector<Tet>{{0, 1, 2, 3}}));
}

// Every Lagrange tetrahedron Gmsh numbers (types 4, 11, 29-31, 71-75: orders 1 to 10) is a tet,
// read by its four corners: its node count is the tetrahedral number (p+1)(p+2)(p+3)/6, worked
// out here from the order, not read from the reader's table. Type 31 (order 5, 56 nodes) taken
// as another element would be skipped silently, its tets lost (mutant 80).
TEST(Gmsh, EveryLagrangeTetTypeIsReadByItsCorners) {
    const std::vector<std::pair<int, int>> types = {{4, 1},  {11, 2}, {29, 3}, {30, 4}, {31, 5},
                                                    {71, 6}, {72, 7}, {73, 8}, {74, 9}, {75, 10}};
    for (const auto& [type, order] : types) {
        SCOPED_TRACE(::testing::Message() << "type " << type << " order " << order);
        const int n = (order + 1) * (order + 2) * (order + 3) / 6;
        const std::string count = std::to_string(n), kind = std::to_string(type);
        std::string points = count;  // the corners of the unit tet, then the others inside
        points += "\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n";
        std::string ids;
        for (int i = 5; i <= n; ++i) (points += std::to_string(i)) += " 0.25 0.25 0.25\n";
        for (int i = 1; i <= n; ++i) (ids += ' ') += std::to_string(i);
        std::string text = kHead;
        ((((text += "$Nodes\n") += points) += "$EndNodes\n$Elements\n1\n1 ") += kind) += " 2 8 3";
        (text += ids) += "\n$EndElements\n";
        const ReadResult r = read_gmsh(text, "t.msh");
        EXPECT_EQ(r.mesh.tets, (std::vector<Tet>{{0, 1, 2, 3}}));
        EXPECT_EQ(r.mesh.labels, (std::vector<std::int32_t>{8}));
        EXPECT_EQ(r.skipped_elements, 0u);
        EXPECT_EQ(r.higher_order_tets, order > 1 ? 1u : 0u);
        // The legacy dialect names the node count: the same tet, and one node short is refused
        // at the element's line (after $NOD, the count, n nodes, $ENDNOD, $ELM and the count).
        std::string legacy = "$NOD\n";
        ((((legacy += points) += "$ENDNOD\n$ELM\n1\n1 ") += kind) += " 8 3 ");
        std::string whole = legacy, cut = legacy;
        ((whole += count) += ids) += "\n$ENDELM\n";
        ((cut += std::to_string(n - 1)) += ids.substr(0, ids.find_last_of(' '))) += "\n$ENDELM\n";
        const ReadResult l = read_gmsh(whole, "l.msh");
        EXPECT_EQ(l.mesh.tets, (std::vector<Tet>{{0, 1, 2, 3}}));
        EXPECT_EQ(l.skipped_elements, 0u);
        std::string why = "tetrahedron 1 (type ";
        ((((why += kind) += ") has ") += std::to_string(n - 1)) += " nodes, expected ") += count;
        EXPECT_TRUE(fails_with(reading(cut), static_cast<std::size_t>(n) + 6, why));
    }
}

TEST(GmshErrors, Truncated) {
    EXPECT_TRUE(fails_with(reading(kHead + kFourNodes + "$Elements\n2\n1 4 2 0 1 1 2 3 4\n"), 13,
                           "unexpected end of file, expected element id"));
    EXPECT_TRUE(fails_with(reading(kHead + kFourNodes + "$Elements\n1\n1 4 2 0 1 1 2 3 4\n"), 13,
                           "unexpected end of file, expected $EndElements"));
    // Cut inside the node block: fewer bytes left than 3 nodes need.
    EXPECT_TRUE(fails_with(reading(kHead + "$Nodes\n3\n1 0 0 0\n2 1 0 0\n"), 5,
                           "node count 3 is more than the rest of the file can hold"));
}

TEST(GmshErrors, BadNumber) {
    EXPECT_TRUE(fails_with(reading(kHead + "$Nodes\n2\n1 0 0 0\n2 1.0.0 0 0\n$EndNodes\n"), 7,
                           "bad x coordinate '1.0.0'"));
}

TEST(GmshErrors, UnknownNode) {
    EXPECT_TRUE(fails_with(reading(kHead + kFourNodes +
                                   "$Elements\n2\n1 4 2 0 1 1 2 3 4\n2 4 2 0 1 1 2 3 999\n"
                                   "$EndElements\n"),
                           14, "element 2 references unknown node 999"));
}

TEST(GmshErrors, FewerNodesThanDeclared) {
    EXPECT_TRUE(fails_with(reading(kHead + "$Nodes\n3\n1 0 0 0\n2 0 0 0\n$EndNodes\n"), 8,
                           "$EndNodes after 2 nodes, but 3 were declared"));
}

TEST(GmshErrors, MoreNodesThanDeclared) {
    EXPECT_TRUE(fails_with(reading(kHead + "$Nodes\n1\n1 0 0 0\n2 0 0 0\n$EndNodes\n"), 7,
                           "expected $EndNodes after 1 nodes, found '2'"));
}

TEST(GmshErrors, HugeCountInTinyFile) {
    EXPECT_TRUE(fails_with(reading(kHead + "$Nodes\n99999999999\n1 0 0 0\n"), 5,
                           "node count 99999999999 is more than the rest of the file can hold"));
    EXPECT_TRUE(fails_with(reading(kHead + kFourNodes + "$Elements\n4000000000\n"), 12,
                           "element count 4000000000 is more than"));
}

TEST(GmshErrors, MissingElementsSection) {
    EXPECT_TRUE(fails_with(reading(kHead + kFourNodes), 10, "missing $Elements section"));
    EXPECT_TRUE(fails_with(reading("$NOD\n1\n1 0 0 0\n$ENDNOD\n"), 4, "missing $ELM section"));
    EXPECT_TRUE(fails_with(reading(kHead), 3, "missing $Nodes section"));
}

TEST(GmshErrors, MissingAndExtraFields) {
    EXPECT_TRUE(
        fails_with(reading(kHead + "$Nodes\n1\n1 0 0\n$EndNodes\n"), 6, "missing z coordinate"));
    EXPECT_TRUE(fails_with(
        reading(kHead + kFourNodes + "$Elements\n1\n1 4 2 0 1 1 2 3 4 5\n$EndElements\n"), 13,
        "unexpected '5' after tetrahedron nodes"));
}

TEST(GmshErrors, DuplicateAndNonPositiveNodeIds) {
    EXPECT_TRUE(fails_with(reading(kHead + "$Nodes\n2\n7 0 0 0\n7 1 0 0\n$EndNodes\n"), 7,
                           "duplicate node id 7"));
    EXPECT_TRUE(fails_with(reading(kHead + "$Nodes\n1\n0 0 0 0\n$EndNodes\n"), 6,
                           "node id 0 must be positive"));
}

TEST(GmshErrors, UnsupportedFormats) {
    EXPECT_TRUE(fails_with(reading("$MeshFormat\n2.2 2 8\n"), 2, "bad file type 2"));
    EXPECT_TRUE(fails_with(reading("$MeshFormat\n2.2 1 4\n"), 2, "unsupported data size 4"));
    EXPECT_TRUE(fails_with(reading("$MeshFormat\n2.2 1 8\n"), 2,
                           "unexpected end of file in binary endianness check"));
    EXPECT_TRUE(fails_with(reading("$MeshFormat\n3.0 0 8\n$EndMeshFormat\n"), 2,
                           "unsupported Gmsh format version '3.0'"));
    EXPECT_TRUE(fails_with(reading("$MeshFormat\n4 0 8\n$EndMeshFormat\n"), 2,
                           "unsupported Gmsh format version '4'"));
}

TEST(GmshErrors, UnclosedSectionAndStrayText) {
    EXPECT_TRUE(
        fails_with(reading(kHead + "$Foo\nbar\n"), 4, "section $Foo is not closed (no $EndFoo)"));
    EXPECT_TRUE(fails_with(reading(kHead + "\n\nhello\n"), 6,
                           "expected a section header like $Nodes, found 'hello'"));
    EXPECT_TRUE(fails_with(reading(kFourNodes), 1, "missing $MeshFormat before $Nodes"));
}

TEST(GmshErrors, NegativeOverflowingAndNonFiniteNumbers) {
    EXPECT_TRUE(fails_with(reading(kHead + "$Nodes\n-5\n"), 5, "negative node count '-5'"));
    EXPECT_TRUE(fails_with(reading(kHead + "$Nodes\n1\n99999999999999999999 0 0 0\n$EndNodes\n"), 6,
                           "node id '99999999999999999999' is out of range"));
    EXPECT_TRUE(fails_with(reading(kHead + "$Nodes\n1\n1 nan 0 0\n$EndNodes\n"), 6,
                           "non-finite x coordinate 'nan'"));
    EXPECT_TRUE(fails_with(reading(kHead + "$Nodes\n1\n1 1e999 0 0\n$EndNodes\n"), 6,
                           "x coordinate '1e999' is out of range"));
}

// A tag is a 32-bit integer: one past it is refused, not wrapped (4294967297 read as 1 would
// silently merge regions 1 and 2^32 + 1; mutant 58). The largest and smallest fit.
TEST(GmshErrors, TagsOutside32BitsAreRefused) {
    const auto tet = [](const std::string& tags) {
        return kHead + kFourNodes + "$Elements\n1\n1 4 2 " + tags + " 1 2 3 4\n$EndElements\n";
    };
    EXPECT_TRUE(
        fails_with(reading(tet("4294967297 1")), 13, "tag '4294967297' does not fit in 32 bits"));
    EXPECT_TRUE(
        fails_with(reading(tet("1 -2147483649")), 13, "tag '-2147483649' does not fit in 32 bits"));
    const ReadResult r = read_gmsh(tet("2147483647 -2147483648"), "t.msh");
    EXPECT_EQ(r.mesh.labels, (std::vector<std::int32_t>{2147483647}));
    EXPECT_EQ(r.mesh.entities, (std::vector<std::int32_t>{-2147483648}));
}

// A section given twice, or out of order, is refused at its own header's line (the line read
// when the section was met), not at the line after it (mutant 82).
TEST(GmshErrors, RepeatedAndMisplacedSectionsNameTheirHeaderLine) {
    const std::string tet = "$Elements\n1\n1 4 0 1 2 3 4\n$EndElements\n";  // 4 lines
    EXPECT_TRUE(fails_with(reading(kHead + kFourNodes + tet + tet), 15,
                           "second element section $Elements"));
    EXPECT_TRUE(
        fails_with(reading(kHead + kFourNodes + kFourNodes), 11, "second node section $Nodes"));
    EXPECT_TRUE(fails_with(reading(kHead + kHead), 4, "second $MeshFormat section"));
    EXPECT_TRUE(fails_with(reading(kHead + tet), 4, "$Elements before the node section"));
    EXPECT_TRUE(fails_with(reading("\n" + kFourNodes), 2, "missing $MeshFormat before $Nodes"));
}

TEST(GmshErrors, LegacyTetWithThreeNodes) {
    EXPECT_TRUE(fails_with(reading("$NOD\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$ENDNOD\n"
                                   "$ELM\n1\n1 4 1 1 3 1 2 3\n$ENDELM\n"),
                           9, "tetrahedron 1 (type 4) has 3 nodes, expected 4"));
}

TEST(GmshErrors, V41BlockTotals) {
    const std::string head = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
    EXPECT_TRUE(fails_with(reading(head + "$Nodes\n1 3 1 3\n0 1 0 2\n1\n2\n0 0 0\n1 0 0\n"
                                          "$EndNodes\n"),
                           11, "entity blocks hold 2 nodes, but the header declares 3"));
    EXPECT_TRUE(fails_with(reading(head + "$Nodes\n1 1 1 1\n0 1 0 2\n"), 6,
                           "node blocks hold more than the 1 nodes declared"));
    EXPECT_TRUE(fails_with(reading(head + "$Nodes\n1 1 1 1\n0 1 0 1\n1\n0 0 0\n$EndNodes\n"
                                          "$Elements\n1 1 1 1\n3 1 4 1\n1 1 1 1 2\n"
                                          "$EndElements\n"),
                           13, "element 1 references unknown node 2"));
}

}  // namespace
}  // namespace cautery
