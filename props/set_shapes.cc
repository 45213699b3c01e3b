#include "props/set_shapes.h"

#include <algorithm>
#include <array>
#include <deque>
#include <map>
#include <set>

namespace cautery::props {

namespace {

using Ids = std::vector<std::uint32_t>;

int common_corners(const ReferenceMesh& m, std::uint32_t a, std::uint32_t b) {
    int n = 0;
    for (std::uint32_t v : m.tet(a)) n += m.has(b, v) ? 1 : 0;
    return n;
}

Ids alive_around(const ReferenceMesh& m, std::uint32_t a, std::uint32_t b) {
    Ids out;
    for (std::uint32_t t : m.incident(a))
        if (m.alive(t) && m.has(t, b)) out.push_back(t);
    return out;
}

// The tets of `from` (not `seed`) in an order starting at a random place.
Ids rotated(const Ids& from, std::uint32_t seed,
            const std::function<std::uint32_t(std::uint32_t)>& pick) {
    Ids out;
    for (std::uint32_t t : from)
        if (t != seed) out.push_back(t);
    if (!out.empty())
        std::rotate(out.begin(), out.begin() + pick(static_cast<std::uint32_t>(out.size())),
                    out.end());
    return out;
}

// Adds the tets of `candidates` that share exactly `shared` corners with every tet so far.
void add_sharing(const ReferenceMesh& m, const Ids& candidates, int shared, std::size_t size,
                 Ids& set) {
    for (std::uint32_t t : candidates) {
        if (set.size() >= size) return;
        if (std::all_of(set.begin(), set.end(),
                        [&](std::uint32_t s) { return common_corners(m, t, s) == shared; }))
            set.push_back(t);
    }
}

constexpr std::array<std::array<int, 2>, 6> kEdges = {
    {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};

// The corners of t's surface faces.
Ids surface_corners(const ReferenceMesh& m, std::uint32_t t) {
    Ids out;
    for (int f = 0; f < 4; ++f)
        if (m.surface_face(t, f))
            for (int i = 0; i < 4; ++i)
                if (i != f) out.push_back(m.tet(t)[static_cast<std::size_t>(i)]);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

// Face paths from the seed to a surface tet near it and to one whose surface faces are apart.
Ids tunnel(const ReferenceMesh& m, std::uint32_t seed,
           const std::function<std::uint32_t(std::uint32_t)>& pick) {
    constexpr int kReach = 12;
    std::map<std::uint32_t, std::uint32_t> parent{{seed, seed}};
    std::map<std::uint32_t, int> depth{{seed, 0}};
    Ids order{seed};
    for (std::size_t i = 0; i < order.size(); ++i) {
        const std::uint32_t t = order[i];
        if (depth[t] >= kReach) continue;
        for (int f = 0; f < 4; ++f) {
            const std::uint32_t n = m.alive_across(t, f);
            if (n == kNone || parent.count(n)) continue;
            parent[n] = t;
            depth[n] = depth[t] + 1;
            order.push_back(n);
        }
    }
    auto path = [&](std::uint32_t to, Ids& out) {
        for (std::uint32_t t = to; t != seed; t = parent[t]) out.push_back(t);
    };
    std::uint32_t near = kNone;
    for (std::uint32_t t : order)
        if (m.surface_faces(t) > 0) {
            near = t;
            break;
        }
    Ids set{seed};
    if (near == kNone) return set;
    path(near, set);
    const Ids near_corners = surface_corners(m, near);
    Ids far;
    for (std::uint32_t t : order) {
        if (m.surface_faces(t) == 0) continue;
        const Ids c = surface_corners(m, t);
        Ids both;
        std::set_intersection(c.begin(), c.end(), near_corners.begin(), near_corners.end(),
                              std::back_inserter(both));
        if (both.empty()) far.push_back(t);
    }
    if (!far.empty()) path(far[pick(static_cast<std::uint32_t>(far.size()))], set);
    return set;
}

// The seed if it has an inner corner, else the first alive tet with one in a breadth-first walk
// over faces from the seed (at most kLook tets), else the seed.
std::uint32_t nearest_with_inner_corner(const ReferenceMesh& m, std::uint32_t seed) {
    constexpr std::size_t kLook = 200;
    Ids order{seed};
    std::set<std::uint32_t> seen{seed};
    for (std::size_t i = 0; i < order.size() && i < kLook; ++i) {
        const std::uint32_t t = order[i];
        for (std::uint32_t v : m.tet(t))
            if (!m.surface_vertex(v)) return t;
        for (int f = 0; f < 4; ++f) {
            const std::uint32_t n = m.alive_across(t, f);
            if (n != kNone && seen.insert(n).second) order.push_back(n);
        }
    }
    return seed;
}

}  // namespace

const char* to_string(SetShape s) {
    switch (s) {
        case SetShape::blob: return "blob";
        case SetShape::star_part: return "part of a star";
        case SetShape::scattered: return "scattered";
        case SetShape::bow_tie: return "bow-tie";
        case SetShape::edge_only: return "sharing only an edge";
        case SetShape::whole_star: return "whole star";
        case SetShape::tunnel: return "tunnel";
    }
    return "?";
}

Ids grow_set(const ReferenceMesh& m, std::uint32_t seed, SetShape shape, std::size_t size,
             const std::function<std::uint32_t(std::uint32_t)>& pick) {
    Ids set{seed};
    const auto& corners = m.tet(seed);
    switch (shape) {
        case SetShape::blob:
            for (std::size_t tries = 0; set.size() < size && tries < 4 * size; ++tries) {
                const std::uint32_t from = set[pick(static_cast<std::uint32_t>(set.size()))];
                const std::uint32_t n = m.alive_across(from, static_cast<int>(pick(4)));
                if (n != kNone && std::find(set.begin(), set.end(), n) == set.end())
                    set.push_back(n);
            }
            break;
        case SetShape::star_part: {
            const std::uint32_t v = corners[pick(4)];
            for (std::uint32_t t : m.incident(v))
                if (m.alive(t) && t != seed && set.size() < size && pick(3) == 0) set.push_back(t);
            break;
        }
        case SetShape::scattered: {
            const Ids alive = m.alive_tets();
            for (std::size_t tries = 0; set.size() < size && tries < 4 * size; ++tries) {
                const std::uint32_t t = alive[pick(static_cast<std::uint32_t>(alive.size()))];
                if (std::find(set.begin(), set.end(), t) == set.end()) set.push_back(t);
            }
            break;
        }
        case SetShape::bow_tie: {
            // The centre: an inner corner of the seed, else of the nearest tet that has one
            // (which then stands for the seed), so that bow-ties at inner vertices, whose
            // removal leaves the link an annulus, are common and not only where the seed
            // happens to touch one.
            const std::uint32_t centre_tet = nearest_with_inner_corner(m, seed);
            if (centre_tet != seed) set = {centre_tet};
            const auto& c = m.tet(centre_tet);
            const std::uint32_t r = pick(4);
            std::uint32_t v = c[r];
            for (std::uint32_t k = 0; k < 4; ++k)
                if (!m.surface_vertex(c[(r + k) % 4])) {
                    v = c[(r + k) % 4];
                    break;
                }
            Ids star;
            for (std::uint32_t t : m.incident(v))
                if (m.alive(t)) star.push_back(t);
            add_sharing(m, rotated(star, centre_tet, pick), 1, std::clamp<std::size_t>(size, 2, 5),
                        set);
            break;
        }
        case SetShape::edge_only: {
            const std::uint32_t r = pick(6);
            auto edge = kEdges[r];
            for (std::uint32_t k = 0; k < 6; ++k) {
                const auto& e = kEdges[(r + k) % 6];
                if (!m.surface_edge(corners[static_cast<std::size_t>(e[0])],
                                    corners[static_cast<std::size_t>(e[1])])) {
                    edge = e;
                    break;
                }
            }
            const Ids around = alive_around(m, corners[static_cast<std::size_t>(edge[0])],
                                            corners[static_cast<std::size_t>(edge[1])]);
            add_sharing(m, rotated(around, seed, pick), 2, std::clamp<std::size_t>(size, 2, 4),
                        set);
            break;
        }
        case SetShape::whole_star: {
            if (pick(2) == 0) {
                const std::uint32_t v = corners[pick(4)];
                set.clear();
                for (std::uint32_t t : m.incident(v))
                    if (m.alive(t)) set.push_back(t);
            } else {
                const auto& e = kEdges[pick(6)];
                set = alive_around(m, corners[static_cast<std::size_t>(e[0])],
                                   corners[static_cast<std::size_t>(e[1])]);
            }
            if (set.size() > 1 && pick(3) == 0) {
                const Ids others = rotated(set, seed, pick);
                set.erase(std::find(set.begin(), set.end(), others.front()));
            }
            break;
        }
        case SetShape::tunnel: set = tunnel(m, seed, pick); break;
    }
    std::sort(set.begin(), set.end());
    set.erase(std::unique(set.begin(), set.end()), set.end());
    return set;
}

bool shares_only_an_inner_vertex(const ReferenceMesh& m, const std::vector<std::uint32_t>& set) {
    if (set.size() < 2) return false;
    for (std::size_t i = 0; i < set.size(); ++i)
        for (std::size_t j = i + 1; j < set.size(); ++j)
            if (common_corners(m, set[i], set[j]) != 1) return false;
    for (std::uint32_t v : m.tet(set[0]))
        if (std::all_of(set.begin(), set.end(), [&](std::uint32_t t) { return m.has(t, v); }))
            return !m.surface_vertex(v);
    return false;
}

}  // namespace cautery::props
