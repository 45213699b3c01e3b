// Test helpers over the fast mesh: a Kuhn tet picked by its cell and axis order, a Kuhn grid
// carved by a seeded sequence of solver removals (singular targets of every kind appear), the
// independent validator's verdict on removing a set, and a random candidate-like set.
// Header-only, for the unit tests of core/.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <random>
#include <span>
#include <vector>

#include "core/manifold_validator.h"
#include "core/plan.h"
#include "core/solver.h"
#include "core/tet_mesh.h"
#include "testkit/grid_mesh.h"

namespace cautery::testkit {

//! \brief The Kuhn tet of cell c of an nx*ny*nz grid_mesh() for axis order p: its corners are
//! c, c+e_p0, c+e_p0+e_p1 and c+(1,1,1). kNoTet if the mesh has no such tet.
inline TetId kuhn_tet(const TetMesh& m, int nx, int ny, std::array<int, 3> c,
                      std::array<int, 3> p) {
    std::array<VertexId, 4> want{};
    want[0] = VertexId(grid_vertex(nx, ny, c[0], c[1], c[2]));
    for (int k = 0; k < 3; ++k) {
        ++c[p[k]];
        want[k + 1] = VertexId(grid_vertex(nx, ny, c[0], c[1], c[2]));
    }
    for (TetId t : m.incident_tets(want[0])) {
        int hits = 0;
        for (VertexId v : want) hits += m.contains(t, v) ? 1 : 0;
        if (hits == 4) return t;
    }
    return kNoTet;
}

//! \brief check_manifold() of the mesh with `set` removed as well (the mesh is not changed).
inline ManifoldReport report_after_removing(const TetMesh& mesh, std::span<const TetId> set) {
    MeshData d = mesh.to_data();
    for (TetId t : set) d.removed_at[t.value()] = 0;
    return check_manifold(d);
}

//! \brief An nx*ny*nz Kuhn grid after `steps` picks of a random tet id (seeded), each solved
//! with `options` and applied when resolved; `on_applied` sees the mesh after each applied plan.
inline TetMesh carved_grid(int nx, int ny, int nz, unsigned seed, int steps,
                           const SolverOptions& options = {},
                           const std::function<void(const TetMesh&)>& on_applied = {}) {
    TetMesh m = TetMesh::build(grid_mesh(nx, ny, nz));
    std::mt19937 rng(seed);
    for (int s = 0; s < steps && m.num_alive_tets() > 0; ++s) {
        const TetId t(static_cast<std::uint32_t>(rng() % m.num_tets()));
        if (!m.alive(t)) continue;
        if (apply_plan(m, solve(m, t, options), s) && on_applied) on_applied(m);
    }
    return m;
}

//! \brief A random candidate-like set of up to 8 alive tets of `m`: face-connected (grown from a
//! tet through its faces) or, one time in four, scattered; sorted, as the solver's candidates are.
inline std::vector<TetId> random_tet_set(const TetMesh& m, std::mt19937& rng) {
    std::vector<TetId> set;
    const std::size_t want = 1 + rng() % 8;
    const bool scattered = rng() % 4 == 0;
    for (int guard = 0; guard < 200 && set.size() < want; ++guard) {
        TetId t(static_cast<std::uint32_t>(rng() % m.num_tets()));
        if (!set.empty() && !scattered)
            t = m.neighbor(set[rng() % set.size()], static_cast<int>(rng() % 4));
        if (t.valid() && m.alive(t) && std::find(set.begin(), set.end(), t) == set.end())
            set.push_back(t);
    }
    std::sort(set.begin(), set.end());
    return set;
}

}  // namespace cautery::testkit
