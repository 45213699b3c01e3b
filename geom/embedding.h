// The embedding proof: the global half of "two tets meet only in a common face, edge or vertex"
// (definition 2.1) proved from the boundary surface alone, so that `cautery check` need not test
// the ~43 pairs of touching boxes each tet of a sound mesh has (find_intersections). It only ever
// answers "proved" or "not proved"; when not proved, the caller runs the pair search, which then
// decides and names the pairs. Why it holds:
//
// Let every alive tet be positively oriented and not flat, every face be shared by at most two
// tets lying on opposite sides of it, and the mesh be manifold (a 3-manifold with boundary whose
// boundary faces form closed surfaces). Orient each boundary triangle away from its tet. Then for a
// point p on no triangle, the number of tets containing p equals the winding number of the
// boundary surface around p: the tets' boundaries cancel across shared faces (opposite
// orientations), and no tet counts negatively. If the boundary triangles pairwise meet exactly in
// the vertex or edge they share (or not at all), each connected component S_i is an embedded closed
// surface: it has a bounded and an unbounded side, its winding number w_i is +1 or -1 on the
// bounded one (the sign of the volume it encloses) and 0 on the other, and the count rises by one
// across S_i from its outer side (away from the tets) to its inner side. If the count just outside
// every S_i is 0, then each region of the surfaces' complement, being next to some S_i, counts 0
// or 1: the tets' interiors are pairwise disjoint. Two closed tets then cannot meet outside what
// they share either: at an interior point of the mesh the map is a local homeomorphism (a fan or a
// vertex star that wrapped twice would count 2 on an open set), so a second preimage would bring
// an overlap of positive volume; two boundary points would be a touch of two boundary triangles.
// The count just outside S_i, at any vertex v of S_i, is sum_{j != i} w_j(v) plus w_i on S_i's
// outer side (0 when S_i encloses its tets, -1 for a cavity's boundary); each w_j(v) is read off a
// ray from v towards growing x, counting signed crossings of S_j's triangles with exact predicates.
// The boundary's topology is checked again here, not taken from the manifold check: every edge in
// two boundary triangles of opposite directions, the triangles at each vertex one cycle. Any
// degenerate case (a ray through an edge, an enclosed volume whose sign floating point cannot
// prove, a face of three tets) answers "not proved".
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/conformal_validator.h"
#include "core/mesh_data.h"

namespace cautery {

struct EmbeddingProof {
    bool proved = false;
    std::string why_not;                 //!< when not proved, the first reason found
    std::size_t boundary_triangles = 0;  //!< faces of exactly one alive tet
    std::size_t triangle_pairs = 0;      //!< pairs of boundary triangles whose boxes touch
    std::size_t components = 0;          //!< pieces of the boundary surface (joined by edges)
};

//! \brief Whether the closed triangles (x[0], x[1], x[2]) and (y[0], y[1], y[2]) of `points`
//! (each non-degenerate) meet anywhere but in the vertices they share by index, exactly: sharing
//! an edge, anywhere off it; sharing a vertex, anywhere else; sharing none, at all.
[[nodiscard]] bool triangles_meet(const std::vector<Point3>& points,
                                  const std::array<std::uint32_t, 3>& x,
                                  const std::array<std::uint32_t, 3>& y);

//! \brief Proves, when it can, that no two alive tets of `data` meet outside the face, edge or
//! vertex they share (find_intersections would find no pair). `faces` is grouped_faces(data).
//! Precondition, which the caller has established with the other validators (admit() does):
//! every alive tet has its vertex indices in range, finite coordinates and a positive orientation;
//! the combinatorial and geometric conformality checks and the manifold check pass. Without it
//! the answer means nothing. Exact: every sign it relies on is an exact predicate's, or a
//! floating-point sum whose error bound proves it.
[[nodiscard]] EmbeddingProof prove_embedding(const MeshData& data,
                                             const std::vector<TetFace>& faces);

}  // namespace cautery
