#include "core/set_removability.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

#include "core/fan_walk.h"
#include "core/id_marks.h"

namespace cautery {

namespace {

constexpr std::uint32_t npos = static_cast<std::uint32_t>(-1);

// The six edges of a tet, in the order (0 1) (0 2) (0 3) (1 2) (1 3) (2 3), each as its two
// corners and its other two corners (the faces opposite those contain the edge).
constexpr std::array<std::array<int, 4>, 6> kEdgeCorners = {
    {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}, {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}}};

// What lies across a face of a tet of the set.
enum class Across : std::uint8_t {
    set,      //!< another tet of the set: the face goes with the set
    rest,     //!< an alive tet that stays: the face becomes surface
    surface,  //!< nothing alive: the face is on the surface now and goes with the set
};

// A tet of the set, its corners as indices into Scratch::vertices, and what lies across each of
// its faces (face i is opposite corner i).
struct SetTet {
    TetId id;
    std::array<std::uint32_t, 4> vertex;
    std::array<Across, 4> across;
};

// An edge of the set (ends as indices into Scratch::vertices) and what is known of its fan.
struct SetEdge {
    std::uint32_t a, b;
    TetId start;  //!< a tet of the set that has the edge
    //! Faces containing the edge, of tets of the set, by what lies across them.
    std::uint8_t rest_faces = 0, surface_faces = 0;
    bool open = false;       //!< on the surface: the fan is a chain with two surface faces
    bool lost = false;       //!< the fan is not as a manifold mesh has it (precondition broken)
    bool connected = false;  //!< the tets of the fan that stay form one piece
    //! When open: the two surface faces containing the edge, each as its tet, whether that tet
    //! is in the set (then the face goes with it), and the face's third vertex (known when the
    //! tet stays).
    std::array<TetId, 2> end_tet{};
    std::array<bool, 2> end_in_set{};
    std::array<VertexId, 2> end_vertex{};
};

// A surface edge (p, next) of a vertex's link that stays, from a link vertex of the set (index
// p into Scratch::vertices) to one that is not; `owner` has the surface face.
struct Stub {
    std::uint32_t p;
    VertexId next;
    TetId owner;
    bool paired;
};

// An open-addressing map from a 64-bit key to a 32-bit index, for the few hundred keys of one
// set test. reset() empties it in constant time (a new stamp; a slot of another stamp is free),
// so a test pays for what it inserts and looks up, not for the table.
class StampedMap {
   public:
    //! Empties the map, with room for n keys at a load of at most one half.
    void reset(std::size_t n) {
        std::size_t capacity = 16;
        while (capacity < 2 * n) capacity *= 2;
        if (capacity > slots_.size()) {
            slots_.assign(capacity, Slot{});
            stamp_ = 0;
        }
        mask_ = capacity - 1;
        if (++stamp_ == 0) {  // the stamp came round: forget every slot once
            for (Slot& slot : slots_) slot.stamp = 0;
            stamp_ = 1;
        }
    }
    //! The value of key, after inserting it with `value` when it was absent.
    std::uint32_t find_or_insert(std::uint64_t key, std::uint32_t value) {
        for (std::size_t i = home(key);; i = (i + 1) & mask_) {
            Slot& slot = slots_[i];
            if (slot.stamp != stamp_) {
                slot = {key, value, stamp_};
                return value;
            }
            if (slot.key == key) return slot.value;
        }
    }
    [[nodiscard]] bool contains(std::uint64_t key) const {
        for (std::size_t i = home(key);; i = (i + 1) & mask_) {
            const Slot& slot = slots_[i];
            if (slot.stamp != stamp_) return false;
            if (slot.key == key) return true;
        }
    }

   private:
    struct Slot {
        std::uint64_t key = 0;
        std::uint32_t value = 0;
        std::uint32_t stamp = 0;
    };
    [[nodiscard]] std::size_t home(std::uint64_t key) const {
        return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> 32) & mask_;
    }
    std::vector<Slot> slots_;
    std::size_t mask_ = 0;
    std::uint32_t stamp_ = 0;
};

// The set's edges by their ends (indices into Scratch::vertices, lo < hi) to their index in
// Scratch::edges: a lo x hi table of stamped entries while the set has at most kDirect vertices
// (the sets the solver offers; one load per lookup), a StampedMap beyond.
class EdgeIndex {
   public:
    void reset(std::size_t vertices, std::size_t edges) {
        direct_ = vertices <= kDirect;
        if (!direct_) {
            map_.reset(edges);
            return;
        }
        if (table_.empty()) table_.resize(kDirect * kDirect);
        if (++stamp_ == 0) {  // the stamp came round: forget every entry once
            for (Entry& e : table_) e.stamp = 0;
            stamp_ = 1;
        }
    }
    std::uint32_t find_or_insert(std::uint32_t lo, std::uint32_t hi, std::uint32_t value) {
        if (!direct_) return map_.find_or_insert(std::uint64_t{lo} << 32 | hi, value);
        Entry& e = table_[static_cast<std::size_t>(lo) * kDirect + hi];
        if (e.stamp != stamp_) e = {stamp_, value};
        return e.value;
    }

   private:
    static constexpr std::size_t kDirect = 64;
    struct Entry {
        std::uint32_t stamp = 0;
        std::uint32_t value = 0;
    };
    std::vector<Entry> table_;
    std::uint32_t stamp_ = 0;
    bool direct_ = false;
    StampedMap map_;
};

// Buffers reused from one call to the next (one set per thread): a test allocates nothing once
// they have grown.
struct Scratch {
    std::vector<TetId> set;  // sorted, distinct
    IdMarks<TetId> members;  // the set's tets
    std::vector<SetTet> tets;
    std::vector<VertexId> vertices;  // the set's vertices, in the order first met
    IdMarks<VertexId> vertex_index;  // marked with the index into vertices
    EdgeIndex edge_index;
    std::vector<SetEdge> edges;
    // Per vertex (CSR): its edges, and the faces at it between the set and the rest (as their
    // other two vertices: the edges of its link that become surface).
    std::vector<std::uint32_t> edge_begin, vertex_edges;
    std::vector<std::uint32_t> rim_begin;
    std::vector<std::array<std::uint32_t, 2>> rims;
    std::vector<std::uint32_t> fill;  // CSR fill positions
    // The vertex test: a union-find over the vertices (one link at a time), which link vertices
    // lie on the link's surface edges after the removal, and the stubs of the surface cycle.
    std::vector<std::uint32_t> parent;
    std::vector<char> on_surface;
    std::vector<Stub> stubs;
};

Scratch& scratch() {
    thread_local Scratch s;
    return s;
}

bool in_set(const Scratch& s, TetId t) { return s.members.marked(t); }

// Stage 2 of 3.3.2 for one edge, from the faces of the set's tets that contain it when they
// tell enough, else by walking its fan. On a manifold mesh the fan is a cycle (the edge is
// inside) or a chain that ends in the edge's two surface faces; the tets of the set in it form
// runs, each bounded by faces towards tets that stay (`rest`) or by surface faces. With s of
// the surface faces in the set and r faces towards the rest, the tets that stay form r/2 runs
// around a cycle and (r - s)/2 + 1 along a chain (none when the set has it all).
void judge_edge(const TetMesh& mesh, SetEdge& e, const Scratch& s) {
    const VertexId a = s.vertices[e.a], b = s.vertices[e.b];
    if (e.surface_faces > 2 || (e.surface_faces == 1 && e.rest_faces == 0)) {
        e.lost = true;  // more than two surface faces, or a run of the set with one end
        return;
    }
    if (e.surface_faces == 2) {  // a chain, both ends in the set
        e.open = true;
        e.end_in_set = {true, true};
        e.connected = e.rest_faces <= 2;
        return;
    }
    if (e.rest_faces == 0 ||
        (e.surface_faces == 0 && (!mesh.is_surface_vertex(a) || !mesh.is_surface_vertex(b)))) {
        e.connected = e.rest_faces <= 2;  // a cycle: wholly in the set, or inside the mesh
        return;
    }
    // Walk: one way from the start, then, unless it came round, the other way, counting the
    // runs of tets that stay (the start, in the set, separates the two ways and closes a cycle).
    VertexId other[2];
    int k = 0;
    for (int i = 0; i < 4; ++i) {
        const VertexId x = mesh.vertex(e.start, i);
        if (x != a && x != b) other[k++] = x;
    }
    std::size_t staying = 0, runs = 0;
    bool previous_stays = false;
    auto met = [&](TetId t) {
        const bool stays = !in_set(s, t);
        staying += stays ? 1 : 0;
        runs += stays && !previous_stays ? 1 : 0;
        previous_stays = stays;
    };
    const std::size_t guard = mesh.incident_tets(a).size();
    const WalkEnd one = walk_fan(mesh, e.start, a, b, other[0], guard, met);
    e.lost = one.lost;
    if (!one.closed && !one.lost) {
        previous_stays = false;
        const WalkEnd two = walk_fan(mesh, e.start, a, b, other[1], guard, met);
        e.lost = two.lost || two.closed;
        e.open = true;
        e.end_tet = {one.tet, two.tet};
        e.end_vertex = {one.third, two.third};
        e.end_in_set = {in_set(s, one.tet), in_set(s, two.tet)};
    }
    e.connected = !e.lost && (staying <= 1 || runs == 1);
}

std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
}

void unite(std::vector<std::uint32_t>& parent, std::uint32_t x, std::uint32_t y) {
    parent[find_root(parent, x)] = find_root(parent, y);
}

// The index (into Scratch::vertices) of x if it is a link vertex of the set at vertex vi (an end
// of one of the set's edges at vi), else npos.
std::uint32_t link_vertex(const Scratch& s, std::uint32_t vi, VertexId x) {
    for (std::uint32_t k = s.edge_begin[vi]; k < s.edge_begin[vi + 1]; ++k) {
        const SetEdge& e = s.edges[s.vertex_edges[k]];
        const std::uint32_t p = e.a == vi ? e.b : e.a;
        if (s.vertices[p] == x) return p;
    }
    return npos;
}

// From a stub of v's surface cycle, follows the cycle (the surface faces at v) past the link
// vertices the set does not touch, up to the next one it does touch; returns that one's index,
// or npos if the walk does not end as on a manifold mesh. `last` gets the vertex before it.
std::uint32_t follow_surface(const TetMesh& mesh, std::uint32_t vi, const Stub& stub,
                             const Scratch& s, VertexId& last) {
    const VertexId v = s.vertices[vi];
    VertexId from = s.vertices[stub.p];
    VertexId at = stub.next;
    TetId cur = stub.owner;
    const std::size_t guard = mesh.incident_tets(v).size();
    for (std::uint32_t step = 0; step <= mesh.vertex_surface_face_count(v); ++step) {
        // cur has the surface face (v, from, at); the fan of (v, at) ends in the next one.
        const WalkEnd end = walk_fan(mesh, cur, v, at, from, guard, [](TetId) {});
        if (end.lost || end.closed) return npos;
        const std::uint32_t j = link_vertex(s, vi, end.third);
        if (j != npos) {
            last = at;
            return j;
        }
        from = at;
        at = end.third;
        cur = end.tet;
    }
    return npos;
}

// Stage 3 of 3.3.2 for the set's vertex vi: after the removal, the surface triangles at v (as
// edges of v's link) form at most one connected piece. They are the faces between the set and
// the rest, plus the surface faces already at v that the set does not take. The latter form one
// cycle around v's link disk (the mesh is manifold); it is looked at only where it meets a link
// vertex of the set, through the fans of the set's edges at v, which end in its faces.
bool vertex_keeps_one_cycle(const TetMesh& mesh, std::uint32_t vi, Scratch& s) {
    const VertexId v = s.vertices[vi];
    for (std::uint32_t k = s.edge_begin[vi]; k < s.edge_begin[vi + 1]; ++k) {
        const SetEdge& e = s.edges[s.vertex_edges[k]];
        const std::uint32_t p = e.a == vi ? e.b : e.a;
        s.parent[p] = p;
        s.on_surface[p] = 0;
    }
    auto add_edge = [&](std::uint32_t p, std::uint32_t q) {
        unite(s.parent, p, q);
        s.on_surface[p] = s.on_surface[q] = 1;
    };

    // Faces between the set and the rest become surface.
    for (std::uint32_t k = s.rim_begin[vi]; k < s.rim_begin[vi + 1]; ++k)
        add_edge(s.rims[k][0], s.rims[k][1]);

    // The surface faces already at v that stay, where the set's link vertices lie on them.
    std::size_t components = 0;
    if (mesh.is_surface_vertex(v)) {
        bool touches = false;
        s.stubs.clear();
        for (std::uint32_t k = s.edge_begin[vi]; k < s.edge_begin[vi + 1]; ++k) {
            const SetEdge& e = s.edges[s.vertex_edges[k]];
            if (e.lost) return false;
            if (!e.open) continue;
            touches = true;
            const std::uint32_t p = e.a == vi ? e.b : e.a;
            for (int end = 0; end < 2; ++end) {
                if (e.end_in_set[end]) continue;  // that surface face goes with the set
                s.on_surface[p] = 1;
                const std::uint32_t q = link_vertex(s, vi, e.end_vertex[end]);
                if (q != npos)
                    add_edge(p, q);
                else
                    s.stubs.push_back({p, e.end_vertex[end], e.end_tet[end], false});
            }
        }
        if (!touches) components = 1;  // the whole surface cycle at v stays, apart from the rest
        if (s.stubs.size() == 2) {
            unite(s.parent, s.stubs[0].p, s.stubs[1].p);  // the two ends of one stretch
        } else if (s.stubs.size() > 2) {
            for (Stub& stub : s.stubs) {
                if (stub.paired) continue;
                VertexId last;
                const std::uint32_t q = follow_surface(mesh, vi, stub, s, last);
                if (q == npos) return false;
                unite(s.parent, stub.p, q);
                stub.paired = true;
                for (Stub& other : s.stubs)
                    if (!other.paired && other.p == q && other.next == last) {
                        other.paired = true;
                        break;
                    }
            }
        }
    }
    for (std::uint32_t k = s.edge_begin[vi]; k < s.edge_begin[vi + 1]; ++k) {
        const SetEdge& e = s.edges[s.vertex_edges[k]];
        const std::uint32_t p = e.a == vi ? e.b : e.a;
        if (s.on_surface[p] && find_root(s.parent, p) == p) ++components;
    }
    return components <= 1;
}

// Stage 1 of 3.3.2: the vertices and edges of the set, and what lies across each face of its
// tets (which the edges' counts of faces towards the rest and towards the surface come from);
// what the vertex test needs beyond that is collect_links()'s.
void collect(const TetMesh& mesh, Scratch& s) {
    s.members.clear(mesh.num_tets());
    for (const TetId t : s.set) s.members.mark(t);
    s.vertices.clear();
    s.vertex_index.clear(mesh.num_vertices());
    s.tets.resize(s.set.size());
    for (std::size_t k = 0; k < s.set.size(); ++k) {
        SetTet& t = s.tets[k];
        t.id = s.set[k];
        CAUTERY_ASSERT(mesh.alive(t.id), "set test of a dead tet");
        for (int i = 0; i < 4; ++i) {
            const VertexId v = mesh.vertex(t.id, i);
            if (!s.vertex_index.marked(v)) {
                s.vertex_index.mark(v, static_cast<std::uint32_t>(s.vertices.size()));
                s.vertices.push_back(v);
            }
            t.vertex[i] = s.vertex_index.value(v);
            const TetId n = mesh.neighbor(t.id, i);
            t.across[i] = !n.valid() ? Across::surface : in_set(s, n) ? Across::set : Across::rest;
        }
    }
    s.edges.clear();
    s.edge_index.reset(s.vertices.size(), 6 * s.set.size());
    for (const SetTet& t : s.tets)
        for (const auto& [i, j, f, g] : kEdgeCorners) {
            const std::uint32_t lo = std::min(t.vertex[i], t.vertex[j]);
            const std::uint32_t hi = std::max(t.vertex[i], t.vertex[j]);
            const auto next = static_cast<std::uint32_t>(s.edges.size());
            const std::uint32_t id = s.edge_index.find_or_insert(lo, hi, next);
            // A new edge is filled in place: one built aside and copied in had the copy wait on
            // its own stores (a third of collect()'s samples, perf).
            if (id == next) {
                SetEdge& fresh = s.edges.emplace_back();
                fresh.a = lo;
                fresh.b = hi;
                fresh.start = t.id;
            }
            // The faces of t containing the edge are those opposite its other two corners.
            SetEdge& e = s.edges[id];
            e.rest_faces +=
                (t.across[f] == Across::rest ? 1 : 0) + (t.across[g] == Across::rest ? 1 : 0);
            e.surface_faces +=
                (t.across[f] == Across::surface ? 1 : 0) + (t.across[g] == Across::surface ? 1 : 0);
        }
}

// Stage 1 for the vertex test, built only once every edge has passed (most candidates the
// solver offers fail at an edge): each vertex's edges, and the faces at it between the set and
// the rest.
void collect_links(Scratch& s) {
    const auto nv = static_cast<std::uint32_t>(s.vertices.size());
    s.edge_begin.assign(nv + 1, 0);
    for (const SetEdge& e : s.edges) {
        ++s.edge_begin[e.a + 1];
        ++s.edge_begin[e.b + 1];
    }
    for (std::uint32_t i = 0; i < nv; ++i) s.edge_begin[i + 1] += s.edge_begin[i];
    s.vertex_edges.resize(s.edge_begin[nv]);
    s.fill.assign(nv, 0);
    for (std::uint32_t id = 0; id < s.edges.size(); ++id) {
        const SetEdge& e = s.edges[id];
        s.vertex_edges[s.edge_begin[e.a] + s.fill[e.a]++] = id;
        s.vertex_edges[s.edge_begin[e.b] + s.fill[e.b]++] = id;
    }
    s.rim_begin.assign(nv + 1, 0);
    for (const SetTet& t : s.tets)
        for (int f = 0; f < 4; ++f)
            if (t.across[f] == Across::rest)
                for (int i = 0; i < 4; ++i)
                    if (i != f) ++s.rim_begin[t.vertex[i] + 1];
    for (std::uint32_t i = 0; i < nv; ++i) s.rim_begin[i + 1] += s.rim_begin[i];
    s.rims.resize(s.rim_begin[nv]);
    s.fill.assign(nv, 0);
    for (const SetTet& t : s.tets)
        for (int f = 0; f < 4; ++f) {
            if (t.across[f] != Across::rest) continue;
            const auto& c = kFaceVertices[f];  // the face's corners, in t
            for (int i = 0; i < 3; ++i) {
                const std::uint32_t v = t.vertex[c[i]];
                s.rims[s.rim_begin[v] + s.fill[v]++] = {t.vertex[c[(i + 1) % 3]],
                                                        t.vertex[c[(i + 2) % 3]]};
            }
        }
    s.parent.resize(nv);
    s.on_surface.resize(nv);
}

// The test; with `detail`, every failing edge and vertex is listed there, without, it stops at
// the first (and allocates nothing).
bool run_set_test(const TetMesh& mesh, std::span<const TetId> tets, SetTestResult* detail) {
    bool removable = true;
    Scratch& s = scratch();
    s.set.assign(tets.begin(), tets.end());
    if (!std::is_sorted(s.set.begin(), s.set.end())) std::sort(s.set.begin(), s.set.end());
    s.set.erase(std::unique(s.set.begin(), s.set.end()), s.set.end());
    collect(mesh, s);

    // Stage 2: every edge's fan, in two passes. A chain with one of its two surface faces in the
    // set and one face towards the rest (the set a run at one end of it) keeps the rest in one
    // run: its walk finds only what stage 3 needs (the chain's other end), so such edges are
    // walked after all others passed. Most sets the solver offers fail at an edge, and 18% of
    // the walks of removal_fast's corpus were of such edges in sets that did (fuzz/README.md,
    // "Throughput of removal_fast"). Each edge is judged alone, so the order changes no verdict.
    const auto only_ends_to_find = [](const SetEdge& e) {
        return e.surface_faces == 1 && e.rest_faces == 1;
    };
    for (const bool second : {false, true}) {
        for (SetEdge& e : s.edges) {
            if (only_ends_to_find(e) != second) continue;
            judge_edge(mesh, e, s);
            if (!e.connected) {
                removable = false;
                if (!detail) return false;
                detail->bad_edges.emplace_back(s.vertices[e.a], s.vertices[e.b]);
            }
        }
    }
    // Stage 3: every vertex's new surface.
    collect_links(s);
    for (std::uint32_t vi = 0; vi < s.vertices.size(); ++vi) {
        if (!vertex_keeps_one_cycle(mesh, vi, s)) {
            removable = false;
            if (!detail) return false;
            detail->bad_vertices.push_back(s.vertices[vi]);
        }
    }
    if (detail) {
        detail->removable = removable;
        std::sort(detail->bad_edges.begin(), detail->bad_edges.end());
        std::sort(detail->bad_vertices.begin(), detail->bad_vertices.end());
    }
    return removable;
}

}  // namespace

bool is_removable_set(const TetMesh& mesh, std::span<const TetId> set) {
    return run_set_test(mesh, set, nullptr);
}

SetTestResult test_removable_set(const TetMesh& mesh, std::span<const TetId> set) {
    SetTestResult result;
    run_set_test(mesh, set, &result);
    return result;
}

void test_removable_set(const TetMesh& mesh, std::span<const TetId> set, SetTestResult& out) {
    out.removable = true;
    out.bad_vertices.clear();
    out.bad_edges.clear();
    run_set_test(mesh, set, &out);
}

}  // namespace cautery
