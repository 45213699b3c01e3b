#include "core/vertex_singularity.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/locality.h"
#include "core/star_split.h"
#include "core/work_units.h"

namespace cautery {

namespace {

// The tets a search has met: an open-addressing set keyed by tet id, in a table on the stack
// big enough for a vertex star of a few dozen tets, on the heap beyond (no allocation per solve
// on a sane mesh, and a constant-time test where a list took a scan of everything met).
class MetTets {
   public:
    //! Adds t; false when it was met already.
    bool add(TetId t) {
        if (2 * (count_ + 1) > capacity_) grow();
        return place(t);
    }

   private:
    static constexpr std::size_t kInline = 128;  // slots; a power of two
    TetId* slots() { return heap_.empty() ? inline_.data() : heap_.data(); }
    bool place(TetId t) {
        TetId* s = slots();
        const std::size_t mask = capacity_ - 1;
        const std::uint64_t hash = std::uint64_t{t.value()} * 0x9E3779B97F4A7C15ULL;
        for (std::size_t i = static_cast<std::size_t>(hash >> 32) & mask;; i = (i + 1) & mask) {
            if (!s[i].valid()) {
                s[i] = t;
                ++count_;
                return true;
            }
            if (s[i] == t) return false;
        }
    }
    void grow() {
        std::vector<TetId> old(slots(), slots() + capacity_);
        heap_.assign(2 * capacity_, kNoTet);
        capacity_ *= 2;
        count_ = 0;
        for (TetId t : old)
            if (t.valid()) place(t);
    }
    std::array<TetId, kInline> inline_;  // every slot starts as kNoTet (free)
    std::vector<TetId> heap_;
    std::size_t capacity_ = kInline;
    std::size_t count_ = 0;
};

// Does t have a surface face containing v (its triangle in v's link touches the link's
// boundary along an edge)?
bool touches_surface_at(const TetMesh& mesh, TetId t, VertexId v) {
    const int iv = mesh.local_index(t, v);
    for (int f = 0; f < 4; ++f)
        if (f != iv && mesh.is_surface_face(t, f)) return true;
    return false;
}

// The search's own walk, charged to the sink (core/work_units.h: walk_work()) before it is
// done, so that a capped solve's counted work bounds its real work: the units of every tet
// walked so far, a unit begun counting whole. False once the sink refuses (its cap is reached).
class WalkMeter {
   public:
    explicit WalkMeter(CandidateSink& sink) : sink_(sink) {}
    bool walk(std::size_t tets) {
        walked_ += tets;
        const std::size_t due = walk_work(walked_);
        if (due == charged_) return true;
        if (!sink_.charge(due - charged_)) return false;
        charged_ = due;
        return true;
    }

   private:
    CandidateSink& sink_;
    std::size_t walked_ = 0;
    std::size_t charged_ = 0;
};

// The search's buffers, kept by the thread from one solve to the next: a solve allocates
// nothing once they have grown (the extended paths took a dozen allocations per path offered).
struct Node {
    TetId tet;
    std::size_t parent;  // index into nodes, or npos for the root
    int depth;           // tets on the path from the target, this one included
};
struct SearchBuffers {
    std::vector<Node> nodes;
    std::vector<VertexId> verts;
    StarSplitter stars;  // reset at the start of each solve: the mesh may have changed
    StarComponents comps;
    TetSet path, extended;  // the candidates offered, built in place
    bool busy = false;
};

// The thread's buffers, or `own` while they are in use (a sink that solves again from consider()).
class BorrowedBuffers {
   public:
    BorrowedBuffers() {
        thread_local SearchBuffers shared;
        b_ = shared.busy ? &own_ : &shared;
        b_->busy = true;
    }
    ~BorrowedBuffers() { b_->busy = false; }
    BorrowedBuffers(const BorrowedBuffers&) = delete;
    BorrowedBuffers& operator=(const BorrowedBuffers&) = delete;
    SearchBuffers& operator*() const { return *b_; }

   private:
    SearchBuffers own_;
    SearchBuffers* b_;
};

// 3.4.2's additional heuristic: the path may split the star of one of the vertices it touches
// into components; try the path extended with each component.
void offer_extended_paths(const TetMesh& mesh, TetId target, const TetSet& path,
                          const SolverOptions& options, CandidateSink& sink, SearchBuffers& buf,
                          WalkMeter& meter) {
    std::vector<VertexId>& verts = buf.verts;
    verts.clear();
    for (VertexId v : mesh.vertices(target)) verts.push_back(v);  // the target's first
    for (TetId t : path)
        for (VertexId v : mesh.vertices(t))
            if (std::find(verts.begin(), verts.end(), v) == verts.end()) verts.push_back(v);
    StarComponents& comps = buf.comps;
    // 3.4's locality holds tet by tet, so the path and a component are judged apart: an
    // extension is local exactly when both are, and a component that is not is skipped before
    // its extension is built (the same candidates are offered, in the same order).
    const bool path_local = !options.restrict_to_target_vertices || is_local(mesh, target, path);
    for (VertexId u : verts) {
        // An extension adds a tet at least: once nothing that large can beat what the sink
        // holds, the sink would refuse every extension untested, so none is built.
        if (sink.settled_below(path.size() + 1)) return;
        // The split as the work model counts it (the set's tets, the star's scan and its tets
        // put in components), whether the splitter reads the star now or read it for an earlier
        // path: the counted work does not depend on the cache.
        if (!meter.walk(path.size() + 2 * mesh.incident_tets(u).size())) return;
        buf.stars.split(mesh, u, path.tets(), comps);
        if (comps.size() < 2) continue;
        for (std::size_t c = 0; c < comps.size(); ++c) {
            const std::span<const TetId> comp = comps.component(c);
            if (sink.stopped()) return;
            // A component lies outside the path: the extension has exactly this many tets, and
            // one the sink would refuse untested is not built.
            if (sink.settled_below(path.size() + comp.size())) continue;
            if (options.restrict_to_target_vertices &&
                (!path_local || !is_local(mesh, target, comp)))
                continue;
            if (!meter.walk(path.size() + comp.size())) return;
            TetSet& extended = buf.extended;
            extended.assign(path);
            extended.insert_all(comp);
            sink.consider(extended, Strategy::extended_path);
        }
    }
}

}  // namespace

void solve_vertex_singularity(const TetMesh& mesh, TetId target, VertexId v,
                              const SolverOptions& options, CandidateSink& sink) {
    // Breadth-first search in the star of v, through faces that contain v. Each tet that has a
    // surface face at v ends a candidate path (the tree path back to the target).
    constexpr std::size_t npos = static_cast<std::size_t>(-1);
    const BorrowedBuffers borrowed;
    SearchBuffers& buf = *borrowed;
    std::vector<Node>& nodes = buf.nodes;
    nodes.clear();
    buf.stars.reset(mesh);
    nodes.push_back({target, npos, 1});
    MetTets met;
    met.add(target);
    WalkMeter meter(sink);
    std::size_t head = 0;
    while (head < nodes.size() && !sink.stopped()) {
        if (!meter.walk(1)) return;
        const Node node = nodes[head];
        const std::size_t self = head++;
        if (node.tet != target && touches_surface_at(mesh, node.tet, v)) {
            if (!meter.walk(static_cast<std::size_t>(node.depth))) return;
            TetSet& path = buf.path;
            path.clear();
            for (std::size_t i = self; i != npos; i = nodes[i].parent) path.insert(nodes[i].tet);
            // Paths come in non-decreasing size; extended ones are larger than their path.
            if (sink.settled_below(path.size())) return;
            if (!sink.consider(path, Strategy::simple_path) && options.extended_paths)
                offer_extended_paths(mesh, target, path, options, sink, buf, meter);
            continue;  // a path leaves the star here; do not search beyond the surface
        }
        if (node.depth >= options.max_path_depth) continue;
        const int iv = mesh.local_index(node.tet, v);
        for (int f = 0; f < 4; ++f) {
            if (f == iv) continue;
            const TetId n = mesh.neighbor(node.tet, f);
            if (!n.valid() || !met.add(n)) continue;
            nodes.push_back({n, self, node.depth + 1});
        }
    }
}

}  // namespace cautery
