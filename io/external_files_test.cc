// Files written by Gmsh, meshio and TetGen (data/io-tests/external/) read the same as one
// another: independent writers, one mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "io/mesh_io.h"
#include "io/test_helpers.h"

namespace cautery {
namespace {

using testing::data_path;
using testing::fails_with;
using testing::same_mesh;
using Tet = std::array<std::uint32_t, 4>;

MeshData without_removed(MeshData m) {
    m.removed_at.clear();
    return m;
}

ReadResult external(const std::string& name) {
    return read_mesh(data_path("io-tests/external/" + name));
}

// Same tets, and points within rounding of the writers' decimal output.
void expect_close(const MeshData& a, const MeshData& b, double tol = 1e-14) {
    ASSERT_EQ(a.points.size(), b.points.size());
    for (std::size_t i = 0; i < a.points.size(); ++i) {
        EXPECT_NEAR(a.points[i].x, b.points[i].x, tol) << i;
        EXPECT_NEAR(a.points[i].y, b.points[i].y, tol) << i;
        EXPECT_NEAR(a.points[i].z, b.points[i].z, tol) << i;
    }
    EXPECT_EQ(a.tets, b.tets);
}

TEST(ExternalFiles, GmshBoxInEveryGmshExport) {
    const ReadResult ref = external("gmsh_box_22.msh");
    EXPECT_EQ(ref.mesh.points.size(), 45u);
    EXPECT_EQ(ref.mesh.tets.size(), 100u);
    EXPECT_EQ(ref.skipped_elements, 16u);
    EXPECT_EQ(ref.mesh.tets[0], (Tet{26, 43, 24, 44}));
    struct Case {
        const char* file;
        const char* format;
        std::size_t skipped;
    };
    for (const Case& c :
         {Case{"gmsh_box_41.msh", "gmsh-4.1", 16}, Case{"gmsh_box_41_all.msh", "gmsh-4.1", 116},
          Case{"gmsh_box_legacy.msh", "gmsh-legacy", 16}, Case{"gmsh_box.vtk", "vtk-ascii", 16},
          Case{"gmsh_box.mesh", "medit", 16}}) {
        SCOPED_TRACE(c.file);
        const ReadResult r = external(c.file);
        EXPECT_EQ(r.format, c.format);
        EXPECT_EQ(r.skipped_elements, c.skipped);
        EXPECT_TRUE(r.mesh.removed_at.empty());
        expect_close(r.mesh, ref.mesh);
    }
}

TEST(ExternalFiles, GmshBinaryReadsAsItsAscii) {
    const ReadResult binary = external("gmsh_box_binary.msh");  // gmsh -bin -format msh41
    EXPECT_EQ(binary.format, "gmsh-4.1-binary");
    EXPECT_EQ(binary.skipped_elements, 16u);
    const MeshData ascii = external("gmsh_box_41.msh").mesh;
    expect_close(binary.mesh, ascii);  // Gmsh's ascii keeps 16 digits
    EXPECT_EQ(binary.mesh.labels, ascii.labels);
    EXPECT_EQ(binary.mesh.entities, ascii.entities);
    EXPECT_FALSE(ascii.labels.empty());
}

TEST(ExternalFiles, MeshioWritersWithRemovedAt) {
    MeshData expected = external("gmsh_box_22.msh").mesh;
    expected.labels.clear();  // meshio_convert.py wrote no Gmsh tags
    expected.entities.clear();
    for (std::size_t t = 0; t < expected.tets.size(); ++t)
        expected.removed_at.push_back(t % 5 == 0 ? static_cast<std::int32_t>(t) : -1);
    struct Case {
        const char* file;
        const char* format;
    };
    // meshio wrote the doubles it parsed from gmsh_box_22.msh: binary files match bit for bit.
    for (const Case& c : {Case{"meshio_box_binary.vtk", "vtk-binary"},  // VTK 5.1 layout
                          Case{"meshio_box_binary.vtu", "vtu-binary"}}) {
        SCOPED_TRACE(c.file);
        const ReadResult r = external(c.file);
        EXPECT_EQ(r.format, c.format);
        EXPECT_EQ(r.skipped_elements, 14u);
        EXPECT_TRUE(same_mesh(r.mesh, expected));
    }
    for (const Case& c :
         {Case{"meshio_box_ascii.vtk", "vtk-ascii"}, Case{"meshio_box_ascii.vtu", "vtu-ascii"}}) {
        SCOPED_TRACE(c.file);
        const ReadResult r = external(c.file);
        EXPECT_EQ(r.format, c.format);
        EXPECT_EQ(r.skipped_elements, 14u);
        EXPECT_EQ(r.mesh.removed_at, expected.removed_at);
        // meshio's ascii .vtu keeps only 12 significant digits.
        expect_close(r.mesh, expected, 1e-11);
    }
    const ReadResult medit = external("meshio_box.mesh");
    EXPECT_EQ(medit.skipped_elements, 14u);
    expect_close(medit.mesh, without_removed(expected));
    const ReadResult tetgen = external("meshio_box.node");  // 0-based, with a comment line
    expect_close(tetgen.mesh, without_removed(expected));
}

// meshio's default .vtu: zlib blocks inline in base64, the same arrays as its uncompressed one.
TEST(ExternalFiles, MeshioZlibVtuReadsAsItsUncompressedOne) {
    const ReadResult zlib = external("meshio_box_zlib.vtu");
    EXPECT_EQ(zlib.format, "vtu-zlib");
    EXPECT_EQ(zlib.skipped_elements, 14u);
    EXPECT_TRUE(same_mesh(zlib.mesh, external("meshio_box_binary.vtu").mesh));
}

// Written by io/clients/real_clients.py --write-test-data from gmsh_two_22.msh: VTK 9.1 (with
// its <InformationKey> elements), Gmsh 4.8 binary and meshio, the two regions (labels 5, 7).
TEST(ExternalFiles, TwoRegionsAsVtkGmshAndMeshioWriteThem) {
    const MeshData ref = external("gmsh_two_22.msh").mesh;
    struct Case {
        const char* file;
        const char* format;
        double tol;     // the writer's decimal digits (0: the same doubles)
        bool labels;    // meshio's 4.1 writer writes no physical groups
        bool entities;  // the file has Gmsh's elementary tags
    };
    for (const Case& c : {Case{"vtk9_two_ascii.vtu", "vtu-ascii", 0, true, false},
                          Case{"vtk9_two_binary.vtu", "vtu-binary", 0, true, false},
                          Case{"vtk9_two_appended.vtu", "vtu-binary", 0, true, false},
                          Case{"vtk9_two_appended-base64.vtu", "vtu-binary", 0, true, false},
                          Case{"vtk9_two_zlib.vtu", "vtu-zlib", 0, true, false},
                          Case{"vtk9_two_appended-zlib-be32.vtu", "vtu-zlib", 0, true, false},
                          Case{"vtk9_two_ascii.vtk", "vtk-ascii", 1e-9, true, false},
                          Case{"vtk9_two_binary.vtk", "vtk-binary", 0, true, false},
                          Case{"gmsh_two_22_binary.msh", "gmsh-2.2-binary", 1e-15, true, true},
                          Case{"gmsh_two_41_binary.msh", "gmsh-4.1-binary", 1e-15, true, true},
                          Case{"meshio_two_zlib.vtu", "vtu-zlib", 0, true, false},
                          Case{"meshio_two_22_binary.msh", "gmsh-2.2-binary", 0, true, true},
                          Case{"meshio_two_41_binary.msh", "gmsh-4.1-binary", 0, false, false},
                          Case{"meshio_two.mesh", "medit", 1e-15, true, false}}) {
        SCOPED_TRACE(c.file);
        const ReadResult r = external(c.file);
        EXPECT_EQ(r.format, c.format);
        expect_close(r.mesh, ref, c.tol);
        EXPECT_EQ(r.mesh.labels, c.labels ? ref.labels : std::vector<std::int32_t>{});
        if (c.entities) {
            EXPECT_EQ(r.mesh.entities, ref.entities);
        }
        EXPECT_TRUE(r.mesh.removed_at.empty());
    }
}

TEST(ExternalFiles, TetgenCubeLinearQuadraticAndItsVtk) {
    const ReadResult lin = external("tetgen_cube.ele");
    EXPECT_EQ(lin.mesh.points.size(), 65u);
    EXPECT_EQ(lin.mesh.tets.size(), 130u);
    EXPECT_EQ(lin.mesh.tets[0], (Tet{48, 45, 53, 56}));  // "1  49 46 54 57", 1-based
    const ReadResult vtk = external("tetgen_cube.vtk");
    EXPECT_TRUE(same_mesh(vtk.mesh, lin.mesh));
    const ReadResult quad = external("tetgen_cube_o2.node");  // 0-based, 10-node tets
    EXPECT_EQ(quad.mesh.points.size(), 320u);
    EXPECT_EQ(quad.mesh.tets.size(), 130u);
    EXPECT_EQ(quad.mesh.tets[0], (Tet{48, 45, 53, 56}));
}

}  // namespace
}  // namespace cautery
