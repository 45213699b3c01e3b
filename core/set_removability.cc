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

// A tet of the set, its corners as indices into Scratch::vertices, and what lies across each of
// its faces (face i is opposite corner i): bit i of `rest` is set when it is an alive tet that
// stays (the face becomes surface), bit i of `surface` when it is nothing (the face is on the
// surface now and goes with the set); neither, another tet of the set (the face goes with it).
struct SetTet {
    TetId id;
    std::array<std::uint32_t, 4> vertex;
    std::uint8_t rest, surface;
};

// An edge of the set (ends as indices into Scratch::vertices) and what is known of its fan.
struct SetEdge {
    std::uint32_t a, b;
    TetId start;  //!< a tet of the set that has the edge
    //! Faces containing the edge, of tets of the set, by what lies across them.
    std::uint8_t rest_faces, surface_faces;
    bool open;           //!< on the surface: the fan is a chain with two surface faces
    bool lost;           //!< the fan is not as a manifold mesh has it (precondition broken)
    bool connected;      //!< the tets of the fan that stay form one piece
    bool far_end_found;  //!< false while the end not in the set is stage 3's to walk to
    //! The first two faces towards the rest, each as its tet and the corner opposite it (a walk
    //! out of the set through that face starts there).
    std::array<std::uint8_t, 2> rest_corner;
    std::array<TetId, 2> rest_tet;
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
    //! The value of key, or npos when it is absent.
    [[nodiscard]] std::uint32_t find(std::uint64_t key) const {
        for (std::size_t i = home(key);; i = (i + 1) & mask_) {
            const Slot& slot = slots_[i];
            if (slot.stamp != stamp_) return npos;
            if (slot.key == key) return slot.value;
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
    [[nodiscard]] bool direct() const { return direct_; }
    //! The index of the edge (lo, hi), or npos when the set has no such edge.
    [[nodiscard]] std::uint32_t find(std::uint32_t lo, std::uint32_t hi) const {
        if (!direct_) return map_.find(std::uint64_t{lo} << 32 | hi);
        const Entry& e = table_[static_cast<std::size_t>(lo) * kDirect + hi];
        return e.stamp == stamp_ ? e.value : npos;
    }

   private:
    static constexpr std::size_t kDirect = 64;
    struct Entry {
        std::uint32_t stamp = 0;
        std::uint32_t value = 0;
    };

   public:
    //! The index for one round of insertions, its table and stamp held apart from the stores
    //! into the edges (a byte store may alias anything, so members would be reloaded after each).
    class DirectView {
       public:
        explicit DirectView(EdgeIndex& index) : table_(index.table_.data()), stamp_(index.stamp_) {}
        std::uint32_t find_or_insert(std::uint32_t lo, std::uint32_t hi, std::uint32_t value) {
            Entry& e = table_[static_cast<std::size_t>(lo) * kDirect + hi];
            if (e.stamp != stamp_) e = {stamp_, value};
            return e.value;
        }

       private:
        Entry* table_;
        std::uint32_t stamp_;
    };
    class MapView {
       public:
        explicit MapView(EdgeIndex& index) : map_(index.map_) {}
        std::uint32_t find_or_insert(std::uint32_t lo, std::uint32_t hi, std::uint32_t value) {
            return map_.find_or_insert(std::uint64_t{lo} << 32 | hi, value);
        }

       private:
        StampedMap& map_;
    };

   private:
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
    std::vector<SetEdge> edges;  // the first num_edges are the set's (the rest is room)
    std::size_t num_edges = 0;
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
    std::vector<std::uint32_t> tets_at;  // per vertex, the tets of the set at it
    std::vector<char> lone_on_surface;   // with one: whether it has a surface face at the vertex
    std::vector<Stub> stubs;
};

// Out of line, so that the stages take the buffers as an ordinary pointer: inlined, the
// thread-local's address was propagated into them as a constant and re-derived at every access.
[[gnu::noinline]] Scratch& scratch() {
    thread_local Scratch s;
    return s;
}

bool in_set(const Scratch& s, TetId t) { return s.members.marked(t); }

// Walks the fan of (a, b) out of the set through the edge's k-th face towards the rest, across
// the tets that stay, up to the surface (the end: its last tet and third vertex) or a tet of the
// set (`back_in_set`).
struct RestSide {
    WalkEnd end;
    bool back_in_set;
};
[[gnu::always_inline]] inline RestSide walk_rest(const TetMesh& mesh, const SetEdge& e, int k,
                                                 const Scratch& s) {
    const VertexId a = s.vertices[e.a], b = s.vertices[e.b];
    const TetId from = e.rest_tet[k];
    bool back = false;
    const WalkEnd end = walk_fan(mesh, from, a, b, mesh.vertex(from, e.rest_corner[k]),
                                 mesh.incident_tets(a).size(), [&](TetId t) {
                                     back = in_set(s, t);
                                     return !back;
                                 });
    return {end, back || end.closed};
}

// The whole fan of an edge of the set from its start, both ways: whether it is a chain, and its
// two ends (for stage 3).
void walk_whole_fan(const TetMesh& mesh, SetEdge& e, const Scratch& s) {
    const VertexId a = s.vertices[e.a], b = s.vertices[e.b];
    VertexId other[2];
    int k = 0;
    for (int i = 0; i < 4; ++i) {
        const VertexId x = mesh.vertex(e.start, i);
        if (x != a && x != b) other[k++] = x;
    }
    const std::size_t guard = mesh.incident_tets(a).size();
    const WalkEnd one = walk_fan(mesh, e.start, a, b, other[0], guard, [](TetId) {});
    e.lost = one.lost;
    if (!one.closed && !one.lost) {
        const WalkEnd two = walk_fan(mesh, e.start, a, b, other[1], guard, [](TetId) {});
        e.lost = two.lost || two.closed;
        e.open = true;
        e.end_tet = {one.tet, two.tet};
        e.end_vertex = {one.third, two.third};
        e.end_in_set = {in_set(s, one.tet), in_set(s, two.tet)};
    }
}

// The far end of an edge whose chain has the set as a run at one end (found in stage 3).
void find_far_end(const TetMesh& mesh, SetEdge& e, const Scratch& s) {
    const RestSide side = walk_rest(mesh, e, 0, s);
    e.lost = side.end.lost || side.back_in_set;
    e.end_tet[1] = side.end.tet;
    e.end_vertex[1] = side.end.third;
    e.far_end_found = true;
}

// Stage 2 of 3.3.2 for one edge, from the faces of the set's tets that contain it when they
// tell enough, else by walking its fan. On a manifold mesh the fan is a cycle (the edge is
// inside) or a chain that ends in the edge's two surface faces; the tets of the set in it form
// runs, each bounded by faces towards tets that stay (`rest`) or by surface faces. With s of
// the surface faces in the set and r faces towards the rest, the tets that stay form r/2 runs
// around a cycle and (r - s)/2 + 1 along a chain (none when the set has it all). So only a fan
// with r = 2, s = 0 and both ends on the surface needs a walk for its verdict (cycle or chain?),
// from a face towards the rest across what stays: back into the set around a cycle, to the
// surface along a chain. With `ends`, the walks also find what stage 3 needs of a fan that
// fails (its two ends); a chain with the set at one end (s = 1, r = 1) passes, and stage 3
// finds its far end.
void judge_edge(const TetMesh& mesh, SetEdge& e, const Scratch& s, bool ends) {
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
    if (e.surface_faces == 1 && e.rest_faces == 1) {  // a chain, one end in the set
        e.open = true;
        e.end_in_set = {true, false};
        e.far_end_found = false;
        e.connected = true;
        return;
    }
    if (e.surface_faces == 0 && e.rest_faces == 2) {  // one run of the set: a cycle or a chain?
        const RestSide one = walk_rest(mesh, e, 0, s);
        e.lost = one.end.lost;
        e.connected = !e.lost && one.back_in_set;
        if (e.connected || e.lost || !ends) return;
        const RestSide two = walk_rest(mesh, e, 1, s);  // a chain: its other end
        e.lost = two.end.lost || two.back_in_set;
        e.open = true;
        e.end_tet = {one.end.tet, two.end.tet};
        e.end_vertex = {one.end.third, two.end.third};
        e.end_in_set = {false, false};
        return;
    }
    e.connected = false;  // several runs of the set: what stays falls apart
    if (ends) walk_whole_fan(mesh, e, s);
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
    if (!s.vertex_index.marked(x)) return npos;
    const std::uint32_t p = s.vertex_index.value(x);
    return s.edge_index.find(std::min(vi, p), std::max(vi, p)) != npos ? p : npos;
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
            SetEdge& e = s.edges[s.vertex_edges[k]];
            if (!e.far_end_found) find_far_end(mesh, e, s);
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

// Stage 1 for one edge of a tet t of the set, its corners I and J: the edge, new or met before
// (`count` edges so far), and the faces of t containing it (those opposite its other two corners
// F and G). Unrolled by the edge (constant corners) and by the index's kind.
template <int I, int J, int F, int G, class Index>
inline void add_tet_edge(SetEdge* edges, std::uint32_t& count, Index& index, const SetTet& t) {
    const std::uint32_t lo = std::min(t.vertex[I], t.vertex[J]);
    const std::uint32_t hi = std::max(t.vertex[I], t.vertex[J]);
    const std::uint32_t id = index.find_or_insert(lo, hi, count);
    SetEdge& e = edges[id];
    // A new edge is filled in place: one built aside and copied in had the copy wait on its own
    // stores (a third of collect()'s samples, perf).
    if (id == count) {
        ++count;
        e.a = lo;
        e.b = hi;
        e.start = t.id;
        e.rest_faces = e.surface_faces = 0;
        e.open = e.lost = e.connected = false;
        e.far_end_found = true;
    }
    e.surface_faces += static_cast<std::uint8_t>((t.surface >> F & 1) + (t.surface >> G & 1));
    if ((t.rest & (1u << F | 1u << G)) == 0) return;
    for (const int c : {F, G}) {
        if ((t.rest >> c & 1) == 0) continue;
        if (e.rest_faces < 2) {
            e.rest_tet[e.rest_faces] = t.id;
            e.rest_corner[e.rest_faces] = static_cast<std::uint8_t>(c);
        }
        ++e.rest_faces;
    }
}

template <class Index>
void collect_edges(Scratch& s) {
    Index index(s.edge_index);
    SetEdge* const edges = s.edges.data();
    std::uint32_t count = 0;
    const SetTet* const tets = s.tets.data();
    const std::size_t n = s.tets.size();
    for (std::size_t k = 0; k < n; ++k) {
        const SetTet t = tets[k];
        add_tet_edge<0, 1, 2, 3>(edges, count, index, t);
        add_tet_edge<0, 2, 1, 3>(edges, count, index, t);
        add_tet_edge<0, 3, 1, 2>(edges, count, index, t);
        add_tet_edge<1, 2, 0, 3>(edges, count, index, t);
        add_tet_edge<1, 3, 0, 2>(edges, count, index, t);
        add_tet_edge<2, 3, 0, 1>(edges, count, index, t);
    }
    s.num_edges = count;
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
        std::uint8_t rest = 0, surface = 0;
        for (int i = 0; i < 4; ++i) {
            const VertexId v = mesh.vertex(t.id, i);
            if (!s.vertex_index.marked(v)) {
                s.vertex_index.mark(v, static_cast<std::uint32_t>(s.vertices.size()));
                s.vertices.push_back(v);
            }
            t.vertex[i] = s.vertex_index.value(v);
            const TetId n = mesh.neighbor(t.id, i);
            if (!n.valid())
                surface |= static_cast<std::uint8_t>(1u << i);
            else if (!in_set(s, n))
                rest |= static_cast<std::uint8_t>(1u << i);
        }
        t.rest = rest;
        t.surface = surface;
    }
    s.num_edges = 0;
    if (s.edges.size() < 6 * s.set.size()) s.edges.resize(6 * s.set.size());
    s.edge_index.reset(s.vertices.size(), 6 * s.set.size());
    if (s.edge_index.direct())
        collect_edges<EdgeIndex::DirectView>(s);
    else
        collect_edges<EdgeIndex::MapView>(s);
}

// Stage 1 for the vertex test, built only once every edge has passed (most candidates the
// solver offers fail at an edge): each vertex's edges, and the faces at it between the set and
// the rest.
void collect_links(Scratch& s) {
    const auto nv = static_cast<std::uint32_t>(s.vertices.size());
    s.edge_begin.assign(nv + 1, 0);
    const std::span<const SetEdge> edges(s.edges.data(), s.num_edges);
    for (const SetEdge& e : edges) {
        ++s.edge_begin[e.a + 1];
        ++s.edge_begin[e.b + 1];
    }
    for (std::uint32_t i = 0; i < nv; ++i) s.edge_begin[i + 1] += s.edge_begin[i];
    s.vertex_edges.resize(s.edge_begin[nv]);
    s.fill.assign(nv, 0);
    for (std::uint32_t id = 0; id < edges.size(); ++id) {
        const SetEdge& e = edges[id];
        s.vertex_edges[s.edge_begin[e.a] + s.fill[e.a]++] = id;
        s.vertex_edges[s.edge_begin[e.b] + s.fill[e.b]++] = id;
    }
    s.rim_begin.assign(nv + 1, 0);
    for (const SetTet& t : s.tets)
        for (int f = 0; f < 4; ++f)
            if (t.rest >> f & 1)
                for (int i = 0; i < 4; ++i)
                    if (i != f) ++s.rim_begin[t.vertex[i] + 1];
    for (std::uint32_t i = 0; i < nv; ++i) s.rim_begin[i + 1] += s.rim_begin[i];
    s.rims.resize(s.rim_begin[nv]);
    s.fill.assign(nv, 0);
    for (const SetTet& t : s.tets)
        for (int f = 0; f < 4; ++f) {
            if ((t.rest >> f & 1) == 0) continue;
            const auto& c = kFaceVertices[f];  // the face's corners, in t
            for (int i = 0; i < 3; ++i) {
                const std::uint32_t v = t.vertex[c[i]];
                s.rims[s.rim_begin[v] + s.fill[v]++] = {t.vertex[c[(i + 1) % 3]],
                                                        t.vertex[c[(i + 2) % 3]]};
            }
        }
    s.parent.resize(nv);
    s.on_surface.resize(nv);
    // The tets of the set at each vertex, and for a vertex with one, whether that tet has a
    // surface face at it.
    s.tets_at.assign(nv, 0);
    s.lone_on_surface.resize(nv);
    for (const SetTet& t : s.tets)
        for (int i = 0; i < 4; ++i) {
            const std::uint32_t v = t.vertex[i];
            ++s.tets_at[v];
            s.lone_on_surface[v] = (t.surface & ~(1u << i)) != 0 ? 1 : 0;
        }
}

// Stage 3 at a vertex v with one tet T of the set, once every edge of the set has passed stage
// 2: T's triangle leaves v's link in one piece with one boundary cycle unless v is on the surface
// and T has no surface face at v. (T's faces at v are towards the rest or on the surface, none
// towards the set. An inner v: its link, a sphere, less one triangle. A surface v: its link is a
// disk; a triangle with an edge on the disk's boundary is cut off along a path of it, one whose
// corner alone is on it would pinch the link there, which the edge from v to that corner, a chain
// with two faces towards the rest, failed in stage 2; one inside the disk opens a second cycle.)
// The same verdict as vertex_keeps_one_cycle(), for none of its work.
bool lone_tet_keeps_one_cycle(const TetMesh& mesh, std::uint32_t vi, const Scratch& s) {
    return !mesh.is_surface_vertex(s.vertices[vi]) || s.lone_on_surface[vi];
}

// The test; with `detail`, every failing edge and vertex is listed there, without, it stops at
// the first (and allocates nothing).
bool run_set_test(const TetMesh& mesh, std::span<const TetId> tets, SetTestResult* detail,
                  SetTestFailure* failure = nullptr) {
    bool removable = true;
    Scratch& s = scratch();
    s.set.assign(tets.begin(), tets.end());
    if (!std::is_sorted(s.set.begin(), s.set.end())) std::sort(s.set.begin(), s.set.end());
    s.set.erase(std::unique(s.set.begin(), s.set.end()), s.set.end());
    collect(mesh, s);

    // Stage 2: every edge's fan.
    for (SetEdge& e : std::span(s.edges.data(), s.num_edges)) {
        judge_edge(mesh, e, s, detail != nullptr);
        if (!e.connected) {
            removable = false;
            if (failure != nullptr && !e.lost)
                failure->edge = Edge(s.vertices[e.a], s.vertices[e.b]);
            if (!detail) return false;
            detail->bad_edges.emplace_back(s.vertices[e.a], s.vertices[e.b]);
        }
    }
    // Stage 3: every vertex's new surface.
    collect_links(s);
    for (std::uint32_t vi = 0; vi < s.vertices.size(); ++vi) {
        const bool one_cycle = !detail && s.tets_at[vi] == 1 ? lone_tet_keeps_one_cycle(mesh, vi, s)
                                                             : vertex_keeps_one_cycle(mesh, vi, s);
        if (!one_cycle) {
            removable = false;
            if (failure != nullptr) failure->vertex = s.vertices[vi];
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

bool is_removable_set(const TetMesh& mesh, std::span<const TetId> set, SetTestFailure& failure) {
    failure = {};
    return run_set_test(mesh, set, nullptr, &failure);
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
