// The combinatorial half of conformality (definition 2.1), brute force and independent of the
// fast path: no repeated vertex in a tet, no vertex index out of range, no duplicate tets, no
// face in more than two tets. The geometric half (non-zero volume, inner faces separating
// their two tets) needs exact predicates and lives in geom/.
#pragma once

#include <string>
#include <vector>

#include "core/mesh_data.h"

namespace cautery {

struct ConformalProblem {
    std::vector<std::uint32_t> tets;  //!< tets involved
    std::string why;
};

struct ConformalReport {
    std::vector<ConformalProblem> problems;
    [[nodiscard]] bool ok() const { return problems.empty(); }
    [[nodiscard]] std::string summary() const;
};

//! \brief Checks the alive tets of `data` (removed_at < 0, or all when removed_at is empty).
[[nodiscard]] ConformalReport check_conformal_combinatorial(const MeshData& data);

}  // namespace cautery
