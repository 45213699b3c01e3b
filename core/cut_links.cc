#include "core/cut_links.h"

#include <algorithm>
#include <bit>

#include "core/id_marks.h"

namespace cautery {

namespace {

// For a tet whose corner iv is the vertex, the corners of its face opposite corner c (c != iv)
// other than iv: the face's edge in the vertex's link.
constexpr std::uint8_t kLinkEdge[4][4][2] = {
    {{0, 0}, {2, 3}, {1, 3}, {1, 2}},
    {{2, 3}, {0, 0}, {0, 3}, {0, 2}},
    {{1, 3}, {0, 3}, {0, 0}, {0, 1}},
    {{1, 2}, {0, 2}, {0, 1}, {0, 0}},
};

}  // namespace

bool CutLinks::add(const TetMesh& mesh, VertexId v) {
    if (links_ == kMaxVertices) return false;
    for (std::size_t k = 0; k < links_; ++k)
        if (link_[k].vertex == v) return false;
    thread_local IdMarks<TetId> star_place;
    thread_local IdMarks<VertexId> link_vertex;
    star_place.clear(mesh.num_tets());
    std::uint32_t* const tets = tet_.data() + kMaxStarTets * links_;
    std::uint32_t n = 0;
    for (const TetId t : mesh.incident_tets(v)) {  // in id order
        if (!mesh.alive(t)) continue;
        if (n == kMaxStarTets) return false;
        star_place.mark(t, n);
        tets[n++] = t.value();
    }
    if (n == 0) return false;
    link_vertex.clear(mesh.num_vertices());
    std::uint32_t link_vertices = 0;
    const auto local = [&](VertexId x) {
        if (!link_vertex.marked(x)) link_vertex.mark(x, link_vertices++);
        return static_cast<std::uint8_t>(link_vertex.value(x));
    };
    Face* const faces = face_.data() + 3 * kMaxStarTets * links_;
    std::uint8_t* const boundary = boundary_.data() + 3 * kMaxStarTets * links_;
    std::uint32_t on_surface = 0;
    for (std::uint32_t i = 0; i < n; ++i) {
        const TetId t(tets[i]);
        const std::array<VertexId, 4> corner = mesh.vertices(t);
        const int iv = mesh.local_index(t, v);
        for (int c = 0, k = 0; c < 4; ++c) {
            if (c == iv) continue;
            const TetId across = mesh.raw_neighbor(t, c);  // alive: in the star (it has v)
            Face& f = faces[3 * i + static_cast<std::uint32_t>(k)];
            f.across = across.valid() && star_place.marked(across)
                           ? static_cast<std::uint8_t>(star_place.value(across))
                           : kNone;
            f.p = local(corner[kLinkEdge[iv][c][0]]);
            f.q = local(corner[kLinkEdge[iv][c][1]]);
            if (f.across == kNone) boundary[on_surface++] = static_cast<std::uint8_t>(3 * i + k);
            ++k;
        }
        if (link_vertices > kMaxLinkVertices) return false;
    }
    link_[links_++] = {v, n, on_surface};
    return true;
}

bool CutLinks::cuts(std::span<const TetId> set) const {
    if (set.empty()) return false;
    for (std::size_t k = 0; k < links_; ++k) {
        const Link& link = link_[k];
        const std::uint32_t* const tets = tet_.data() + kMaxStarTets * k;
        // The places of the star's tets that the set has: a merge of two sorted lists.
        std::uint64_t taken = 0;
        for (std::size_t i = 0, j = 0; i < link.tets && j < set.size();) {
            if (tets[i] < set[j].value()) {
                ++i;
            } else if (set[j].value() < tets[i]) {
                ++j;
            } else {
                taken |= std::uint64_t{1} << i;
                ++i;
                ++j;
            }
        }
        const std::uint64_t all =
            link.tets == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << link.tets) - 1;
        if (taken == 0 || taken == all) continue;  // the link unchanged, or gone with the set
        // The surface triangles at the vertex after the removal, as link edges joined by a
        // union-find: the faces on the surface now whose tet stays, and the faces of the tets
        // that stay towards a tet of the set (seen from the set's side).
        std::array<std::uint8_t, kMaxLinkVertices> parent;
        std::uint64_t seen = 0;
        int pieces = 0;
        const auto join = [&](const Face& f) {
            for (const std::uint8_t x : {f.p, f.q})
                if ((seen >> x & 1) == 0) {
                    seen |= std::uint64_t{1} << x;
                    parent[x] = x;
                    ++pieces;
                }
            const auto root = [&](std::uint8_t x) {
                while (parent[x] != x) x = parent[x] = parent[parent[x]];
                return x;
            };
            const std::uint8_t a = root(f.p), b = root(f.q);
            if (a != b) {
                parent[a] = b;
                --pieces;
            }
        };
        const Face* const faces = face_.data() + 3 * kMaxStarTets * k;
        const std::uint8_t* const boundary = boundary_.data() + 3 * kMaxStarTets * k;
        for (std::uint32_t b = 0; b < link.boundary; ++b)
            if ((taken >> (boundary[b] / 3) & 1) == 0) join(faces[boundary[b]]);
        for (std::uint64_t rest = taken; rest != 0; rest &= rest - 1) {
            const Face* f = faces + 3 * static_cast<std::size_t>(std::countr_zero(rest));
            for (int i = 0; i < 3; ++i, ++f)
                if (f->across != kNone && (taken >> f->across & 1) == 0) join(*f);
        }
        if (pieces >= 2) return true;
    }
    return false;
}

}  // namespace cautery
