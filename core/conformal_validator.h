// The combinatorial half of conformality (definition 2.1), brute force and independent of the
// fast path: no repeated vertex in a tet, no vertex index out of range, no duplicate tets, no
// face in more than two tets. The geometric half (non-zero volume, inner faces separating
// their two tets, no overlaps) needs exact predicates and lives in geom/. The faces of a mesh,
// grouped, are offered to the other raw-array checkers (geom/, `cautery info`).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh_data.h"

namespace cautery {

struct ConformalProblem {
    std::vector<std::uint32_t> tets;  //!< tets involved
    std::string why;
    //! "tet 3: why", "tets 0, 3: why", or "mesh: why" when no tet is named.
    [[nodiscard]] std::string line() const;
};

struct ConformalReport {
    std::vector<ConformalProblem> problems;
    [[nodiscard]] bool ok() const { return problems.empty(); }
    [[nodiscard]] std::string summary() const;
};

//! \brief Whether tet `t` is alive and well formed: every vertex index < points.size(), no
//! vertex repeated. Only such tets have faces below.
[[nodiscard]] bool is_well_formed(const MeshData& data, std::size_t t);

//! \brief One triangular face of a tet, as the face matching sees it.
struct TetFace {
    std::array<std::uint32_t, 3> v;  //!< the face's vertices, ascending
    std::uint32_t tet;               //!< the tet it is a face of
    std::uint32_t opposite;          //!< the tet's fourth vertex
    //! Whether (v[0], v[1], v[2], opposite) is an odd permutation of the tet's vertices in file
    //! order: its orientation is then the opposite of the tet's.
    bool odd;
};

//! \brief The four faces of every alive, well-formed tet, grouped: equal faces are adjacent,
//! groups in ascending order of their vertices, a group's faces by tet id. Linear time (a
//! counting sort by the smallest vertex, then small sorts) and 24 bytes a face.
[[nodiscard]] std::vector<TetFace> grouped_faces(const MeshData& data);

//! \brief Calls f(first, last) for each group of equal faces [first, last) of `faces`.
template <class F>
void for_each_face_group(const std::vector<TetFace>& faces, F f) {
    for (std::size_t i = 0, j = 0; i < faces.size(); i = j) {
        j = i + 1;
        while (j < faces.size() && faces[j].v == faces[i].v) ++j;
        f(faces.data() + i, faces.data() + j);
    }
}

//! \brief Checks the alive tets of `data` (removed_at < 0, or all when removed_at is empty).
[[nodiscard]] ConformalReport check_conformal_combinatorial(const MeshData& data);

//! \brief The same, given grouped_faces(data) (for a caller that needs the faces again).
[[nodiscard]] ConformalReport check_conformal_combinatorial(const MeshData& data,
                                                            const std::vector<TetFace>& faces);

}  // namespace cautery
