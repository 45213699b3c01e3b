#include "core/classification.h"

#include "core/fan_walk.h"
#include "core/removability.h"

namespace cautery {

const char* to_string(SingularityKind k) {
    switch (k) {
        case SingularityKind::none: return "removable";
        case SingularityKind::vertex: return "vertex singularity";
        case SingularityKind::edge: return "edge singularity";
        case SingularityKind::multiple: return "multiple singularities";
    }
    return "?";
}

Classification classify(const TetMesh& mesh, TetId t) {
    // One 3.3.1 case analysis: its verdict says whether there is a singularity, its faces where.
    const SingleTetCase test = test_single_tet(mesh, t);
    Classification c;
    c.surface_faces = test.surface_faces;
    if (test.removable) return c;
    switch (c.surface_faces) {
        case 1:
            c.kind = SingularityKind::vertex;
            c.vertex = mesh.vertex(t, test.faces[0]);
            return c;
        case 2:
            c.kind = SingularityKind::edge;
            c.edge = Edge(mesh.vertex(t, test.faces[0]), mesh.vertex(t, test.faces[1]));
            return c;
        default: break;
    }
    // No surface face, yet some corner is on the surface (else 3.3.1 would allow removal).
    const auto v = mesh.vertices(t);
    for (int i = 0; i < 4; ++i)
        if (mesh.is_surface_vertex(v[i])) c.surface_vertices.push_back(v[i]);
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
            if (mesh.is_surface_vertex(v[i]) && mesh.is_surface_vertex(v[j]) &&
                tet_edge_on_surface(mesh, t, i, j))
                c.surface_edges.emplace_back(v[i], v[j]);
    if (c.surface_vertices.size() == 1) {
        c.kind = SingularityKind::vertex;
        c.vertex = c.surface_vertices.front();
    } else {
        c.kind = SingularityKind::multiple;
    }
    return c;
}

}  // namespace cautery
