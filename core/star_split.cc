#include "core/star_split.h"

#include <algorithm>
#include <bit>

namespace cautery {

void StarSplitter::reset(const TetMesh& mesh) {
    read_.clear(mesh.num_vertices());
    stars_.clear();
    adjacent_.clear();
    across_.clear();
    alive_.clear();
}

StarSplitter::Star StarSplitter::read(const TetMesh& mesh, VertexId u) {
    if (read_.marked(u)) return stars_[read_.value(u)];
    const std::span<const TetId> tets = mesh.incident_tets(u);
    const bool small = tets.size() <= kMaskTets;
    Star st{small ? adjacent_.size() : across_.size(), tets.size(), 0};
    if (small && position_.size() < mesh.num_tets()) position_.resize(mesh.num_tets());
    local_.clear(mesh.num_tets());
    for (std::size_t i = 0; i < tets.size(); ++i)
        local_.mark(tets[i], static_cast<std::uint32_t>(i));
    for (std::size_t i = 0; i < tets.size(); ++i) {
        const TetId t = tets[i];
        const int iu = mesh.local_index(t, u);
        // The tets across t's faces at u, as local numbers: a tet across a face of t that
        // contains u contains u, so it is in the star.
        std::array<std::uint32_t, 3> across{kNoLocal, kNoLocal, kNoLocal};
        for (int f = 0, k = 0; f < 4; ++f) {
            if (f == iu) continue;
            const TetId n = mesh.raw_neighbor(t, f);
            if (n.valid()) across[static_cast<std::size_t>(k)] = local_.value(n);
            ++k;
        }
        if (!small) {
            across_.push_back(across);
            alive_.push_back(mesh.alive(t) ? 1 : 0);
            continue;
        }
        position_[t.value()][static_cast<std::size_t>(iu)] = static_cast<std::uint8_t>(i);
        if (mesh.alive(t)) st.alive |= std::uint64_t{1} << i;
        std::uint64_t mask = 0;
        for (const std::uint32_t j : across)
            if (j != kNoLocal) mask |= std::uint64_t{1} << j;
        adjacent_.push_back(mask);
    }
    read_.mark(u, static_cast<std::uint32_t>(stars_.size()));
    stars_.push_back(st);
    return st;
}

void StarSplitter::split(const TetMesh& mesh, VertexId u, std::span<const TetId> removed,
                         StarComponents& out) {
    const Star st = read(mesh, u);
    const std::span<const TetId> star = mesh.incident_tets(u);
    out.tets.clear();
    out.ends.clear();
    if (st.size > kMaskTets) {
        left_.assign(alive_.begin() + static_cast<std::ptrdiff_t>(st.begin),
                     alive_.begin() + static_cast<std::ptrdiff_t>(st.begin + st.size));
        for (TetId t : removed)
            if (mesh.contains(t, u))
                left_[static_cast<std::size_t>(std::lower_bound(star.begin(), star.end(), t) -
                                               star.begin())] = 0;
        split_large(star, st, out);
        return;
    }
    std::uint64_t left = st.alive;
    for (TetId t : removed)
        if (const int iu = mesh.local_index(t, u); iu >= 0)
            left &= ~(std::uint64_t{1} << position_[t.value()][static_cast<std::size_t>(iu)]);
    split_small(star, st, left, out);
}

// Each component grows from its seed (the lowest local number left) a frontier at a time: the
// tets across the frontier's faces at u that are left and not yet in it.
void StarSplitter::split_small(std::span<const TetId> star, const Star& st, std::uint64_t left,
                               StarComponents& out) const {
    const std::uint64_t* adjacent = adjacent_.data() + st.begin;
    while (left != 0) {
        std::uint64_t comp = left & (~left + 1);
        for (std::uint64_t frontier = comp; frontier != 0;) {
            std::uint64_t reached = 0;
            for (std::uint64_t f = frontier; f != 0; f &= f - 1)
                reached |= adjacent[std::countr_zero(f)];
            frontier = reached & left & ~comp;
            comp |= frontier;
        }
        left &= ~comp;
        for (std::uint64_t c = comp; c != 0; c &= c - 1)
            out.tets.push_back(star[static_cast<std::size_t>(std::countr_zero(c))]);
        out.ends.push_back(out.tets.size());
    }
}

// Breadth first from each seed in turn (the lowest local number left); a component's tets are
// then put in id order, as split_small() gives them.
void StarSplitter::split_large(std::span<const TetId> star, const Star& st, StarComponents& out) {
    for (std::uint32_t seed = 0; seed < st.size; ++seed) {
        if (!left_[seed]) continue;
        left_[seed] = 0;
        queue_.assign(1, seed);
        for (std::size_t head = 0; head < queue_.size(); ++head)
            for (const std::uint32_t n : across_[st.begin + queue_[head]]) {
                if (n == kNoLocal || !left_[n]) continue;
                left_[n] = 0;
                queue_.push_back(n);
            }
        std::sort(queue_.begin(), queue_.end());
        for (const std::uint32_t i : queue_) out.tets.push_back(star[i]);
        out.ends.push_back(out.tets.size());
    }
}

}  // namespace cautery
