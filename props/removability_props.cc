// Properties 3 and 4: the removability tests of 3.3.1 and 3.3.2 say "removable" exactly when
// brute force (remove, then run the independent validator) says manifold; the classification of
// 3.4.1 names the vertex or edge that the validator finds broken after removing the tet alone.
#include <algorithm>
#include <set>
#include <string>
#include <utility>

#include "core/classification.h"
#include "core/removability.h"
#include "props/generators.h"
#include "props/prop_runner.h"

namespace cautery::props {
namespace {

using Ids = std::vector<std::uint32_t>;

std::string ids_text(const Ids& s) {
    std::string out = "{";
    for (std::size_t i = 0; i < s.size(); ++i) out += (i ? ", " : "") + std::to_string(s[i]);
    return out + "}";
}

//! The tets worth judging in a carved mesh: all of them when few; else every tet near the
//! surface (where 3.3.1 has something to decide) up to a cap, spread over the mesh.
Ids judged_tets(const Carver& c, std::size_t cap) {
    const ReferenceMesh& m = c.model();
    Ids near_surface, inside;
    for (std::uint32_t t : m.alive_tets()) {
        bool touches = false;
        for (std::uint32_t v : m.tet(t)) touches = touches || m.surface_vertex(v);
        (touches ? near_surface : inside).push_back(t);
    }
    Ids out;
    const std::size_t stride = 1 + near_surface.size() / cap;
    for (std::size_t i = 0; i < near_surface.size(); i += stride) out.push_back(near_surface[i]);
    for (std::size_t i = 0; i < inside.size() && i < 10; ++i)
        out.push_back(inside[i * inside.size() / 10]);
    return out;
}

std::set<std::uint32_t> bad_vertices(const ManifoldReport& r) {
    std::set<std::uint32_t> s;
    for (const auto& p : r.vertices) s.insert(p.vertex);
    return s;
}
std::set<std::pair<std::uint32_t, std::uint32_t>> bad_edges(const ManifoldReport& r) {
    std::set<std::pair<std::uint32_t, std::uint32_t>> s;
    for (const auto& p : r.edges) s.emplace(p.a, p.b);
    return s;
}

//! Does the report say that the link of v is pinched at w?
bool names_pinch(const ManifoldReport& r, std::uint32_t v, std::uint32_t w) {
    const std::string what = "link vertex " + std::to_string(w) + " is pinched";
    for (const auto& p : r.vertices)
        if (p.vertex == v && p.why.rfind(what, 0) == 0) return true;
    return false;
}

CAUTERY_PROP(Removability, SingleTetMatchesBruteForce, 100, ()) {
    const Scenario s = *gen_scenario().as("scenario");
    const Carver c = play(s);
    for (std::uint32_t t : judged_tets(c, 150)) {
        const bool fast = is_removable(c.mesh(), TetId(t));
        const ManifoldReport brute = c.model().report_after_removing(Ids{t});
        const int faces = c.model().surface_faces(t);
        count("judged tets (surface faces, removable)",
              std::to_string(faces) + " faces, " + (brute.ok() ? "removable" : "not removable"));
        if (fast != brute.ok())
            c.fail("is_removable(tet " + std::to_string(t) + ", " + std::to_string(faces) +
                       " surface faces) says " + (fast ? "true" : "false") +
                       " but removing it alone gives " +
                       (brute.ok() ? "a manifold mesh" : "\n" + brute.summary()),
                   c.state(), t, s.options);
    }
}

//! A random set of alive tets: a face-connected blob, part of one vertex star, or scattered.
Ids random_set(Carver& c) {
    const ReferenceMesh& m = c.model();
    const auto seed = c.choose(*gen_pick(false).as("seed tet"));
    if (!seed) return {};
    const int shape = *choice(0, 3).as("set shape (blob, star, scattered)");
    const auto size = static_cast<std::size_t>(*choice(1, 9).as("set size"));
    Ids set{*seed};
    if (shape == 0) {
        for (std::size_t tries = 0; set.size() < size && tries < 4 * size; ++tries) {
            const std::uint32_t from = set[*any_u32() % set.size()];
            const std::uint32_t n = m.alive_across(from, *choice(0, 4));
            if (n != kNone && std::find(set.begin(), set.end(), n) == set.end()) set.push_back(n);
        }
    } else if (shape == 1) {
        const std::uint32_t v = m.tet(*seed)[static_cast<std::size_t>(*choice(0, 4))];
        Ids star;
        for (std::uint32_t t : m.incident(v))
            if (m.alive(t) && t != *seed) star.push_back(t);
        for (std::uint32_t t : star)
            if (set.size() < size && *choice(0, 3) == 0) set.push_back(t);
    } else {
        const Ids alive = m.alive_tets();
        for (std::size_t tries = 0; set.size() < size && tries < 4 * size; ++tries) {
            const std::uint32_t t = alive[*any_u32() % alive.size()];
            if (std::find(set.begin(), set.end(), t) == set.end()) set.push_back(t);
        }
    }
    std::sort(set.begin(), set.end());
    return set;
}

CAUTERY_PROP(Removability, SetTestMatchesBruteForce, 200, ()) {
    const Scenario s = *gen_scenario().as("scenario");
    Carver c = play(s);
    const int sets = *choice(1, 8).as("sets");
    for (int k = 0; k < sets; ++k) {
        const Ids set = random_set(c);
        if (set.empty()) return;
        std::vector<TetId> tets;
        for (std::uint32_t t : set) tets.emplace_back(t);
        const bool fast = is_removable_set(c.mesh(), tets);
        const SetTestResult detail = test_removable_set(c.mesh(), tets);
        const ManifoldReport brute = c.model().report_after_removing(set);
        count("sets", std::string(brute.ok() ? "removable" : "not removable") + ", size " +
                          std::to_string(set.size()));
        const std::string where = "set " + ids_text(set);
        if (fast != brute.ok())
            c.fail("is_removable_set(" + where + ") says " + (fast ? "true" : "false") +
                       " but brute force says " +
                       (brute.ok() ? "manifold" : "\n" + brute.summary()),
                   c.state(), set.front(), s.options);
        if (detail.removable != fast)
            c.fail("test_removable_set and is_removable_set disagree on " + where, c.state(),
                   set.front(), s.options);
        // The edge test is the validator's edge test; a vertex the set test rejects must have a
        // broken link (the converse need not hold: a pinch shows up as a bad edge).
        std::set<std::pair<std::uint32_t, std::uint32_t>> fast_edges;
        for (const Edge& e : detail.bad_edges) fast_edges.emplace(e.a.value(), e.b.value());
        if (fast_edges != bad_edges(brute))
            c.fail("test_removable_set(" + where + ") lists other bad edges than the validator:\n" +
                       brute.summary(),
                   c.state(), set.front(), s.options);
        const auto brute_vertices = bad_vertices(brute);
        for (VertexId v : detail.bad_vertices)
            if (!brute_vertices.count(v.value()))
                c.fail("test_removable_set(" + where + ") rejects vertex " +
                           std::to_string(v.value()) + ", whose link the validator accepts",
                       c.state(), set.front(), s.options);
    }
}

CAUTERY_PROP(Classification, NamesWhatBreaks, 200, ()) {
    const Scenario s = *gen_scenario().as("scenario");
    Carver c = play(s);
    const ReferenceMesh& m = c.model();
    const auto picks = *rc::gen::container<std::vector<Pick>>(12, gen_pick(false)).as("targets");
    for (const Pick& pick : picks) {
        const auto chosen = c.choose(pick);
        if (!chosen) return;
        const std::uint32_t t = *chosen;
        const Classification cl = classify(c.mesh(), TetId(t));
        const ManifoldReport brute = m.report_after_removing(Ids{t});
        const auto bv = bad_vertices(brute);
        const auto be = bad_edges(brute);
        const auto& corners = m.tet(t);
        std::vector<int> faces;
        for (int f = 0; f < 4; ++f)
            if (m.surface_face(t, f)) faces.push_back(f);
        count("classified", to_string(cl.kind));
        auto bad = [&](const std::string& why) {
            c.fail("classify(tet " + std::to_string(t) + ") = " + to_string(cl.kind) + " with " +
                       std::to_string(cl.surface_faces) + " surface faces: " + why +
                       "\nthe validator after removing it alone:\n" +
                       (brute.ok() ? "manifold" : brute.summary()),
                   c.state(), t, s.options);
        };
        if (cl.surface_faces != static_cast<int>(faces.size()))
            bad("the tet has " + std::to_string(faces.size()) + " surface faces");
        if ((cl.kind == SingularityKind::none) != brute.ok())
            bad(brute.ok() ? "yet it can go alone" : "yet removing it alone breaks the mesh");
        if (brute.ok()) continue;
        if (faces.size() == 1) {
            // The corner opposite the surface face gets a hole (or a pinch) in its link.
            const std::uint32_t v = corners[static_cast<std::size_t>(faces[0])];
            if (cl.kind != SingularityKind::vertex || cl.vertex != VertexId(v))
                bad("expected a vertex singularity at " + std::to_string(v));
            if (!bv.count(v))
                bad("the validator does not find vertex " + std::to_string(v) + " broken");
        } else if (faces.size() == 2) {
            // The edge opposite both faces: its fan splits, and both its ends get pinched links.
            const Edge e{VertexId{corners[static_cast<std::size_t>(faces[0])]},
                         VertexId{corners[static_cast<std::size_t>(faces[1])]}};
            if (cl.kind != SingularityKind::edge || !(cl.edge == e))
                bad("expected an edge singularity at (" + std::to_string(e.a.value()) + "," +
                    std::to_string(e.b.value()) + ")");
            if (!be.count(std::pair{e.a.value(), e.b.value()}) || !bv.count(e.a.value()) ||
                !bv.count(e.b.value()))
                bad("the validator does not find that edge and both its ends broken");
            // And why: the tets around (a, b) are the link triangles around b in a's link, so
            // the split fan is a pinch of a's link at b (and of b's at a).
            if (!names_pinch(brute, e.a.value(), e.b.value()) ||
                !names_pinch(brute, e.b.value(), e.a.value()))
                bad("the validator does not report each end's link pinched at the other end");
        } else if (faces.empty()) {
            // Inside the mesh: each corner on the surface gets a hole in its link, each edge on
            // the surface a split fan, and nothing else breaks.
            std::set<std::uint32_t> sv;
            std::set<std::pair<std::uint32_t, std::uint32_t>> se;
            for (std::uint32_t v : corners)
                if (m.surface_vertex(v)) sv.insert(v);
            for (int i = 0; i < 4; ++i)
                for (int j = i + 1; j < 4; ++j) {
                    const auto a = std::min(corners[static_cast<std::size_t>(i)],
                                            corners[static_cast<std::size_t>(j)]);
                    const auto b = std::max(corners[static_cast<std::size_t>(i)],
                                            corners[static_cast<std::size_t>(j)]);
                    if (m.surface_edge(a, b)) se.emplace(a, b);
                }
            if (bv != sv || be != se)
                bad("the validator breaks other vertices or edges than the "
                    "corners and edges of the tet on the surface");
            std::set<std::uint32_t> cv;
            for (VertexId v : cl.surface_vertices) cv.insert(v.value());
            std::set<std::pair<std::uint32_t, std::uint32_t>> ce;
            for (const Edge& e : cl.surface_edges) ce.emplace(e.a.value(), e.b.value());
            if (cv != sv || ce != se) bad("wrong surface_vertices or surface_edges");
            const SingularityKind want =
                sv.size() == 1 ? SingularityKind::vertex : SingularityKind::multiple;
            if (cl.kind != want) bad(std::string("expected ") + to_string(want));
            if (want == SingularityKind::vertex && cl.vertex != VertexId(*sv.begin()))
                bad("wrong singular vertex");
        } else {
            bad("3.3.1: a tet with three or four surface faces can always go");
        }
    }
}

}  // namespace
}  // namespace cautery::props
