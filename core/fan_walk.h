// A walk around the fan of tets of an edge, through neighbor(): from a tet of the fan, out
// through its face that holds the edge, tet by tet, until the surface or back at the start. On a
// manifold mesh the fan is a cycle (an inner edge) or a chain ending in two surface faces, so a
// walk costs the fan's size (a few tets), where scanning a star costs the star. Used by the 3.3.1
// test (is the opposite edge on the surface?), the 3.4.1 classification, the 3.3.2 set test
// (stage 2 and 3) and what a solve remembers of its refusals (split_fans.h).
#pragma once

#include <cstddef>
#include <type_traits>

#include "core/tet_mesh.h"

namespace cautery {

// Where a walk around the fan of (a, b) ended.
struct WalkEnd {
    TetId tet;       //!< the last tet; its face opposite `exit` (on the surface) contains a, b
    VertexId third;  //!< that face's vertex other than a and b
    bool closed;     //!< came back to the start instead
    bool lost;       //!< ran past `guard` steps, or into a tet without the edge
};

// Walks the fan of (a, b) from `start`, leaving each tet through its face that contains a and b
// and is opposite `exit`; calls met(tet) for every tet met but the start. A met() that returns
// bool stops the walk by returning false: the end is then that tet, with no third vertex.
template <class Met>
inline WalkEnd walk_fan(const TetMesh& mesh, TetId start, VertexId a, VertexId b, VertexId exit,
                        std::size_t guard, Met&& met) {
    TetId cur = start;
    for (std::size_t steps = 0; steps <= guard; ++steps) {
        int exit_face = -1;
        VertexId w = kNoVertex;
        for (int i = 0; i < 4; ++i) {
            const VertexId x = mesh.vertex(cur, i);
            if (x == exit)
                exit_face = i;
            else if (x != a && x != b)
                w = x;
        }
        if (exit_face < 0) break;
        const TetId n = mesh.neighbor(cur, exit_face);
        if (!n.valid()) return {cur, w, false, false};
        if (n == start) return {cur, w, true, false};
        if constexpr (std::is_same_v<decltype(met(n)), bool>) {
            if (!met(n)) return {n, kNoVertex, false, false};
        } else {
            met(n);
        }
        exit = w;
        cur = n;
    }
    return {cur, kNoVertex, false, true};
}

// Is the edge joining corners i and j of alive tet t on the surface (in some surface face)? Its
// fan is walked from t, out through the face opposite one of t's other corners: reaching the
// surface, the edge is on it (its fan is a chain); coming back to t, the fan is closed and the
// edge inside. The walk costs the fan, where TetMesh::is_surface_edge scans a star; a walk that
// gets lost (the mesh is not manifold there) gets the star scan's answer. (3.3.1's two-face case
// and 3.4.1's classification of a tet without surface faces.)
inline bool tet_edge_on_surface(const TetMesh& mesh, TetId t, int i, int j) {
    const VertexId a = mesh.vertex(t, i), b = mesh.vertex(t, j);
    int k = 0;
    while (k == i || k == j) ++k;
    const WalkEnd end =
        walk_fan(mesh, t, a, b, mesh.vertex(t, k), mesh.incident_tets(a).size(), [](TetId) {});
    if (end.lost) return mesh.is_surface_edge(Edge(a, b));
    return !end.closed;
}

}  // namespace cautery
