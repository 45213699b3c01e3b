// Region labels (and Gmsh's elementary entities) through every reader and writer: the files
// Gmsh writes for two physical volumes, the VTK array names that carry labels, the rules (0 is
// unlabelled, all-0 is none, labels follow the alive tets), and higher-order tets by corners.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "io/mesh_io.h"
#include "io/test_helpers.h"

namespace cautery {
namespace {

using testing::data_path;
using testing::fails_with;
using testing::same_mesh;
using Labels = std::vector<std::int32_t>;

std::map<std::int32_t, std::size_t> histogram(const Labels& v) {
    std::map<std::int32_t, std::size_t> h;
    for (const std::int32_t x : v) ++h[x];
    return h;
}

ReadResult external(const std::string& name) {
    return read_mesh(data_path("io-tests/external/" + name));
}

// gmsh_two_*: two unit boxes, volumes 1 and 2 in the physical groups 5 ("liver") and 7
// ("vessel"), 100 tets each, and 14 triangles of the physical surface 3.
TEST(Labels, GmshTwoRegionsKeepBothTags) {
    const ReadResult v22 = external("gmsh_two_22.msh");
    EXPECT_EQ(v22.format, "gmsh-2.2");
    ASSERT_EQ(v22.mesh.tets.size(), 200u);
    EXPECT_EQ(v22.skipped_elements, 14u);
    EXPECT_EQ(histogram(v22.mesh.labels),
              (std::map<std::int32_t, std::size_t>{{5, 100}, {7, 100}}));
    ASSERT_EQ(v22.mesh.entities.size(), 200u);
    for (std::size_t t = 0; t < 200; ++t)
        EXPECT_EQ(v22.mesh.entities[t], v22.mesh.labels[t] == 5 ? 1 : 2) << t;

    // 4.1 gives the label through $Entities (the volume's physical group): the same mesh.
    const ReadResult v41 = external("gmsh_two_41.msh");
    EXPECT_EQ(v41.format, "gmsh-4.1");
    EXPECT_TRUE(same_mesh(v41.mesh, v22.mesh));

    // Gmsh's MEDIT export writes the elementary tag as the reference.
    const ReadResult medit = external("gmsh_two.mesh");
    EXPECT_EQ(medit.mesh.tets, v22.mesh.tets);
    EXPECT_EQ(medit.mesh.labels, v22.mesh.entities);
}

MeshData three_tets() {
    MeshData m;
    m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}, {2, 2, 2}, {3, 1, 2}};
    m.tets = {{0, 1, 2, 3}, {1, 2, 3, 4}, {3, 4, 5, 6}};
    m.labels = {5, 0, -3};
    m.entities = {1, 1, 2};
    return m;
}

TEST(Labels, EveryWriterWritesThemBack) {
    const MeshData m = three_tets();
    MeshData labels_only = m;
    labels_only.entities.clear();  // MEDIT and TetGen have no place for Gmsh's entities
    for (const auto& run : testing::through_every_writer(m)) {
        const bool entities = run.writer != "medit" && run.writer != "tetgen";
        EXPECT_TRUE(same_mesh(run.back.mesh, entities ? m : labels_only)) << run.writer;
    }
}

TEST(Labels, GmshWithoutEntitiesMakesEachLabelItsOwnEntity) {
    MeshData m = three_tets();
    m.entities.clear();
    MeshData want = m;
    want.entities = m.labels;
    EXPECT_TRUE(same_mesh(read_gmsh(to_gmsh(m), "t.msh").mesh, want));
    m.labels.clear();  // neither: tags 0 0, which read back as none
    EXPECT_NE(to_gmsh(m).find(" 4 2 0 0 "), std::string::npos);
    EXPECT_TRUE(same_mesh(read_gmsh(to_gmsh(m), "t.msh").mesh, m));
}

// A carved mesh written to a format without cell data: the alive tets with their labels, and
// every point, so that vertex ids stay those of the mesh (point 6 is used by tet 2 only).
TEST(Labels, FollowTheAliveTetsAndEveryPointIsKept) {
    MeshData m = three_tets();
    m.removed_at = {-1, -1, 3};
    MeshData want = m;
    want.removed_at.clear();
    want.tets.pop_back();
    want.labels = {5, 0};
    want.entities = {1, 1};
    EXPECT_TRUE(same_mesh(read_gmsh(to_gmsh(m), "t.msh").mesh, want));
    want.entities.clear();
    EXPECT_TRUE(same_mesh(read_medit(to_medit(m), "t.mesh").mesh, want));
    const TetgenText t = to_tetgen(m);
    EXPECT_TRUE(same_mesh(read_tetgen(t.node, t.ele, "t.node", "t.ele").mesh, want));
    // Only unlabelled tets left alive: no labels at all.
    m.removed_at = {3, -1, 3};
    EXPECT_TRUE(read_medit(to_medit(m), "t.mesh").mesh.labels.empty());
    EXPECT_EQ(read_gmsh(to_gmsh(m), "t.msh").mesh.points.size(), 7u);
}

TEST(Labels, AllZeroIsNone) {
    MeshData m = three_tets();
    m.labels = {0, 0, 0};
    m.entities = {0, 0, 0};
    for (const std::string& text : {to_vtk(m), to_vtu(m), to_gmsh(m), to_medit(m)}) {
        const MeshData back = text.starts_with("# vtk") ? read_vtk(text, "t.vtk").mesh
                              : text.starts_with("<")   ? read_vtu(text, "t.vtu").mesh
                              : text.starts_with("$")   ? read_gmsh(text, "t.msh").mesh
                                                        : read_medit(text, "t.mesh").mesh;
        EXPECT_TRUE(back.labels.empty()) << text.substr(0, 20);
        EXPECT_TRUE(back.entities.empty()) << text.substr(0, 20);
    }
}

const std::string kVtkHead =
    "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n"
    "POINTS 5 double\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 1 1\n"
    "CELLS 3 14\n4 0 1 2 3\n3 0 1 2\n4 1 2 3 4\nCELL_TYPES 3\n10\n5\n10\nCELL_DATA 3\n";

Labels vtk_labels(const std::string& arrays) {
    return read_vtk(kVtkHead + arrays, "t.vtk").mesh.labels;
}

TEST(Labels, VtkArrayNamesAndTheirPreference) {
    // The triangle (cell 1) drops out; labels are per tet.
    EXPECT_EQ(vtk_labels("SCALARS CellEntityIds int 1\nLOOKUP_TABLE default\n4 9 6\n"),
              (Labels{4, 6}));
    EXPECT_EQ(vtk_labels("FIELD f 2\nmedit:ref 1 3 int\n1 2 3\nCellEntityIds 1 3 long\n4 5 6\n"),
              (Labels{4, 6}));
    EXPECT_EQ(vtk_labels("FIELD f 2\nCellEntityIds 1 3 int\n4 5 6\ngmsh:physical 1 3 int\n7 8 9\n"),
              (Labels{7, 9}));
    EXPECT_EQ(vtk_labels("FIELD f 1\ntetgen:ref 1 3 unsigned_char\n1 1 2\n"), (Labels{1, 2}));
    // Not labels: floats, two components, another name.
    EXPECT_TRUE(vtk_labels("FIELD f 1\nCellEntityIds 1 3 float\n1.5 2 3\n").empty());
    EXPECT_TRUE(vtk_labels("FIELD f 1\nCellEntityIds 2 3 int\n1 2 3 4 5 6\n").empty());
    EXPECT_TRUE(vtk_labels("FIELD f 1\nMaterial 1 3 int\n1 2 3\n").empty());
    const std::size_t line = 21;  // the first array's header line
    EXPECT_TRUE(fails_with(
        [] {
            vtk_labels("FIELD f 2\nCellEntityIds 1 3 int\n4 5 6\nCellEntityIds 1 3 int\n1 2 3\n");
        },
        line + 2, "second CellEntityIds array"));
    EXPECT_TRUE(
        fails_with([] { vtk_labels("FIELD f 1\ngmsh:physical 1 3 long\n1 2 4294967296\n"); },
                   line + 1, "does not fit in 32 bits"));
}

TEST(Labels, VtuPieceWithoutLabelsReadsAsUnlabelled) {
    const std::string piece_with =
        "<Piece NumberOfPoints=\"4\" NumberOfCells=\"1\"><Points><DataArray type=\"Float64\" "
        "NumberOfComponents=\"3\">0 0 0 1 0 0 0 1 0 0 0 1</DataArray></Points><Cells>"
        "<DataArray type=\"Int32\" Name=\"connectivity\">0 1 2 3</DataArray>"
        "<DataArray type=\"Int32\" Name=\"offsets\">4</DataArray>"
        "<DataArray type=\"UInt8\" Name=\"types\">10</DataArray></Cells>";
    const std::string text =
        "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid>" + piece_with + "</Piece>" +
        piece_with +
        "<CellData><DataArray type=\"Int32\" Name=\"CellEntityIds\">"
        "<InformationKey name=\"x\" location=\"y\"><Value>99</Value></InformationKey>"
        "8</DataArray></CellData></Piece>" +
        piece_with + "</Piece></UnstructuredGrid></VTKFile>";
    const ReadResult r = read_vtu(text, "t.vtu");
    EXPECT_EQ(r.mesh.tets.size(), 3u);
    EXPECT_EQ(r.mesh.labels, (Labels{0, 8, 0}));
    EXPECT_TRUE(r.mesh.removed_at.empty());
}

TEST(Labels, TetgenRegionAttributeWhenItIsAnInteger) {
    const std::string node = "5 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n5 1 1 1\n";
    auto labels = [&](const std::string& ele) {
        return read_tetgen(node, ele, "t.node", "t.ele").mesh.labels;
    };
    EXPECT_EQ(labels("2 4 1\n1 1 2 3 4 3\n2 2 3 4 5 -1\n"), (Labels{3, -1}));
    EXPECT_EQ(labels("2 4 2\n1 1 2 3 4 3 0.5\n2 2 3 4 5 4 0.25\n"), (Labels{3, 4}));
    EXPECT_TRUE(labels("2 4 1\n1 1 2 3 4 3.5\n2 2 3 4 5 1\n").empty());  // not a region
    EXPECT_TRUE(labels("2 4 1\n1 1 2 3 4 0\n2 2 3 4 5 0\n").empty());
    EXPECT_TRUE(labels("2 4 1\n1 1 2 3 4 1e10\n2 2 3 4 5 1\n").empty());
    EXPECT_TRUE(labels("2 4 0\n1 1 2 3 4\n2 2 3 4 5\n").empty());
}

TEST(Labels, MeditReferencesAndP2Tets) {
    const ReadResult r = read_medit(
        "MeshVersionFormatted 2\nDimension 3\nVertices\n10\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n"
        ".5 0 0 0\n.5 .5 0 0\n0 .5 0 0\n0 0 .5 0\n.5 0 .5 0\n0 .5 .5 0\n"
        "Tetrahedra\n1\n1 2 3 4 9\nTetrahedraP2\n1\n1 2 3 4 5 6 7 8 9 10 11\nEnd\n",
        "t.mesh");
    EXPECT_EQ(r.mesh.tets, (std::vector<std::array<std::uint32_t, 4>>{{0, 1, 2, 3}, {0, 1, 2, 3}}));
    EXPECT_EQ(r.mesh.labels, (Labels{9, 11}));
    EXPECT_EQ(r.higher_order_tets, 1u);
    EXPECT_EQ(r.skipped_elements, 0u);
}

// Second-order tets of every format are read by their corners and counted, so that a caller
// can refuse them or say so.
TEST(Labels, HigherOrderTetsByTheirCorners) {
    const std::string nodes =
        "$Nodes\n10\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n5 .5 0 0\n6 .5 .5 0\n7 0 .5 0\n"
        "8 0 0 .5\n9 .5 0 .5\n10 0 .5 .5\n$EndNodes\n";
    const ReadResult g = read_gmsh("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n" + nodes +
                                       "$Elements\n1\n1 11 2 6 1 1 2 3 4 5 6 7 8 9 10\n"
                                       "$EndElements\n",
                                   "t.msh");
    EXPECT_EQ(g.mesh.tets, (std::vector<std::array<std::uint32_t, 4>>{{0, 1, 2, 3}}));
    EXPECT_EQ(g.higher_order_tets, 1u);
    EXPECT_EQ(g.mesh.labels, (Labels{6}));
    EXPECT_TRUE(fails_with(
        [&] {
            read_gmsh("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n" + nodes +
                          "$Elements\n1\n1 11 2 6 1 1 2 3 4 5 6 7 8 9\n$EndElements\n",
                      "t.msh");
        },
        19, "missing node id"));
    const ReadResult v = read_vtk(
        "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 10 float\n"
        "0 0 0 1 0 0 0 1 0 0 0 1 .5 0 0 .5 .5 0 0 .5 0 0 0 .5 .5 0 .5 0 .5 .5\n"
        "CELLS 1 11\n10 0 1 2 3 4 5 6 7 8 9\nCELL_TYPES 1\n24\n",
        "t.vtk");
    EXPECT_EQ(v.mesh.tets, g.mesh.tets);
    EXPECT_EQ(v.higher_order_tets, 1u);
    EXPECT_TRUE(fails_with(
        [] {
            read_vtk(
                "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n"
                "0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n24\n",
                "t.vtk");
        },
        10, "cell 0 has type 24 (quadratic tetra) but 4 points"));
    const ReadResult tetgen = external("tetgen_cube_o2.ele");
    EXPECT_EQ(tetgen.higher_order_tets, 130u);
    EXPECT_EQ(external("tetgen_cube.ele").higher_order_tets, 0u);
}

}  // namespace
}  // namespace cautery
