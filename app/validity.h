// Is a mesh fit for removal? The three independent checks in one report (combinatorial and
// geometric conformality, the manifold validator), printed for people (capped) or as JSON (all).
// `cautery check` prints it; `cautery remove` refuses a mesh it does not pass.
#pragma once

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/conformal_validator.h"
#include "core/manifold_validator.h"
#include "core/mesh_data.h"

namespace cautery::app {

struct ValidityReport {
    ConformalReport conformal;  //!< combinatorial problems first, then geometric ones
    ManifoldReport manifold;
    //! The manifold check needs every vertex index in range; when one is not, it is skipped
    //! (the conformal report names the tets) and the mesh counts as not manifold.
    bool manifold_checked = true;

    [[nodiscard]] bool conformal_ok() const { return conformal.ok(); }
    [[nodiscard]] bool manifold_ok() const { return manifold_checked && manifold.ok(); }
    [[nodiscard]] bool valid() const { return conformal_ok() && manifold_ok(); }
    //! "valid", or "not manifold", "not conformal", "not manifold and not conformal".
    [[nodiscard]] std::string verdict() const;
    //! The distinct failing vertices, and edges as (a, b) with a < b, sorted.
    [[nodiscard]] std::vector<std::uint32_t> bad_vertices() const;
    [[nodiscard]] std::vector<std::pair<std::uint32_t, std::uint32_t>> bad_edges() const;
};

//! \brief Runs check_conformal (geom: combinatorial + exact geometric) and check_manifold.
[[nodiscard]] ValidityReport check_validity(const MeshData& data);

//! \brief Writes the problems, one line per failing vertex, edge or conformality problem (each
//! with every reason found), prefixed by `indent`; at most `max_lines` of them, then a line
//! counting the rest. Vertex and tet numbers are 0-based, in file order.
void print_problems(std::ostream& out, const ValidityReport& report, std::size_t max_lines,
                    const std::string& indent = "  ");

//! \brief {"valid", "verdict", "conformal": {"ok", "problems": [{"tets", "why"}]},
//! "manifold": {"ok", "checked", "bad_vertices": [v], "bad_edges": [[a, b]],
//! "vertices": [{"vertex", "why"}], "edges": [{"a", "b", "why"}]}} with every problem.
[[nodiscard]] nlohmann::json to_json(const ValidityReport& report);

}  // namespace cautery::app
