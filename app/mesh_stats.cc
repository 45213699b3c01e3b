// compute_stats: faces from core's grouped_faces (a counting sort, no map); components by
// union-find over the tets that share a face.
#include "app/mesh_stats.h"

#include <algorithm>
#include <numeric>
#include <vector>

#include "core/conformal_validator.h"

namespace cautery::app {

namespace {

class UnionFind {
   public:
    explicit UnionFind(std::size_t n) : parent_(n) {
        std::iota(parent_.begin(), parent_.end(), 0u);
    }
    std::uint32_t find(std::uint32_t x) {
        while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];  // path halving
        return x;
    }
    void unite(std::uint32_t a, std::uint32_t b) {
        a = find(a);
        b = find(b);
        if (a != b) parent_[std::max(a, b)] = std::min(a, b);
    }

   private:
    std::vector<std::uint32_t> parent_;
};

}  // namespace

MeshStats compute_stats(const MeshData& data) {
    MeshStats s;
    s.points = data.points.size();
    s.tets = data.tets.size();

    std::vector<char> used(s.points, 0);
    std::vector<std::uint32_t> alive;  // alive, well-formed tets
    for (std::size_t t = 0; t < data.tets.size(); ++t) {
        const bool is = is_alive(data, t);
        if (!data.labels.empty()) {
            RegionCount& r = s.regions[t < data.labels.size() ? data.labels[t] : 0];
            ++r.tets;
            r.alive += is ? 1 : 0;
        }
        if (!is) {
            ++s.removed_tets;
            continue;
        }
        ++s.alive_tets;
        if (!is_well_formed(data, t)) {
            ++s.bad_tets;
            continue;
        }
        alive.push_back(static_cast<std::uint32_t>(t));
        for (auto v : data.tets[t]) used[v] = 1;
    }

    UnionFind components(data.tets.size());
    std::vector<char> on_surface(s.points, 0);
    for_each_face_group(grouped_faces(data), [&](const TetFace* first, const TetFace* last) {
        const auto count = last - first;
        if (count == 1) {
            ++s.surface_faces;
            for (auto x : first->v) on_surface[x] = 1;
        } else if (count > 2) {
            ++s.overfull_faces;
        }
        for (const TetFace* f = first + 1; f != last; ++f) components.unite(first->tet, f->tet);
    });
    for (std::uint32_t t : alive)
        if (components.find(t) == t) ++s.components;

    for (std::size_t v = 0; v < s.points; ++v) {
        s.surface_vertices += on_surface[v] ? 1 : 0;
        if (!used[v]) continue;
        ++s.used_vertices;
        const Point3& p = data.points[v];
        if (!s.has_points) {
            s.lo = s.hi = p;
            s.has_points = true;
        } else {
            s.lo = {std::min(s.lo.x, p.x), std::min(s.lo.y, p.y), std::min(s.lo.z, p.z)};
            s.hi = {std::max(s.hi.x, p.x), std::max(s.hi.y, p.y), std::max(s.hi.z, p.z)};
        }
    }
    return s;
}

}  // namespace cautery::app
