#include "core/edge_singularity.h"

#include "core/tet_list.h"

namespace cautery {

namespace {

// Walks around e from `start`, leaving through its face opposite corner `exit_corner`, and
// collects the tets met until the surface (or, on a closed fan, the start) is reached.
TetList fan_side(const TetMesh& mesh, TetId start, int exit_corner, Edge e) {
    TetList side;
    TetId prev = start;
    TetId cur = mesh.neighbor(start, exit_corner);
    while (cur.valid() && cur != start) {
        side.push_back(cur);
        TetId next = kNoTet;
        const int ia = mesh.local_index(cur, e.a);
        const int ib = mesh.local_index(cur, e.b);
        for (int f = 0; f < 4; ++f) {
            if (f == ia || f == ib) continue;
            const TetId n = mesh.neighbor(cur, f);
            if (n != prev) next = n;
        }
        prev = cur;
        cur = next;
    }
    return side;
}

}  // namespace

void solve_edge_singularity(const TetMesh& mesh, TetId target, Edge e, const SolverOptions& options,
                            CandidateSink& sink) {
    const int ia = mesh.local_index(target, e.a);
    const int ib = mesh.local_index(target, e.b);
    CAUTERY_ASSERT(ia >= 0 && ib >= 0, "edge is not an edge of the target");
    int exits[2];
    int n = 0;
    for (int f = 0; f < 4; ++f)
        if (f != ia && f != ib) exits[n++] = f;

    TetSet left(fan_side(mesh, target, exits[0], e));
    TetSet right(fan_side(mesh, target, exits[1], e));
    left.insert(target);
    right.insert(target);
    const bool left_first = options.criterion == Criterion::cardinality
                                ? left.size() <= right.size()
                                : set_volume(mesh, left) <= set_volume(mesh, right);
    const TetSet& first = left_first ? left : right;
    const TetSet& second = left_first ? right : left;
    if (sink.consider(first, Strategy::half_adjacency)) return;
    if (sink.consider(second, Strategy::half_adjacency)) return;
    TetSet whole = left;
    whole.insert_all(right.tets());
    sink.consider(whole, Strategy::whole_adjacency);
}

}  // namespace cautery
