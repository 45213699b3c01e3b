#include "core/removability.h"

#include "core/fan_walk.h"

namespace cautery {

namespace {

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
            return !tet_edge_on_surface(mesh, t, faces[0], faces[1]);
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
