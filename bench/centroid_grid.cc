#include "bench/centroid_grid.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace cautery::bench {

CentroidGrid::CentroidGrid(const TetMesh& mesh, double cell) : cell_(cell) {
    if (!(cell > 0)) throw std::invalid_argument("CentroidGrid: cell size must be positive");
    const std::size_t nt = mesh.num_tets();
    centroids_.resize(nt);
    Point3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (std::size_t t = 0; t < nt; ++t) {
        Point3 c;
        for (VertexId v : mesh.vertices(TetId(static_cast<std::uint32_t>(t))))
            c = c + mesh.point(v);
        c = 0.25 * c;
        centroids_[t] = c;
        lo = {std::min(lo.x, c.x), std::min(lo.y, c.y), std::min(lo.z, c.z)};
        hi = {std::max(hi.x, c.x), std::max(hi.y, c.y), std::max(hi.z, c.z)};
    }
    if (nt == 0) return;
    origin_ = lo;
    const Point3 ext = hi - lo;
    const double e[3] = {ext.x, ext.y, ext.z};
    for (int a = 0; a < 3; ++a) dims_[a] = std::max(1, static_cast<int>(std::ceil(e[a] / cell_)));
    const std::size_t cells = static_cast<std::size_t>(dims_[0]) *
                              static_cast<std::size_t>(dims_[1]) *
                              static_cast<std::size_t>(dims_[2]);
    if (cells > 16 * nt + 1024)
        throw std::invalid_argument("CentroidGrid: cell size too small for the mesh extent");
    offsets_.assign(cells + 1, 0);
    std::vector<std::uint32_t> cell_index(nt);
    for (std::size_t t = 0; t < nt; ++t) {
        const auto c = cell_of(centroids_[t]);
        cell_index[t] = static_cast<std::uint32_t>(index(c[0], c[1], c[2]));
        ++offsets_[cell_index[t] + 1];
    }
    std::partial_sum(offsets_.begin(), offsets_.end(), offsets_.begin());
    tets_.resize(nt);
    std::vector<std::uint32_t> fill(offsets_.begin(), offsets_.end() - 1);
    for (std::size_t t = 0; t < nt; ++t)
        tets_[fill[cell_index[t]]++] = TetId(static_cast<std::uint32_t>(t));
}

std::array<int, 3> CentroidGrid::cell_of(const Point3& p) const {
    const double r[3] = {(p.x - origin_.x) / cell_, (p.y - origin_.y) / cell_,
                         (p.z - origin_.z) / cell_};
    std::array<int, 3> c{};
    for (int a = 0; a < 3; ++a) {
        // Clamp before converting: a far-away query point must not overflow the int.
        const double f = std::floor(std::clamp(r[a], -1.0, static_cast<double>(dims_[a])));
        c[a] = std::clamp(static_cast<int>(f), 0, dims_[a] - 1);
    }
    return c;
}

void CentroidGrid::query(const Point3& p, double radius, std::vector<TetId>& out) const {
    if (tets_.empty()) return;
    const auto lo = cell_of(p - Point3{radius, radius, radius});
    const auto hi = cell_of(p + Point3{radius, radius, radius});
    const double r2 = radius * radius;
    for (int k = lo[2]; k <= hi[2]; ++k)
        for (int j = lo[1]; j <= hi[1]; ++j)
            for (int i = lo[0]; i <= hi[0]; ++i) {
                const std::size_t c = index(i, j, k);
                for (std::uint32_t s = offsets_[c]; s < offsets_[c + 1]; ++s) {
                    const TetId t = tets_[s];
                    if (squared_distance(centroids_[t.value()], p) <= r2) out.push_back(t);
                }
            }
}

}  // namespace cautery::bench
