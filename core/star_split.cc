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

std::size_t StarSplitter::read(const TetMesh& mesh, VertexId u) {
    if (read_.marked(u)) return read_.value(u);
    const std::span<const TetId> tets = mesh.incident_tets(u);
    if (tets.size() > kMaskTets) return read_large(mesh, tets, u);
    const std::size_t n = tets.size();
    Star st{adjacent_.size(), n, 0, 0};
    if (position_.size() < mesh.num_tets()) {
        position_.resize(mesh.num_tets());
        small_local_.resize(mesh.num_tets());
    }
    // First every tet's local number and u's corner in it, then the masks of the tets across
    // its faces at u (a tet across a face of t that contains u contains u: it is in the star).
    std::array<std::uint8_t, kMaskTets> corner;
    for (std::size_t i = 0; i < n; ++i) {
        const TetId t = tets[i];
        const int iu = mesh.local_index(t, u);
        corner[i] = static_cast<std::uint8_t>(iu);
        position_[t.value()][static_cast<std::size_t>(iu)] = static_cast<std::uint8_t>(i);
        small_local_[t.value()] = static_cast<std::uint8_t>(i);
        if (mesh.alive(t)) st.alive |= std::uint64_t{1} << i;
    }
    // Only the alive tets' masks are ever read (a component takes alive tets only); a dead
    // tet's stays 0.
    adjacent_.resize(st.begin + n);
    std::uint64_t* adjacent = adjacent_.data() + st.begin;
    // The faces of a tet at its corner i: the other three (face f is opposite corner f).
    static constexpr std::array<std::array<std::uint8_t, 3>, 4> kFacesAt = {
        {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}}};
    for (std::uint64_t a = st.alive; a != 0; a &= a - 1) {
        const auto i = static_cast<std::size_t>(std::countr_zero(a));
        const TetId t = tets[i];
        std::uint64_t mask = 0;
        for (const std::uint8_t f : kFacesAt[corner[i]]) {
            // Without a branch: no neighbour (the surface as built) adds no bit.
            const TetId across = mesh.raw_neighbor(t, f);
            const bool built = across.valid();
            mask |= std::uint64_t{built} << small_local_[built ? across.value() : 0];
        }
        adjacent[i] = mask;
    }
    read_.mark(u, static_cast<std::uint32_t>(stars_.size()));
    stars_.push_back(st);
    return stars_.size() - 1;
}

// A star of more than 64 tets: the tets across each tet's faces at u as lists of local numbers.
std::size_t StarSplitter::read_large(const TetMesh& mesh, std::span<const TetId> tets, VertexId u) {
    const Star st{across_.size(), tets.size(), 0, 0};
    local_.clear(mesh.num_tets());
    for (std::size_t i = 0; i < tets.size(); ++i)
        local_.mark(tets[i], static_cast<std::uint32_t>(i));
    for (const TetId t : tets) {
        const int iu = mesh.local_index(t, u);
        std::array<std::uint32_t, 3> across{kNoLocal, kNoLocal, kNoLocal};
        for (int f = 0, k = 0; f < 4; ++f) {
            if (f == iu) continue;
            const TetId n = mesh.raw_neighbor(t, f);
            if (n.valid()) across[static_cast<std::size_t>(k)] = local_.value(n);
            ++k;
        }
        across_.push_back(across);
        alive_.push_back(mesh.alive(t) ? 1 : 0);
    }
    read_.mark(u, static_cast<std::uint32_t>(stars_.size()));
    stars_.push_back(st);
    return stars_.size() - 1;
}

void StarSplitter::split(const TetMesh& mesh, VertexId u, std::span<const TetId> removed,
                         StarComponents& out) {
    split_any(mesh, u, removed, out, false);
}

bool StarSplitter::split_apart(const TetMesh& mesh, VertexId u, std::span<const TetId> removed,
                               StarComponents& out) {
    split_any(mesh, u, removed, out, true);
    if (out.size() >= 2) return true;
    out.ends.clear();
    return false;
}

void StarSplitter::split_any(const TetMesh& mesh, VertexId u, std::span<const TetId> removed,
                             StarComponents& out, bool apart_only) {
    Star& st = stars_[read(mesh, u)];
    const std::span<const TetId> star = mesh.incident_tets(u);
    out.ends.clear();
    if (st.size > kMaskTets) {
        out.tets.clear();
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
    if (apart_only && left == st.one_piece) return;  // as split before: one piece or none
    split_small(star, st, left, out, apart_only);
}

// Each component grows from its seed (the lowest local number left) a frontier at a time: the
// tets across the frontier's faces at u that are left and not yet in it. Its tets are written in
// place, in local (so id) order; with `apart_only`, a first component that takes all that is left
// is not.
void StarSplitter::split_small(std::span<const TetId> star, Star& st, std::uint64_t left,
                               StarComponents& out, bool apart_only) {
    const std::uint64_t all_left = left;
    const std::uint64_t* adjacent = adjacent_.data() + st.begin;
    if (out.tets.size() < kMaskTets) out.tets.resize(kMaskTets);
    TetId* const first = out.tets.data();
    TetId* o = first;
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
        if (apart_only && left == 0 && o == first) {
            st.one_piece = all_left;
            return;
        }
        for (std::uint64_t c = comp; c != 0; c &= c - 1)
            *o++ = star[static_cast<std::size_t>(std::countr_zero(c))];
        out.ends.push_back(static_cast<std::size_t>(o - first));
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
