#include "core/removability.h"

#include "core/fan_walk.h"

namespace cautery {

namespace {

// Is the edge joining corners i and j of t on the surface? t's faces holding the edge are not on
// the surface (its surface faces are the two opposite i and j), so the edge's fan is walked from
// t, out through the face opposite one of its other corners: reaching the surface, the edge is
// on it; coming back to t, the fan is closed and the edge inside. A walk that gets lost (the mesh
// is not manifold there) gets the star scan's answer. ([[maybe_unused]]: mutant 02 of
// props/mutants replaces its one call.)
[[maybe_unused]] bool opposite_edge_on_surface(const TetMesh& mesh, TetId t, int i, int j) {
    const VertexId a = mesh.vertex(t, i), b = mesh.vertex(t, j);
    int k = 0;
    while (k == i || k == j) ++k;
    const WalkEnd end =
        walk_fan(mesh, t, a, b, mesh.vertex(t, k), mesh.incident_tets(a).size(), [](TetId) {});
    if (end.lost) return mesh.is_surface_edge(Edge(a, b));
    return !end.closed;
}

// The verdict of 3.3.1 for a tet whose k surface faces are faces[0..k).
bool single_tet_verdict(const TetMesh& mesh, TetId t, const std::array<int, 4>& faces, int k) {
    switch (k) {
        case 0:
            for (int i = 0; i < 4; ++i)
                if (mesh.is_surface_vertex(mesh.vertex(t, i))) return false;
            return true;
        case 1: return !mesh.is_surface_vertex(mesh.vertex(t, faces[0]));
        case 2:
            // Face f is opposite corner f, so the edge opposite both faces joins corners f0, f1.
            return !opposite_edge_on_surface(mesh, t, faces[0], faces[1]);
        default: return true;
    }
}

}  // namespace

SingleTetCase test_single_tet(const TetMesh& mesh, TetId t) {
    CAUTERY_ASSERT(mesh.alive(t), "the 3.3.1 test of a dead tet");
    SingleTetCase r;
    for (int f = 0; f < 4; ++f)
        if (mesh.is_surface_face(t, f)) r.faces[r.surface_faces++] = f;
    r.removable = single_tet_verdict(mesh, t, r.faces, r.surface_faces);
    return r;
}

bool is_removable(const TetMesh& mesh, TetId t) { return test_single_tet(mesh, t).removable; }

}  // namespace cautery
