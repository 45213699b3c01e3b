#include "core/split_fans.h"

#include <algorithm>
#include <bit>

#include "core/fan_walk.h"

namespace cautery {

bool SplitFans::add(const TetMesh& mesh, Edge e) {
    if (fans_ == kMaxFans) return false;
    for (std::size_t f = 0; f < fans_; ++f)
        if (fan_[f].edge == e) return false;
    TetId start;
    for (const TetId t : mesh.incident_tets(e.a))
        if (mesh.alive(t) && mesh.contains(t, e.b)) {
            start = t;
            break;
        }
    if (!start.valid()) return false;
    VertexId other[2];
    int k = 0;
    for (const VertexId x : mesh.vertices(start))
        if (x != e.a && x != e.b) other[k++] = x;

    // The fan in order: one way round from the start, then (along a chain) the other way, the
    // places of the latter counted down from the start's.
    std::array<TetId, 2 * kMaxFanTets + 1> order;
    std::size_t first = kMaxFanTets, last = kMaxFanTets;  // [first, last] of order
    order[first] = start;
    bool full = false;
    const auto room = [&] {
        full = last - first + 1 == kMaxFanTets;
        return !full;
    };
    const std::size_t guard = mesh.incident_tets(e.a).size();
    const WalkEnd one = walk_fan(mesh, start, e.a, e.b, other[0], guard, [&](TetId t) {
        if (!room()) return false;
        order[++last] = t;
        return true;
    });
    if (full || one.lost) return false;
    if (!one.closed) {
        const WalkEnd two = walk_fan(mesh, start, e.a, e.b, other[1], guard, [&](TetId t) {
            if (!room()) return false;
            order[--first] = t;
            return true;
        });
        if (full || two.lost || two.closed) return false;
    }
    Fan& fan = fan_[fans_++];
    fan.edge = e;
    fan.begin = static_cast<std::uint32_t>(entries_);
    fan.tets = static_cast<std::uint32_t>(last - first + 1);
    fan.closed = one.closed;
    for (std::size_t i = first; i <= last; ++i)
        entry_[entries_++] = std::uint64_t{order[i].value()} * kMaxFanTets + (i - first);
    std::sort(entry_.begin() + fan.begin, entry_.begin() + static_cast<std::ptrdiff_t>(entries_));
    return true;
}

bool SplitFans::splits(std::span<const TetId> set) const {
    if (set.empty()) return false;
    for (std::size_t f = 0; f < fans_; ++f) {
        const Fan& fan = fan_[f];
        const std::uint64_t* it = entry_.data() + fan.begin;
        const std::uint64_t* const end = it + fan.tets;
        // The places of the fan's tets that the set has: a merge of two sorted lists.
        std::uint64_t taken = 0;
        std::size_t k = 0;
        while (it != end && k < set.size()) {
            const std::uint64_t tet = *it / kMaxFanTets;
            const std::uint64_t s = set[k].value();
            if (tet < s) {
                ++it;
            } else if (s < tet) {
                ++k;
            } else {
                taken |= std::uint64_t{1} << (*it % kMaxFanTets);
                ++it;
                ++k;
            }
        }
        const std::uint64_t all =
            fan.tets == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << fan.tets) - 1;
        const std::uint64_t stays = all & ~taken;
        if (taken == 0 || stays == 0) continue;
        // Runs of tets that stay, counted by their first tets (around a cycle, a run through the
        // last and first places is one).
        int runs = std::popcount(stays & ~(stays << 1));
        if (fan.closed && (stays & 1) != 0 && (stays >> (fan.tets - 1) & 1) != 0) --runs;
        if (runs >= 2) return true;
    }
    return false;
}

}  // namespace cautery
