// The small meshes of the bounded exhaustive check (props/exhaustive.cc) and of the property
// generators: every star of an inner vertex with at most 12 tets (a cone over each triangulated
// sphere with at most 8 vertices), every star of an inner edge with 3 to 12 tets, the stars of
// surface vertices over every small triangulated disk, open fans around a surface edge, grids, a
// sheet two tets thick and the paper's figures (2, 4, and the pierce-through and two-components
// situations of 3.1). Also the combinatorial symmetries of a mesh, for symmetry reduction.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh_data.h"

namespace cautery::props {

inline constexpr int kSkip = -1;
inline constexpr int kEveryState = 1000;

struct SmallMesh {
    std::string name;    //!< e.g. "vertex-star-8v-3", "edge-star-5", "grid-2x2x2"
    std::string family;  //!< the catalogue's heading it is listed under
    MeshData mesh;
    //! Tets already removed in the state the exploration starts from (a manifold state).
    std::vector<std::uint32_t> start_dead;
    //! Tets removed beyond the start in the default run (ctest), in the sanitizer build's run
    //! and in scripts/exhaustive's; a depth at or above the number of alive tets explores every
    //! reachable state, kSkip leaves the mesh out of that run.
    int depth = 0;
    int sanitized_depth = 0;
    int long_depth = 0;
    //! The points embed the mesh (positive volumes, conformal). The enumerated stars are only
    //! combinatorial: their points are a layout, not a realization; the exhaustive checks read
    //! only the connectivity, and only geometric meshes serve as property base meshes.
    bool geometric = false;
    //! The exhaustive check also runs the paper mode under the volume criterion here, against the
    //! reference (meshes whose tets differ in volume, so that the criterion decides something).
    bool volumes = false;
    //! The depth in the quick pass (`props_exhaustive --smoke`, scripts/mutation-check's first
    //! seconds), or kSkip: the stars, fans and figures that fail fast.
    int smoke_depth = kSkip;
};

//! \brief Every mesh of the catalogue, in a fixed order (cheap to build: no TetGen but the
//! sheet's one run).
[[nodiscard]] const std::vector<SmallMesh>& small_mesh_catalogue();

//! \brief The catalogue entry called `name`. \throws std::invalid_argument if there is none.
[[nodiscard]] const SmallMesh& small_mesh(const std::string& name);

//! \brief The geometric meshes of the catalogue with an inner vertex or an inner edge (stars,
//! rings, the planisphere), for the property generators.
[[nodiscard]] const std::vector<std::string>& small_base_mesh_names();

using Triangle = std::array<std::uint32_t, 3>;

//! \brief The triangulations of the 2-sphere with `n` vertices (4 <= n <= 9), one per
//! isomorphism class, labelled 0..n-1 (1, 1, 2, 5, 14 and 50 of them for n = 4..9).
[[nodiscard]] std::vector<std::vector<Triangle>> sphere_triangulations(int n);

//! \brief The combinatorial symmetries of a face-connected mesh: each is the permutation of tet
//! ids induced by a vertex permutation that maps the set of tets onto itself (the identity
//! first). Empty when the mesh is not face-connected.
[[nodiscard]] std::vector<std::vector<std::uint32_t>> tet_symmetries(const MeshData& mesh);

//! \brief A canonical form of a face-connected mesh's tets: equal exactly for isomorphic meshes.
[[nodiscard]] std::vector<std::array<std::uint32_t, 4>> canonical_tets(const MeshData& mesh);

}  // namespace cautery::props
