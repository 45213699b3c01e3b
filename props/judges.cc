#include "props/judges.h"

#include <algorithm>
#include <set>
#include <utility>

#include "core/classification.h"
#include "core/removability.h"

namespace cautery::props {

namespace {

using EdgeSet = std::set<std::pair<std::uint32_t, std::uint32_t>>;

std::set<std::uint32_t> bad_vertices(const ManifoldReport& r) {
    std::set<std::uint32_t> s;
    for (const auto& p : r.vertices) s.insert(p.vertex);
    return s;
}
EdgeSet bad_edges(const ManifoldReport& r) {
    EdgeSet s;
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

std::string brute_text(const ManifoldReport& brute) {
    if (brute.ok()) return "manifold";
    std::string s = "\n";  // appended, not "\n" + summary(): GCC 12 warns (-Wrestrict) there
    s += brute.summary();
    return s;
}

std::vector<int> surface_faces_of(const ReferenceMesh& m, std::uint32_t t) {
    std::vector<int> faces;
    for (int f = 0; f < 4; ++f)
        if (m.surface_face(t, f)) faces.push_back(f);
    return faces;
}

}  // namespace

Ids ids_of(const std::vector<TetId>& tets) {
    Ids out;
    out.reserve(tets.size());
    for (TetId t : tets) out.push_back(t.value());
    return out;
}

std::vector<TetId> tet_ids(const Ids& ids) {
    std::vector<TetId> out;
    out.reserve(ids.size());
    for (std::uint32_t t : ids) out.emplace_back(t);
    return out;
}

std::string ids_text(const Ids& s) {
    std::string out = "{";
    for (std::size_t i = 0; i < s.size(); ++i) out += (i ? ", " : "") + std::to_string(s[i]);
    return out + "}";
}

std::string judge_single_test(const TetMesh& mesh, const ReferenceMesh& m, std::uint32_t t,
                              const ManifoldReport& brute) {
    const bool fast = is_removable(mesh, TetId(t));
    if (fast == brute.ok()) return {};
    return "is_removable(tet " + std::to_string(t) + ", " + std::to_string(m.surface_faces(t)) +
           " surface faces) says " + (fast ? "true" : "false") + " but removing it alone gives " +
           (brute.ok() ? "a manifold mesh" : brute_text(brute));
}

std::string judge_set_test(const TetMesh& mesh, const Ids& set, const ManifoldReport& brute) {
    const std::vector<TetId> tets = tet_ids(set);
    const bool fast = is_removable_set(mesh, tets);
    const SetTestResult detail = test_removable_set(mesh, tets);
    const std::string where = "set " + ids_text(set);
    if (fast != brute.ok())
        return "is_removable_set(" + where + ") says " + (fast ? "true" : "false") +
               " but brute force says " + brute_text(brute);
    if (detail.removable != fast)
        return "test_removable_set and is_removable_set disagree on " + where;
    EdgeSet fast_edges;
    for (const Edge& e : detail.bad_edges) fast_edges.emplace(e.a.value(), e.b.value());
    if (fast_edges != bad_edges(brute))
        return "test_removable_set(" + where +
               ") lists other bad edges than the validator:" + brute_text(brute);
    const auto brute_vertices = bad_vertices(brute);
    for (VertexId v : detail.bad_vertices)
        if (!brute_vertices.count(v.value()))
            return "test_removable_set(" + where + ") rejects vertex " + std::to_string(v.value()) +
                   ", whose link the validator accepts";
    return {};
}

std::string judge_classification(const TetMesh& mesh, const ReferenceMesh& m, std::uint32_t t,
                                 const ManifoldReport& brute) {
    const Classification cl = classify(mesh, TetId(t));
    const auto bv = bad_vertices(brute);
    const auto be = bad_edges(brute);
    const auto& corners = m.tet(t);
    const std::vector<int> faces = surface_faces_of(m, t);
    auto bad = [&](const std::string& why) {
        return "classify(tet " + std::to_string(t) + ") = " + to_string(cl.kind) + " with " +
               std::to_string(cl.surface_faces) + " surface faces: " + why +
               "\nthe validator after removing it alone: " + brute_text(brute);
    };
    if (cl.surface_faces != static_cast<int>(faces.size()))
        return bad("the tet has " + std::to_string(faces.size()) + " surface faces");
    if ((cl.kind == SingularityKind::none) != brute.ok())
        return bad(brute.ok() ? "yet it can go alone" : "yet removing it alone breaks the mesh");
    if (brute.ok()) return {};
    if (faces.size() == 1) {
        // The corner opposite the surface face gets a hole (or a pinch) in its link.
        const std::uint32_t v = corners[static_cast<std::size_t>(faces[0])];
        if (cl.kind != SingularityKind::vertex || cl.vertex != VertexId(v))
            return bad("expected a vertex singularity at " + std::to_string(v));
        if (!bv.count(v))
            return bad("the validator does not find vertex " + std::to_string(v) + " broken");
        return {};
    }
    if (faces.size() == 2) {
        // The edge opposite both faces: its fan splits, and both its ends get pinched links.
        const Edge e{VertexId{corners[static_cast<std::size_t>(faces[0])]},
                     VertexId{corners[static_cast<std::size_t>(faces[1])]}};
        if (cl.kind != SingularityKind::edge || !(cl.edge == e))
            return bad("expected an edge singularity at (" + std::to_string(e.a.value()) + "," +
                       std::to_string(e.b.value()) + ")");
        if (!be.count(std::pair{e.a.value(), e.b.value()}) || !bv.count(e.a.value()) ||
            !bv.count(e.b.value()))
            return bad("the validator does not find that edge and both its ends broken");
        // And why: the tets around (a, b) are the link triangles around b in a's link, so the
        // split fan is a pinch of a's link at b (and of b's at a).
        if (!names_pinch(brute, e.a.value(), e.b.value()) ||
            !names_pinch(brute, e.b.value(), e.a.value()))
            return bad("the validator does not report each end's link pinched at the other end");
        return {};
    }
    if (!faces.empty()) return bad("3.3.1: a tet with three or four surface faces can always go");
    // Inside the mesh: each corner on the surface gets a hole in its link, each edge on the
    // surface a split fan, and nothing else breaks.
    std::set<std::uint32_t> sv;
    EdgeSet se;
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
        return bad(
            "the validator breaks other vertices or edges than the corners and edges of "
            "the tet on the surface");
    std::set<std::uint32_t> cv;
    for (VertexId v : cl.surface_vertices) cv.insert(v.value());
    EdgeSet ce;
    for (const Edge& e : cl.surface_edges) ce.emplace(e.a.value(), e.b.value());
    if (cv != sv || ce != se) return bad("wrong surface_vertices or surface_edges");
    const SingularityKind want =
        sv.size() == 1 ? SingularityKind::vertex : SingularityKind::multiple;
    if (cl.kind != want) return bad(std::string("expected ") + to_string(want));
    if (want == SingularityKind::vertex && cl.vertex != VertexId(*sv.begin()))
        return bad("wrong singular vertex");
    return {};
}

std::string judge_plan(const TetMesh& mesh, const ReferenceMesh& m, std::uint32_t target,
                       const Plan& plan, const SolverOptions& options) {
    const Ids set = ids_of(plan.tets);
    auto bad = [&](const std::string& why) {
        return "plan for tet " + std::to_string(target) + " (" + to_string(plan.strategy) +
               ", tets " + ids_text(set) + "): " + why;
    };
    const Classification& cl = plan.classification;
    if (cl.kind != classify(mesh, TetId(target)).kind)
        return bad("plan.classification is not classify(target)");
    if (plan.target != TetId(target)) return bad("plan.target is not the target");
    if (!plan.resolved()) return set.empty() ? std::string() : bad("an unresolved plan with tets");
    if (std::find(set.begin(), set.end(), target) == set.end())
        return bad("a resolved plan without its target");
    if (std::adjacent_find(set.begin(), set.end(), [](auto x, auto y) { return !(x < y); }) !=
        set.end())
        return bad("plan tets not sorted and distinct");
    for (std::uint32_t t : set)
        if (t >= m.num_tets() || !m.alive(t))
            return bad("plan lists tet " + std::to_string(t) + ", which is not alive");
    // Property 5: with the paper's restriction every tet touches a corner of the target.
    if (options.restrict_to_target_vertices)
        for (std::uint32_t t : set)
            if (!m.touches(t, target))
                return bad("tet " + std::to_string(t) + " shares no vertex with the target");
    if (options.mode == SolverMode::paper && plan.strategy == Strategy::exact)
        return bad("the paper mode used the exact solver");
    if (!options.extended_paths && plan.strategy == Strategy::extended_path)
        return bad("an extended path with extended_paths off");
    if (plan.strategy == Strategy::single && set.size() != 1)
        return bad("a single plan of several tets");
    if (plan.strategy == Strategy::simple_path) {
        if (set.size() > static_cast<std::size_t>(std::max(options.max_path_depth, 1)))
            return bad("a simple path longer than max_path_depth " +
                       std::to_string(options.max_path_depth));
        if (cl.kind != SingularityKind::vertex && cl.kind != SingularityKind::multiple)
            return bad("a path for a tet without a vertex singularity");
        if (cl.kind == SingularityKind::vertex) {
            const std::uint32_t v = cl.vertex.value();
            for (std::uint32_t x : set)
                if (!m.has(x, v))
                    return bad("path tet " + std::to_string(x) + " misses vertex " +
                               std::to_string(v));
            if (m.pieces_around(v, set).size() != 1)
                return bad("the path is not connected around its vertex");
            bool exits = false;
            for (std::uint32_t x : set)
                for (int f = 0; f < 4; ++f)
                    exits = exits || (x != target && f != m.corner(x, v) && m.surface_face(x, f));
            if (!exits) return bad("the path never reaches the surface at its vertex");
        }
    }
    if ((plan.strategy == Strategy::half_adjacency || plan.strategy == Strategy::whole_adjacency) &&
        cl.kind == SingularityKind::edge)
        for (std::uint32_t x : set)
            if (!m.has(x, cl.edge.a.value()) || !m.has(x, cl.edge.b.value()))
                return bad("fan tet " + std::to_string(x) + " is not around the singular edge");
    return {};
}

}  // namespace cautery::props
