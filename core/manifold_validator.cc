// The independent, brute-force manifold check. Everything here is rebuilt from the raw
// MeshData arrays with sorted std::vectors (runs of equal keys stand for map entries); nothing from
// the fast path (TetMesh, removability, solver) is used, on purpose. The vectors are per-thread
// buffers (Scratch), cleared and refilled on every use, so that the post-removal check a fuzzer
// runs after every operation allocates nothing; the logic is the same as with fresh ones. A
// verdict alone (is_manifold_after) formats nothing: a problem is put into words only for a
// report.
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
//    triangular faces that contain the edge. That is the "no pinched link vertex" test of b in
//    a's link (the tets at (a, b) are the link triangles of a at b, and two of them share a
//    face (a, b, c) exactly when the triangles share the link edge (b, c)), so the fans come
//    out of the links: each is computed once per end, not once more per edge.
//  * Tets that repeat a vertex cannot take part in a link; they are reported against each of
//    their vertices and otherwise ignored. Vertex indices are treated as plain labels (range
//    checking is the conformal validator's job).
#include "core/manifold_validator.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <set>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/text.h"

namespace cautery {
namespace {

using Tet = std::array<std::uint32_t, 4>;
using Tri = std::array<std::uint32_t, 3>;              // sorted ascending
using Pair = std::pair<std::uint32_t, std::uint32_t>;  // first < second

bool repeats_a_vertex(const Tet& tet) {
    for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
            if (tet[i] == tet[j]) return true;
    return false;
}

Pair make_pair_sorted(std::uint32_t a, std::uint32_t b) { return a < b ? Pair{a, b} : Pair{b, a}; }

//! Plain union-find over 0..n-1 (held on the stack up to kInline elements: links and fans are
//! small, and the check makes one per link and per link vertex; the inline array is left
//! uninitialised but for its first n).
class UnionFind {
   public:
    //! `spill`: where to keep more than kInline elements (a buffer of the caller's, so that
    //! repeated use allocates nothing; its contents do not matter), or a vector of its own.
    explicit UnionFind(std::size_t n, std::vector<std::size_t>* spill = nullptr)
        : n_(n), spill_(spill != nullptr ? spill : &heap_) {
        if (n > kInline) spill_->resize(n);
        std::iota(parent(), parent() + n, std::size_t{0});
    }
    UnionFind(const UnionFind&) = delete;
    UnionFind& operator=(const UnionFind&) = delete;
    std::size_t find(std::size_t i) {
        std::size_t* p = parent();
        while (p[i] != i) {
            p[i] = p[p[i]];
            i = p[i];
        }
        return i;
    }
    void unite(std::size_t a, std::size_t b) { parent()[find(a)] = find(b); }
    std::size_t count() {
        std::size_t roots = 0;
        for (std::size_t i = 0; i < n_; ++i)
            if (find(i) == i) ++roots;
        return roots;
    }

   private:
    static constexpr std::size_t kInline = 64;
    std::size_t* parent() { return n_ > kInline ? spill_->data() : inline_.data(); }
    std::size_t n_;
    std::vector<std::size_t>* spill_;
    std::array<std::size_t, kInline> inline_;  // NOLINT(cppcoreguidelines-pro-type-member-init)
    std::vector<std::size_t> heap_;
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

std::string tri_text(const Tri& t) { return cat("(", t[0], ",", t[1], ",", t[2], ")"); }
std::string pair_text(const Pair& p) { return cat("(", p.first, ",", p.second, ")"); }

//! Alive tets around each vertex, straight from the arrays: (vertex, tet) pairs sorted by
//! vertex, so the tets of v are one run.
struct Incidence {
    //! Orders (vertex, tet) entries and bare vertices by vertex, for std::equal_range.
    struct ByVertex {
        bool operator()(const std::pair<std::uint32_t, std::uint32_t>& e, std::uint32_t v) const {
            return e.first < v;
        }
        bool operator()(std::uint32_t v, const std::pair<std::uint32_t, std::uint32_t>& e) const {
            return v < e.first;
        }
    };
    std::vector<std::pair<std::uint32_t, std::uint32_t>> tets_of;  //!< well-formed tets
    std::vector<std::pair<std::uint32_t, std::uint32_t>>
        degenerate_of;  //!< tets repeating a vertex

    //! The entries of `v` in `list` (their tets in id order; empty when v has none).
    static std::span<const std::pair<std::uint32_t, std::uint32_t>> run(
        const std::vector<std::pair<std::uint32_t, std::uint32_t>>& list, std::uint32_t v) {
        const auto [lo, hi] = std::equal_range(list.begin(), list.end(), v, ByVertex{});
        return {lo, hi};
    }
    //! The tets of `v` in `list`, in id order, into `out`.
    static void tets(const std::vector<std::pair<std::uint32_t, std::uint32_t>>& list,
                     std::uint32_t v, std::vector<std::uint32_t>& out) {
        out.clear();
        for (const auto& entry : run(list, v)) out.push_back(entry.second);
    }
};

//! What the link of v says about the fan of one edge (v, w), w a link vertex: the fan of the
//! edge's tets (their link triangles, the ones containing w) and its pieces. It is the
//! pinched-link-vertex test of w in v's link, and also the edge-fan test of (v, w): two tets at
//! (v, w) share a face (v, w, x) exactly when their link triangles share the edge (w, x).
struct EdgeFan {
    std::uint32_t w;     //!< the link vertex (the edge's other end)
    std::size_t tets;    //!< alive well-formed tets holding the edge (duplicates counted)
    std::size_t pieces;  //!< edge-connected pieces of their distinct link triangles
};

constexpr std::uint32_t kNone = 0xffffffffu;

//! Buffers the check reuses from one call to the next (one set per thread), so that the
//! post-removal check allocates nothing once they have grown. Only storage: every list is
//! cleared and rebuilt from the raw arrays on every use.
struct Scratch {
    // analyse_link()
    std::vector<Tri> all, tris;
    std::vector<std::pair<std::uint64_t, std::size_t>> edge_list;
    std::vector<std::size_t> holding, first, next, uf_edge, uf_slots, uf_vertex;
    std::vector<Pair> boundary;
    std::vector<std::uint32_t> corners, verts, local_of;
    // check_vertices()
    std::vector<std::uint32_t> star;
    std::vector<EdgeFan> fans;
    // check_manifold_after(), and sort_by_vertex() for its incidence
    Incidence incidence;
    std::vector<std::uint32_t> vertices;
    std::vector<char> marked;
    std::vector<std::size_t> counts;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> sorted;
};

Scratch& scratch() {
    thread_local Scratch s;
    return s;
}

//! Sorts (vertex, tet) entries that were appended in ascending tet order: a counting sort by
//! vertex (stable, so each vertex's tets stay ascending: the same order as std::sort), unless
//! the labels are too sparse for one counter each.
//! `next` and `sorted` are its buffers (their contents do not matter).
void sort_by_vertex(std::vector<std::pair<std::uint32_t, std::uint32_t>>& entries,
                    std::vector<std::size_t>& next,
                    std::vector<std::pair<std::uint32_t, std::uint32_t>>& sorted) {
    std::uint32_t top = 0;
    for (const auto& e : entries) top = std::max(top, e.first);
    if (entries.empty() || top > 4 * entries.size() + 1024) {
        std::sort(entries.begin(), entries.end());
        return;
    }
    next.assign(std::size_t{top} + 2, 0);
    for (const auto& e : entries) ++next[std::size_t{e.first} + 1];
    for (std::size_t k = 1; k < next.size(); ++k) next[k] += next[k - 1];
    sorted.resize(entries.size());
    for (const auto& e : entries) sorted[next[e.first]++] = e;
    entries.swap(sorted);
}

//! The incidence of the alive tets of `data` for which keep(t) holds, into `inc` (`counts`
//! and `sorted`: sort_by_vertex()'s buffers).
template <class Keep>
void build_incidence(const MeshData& data, Keep keep, Incidence& inc,
                     std::vector<std::size_t>& counts,
                     std::vector<std::pair<std::uint32_t, std::uint32_t>>& sorted) {
    inc.tets_of.clear();
    inc.degenerate_of.clear();
    for (std::size_t t = 0; t < data.tets.size(); ++t) {
        if (!is_alive(data, t) || !keep(t)) continue;
        const Tet& tet = data.tets[t];
        const auto id = static_cast<std::uint32_t>(t);
        if (repeats_a_vertex(tet)) {
            const std::set<std::uint32_t> corners(tet.begin(), tet.end());
            for (auto v : corners) inc.degenerate_of.emplace_back(v, id);
        } else {
            for (auto v : tet) inc.tets_of.emplace_back(v, id);
        }
    }
    sort_by_vertex(inc.tets_of, counts, sorted);
    std::sort(inc.degenerate_of.begin(), inc.degenerate_of.end());
}

//! The incidence of every alive tet, in buffers of its own (a whole mesh's: not kept).
Incidence build_incidence(const MeshData& data) {
    Incidence inc;
    std::vector<std::size_t> counts;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> sorted;
    build_incidence(
        data, [](std::size_t) { return true; }, inc, counts, sorted);
    return inc;
}

//! The end of the run of triangles of `sorted` equal to sorted[i]. (Compared corner by corner:
//! std::array's == is a memcmp call, which libFuzzer builds intercept on every use.)
std::size_t run_end(const std::vector<Tri>& sorted, std::size_t i) {
    const Tri& t = sorted[i];
    std::size_t j = i + 1;
    while (j < sorted.size() && sorted[j][0] == t[0] && sorted[j][1] == t[1] &&
           sorted[j][2] == t[2])
        ++j;
    return j;
}

//! Where the check's findings go: into words (a report for people), or only counted (a
//! verdict: nothing is formatted and nothing allocated). The same checks run either way; a
//! finding's words are built only when there is a list to put them in.
class Findings {
   public:
    explicit Findings(std::vector<std::string>* words) : words_(words) {}
    //! One finding; `words()` gives its text, called only when the findings are put into words.
    template <class Words>
    void add(Words&& words) {
        ++count_;
        if (words_ != nullptr) words_->push_back(words());
    }
    [[nodiscard]] std::size_t count() const { return count_; }

   private:
    std::vector<std::string>* words_;
    std::size_t count_ = 0;
};

//! Builds the link of v from its (well-formed, alive) tets and checks it; appends the fan of
//! each edge (v, w) to `fans`, in ascending w. The link vertices get local numbers 0..m-1 in
//! ascending label order, so every sorted list below is in the order of the labels. Its
//! problems go to `problems` (in the order below: duplicate triangles, link edges in more than
//! two triangles, components, pinched vertices, Euler characteristic, boundary cycle).
LinkSummary analyse_link(const MeshData& data, std::uint32_t v,
                         const std::vector<std::uint32_t>& tets, std::vector<EdgeFan>& fans,
                         Findings& problems) {
    LinkSummary out;
    if (tets.empty()) return out;
    const std::size_t problems_before = problems.count();

    Scratch& s = scratch();
    // The link vertices: the other corners of the tets, each once, ascending.
    std::vector<std::uint32_t>& corners = s.corners;  // three per tet, in tet order
    corners.clear();
    for (auto t : tets)
        for (auto u : data.tets[t])
            if (u != v) corners.push_back(u);
    std::vector<std::uint32_t>& labels = s.verts;
    // Labels that index points get their local number from `local_of` (kNone for every label
    // between calls, so reset below); any other label by a binary search in `labels`.
    std::vector<std::uint32_t>& local_of = s.local_of;
    if (local_of.size() < data.points.size()) local_of.resize(data.points.size(), kNone);
    labels.clear();
    for (auto u : corners) {
        if (u < local_of.size()) {
            if (local_of[u] != kNone) continue;
            local_of[u] = 0;  // seen
        }
        labels.push_back(u);
    }
    std::sort(labels.begin(), labels.end());
    labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
    const std::size_t m = labels.size();
    for (std::size_t i = 0; i < m; ++i)
        if (labels[i] < local_of.size()) local_of[labels[i]] = static_cast<std::uint32_t>(i);
    auto local = [&](std::uint32_t u) {
        if (u < local_of.size()) return local_of[u];
        return static_cast<std::uint32_t>(std::lower_bound(labels.begin(), labels.end(), u) -
                                          labels.begin());
    };
    auto label_tri = [&](const Tri& t) { return Tri{labels[t[0]], labels[t[1]], labels[t[2]]}; };
    // How many of the tets hold each link vertex (an edge's tets, duplicates counted).
    std::vector<std::size_t>& holding = s.holding;
    holding.assign(m, 0);

    // Link triangles, with multiplicity: sorted, then each run of equal triangles is one.
    std::vector<Tri>& all = s.all;
    all.clear();
    for (std::size_t i = 0; i < corners.size(); i += 3) {
        Tri tri = {local(corners[i]), local(corners[i + 1]), local(corners[i + 2])};
        for (auto u : tri) ++holding[u];
        std::sort(tri.begin(), tri.end());
        all.push_back(tri);
    }
    for (auto u : labels)
        if (u < local_of.size()) local_of[u] = kNone;
    std::sort(all.begin(), all.end());
    std::vector<Tri>& tris = s.tris;  // distinct, ascending
    tris.clear();
    for (std::size_t i = 0, j = 0; i < all.size(); i = j) {
        j = run_end(all, i);
        tris.push_back(all[i]);
        if (j - i > 1)
            problems.add([&] {
                return cat("link triangle ", tri_text(label_tri(all[i])), " appears ", j - i,
                           " times (duplicate tets)");
            });
    }

    // Link edges, each with the (distinct) triangles containing it: a list of (edge, 4 *
    // triangle + which of the triangle's edges) in ascending edge order (a counting sort by the
    // smaller end, then a small sort inside each bucket), the edge as one key (its local ends,
    // smaller first). Triangle i's edges: 0 is (t[0], t[1]), 1 is (t[0], t[2]), 2 is (t[1], t[2]).
    std::vector<std::pair<std::uint64_t, std::size_t>>& edge_list = s.edge_list;
    {
        auto edge_key = [](std::uint32_t a, std::uint32_t b) {
            return std::uint64_t{a} << 32 | std::uint64_t{b};
        };
        std::vector<std::size_t>& bucket = s.first;  // bucket a: [bucket[a], bucket[a + 1])
        bucket.assign(m + 1, 0);
        for (const Tri& t : tris) {
            bucket[t[0] + 1] += 2;
            bucket[t[1] + 1] += 1;
        }
        for (std::size_t a = 0; a < m; ++a) bucket[a + 1] += bucket[a];
        edge_list.resize(3 * tris.size());
        std::vector<std::size_t>& next = s.next;
        next.assign(bucket.begin(), bucket.end() - 1);
        for (std::size_t i = 0; i < tris.size(); ++i) {
            const Tri& t = tris[i];
            edge_list[next[t[0]]++] = {edge_key(t[0], t[1]), 4 * i};
            edge_list[next[t[0]]++] = {edge_key(t[0], t[2]), 4 * i + 1};
            edge_list[next[t[1]]++] = {edge_key(t[1], t[2]), 4 * i + 2};
        }
        for (std::size_t a = 0; a < m; ++a)
            std::sort(edge_list.begin() + static_cast<std::ptrdiff_t>(bucket[a]),
                      edge_list.begin() + static_cast<std::ptrdiff_t>(bucket[a + 1]));
    }

    // Pinched link vertices: the triangles around w must form one fan, i.e. be connected through
    // link edges that contain w (two distinct triangles containing w share such an edge exactly
    // when they share a second vertex). Each triangle has a slot at each of its corners (slot
    // 3 i + p: triangle i at tris[i][p]); a link edge (a, b) joins the slots at a of its
    // triangles, and their slots at b. The fans at w are the pieces among w's slots.
    int boundary_edges = 0;
    int ne = 0;
    UnionFind by_edge(tris.size(), &s.uf_edge);     // connectivity through shared edges
    UnionFind slots(3 * tris.size(), &s.uf_slots);  // the fans around each link vertex
    std::vector<Pair>& boundary = s.boundary;       // edges in exactly one triangle (local ends)
    boundary.clear();
    // Where edge `which` of a triangle has its smaller and its larger end.
    static constexpr std::array<std::size_t, 3> kLowEnd = {0, 0, 1}, kHighEnd = {1, 2, 2};
    for (std::size_t i = 0, j = 0; i < edge_list.size(); i = j) {
        j = i + 1;
        while (j < edge_list.size() && edge_list[j].first == edge_list[i].first) ++j;
        const std::uint64_t key = edge_list[i].first;
        const std::size_t run = j - i;
        ++ne;
        const Pair e{static_cast<std::uint32_t>(key >> 32), static_cast<std::uint32_t>(key)};
        if (run == 1) {
            ++boundary_edges;
            boundary.push_back(e);
        }
        if (run > 2)
            problems.add([&] {
                return cat("link edge ", pair_text({labels[e.first], labels[e.second]}), " in ",
                           run, " triangles");
            });
        const std::size_t t0 = edge_list[i].second / 4, w0 = edge_list[i].second % 4;
        for (std::size_t k = i + 1; k < j; ++k) {
            const std::size_t t = edge_list[k].second / 4, w = edge_list[k].second % 4;
            by_edge.unite(t0, t);
            slots.unite(3 * t0 + kLowEnd[w0], 3 * t + kLowEnd[w]);
            slots.unite(3 * t0 + kHighEnd[w0], 3 * t + kHighEnd[w]);
        }
    }
    std::vector<std::size_t>& fans_at = s.first;  // pieces among the slots at each link vertex
    fans_at.assign(m, 0);
    std::vector<std::size_t>& slots_at = s.next;  // slots at each link vertex
    slots_at.assign(m, 0);
    for (std::size_t i = 0; i < tris.size(); ++i)
        for (std::size_t p = 0; p < 3; ++p) {
            ++slots_at[tris[i][p]];
            if (slots.find(3 * i + p) == 3 * i + p) ++fans_at[tris[i][p]];
        }
    int nv = 0;
    std::size_t pinched = 0;  // reported after the components
    for (std::size_t w = 0; w < m; ++w) {
        if (slots_at[w] == 0) continue;
        ++nv;
        fans.push_back({labels[w], holding[w], fans_at[w]});
        if (fans_at[w] > 1) ++pinched;
    }
    const std::size_t components = by_edge.count();
    if (components > 1)
        problems.add([&] {
            // Connectivity through shared vertices, for the words only: each triangle joined to
            // the first one seen at each of its corners.
            UnionFind by_vertex(tris.size(), &s.uf_vertex);
            std::vector<std::size_t>& seen = s.next;  // 1 + the first triangle at w, 0: none yet
            seen.assign(m, 0);
            for (std::size_t i = 0; i < tris.size(); ++i)
                for (auto u : tris[i]) {
                    if (seen[u] == 0)
                        seen[u] = i + 1;
                    else
                        by_vertex.unite(seen[u] - 1, i);
                }
            const std::size_t vertex_components = by_vertex.count();
            std::string why = cat("link has ", components, " components");
            if (vertex_components == 1)
                why += " (touching only at vertices)";
            else if (vertex_components < components)
                why += cat(" (", vertex_components, " when joined at shared vertices)");
            return why;
        });
    if (pinched > 0)  // (the words of the components reuse slots_at's buffer, not fans_at's)
        for (std::size_t w = 0; w < m; ++w)
            if (fans_at[w] > 1)
                problems.add([&] {
                    return cat("link vertex ", labels[w], " is pinched (", fans_at[w], " fans)");
                });

    // Euler characteristic of the link as a 2-complex of distinct simplices.
    const int nf = static_cast<int>(tris.size());
    const int chi = nv - ne + nf;
    const bool has_boundary = boundary_edges > 0;
    const int expected = has_boundary ? 1 : 2;
    if (chi != expected)
        problems.add([&] {
            return cat("link Euler characteristic ", chi, " (expected ", expected,
                       has_boundary ? " for a disk)" : " for a sphere)");
        });

    // The boundary of a disk is one simple cycle: every boundary vertex on exactly two
    // boundary edges, and the boundary edges connected.
    if (has_boundary) {
        std::vector<std::size_t>& degree = s.next;  // boundary edges at each local vertex
        degree.assign(m, 0);
        UnionFind loops(m, &s.uf_vertex);
        for (const Pair& e : boundary) {
            ++degree[e.first];
            ++degree[e.second];
            loops.unite(e.first, e.second);
        }
        std::size_t pieces = 0;
        std::size_t bad_vertex = m;  // the first on other than two boundary edges (m: none)
        for (std::size_t w = 0; w < m; ++w) {
            if (degree[w] == 0) continue;
            if (loops.find(w) == w) ++pieces;
            if (degree[w] != 2 && bad_vertex == m) bad_vertex = w;
        }
        if (pieces != 1 || bad_vertex != m)
            problems.add([&] {
                const std::string where = bad_vertex == m
                                              ? std::string()
                                              : cat(", link vertex ", labels[bad_vertex], " on ",
                                                    degree[bad_vertex], " boundary edges");
                return cat("link boundary is not a single cycle (", pieces,
                           pieces == 1 ? " piece" : " pieces", where, ")");
            });
    }

    out.vertices = nv;
    out.edges = ne;
    out.triangles = nf;
    out.boundary_edges = boundary_edges;
    out.components = static_cast<int>(components);
    out.kind = problems.count() != problems_before ? LinkKind::other
               : has_boundary                      ? LinkKind::disk
                                                   : LinkKind::sphere;
    return out;
}

//! Checks the links of `vertices` (ascending) and the fans of their edges. With a `report`,
//! every problem goes into it in words; without one (a verdict), the check stops at the first
//! problem and formats nothing. Returns whether there was none.
bool check_vertices(const MeshData& data, const Incidence& inc,
                    const std::vector<std::uint32_t>& vertices, ManifoldReport* report) {
    // The edges at a checked vertex v are (v, w) for the link vertices w of v, and their fans
    // come with v's link: each edge is reported once (from its smaller end when both ends are
    // checked), then all in ascending edge order.
    Scratch& s = scratch();
    std::vector<std::string> words;  // one vertex's link problems (a report only)
    Findings problems(report != nullptr ? &words : nullptr);
    std::vector<std::uint32_t>& star = s.star;
    std::vector<EdgeFan>& fans = s.fans;
    // `vertices` ascends, and so do both lists: each is walked once, front to back.
    std::size_t at = 0, at_degenerate = 0;
    for (auto v : vertices) {
        while (at_degenerate < inc.degenerate_of.size() &&
               inc.degenerate_of[at_degenerate].first < v)
            ++at_degenerate;
        for (; at_degenerate < inc.degenerate_of.size() &&
               inc.degenerate_of[at_degenerate].first == v;
             ++at_degenerate) {
            if (report == nullptr) return false;
            report->vertices.push_back({v, cat("in tet ", inc.degenerate_of[at_degenerate].second,
                                               ", which repeats a vertex")});
        }
        while (at < inc.tets_of.size() && inc.tets_of[at].first < v) ++at;
        star.clear();
        for (; at < inc.tets_of.size() && inc.tets_of[at].first == v; ++at)
            star.push_back(inc.tets_of[at].second);
        if (star.empty()) continue;
        fans.clear();
        (void)analyse_link(data, v, star, fans, problems);
        if (report == nullptr) {
            if (problems.count() > 0) return false;
            for (const EdgeFan& f : fans)
                if (f.pieces >= 2) return false;
            continue;
        }
        for (auto& why : words) report->vertices.push_back({v, std::move(why)});
        words.clear();
        for (const EdgeFan& f : fans) {
            if (f.pieces < 2) continue;
            if (f.w < v && std::binary_search(vertices.begin(), vertices.end(), f.w)) continue;
            const Pair edge = make_pair_sorted(v, f.w);
            report->edges.push_back(
                {edge.first, edge.second,
                 cat("fan of ", f.tets, " tets falls into ", f.pieces, " pieces")});
        }
    }
    if (report == nullptr) return true;
    std::stable_sort(report->edges.begin(), report->edges.end(),
                     [](const EdgeProblem& x, const EdgeProblem& y) {
                         return std::pair(x.a, x.b) < std::pair(y.a, y.b);
                     });
    return report->ok();
}

//! A report of every problem of `vertices` (see check_vertices).
ManifoldReport report_vertices(const MeshData& data, const Incidence& inc,
                               const std::vector<std::uint32_t>& vertices) {
    ManifoldReport report;
    (void)check_vertices(data, inc, vertices, &report);
    return report;
}

//! Sorted, without repeats.
std::vector<std::uint32_t> distinct(std::vector<std::uint32_t> v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return v;
}

}  // namespace

std::string ManifoldReport::summary() const {
    std::string s;
    for (const auto& p : vertices) s += cat("vertex ", p.vertex, ": ", p.why, "\n");
    for (const auto& p : edges) s += cat("edge (", p.a, ",", p.b, "): ", p.why, "\n");
    return s;
}

ManifoldReport check_manifold(const MeshData& data) {
    const Incidence inc = build_incidence(data);
    // Both lists are sorted by vertex: their distinct vertices, merged.
    std::vector<std::uint32_t> vertices;
    for (const auto* list : {&inc.tets_of, &inc.degenerate_of}) {
        const std::size_t mid = vertices.size();
        for (const auto& [v, t] : *list)
            if (vertices.size() == mid || vertices.back() != v) vertices.push_back(v);
        std::inplace_merge(vertices.begin(), vertices.begin() + static_cast<std::ptrdiff_t>(mid),
                           vertices.end());
    }
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    return report_vertices(data, inc, vertices);
}

ManifoldReport check_manifold_around(const MeshData& data,
                                     const std::vector<std::uint32_t>& vertices) {
    const Incidence inc = build_incidence(data);
    return report_vertices(data, inc, distinct(vertices));
}

namespace {

//! The region of check_manifold_after(): the corners of the `changed` tets into s.vertices
//! (ascending, distinct) and the incidence of the alive tets touching them into s.incidence.
void cut_region(const MeshData& data, std::span<const std::uint32_t> changed, Scratch& s) {
    std::vector<std::uint32_t>& vertices = s.vertices;
    vertices.clear();
    for (const auto t : changed) {
        if (t >= data.tets.size())
            throw std::out_of_range(cat("check_manifold_after: tet ", t, " of ", data.tets.size()));
        for (const auto v : data.tets[t]) vertices.push_back(v);
    }
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    if (vertices.empty()) {
        s.incidence.tets_of.clear();
        s.incidence.degenerate_of.clear();
        return;
    }
    // The region: the alive tets with a corner among `vertices` (marks for labels that index
    // points, a binary search for any other label), in their original ids. The marks are all
    // clear between calls.
    std::vector<char>& marked = s.marked;
    if (marked.size() < data.points.size()) marked.resize(data.points.size(), 0);
    const std::size_t points = data.points.size();
    for (const auto v : vertices)
        if (v < points) marked[v] = 1;
    const auto touched = [&](std::uint32_t v) {
        return v < points ? marked[v] != 0
                          : std::binary_search(vertices.begin(), vertices.end(), v);
    };
    build_incidence(
        data,
        [&](std::size_t t) {
            const Tet& tet = data.tets[t];
            return touched(tet[0]) || touched(tet[1]) || touched(tet[2]) || touched(tet[3]);
        },
        s.incidence, s.counts, s.sorted);
    for (const auto v : vertices)
        if (v < points) marked[v] = 0;
}

}  // namespace

ManifoldReport check_manifold_after(const MeshData& data, std::span<const std::uint32_t> changed) {
    Scratch& s = scratch();
    cut_region(data, changed, s);
    return report_vertices(data, s.incidence, s.vertices);
}

bool is_manifold_after(const MeshData& data, std::span<const std::uint32_t> changed) {
    Scratch& s = scratch();
    cut_region(data, changed, s);
    return check_vertices(data, s.incidence, s.vertices, nullptr);
}

LinkSummary describe_link(const MeshData& data, std::uint32_t vertex) {
    const Incidence inc = build_incidence(data);
    std::vector<std::uint32_t> star;
    Incidence::tets(inc.tets_of, vertex, star);
    const bool degenerate = !Incidence::run(inc.degenerate_of, vertex).empty();
    if (star.empty()) {
        LinkSummary s;
        if (degenerate) s.kind = LinkKind::other;
        return s;
    }
    std::vector<EdgeFan> fans;
    std::vector<std::string> problems;
    Findings findings(&problems);
    LinkSummary s = analyse_link(data, vertex, star, fans, findings);
    if (degenerate) s.kind = LinkKind::other;
    return s;
}

}  // namespace cautery
