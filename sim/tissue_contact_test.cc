// The tissue contact depth on a box whose geometry is known, and with no tissue left.
#include "sim/tissue_contact.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "testkit/grid_mesh.h"

namespace cautery::sim {
namespace {

TEST(TissueContact, DepthIsTheShaftLengthBelowTheSurface) {
    // A 4x4x3 box: the top is z = 3. A shaft coming straight down.
    TetMesh mesh = TetMesh::build(testkit::grid_mesh(4, 4, 3));
    NearTipIndex index(mesh);
    const Point3 down{0, 0, -1};
    const Contact in = tissue_contact(mesh, index, {1.3, 2.1, 2.25}, down);
    EXPECT_TRUE(in.tet.valid());
    EXPECT_NEAR(in.depth, 0.75, 1e-9);
    const Contact deep = tissue_contact(mesh, index, {2.7, 0.4, 0.5}, down);
    EXPECT_NEAR(deep.depth, 2.5, 1e-9);
    const Contact out = tissue_contact(mesh, index, {2.0, 2.0, 3.5}, down);
    EXPECT_FALSE(out.tet.valid());
    EXPECT_EQ(out.depth, 0.0);
    const Contact beside = tissue_contact(mesh, index, {5.0, 2.0, 1.0}, down);
    EXPECT_FALSE(beside.tet.valid());
    // A slanted shaft: the length inside is the vertical depth over the cosine.
    const Point3 slant = (1.0 / std::sqrt(2.0)) * Point3{1, 0, -1};
    const Contact s = tissue_contact(mesh, index, {2.0, 2.0, 2.0}, slant);
    EXPECT_NEAR(s.depth, std::sqrt(2.0), 1e-9);
    const Point3 f = penalty_force(s, slant, 2.0);
    EXPECT_NEAR(f.x, -2.0, 1e-9);  // pushes back up the shaft, stiffness * depth
    EXPECT_NEAR(f.z, 2.0, 1e-9);
    // Carve the cell under the tip: the tip is then in the cavity, outside the tissue.
    for (int k = 0; k < 6; ++k)
        mesh.remove(TetId(testkit::grid_cell_first_tet(4, 4, 1, 2, 2) + k), 0);
    const Contact cavity = tissue_contact(mesh, index, {1.3, 2.1, 2.25}, down);
    EXPECT_FALSE(cavity.tet.valid());
}

TEST(TissueContact, NoneOnceEveryTetIsGone) {
    TetMesh mesh = TetMesh::build(testkit::grid_mesh(1, 1, 1));
    NearTipIndex index(mesh);
    EXPECT_TRUE(tissue_contact(mesh, index, {0.5, 0.5, 0.5}, {0, 0, -1}).tet.valid());
    for (std::uint32_t i = 0; i < mesh.num_tets(); ++i) mesh.remove(TetId(i), 0);
    const Contact none = tissue_contact(mesh, index, {0.5, 0.5, 0.5}, {0, 0, -1});
    EXPECT_FALSE(none.tet.valid());
    EXPECT_EQ(none.depth, 0.0);
}

}  // namespace
}  // namespace cautery::sim
