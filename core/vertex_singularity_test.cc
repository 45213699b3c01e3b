// 3.4.2 on its own: solve_vertex_singularity() hands its candidates to a recording sink, and
// they are checked against the star of the singular vertex read from the raw arrays by brute
// force (paths found breadth first, by non-decreasing size, as deep as allowed; extended paths
// made of a path and a component of a star it splits); with the independent validator as the
// judge, the remedy finds the solver's plan. Cases: the paper's figure 4 situation (a tet
// on the top of a slab whose opposite corner is on the bottom) and carved grids.
#include "core/vertex_singularity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <span>
#include <sstream>
#include <string>
#include <vector>

#include "core/classification.h"
#include "core/solver.h"
#include "core/work_units.h"
#include "testkit/carving.h"
#include "testkit/grid_mesh.h"
#include "testkit/remedies.h"

namespace cautery {
namespace {

// The star of vertex `u` in the raw arrays: alive tets containing u, adjacent when they share
// a face containing u (three corners, u among them).
struct RawStar {
    std::vector<std::uint32_t> tets;
    std::vector<std::vector<std::size_t>> adjacent;  // indices into tets
};

int common_corners(const MeshData& d, std::uint32_t s, std::uint32_t t) {
    int n = 0;
    for (std::uint32_t a : d.tets[s])
        for (std::uint32_t b : d.tets[t]) n += a == b ? 1 : 0;
    return n;
}

bool has_corner(const MeshData& d, std::uint32_t t, std::uint32_t u) {
    return std::find(d.tets[t].begin(), d.tets[t].end(), u) != d.tets[t].end();
}

RawStar raw_star(const MeshData& d, std::uint32_t u, const std::set<std::uint32_t>& without = {}) {
    RawStar s;
    for (std::uint32_t t = 0; t < d.tets.size(); ++t)
        if (is_alive(d, t) && has_corner(d, t, u) && !without.count(t)) s.tets.push_back(t);
    s.adjacent.resize(s.tets.size());
    for (std::size_t i = 0; i < s.tets.size(); ++i)
        for (std::size_t j = 0; j < s.tets.size(); ++j)
            if (i != j && common_corners(d, s.tets[i], s.tets[j]) == 3) s.adjacent[i].push_back(j);
    return s;
}

// Does tet t have a surface face containing u?
bool raw_touches(const MeshData& d, const std::set<std::array<std::uint32_t, 3>>& surface,
                 std::uint32_t t, std::uint32_t u) {
    for (const auto& f : surface) {
        if (std::find(f.begin(), f.end(), u) == f.end()) continue;
        int in = 0;
        for (std::uint32_t x : f) in += has_corner(d, t, x) ? 1 : 0;
        if (in == 3) return true;
    }
    return false;
}

std::set<std::uint32_t> ids_of(const TetSet& s) {
    std::set<std::uint32_t> r;
    for (TetId t : s) r.insert(t.value());
    return r;
}

// The search as the paper describes it, on the raw arrays: breadth first from the target in
// star(v); a tet touching the surface at v ends a path (the search does not go past it), and no
// path is longer than max_path_depth tets. `dist` holds every tet reached (its depth),
// `path_sizes` one path per reachable end, by its size; `starts` is how often the target is in
// the star (1).
struct RawSearch {
    std::map<std::uint32_t, int> dist;
    std::multiset<std::size_t> path_sizes;
    std::size_t starts = 0;
};

RawSearch raw_search(const MeshData& d, const std::set<std::array<std::uint32_t, 3>>& surface,
                     TetId target, VertexId v, int max_path_depth) {
    const RawStar star = raw_star(d, v.value());
    RawSearch r;
    std::vector<std::size_t> queue;
    for (std::size_t i = 0; i < star.tets.size(); ++i)
        if (star.tets[i] == target.value()) queue.push_back(i);
    r.starts = queue.size();
    r.dist[target.value()] = 0;
    for (std::size_t h = 0; h < queue.size(); ++h) {
        const std::uint32_t t = star.tets[queue[h]];
        const int dt = r.dist[t];
        if (t != target.value() && raw_touches(d, surface, t, v.value())) {
            r.path_sizes.insert(static_cast<std::size_t>(dt + 1));
            continue;
        }
        if (dt + 1 >= max_path_depth) continue;
        for (std::size_t j : star.adjacent[queue[h]])
            if (!r.dist.count(star.tets[j])) {
                r.dist[star.tets[j]] = dt + 1;
                queue.push_back(j);
            }
    }
    return r;
}

// Checks the remedy's offers for target t singular at v, with a sink that refuses everything.
// Returns the number of extended paths offered.
int check_offers(const TetMesh& m, TetId target, VertexId v, const SolverOptions& o) {
    const MeshData d = m.to_data();
    const auto surface = testkit::raw_surface_faces(d);
    const RawSearch search = raw_search(d, surface, target, v, o.max_path_depth);
    EXPECT_EQ(search.starts, 1u) << "the target is not in the star of v";
    const std::map<std::uint32_t, int>& dist = search.dist;
    const std::multiset<std::size_t>& want_sizes = search.path_sizes;

    testkit::RecordingSink sink;
    solve_vertex_singularity(m, target, v, o, sink);
    std::multiset<std::size_t> got_sizes;
    std::size_t last_size = 0;
    const TetSet* last_path = nullptr;
    int extended = 0;
    for (const auto& offer : sink.offers) {
        const std::set<std::uint32_t> ids = ids_of(offer.set);
        EXPECT_TRUE(ids.count(target.value()));
        if (offer.strategy == Strategy::simple_path) {
            got_sizes.insert(offer.set.size());
            EXPECT_GE(offer.set.size(), last_size) << "paths not by non-decreasing size";
            last_size = offer.set.size();
            last_path = &offer.set;
            // In the star, exactly one tet touching the surface at v, and a chain: every tet
            // but the two ends has two neighbours in the path, through faces containing v.
            int touching = 0;
            for (std::uint32_t t : ids) {
                EXPECT_TRUE(has_corner(d, t, v.value()));
                touching += raw_touches(d, surface, t, v.value()) ? 1 : 0;
                EXPECT_EQ(dist.count(t), 1u) << "tet " << t << " not reached breadth first";
            }
            EXPECT_EQ(touching, 1);
            continue;
        }
        EXPECT_EQ(offer.strategy, Strategy::extended_path);
        if (last_path == nullptr) {
            ADD_FAILURE() << "an extended path before any path";
            continue;
        }
        ++extended;
        // The path plus one component of the star of a vertex of the target or of the path,
        // split by the path; local when asked.
        const std::set<std::uint32_t> path = ids_of(*last_path);
        std::set<std::uint32_t> extra;
        for (std::uint32_t t : ids)
            if (!path.count(t)) extra.insert(t);
        EXPECT_FALSE(extra.empty());
        EXPECT_TRUE(std::includes(ids.begin(), ids.end(), path.begin(), path.end()));
        bool is_component = false;
        std::set<std::uint32_t> vertices;
        for (std::uint32_t t : path) vertices.insert(d.tets[t].begin(), d.tets[t].end());
        for (std::uint32_t u : vertices) {
            const auto comps = testkit::raw_star_components(d, u, path);
            if (comps.size() < 2) continue;
            for (const auto& c : comps)
                is_component = is_component || std::set<std::uint32_t>(c.begin(), c.end()) == extra;
        }
        EXPECT_TRUE(is_component) << "the extension is no component of a split star";
        if (o.restrict_to_target_vertices) {
            for (std::uint32_t t : extra) {
                bool local = false;
                for (VertexId tv : m.vertices(target))
                    local = local || has_corner(d, t, tv.value());
                EXPECT_TRUE(local) << "extension tet " << t << " touches no vertex of the target";
            }
        }
    }
    EXPECT_EQ(got_sizes, want_sizes);
    if (o.extended_paths) {
        // And every extension is offered: after each path (the sink refused it), the path plus
        // each component of each star it splits, the star of every vertex of the path (the
        // target's among them) minus the path, counted once per vertex whose star gives it;
        // with the restriction, only where the path and the component are local.
        const auto local = [&](std::uint32_t t) {
            for (VertexId tv : m.vertices(target))
                if (has_corner(d, t, tv.value())) return true;
            return false;
        };
        for (std::size_t i = 0; i < sink.offers.size(); ++i) {
            if (sink.offers[i].strategy != Strategy::simple_path) continue;
            const std::set<std::uint32_t> path = ids_of(sink.offers[i].set);
            std::multiset<std::set<std::uint32_t>> offered, expected;
            for (std::size_t j = i + 1;
                 j < sink.offers.size() && sink.offers[j].strategy == Strategy::extended_path; ++j)
                offered.insert(ids_of(sink.offers[j].set));
            std::set<std::uint32_t> vertices;
            for (std::uint32_t t : path) vertices.insert(d.tets[t].begin(), d.tets[t].end());
            const bool path_local = std::all_of(path.begin(), path.end(), local);
            for (std::uint32_t u : vertices) {
                const auto comps = testkit::raw_star_components(d, u, path);
                if (comps.size() < 2) continue;
                for (const auto& component : comps) {
                    std::set<std::uint32_t> c(component.begin(), component.end());
                    if (o.restrict_to_target_vertices &&
                        (!path_local || !std::all_of(c.begin(), c.end(), local)))
                        continue;
                    c.insert(path.begin(), path.end());
                    expected.insert(c);
                }
            }
            EXPECT_EQ(offered, expected) << "the extensions of path " << i;
        }
    }
    return extended;
}

// Vertex-singular targets of carved grids, each with its mesh and singular vertex.
template <class F>
void for_each_vertex_target(F&& f) {
    testkit::for_each_carved_singular_target(
        6, 40, [&](const TetMesh& m, TetId t, const Classification& c) {
            if (c.kind == SingularityKind::vertex) f(m, t, c.vertex);
        });
}

// The flattened map of figure 4: the target's face is on the top of a 2x2x1 slab, its opposite
// corner the centre of the bottom, whose link is a disk the target would pierce.
TEST(VertexSingularity, Figure4PathsOutOfTheStar) {
    const TetMesh m = TetMesh::build(testkit::grid_mesh(2, 2, 1));
    const TetId t = testkit::kuhn_tet(m, 2, 2, {1, 1, 0}, {2, 0, 1});
    const VertexId centre(testkit::grid_vertex(2, 2, 1, 1, 0));
    ASSERT_EQ(classify(m, t).vertex, centre);
    for (int depth : {10, 3, 2, 1}) {
        SolverOptions o;
        o.max_path_depth = depth;
        SCOPED_TRACE("depth " + std::to_string(depth));
        check_offers(m, t, centre, o);
    }
    // check_offers() compared the path sizes with the raw star's breadth-first distances; the
    // search starts with a simple path.
    testkit::RecordingSink sink;
    solve_vertex_singularity(m, t, centre, {}, sink);
    ASSERT_FALSE(sink.offers.empty());
    EXPECT_EQ(sink.offers.front().strategy, Strategy::simple_path);
}

TEST(VertexSingularity, ASinkThatKeepsOrStopsEndsTheSearch) {
    const TetMesh m = TetMesh::build(testkit::grid_mesh(2, 2, 1));
    const TetId t = testkit::kuhn_tet(m, 2, 2, {1, 1, 0}, {2, 0, 1});
    const VertexId centre(testkit::grid_vertex(2, 2, 1, 1, 0));
    testkit::RecordingSink all;
    solve_vertex_singularity(m, t, centre, {}, all);
    ASSERT_GE(all.offers.size(), 3u);
    // Kept at once and settled at that size: no other path is offered.
    testkit::RecordingSink keep;
    std::size_t kept = 0;
    keep.settled = [&](std::size_t size) { return kept > 0 && size >= kept; };
    keep.accept = [&](const TetSet& s) { return (kept = s.size()) > 0; };
    solve_vertex_singularity(m, t, centre, {}, keep);
    EXPECT_EQ(keep.offers.size(), 1u);
    // A sink that stops after k offers gets k, the first k of the whole sequence.
    for (std::size_t k : {1u, 2u, 3u}) {
        testkit::RecordingSink capped;
        capped.stop_after = k;
        solve_vertex_singularity(m, t, centre, {}, capped);
        ASSERT_EQ(capped.offers.size(), k);
        for (std::size_t i = 0; i < k; ++i) EXPECT_EQ(capped.offers[i].set, all.offers[i].set);
    }
}

TEST(VertexSingularity, CarvedGridsAgainstTheRawStar) {
    int targets = 0, extended = 0;
    for_each_vertex_target([&](const TetMesh& m, TetId t, VertexId v) {
        SCOPED_TRACE("target " + std::to_string(t.value()));
        SolverOptions o;
        extended += check_offers(m, t, v, o);
        o.restrict_to_target_vertices = false;
        o.max_path_depth = 3;
        extended += check_offers(m, t, v, o);
        ++targets;
    });
    EXPECT_GT(targets, 20);
    EXPECT_GT(extended, 0);
}

// The solver keeps the first path (or extended path) that passes the set test and is smaller
// than what it holds. With the validator in the set test's place the remedy must end with the
// same set: the solver's plan for a vertex singularity.
TEST(VertexSingularity, JudgedByTheValidatorItFindsTheSolversPlan) {
    int resolved = 0, unresolved = 0;
    for_each_vertex_target([&](const TetMesh& m, TetId t, VertexId v) {
        SolverOptions paper;
        paper.mode = SolverMode::paper;
        testkit::ValidatorJudgedSink judge(m);
        solve_vertex_singularity(m, t, v, paper, judge);
        const Plan p = solve_heuristics(m, t, paper);
        ASSERT_EQ(judge.best.has_value(), p.resolved()) << "target " << t.value();
        if (!p.resolved()) {
            ++unresolved;
            return;
        }
        ++resolved;
        EXPECT_EQ(judge.best->tets(), p.tets) << "target " << t.value();
        EXPECT_EQ(judge.best_strategy, p.strategy) << "target " << t.value();
    });
    EXPECT_GT(resolved, 20);
    EXPECT_GT(unresolved, 0);
}

// A double cone: apexes a above and b below the centre c of a ring of n points, 2n tets around
// the axis (each (c, ring i, ring i+1, apex)), so that star(c) has 2n tets and star(a) n. The
// lower tet halfway round is removed: c is on the surface there only, and the upper tet at
// ring 0 (its one surface face opposite c) is singular at c, its paths half way round.
struct GappedCone {
    TetMesh mesh;
    TetId target;
    VertexId centre;
};

GappedCone gapped_cone(std::uint32_t n) {
    MeshData d;
    d.points.push_back({0, 0, 0});   // c
    d.points.push_back({0, 0, 1});   // a
    d.points.push_back({0, 0, -1});  // b
    for (std::uint32_t i = 0; i < n; ++i) {
        const double phi = 2 * 3.14159265358979 * i / n;
        d.points.push_back({std::cos(phi), std::sin(phi), 0});
    }
    const auto ring = [&](std::uint32_t i) { return 3 + i % n; };
    for (std::uint32_t i = 0; i < n; ++i) d.tets.push_back({0, ring(i), ring(i + 1), 1});
    for (std::uint32_t i = 0; i < n; ++i) d.tets.push_back({0, ring(i + 1), ring(i), 2});
    d.removed_at.assign(d.tets.size(), -1);
    d.removed_at[n + n / 2] = 0;
    return {TetMesh::build(d), TetId(0), VertexId(0)};
}

// Stars of more than 64 tets (StarSplitter splits those by lists, not masks): every path and
// every extension, against the raw arrays, and the solver's plan.
TEST(VertexSingularity, StarsOfMoreThanSixtyFourTets) {
    for (const std::uint32_t n : {40u, 70u}) {
        SCOPED_TRACE("ring of " + std::to_string(n));
        const GappedCone cone = gapped_cone(n);
        const Classification c = classify(cone.mesh, cone.target);
        ASSERT_EQ(c.kind, SingularityKind::vertex);
        ASSERT_EQ(c.vertex, cone.centre);
        ASSERT_GT(cone.mesh.incident_tets(cone.centre).size(), 64u);
        SolverOptions o;
        o.max_path_depth = static_cast<int>(n);
        // (Its paths split no star: StarSplit's tests split large stars.)
        check_offers(cone.mesh, cone.target, cone.centre, o);
        o.restrict_to_target_vertices = false;
        check_offers(cone.mesh, cone.target, cone.centre, o);
        SolverOptions paper = o;
        paper.mode = SolverMode::paper;
        testkit::ValidatorJudgedSink judge(cone.mesh);
        solve_vertex_singularity(cone.mesh, cone.target, cone.centre, paper, judge);
        const Plan p = solve_heuristics(cone.mesh, cone.target, paper);
        ASSERT_EQ(judge.best.has_value(), p.resolved());
        if (p.resolved()) {
            EXPECT_EQ(judge.best->tets(), p.tets);
        }
    }
}

// The tets of star(v) the search reaches from the target breadth first in the raw arrays (a tet
// touching the surface at v ends a path; none deeper than max_path_depth): the nodes it walks
// when every candidate is refused.
std::size_t raw_reached(const TetMesh& m, TetId target, VertexId v, int max_path_depth) {
    const MeshData d = m.to_data();
    return raw_search(d, testkit::raw_surface_faces(d), target, v, max_path_depth).dist.size();
}

// Refuses every candidate and takes charges up to `cap` units (0: no cap), stopping after.
class ChargedSink final : public CandidateSink {
   public:
    explicit ChargedSink(std::size_t cap) : cap_(cap) {}
    bool consider(const TetSet& s, Strategy /*strategy*/) override {
        offers.push_back(s);
        return false;
    }
    [[nodiscard]] bool settled_below(std::size_t /*size*/) const override { return false; }
    [[nodiscard]] bool stopped() const override { return stopped_; }
    bool charge(std::size_t units) override {
        if (stopped_ || (cap_ > 0 && charged + units > cap_)) {
            stopped_ = true;
            return false;
        }
        charged += units;
        return true;
    }
    std::vector<TetSet> offers;
    std::size_t charged = 0;

   private:
    std::size_t cap_;
    bool stopped_ = false;
};

// The search's own walk is counted work (issue 11): the breadth-first nodes are charged to the
// sink before they are walked, so a cap stops the walk itself, not only the set tests, and a
// capped solve's work bounds what it did.
TEST(VertexSingularity, TheWalkIsChargedAndACapStopsIt) {
    std::size_t largest = 0;
    TetMesh big;
    TetId big_target;
    VertexId big_v;
    for_each_vertex_target([&](const TetMesh& m, TetId t, VertexId v) {
        const SolverOptions o;
        const std::size_t reached = raw_reached(m, t, v, o.max_path_depth);
        ChargedSink whole(0);
        solve_vertex_singularity(m, t, v, o, whole);
        // Every reached node is charged, a unit for each kWalkTetsPerUnit begun.
        EXPECT_GE(whole.charged, walk_work(reached)) << "target " << t.value();
        if (whole.charged > largest) {
            largest = whole.charged;
            big = m;
            big_target = t;
            big_v = v;
        }
    });
    ASSERT_GE(largest, 3u) << "no target walks a large star";
    const SolverOptions o;
    ChargedSink whole(0);
    solve_vertex_singularity(big, big_target, big_v, o, whole);
    ASSERT_FALSE(whole.offers.empty());
    for (std::size_t cap = 1; cap < whole.charged; ++cap) {
        SCOPED_TRACE("cap " + std::to_string(cap));
        ChargedSink capped(cap);
        solve_vertex_singularity(big, big_target, big_v, o, capped);
        EXPECT_LE(capped.charged, cap);
        EXPECT_TRUE(capped.stopped());
        // What it offered before the cap is the uncapped sequence's start.
        ASSERT_LT(capped.offers.size(), whole.offers.size() + 1);
        for (std::size_t i = 0; i < capped.offers.size(); ++i)
            EXPECT_EQ(capped.offers[i], whole.offers[i]);
    }
    // In the solver: a cap of just the first candidate's set test no longer admits it, as the
    // walk to it is charged first; the plan is cut short within the cap.
    for (std::size_t extra : {0u, 1u}) {
        SolverOptions capped = o;
        capped.max_work = set_test_work(whole.offers.front().size()) + extra;
        const Plan p = solve_heuristics(big, big_target, capped);
        EXPECT_LE(p.work, capped.max_work);
        if (extra == 0) {
            EXPECT_TRUE(p.cut_short);
            EXPECT_EQ(p.candidates_tested, 0u);
        }
    }
}

// The search as it was written before issue 12's rewrites of its own cost (main 9bb8786), with
// the brute-force star split of the raw arrays in the splitter's place: the remedy must make the
// same calls to its sink in the same order (candidates, settled_below and stopped questions,
// charges), since the solver's plans, strategies and counted work follow from them.
class ReferenceSearch {
   public:
    ReferenceSearch(const TetMesh& m, TetId target, VertexId v, const SolverOptions& o,
                    CandidateSink& sink)
        : m_(m), d_(m.to_data()), target_(target), v_(v), o_(o), sink_(sink) {}

    void run() {
        struct Node {
            TetId tet;
            std::size_t parent;
            int depth;
        };
        constexpr std::size_t npos = static_cast<std::size_t>(-1);
        std::vector<Node> nodes{{target_, npos, 1}};
        std::set<TetId> met{target_};
        for (std::size_t head = 0; head < nodes.size() && !sink_.stopped();) {
            if (!walk(1)) return;
            const Node node = nodes[head];
            const std::size_t self = head++;
            const int iv = m_.local_index(node.tet, v_);
            bool surface = false;
            for (int f = 0; f < 4; ++f)
                if (f != iv && m_.is_surface_face(node.tet, f)) surface = true;
            if (node.tet != target_ && surface) {
                if (!walk(static_cast<std::size_t>(node.depth))) return;
                std::vector<TetId> tets;
                for (std::size_t i = self; i != npos; i = nodes[i].parent)
                    tets.push_back(nodes[i].tet);
                const TetSet path(tets);
                if (sink_.settled_below(path.size())) return;
                if (!sink_.consider(path, Strategy::simple_path) && o_.extended_paths)
                    extensions(path);
                continue;
            }
            if (node.depth >= o_.max_path_depth) continue;
            for (int f = 0; f < 4; ++f) {
                if (f == iv) continue;
                const TetId n = m_.neighbor(node.tet, f);
                if (!n.valid() || !met.insert(n).second) continue;
                nodes.push_back({n, self, node.depth + 1});
            }
        }
    }

   private:
    bool walk(std::size_t tets) {
        walked_ += tets;
        const std::size_t due = walk_work(walked_);
        if (due == charged_) return true;
        if (!sink_.charge(due - charged_)) return false;
        charged_ = due;
        return true;
    }
    bool local(std::span<const TetId> tets) const {
        const auto tv = m_.vertices(target_);
        return std::all_of(tets.begin(), tets.end(), [&](TetId t) {
            return std::any_of(tv.begin(), tv.end(), [&](VertexId c) { return m_.contains(t, c); });
        });
    }
    void extensions(const TetSet& path) {
        std::vector<VertexId> verts;
        for (VertexId c : m_.vertices(target_)) verts.push_back(c);
        for (TetId t : path)
            for (VertexId c : m_.vertices(t))
                if (std::find(verts.begin(), verts.end(), c) == verts.end()) verts.push_back(c);
        std::set<std::uint32_t> without;
        for (TetId t : path) without.insert(t.value());
        const bool path_local = !o_.restrict_to_target_vertices || local(path.tets());
        for (VertexId u : verts) {
            if (sink_.settled_below(path.size() + 1)) return;
            if (!walk(path.size() + 2 * m_.incident_tets(u).size())) return;
            const auto comps = testkit::raw_star_components(d_, u.value(), without);
            if (comps.size() < 2) continue;
            for (const auto& ids : comps) {
                std::vector<TetId> comp;
                for (std::uint32_t t : ids) comp.push_back(TetId(t));
                if (sink_.stopped()) return;
                if (sink_.settled_below(path.size() + comp.size())) continue;
                if (o_.restrict_to_target_vertices && (!path_local || !local(comp))) continue;
                if (!walk(path.size() + comp.size())) return;
                std::vector<TetId> all(path.begin(), path.end());
                all.insert(all.end(), comp.begin(), comp.end());
                sink_.consider(TetSet(all), Strategy::extended_path);
            }
        }
    }

    const TetMesh& m_;
    const MeshData d_;
    TetId target_;
    VertexId v_;
    SolverOptions o_;
    CandidateSink& sink_;
    std::size_t walked_ = 0, charged_ = 0;
};

// Writes down every call a remedy makes and answers from a script drawn from a seed and the
// calls so far, as the solver would: it keeps some candidates (then settles at the kept size),
// refuses the rest, takes charges up to a cap and may stop. Two remedies that make the same
// calls get the same answers, so their logs agree exactly when their calls do.
class ScriptedSink final : public CandidateSink {
   public:
    ScriptedSink(unsigned seed, std::size_t cap) : rng_(seed), cap_(cap) {}
    bool consider(const TetSet& s, Strategy strategy) override {
        std::ostringstream e;
        e << (strategy == Strategy::simple_path ? "path" : "extension");
        for (TetId t : s) e << ' ' << t.value();
        const bool keep = (kept_ == 0 || s.size() < kept_) && rng_() % 5 == 0;
        if (keep) kept_ = s.size();
        e << (keep ? " kept" : " refused");
        log.push_back(e.str());
        if (rng_() % 23 == 0) stopped_ = true;
        return keep;
    }
    [[nodiscard]] bool settled_below(std::size_t size) const override {
        const bool settled = kept_ > 0 && size >= kept_;
        std::ostringstream e;
        e << "settled_below " << size << (settled ? " yes" : " no");
        log.push_back(e.str());
        return settled;
    }
    [[nodiscard]] bool stopped() const override {
        log.push_back(stopped_ ? "stopped yes" : "stopped no");
        return stopped_;
    }
    bool charge(std::size_t units) override {
        const bool taken = !stopped_ && (cap_ == 0 || charged_ + units <= cap_);
        if (taken)
            charged_ += units;
        else
            stopped_ = true;
        std::ostringstream e;
        e << "charge " << units << (taken ? " taken" : " refused");
        log.push_back(e.str());
        return taken;
    }
    mutable std::vector<std::string> log;

   private:
    std::mt19937 rng_;
    std::size_t cap_, charged_ = 0, kept_ = 0;
    bool stopped_ = false;
};

// Compares the remedy's calls with the reference's under a few scripts and options; returns
// how many extensions the uncapped script was offered (so the test knows it reached them).
std::size_t check_same_calls(const TetMesh& m, TetId t, VertexId v) {
    std::size_t extensions = 0;
    for (int variant = 0; variant < 3; ++variant) {
        SolverOptions o;
        if (variant == 1) o.restrict_to_target_vertices = false;
        if (variant == 2) o.max_path_depth = 3;
        for (unsigned seed = 1; seed <= 4; ++seed) {
            for (const std::size_t cap : {std::size_t{0}, std::size_t{3}, std::size_t{12}}) {
                std::ostringstream trace;
                trace << "variant " << variant << ", seed " << seed << ", cap " << cap;
                SCOPED_TRACE(trace.str());
                ScriptedSink want(seed, cap), got(seed, cap);
                ReferenceSearch(m, t, v, o, want).run();
                solve_vertex_singularity(m, t, v, o, got);
                EXPECT_EQ(got.log, want.log);
                if (cap == 0)
                    for (const std::string& e : got.log)
                        extensions += e.starts_with("extension") ? 1 : 0;
            }
        }
    }
    return extensions;
}

TEST(VertexSingularity, TheSameCallsAsTheSearchWrittenOut) {
    std::size_t targets = 0, extensions = 0;
    for_each_vertex_target([&](const TetMesh& m, TetId t, VertexId v) {
        SCOPED_TRACE("target " + std::to_string(t.value()));
        extensions += check_same_calls(m, t, v);
        ++targets;
    });
    for (const std::uint32_t n : {40u, 70u}) {
        SCOPED_TRACE("ring of " + std::to_string(n));
        const GappedCone cone = gapped_cone(n);
        check_same_calls(cone.mesh, cone.target, cone.centre);
    }
    EXPECT_GT(targets, 20u);
    EXPECT_GT(extensions, 100u);
}

}  // namespace
}  // namespace cautery
