// Marks on the ids of a mesh (tets or vertices), each with a 32-bit value: an array indexed by
// id holding the stamp of the round that marked it, so that a new round starts with nothing
// marked in constant time. The set test (3.3.2) and the 3.4.2 search ask "is this tet in the
// set?" for every face they look across, and "which of the set's vertices is this?" for every
// corner: one load each, where a search of the set took a dozen. The arrays grow to the largest
// mesh seen (8 bytes per id) and are kept by their owner from one call to the next, so a round
// allocates nothing in the steady state.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace cautery {

template <class Id>
class IdMarks {
   public:
    //! Starts a round for ids below n: nothing is marked.
    void clear(std::size_t n) {
        if (stamp_ == std::numeric_limits<std::uint32_t>::max()) {  // came round: forget all
            for (Entry& e : entries_) e.stamp = 0;
            stamp_ = 0;
        }
        ++stamp_;
        if (entries_.size() < n) entries_.resize(n);  // new entries carry stamp 0: unmarked
    }
    //! Marks id with `value`. \pre id is below the n of clear().
    void mark(Id id, std::uint32_t value = 0) { entries_[id.value()] = {stamp_, value}; }
    //! \pre id is below the n of clear().
    [[nodiscard]] bool marked(Id id) const { return entries_[id.value()].stamp == stamp_; }
    //! The value id was marked with. \pre marked(id).
    [[nodiscard]] std::uint32_t value(Id id) const { return entries_[id.value()].value; }

   private:
    struct Entry {
        std::uint32_t stamp = 0;
        std::uint32_t value = 0;
    };
    std::vector<Entry> entries_;
    std::uint32_t stamp_ = 0;
};

}  // namespace cautery
