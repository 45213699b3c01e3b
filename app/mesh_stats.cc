// compute_stats: faces are found by sorting (face, tet) pairs; components by union-find over
// the tets that share a face.
#include "app/mesh_stats.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <vector>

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

struct FaceRef {
    std::array<std::uint32_t, 3> key;  // sorted vertex indices
    std::uint32_t tet;
};

}  // namespace

MeshStats compute_stats(const MeshData& data) {
    MeshStats s;
    s.points = data.points.size();
    s.tets = data.tets.size();

    std::vector<std::uint32_t> alive;  // alive tets with valid indices
    alive.reserve(data.tets.size());
    for (std::size_t t = 0; t < data.tets.size(); ++t) {
        if (t < data.removed_at.size() && data.removed_at[t] >= 0) {
            ++s.removed_tets;
            continue;
        }
        ++s.alive_tets;
        const auto& tet = data.tets[t];
        if (std::any_of(tet.begin(), tet.end(), [&](std::uint32_t v) { return v >= s.points; })) {
            ++s.bad_tets;
            continue;
        }
        alive.push_back(static_cast<std::uint32_t>(t));
    }

    std::vector<char> used(s.points, 0);
    std::vector<FaceRef> faces;
    faces.reserve(4 * alive.size());
    for (std::uint32_t t : alive) {
        auto v = data.tets[t];
        for (auto x : v) used[x] = 1;
        std::sort(v.begin(), v.end());
        faces.push_back({{v[1], v[2], v[3]}, t});
        faces.push_back({{v[0], v[2], v[3]}, t});
        faces.push_back({{v[0], v[1], v[3]}, t});
        faces.push_back({{v[0], v[1], v[2]}, t});
    }
    std::sort(faces.begin(), faces.end(), [](const FaceRef& a, const FaceRef& b) {
        return a.key < b.key || (a.key == b.key && a.tet < b.tet);
    });

    UnionFind components(data.tets.size());
    std::vector<char> on_surface(s.points, 0);
    for (std::size_t i = 0; i < faces.size();) {
        std::size_t j = i + 1;
        while (j < faces.size() && faces[j].key == faces[i].key) ++j;
        const std::size_t count = j - i;
        if (count == 1) {
            ++s.surface_faces;
            for (auto x : faces[i].key) on_surface[x] = 1;
        } else if (count > 2) {
            ++s.overfull_faces;
        }
        for (std::size_t k = i + 1; k < j; ++k) components.unite(faces[i].tet, faces[k].tet);
        i = j;
    }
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
