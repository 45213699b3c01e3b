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
    //! The components' tets, one run after the other; entries past the last run's end are left
    //! from earlier splits (a small star's split writes in place, without a push per tet).
    std::vector<TetId> tets;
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
    //! \brief split() for a caller that only wants a star that falls apart: true, with the
    //! components (two or more) in `out`, when star(u) minus `removed` has two or more; false,
    //! with no component in `out`, when it is one piece or none (a small star's single piece is
    //! then not written out).
    //! \pre reset() was called on this mesh, unchanged since.
    bool split_apart(const TetMesh& mesh, VertexId u, std::span<const TetId> removed,
                     StarComponents& out);

   private:
    static constexpr std::size_t kMaskTets = 64;  // the stars split by masks
    static constexpr std::uint32_t kNoLocal = 0xffffffffu;
    struct Star {
        std::size_t begin = 0;    // small: into adjacent_; large: into across_ and alive_
        std::size_t size = 0;     // incident_tets(u).size()
        std::uint64_t alive = 0;  // small: bit i set when the star's tet i is alive
        //! Small: the last set of local numbers left that split_apart() found in one piece or
        //! none (the same set splits the same way until reset(); 0, none, is none).
        std::uint64_t one_piece = 0;
    };
    //! The star's index in stars_, read now or before.
    std::size_t read(const TetMesh& mesh, VertexId u);
    std::size_t read_large(const TetMesh& mesh, std::span<const TetId> tets, VertexId u);
    void split_any(const TetMesh& mesh, VertexId u, std::span<const TetId> removed,
                   StarComponents& out, bool apart_only);
    void split_small(std::span<const TetId> star, Star& st, std::uint64_t left, StarComponents& out,
                     bool apart_only);
    void split_large(std::span<const TetId> star, const Star& st, StarComponents& out);

    IdMarks<VertexId> read_;  // the vertices whose star is read, with their index in stars_
    IdMarks<TetId> local_;    // while a large star is read: its tets' local numbers
    //! While a small star is read: per tet of it, its local number. No stamps: the tets looked
    //! up are the ones across faces at u, which are in the star, so written by this read.
    std::vector<std::uint8_t> small_local_;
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
