// Hand-built test meshes: a box of nx*ny*nz unit cells, each split into the six Kuhn
// tetrahedra around the cell's main diagonal, which conforms across cells. Used by the unit
// and property tests to build the paper's situations by hand.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "core/mesh_data.h"

namespace cautery::testkit {

inline std::uint32_t grid_vertex(int nx, int ny, int x, int y, int z) {
    return static_cast<std::uint32_t>(x + (nx + 1) * (y + (ny + 1) * z));
}

//! \brief The tets of cell (x, y, z) are at indices 6 * cell .. 6 * cell + 5, where
//! cell = x + nx * (y + ny * z).
inline MeshData grid_mesh(int nx, int ny, int nz) {
    MeshData m;
    for (int z = 0; z <= nz; ++z)
        for (int y = 0; y <= ny; ++y)
            for (int x = 0; x <= nx; ++x) m.points.push_back({double(x), double(y), double(z)});
    std::array<int, 3> perm{0, 1, 2};
    std::array<std::array<int, 3>, 6> perms{};
    for (int p = 0; p < 6; ++p) {
        perms[p] = perm;
        std::next_permutation(perm.begin(), perm.end());
    }
    for (int z = 0; z < nz; ++z)
        for (int y = 0; y < ny; ++y)
            for (int x = 0; x < nx; ++x)
                for (const auto& p : perms) {
                    std::array<int, 3> c{x, y, z};
                    std::array<std::uint32_t, 4> t{};
                    t[0] = grid_vertex(nx, ny, c[0], c[1], c[2]);
                    for (int k = 0; k < 3; ++k) {
                        ++c[p[k]];
                        t[k + 1] = grid_vertex(nx, ny, c[0], c[1], c[2]);
                    }
                    m.tets.push_back(t);
                }
    return m;
}

inline std::uint32_t grid_cell_first_tet(int nx, int ny, int x, int y, int z) {
    return static_cast<std::uint32_t>(6 * (x + nx * (y + ny * z)));
}

//! The target of figure3_grid(): no set of tets within the stars of its vertices mends it.
inline constexpr std::uint32_t kFigure3Target = 70;

//! \brief Figure 3 of the paper (a target with no local solution): a 2x3x2 grid carved by a
//! seeded search found once (the removed tets carry removed_at 0), which leaves tet
//! kFigure3Target with an edge singularity no set within the stars of its vertices can mend
//! (core/solver_test.cc proves it by brute force).
inline MeshData figure3_grid() {
    MeshData d = grid_mesh(2, 3, 2);
    d.removed_at.assign(d.tets.size(), -1);
    for (int t : {0,  1,  2,  4,  5,  6,  8,  9,  11, 12, 13, 14, 15, 17, 18, 19, 20,
                  21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 34, 36, 37, 38, 39,
                  40, 41, 43, 46, 49, 50, 51, 52, 53, 54, 55, 56, 61, 64, 66, 67})
        d.removed_at[static_cast<std::size_t>(t)] = 0;
    return d;
}

//! \brief A double cone: apexes 1 above and 2 below the centre 0 of a ring of n points (3 to
//! n + 2), 2n tets around the axis: tet i (i < n) is (0, ring i, ring i + 1, 1), tet n + i the
//! one below it. The star of 0 has 2n tets, those of 1 and 2 n each, and the edge (0, 1) a cycle
//! of n tets around it: stars and fans as large as wanted.
inline MeshData double_cone(std::uint32_t n) {
    MeshData d;
    d.points = {{0, 0, 0}, {0, 0, 1}, {0, 0, -1}};
    for (std::uint32_t i = 0; i < n; ++i) {
        const double phi = 6.283185307179586 * i / n;
        d.points.push_back({std::cos(phi), std::sin(phi), 0});
    }
    const auto ring = [&](std::uint32_t i) { return 3 + i % n; };
    for (std::uint32_t i = 0; i < n; ++i) d.tets.push_back({0, ring(i), ring(i + 1), 1});
    for (std::uint32_t i = 0; i < n; ++i) d.tets.push_back({0, ring(i + 1), ring(i), 2});
    return d;
}

}  // namespace cautery::testkit
