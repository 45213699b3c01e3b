// The independent, brute-force manifold check. Everything here is rebuilt from the raw
// MeshData arrays with plain std::vectors (sorted lists whose runs of equal keys stand for map
// entries; in a link, its vertices numbered 0..m-1, lists of edges per vertex and union-finds);
// nothing from the fast path (TetMesh, removability, solver) is used, on purpose. The vectors
// are per-thread buffers (Scratch), cleared and refilled on every use, so that the post-removal
// check a fuzzer runs after every operation allocates nothing; the logic is the same as with
// fresh ones. A verdict alone (is_manifold_after) formats nothing: a problem is put into words
// only for a report.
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
#include <bit>
#include <cstddef>
#include <cstdint>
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

//! Plain union-find in a caller's buffer `parent` (each element its own root when added):
//! the root of i, halving the path on the way.
[[gnu::always_inline]] inline std::uint32_t find_root(std::uint32_t* parent, std::uint32_t i) {
    while (parent[i] != i) {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    return i;
}

//! Joins the sets of a and b; whether they were two (the number of sets is the number of
//! elements less the joins that returned true).
[[gnu::always_inline]] inline bool join(std::uint32_t* parent, std::uint32_t a, std::uint32_t b) {
    a = find_root(parent, a);
    b = find_root(parent, b);
    if (a == b) return false;
    parent[a] = b;
    return true;
}

//! Grows `v` to at least n elements (never shrinks it: what is kept is overwritten before use,
//! and growing only once keeps repeated use from zero-filling again).
template <class T>
T* at_least(std::vector<T>& v, std::size_t n) {
    if (v.size() < n) v.resize(n);
    return v.data();
}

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

//! One link vertex of analyse_link() (by its local number).
struct LinkVertex {
    std::uint32_t copies;     //!< tets holding it beyond one per distinct triangle (duplicates)
    std::uint32_t edges;      //!< its first link edge towards a larger local number (kNone: none)
    std::uint32_t triangles;  //!< distinct link triangles at it (its slots)
    std::uint32_t joined;     //!< joins among its slots (its fans: triangles - joined)
    std::uint32_t boundary;   //!< boundary edges at it
};

//! One link edge (a, b) of analyse_link(), local ends a < b: the distinct link triangles
//! holding it are counted and joined to the first one.
struct LinkEdge {
    std::uint32_t a, b;
    std::uint32_t next;       //!< the next edge of a towards a larger number (kNone: last)
    std::uint32_t triangles;  //!< distinct link triangles holding it
    std::uint32_t first;      //!< 4 * the first of them + which of its edges this is
    std::uint32_t lowest;     //!< the latest distinct triangle whose two smaller corners are
                              //!< (a, b) (kNone: none), chained through LinkTriangle::same_low
};

//! One distinct link triangle of analyse_link() (local corners, ascending).
struct LinkTriangle {
    Tri t;
    std::uint32_t same_low;  //!< the previous triangle with the same two smaller corners
    std::uint32_t copies;    //!< tets giving it (more than one: duplicate tets)
};

//! Buffers the check reuses from one call to the next (one set per thread), so that the
//! post-removal check allocates nothing once they have grown. Only storage: every list is
//! cleared and rebuilt from the raw arrays on every use.
struct Scratch {
    // analyse_link()
    std::vector<LinkVertex> lv;
    std::vector<LinkEdge> le;
    std::vector<LinkTriangle> lt;
    std::vector<std::uint32_t> uf_triangles, uf_slots, uf_vertices, seen, listed, boundary;
    std::vector<std::uint32_t> verts, local_of;
    // check_vertices()
    std::vector<EdgeFan> fans;
    // check_manifold_after(), and sort_by_vertex() for its incidence
    Incidence incidence;
    std::vector<std::uint32_t> vertices, marked, touching;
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

//! Builds the link of v from its (well-formed, alive) tets, the second members of `star`, and
//! checks it; appends the fan of each edge (v, w) to `fans` (one per link vertex w, in no
//! particular order). Its problems go to `problems` (in the order below: duplicate triangles,
//! link edges in more than two triangles, components, pinched vertices, Euler characteristic,
//! boundary cycle; each kind in ascending label order of its simplices).
LinkSummary analyse_link(const MeshData& data, std::uint32_t v,
                         std::span<const std::pair<std::uint32_t, std::uint32_t>> star,
                         std::vector<EdgeFan>& fans, Findings& problems) {
    LinkSummary out;
    if (star.empty()) return out;
    const std::size_t problems_before = problems.count();

    Scratch& s = scratch();
    // The link vertices: the other corners of the tets, numbered 0..m-1 in the order the tets
    // show them (what is reported in label order is sorted for the words). Labels that index
    // points get their local number from `local_of` (kNone for every label between calls, so
    // reset below); any other label by a search among `labels`.
    std::vector<std::uint32_t>& local_of = s.local_of;
    if (local_of.size() < data.points.size()) local_of.resize(data.points.size(), kNone);
    const std::size_t indexed = local_of.size();
    std::uint32_t* const labels = at_least(s.verts, 3 * star.size());
    LinkVertex* const lv = at_least(s.lv, 3 * star.size());
    std::uint32_t m = 0;
    auto local = [&](std::uint32_t u) {
        std::uint32_t w = m;
        if (u < indexed) {
            if (local_of[u] != kNone) return local_of[u];
            local_of[u] = w;
        } else {
            for (std::uint32_t k = 0; k < m; ++k)
                if (labels[k] == u) return k;
        }
        labels[w] = u;
        lv[w] = {0, kNone, 0, 0, 0};
        ++m;
        return w;
    };
    // Words in label order: a triangle's or an edge's labels, ascending.
    auto label_tri = [&](const Tri& t) {
        Tri l = {labels[t[0]], labels[t[1]], labels[t[2]]};
        std::sort(l.begin(), l.end());
        return l;
    };
    auto label_pair = [&](std::uint32_t a, std::uint32_t b) {
        return make_pair_sorted(labels[a], labels[b]);
    };

    // Link triangles, distinct, and link edges, each with the distinct triangles holding it.
    // The edges of a vertex a towards larger numbers are a list from lv[a].edges, walked to find
    // (a, b) (a link vertex has a few). A triangle (a, b, c) repeats an earlier one exactly when
    // that one's two smaller corners are (a, b) too and its third is c: the list of such
    // triangles hangs from the edge (a, b). Triangle i's edges: 0 is (t[0], t[1]), 1 is (t[0],
    // t[2]), 2 is (t[1], t[2]). Pinched link vertices: the triangles around w must form one fan,
    // i.e. be connected through link edges that contain w (two distinct triangles containing w
    // share such an edge exactly when they share a second vertex). Each triangle has a slot at
    // each of its corners (slot 3 i + p: triangle i at t[p]); a link edge (a, b) joins the slots
    // at a of its triangles, and their slots at b. The fans at w are the pieces among w's slots.
    LinkEdge* const le = at_least(s.le, 3 * star.size());
    LinkTriangle* const lt = at_least(s.lt, star.size());
    std::uint32_t* const by_edge = at_least(s.uf_triangles, star.size());  // through shared edges
    std::uint32_t* const slots = at_least(s.uf_slots, 3 * star.size());  // the fans at each vertex
    std::uint32_t nf = 0, ne = 0, joined_by_edge = 0;
    bool repeated = false;
    auto edge = [&](std::uint32_t a, std::uint32_t b) {
        for (std::uint32_t e = lv[a].edges; e != kNone; e = le[e].next)
            if (le[e].b == b) return e;
        le[ne] = {a, b, lv[a].edges, 0, kNone, kNone};
        lv[a].edges = ne;
        return ne++;
    };
    // Where edge `which` of a triangle has its smaller and its larger end.
    static constexpr std::array<std::uint32_t, 3> kLowEnd = {0, 0, 1}, kHighEnd = {1, 2, 2};
    for (const auto& entry : star) {
        Tri t{};
        std::size_t k = 0;
        for (auto u : data.tets[entry.second])
            if (u != v) t[k++] = local(u);  // (a well-formed tet of v has three other corners)
        if (t[0] > t[1]) std::swap(t[0], t[1]);
        if (t[1] > t[2]) std::swap(t[1], t[2]);
        if (t[0] > t[1]) std::swap(t[0], t[1]);
        const std::uint32_t low = edge(t[0], t[1]);
        std::uint32_t same = le[low].lowest;
        while (same != kNone && lt[same].t[2] != t[2]) same = lt[same].same_low;
        if (same != kNone) {
            ++lt[same].copies;
            for (auto u : t) ++lv[u].copies;
            repeated = true;
            continue;
        }
        const std::uint32_t i = nf++;
        lt[i] = {t, le[low].lowest, 1};
        le[low].lowest = i;
        by_edge[i] = i;
        for (std::uint32_t p = 0; p < 3; ++p) {
            slots[3 * i + p] = 3 * i + p;
            ++lv[t[p]].triangles;
        }
        const std::array<std::uint32_t, 3> held = {low, edge(t[0], t[2]), edge(t[1], t[2])};
        for (std::uint32_t which = 0; which < 3; ++which) {
            LinkEdge& d = le[held[which]];
            if (d.triangles++ == 0) {
                d.first = 4 * i + which;
                continue;
            }
            const std::uint32_t t0 = d.first / 4, w0 = d.first % 4;
            if (join(by_edge, t0, i)) ++joined_by_edge;
            if (join(slots, 3 * t0 + kLowEnd[w0], 3 * i + kLowEnd[which])) ++lv[d.a].joined;
            if (join(slots, 3 * t0 + kHighEnd[w0], 3 * i + kHighEnd[which])) ++lv[d.b].joined;
        }
    }
    // (Listed in ascending label order of their simplices, for the words.)
    std::vector<std::uint32_t>& listed = s.listed;
    if (repeated) {
        listed.clear();
        for (std::uint32_t i = 0; i < nf; ++i)
            if (lt[i].copies > 1) listed.push_back(i);
        std::sort(listed.begin(), listed.end(), [&](std::uint32_t x, std::uint32_t y) {
            return label_tri(lt[x].t) < label_tri(lt[y].t);
        });
        for (auto i : listed)
            problems.add([&] {
                return cat("link triangle ", tri_text(label_tri(lt[i].t)), " appears ",
                           lt[i].copies, " times (duplicate tets)");
            });
    }
    int boundary_edges = 0;
    std::uint32_t* const boundary = at_least(s.boundary, ne);  // the edges in one triangle
    bool crowded = false;                                      // an edge in more than two triangles
    for (std::uint32_t e = 0; e < ne; ++e) {
        if (le[e].triangles > 2) crowded = true;
        if (le[e].triangles != 1) continue;
        boundary[boundary_edges++] = e;
        ++lv[le[e].a].boundary;
        ++lv[le[e].b].boundary;
    }
    if (crowded) {
        listed.clear();
        for (std::uint32_t e = 0; e < ne; ++e)
            if (le[e].triangles > 2) listed.push_back(e);
        std::sort(listed.begin(), listed.end(), [&](std::uint32_t x, std::uint32_t y) {
            return label_pair(le[x].a, le[x].b) < label_pair(le[y].a, le[y].b);
        });
        for (auto e : listed)
            problems.add([&] {
                return cat("link edge ", pair_text(label_pair(le[e].a, le[e].b)), " in ",
                           le[e].triangles, " triangles");
            });
    }
    int nv = 0;
    std::size_t pinched = 0;  // reported after the components
    for (std::size_t w = 0; w < m; ++w) {
        if (lv[w].triangles == 0) continue;
        ++nv;
        const std::uint32_t fans_at = lv[w].triangles - lv[w].joined;
        fans.push_back({labels[w], lv[w].triangles + lv[w].copies, fans_at});
        if (fans_at > 1) ++pinched;
    }
    const std::size_t components = nf - joined_by_edge;
    if (components > 1)
        problems.add([&] {
            // Connectivity through shared vertices, for the words only: each triangle joined to
            // the first one seen at each of its corners.
            std::uint32_t* const by_vertex = at_least(s.uf_vertices, nf);
            std::uint32_t* const seen = at_least(s.seen, m);  // 1 + the first triangle at w
            std::fill(seen, seen + m, 0);
            std::uint32_t joined = 0;
            for (std::uint32_t i = 0; i < nf; ++i) {
                by_vertex[i] = i;
                for (auto u : lt[i].t) {
                    if (seen[u] == 0)
                        seen[u] = i + 1;
                    else if (join(by_vertex, seen[u] - 1, i))
                        ++joined;
                }
            }
            const std::size_t vertex_components = nf - joined;
            std::string why = cat("link has ", components, " components");
            if (vertex_components == 1)
                why += " (touching only at vertices)";
            else if (vertex_components < components)
                why += cat(" (", vertex_components, " when joined at shared vertices)");
            return why;
        });
    if (pinched > 0) {
        listed.clear();
        for (std::uint32_t w = 0; w < m; ++w)
            if (lv[w].triangles - lv[w].joined > 1) listed.push_back(w);
        std::sort(listed.begin(), listed.end(),
                  [&](std::uint32_t x, std::uint32_t y) { return labels[x] < labels[y]; });
        for (auto w : listed)
            problems.add([&] {
                return cat("link vertex ", labels[w], " is pinched (",
                           lv[w].triangles - lv[w].joined, " fans)");
            });
    }

    // Euler characteristic of the link as a 2-complex of distinct simplices.
    const int chi = nv - static_cast<int>(ne) + static_cast<int>(nf);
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
        std::uint32_t* const loops = at_least(s.uf_vertices, m);
        for (std::uint32_t w = 0; w < m; ++w) loops[w] = w;
        std::size_t on_boundary = 0, joined = 0;  // pieces: the vertices less the joins
        for (int k = 0; k < boundary_edges; ++k)
            if (join(loops, le[boundary[k]].a, le[boundary[k]].b)) ++joined;
        std::uint32_t bad_vertex = m;  // the smallest label on other than two boundary edges
        for (std::uint32_t w = 0; w < m; ++w) {
            if (lv[w].boundary == 0) continue;
            ++on_boundary;
            if (lv[w].boundary != 2 && (bad_vertex == m || labels[w] < labels[bad_vertex]))
                bad_vertex = w;
        }
        const std::size_t pieces = on_boundary - joined;
        if (pieces != 1 || bad_vertex != m)
            problems.add([&] {
                const std::string where = bad_vertex == m
                                              ? std::string()
                                              : cat(", link vertex ", labels[bad_vertex], " on ",
                                                    lv[bad_vertex].boundary, " boundary edges");
                return cat("link boundary is not a single cycle (", pieces,
                           pieces == 1 ? " piece" : " pieces", where, ")");
            });
    }

    out.vertices = nv;
    out.edges = static_cast<int>(ne);
    out.triangles = static_cast<int>(nf);
    out.boundary_edges = boundary_edges;
    out.components = static_cast<int>(components);
    out.kind = problems.count() != problems_before ? LinkKind::other
               : has_boundary                      ? LinkKind::disk
                                                   : LinkKind::sphere;
    for (std::uint32_t w = 0; w < m; ++w)
        if (labels[w] < indexed) local_of[labels[w]] = kNone;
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
        const std::size_t from = at;
        while (at < inc.tets_of.size() && inc.tets_of[at].first == v) ++at;
        if (at == from) continue;
        fans.clear();
        (void)analyse_link(data, v, std::span(inc.tets_of).subspan(from, at - from), fans,
                           problems);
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
//! (ascending, distinct) and, into s.incidence, the alive tets with a corner among them, listed
//! at those corners only (check_vertices() reads no other vertex's entries).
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
    Incidence& inc = s.incidence;
    inc.tets_of.clear();
    inc.degenerate_of.clear();
    if (vertices.empty()) return;
    // Each label's place among `vertices`, plus one (0: not in the region): marks for the
    // labels below `cap`, the number of points rounded up to a power of two (all clear between
    // calls), a binary search for any other label. A tet's four labels are all below `cap`
    // exactly when their bitwise or is: then its marks are read without a test each.
    const std::size_t cap = std::bit_ceil(std::max<std::size_t>(data.points.size(), 1));
    std::uint32_t* const marked = at_least(s.marked, cap);
    for (std::size_t k = 0; k < vertices.size(); ++k)
        if (vertices[k] < cap) marked[vertices[k]] = static_cast<std::uint32_t>(k + 1);
    const bool beyond = vertices.back() >= cap;  // a region label without a mark
    const auto place = [&](std::uint32_t u) -> std::uint32_t {
        if (u < cap) return marked[u];
        if (!beyond) return 0;
        const auto it = std::lower_bound(vertices.begin(), vertices.end(), u);
        return it != vertices.end() && *it == u
                   ? static_cast<std::uint32_t>(it - vertices.begin()) + 1
                   : 0;
    };
    // The tets with a corner in the region, in tet order (every tet is written at the end of
    // the list, and the list grows past it when it has such a corner).
    const Tet* const tets = data.tets.data();
    const std::size_t count = data.tets.size();
    std::uint32_t* const touching = at_least(s.touching, count + 1);
    std::size_t touched = 0;
    for (std::size_t t = 0; t < count; ++t) {
        const Tet& tet = tets[t];
        const std::uint32_t hit =
            (tet[0] | tet[1] | tet[2] | tet[3]) < cap
                ? marked[tet[0]] | marked[tet[1]] | marked[tet[2]] | marked[tet[3]]
                : place(tet[0]) | place(tet[1]) | place(tet[2]) | place(tet[3]);
        touching[touched] = static_cast<std::uint32_t>(t);
        touched += hit != 0 ? 1 : 0;
    }
    // Their (place, tet) entries at the region's vertices, the alive well-formed ones, then a
    // counting sort by place (stable: each vertex's tets stay ascending).
    std::pair<std::uint32_t, std::uint32_t>* const found = at_least(s.sorted, 4 * touched);
    std::size_t entries = 0;
    for (std::size_t k = 0; k < touched; ++k) {
        const std::uint32_t id = touching[k];
        if (!is_alive(data, id)) continue;
        const Tet& tet = tets[id];
        const std::array at =
            (tet[0] | tet[1] | tet[2] | tet[3]) < cap
                ? std::array{marked[tet[0]], marked[tet[1]], marked[tet[2]], marked[tet[3]]}
                : std::array{place(tet[0]), place(tet[1]), place(tet[2]), place(tet[3])};
        if (repeats_a_vertex(tet)) {
            const std::set<std::uint32_t> corners(tet.begin(), tet.end());
            for (auto u : corners)
                if (place(u) != 0) inc.degenerate_of.emplace_back(u, id);
        } else {
            for (auto p : at)
                if (p != 0) found[entries++] = {p, id};
        }
    }
    std::sort(inc.degenerate_of.begin(), inc.degenerate_of.end());
    std::vector<std::size_t>& next = s.counts;  // where the entries of place p go next
    next.assign(vertices.size() + 1, 0);
    for (std::size_t k = 0; k < entries; ++k) ++next[found[k].first];
    for (std::size_t p = 1; p < next.size(); ++p) next[p] += next[p - 1];
    inc.tets_of.resize(entries);
    for (std::size_t k = 0; k < entries; ++k)
        inc.tets_of[next[found[k].first - 1]++] = {vertices[found[k].first - 1], found[k].second};
    for (const auto v : vertices)
        if (v < cap) marked[v] = 0;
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
    const auto star = Incidence::run(inc.tets_of, vertex);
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
