// 3.3.2's stage 3 remembered within one solve, as core/split_fans.h remembers stage 2: the
// vertices at which a refused candidate failed (its surface triangles at the vertex after the
// removal would not form one piece), each kept as its star: the alive tets and, for each of their
// faces at the vertex, the tet across it and the face's edge in the vertex's link. A later
// candidate that would leave the boundary of the link at one of them in two pieces or more is
// refused without a set test: the link of a manifold vertex is a disk, with one boundary cycle,
// or a sphere, with none, so the set test refuses such a set too. In the removal fuzzer's corpus,
// 61% of the candidates refused at a vertex alone were refused at a vertex an earlier candidate
// of the same solve had been refused at.
// \pre the mesh is manifold, and does not change while the links are kept (one solve).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/tet_mesh.h"

namespace cautery {

class CutLinks {
   public:
    //! A star of more alive tets or link vertices, and vertices beyond this many, are not kept
    //! (the memory is fixed: a solve allocates nothing for them).
    static constexpr std::size_t kMaxStarTets = 64;
    static constexpr std::size_t kMaxLinkVertices = 64;
    static constexpr std::size_t kMaxVertices = 8;

    //! \brief Keeps the star of v; false when it is not kept (kept already, empty, too large,
    //! or no room left).
    bool add(const TetMesh& mesh, VertexId v);
    //! \brief True when removing `set` (sorted, distinct, alive) would leave the boundary of the
    //! link of one of the kept vertices in two pieces or more: the set test would refuse it.
    [[nodiscard]] bool cuts(std::span<const TetId> set) const;
    [[nodiscard]] std::size_t size() const { return links_; }

   private:
    static constexpr std::uint8_t kNone = 0xFF;
    struct Link {
        VertexId vertex;
        std::uint32_t tets;  //!< alive tets in its star, at tet_[kMaxStarTets * index]...
        std::uint32_t
            boundary;  //!< faces on the surface now, at boundary_[3 * kMaxStarTets * index]...
    };
    //! A face of a star tet at the vertex: the place in the star of the tet across it (kNone:
    //! none alive), and its edge in the link (local numbers of the link's vertices). Each star
    //! tet has three, at face_[3 * (kMaxStarTets * index + place)]...
    struct Face {
        std::uint8_t across, p, q;
    };
    // Left uninitialized: a solve makes one of these and keeps a link or two.
    std::array<Link, kMaxVertices> link_;
    std::array<std::uint32_t, kMaxVertices * kMaxStarTets> tet_;  // ids, sorted per star
    std::array<Face, 3 * kMaxVertices * kMaxStarTets> face_;
    //! The faces (their index among the star's 3 * tets) on the surface now.
    std::array<std::uint8_t, 3 * kMaxVertices * kMaxStarTets> boundary_;
    std::size_t links_ = 0;
};

}  // namespace cautery
