#include "core/invariants.h"

#include <algorithm>
#include <vector>

namespace cautery {

namespace {

std::string check_tet_links(const TetMesh& mesh, TetId t) {
    for (int f = 0; f < 4; ++f) {
        const TetId n = mesh.raw_neighbor(t, f);
        if (!n.valid()) continue;
        int back = 0, shared = 0;
        for (int g = 0; g < 4; ++g) back += mesh.raw_neighbor(n, g) == t ? 1 : 0;
        for (VertexId v : mesh.vertices(t)) shared += mesh.contains(n, v) ? 1 : 0;
        if (back != 1 || shared != 3)
            return "tet " + std::to_string(t.value()) + " face " + std::to_string(f) +
                   ": neighbour " + std::to_string(n.value()) + " does not link back";
    }
    return {};
}

std::string check_vertex_count(const TetMesh& mesh, VertexId v) {
    std::uint32_t count = 0;
    for (TetId t : mesh.incident_tets(v)) {
        if (!mesh.alive(t)) continue;
        // The three faces of t at v: those opposite its other corners.
        for (int f = 0; f < 4; ++f)
            if (mesh.vertex(t, f) != v && !mesh.neighbor(t, f).valid()) ++count;
    }
    if (count != mesh.vertex_surface_face_count(v))
        return "vertex " + std::to_string(v.value()) + ": surface counter " +
               std::to_string(mesh.vertex_surface_face_count(v)) + " but " + std::to_string(count) +
               " surface faces around it";
    return {};
}

}  // namespace

std::string check_local_invariants(const TetMesh& mesh, std::span<const TetId> tets) {
    // A per-thread buffer, cleared on every call: a check that passes allocates nothing once it
    // has grown (the fuzzers and the simulator run this after every step).
    thread_local std::vector<VertexId> verts;
    verts.clear();
    for (TetId t : tets) {
        if (t.value() >= mesh.num_tets())
            return "tet id " + std::to_string(t.value()) + " out of range";
        if (auto e = check_tet_links(mesh, t); !e.empty()) return e;
        for (VertexId v : mesh.vertices(t)) verts.push_back(v);
    }
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    for (VertexId v : verts)
        if (auto e = check_vertex_count(mesh, v); !e.empty()) return e;
    return {};
}

std::string check_all_invariants(const TetMesh& mesh) {
    std::size_t alive = 0, surface = 0;
    for (std::uint32_t i = 0; i < mesh.num_tets(); ++i) {
        const TetId t(i);
        if (auto e = check_tet_links(mesh, t); !e.empty()) return e;
        if (!mesh.alive(t)) continue;
        ++alive;
        surface += static_cast<std::size_t>(mesh.surface_face_count(t));
    }
    for (std::uint32_t v = 0; v < mesh.num_vertices(); ++v)
        if (auto e = check_vertex_count(mesh, VertexId(v)); !e.empty()) return e;
    if (alive != mesh.num_alive_tets())
        return "alive count " + std::to_string(mesh.num_alive_tets()) + " but " +
               std::to_string(alive) + " alive tets";
    if (surface != mesh.num_surface_faces())
        return "surface count " + std::to_string(mesh.num_surface_faces()) + " but " +
               std::to_string(surface) + " surface faces";
    return {};
}

}  // namespace cautery
