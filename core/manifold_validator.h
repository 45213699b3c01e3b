// The independent, brute-force manifold check (definition 2.2 of the paper). Deliberately
// slow and obvious, and sharing no code with the fast path (TetMesh, removability, solver):
// tests trust it to judge that code.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/mesh_data.h"

namespace cautery {

struct VertexProblem {
    std::uint32_t vertex;
    std::string why;  //!< e.g. "link has 2 components", "link vertex 17 is pinched"
};
struct EdgeProblem {
    std::uint32_t a, b;  //!< a < b
    std::string why;     //!< e.g. "fan of 4 tets falls into 2 pieces"
};

struct ManifoldReport {
    std::vector<VertexProblem> vertices;
    std::vector<EdgeProblem> edges;
    [[nodiscard]] bool ok() const { return vertices.empty() && edges.empty(); }
    //! One line per problem, for people.
    [[nodiscard]] std::string summary() const;
};

//! \brief Checks the alive tets of `data` (those with removed_at < 0, or all when removed_at is
//! empty): every vertex link is a 2-sphere or a 2-disk (connected, no pinched link vertex, every
//! link edge in one or two link triangles, Euler characteristic 2 or 1) and every edge's tets
//! form one connected fan. Vertices used by no alive tet are ignored.
[[nodiscard]] ManifoldReport check_manifold(const MeshData& data);

//! What a vertex link turned out to be.
enum class LinkKind {
    empty,   //!< the vertex is used by no alive tet
    sphere,  //!< inner vertex: closed, connected, unpinched, Euler characteristic 2
    disk,    //!< surface vertex: one boundary cycle, connected, unpinched, Euler characteristic 1
    other,   //!< anything else (the vertex is a singularity)
};

//! \brief The combinatorics of one vertex link, as computed by the checker (for tests/tools).
//! Counts are of distinct link simplices; `components` counts pieces connected through shared
//! link edges.
struct LinkSummary {
    LinkKind kind = LinkKind::empty;
    int vertices = 0, edges = 0, triangles = 0;
    int boundary_edges = 0;  //!< link edges in exactly one link triangle
    int components = 0;      //!< edge-connected components of the link triangles
    [[nodiscard]] int euler() const { return vertices - edges + triangles; }
};

//! \brief Builds and classifies the link of `vertex` in the alive tets of `data`.
[[nodiscard]] LinkSummary describe_link(const MeshData& data, std::uint32_t vertex);

//! \brief The same check restricted to the given vertices and to the edges incident to them
//! (the "touched region" after a removal).
[[nodiscard]] ManifoldReport check_manifold_around(const MeshData& data,
                                                   const std::vector<std::uint32_t>& vertices);

//! \brief The check a caller runs after changing some tets (removing them, or restoring them):
//! the links of the corners of the `changed` tets and the fans of the edges at those corners,
//! on the alive tets of `data` that touch them. `data` holds the mesh after the change (its
//! removed_at says which tets are dead); nothing else can have changed, so this equals
//! check_manifold(data) on a mesh that was manifold before. Cost: one comparison of data.tets
//! with the tets of the previous call (the tets around each vertex are kept from one call to
//! the next while the tets are the same, and built again from them when not) plus the region;
//! no allocation once its per-thread buffers have grown (but for the problems it reports).
//! \throws std::out_of_range for a changed tet id not in data.tets.
[[nodiscard]] ManifoldReport check_manifold_after(const MeshData& data,
                                                  std::span<const std::uint32_t> changed);

//! \brief check_manifold_after(data, changed).ok(), without putting anything into words: the
//! same checks, stopping at the first problem; no allocation once the per-thread buffers have
//! grown, whatever the verdict. For callers that judge often and explain only a failure (by
//! calling check_manifold_after then). \throws std::out_of_range as check_manifold_after.
[[nodiscard]] bool is_manifold_after(const MeshData& data, std::span<const std::uint32_t> changed);

}  // namespace cautery
