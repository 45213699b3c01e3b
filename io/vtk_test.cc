// Legacy VTK reader: ASCII and BINARY, classic and 5.x cell layouts, the data sections it
// skips, removed_at as SCALARS or FIELD array, and its error reports.
#include "io/vtk.h"

#include <gtest/gtest.h>

#include <string>

#include "io/mesh_io.h"
#include "io/test_helpers.h"

namespace cautery {
namespace {

using testing::data_path;
using testing::fails_with;
using Tet = std::array<std::uint32_t, 4>;

const std::string kHead = "# vtk DataFile Version 3.0\ntitle\nASCII\nDATASET UNSTRUCTURED_GRID\n";
const std::string kPoints = "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\n";  // lines 5-6

auto reading(std::string text) {
    return [text = std::move(text)] { read_vtk(text, "t.vtk"); };
}

TEST(Vtk, AsciiMixedCellsWithData) {
    const ReadResult r = read_mesh(data_path("io-tests/mixed_cells.vtk"));
    EXPECT_EQ(r.format, "vtk-ascii");
    ASSERT_EQ(r.mesh.points.size(), 5u);
    EXPECT_EQ(r.mesh.points[4], (Point3{1, 1, 1}));
    EXPECT_EQ(r.mesh.tets, (std::vector<Tet>{{0, 1, 2, 3}, {1, 2, 3, 4}}));
    EXPECT_EQ(r.skipped_elements, 2u);                                 // a triangle and a vertex
    EXPECT_EQ(r.mesh.removed_at, (std::vector<std::int32_t>{-1, 7}));  // tets only
}

TEST(Vtk, BinaryFromAnIndependentWriter) {
    const ReadResult r = read_mesh(data_path("io-tests/mixed_cells_binary.vtk"));
    EXPECT_EQ(r.format, "vtk-binary");
    ASSERT_EQ(r.mesh.points.size(), 5u);
    EXPECT_EQ(r.mesh.points[3], (Point3{0, 0, 1}));
    EXPECT_EQ(r.mesh.tets, (std::vector<Tet>{{0, 1, 2, 3}, {1, 2, 3, 4}}));
    EXPECT_EQ(r.skipped_elements, 1u);
    EXPECT_EQ(r.mesh.removed_at, (std::vector<std::int32_t>{-1, 7}));
}

TEST(Vtk, Version51OffsetsMetadataAndFieldRemovedAt) {
    const ReadResult r = read_mesh(data_path("io-tests/vtk51_offsets.vtk"));
    EXPECT_EQ(r.mesh.tets, (std::vector<Tet>{{0, 1, 2, 3}, {1, 2, 3, 4}}));
    EXPECT_EQ(r.skipped_elements, 1u);
    EXPECT_EQ(r.mesh.removed_at, (std::vector<std::int32_t>{-1, 4}));
}

TEST(Vtk, LowerCaseKeywordsCrlfAndScalarsWithoutLookupTable) {
    const ReadResult r = read_vtk(
        "# vtk DataFile Version 2.0\r\nt\r\nascii\r\ndataset unstructured_grid\r\n"
        "points 4 double\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n0 0 1\r\ncells 1 5\r\n4 3 2 1 0\r\n"
        "cell_types 1\r\n10\r\npoint_data 4\r\nscalars removed_at int\r\n1 2 3 4\r\n"
        "cell_data 1\r\nscalars removed_at short\r\n12\r\n",
        "crlf.vtk");
    EXPECT_EQ(r.mesh.tets, (std::vector<Tet>{{3, 2, 1, 0}}));
    EXPECT_EQ(r.mesh.removed_at, (std::vector<std::int32_t>{12}));  // the point array ignored
}

TEST(VtkErrors, NotVtkOrWrongDataset) {
    EXPECT_TRUE(fails_with(reading("hello\n"), 1, "not a legacy VTK file"));
    EXPECT_TRUE(fails_with(reading("# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\n"), 4,
                           "unsupported dataset type 'POLYDATA'"));
    EXPECT_TRUE(fails_with(reading("# vtk DataFile Version 3.0\nt\nTEXT\n"), 3,
                           "expected ASCII or BINARY, found 'TEXT'"));
    EXPECT_TRUE(fails_with(reading("# vtk DataFile Version 3.0\n"), 1,
                           "unexpected end of file, expected a title line"));
}

TEST(VtkErrors, TooFewPointValues) {
    EXPECT_TRUE(fails_with(reading(kHead + "POINTS 3 float\n0 0 0 1 0 0\nCELLS 0 0\n"), 7,
                           "expected 9 point coordinate values, found 'CELLS' after 6"));
}

TEST(VtkErrors, CellsSizeMismatch) {
    EXPECT_TRUE(fails_with(reading(kHead + kPoints + "CELLS 1 6\n4 0 1 2 3\nCELL_TYPES 1\n10\n"), 8,
                           "CELLS declares size 6, but its 1 cells hold 5 values"));
    EXPECT_TRUE(fails_with(reading(kHead + kPoints + "CELLS 1 4\n4 0 1 2 3\n"), 8,
                           "cell 0 has 4 points, more than the CELLS size 4 leaves room for"));
    EXPECT_TRUE(fails_with(reading(kHead + kPoints + "CELLS 3 2\n"), 7,
                           "CELLS declares 3 cells in only 2 values"));
}

TEST(VtkErrors, CellReferencesMissingPoint) {
    EXPECT_TRUE(fails_with(
        reading(kHead + kPoints + "CELLS 2 10\n4 0 1 2 3\n4 0 1 2 4\nCELL_TYPES 2\n10\n10\n"), 9,
        "cell 1 references point 4, but there are 4 points"));
}

TEST(VtkErrors, TetraWithThreePoints) {
    EXPECT_TRUE(fails_with(reading(kHead + kPoints + "CELLS 1 4\n3 0 1 2\nCELL_TYPES 1\n10\n"), 10,
                           "cell 0 has type 10 (tetra) but 3 points"));
}

// A tetra is 4 points, not at least 4: a fifth point is a malformed cell, not ignored.
TEST(VtkErrors, TetraWithFivePoints) {
    EXPECT_TRUE(fails_with(reading(kHead + kPoints + "CELLS 1 6\n5 0 1 2 3 0\nCELL_TYPES 1\n10\n"),
                           10, "cell 0 has type 10 (tetra) but 5 points"));
}

TEST(VtkErrors, CellTypesMismatchOrMissing) {
    EXPECT_TRUE(fails_with(reading(kHead + kPoints + "CELLS 1 5\n4 0 1 2 3\nCELL_TYPES 2\n10 10\n"),
                           9, "CELL_TYPES count 2 does not match the 1 cells"));
    EXPECT_TRUE(fails_with(reading(kHead + kPoints + "CELLS 1 5\n4 0 1 2 3\n"), 8,
                           "missing CELL_TYPES section"));
    EXPECT_TRUE(fails_with(reading(kHead), 4, "missing POINTS section"));
    EXPECT_TRUE(fails_with(reading(kHead + "CELLS 0 0\n"), 5, "CELLS before POINTS"));
}

TEST(VtkErrors, CellDataProblems) {
    const std::string mesh = kHead + kPoints + "CELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n";
    EXPECT_TRUE(fails_with(reading(mesh + "CELL_DATA 2\n"), 11,
                           "CELL_DATA count 2 does not match the 1 cells"));
    EXPECT_TRUE(fails_with(reading(mesh + "CELL_DATA 1\nSCALARS removed_at float 1\n"
                                          "LOOKUP_TABLE default\n1.5\n"),
                           12, "removed_at must have an integer type"));
    EXPECT_TRUE(fails_with(reading(mesh + "CELL_DATA 1\nSCALARS removed_at long 1\n"
                                          "LOOKUP_TABLE default\n3000000000\n"),
                           14, "removed_at value 3000000000 of cell 0 does not fit in 32 bits"));
    EXPECT_TRUE(fails_with(reading(mesh + "CELL_DATA 1\nPOLYGONS 1 4\n"), 12,
                           "unknown keyword 'POLYGONS'"));
    EXPECT_TRUE(fails_with(reading(mesh + "VECTORS v float\n"), 11,
                           "VECTORS outside POINT_DATA or CELL_DATA"));
}

TEST(VtkErrors, BinaryTruncatedOrHuge) {
    const std::string head = "# vtk DataFile Version 3.0\nt\nBINARY\nDATASET UNSTRUCTURED_GRID\n";
    EXPECT_TRUE(fails_with(reading(head + "POINTS 1000 float\n" + std::string(12, '\0')), 5,
                           "3000 point coordinate values need 12000 bytes, but only 12 remain"));
    EXPECT_TRUE(fails_with(reading(head + "POINTS 9999999999 double\n"), 5, "too many points"));
    // Two cells in two ints: the first cell (one point) uses both.
    const std::string cells = std::string("\0\0\0\1\0\0\0\0", 8);
    EXPECT_TRUE(fails_with(reading(head + "POINTS 0 float\n\nCELLS 2 2\n" + cells + "\n"), 8,
                           "CELLS size 2 is too small for its 2 cells"));
}

// unsigned_int is unsigned: a binary removed_at of 7 reads as 7, and one of 2^32 - 1 is refused
// as past 32 bits, not read as -1 (alive).
TEST(VtkErrors, BinaryUnsignedIntFieldPast32Bits) {
    const std::string head = "# vtk DataFile Version 3.0\nt\nBINARY\nDATASET UNSTRUCTURED_GRID\n";
    auto be32 = [](std::uint32_t v) {
        return std::string{static_cast<char>(v >> 24), static_cast<char>((v >> 16) & 0xff),
                           static_cast<char>((v >> 8) & 0xff), static_cast<char>(v & 0xff)};
    };
    // Lines 5-11: the cell type 10 is the byte 0x0a, a line break to the scanner.
    const std::string mesh = head + "POINTS 4 float\n" + std::string(48, '\0') + "\nCELLS 1 5\n" +
                             be32(4) + be32(0) + be32(1) + be32(2) + be32(3) + "\nCELL_TYPES 1\n" +
                             be32(10) + "\nCELL_DATA 1\nSCALARS removed_at unsigned_int 1\n" +
                             "LOOKUP_TABLE default\n";
    EXPECT_EQ(read_vtk(mesh + be32(7) + "\n", "u.vtk").mesh.removed_at,
              (std::vector<std::int32_t>{7}));
    EXPECT_TRUE(fails_with(reading(mesh + be32(0xffffffffu) + "\n"), 15,
                           "removed_at value 4294967295 of cell 0 does not fit in 32 bits"));
}

TEST(VtkErrors, AsciiHugeCounts) {
    EXPECT_TRUE(fails_with(reading(kHead + "POINTS 4000000000 float\n0 0 0\n"), 5,
                           "point coordinate count 12000000000 is more than the rest"));
    EXPECT_TRUE(fails_with(reading(kHead + kPoints + "CELLS 1000000 5000000\n4 0 1 2 3\n"), 7,
                           "cell list value count 5000000 is more than the rest"));
}

TEST(VtkErrors, Version5OffsetsOutOfOrder) {
    EXPECT_TRUE(fails_with(reading(kHead + kPoints +
                                   "CELLS 3 4\nOFFSETS vtktypeint64\n0 4\n3\n"
                                   "CONNECTIVITY vtktypeint64\n0 1 2 3\n"),
                           10, "offset 3 out of order"));
    EXPECT_TRUE(fails_with(reading(kHead + kPoints +
                                   "CELLS 2 4\nOFFSETS vtktypeint64\n0 5\n"
                                   "CONNECTIVITY vtktypeint64\n0 1 2 3\n"),
                           11, "the last offset 5 does not match the 4 connectivity values"));
}

}  // namespace
}  // namespace cautery
