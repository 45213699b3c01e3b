// A second, deliberately naive implementation of the paper's search (3.4.1-3.4.3), written from
// the text on ReferenceMesh, with brute-force remove-and-validate as its removability test. It
// shares no code with core's solver; the properties compare the size of what each finds.
//
// Conventions the paper leaves open, fixed here as core documents them: a path's depth counts its
// tets (the target is depth 1, so max_depth 10 allows 10 tets); the breadth-first search visits a
// tet's neighbours in the order of its faces (face f opposite stored corner f) and expands no tet
// that already touches the surface at the singular vertex; the edge fan's "left" side is the one
// entered through the target's lower-numbered face that contains the edge, and on a tie in size
// the left side is tried first.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/plan.h"
#include "core/solver.h"
#include "props/reference_mesh.h"

namespace cautery::props {

struct ReferenceResult {
    bool found = false;
    std::vector<std::uint32_t> tets;  //!< sorted
    Strategy strategy = Strategy::unresolved;
    std::string singularity;  //!< "none", "vertex V", "edge (A,B)" or "multiple"
};

//! \brief The paper's algorithm for `target` (the paper's locality restriction when
//! `restrict`), in the paper mode: tets with several singularities are not resolved. Under the
//! volume criterion (the paper's stated option) the smallest volume wins: every path is
//! considered, and the fan side of smaller volume is tried first. \pre the model is manifold
//! and target alive.
[[nodiscard]] ReferenceResult paper_solve(const ReferenceMesh& m, std::uint32_t target,
                                          int max_depth, bool extended, bool restrict,
                                          Criterion criterion = Criterion::cardinality);

//! The sum of the tets' volumes, each |det(b - a, c - a, d - a)| / 6 from m's points.
[[nodiscard]] double reference_volume(const ReferenceMesh& m, const std::vector<std::uint32_t>& s);

}  // namespace cautery::props
