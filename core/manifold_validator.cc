// The independent, brute-force manifold check. Everything here is rebuilt from the raw
// MeshData arrays with std::map / std::set / std::vector; nothing from the fast path
// (TetMesh, removability, solver) is used, on purpose.
//
// Definitions used (see manifold_validator.h):
//  * A tet is alive when removed_at is empty, or shorter than the tet list (missing entries
//    count as alive), or removed_at[t] < 0.
//  * The link of a vertex v is the set of triangles "tet minus v" over the alive tets that
//    contain v. It is a 2-sphere or 2-disk exactly when
//      - no link triangle appears twice (that would be two tets with the same vertices),
//      - every link edge lies in one or two link triangles,
//      - the link triangles are connected through shared link EDGES (connectivity through
//        shared vertices alone is not enough: two tets sharing only an edge (v, w) give v a
//        link of two triangles that touch only at w),
//      - no link vertex is pinched: the link triangles around each link vertex form one
//        edge-connected fan,
//      - the Euler characteristic V - E + F, over distinct link vertices, edges and triangles,
//        is 2 when there is no boundary edge (sphere) and 1 when there is (disk),
//      - when there is a boundary, the boundary edges form one simple cycle.
//    (Given the first four, "closed with chi 2" can only be a sphere and "bounded with chi 1"
//    only a disk, and the boundary-cycle condition follows; it is reported explicitly anyway.)
//  * An edge (a, b) is manifold when its alive tets form one fan: connected through shared
//    triangular faces that contain the edge.
//  * Tets that repeat a vertex cannot take part in a link; they are reported against each of
//    their vertices and otherwise ignored. Vertex indices are treated as plain labels (range
//    checking is the conformal validator's job).
#include "core/manifold_validator.h"

#include <algorithm>
#include <concepts>
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace cautery {
namespace {

using Tet = std::array<std::uint32_t, 4>;
using Tri = std::array<std::uint32_t, 3>;                // sorted ascending
using Pair = std::pair<std::uint32_t, std::uint32_t>;  // first < second

//! Concatenates strings, C strings and integers (built by appending, which also keeps GCC 12's
//! -Wrestrict false positive on `"literal" + std::string&&` away).
std::string piece(const std::string& s) { return s; }
std::string piece(const char* s) { return s; }
template <std::integral I>
std::string piece(I i) {
    return std::to_string(i);
}
template <class... Parts>
std::string cat(const Parts&... parts) {
    std::string s;
    ((s += piece(parts)), ...);
    return s;
}

bool is_alive(const MeshData& data, std::size_t t) {
    if (data.removed_at.empty() || t >= data.removed_at.size()) return true;
    return data.removed_at[t] < 0;
}

bool repeats_a_vertex(const Tet& tet) {
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
            if (tet[i] == tet[j]) return true;
    return false;
}

Pair make_pair_sorted(std::uint32_t a, std::uint32_t b) { return a < b ? Pair{a, b} : Pair{b, a}; }

//! Plain union-find over 0..n-1.
class UnionFind {
   public:
    explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
    std::size_t find(std::size_t i) {
        while (parent_[i] != i) {
            parent_[i] = parent_[parent_[i]];
            i = parent_[i];
        }
        return i;
    }
    void unite(std::size_t a, std::size_t b) { parent_[find(a)] = find(b); }
    std::size_t count() {
        std::size_t roots = 0;
        for (std::size_t i = 0; i < parent_.size(); ++i)
            if (find(i) == i) ++roots;
        return roots;
    }

   private:
    std::vector<std::size_t> parent_;
};

//! Number of vertex labels two tets (or triangles) have in common.
template <std::size_t N, std::size_t M>
int common_count(const std::array<std::uint32_t, N>& x, const std::array<std::uint32_t, M>& y) {
    int n = 0;
    for (auto a : x)
        for (auto b : y)
            if (a == b) ++n;
    return n;
}

std::string tri_text(const Tri& t) {
    return cat("(", t[0], ",", t[1], ",", t[2], ")");
}
std::string pair_text(const Pair& p) {
    return cat("(", p.first, ",", p.second, ")");
}

//! Alive tets around each vertex, straight from the arrays.
struct Incidence {
    std::map<std::uint32_t, std::vector<std::uint32_t>> tets_of;        //!< well-formed tets
    std::map<std::uint32_t, std::vector<std::uint32_t>> degenerate_of;  //!< tets repeating a vertex
};

Incidence build_incidence(const MeshData& data) {
    Incidence inc;
    for (std::size_t t = 0; t < data.tets.size(); ++t) {
        if (!is_alive(data, t)) continue;
        const Tet& tet = data.tets[t];
        const auto id = static_cast<std::uint32_t>(t);
        if (repeats_a_vertex(tet)) {
            std::set<std::uint32_t> distinct(tet.begin(), tet.end());
            for (auto v : distinct) inc.degenerate_of[v].push_back(id);
        } else {
            for (auto v : tet) inc.tets_of[v].push_back(id);
        }
    }
    return inc;
}

struct LinkAnalysis {
    LinkSummary summary;
    std::vector<std::string> problems;
};

//! Builds the link of v from its (well-formed, alive) tets and checks it.
LinkAnalysis analyse_link(const MeshData& data, std::uint32_t v, const std::vector<std::uint32_t>& tets) {
    LinkAnalysis out;
    if (tets.empty()) return out;

    // Link triangles, with multiplicity.
    std::map<Tri, int> tri_count;
    for (auto t : tets) {
        Tri tri{};
        int k = 0;
        for (auto u : data.tets[t])
            if (u != v) tri[static_cast<std::size_t>(k++)] = u;
        std::sort(tri.begin(), tri.end());
        ++tri_count[tri];
    }
    std::vector<Tri> tris;
    for (const auto& [tri, n] : tri_count) {
        tris.push_back(tri);
        if (n > 1)
            out.problems.push_back(cat("link triangle ", tri_text(tri), " appears ", n, " times (duplicate tets)"));
    }

    // Link edges and link vertices, each with the (distinct) triangles containing them.
    std::map<Pair, std::vector<std::size_t>> edge_tris;
    std::map<std::uint32_t, std::vector<std::size_t>> vertex_tris;
    for (std::size_t i = 0; i < tris.size(); ++i) {
        const Tri& t = tris[i];
        edge_tris[make_pair_sorted(t[0], t[1])].push_back(i);
        edge_tris[make_pair_sorted(t[0], t[2])].push_back(i);
        edge_tris[make_pair_sorted(t[1], t[2])].push_back(i);
        for (auto u : t) vertex_tris[u].push_back(i);
    }

    int boundary_edges = 0;
    for (const auto& [e, in] : edge_tris) {
        if (in.size() == 1) ++boundary_edges;
        if (in.size() > 2)
            out.problems.push_back(cat("link edge ", pair_text(e), " in ", in.size(), " triangles"));
    }

    // Connectivity through shared edges, and (for the message only) through shared vertices.
    UnionFind by_edge(tris.size());
    for (const auto& [e, in] : edge_tris)
        for (std::size_t k = 1; k < in.size(); ++k) by_edge.unite(in[0], in[k]);
    UnionFind by_vertex(tris.size());
    for (const auto& [u, in] : vertex_tris)
        for (std::size_t k = 1; k < in.size(); ++k) by_vertex.unite(in[0], in[k]);
    const std::size_t components = by_edge.count();
    const std::size_t vertex_components = by_vertex.count();
    if (components > 1) {
        std::string why = cat("link has ", components, " components");
        if (vertex_components == 1)
            why += " (touching only at vertices)";
        else if (vertex_components < components)
            why += cat(" (", vertex_components, " when joined at shared vertices)");
        out.problems.push_back(why);
    }

    // Pinched link vertices: the triangles around w must form one fan, i.e. be connected
    // through link edges that contain w. Two distinct triangles containing w share such an
    // edge exactly when they share a second vertex.
    for (const auto& [w, in] : vertex_tris) {
        UnionFind fan(in.size());
        for (std::size_t i = 0; i < in.size(); ++i)
            for (std::size_t j = i + 1; j < in.size(); ++j)
                if (common_count(tris[in[i]], tris[in[j]]) >= 2) fan.unite(i, j);
        const std::size_t fans = fan.count();
        if (fans > 1)
            out.problems.push_back(cat("link vertex ", w, " is pinched (", fans, " fans)"));
    }

    // Euler characteristic of the link as a 2-complex of distinct simplices.
    const int nv = static_cast<int>(vertex_tris.size());
    const int ne = static_cast<int>(edge_tris.size());
    const int nf = static_cast<int>(tris.size());
    const int chi = nv - ne + nf;
    const bool has_boundary = boundary_edges > 0;
    const int expected = has_boundary ? 1 : 2;
    if (chi != expected)
        out.problems.push_back(cat("link Euler characteristic ", chi, " (expected ", expected,
                                   has_boundary ? " for a disk)" : " for a sphere)"));

    // The boundary of a disk is one simple cycle: every boundary vertex on exactly two
    // boundary edges, and the boundary edges connected.
    if (has_boundary) {
        std::map<std::uint32_t, std::size_t> index;
        std::map<std::uint32_t, int> degree;
        for (const auto& [e, in] : edge_tris) {
            if (in.size() != 1) continue;
            ++degree[e.first];
            ++degree[e.second];
        }
        for (const auto& [u, d] : degree) index.emplace(u, index.size());
        UnionFind loops(index.size());
        for (const auto& [e, in] : edge_tris)
            if (in.size() == 1) loops.unite(index[e.first], index[e.second]);
        const std::size_t pieces = loops.count();
        std::string bad_vertex;
        for (const auto& [u, d] : degree)
            if (d != 2) {
                bad_vertex = cat(", link vertex ", u, " on ", d, " boundary edges");
                break;
            }
        if (pieces != 1 || !bad_vertex.empty())
            out.problems.push_back(cat("link boundary is not a single cycle (", pieces,
                                       pieces == 1 ? " piece" : " pieces", bad_vertex, ")"));
    }

    out.summary.vertices = nv;
    out.summary.edges = ne;
    out.summary.triangles = nf;
    out.summary.boundary_edges = boundary_edges;
    out.summary.components = static_cast<int>(components);
    out.summary.kind = !out.problems.empty() ? LinkKind::other : has_boundary ? LinkKind::disk : LinkKind::sphere;
    return out;
}

//! Checks the fan of edge (a, b) given the alive well-formed tets containing both.
void check_edge_fan(const MeshData& data, const Pair& edge, const std::vector<std::uint32_t>& tets,
                    ManifoldReport& report) {
    UnionFind fan(tets.size());
    for (std::size_t i = 0; i < tets.size(); ++i)
        for (std::size_t j = i + 1; j < tets.size(); ++j)
            // Both contain a and b; a third common vertex c means the face (a, b, c) is shared.
            if (common_count(data.tets[tets[i]], data.tets[tets[j]]) >= 3) fan.unite(i, j);
    const std::size_t pieces = fan.count();
    if (pieces > 1)
        report.edges.push_back({edge.first, edge.second,
                                cat("fan of ", tets.size(), " tets falls into ", pieces, " pieces")});
}

ManifoldReport check_vertices(const MeshData& data, const Incidence& inc, const std::set<std::uint32_t>& vertices) {
    ManifoldReport report;
    std::map<Pair, std::vector<std::uint32_t>> edges;  // edges incident to the checked vertices
    for (auto v : vertices) {
        if (auto it = inc.degenerate_of.find(v); it != inc.degenerate_of.end())
            for (auto t : it->second)
                report.vertices.push_back({v, cat("in tet ", t, ", which repeats a vertex")});
        auto it = inc.tets_of.find(v);
        if (it == inc.tets_of.end()) continue;
        for (auto& why : analyse_link(data, v, it->second).problems) report.vertices.push_back({v, std::move(why)});
        for (auto t : it->second)
            for (auto u : data.tets[t])
                if (u != v) edges[make_pair_sorted(v, u)];  // collect the edge; tets filled below
    }
    // The tets of edge (a, b) are those around a that also contain b.
    for (auto& [e, tets] : edges) {
        for (auto t : inc.tets_of.at(e.first)) {
            const Tet& tet = data.tets[t];
            if (std::find(tet.begin(), tet.end(), e.second) != tet.end()) tets.push_back(t);
        }
        check_edge_fan(data, e, tets, report);
    }
    return report;
}

}  // namespace

std::string ManifoldReport::summary() const {
    std::string s;
    for (const auto& p : vertices) s += cat("vertex ", p.vertex, ": ", p.why, "\n");
    for (const auto& p : edges)
        s += cat("edge (", p.a, ",", p.b, "): ", p.why, "\n");
    return s;
}

ManifoldReport check_manifold(const MeshData& data) {
    const Incidence inc = build_incidence(data);
    std::set<std::uint32_t> vertices;
    for (const auto& [v, tets] : inc.tets_of) vertices.insert(v);
    for (const auto& [v, tets] : inc.degenerate_of) vertices.insert(v);
    return check_vertices(data, inc, vertices);
}

ManifoldReport check_manifold_around(const MeshData& data, const std::vector<std::uint32_t>& vertices) {
    const Incidence inc = build_incidence(data);
    return check_vertices(data, inc, std::set<std::uint32_t>(vertices.begin(), vertices.end()));
}

LinkSummary describe_link(const MeshData& data, std::uint32_t vertex) {
    const Incidence inc = build_incidence(data);
    auto it = inc.tets_of.find(vertex);
    const bool degenerate = inc.degenerate_of.count(vertex) > 0;
    if (it == inc.tets_of.end()) {
        LinkSummary s;
        if (degenerate) s.kind = LinkKind::other;
        return s;
    }
    LinkSummary s = analyse_link(data, vertex, it->second).summary;
    if (degenerate) s.kind = LinkKind::other;
    return s;
}

}  // namespace cautery
