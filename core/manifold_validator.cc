// The independent, brute-force manifold check. Everything here is rebuilt from the raw
// MeshData arrays with plain std::vectors (sorted lists whose runs of equal keys stand for map
// entries; in a link, its vertices numbered 0..m-1, lists of edges per vertex and union-finds);
// nothing from the fast path (TetMesh, removability, solver) is used, on purpose. The vectors
// are per-thread buffers (Scratch), cleared and refilled on every use, so that the post-removal
// check a fuzzer runs after every operation allocates nothing; the logic is the same as with
// fresh ones. The one thing kept from a call to the next is the tets around each label, with
// the tet list they were built from: compared in full with the list a call is given, and built
// again when it differs. A verdict alone (is_manifold_after) formats nothing: a problem is put
// into words only for a report, and it stops at its first problem.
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
#include <cstring>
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
using Tri = std::array<std::uint32_t, 3>;               // sorted ascending
using Pair = std::pair<std::uint32_t, std::uint32_t>;   // first < second
using Entry = std::pair<std::uint32_t, std::uint32_t>;  // (vertex, tet) of an incidence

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

//! An incidence's two lists as check_vertices() reads them (an Incidence's, or the region's
//! of check_manifold_after(), which lives in per-thread buffers).
struct Lists {
    std::span<const Entry> tets_of, degenerate_of;
    explicit Lists(const Incidence& inc) : tets_of(inc.tets_of), degenerate_of(inc.degenerate_of) {}
    Lists(std::span<const Entry> tets, std::span<const Entry> degenerate)
        : tets_of(tets), degenerate_of(degenerate) {}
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

//! Every tet at every label of a mesh's tet list (alive or dead, well-formed or not), built
//! from the list and kept with a copy of it: check_manifold_after() compares the copy with
//! data.tets in full on every call (one pass over the tets, label for label) and rebuilds it
//! when they differ, so it never answers for other tets than those it is given, whatever
//! storage they are in. Whether a tet is alive is read from data.removed_at on every use.
class TetStars {
   public:
    //! Makes these the stars of `tets` (nothing to do when they are already).
    void update(std::span<const Tet> tets) {
        if (built_ && tets.size() == copy_.size() &&
            (tets.empty() || std::memcmp(tets.data(), copy_.data(), tets.size_bytes()) == 0))
            return;
        build(tets);
    }
    //! The tets with label u among their corners, ascending (each once).
    [[nodiscard]] std::span<const std::uint32_t> of(std::uint32_t u) const {
        std::size_t k = 0;
        if (dense_) {
            if (u >= first_.size() - 1) return {};
            k = u;
        } else {
            const auto it = std::lower_bound(keys_.begin(), keys_.end(), u);
            if (it == keys_.end() || *it != u) return {};
            k = static_cast<std::size_t>(it - keys_.begin());
        }
        return std::span(star_).subspan(first_[k], first_[k + 1] - first_[k]);
    }
    //! Whether tet t (of those given) repeats a vertex.
    [[nodiscard]] bool repeats(std::uint32_t t) const { return repeats_[t] != 0; }

   private:
    void build(std::span<const Tet> tets) {
        built_ = false;  // (until it is)
        copy_.assign(tets.begin(), tets.end());
        repeats_.resize(tets.size());
        std::uint32_t top = 0;
        for (std::size_t t = 0; t < tets.size(); ++t) {
            const Tet& tet = tets[t];
            top = std::max({top, tet[0], tet[1], tet[2], tet[3]});
            repeats_[t] = repeats_a_vertex(tet) ? 1 : 0;
        }
        // Labels index the offsets directly unless they are too sparse for one counter each;
        // then their rank among the distinct labels does.
        dense_ = std::size_t{top} <= 4 * tets.size() + 1024;
        keys_.clear();
        if (!dense_) {
            for (const Tet& tet : tets) keys_.insert(keys_.end(), tet.begin(), tet.end());
            std::sort(keys_.begin(), keys_.end());
            keys_.erase(std::unique(keys_.begin(), keys_.end()), keys_.end());
        }
        const auto index = [&](std::uint32_t u) {
            return dense_ ? std::size_t{u}
                          : static_cast<std::size_t>(
                                std::lower_bound(keys_.begin(), keys_.end(), u) - keys_.begin());
        };
        // A counting sort of (label, tet) over each tet's distinct corners, in tet order.
        first_.assign((dense_ ? std::size_t{top} + 1 : keys_.size()) + 1, 0);
        std::size_t* const first = first_.data();
        const auto distinct = [&](const Tet& tet, int i) {
            return std::find(tet.begin(), tet.begin() + i, tet[i]) == tet.begin() + i;
        };
        for (std::size_t t = 0; t < tets.size(); ++t) {
            const Tet& tet = tets[t];
            if (dense_ && repeats_[t] == 0) {
                for (auto u : tet) ++first[std::size_t{u} + 1];
                continue;
            }
            for (int i = 0; i < 4; ++i)
                if (distinct(tet, i)) ++first[index(tet[i]) + 1];
        }
        for (std::size_t k = 1; k < first_.size(); ++k) first[k] += first[k - 1];
        star_.resize(first_.back());
        std::uint32_t* const star = star_.data();
        next_.assign(first_.begin(), first_.end() - 1);
        std::size_t* const next = next_.data();
        for (std::size_t t = 0; t < tets.size(); ++t) {
            const Tet& tet = tets[t];
            const auto id = static_cast<std::uint32_t>(t);
            if (dense_ && repeats_[t] == 0) {
                for (auto u : tet) star[next[u]++] = id;
                continue;
            }
            for (int i = 0; i < 4; ++i)
                if (distinct(tet, i)) star[next[index(tet[i])]++] = id;
        }
        built_ = true;
    }

    bool built_ = false;
    bool dense_ = true;
    std::vector<Tet> copy_;              //!< the tets these are the stars of
    std::vector<std::uint8_t> repeats_;  //!< per tet: 1 when it repeats a vertex
    std::vector<std::uint32_t> keys_;    //!< sparse labels: the distinct ones, ascending
    //! label (index) k's tets: star_[first_[k]..first_[k+1]); next_: the counting sort's
    std::vector<std::size_t> first_, next_;
    std::vector<std::uint32_t> star_;
};

//! Buffers the check reuses from one call to the next (one set per thread), so that the
//! post-removal check allocates nothing once they have grown. Only storage: every list is
//! cleared and rebuilt from the raw arrays on every use, but for the stars of the tets, which
//! are kept as long as the tets they were built from are the ones given (see TetStars).
struct Scratch {
    // analyse_link()
    std::vector<LinkVertex> lv;
    std::vector<LinkEdge> le;
    std::vector<LinkTriangle> lt;
    std::vector<std::uint32_t> uf_triangles, uf_slots, uf_vertices, uf_loops, seen, listed;
    std::vector<std::uint32_t> verts, local_of;
    // check_vertices()
    std::vector<EdgeFan> fans;
    // check_manifold_after()'s region (cut_region()): the stars of the last tets it was given,
    // its vertices and its lists.
    TetStars stars;
    std::vector<std::uint32_t> vertices;
    std::vector<Entry> region, degenerate;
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
//! finding's words are built only when there is a list to put them in, and a verdict stops at
//! its first finding (analyse_link() returns as soon as one is made).
class Findings {
   public:
    explicit Findings(std::vector<std::string>* words) : words_(words) {}
    //! One finding; `words()` gives its text, called only when the findings are put into words.
    template <class Words>
    void add(Words&& words) {
        ++count_;
        if (words_ != nullptr) words_->push_back(words());
    }
    //! A finding of a verdict (no words are wanted).
    void add() { ++count_; }
    [[nodiscard]] std::size_t count() const { return count_; }
    //! Whether only a verdict is wanted: then the first finding settles it.
    [[nodiscard]] bool verdict() const { return words_ == nullptr; }

   private:
    std::vector<std::string>* words_;
    std::size_t count_ = 0;
};

//! Builds the link of v from its (well-formed, alive) tets, the second members of `star`, and
//! checks it; appends the fan of each edge (v, w) to `fans` (one per link vertex w, in no
//! particular order) when `fans` is given. Its problems go to `problems` (in the order below:
//! duplicate triangles, link edges in more than two triangles, components, pinched vertices,
//! Euler characteristic, boundary cycle; each kind in ascending label order of its simplices).
//! For a verdict (problems.verdict()) it returns at the first problem it finds, in whatever
//! order the checks come to one, with the summary's counts unset.
LinkSummary analyse_link(const MeshData& data, std::uint32_t v,
                         std::span<const std::pair<std::uint32_t, std::uint32_t>> star,
                         std::vector<EdgeFan>* fans, Findings& problems) {
    LinkSummary out;
    if (star.empty()) return out;
    const std::size_t problems_before = problems.count();
    const bool verdict = problems.verdict();

    Scratch& s = scratch();
    // The link vertices: the other corners of the tets, numbered 0..m-1 in the order the tets
    // show them (what is reported in label order is sorted for the words). Labels that index
    // points get their local number from `local_of` (kNone for every label between calls, so
    // reset by release() before any return); any other label by a search among `labels`.
    std::vector<std::uint32_t>& local_of = s.local_of;
    if (local_of.size() < data.points.size()) local_of.resize(data.points.size(), kNone);
    const std::size_t indexed = local_of.size();
    std::uint32_t* const labels = at_least(s.verts, 3 * star.size());
    LinkVertex* const lv = at_least(s.lv, 3 * star.size());
    std::uint32_t m = 0;
    auto local = [&](std::uint32_t u) __attribute__((always_inline)) {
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
    auto release = [&] {
        for (std::uint32_t w = 0; w < m; ++w)
            if (labels[w] < indexed) local_of[labels[w]] = kNone;
    };
    // A verdict's first problem: nothing more to learn (once the local numbers are released).
    auto settled = [&] {
        problems.add();
        out.kind = LinkKind::other;
        return out;
    };
    auto stop = [&] {
        release();
        return settled();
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
    auto edge = [&](std::uint32_t a, std::uint32_t b) __attribute__((always_inline)) {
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
            if (verdict) return stop();  // a duplicate triangle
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
            if (verdict && d.triangles > 2) return stop();  // a link edge in three triangles
            const std::uint32_t t0 = d.first / 4, w0 = d.first % 4;
            if (join(by_edge, t0, i)) ++joined_by_edge;
            if (join(slots, 3 * t0 + kLowEnd[w0], 3 * i + kLowEnd[which])) ++lv[d.a].joined;
            if (join(slots, 3 * t0 + kHighEnd[w0], 3 * i + kHighEnd[which])) ++lv[d.b].joined;
        }
    }
    // The boundary edges (in one triangle), each end counting them, joined in the union-find
    // of the boundary cycle check (over the link vertices).
    int boundary_edges = 0;
    std::size_t joined = 0;  // boundary pieces: the vertices on it less these joins
    std::uint32_t* const loops = at_least(s.uf_loops, m);
    for (std::uint32_t w = 0; w < m; ++w) loops[w] = w;
    bool crowded = false;  // an edge in more than two triangles
    for (std::uint32_t e = 0; e < ne; ++e) {
        const LinkEdge& d = le[e];
        if (d.triangles > 2) crowded = true;
        if (d.triangles != 1) continue;
        ++boundary_edges;
        ++lv[d.a].boundary;
        ++lv[d.b].boundary;
        if (join(loops, d.a, d.b)) ++joined;
    }
    // Every link vertex is a corner of a distinct triangle (a duplicate repeats the corners of
    // one): the link has m vertices.
    const int nv = static_cast<int>(m);
    const std::size_t components = nf - joined_by_edge;
    // Euler characteristic of the link as a 2-complex of distinct simplices.
    const int chi = nv - static_cast<int>(ne) + static_cast<int>(nf);
    const bool has_boundary = boundary_edges > 0;
    const int expected = has_boundary ? 1 : 2;
    if (verdict && (components > 1 || chi != expected)) return stop();
    // Per link vertex: its fans (the edge (v, w)'s fan, and whether w is pinched), its boundary
    // edges; then its local number is released.
    std::size_t pinched = 0, on_boundary = 0;
    std::uint32_t bad_vertex = m;  // the smallest label on other than two boundary edges
    for (std::uint32_t w = 0; w < m; ++w) {
        const LinkVertex& x = lv[w];
        const std::uint32_t fans_at = x.triangles - x.joined;
        if (fans != nullptr) fans->push_back({labels[w], x.triangles + x.copies, fans_at});
        if (fans_at > 1) ++pinched;
        if (x.boundary != 0) {
            ++on_boundary;
            if (x.boundary != 2 && (bad_vertex == m || labels[w] < labels[bad_vertex]))
                bad_vertex = w;
        }
        if (labels[w] < indexed) local_of[labels[w]] = kNone;
    }
    if (verdict && (pinched > 0 || bad_vertex != m)) return settled();
    // The boundary of a disk is one simple cycle: every boundary vertex on exactly two
    // boundary edges, and the boundary edges connected (joined above).
    const std::size_t pieces = on_boundary - joined;
    if (verdict && has_boundary && pieces != 1) return settled();

    // The words, kind by kind (listed in ascending label order of their simplices).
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
    if (components > 1)
        problems.add([&] {
            // Connectivity through shared vertices, for the words only: each triangle joined to
            // the first one seen at each of its corners.
            std::uint32_t* const by_vertex = at_least(s.uf_vertices, nf);
            std::uint32_t* const seen = at_least(s.seen, m);
            std::fill(seen, seen + m, 0);  // 1 + the first triangle at w
            std::uint32_t joined_at_vertices = 0;
            for (std::uint32_t i = 0; i < nf; ++i) {
                by_vertex[i] = i;
                for (auto u : lt[i].t) {
                    if (seen[u] == 0)
                        seen[u] = i + 1;
                    else if (join(by_vertex, seen[u] - 1, i))
                        ++joined_at_vertices;
                }
            }
            const std::size_t vertex_components = nf - joined_at_vertices;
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
    if (chi != expected)
        problems.add([&] {
            return cat("link Euler characteristic ", chi, " (expected ", expected,
                       has_boundary ? " for a disk)" : " for a sphere)");
        });
    if (has_boundary && (pieces != 1 || bad_vertex != m))
        problems.add([&] {
            const std::string where = bad_vertex == m
                                          ? std::string()
                                          : cat(", link vertex ", labels[bad_vertex], " on ",
                                                lv[bad_vertex].boundary, " boundary edges");
            return cat("link boundary is not a single cycle (", pieces,
                       pieces == 1 ? " piece" : " pieces", where, ")");
        });

    out.vertices = nv;
    out.edges = static_cast<int>(ne);
    out.triangles = static_cast<int>(nf);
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
bool check_vertices(const MeshData& data, const Lists& inc,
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
        const auto star = inc.tets_of.subspan(from, at - from);
        if (report == nullptr) {
            // A verdict needs no fans: the fan of (v, w) falls into pieces exactly when w is a
            // pinched link vertex of v (the same count), a problem of v's link.
            (void)analyse_link(data, v, star, nullptr, problems);
            if (problems.count() > 0) return false;
            continue;
        }
        fans.clear();
        (void)analyse_link(data, v, star, &fans, problems);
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
ManifoldReport report_vertices(const MeshData& data, const Lists& inc,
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
    return report_vertices(data, Lists(inc), vertices);
}

ManifoldReport check_manifold_around(const MeshData& data,
                                     const std::vector<std::uint32_t>& vertices) {
    const Incidence inc = build_incidence(data);
    return report_vertices(data, Lists(inc), distinct(vertices));
}

namespace {

//! The region of check_manifold_after(): the corners of the `changed` tets into s.vertices
//! (ascending, distinct) and the lists of the alive tets with a corner among them, listed at
//! those corners only (check_vertices() reads no other vertex's entries): the well-formed ones
//! in s.region, the others in s.degenerate, both by vertex then tet.
Lists cut_region(const MeshData& data, std::span<const std::uint32_t> changed, Scratch& s) {
    std::vector<std::uint32_t>& vertices = s.vertices;
    vertices.clear();
    for (const auto t : changed) {
        if (t >= data.tets.size())
            throw std::out_of_range(cat("check_manifold_after: tet ", t, " of ", data.tets.size()));
        for (const auto v : data.tets[t]) vertices.push_back(v);
    }
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    std::vector<Entry>& degenerate = s.degenerate;
    degenerate.clear();
    if (vertices.empty()) return Lists({}, {});
    s.stars.update(data.tets);
    std::size_t most = 0;  // entries at most: the tets at the region's vertices
    for (const auto v : vertices) most += s.stars.of(v).size();
    Entry* const region = at_least(s.region, most);
    std::size_t entries = 0;
    // is_alive(data, t), its arrays read once.
    const std::int32_t* const removed_at = data.removed_at.data();
    const std::size_t recorded = data.removed_at.size();
    for (const auto v : vertices)
        for (const auto t : s.stars.of(v)) {
            if (t < recorded && removed_at[t] >= 0) continue;
            if (s.stars.repeats(t))
                degenerate.emplace_back(v, t);
            else
                region[entries++] = {v, t};
        }
    return Lists({region, entries}, degenerate);
}

}  // namespace

ManifoldReport check_manifold_after(const MeshData& data, std::span<const std::uint32_t> changed) {
    Scratch& s = scratch();
    const Lists region = cut_region(data, changed, s);
    return report_vertices(data, region, s.vertices);
}

bool is_manifold_after(const MeshData& data, std::span<const std::uint32_t> changed) {
    Scratch& s = scratch();
    const Lists region = cut_region(data, changed, s);
    return check_vertices(data, region, s.vertices, nullptr);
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
    LinkSummary s = analyse_link(data, vertex, star, &fans, findings);
    if (degenerate) s.kind = LinkKind::other;
    return s;
}

}  // namespace cautery
