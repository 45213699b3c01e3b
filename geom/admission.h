// Admission: is a mesh fit to be carved? The one check that `cautery check`, `cautery remove` and
// the simulator run on a mesh before they trust it. It only runs the independent validators
// (core's combinatorial conformality and manifold checks, geom's exact geometry) and words
// their findings; it shares no code with the fast path (TetMesh, the solver).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/conformal_validator.h"
#include "core/manifold_validator.h"
#include "core/mesh_data.h"

namespace cautery {

struct AdmissionReport {
    std::size_t alive_tets = 0;  //!< removed_at < 0 (all when there is no removed_at)
    ConformalReport conformal;   //!< combinatorial problems first, then geometric ones
    ManifoldReport manifold;
    //! The manifold check needs every vertex index in range; when one is not, it is skipped
    //! (the conformal report names the tets) and the mesh counts as not manifold.
    bool manifold_checked = true;

    //! No alive tet: there is nothing to carve, and nothing a validator could judge.
    [[nodiscard]] bool empty() const { return alive_tets == 0; }
    [[nodiscard]] bool conformal_ok() const { return conformal.ok(); }
    [[nodiscard]] bool manifold_ok() const { return manifold_checked && manifold.ok(); }
    [[nodiscard]] bool valid() const { return !empty() && conformal_ok() && manifold_ok(); }
    //! "valid", "no tetrahedra", "not manifold", "not conformal" or
    //! "not manifold and not conformal".
    [[nodiscard]] std::string verdict() const;
    //! The distinct failing vertices, and edges as (a, b) with a < b, sorted.
    [[nodiscard]] std::vector<std::uint32_t> bad_vertices() const;
    [[nodiscard]] std::vector<std::pair<std::uint32_t, std::uint32_t>> bad_edges() const;
    //! One line per failing vertex or edge (with every reason found for it), then one per
    //! conformality problem. Vertex and tet numbers are 0-based, in file order.
    [[nodiscard]] std::vector<std::string> problem_lines() const;
    //! The first `max_lines` of problem_lines(), each after `indent` and ending in a newline,
    //! then "... and N more" and `more_hint` when some were left out.
    [[nodiscard]] std::string problems_text(std::size_t max_lines, const std::string& indent = "  ",
                                            const std::string& more_hint = "") const;
};

//! \brief Judges the alive tets of `data`: at least one; conformal (check_conformal: the
//! combinatorial and the exact geometric half); manifold (check_manifold), when every vertex
//! index is in range.
[[nodiscard]] AdmissionReport admit(const MeshData& data);

}  // namespace cautery
