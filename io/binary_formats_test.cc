// The binary paths: Gmsh binary 2.2 and 4.1 in both byte orders, and .vtu data in every
// encoding with and without vtkZLibDataCompressor, written by io/ and read back; then hostile
// variants of them (wrong endianness check, cut files, lying headers, broken zlib data), which
// must fail with the file, its line, the byte offset where binary, and the problem.
#include <gtest/gtest.h>

#include <string>

#include "io/binary_codec.h"
#include "io/mesh_io.h"
#include "io/test_helpers.h"

namespace cautery {
namespace {

using testing::data_path;
using testing::fails_with;
using testing::same_mesh;

MeshData two_regions() { return read_mesh(data_path("io-tests/external/gmsh_two_22.msh")).mesh; }

std::vector<GmshWriteOptions> every_gmsh_variant() {
    std::vector<GmshWriteOptions> v;
    for (const auto version : {GmshWriteOptions::Version::k22, GmshWriteOptions::Version::k41})
        for (const bool binary : {false, true})
            for (const bool big : {false, true})
                if (binary || !big) v.push_back({version, binary, big});
    return v;
}

TEST(GmshBinary, EveryVariantRoundTrips) {
    MeshData m = two_regions();
    m.removed_at.assign(m.tets.size(), -1);
    m.removed_at[3] = 0;  // one removed tet: not written
    MeshData want = m;
    want.removed_at.clear();
    want.tets.erase(want.tets.begin() + 3);
    want.labels.erase(want.labels.begin() + 3);
    want.entities.erase(want.entities.begin() + 3);
    for (const GmshWriteOptions& o : every_gmsh_variant()) {
        const bool v41 = o.version == GmshWriteOptions::Version::k41;
        SCOPED_TRACE(std::string(v41 ? "4.1" : "2.2") + (o.binary ? " binary" : "") +
                     (o.big_endian ? " big-endian" : ""));
        const std::string text = to_gmsh(m, o);
        const ReadResult r = read_gmsh(text, "t.msh");
        EXPECT_EQ(r.format,
                  std::string(v41 ? "gmsh-4.1" : "gmsh-2.2") + (o.binary ? "-binary" : ""));
        EXPECT_TRUE(same_mesh(r.mesh, want));
    }
}

// 4.1 ties physical groups to entities: an entity with tets of two labels is split, the labels
// survive, the first (entity, label) pair keeps the entity's tag.
TEST(GmshBinary, V41SplitsAnEntityOfSeveralLabels) {
    MeshData m = two_regions();
    for (std::size_t t = 0; t < m.tets.size(); ++t) m.entities[t] = 1;
    const ReadResult r = read_gmsh(to_gmsh(m, {GmshWriteOptions::Version::k41, true, false}), "t");
    EXPECT_EQ(r.mesh.labels, m.labels);
    for (std::size_t t = 0; t < m.tets.size(); ++t)
        EXPECT_EQ(r.mesh.entities[t], m.labels[t] == m.labels[0] ? 1 : 2) << t;
}

std::string msh22_binary(const MeshData& m) {
    return to_gmsh(m, {GmshWriteOptions::Version::k22, true, false});
}

TEST(GmshBinaryErrors, EndiannessCheckAndHeader) {
    std::string text = msh22_binary(two_regions());
    const std::size_t check = text.find("2.2 1 8\n") + 8;  // the integer 1
    text[check] = 2;
    EXPECT_TRUE(fails_with(
        [&] { read_gmsh(text, "t.msh"); }, 3,
        "byte " + std::to_string(check) + ": the binary endianness check is not the integer 1"));
}

TEST(GmshBinaryErrors, CutInsideTheNodesGivesTheByteOffset) {
    const std::string text = msh22_binary(two_regions());
    const std::size_t nodes = text.find("$Nodes\n78\n") + 10;  // 78 records of 28 bytes
    // The node count is checked against the bytes left before any node is read.
    EXPECT_TRUE(fails_with(
        [&] { read_gmsh(text.substr(0, nodes + 100), "t.msh"); }, 7,
        "byte " + std::to_string(nodes) + ": node count 78 needs more than the 100 bytes left"));
    std::string huge = text;
    huge.replace(huge.find("$Nodes\n78\n"), 10, "$Nodes\n4000000000\n");
    EXPECT_TRUE(
        fails_with([&] { read_gmsh(huge, "t.msh"); }, 7, "node count 4000000000 needs more than"));
}

TEST(GmshBinaryErrors, ElementBlocks) {
    MeshData m = two_regions();
    const std::string text = msh22_binary(m);
    const std::size_t block = text.find("$Elements\n200\n") + 14;  // type, count, tags
    std::string bad = text;
    bad[block] = 99;  // an element type of unknown size
    std::string problem;
    try {
        read_gmsh(bad, "t.msh");
    } catch (const ParseError& e) {
        problem = e.problem();
    }
    EXPECT_NE(problem.find("byte " + std::to_string(block + 12)), std::string::npos) << problem;
    EXPECT_NE(problem.find("unknown element type 99"), std::string::npos) << problem;
    bad = text;
    bad[block + 4] = static_cast<char>(201);  // a block of 201 elements of the 200 declared
    EXPECT_TRUE(fails_with([&] { read_gmsh(bad, "t.msh"); }, 12,
                           "element block of 201 elements after 0 of the 200 declared"));
    bad = text;
    bad[block + 12 + 12] = 100;  // the first tet's first node: 100 of 78
    EXPECT_TRUE(
        fails_with([&] { read_gmsh(bad, "t.msh"); }, 12, "element 1 references unknown node 100"));
}

TEST(GmshBinaryErrors, V41CountsAreCheckedBeforeAllocating) {
    const std::string text = to_gmsh(two_regions(), {GmshWriteOptions::Version::k41, true, false});
    const std::size_t nodes = text.find("$Nodes\n") + 7;  // blocks, total, min, max (size_t)
    std::string bad = text;
    for (int k = 0; k < 8; ++k) bad[nodes + 8 + k] = '\x7f';  // a total of ~9e18 nodes
    EXPECT_TRUE(fails_with([&] { read_gmsh(bad, "t.msh"); }, 9, "node count 9187201950435737471"));
    bad = text;
    bad[nodes + 7] = '\x01';  // 2^56 + 1 blocks
    EXPECT_TRUE(fails_with([&] { read_gmsh(bad, "t.msh"); }, 9, "entity block count"));
}

std::vector<VtuWriteOptions> every_vtu_variant() {
    using E = VtuWriteOptions::Encoding;
    std::vector<VtuWriteOptions> v;
    for (const E e : {E::kAscii, E::kBinary, E::kAppendedRaw, E::kAppendedBase64})
        for (const bool zlib : {false, true})
            for (const bool header64 : {false, true})
                for (const bool big : {false, true})
                    for (const std::size_t block : {std::size_t{100}, std::size_t{32768}})
                        if (e != E::kAscii || (!zlib && !big && header64 && block == 100))
                            v.push_back({e, zlib, header64, big, block});
    return v;
}

TEST(VtuZlib, EveryEncodingRoundTrips) {
    MeshData m = two_regions();
    m.removed_at.assign(m.tets.size(), -1);
    m.removed_at[7] = 3;
    for (const VtuWriteOptions& o : every_vtu_variant()) {
        SCOPED_TRACE(std::to_string(static_cast<int>(o.encoding)) + (o.zlib ? " zlib" : "") +
                     (o.header64 ? " UInt64" : " UInt32") + (o.big_endian ? " BE" : " LE") +
                     " block " + std::to_string(o.block_size));
        const ReadResult r = read_vtu(to_vtu(m, o), "t.vtu");
        EXPECT_EQ(r.format, o.encoding == VtuWriteOptions::Encoding::kAscii ? "vtu-ascii"
                            : o.zlib                                        ? "vtu-zlib"
                                                                            : "vtu-binary");
        EXPECT_TRUE(same_mesh(r.mesh, m));
    }
    EXPECT_THROW(to_vtu(m, VtuWriteOptions{VtuWriteOptions::Encoding::kAscii, true}),
                 std::invalid_argument);
}

// An appended raw zlib file with UInt32 little-endian headers, and the offset of its first
// array's header in the text (the points: 78 * 24 bytes in blocks of 100).
struct Appended {
    std::string text;
    std::size_t header;
};
Appended appended_zlib() {
    VtuWriteOptions o{VtuWriteOptions::Encoding::kAppendedRaw, true, false, false, 100};
    Appended a{to_vtu(two_regions(), o), 0};
    a.header = a.text.find("   _") + 4;
    return a;
}

void put32(std::string& s, std::size_t at, std::uint32_t v) {
    std::string b;
    io_detail::store_uint(b, v, 4, false);
    s.replace(at, 4, b);
}

TEST(VtuZlibErrors, LyingHeaders) {
    const Appended a = appended_zlib();
    ASSERT_EQ(io_detail::load_uint(a.text.data() + a.header, 4, false), 19u);  // ceil(1872 / 100)
    const std::size_t line = 6;  // the Points DataArray
    std::string bad = a.text;
    put32(bad, a.header, 0xfffffff0u);
    EXPECT_TRUE(fails_with([&] { read_vtu(bad, "t.vtu"); }, line,
                           "DataArray 'Points' compression header declares 4294967280 blocks, "
                           "but only"));
    bad = a.text;
    put32(bad, a.header + 4, 200);  // block size 200: 19 blocks would hold more than 1872
    EXPECT_TRUE(fails_with([&] { read_vtu(bad, "t.vtu"); }, line,
                           "compression header describes 3672 bytes, expected 1872"));
    bad = a.text;
    put32(bad, a.header + 8, 101);  // last block larger than the block size
    EXPECT_TRUE(fails_with([&] { read_vtu(bad, "t.vtu"); }, line, "last block size 101"));
    bad = a.text;
    put32(bad, a.header + 12, 0);  // a block of no bytes
    EXPECT_TRUE(fails_with([&] { read_vtu(bad, "t.vtu"); }, line,
                           "zlib block 0 of 0 bytes cannot inflate to 100"));
    bad = a.text;
    put32(bad, a.header + 12, 0xffffff00u);  // more compressed bytes than the file has
    EXPECT_TRUE(fails_with([&] { read_vtu(bad, "t.vtu"); }, line, "compressed blocks of"));
}

// VTK's vtkZLibDataCompressor header gives the last block's size as 0 when the last block is
// full (the data a multiple of the block size: VTK writes the remainder). The points, 78 * 24 =
// 1872 bytes, in blocks of 104 are 18 full blocks; our writer says 104 there, VTK says 0: both
// read as the mesh written (mutant 54 refused VTK's).
TEST(VtuZlib, LastBlockSizeZeroMeansAFullBlock) {
    const MeshData m = two_regions();
    VtuWriteOptions o{VtuWriteOptions::Encoding::kAppendedRaw, true, false, false, 104};
    std::string text = to_vtu(m, o);
    const std::size_t header = text.find("   _") + 4;
    ASSERT_EQ(io_detail::load_uint(text.data() + header, 4, false), 18u);
    ASSERT_EQ(io_detail::load_uint(text.data() + header + 4, 4, false), 104u);
    ASSERT_EQ(io_detail::load_uint(text.data() + header + 8, 4, false), 104u);
    EXPECT_TRUE(same_mesh(read_vtu(text, "ours.vtu").mesh, m));
    std::string vtk = text;
    std::string zero;
    io_detail::store_uint(zero, 0, 4, false);
    vtk.replace(header + 8, 4, zero);
    EXPECT_TRUE(same_mesh(read_vtu(vtk, "vtk.vtu").mesh, m));
}

TEST(VtuZlibErrors, BrokenCompressedData) {
    const Appended a = appended_zlib();
    const std::size_t data = a.header + 4 * (3 + 19);
    std::string bad = a.text;
    bad[data + 5] = static_cast<char>(bad[data + 5] ^ 0x55);
    std::string problem;
    try {
        read_vtu(bad, "t.vtu");
    } catch (const ParseError& e) {
        problem = e.problem();
    }
    EXPECT_NE(problem.find("DataArray 'Points' block 0: "), std::string::npos) << problem;
    // A block whose compressed size is one byte short: zlib runs out of input.
    bad = a.text;
    const std::uint64_t first = io_detail::load_uint(a.text.data() + a.header + 12, 4, false);
    put32(bad, a.header + 12, static_cast<std::uint32_t>(first - 1));
    EXPECT_TRUE(fails_with([&] { read_vtu(bad, "t.vtu"); }, 6, "block 0: "));
}

TEST(VtuErrors, AppendedArraysMayNotShareBytes) {
    Appended a = appended_zlib();
    const std::size_t value = a.text.find("offset=\"", a.text.find("connectivity")) + 8;
    a.text.replace(value, a.text.find('"', value) - value, "0");  // at the points' data
    EXPECT_TRUE(fails_with([&] { read_vtu(a.text, "t.vtu"); }, 9, "DataArray 'connectivity'"));
}

}  // namespace
}  // namespace cautery
