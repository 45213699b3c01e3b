// A uniform grid over tet centroids: the spatial query of a simulator step ("which tets are
// next to the cautery tip?"). Built once; dead tets stay in it and are skipped by the caller.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/geometry.h"
#include "core/ids.h"
#include "core/tet_mesh.h"

namespace cautery::bench {

class CentroidGrid {
   public:
    CentroidGrid() = default;
    //! \brief Buckets the centroid of every tet of `mesh` (dead or alive) in cubic cells of side
    //! `cell` (the query radius is a good choice: a query then reads 2-3 cells per axis).
    CentroidGrid(const TetMesh& mesh, double cell);

    //! \brief Appends to `out` (not cleared) every tet whose centroid is within `radius` of
    //! `p`, dead or alive, in no particular order.
    void query(const Point3& p, double radius, std::vector<TetId>& out) const;

    [[nodiscard]] const Point3& centroid(TetId t) const { return centroids_[t.value()]; }
    [[nodiscard]] std::size_t num_cells() const {
        return offsets_.empty() ? 0 : offsets_.size() - 1;
    }

   private:
    [[nodiscard]] std::array<int, 3> cell_of(const Point3& p) const;
    [[nodiscard]] std::size_t index(int i, int j, int k) const {
        return (static_cast<std::size_t>(k) * dims_[1] + static_cast<std::size_t>(j)) * dims_[0] +
               static_cast<std::size_t>(i);
    }

    Point3 origin_;
    double cell_ = 1;
    std::array<int, 3> dims_{0, 0, 0};
    std::vector<Point3> centroids_;
    std::vector<std::uint32_t> offsets_;  // CSR over cells
    std::vector<TetId> tets_;
};

}  // namespace cautery::bench
