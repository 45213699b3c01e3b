// Section 3.4.2's additional heuristic needs the pieces a path cuts a vertex star into: the
// connected components of star(u) minus a set of tets, connected through faces that contain u.
// A solve asks this for the same few vertices once per path that touches them (over
// removal_fast's corpus: 185 k splits of 71 k distinct stars, 16 tets each), while the mesh stays
// as it is; so a StarSplitter reads each star once per solve (which of its tets are alive; for
// each tet, the tets across its faces at u: 64-bit masks for a star of at most 64 tets, every
// star of the fuzz meshes; lists beyond) and splits it from that alone.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/id_marks.h"
#include "core/tet_mesh.h"

namespace cautery {

//! \brief The components of one split, as runs of one list: component i is component(i), in the
//! order of their first tet in incident_tets(u) (id order); within a component in id order.
struct StarComponents {
    std::vector<TetId> tets;        //!< the components' tets, one run after the other
    std::vector<std::size_t> ends;  //!< where each component's run ends in `tets`

    [[nodiscard]] std::size_t size() const { return ends.size(); }
    [[nodiscard]] std::span<const TetId> component(std::size_t i) const {
        return {tets.data() + (i == 0 ? 0 : ends[i - 1]), tets.data() + ends[i]};
    }
    [[nodiscard]] std::span<const TetId> front() const { return component(0); }
};

//! \brief Splits vertex stars of one mesh state. Keep one across solves (its buffers are reused:
//! no allocation once grown), and reset() it whenever the mesh may have changed.
class StarSplitter {
   public:
    //! \brief Forgets every star read: call before splitting on a mesh that may have changed.
    void reset(const TetMesh& mesh);
    //! \brief The components of star(u) minus `removed` (alive tets only; tets of `removed` not
    //! in star(u) are ignored) into `out`.
    //! \pre reset() was called on this mesh, unchanged since.
    void split(const TetMesh& mesh, VertexId u, std::span<const TetId> removed,
               StarComponents& out);

   private:
    static constexpr std::size_t kMaskTets = 64;  // the stars split by masks
    static constexpr std::uint32_t kNoLocal = 0xffffffffu;
    struct Star {
        std::size_t begin = 0;    // small: into adjacent_; large: into across_ and alive_
        std::size_t size = 0;     // incident_tets(u).size()
        std::uint64_t alive = 0;  // small: bit i set when the star's tet i is alive
    };
    Star read(const TetMesh& mesh, VertexId u);
    void split_small(std::span<const TetId> star, const Star& st, std::uint64_t left,
                     StarComponents& out) const;
    void split_large(std::span<const TetId> star, const Star& st, StarComponents& out);

    IdMarks<VertexId> read_;  // the vertices whose star is read, with their index in stars_
    IdMarks<TetId> local_;    // while a star is read: its tets' local numbers
    //! Per tet t and corner i whose small star is read: t's local number there (its position in
    //! incident_tets). Written as a star is read, never cleared: no other entry is read.
    std::vector<std::array<std::uint8_t, 4>> position_;
    std::vector<Star> stars_;
    std::vector<std::uint64_t> adjacent_;               // small: per tet, the tets across
    std::vector<std::array<std::uint32_t, 3>> across_;  // large: per tet, the tets across
    std::vector<char> alive_;                           // large: per tet
    // A large star's split: per local number, whether it is left to take; the breadth-first
    // queue of local numbers.
    std::vector<char> left_;
    std::vector<std::uint32_t> queue_;
};

}  // namespace cautery
