// Which alive tets the cautery reaches: a CGAL kd-tree over tet centroids. A tet is "within the
// radius" of the tip when its centroid is (distance <= radius, computed in double). Removal
// keeps answers correct because dead tets are filtered at query time; the tree is rebuilt
// lazily, from the alive tets only, once more than half of the tets it holds have died.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "core/geometry.h"
#include "core/tet_mesh.h"

namespace cautery::sim {

struct TetHit {
    TetId tet;
    double distance = 0;  //!< from the query point to the tet's centroid
};

//! \brief The centroid of tet t (the mean of its four corners).
[[nodiscard]] Point3 centroid(const TetMesh& mesh, TetId t);

//! \brief Spatial search over the centroids of a mesh's alive tets.
//! The mesh may lose tets between queries (TetMesh::remove); a tet restored after the index was
//! built is only found again after rebuild().
class SpatialIndex {
   public:
    explicit SpatialIndex(const TetMesh& mesh);
    ~SpatialIndex();
    SpatialIndex(const SpatialIndex&) = delete;
    SpatialIndex& operator=(const SpatialIndex&) = delete;

    //! \brief The alive tets whose centroid lies within `radius` of p, nearest first (equal
    //! distances: lower id first).
    [[nodiscard]] std::vector<TetHit> within(const Point3& p, double radius);
    //! \brief The alive tet whose centroid is nearest to p; tet == kNoTet when none is alive.
    [[nodiscard]] TetHit nearest(const Point3& p);
    //! \brief Rebuilds the tree from the mesh's alive tets now.
    void rebuild();

    [[nodiscard]] std::size_t rebuilds() const;  //!< rebuilds so far (the first build excluded)
    [[nodiscard]] std::size_t indexed() const;   //!< tets in the tree, dead ones included

   private:
    void maybe_rebuild();

    struct Impl;
    const TetMesh& mesh_;
    std::unique_ptr<Impl> impl_;
};

}  // namespace cautery::sim
