#include "core/removability.h"

#include <algorithm>
#include <array>

namespace cautery {

bool is_removable(const TetMesh& mesh, TetId t) {
    CAUTERY_ASSERT(mesh.alive(t), "is_removable() of a dead tet");
    std::array<int, 4> faces{};
    int k = 0;
    for (int f = 0; f < 4; ++f)
        if (mesh.is_surface_face(t, f)) faces[k++] = f;
    switch (k) {
        case 0:
            for (int i = 0; i < 4; ++i)
                if (mesh.is_surface_vertex(mesh.vertex(t, i))) return false;
            return true;
        case 1: return !mesh.is_surface_vertex(mesh.vertex(t, faces[0]));
        case 2:
            // Face f is opposite corner f, so the edge opposite both faces joins corners f0, f1.
            return !mesh.is_surface_edge(Edge(mesh.vertex(t, faces[0]), mesh.vertex(t, faces[1])));
        default: return true;
    }
}

}  // namespace cautery
