// A small set of tets kept as a sorted list: the candidate sets of the solver hold a handful
// of tets, where a sorted list beats any hash set. The list is a TetList, so a set of up to
// TetList::kInline tets (every candidate of the paper's remedies on a sane mesh) is copied and
// offered without an allocation.
#pragma once

#include <algorithm>
#include <span>
#include <vector>

#include "core/ids.h"
#include "core/tet_list.h"
#include "core/tet_mesh.h"

namespace cautery {

class TetSet {
   public:
    TetSet() = default;
    explicit TetSet(std::span<const TetId> tets) : tets_(tets) { normalize(); }

    [[nodiscard]] bool contains(TetId t) const {
        return std::binary_search(tets_.begin(), tets_.end(), t);
    }
    //! Inserts t; returns false if it was already there.
    bool insert(TetId t) {
        auto it = std::lower_bound(tets_.begin(), tets_.end(), t);
        if (it != tets_.end() && *it == t) return false;
        tets_.insert(it, t);
        return true;
    }
    //! Inserts every tet of ts (a range outside this set): appended, then the whole sorted once,
    //! where an insertion each shifted the tail.
    void insert_all(std::span<const TetId> ts) {
        for (TetId t : ts) tets_.push_back(t);
        normalize();
    }
    void clear() { tets_.clear(); }
    //! Replaces the contents by `other`'s, in the room this set already has.
    void assign(const TetSet& other) { tets_.assign(other.tets_.begin(), other.tets_.end()); }
    //! Replaces the contents by the tets of `sorted` (in increasing order, without repeats; a
    //! range outside this set): a copy, without a sort.
    void assign_sorted(std::span<const TetId> sorted) {
        tets_.assign(sorted.begin(), sorted.end());
    }
    //! Replaces the contents by the union of `a` and `b` (b in increasing order, none of its tets
    //! in a; neither is this set): a's tets copied, then the two lists merged from the back in
    //! place, where assign(a) then insert_all(b) appended b and sorted the whole.
    void assign_union(const TetSet& a, std::span<const TetId> b) {
        tets_.assign(a.tets_.begin(), a.tets_.end());
        for (TetId t : b) tets_.push_back(t);  // the room (b's own tets as placeholders)
        TetId* const d = tets_.data();
        std::size_t i = a.size(), j = b.size(), k = i + j;
        while (j > 0) d[--k] = (i > 0 && b[j - 1] < d[i - 1]) ? d[--i] : b[--j];
    }
    [[nodiscard]] std::size_t size() const { return tets_.size(); }
    [[nodiscard]] bool empty() const { return tets_.empty(); }
    [[nodiscard]] const TetList& tets() const { return tets_; }
    [[nodiscard]] auto begin() const { return tets_.begin(); }
    [[nodiscard]] auto end() const { return tets_.end(); }

    friend bool operator==(const TetSet&, const TetSet&) = default;

   private:
    void normalize() {
        std::sort(tets_.begin(), tets_.end());
        tets_.erase(std::unique(tets_.begin(), tets_.end()), tets_.end());
    }
    TetList tets_;
};

//! Sum of the absolute volumes of the tets (the paper's alternative criterion).
inline double set_volume(const TetMesh& mesh, const TetSet& set) {
    double v = 0;
    for (TetId t : set) {
        const auto c = mesh.vertices(t);
        v += std::abs(
            signed_volume(mesh.point(c[0]), mesh.point(c[1]), mesh.point(c[2]), mesh.point(c[3])));
    }
    return v;
}

}  // namespace cautery
