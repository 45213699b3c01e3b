// The --huge benchmark's mesh: a jittered Kuhn lattice (testkit's grid of unit cubes, six Kuhn
// tets each, every vertex moved by a seeded uniform offset of up to 0.1 per coordinate). It is
// made in about a second at 10M tets, where TetGen would take many minutes; a manifold ball,
// conformal, no tet flipped by the jitter (checked); the jitter keeps the ties of a regular grid
// (equal centroid distances) out of the near-tip query.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/mesh_data.h"

namespace cautery::bench {

//! The shape name the benchmark flags use for it.
inline constexpr const char* kLatticeShape = "kuhn";

//! \brief n x n x n cells with n = round(cbrt(target_tets / 6)) (at least 1), jittered from
//! `seed`. \throws std::logic_error if a tet came out inverted or flat (a bug).
[[nodiscard]] MeshData lattice_mesh(std::size_t target_tets, std::uint64_t seed);

}  // namespace cautery::bench
