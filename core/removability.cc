#include "core/removability.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "core/tet_set.h"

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

namespace {

// The corners of t other than those at local indices i and j.
std::array<int, 2> other_corners(int i, int j) {
    std::array<int, 2> r{};
    int n = 0;
    for (int k = 0; k < 4; ++k)
        if (k != i && k != j) r[n++] = k;
    return r;
}

// Buffers the set test reuses from one call to the next (one set per thread), so that a test
// allocates nothing once they have grown: the solver runs thousands of set tests per second.
struct SetTestScratch {
    std::vector<TetId> remaining;
    std::vector<char> seen;
    std::vector<std::size_t> stack;
    std::vector<std::pair<VertexId, VertexId>> link_edges;
    std::vector<VertexId> link_vertices;
    std::vector<std::size_t> parent;
    std::vector<Edge> edges;
    std::vector<VertexId> vertices;
};

SetTestScratch& scratch() {
    thread_local SetTestScratch s;
    return s;
}

// Edge test of 3.3.2: do the tets around e that survive the removal of `set` stay connected
// through the faces that contain e?
bool edge_stays_connected(const TetMesh& mesh, Edge e, const TetSet& set, SetTestScratch& s) {
    auto& remaining = s.remaining;
    remaining.clear();
    for (TetId t : mesh.incident_tets(e.a))
        if (mesh.alive(t) && !set.contains(t) && mesh.contains(t, e.b)) remaining.push_back(t);
    if (remaining.size() <= 1) return true;
    s.seen.assign(remaining.size(), 0);
    s.stack.assign(1, 0);
    s.seen[0] = 1;
    std::size_t reached = 1;
    while (!s.stack.empty()) {
        const TetId t = remaining[s.stack.back()];
        s.stack.pop_back();
        const auto faces = other_corners(mesh.local_index(t, e.a), mesh.local_index(t, e.b));
        for (int f : faces) {
            const TetId n = mesh.neighbor(t, f);
            if (!n.valid() || set.contains(n)) continue;
            const auto it = std::find(remaining.begin(), remaining.end(), n);
            if (it == remaining.end()) continue;
            const auto idx = static_cast<std::size_t>(it - remaining.begin());
            if (!s.seen[idx]) {
                s.seen[idx] = 1;
                ++reached;
                s.stack.push_back(idx);
            }
        }
    }
    return reached == remaining.size();
}

// Vertex test of 3.3.2: after removing `set`, do the surface triangles around v form at most
// one cycle (connected through their edges at v)? Each surface triangle (v, p, q) is a link edge
// (p, q); we count the connected components of those link edges.
bool vertex_surface_connected(const TetMesh& mesh, VertexId v, const TetSet& set,
                              SetTestScratch& s) {
    auto& link_edges = s.link_edges;
    link_edges.clear();
    for (TetId t : mesh.incident_tets(v)) {
        if (!mesh.alive(t) || set.contains(t)) continue;
        const int iv = mesh.local_index(t, v);
        for (int f = 0; f < 4; ++f) {
            if (f == iv) continue;
            const TetId n = mesh.neighbor(t, f);
            if (n.valid() && !set.contains(n)) continue;
            const auto oc = other_corners(iv, f);
            link_edges.emplace_back(mesh.vertex(t, oc[0]), mesh.vertex(t, oc[1]));
        }
    }
    if (link_edges.size() <= 1) return true;  // no surface, or (impossible) a lone triangle
    // Union-find over the link vertices that appear.
    auto& verts = s.link_vertices;
    verts.clear();
    for (auto [p, q] : link_edges) {
        verts.push_back(p);
        verts.push_back(q);
    }
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    auto& parent = s.parent;
    parent.resize(verts.size());
    for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = i;
    auto find = [&](std::size_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    };
    auto index = [&](VertexId x) {
        return static_cast<std::size_t>(std::lower_bound(verts.begin(), verts.end(), x) -
                                        verts.begin());
    };
    std::size_t components = verts.size();
    for (auto [p, q] : link_edges) {
        const auto rp = find(index(p));
        const auto rq = find(index(q));
        if (rp != rq) {
            parent[rp] = rq;
            --components;
        }
    }
    return components <= 1;
}

SetTestResult run_set_test(const TetMesh& mesh, std::span<const TetId> tets, bool stop_early) {
    SetTestResult result;
    const TetSet set(tets);
    SetTestScratch& s = scratch();
    auto& edges = s.edges;
    auto& verts = s.vertices;
    edges.clear();
    verts.clear();
    for (TetId t : set) {
        CAUTERY_ASSERT(mesh.alive(t), "set test of a dead tet");
        const auto c = mesh.vertices(t);
        for (int i = 0; i < 4; ++i) {
            verts.push_back(c[i]);
            for (int j = i + 1; j < 4; ++j) edges.emplace_back(c[i], c[j]);
        }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());

    for (const Edge& e : edges) {
        if (!edge_stays_connected(mesh, e, set, s)) {
            result.removable = false;
            result.bad_edges.push_back(e);
            if (stop_early) return result;
        }
    }
    for (VertexId v : verts) {
        if (!vertex_surface_connected(mesh, v, set, s)) {
            result.removable = false;
            result.bad_vertices.push_back(v);
            if (stop_early) return result;
        }
    }
    return result;
}

}  // namespace

bool is_removable_set(const TetMesh& mesh, std::span<const TetId> set) {
    return run_set_test(mesh, set, true).removable;
}

SetTestResult test_removable_set(const TetMesh& mesh, std::span<const TetId> set) {
    return run_set_test(mesh, set, false);
}

}  // namespace cautery
