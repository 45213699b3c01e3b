// 3.3.1 against brute force: remove, then ask the independent validator.
#include "core/removability.h"

#include <gtest/gtest.h>

#include <map>
#include <random>

#include "core/manifold_validator.h"
#include "core/plan.h"
#include "core/solver.h"
#include "testkit/carving.h"
#include "testkit/grid_mesh.h"

namespace cautery {
namespace {

using testkit::grid_mesh;

bool brute_force_removable(const TetMesh& mesh, std::span<const TetId> set) {
    return testkit::report_after_removing(mesh, set).ok();
}

// Carves a grid with the solver so that the surface gets complicated, checking every step.
TetMesh carved_grid(int nx, int ny, int nz, unsigned seed, int steps) {
    return testkit::carved_grid(nx, ny, nz, seed, steps, {}, [&](const TetMesh& m) {
        EXPECT_TRUE(check_manifold(m.to_data()).ok()) << "seed " << seed;
    });
}

TEST(SingleTetTest, AgreesWithBruteForceInEveryCase) {
    // (surface faces, verdict) -> times seen
    std::map<std::pair<int, bool>, int> seen;
    for (unsigned seed = 1; seed <= 6; ++seed) {
        const TetMesh m = carved_grid(4, 3, 2 + static_cast<int>(seed % 2), seed,
                                      10 * static_cast<int>(seed - 1));
        ASSERT_TRUE(check_manifold(m.to_data()).ok());
        for (std::uint32_t i = 0; i < m.num_tets(); ++i) {
            const TetId t(i);
            if (!m.alive(t)) continue;
            const TetId one[] = {t};
            const bool fast = is_removable(m, t);
            ASSERT_EQ(fast, brute_force_removable(m, one))
                << "seed " << seed << " tet " << i << " faces " << m.surface_face_count(t);
            EXPECT_EQ(fast, is_removable_set(m, one));
            ++seen[{m.surface_face_count(t), fast}];
        }
    }
    for (int k = 0; k <= 2; ++k) {
        EXPECT_GT((seen[{k, true}]), 0) << k << " surface faces, removable";
        EXPECT_GT((seen[{k, false}]), 0) << k << " surface faces, not removable";
    }
    EXPECT_GT((seen[{3, true}]), 0);
    EXPECT_EQ((seen[{3, false}]), 0);
}

TEST(SingleTetTest, FloatingTetAndPyramid) {
    MeshData d;
    d.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
    d.tets = {{0, 1, 2, 3}};
    EXPECT_TRUE(is_removable(TetMesh::build(d), TetId(0)));  // 4 surface faces
    d.tets = {{0, 1, 2, 3}, {1, 2, 3, 4}};
    const TetMesh two = TetMesh::build(d);
    EXPECT_EQ(two.surface_face_count(TetId(0)), 3);
    EXPECT_TRUE(is_removable(two, TetId(0)));
}

}  // namespace
}  // namespace cautery
