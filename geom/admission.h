// Admission: is a mesh fit to be carved? The one check that `cautery check`, `cautery remove` and
// the simulator run on a mesh before they trust it. It only runs the independent validators
// (core's combinatorial conformality and manifold checks, geom's exact geometry and global
// intersection search) and words their findings; it shares no code with the fast path
// (TetMesh, the solver).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/conformal_validator.h"
#include "core/manifold_validator.h"
#include "core/mesh_data.h"
#include "geom/embedding.h"

namespace cautery {

struct AdmissionOptions {
    //! Accept tets with a negative orientation (still listed in the report).
    bool allow_inverted = false;
    //! Run the pair search (find_intersections) even when the embedding proof holds: every pair
    //! of touching boxes judged, as `cautery check --pair-search` does.
    bool pair_search = false;
    //! Called as each check starts ("conformal", "geometry", "manifold", "intersections"), for a
    //! progress display.
    std::function<void(std::string_view check)> on_check;
};

struct AdmissionReport {
    std::size_t alive_tets = 0;  //!< removed_at < 0 (all when there is no removed_at)
    //! Combinatorial problems first, then the local geometric ones, then intersecting pairs.
    ConformalReport conformal;
    std::size_t intersecting_pairs = 0;       //!< all of them (conformal lists the first ones)
    std::size_t intersection_candidates = 0;  //!< pairs whose bounding boxes touch (searched)
    //! Whether the pair search ran. It does not when the embedding proof (geom/embedding.h) holds:
    //! then no two tets meet outside what they share, and no pair was tested.
    bool pairs_searched = false;
    EmbeddingProof embedding;  //!< tried when every other check passed
    //! Alive tets with a negative orientation (geom's check_geometry), ascending.
    std::vector<std::uint32_t> inverted;
    bool inverted_allowed = false;
    ManifoldReport manifold;
    //! The manifold check needs every vertex index in range; when one is not, it is skipped
    //! (the conformal report names the tets) and the mesh counts as not manifold.
    bool manifold_checked = true;

    //! No alive tet: there is nothing to carve, and nothing a validator could judge.
    [[nodiscard]] bool empty() const { return alive_tets == 0; }
    [[nodiscard]] bool conformal_ok() const { return conformal.ok(); }
    [[nodiscard]] bool manifold_ok() const { return manifold_checked && manifold.ok(); }
    [[nodiscard]] bool orientation_ok() const { return inverted.empty() || inverted_allowed; }
    [[nodiscard]] bool valid() const {
        return !empty() && conformal_ok() && manifold_ok() && orientation_ok();
    }
    //! "valid", "no tetrahedra", or what failed: "not manifold", "not conformal",
    //! "N inverted tets", joined by " and ".
    [[nodiscard]] std::string verdict() const;
    //! The distinct failing vertices, and edges as (a, b) with a < b, sorted.
    [[nodiscard]] std::vector<std::uint32_t> bad_vertices() const;
    [[nodiscard]] std::vector<std::pair<std::uint32_t, std::uint32_t>> bad_edges() const;
    //! "N inverted tets (negative orientation): 3, 17, 20, ..." with the first `max_ids`.
    [[nodiscard]] std::string inverted_text(std::size_t max_ids = 10) const;
    //! One line per failing vertex or edge (with every reason found for it), then one per
    //! conformality problem, then one for inverted tets unless they are allowed. Vertex and tet
    //! numbers are 0-based, in file order.
    [[nodiscard]] std::vector<std::string> problem_lines() const;
    //! The first `max_lines` of problem_lines(), each after `indent` and ending in a newline,
    //! then "... and N more" and `more_hint` when some were left out.
    [[nodiscard]] std::string problems_text(std::size_t max_lines, const std::string& indent = "  ",
                                            const std::string& more_hint = "") const;
};

//! \brief Judges the alive tets of `data`: at least one; conformal (core's combinatorial check,
//! check_geometry, and no intersecting pair); manifold (check_manifold), when every vertex index is
//! in range; and positively oriented unless `options.allow_inverted`. When every other check has
//! passed and no tet is inverted, the intersections are first settled by the embedding proof from
//! the boundary surface; the pair search (find_intersections) runs when that does not prove them
//! absent, or always with `options.pair_search`. The verdict is the same either way.
[[nodiscard]] AdmissionReport admit(const MeshData& data, const AdmissionOptions& options = {});

}  // namespace cautery
