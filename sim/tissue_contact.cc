#include "sim/tissue_contact.h"

#include <cmath>
#include <limits>

namespace cautery::sim {

namespace {

//! Walks stop after this many tets: a guard against numerical ping-pong, never reached in
//! practice.
constexpr int kMaxWalk = 100000;

struct Exit {
    double s = std::numeric_limits<double>::infinity();  //!< ray parameter where it leaves
    int face = -1;
};

//! Where the ray q + s dir (s >= 0) leaves tet t: the nearest face plane that it crosses going
//! outward.
Exit exit_of(const TetMesh& mesh, TetId t, const Point3& q, const Point3& dir) {
    Exit e;
    for (int f = 0; f < 4; ++f) {
        const Point3& a = mesh.point(mesh.vertex(t, kFaceVertices[f][0]));
        const Point3& b = mesh.point(mesh.vertex(t, kFaceVertices[f][1]));
        const Point3& c = mesh.point(mesh.vertex(t, kFaceVertices[f][2]));
        const Point3& opposite = mesh.point(mesh.vertex(t, f));
        Point3 n = cross(b - a, c - a);
        if (dot(n, opposite - a) > 0) n = -1.0 * n;  // outward
        const double along = dot(n, dir);
        if (!(along > 0)) continue;
        const double s = std::max(0.0, dot(n, a - q) / along);
        if (s < e.s) e = {s, f};
    }
    return e;
}

struct WalkEnd {
    TetId tet = kNoTet;  //!< the tet where the walk stopped (inside), or the last one left
    double travelled = 0;
    bool left = false;  //!< the walk left the tissue before `length`
};

//! Walks from q (inside alive tet t) along dir for `length`, or until it leaves the tissue.
WalkEnd walk(const TetMesh& mesh, TetId t, Point3 q, const Point3& dir, double length) {
    WalkEnd w{t, 0, false};
    for (int i = 0; i < kMaxWalk; ++i) {
        const Exit e = exit_of(mesh, w.tet, q, dir);
        if (e.face < 0) return w;  // degenerate tet: stay
        if (w.travelled + e.s >= length) {
            w.travelled = length;
            return w;
        }
        w.travelled += e.s;
        q = q + e.s * dir;
        const TetId next = mesh.neighbor(w.tet, e.face);
        if (!next.valid()) {
            w.left = true;
            return w;
        }
        w.tet = next;
    }
    w.left = true;
    return w;
}

}  // namespace

Contact tissue_contact(const TetMesh& mesh, const NearTipIndex& index, const Point3& tip,
                       const Point3& shaft) {
    const TetHit start = index.nearest(tip, mesh);
    if (!start.tet.valid()) return {};
    const Point3 c = tet_centroid(mesh, start.tet);
    const Point3 to_tip = tip - c;
    const double len = std::sqrt(dot(to_tip, to_tip));
    TetId at = start.tet;
    if (len > 0) {
        const WalkEnd w = walk(mesh, start.tet, c, (1.0 / len) * to_tip, len);
        if (w.left) return {kNoTet, 0};
        at = w.tet;
    }
    const WalkEnd up = walk(mesh, at, tip, -1.0 * shaft, std::numeric_limits<double>::infinity());
    return {at, up.travelled};
}

Point3 penalty_force(const Contact& contact, const Point3& shaft, double stiffness) {
    return (-stiffness * contact.depth) * shaft;
}

}  // namespace cautery::sim
