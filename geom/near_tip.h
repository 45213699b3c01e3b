// The near-tip query, one for the whole tree: which alive tets an ultrasound cautery at a point
// reaches. A tet is reached when its centroid (the mean of its four corners, 0.25 * (a + b + c +
// d) in double) is at squared distance <= radius * radius from the point; hits come nearest
// first, equal squared distances by lower tet id. A uniform grid over the centroids answers it;
// liveness is the caller's (a TetMesh, or its own record), so dead tets are filtered at query
// time and the grid never has to follow removals. Used by sim/ (the simulator step and the
// tissue contact), bench/ (through the simulator), props/ and fuzz/.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <vector>

#include "core/geometry.h"
#include "core/ids.h"
#include "core/mesh_data.h"
#include "core/tet_mesh.h"

namespace cautery {

struct TetHit {
    TetId tet;
    double distance = 0;  //!< from the query point to the tet's centroid: sqrt of the squared one
};

//! \brief The centroid of tet t: 0.25 * (a + b + c + d).
[[nodiscard]] Point3 tet_centroid(const TetMesh& mesh, TetId t);
[[nodiscard]] Point3 tet_centroid(const MeshData& data, std::uint32_t t);

//! \brief The grid over tet centroids. It holds the tets that were alive when it was
//! (re)built; a query returns those of them that are alive now. A tet that comes back to life
//! after the build (an undo) is found only after rebuild(). Queries are const and allocate only
//! into their output. Not thread-safe against rebuild().
class NearTipIndex {
   public:
    //! Whether tet t is alive, as the caller keeps it.
    using Alive = std::function<bool(TetId)>;

    //! \brief Indexes the alive tets of `mesh`.
    explicit NearTipIndex(const TetMesh& mesh);
    //! \brief Indexes the tets of `data` that are alive in it (removed_at < 0, or all of them
    //! when removed_at is empty).
    explicit NearTipIndex(const MeshData& data);
    ~NearTipIndex();
    NearTipIndex(NearTipIndex&&) noexcept;
    NearTipIndex& operator=(NearTipIndex&&) noexcept;
    NearTipIndex(const NearTipIndex&) = delete;
    NearTipIndex& operator=(const NearTipIndex&) = delete;

    //! \brief Replaces `out` by the indexed tets alive now whose centroid is within `radius` of
    //! p, nearest first (equal squared distances: lower id first). Nothing for radius <= 0.
    void within(const Point3& p, double radius, const Alive& alive, std::vector<TetHit>& out) const;
    [[nodiscard]] std::vector<TetHit> within(const Point3& p, double radius,
                                             const Alive& alive) const;
    //! \brief The same with the mesh's own liveness.
    [[nodiscard]] std::vector<TetHit> within(const Point3& p, double radius,
                                             const TetMesh& mesh) const;
    //! \brief The indexed tet alive now whose centroid is nearest to p (equal: lower id);
    //! tet == kNoTet when none is (or p has a non-finite coordinate). Tets whose centroid has a
    //! non-finite coordinate are never found, by this or by within().
    [[nodiscard]] TetHit nearest(const Point3& p, const Alive& alive) const;
    //! \brief The same with the mesh's own liveness.
    [[nodiscard]] TetHit nearest(const Point3& p, const TetMesh& mesh) const;

    //! \brief Rebuilds the grid from the tets for which alive(t) holds now.
    void rebuild(const Alive& alive);
    //! \brief Rebuilds from the mesh's alive tets when more than half of the indexed ones have
    //! died (removal only: a mesh that has restored tets since the build must call rebuild()).
    //! Returns whether it rebuilt.
    bool rebuild_if_mostly_dead(const TetMesh& mesh);

    [[nodiscard]] std::size_t indexed() const;     //!< tets in the grid, dead ones included
    [[nodiscard]] std::size_t rebuilds() const;    //!< rebuilds so far (the first build excluded)
    [[nodiscard]] Point3 centroid(TetId t) const;  //!< of any tet, indexed or not

   private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

//! \brief mesh.alive as a NearTipIndex::Alive (the mesh must outlive the result).
[[nodiscard]] NearTipIndex::Alive alive_in(const TetMesh& mesh);

}  // namespace cautery
