#include "core/vertex_singularity.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/id_marks.h"
#include "core/locality.h"
#include "core/star_split.h"
#include "core/work_units.h"

namespace cautery {

namespace {

// The search's own walk, charged to the sink (core/work_units.h: walk_work()) before it is
// done, so that a capped solve's counted work bounds its real work: the units of every tet
// walked so far, a unit begun counting whole. False once the sink refuses (its cap is reached).
class WalkMeter {
   public:
    explicit WalkMeter(CandidateSink& sink) : sink_(sink) {}
    bool walk(std::size_t tets) {
        walked_ += tets;
        if (walked_ <= covered_) return true;  // walk_work(walked_) is what is charged
        const std::size_t due = walk_work(walked_);
        if (!sink_.charge(due - charged_)) return false;
        charged_ = due;
        covered_ = due * kWalkTetsPerUnit;
        return true;
    }

   private:
    CandidateSink& sink_;
    std::size_t walked_ = 0;
    std::size_t charged_ = 0;
    std::size_t covered_ = 0;  // the tets the units charged cover: charged_ * kWalkTetsPerUnit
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
    IdMarks<TetId> met;       // the tets the search has met
    std::vector<TetId> walk;  // a path's tets, in id order as walked back to the target
    std::vector<VertexId> verts;
    IdMarks<VertexId> listed;  // the vertices in verts
    StarSplitter stars;        // reset at the start of each solve: the mesh may have changed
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
void offer_extended_paths(const TetMesh& mesh, TetId target, VertexId v, const TetSet& path,
                          const SolverOptions& options, CandidateSink& sink, SearchBuffers& buf,
                          WalkMeter& meter) {
    // The target's corners first, then each path tet's new corners, in the path's (id) order.
    std::vector<VertexId>& verts = buf.verts;
    IdMarks<VertexId>& listed = buf.listed;
    verts.clear();
    listed.clear(mesh.num_vertices());
    for (VertexId c : mesh.vertices(target)) {
        verts.push_back(c);
        listed.mark(c);
    }
    for (TetId t : path)
        for (VertexId c : mesh.vertices(t))
            if (!listed.marked(c)) {
                listed.mark(c);
                verts.push_back(c);
            }
    StarComponents& comps = buf.comps;
    // 3.4's locality holds tet by tet, so the path and a component are judged apart: an
    // extension is local exactly when both are, and a component that is not is skipped before
    // its extension is built (the same candidates are offered, in the same order). The search
    // crosses faces at v only, so with v a corner of the target every path tet contains it (the
    // path is local); every tet of a component of star(u) contains u (local when u is one of the
    // target's corners, the first four of verts).
    const bool path_local = !options.restrict_to_target_vertices || mesh.contains(target, v) ||
                            is_local(mesh, target, path);
    for (std::size_t k = 0; k < verts.size(); ++k) {
        const VertexId u = verts[k];
        const bool u_at_target = k < 4;
        // An extension adds a tet at least: once nothing that large can beat what the sink
        // holds, the sink would refuse every extension untested, so none is built.
        if (sink.settled_below(path.size() + 1)) return;
        // The split as the work model counts it (the set's tets, the star's scan and its tets
        // put in components), whether the splitter reads the star now or read it for an earlier
        // path: the counted work does not depend on the cache.
        if (!meter.walk(path.size() + 2 * mesh.incident_tets(u).size())) return;
        if (!buf.stars.split_apart(mesh, u, path.tets(), comps)) continue;
        for (std::size_t c = 0; c < comps.size(); ++c) {
            const std::span<const TetId> comp = comps.component(c);
            if (sink.stopped()) return;
            // A component lies outside the path: the extension has exactly this many tets, and
            // one the sink would refuse untested is not built.
            if (sink.settled_below(path.size() + comp.size())) continue;
            if (options.restrict_to_target_vertices &&
                (!path_local || !(u_at_target || is_local(mesh, target, comp))))
                continue;
            if (!meter.walk(path.size() + comp.size())) return;
            // Both lists are in id order and disjoint: one merge.
            TetSet& extended = buf.extended;
            extended.assign_union(path, comp);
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
    IdMarks<TetId>& met = buf.met;
    met.clear(mesh.num_tets());
    met.mark(target);
    WalkMeter meter(sink);
    std::size_t head = 0;
    while (head < nodes.size() && !sink.stopped()) {
        if (!meter.walk(1)) return;
        const Node node = nodes[head];
        const std::size_t self = head++;
        // The alive tets across the node's faces at v, read once: a face without one is on the
        // surface.
        const int iv = mesh.local_index(node.tet, v);
        std::array<TetId, 4> across{};
        bool at_surface = false;
        for (int f = 0; f < 4; ++f) {
            if (f == iv) continue;
            across[static_cast<std::size_t>(f)] = mesh.neighbor(node.tet, f);
            at_surface = at_surface || !across[static_cast<std::size_t>(f)].valid();
        }
        if (node.tet != target && at_surface) {
            if (!meter.walk(static_cast<std::size_t>(node.depth))) return;
            // The tree path back to the target, put in id order as it is walked (a handful of
            // distinct tets: an insertion each).
            std::vector<TetId>& walk = buf.walk;
            walk.clear();
            for (std::size_t i = self; i != npos; i = nodes[i].parent) {
                const TetId t = nodes[i].tet;
                walk.push_back(t);
                std::size_t j = walk.size() - 1;
                for (; j > 0 && t < walk[j - 1]; --j) walk[j] = walk[j - 1];
                walk[j] = t;
            }
            TetSet& path = buf.path;
            path.assign_sorted(walk);
            // Paths come in non-decreasing size; extended ones are larger than their path.
            if (sink.settled_below(path.size())) return;
            if (!sink.consider(path, Strategy::simple_path) && options.extended_paths)
                offer_extended_paths(mesh, target, v, path, options, sink, buf, meter);
            continue;  // a path leaves the star here; do not search beyond the surface
        }
        if (node.depth >= options.max_path_depth) continue;
        for (int f = 0; f < 4; ++f) {
            if (f == iv) continue;
            const TetId n = across[static_cast<std::size_t>(f)];
            if (!n.valid() || met.marked(n)) continue;
            met.mark(n);
            nodes.push_back({n, self, node.depth + 1});
        }
    }
}

}  // namespace cautery
