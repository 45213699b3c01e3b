// .vtu reader: ascii, inline base64 (both byte orders and header sizes), appended raw and
// base64 data, several pieces, XML leniency (comments, CDATA, quoting), and errors.
#include "io/vtu.h"

#include <gtest/gtest.h>

#include <string>

#include "io/mesh_io.h"
#include "io/test_helpers.h"

namespace cautery {
namespace {

using testing::data_path;
using testing::fails_with;
using Tet = std::array<std::uint32_t, 4>;

// An ascii one-tet file; lines 10-12 hold the three cell arrays, line 13 closes <Cells>.
std::string doc(const std::string& conn, const std::string& offsets, const std::string& types,
                const std::string& after_cells = "") {
    return "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\">\n"
           "<UnstructuredGrid>\n"
           "<Piece NumberOfPoints=\"4\" NumberOfCells=\"1\">\n"
           "<Points>\n"
           "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n"
           "0 0 0 1 0 0 0 1 0 0 0 1\n"
           "</DataArray>\n"
           "</Points>\n"
           "<Cells>\n"
           "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">" +
           conn +
           "</DataArray>\n"
           "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">" +
           offsets +
           "</DataArray>\n"
           "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">" +
           types +
           "</DataArray>\n"
           "</Cells>\n" +
           after_cells +
           "</Piece>\n"
           "</UnstructuredGrid>\n"
           "</VTKFile>\n";
}

auto reading(std::string text) {
    return [text = std::move(text)] { read_vtu(text, "t.vtu"); };
}

void expect_generated_mesh(const std::string& file) {
    SCOPED_TRACE(file);
    const ReadResult r = read_mesh(data_path("io-tests/" + file));
    EXPECT_EQ(r.format, "vtu-binary");
    ASSERT_EQ(r.mesh.points.size(), 5u);
    EXPECT_EQ(r.mesh.points[4], (Point3{1, 1, 1}));
    EXPECT_EQ(r.mesh.tets, (std::vector<Tet>{{0, 1, 2, 3}, {1, 2, 3, 4}}));
    EXPECT_EQ(r.skipped_elements, 1u);
    EXPECT_EQ(r.mesh.removed_at, (std::vector<std::int32_t>{-1, 7}));
}

TEST(Vtu, InlineBigEndianUInt32WithSeparatelyPaddedHeader) {
    expect_generated_mesh("inline_be_uint32.vtu");
}
TEST(Vtu, InlineLittleEndianUInt64) { expect_generated_mesh("inline_le_uint64.vtu"); }
TEST(Vtu, AppendedRaw) { expect_generated_mesh("appended_raw.vtu"); }
TEST(Vtu, AppendedBase64) { expect_generated_mesh("appended_base64.vtu"); }

TEST(Vtu, AsciiDocument) {
    const ReadResult r = read_vtu(doc("3 2 1 0", "4", "10"), "t.vtu");
    EXPECT_EQ(r.format, "vtu-ascii");
    EXPECT_EQ(r.mesh.tets, (std::vector<Tet>{{3, 2, 1, 0}}));
    EXPECT_TRUE(r.mesh.removed_at.empty());
}

TEST(Vtu, LenientXml) {
    const std::string text =
        "<?xml version='1.0' encoding='UTF-8'?>\n<!DOCTYPE VTKFile>\n<!-- a comment -->\n"
        "<VTKFile type='UnstructuredGrid'\n  byte_order = \"LittleEndian\" >\n"
        "<UnstructuredGrid><FieldData><DataArray type=\"Float64\" Name=\"TIME\">0"
        "</DataArray></FieldData>\n"
        "<Piece NumberOfPoints=\"4\" NumberOfCells=\"2\"><PointData/><Points>"
        "<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">"
        "<![CDATA[0 0 0 1 0 0]]> 0 1 0 <!-- split --> 0 0 1</DataArray></Points>\n"
        "<Cells><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 1 2 3 0 1"
        "</DataArray><DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">4 6"
        "</DataArray><DataArray type=\"Int8\" Name=\"types\" format=\"ascii\">10 3</DataArray>"
        "</Cells><CellData><DataArray type=\"Float64\" Name=\"quality\">1 2</DataArray>"
        "<DataArray type=\"Int64\" Name=\"removed_at\" format=\"ascii\">-1 5</DataArray>"
        "</CellData></Piece></UnstructuredGrid></VTKFile>\n";
    const ReadResult r = read_vtu(text, "lenient.vtu");
    EXPECT_EQ(r.mesh.points.size(), 4u);
    EXPECT_EQ(r.mesh.tets, (std::vector<Tet>{{0, 1, 2, 3}}));
    EXPECT_EQ(r.skipped_elements, 1u);
    EXPECT_EQ(r.mesh.removed_at, (std::vector<std::int32_t>{-1}));
}

TEST(Vtu, PiecesAreConcatenated) {
    const std::string piece_a =
        "<Piece NumberOfPoints=\"4\" NumberOfCells=\"1\"><Points><DataArray type=\"Float64\" "
        "NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0 0 0 1</DataArray></Points>"
        "<Cells><DataArray type=\"Int32\" Name=\"connectivity\">0 1 2 3</DataArray>"
        "<DataArray type=\"Int32\" Name=\"offsets\">4</DataArray>"
        "<DataArray type=\"UInt8\" Name=\"types\">10</DataArray></Cells>";
    const std::string text =
        "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid>" + piece_a +
        "<CellData><DataArray type=\"Int32\" Name=\"removed_at\">3</DataArray></CellData>"
        "</Piece>" +
        piece_a + "</Piece></UnstructuredGrid></VTKFile>";
    const ReadResult r = read_vtu(text, "pieces.vtu");
    EXPECT_EQ(r.mesh.points.size(), 8u);
    EXPECT_EQ(r.mesh.tets, (std::vector<Tet>{{0, 1, 2, 3}, {4, 5, 6, 7}}));
    EXPECT_EQ(r.mesh.removed_at, (std::vector<std::int32_t>{3, -1}));  // alive where absent
}

TEST(VtuErrors, BadBase64) {
    const std::string text =
        "<VTKFile type=\"UnstructuredGrid\">\n<UnstructuredGrid>\n"
        "<Piece NumberOfPoints=\"0\" NumberOfCells=\"1\">\n<Cells>\n"
        "<DataArray type=\"Int32\" Name=\"offsets\" format=\"binary\">\n"
        "  EAAAAAAAAAA\n  AAA*AAAA\n</DataArray>\n";
    EXPECT_TRUE(fails_with(reading(text + "</Cells></Piece></UnstructuredGrid></VTKFile>"), 7,
                           "invalid base64 character '*' in DataArray 'offsets'"));
}

TEST(VtuErrors, OtherCompressorsAreRefused) {
    EXPECT_TRUE(fails_with(reading("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" "
                                   "compressor=\"vtkLZ4DataCompressor\">\n"),
                           2,
                           "unsupported compressor 'vtkLZ4DataCompressor' (only "
                           "vtkZLibDataCompressor is read)"));
}

TEST(VtuErrors, MalformedXml) {
    EXPECT_TRUE(fails_with(reading("<VTKFile type=\"UnstructuredGrid\">\n<UnstructuredGrid>\n"
                                   "<Piece NumberOfPoints=\"0\" NumberOfCells=\"0\">\n"
                                   "<Points>\n</Cells>\n"),
                           5, "mismatched </Cells>, expected </Points>"));
    EXPECT_TRUE(fails_with(reading("<VTKFile type=\"UnstructuredGrid\">\n<!-- open\n\n"), 2,
                           "unterminated comment"));
    EXPECT_TRUE(fails_with(reading("<VTKFile type=\"UnstructuredGrid\">\n<Piece Number\n"), 2,
                           "expected '=' after attribute Number"));
    EXPECT_TRUE(
        fails_with(reading("<html>\n</html>\n"), 1, "not a VTK XML file (root element <html>)"));
    EXPECT_TRUE(fails_with(reading(""), 1, "not a VTK XML file (no <VTKFile>)"));
}

TEST(VtuErrors, TruncatedDocument) {
    const std::string full = doc("0 1 2 3", "4", "10");
    EXPECT_TRUE(fails_with(reading(full.substr(0, full.find("</Cells>"))), 13,
                           "unexpected end of file inside <Cells>"));
}

TEST(VtuErrors, WrongDatasetType) {
    EXPECT_TRUE(fails_with(reading("<VTKFile type=\"PolyData\">\n"), 1,
                           "unsupported VTK XML type 'PolyData' (only UnstructuredGrid)"));
}

TEST(VtuErrors, ValueCounts) {
    EXPECT_TRUE(fails_with(reading(doc("0 1 2", "4", "10")), 10,
                           "DataArray 'connectivity' has 3 values, expected 4"));
    EXPECT_TRUE(fails_with(reading(doc("0 1 2 3", "4", "10 10")), 12,
                           "DataArray 'types' has more than 1 values"));
    EXPECT_TRUE(fails_with(reading(doc("0 1 2", "3", "10")), 12,
                           "cell 0 has type 10 (tetra) but 3 points"));
}

TEST(VtuErrors, ConnectivityOutOfRange) {
    EXPECT_TRUE(fails_with(reading(doc("0 1 2\n4", "4", "10")), 11,
                           "connectivity refers to point 4, but the piece has 4 points"));
}

TEST(VtuErrors, RemovedAtMustBeInteger) {
    EXPECT_TRUE(fails_with(
        reading(doc("0 1 2 3", "4", "10",
                    "<CellData>\n<DataArray type=\"Float32\" Name=\"removed_at\">1</DataArray>\n"
                    "</CellData>\n")),
        15, "removed_at must have an integer type"));
}

TEST(VtuErrors, BinaryHeaderDisagrees) {
    // Header 100 bytes (UInt32, little-endian), then 4 bytes of data.
    const std::string text =
        "<VTKFile type=\"UnstructuredGrid\" byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n"
        "<Piece NumberOfPoints=\"0\" NumberOfCells=\"1\">\n<Cells>\n"
        "<DataArray type=\"Int32\" Name=\"offsets\" format=\"binary\">ZAAAAAQAAAA=</DataArray>\n"
        "</Cells></Piece></UnstructuredGrid></VTKFile>";
    EXPECT_TRUE(fails_with(reading(text), 5,
                           "DataArray 'offsets' header announces 100 bytes, but 4 follow"));
}

TEST(VtuErrors, HugeCountsWithTinyData) {
    const std::string text =
        "<VTKFile type=\"UnstructuredGrid\">\n<UnstructuredGrid>\n"
        "<Piece NumberOfPoints=\"4000000000\" NumberOfCells=\"0\">\n<Points>\n"
        "<DataArray type=\"Float64\" NumberOfComponents=\"3\">0 0 0</DataArray>\n"
        "</Points></Piece></UnstructuredGrid></VTKFile>";
    EXPECT_TRUE(
        fails_with(reading(text), 5, "DataArray 'Points' has 3 values, expected 12000000000"));
    const std::string binary =
        "<VTKFile type=\"UnstructuredGrid\" header_type=\"UInt64\">\n<UnstructuredGrid>\n"
        "<Piece NumberOfPoints=\"0\" NumberOfCells=\"1000000000000\">\n<Cells>\n"
        "<DataArray type=\"Int64\" Name=\"offsets\" format=\"binary\">AAAAAAAAAIA=</DataArray>\n"
        "</Cells></Piece></UnstructuredGrid></VTKFile>";
    EXPECT_TRUE(fails_with(reading(binary), 5, "header announces 9223372036854775808 bytes"));
}

TEST(VtuErrors, MissingPiecesAndArrays) {
    EXPECT_TRUE(fails_with(reading("<VTKFile type=\"UnstructuredGrid\">\n</VTKFile>\n"), 3,
                           "missing <UnstructuredGrid>"));
    EXPECT_TRUE(fails_with(reading("<VTKFile type=\"UnstructuredGrid\">\n<UnstructuredGrid>\n"
                                   "<Piece NumberOfPoints=\"3\">\n"),
                           3, "<Piece> lacks attribute NumberOfCells"));
    EXPECT_TRUE(fails_with(reading("<VTKFile type=\"UnstructuredGrid\">\n<UnstructuredGrid>\n"
                                   "<Piece NumberOfPoints=\"0\" NumberOfCells=\"1\">\n"
                                   "</Piece></UnstructuredGrid></VTKFile>"),
                           3, "<Cells> lacks the DataArray 'offsets'"));
    EXPECT_TRUE(fails_with(reading("<VTKFile type=\"UnstructuredGrid\">\n<UnstructuredGrid>\n"
                                   "<Piece NumberOfPoints=\"0\" NumberOfCells=\"1\">\n<Cells>\n"
                                   "<DataArray type=\"Int32\" Name=\"offsets\" format=\"appended\""
                                   " offset=\"0\"/>\n"
                                   "</Cells></Piece></UnstructuredGrid></VTKFile>"),
                           5, "refers to appended data, but there is no <AppendedData>"));
}

TEST(VtuErrors, AppendedArraysMayNotShareData) {
    // Three pieces whose points all sit at offset 0 of the same 28 appended bytes.
    std::string piece =
        "<Piece NumberOfPoints=\"1\" NumberOfCells=\"0\"><Points><DataArray type=\"Float64\" "
        "NumberOfComponents=\"3\" format=\"appended\" offset=\"0\"/></Points></Piece>\n";
    std::string text =
        "<VTKFile type=\"UnstructuredGrid\" byte_order=\"LittleEndian\">\n"
        "<UnstructuredGrid>\n" +
        piece + piece + piece + "</UnstructuredGrid>\n<AppendedData encoding=\"raw\">_";
    text += std::string("\x18\0\0\0", 4) + std::string(24, '\0') + "</AppendedData></VTKFile>";
    const ReadResult one = read_vtu(text.substr(0, text.find(piece) + piece.size()) +
                                        text.substr(text.find("</UnstructuredGrid>")),
                                    "one.vtu");
    EXPECT_EQ(one.mesh.points.size(), 1u);
    EXPECT_EQ(one.format, "vtu-binary");
    EXPECT_TRUE(fails_with(reading(text), 4, "appended arrays overlap or overrun the data"));
}

}  // namespace
}  // namespace cautery
