// 3.3.2's stage 2 remembered within one solve: the edges whose fan a refused candidate split
// (the tets that would stay around the edge fell into two runs or more), each kept as its fan,
// in order around the edge. A later candidate that splits one of them fails the set test at that
// edge, so the solver refuses it for a merge of the candidate with the fan instead of a test: in
// the removal fuzzer's corpus, 63% of the candidates the set test refused (50% of all it tested)
// failed at an edge an earlier candidate of the same solve had failed at. The remedies offer sets
// that share the target, and with it the edge its singularity leaves split.
// \pre the mesh is manifold, and does not change while the fans are kept (one solve).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/tet_mesh.h"

namespace cautery {

class SplitFans {
   public:
    //! Fans of more tets, and edges beyond this many, are not kept (the memory is fixed: a solve
    //! allocates nothing for them, and a check costs at most kMaxFans merges).
    static constexpr std::size_t kMaxFanTets = 64;
    static constexpr std::size_t kMaxFans = 16;

    //! \brief Keeps the fan of `e`, which an alive tet at both its ends has; false when it is not
    //! kept (already kept, too large, no room left, or not as a manifold mesh has it).
    bool add(const TetMesh& mesh, Edge e);
    //! \brief True when removing `set` (sorted, distinct, alive) would leave the tets that stay
    //! around one of the kept edges in two runs or more: the set test would refuse it.
    [[nodiscard]] bool splits(std::span<const TetId> set) const;
    [[nodiscard]] std::size_t size() const { return fans_; }

   private:
    struct Fan {
        Edge edge;
        std::uint32_t begin;  //!< its first entry
        std::uint32_t tets;   //!< its size (at most kMaxFanTets)
        bool closed;          //!< a cycle (the edge is inside the mesh), else a chain
    };
    // A fan's entries, sorted: each a tet id times 64 plus its place around the edge. Left
    // uninitialized (a solve makes one of these and keeps a fan or two).
    std::array<Fan, kMaxFans> fan_;
    std::array<std::uint64_t, kMaxFans * kMaxFanTets> entry_;
    std::size_t fans_ = 0;
    std::size_t entries_ = 0;
};

}  // namespace cautery
