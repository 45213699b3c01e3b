// Every writer, read back by its reader, gives the same MeshData: points bit for bit
// (awkward doubles included), tets, and removed_at where the format carries it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <limits>
#include <stdexcept>

#include "io/mesh_io.h"
#include "io/test_helpers.h"

namespace cautery {
namespace {

using testing::data_path;
using testing::same_mesh;

MeshData awkward_mesh() {
    MeshData m;
    m.points = {
        {1e-300, -0.0, 0.1},
        {1.0 / 3.0, -2.0 / 3.0, 5e-324},  // 5e-324: the smallest subnormal
        {std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(), 0.0},
        {123456789.123456789, -1e21, 2.2250738585072014e-308},
        {0.30000000000000004, 1e16, -7.0},
        {std::nextafter(1.0, 2.0), std::nextafter(1.0, 0.0), -1e-5},
    };
    m.tets = {{0, 1, 2, 3}, {5, 4, 3, 2}, {1, 3, 5, 0}};
    m.removed_at = {-1, 0, 2147483647};
    return m;
}

MeshData without_removed(MeshData m) {
    m.removed_at.clear();
    return m;
}

//! What a format without cell data keeps: every point, the alive tets (written by hand from
//! awkward_mesh(): only tet 0 has removed_at < 0).
MeshData alive_only(MeshData m) {
    m.tets = {{0, 1, 2, 3}};
    m.removed_at.clear();
    return m;
}

TEST(RoundTrip, VtkAscii) {
    const MeshData m = awkward_mesh();
    const ReadResult r = read_vtk(to_vtk(m), "t.vtk");
    EXPECT_EQ(r.format, "vtk-ascii");
    EXPECT_TRUE(same_mesh(r.mesh, m));
}

TEST(RoundTrip, VtkBinary) {
    const MeshData m = awkward_mesh();
    const ReadResult r = read_vtk(to_vtk(m, true), "t.vtk");
    EXPECT_EQ(r.format, "vtk-binary");
    EXPECT_TRUE(same_mesh(r.mesh, m));
}

TEST(RoundTrip, VtuAscii) {
    const MeshData m = awkward_mesh();
    const ReadResult r = read_vtu(to_vtu(m), "t.vtu");
    EXPECT_EQ(r.format, "vtu-ascii");
    EXPECT_TRUE(same_mesh(r.mesh, m));
}

TEST(RoundTrip, VtuBinary) {
    const MeshData m = awkward_mesh();
    const std::string text = to_vtu(m, true);
    EXPECT_NE(text.find("format=\"binary\""), std::string::npos);
    const ReadResult r = read_vtu(text, "t.vtu");
    EXPECT_EQ(r.format, "vtu-binary");
    EXPECT_TRUE(same_mesh(r.mesh, m));
}

TEST(RoundTrip, GmshWritesOnlyTheAliveTets) {
    const MeshData m = awkward_mesh();
    const ReadResult r = read_gmsh(to_gmsh(m), "t.msh");
    EXPECT_EQ(r.format, "gmsh-2.2");
    EXPECT_EQ(r.skipped_elements, 0u);
    EXPECT_TRUE(same_mesh(r.mesh, alive_only(m)));
}

TEST(RoundTrip, TetgenWritesOnlyTheAliveTets) {
    const MeshData m = awkward_mesh();
    const TetgenText t = to_tetgen(m);
    const ReadResult r = read_tetgen(t.node, t.ele, "t.node", "t.ele");
    EXPECT_EQ(r.format, "tetgen");
    EXPECT_TRUE(same_mesh(r.mesh, alive_only(m)));
}

TEST(RoundTrip, MeditWritesOnlyTheAliveTets) {
    const MeshData m = awkward_mesh();
    const ReadResult r = read_medit(to_medit(m), "t.mesh");
    EXPECT_EQ(r.format, "medit");
    EXPECT_TRUE(same_mesh(r.mesh, alive_only(m)));
}

TEST(RoundTrip, WithoutRemovedAtStaysEmpty) {
    const MeshData m = without_removed(awkward_mesh());
    EXPECT_EQ(to_vtk(m).find("removed_at"), std::string::npos);
    EXPECT_EQ(to_vtu(m).find("removed_at"), std::string::npos);
    EXPECT_TRUE(same_mesh(read_vtk(to_vtk(m), "t.vtk").mesh, m));
    EXPECT_TRUE(same_mesh(read_vtk(to_vtk(m, true), "t.vtk").mesh, m));
    EXPECT_TRUE(same_mesh(read_vtu(to_vtu(m), "t.vtu").mesh, m));
    EXPECT_TRUE(same_mesh(read_vtu(to_vtu(m, true), "t.vtu").mesh, m));
}

TEST(RoundTrip, EmptyMeshInEveryFormat) {
    const MeshData empty;
    for (const auto& run : testing::through_every_writer(empty))
        EXPECT_TRUE(same_mesh(run.back.mesh, empty)) << run.writer;
}

TEST(RoundTrip, LiverThroughEveryWriter) {
    MeshData liver = read_mesh(data_path("meshes/liver.msh")).mesh;
    ASSERT_EQ(liver.tets.size(), 596u);
    liver.removed_at.assign(liver.tets.size(), -1);
    for (std::size_t t = 0; t < liver.tets.size(); t += 7)
        liver.removed_at[t] = static_cast<int>(t);
    EXPECT_TRUE(same_mesh(read_vtk(to_vtk(liver, true), "l.vtk").mesh, liver));
    EXPECT_TRUE(same_mesh(read_vtu(to_vtu(liver, true), "l.vtu").mesh, liver));
    EXPECT_TRUE(same_mesh(read_vtu(to_vtu(liver), "l.vtu").mesh, liver));
    // The formats without cell data keep the points and the 596 - 86 alive tets.
    // Its tags go with the alive tets (MEDIT keeps the label, Gmsh both tags).
    ASSERT_FALSE(liver.labels.empty());
    ASSERT_FALSE(liver.entities.empty());
    MeshData plain = without_removed(liver);
    plain.tets.clear();
    plain.labels.clear();
    plain.entities.clear();
    for (std::size_t t = 0; t < liver.tets.size(); ++t) {
        if (t % 7 == 0) continue;
        plain.tets.push_back(liver.tets[t]);
        plain.labels.push_back(liver.labels[t]);
        plain.entities.push_back(liver.entities[t]);
    }
    ASSERT_EQ(plain.tets.size(), 510u);
    EXPECT_TRUE(same_mesh(read_gmsh(to_gmsh(liver), "l.msh").mesh, plain));
    plain.entities.clear();
    EXPECT_TRUE(same_mesh(read_medit(to_medit(liver), "l.mesh").mesh, plain));
}

class FileRoundTrip : public ::testing::Test {
   protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() /
               ("cautery_io_test_" + std::to_string(::getpid()));
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    std::string path(const std::string& name) const { return (dir_ / name).string(); }

    std::filesystem::path dir_;
};

TEST_F(FileRoundTrip, WriteMeshAndReadMeshByExtension) {
    const MeshData m = awkward_mesh();
    const MeshData plain = alive_only(m);
    struct Case {
        const char* name;
        const MeshData* expected;
        const char* format;
    };
    const Case cases[] = {{"a.vtk", &m, "vtk-ascii"},    {"a.vtu", &m, "vtu-ascii"},
                          {"a.msh", &plain, "gmsh-2.2"}, {"a.mesh", &plain, "medit"},
                          {"a.node", &plain, "tetgen"},  {"b.ELE", &plain, "tetgen"}};
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        write_mesh(path(c.name), m);
        const ReadResult r = read_mesh(path(c.name));
        EXPECT_EQ(r.format, c.format);
        EXPECT_TRUE(same_mesh(r.mesh, *c.expected));
    }
    // ".node" wrote both files of the pair; either name reads them.
    EXPECT_TRUE(std::filesystem::exists(path("a.ele")));
    EXPECT_TRUE(same_mesh(read_mesh(path("a.ele")).mesh, plain));
}

// The extension is what follows the last dot of the file name: a name with other dots, and a
// directory with a dot, leave it so.
TEST_F(FileRoundTrip, ExtensionIsAfterTheLastDot) {
    const MeshData m = awkward_mesh();
    const MeshData plain = alive_only(m);
    std::filesystem::create_directories(dir_ / "out.d");
    const std::pair<const char*, const char*> cases[] = {
        {"run.1.vtk", "vtk-ascii"}, {"x.vtu.msh", "gmsh-2.2"}, {"out.d/m.mesh", "medit"}};
    for (const auto& [name, format] : cases) {
        SCOPED_TRACE(name);
        write_mesh(path(name), m);
        const ReadResult r = read_mesh(path(name));
        EXPECT_EQ(r.format, format);
        EXPECT_TRUE(same_mesh(r.mesh, std::string(format) == "vtk-ascii" ? m : plain));
    }
    write_mesh(path("out.d/t.2.node"), m);
    EXPECT_TRUE(std::filesystem::exists(path("out.d/t.2.ele")));
    EXPECT_EQ(read_mesh(path("out.d/t.2.ele")).format, "tetgen");
    EXPECT_THROW(write_mesh(path("out.d/noext"), m), std::invalid_argument);
}

TEST_F(FileRoundTrip, BinaryFileWriters) {
    const MeshData m = awkward_mesh();
    write_vtu(path("b.vtu"), m, true);
    write_vtk(path("b.vtk"), m, true);
    EXPECT_EQ(read_mesh(path("b.vtu")).format, "vtu-binary");
    EXPECT_EQ(read_mesh(path("b.vtk")).format, "vtk-binary");
    EXPECT_TRUE(same_mesh(read_mesh(path("b.vtu")).mesh, m));
    EXPECT_TRUE(same_mesh(read_mesh(path("b.vtk")).mesh, m));
}

TEST_F(FileRoundTrip, WriteErrors) {
    EXPECT_THROW(write_mesh(path("a.obj"), awkward_mesh()), std::invalid_argument);
    EXPECT_THROW(write_mesh(path("no/such/dir/a.vtk"), awkward_mesh()), std::runtime_error);
}

TEST(Writers, RefuseInconsistentMeshes) {
    MeshData bad_index = awkward_mesh();
    bad_index.tets[1][2] = 6;
    MeshData bad_point = awkward_mesh();
    bad_point.points[2].y = std::nan("");
    MeshData bad_removed = awkward_mesh();
    bad_removed.removed_at.pop_back();
    for (const MeshData* m : {&bad_index, &bad_point, &bad_removed}) {
        EXPECT_THROW(to_vtk(*m), std::invalid_argument);
        EXPECT_THROW(to_vtk(*m, true), std::invalid_argument);
        EXPECT_THROW(to_vtu(*m), std::invalid_argument);
        EXPECT_THROW(to_vtu(*m, true), std::invalid_argument);
        EXPECT_THROW(to_gmsh(*m), std::invalid_argument);
        EXPECT_THROW(to_medit(*m), std::invalid_argument);
        EXPECT_THROW(to_tetgen(*m), std::invalid_argument);
    }
}

// A per-tet field of another length than the tets, longer as well as shorter: every writer
// refuses it, naming the field and both counts (a longer one cut silently would write another
// mesh's removal steps or regions).
TEST(Writers, RefuseFieldsOfAnotherLengthThanTheTets) {
    struct Case {
        MeshData mesh;
        std::string message;
    };
    std::vector<Case> cases;
    MeshData long_removed = awkward_mesh();
    long_removed.removed_at.push_back(-1);
    cases.push_back({long_removed, "removed_at has 4 entries for 3 tets"});
    MeshData long_labels = awkward_mesh();
    long_labels.labels = {1, 2, 3, 4};
    cases.push_back({long_labels, "labels has 4 entries for 3 tets"});
    MeshData short_labels = awkward_mesh();
    short_labels.labels = {1, 2};
    cases.push_back({short_labels, "labels has 2 entries for 3 tets"});
    MeshData long_entities = awkward_mesh();
    long_entities.entities = {5, 6, 7, 8, 9};
    cases.push_back({long_entities, "entities has 5 entries for 3 tets"});
    for (const Case& c : cases) {
        const std::vector<std::pair<const char*, std::function<std::string()>>> writers = {
            {"vtk", [&] { return to_vtk(c.mesh); }},
            {"vtk binary", [&] { return to_vtk(c.mesh, true); }},
            {"vtu", [&] { return to_vtu(c.mesh); }},
            {"vtu binary", [&] { return to_vtu(c.mesh, true); }},
            {"gmsh", [&] { return to_gmsh(c.mesh); }},
            {"medit", [&] { return to_medit(c.mesh); }},
            {"tetgen", [&] { return to_tetgen(c.mesh).ele; }},
        };
        for (const auto& [name, write] : writers) {
            try {
                write();
                ADD_FAILURE() << name << " wrote a mesh whose " << c.message;
            } catch (const std::invalid_argument& e) {
                EXPECT_EQ(std::string(e.what()), c.message) << name;
            }
        }
    }
}

TEST(Writers, VtkAsciiLayout) {
    MeshData m;
    m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    m.tets = {{0, 1, 2, 3}};
    m.removed_at = {-1};
    EXPECT_EQ(to_vtk(m),
              "# vtk DataFile Version 3.0\ncautery tetrahedral mesh\nASCII\n"
              "DATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
              "CELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n"
              "CELL_DATA 1\nSCALARS removed_at int 1\nLOOKUP_TABLE default\n-1\n");
}

}  // namespace
}  // namespace cautery
