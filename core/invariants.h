// Cheap local invariants of the fast mesh, checked after each step by the simulator and the
// fuzzers: neighbour links are symmetric, and the surface counters of the touched vertices
// equal a recount from their stars. Local (reads only the stars of the given tets' vertices).
#pragma once

#include <span>
#include <string>

#include "core/tet_mesh.h"

namespace cautery {

//! \brief Empty when the invariants hold around `tets` (dead or alive); else what broke, where.
//! No allocation when they hold (a per-thread buffer, once it has grown).
[[nodiscard]] std::string check_local_invariants(const TetMesh& mesh, std::span<const TetId> tets);

//! \brief The same over the whole mesh: O(n).
[[nodiscard]] std::string check_all_invariants(const TetMesh& mesh);

}  // namespace cautery
