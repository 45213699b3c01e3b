// Property 5 and the paper reference: with the paper's restriction every planned tet touches the
// target, and each strategy's plan has its shape (a path in the singular vertex's star, a fan
// around the singular edge); and the paper mode finds sets of the same size and strategy as an
// independent implementation of 3.4 written from the paper (paper_reference.h).
#include <algorithm>
#include <string>

#include "core/classification.h"
#include "core/solver.h"
#include "props/generators.h"
#include "props/paper_reference.h"
#include "props/prop_runner.h"

namespace cautery::props {
namespace {

using Ids = std::vector<std::uint32_t>;

Ids ids_of(const std::vector<TetId>& tets) {
    Ids out;
    for (TetId t : tets) out.push_back(t.value());
    return out;
}

std::string ids_text(const Ids& s) {
    std::string out = "{";
    for (std::size_t i = 0; i < s.size(); ++i) out += (i ? ", " : "") + std::to_string(s[i]);
    return out + "}";
}

//! Are the tets of s connected through faces that contain vertex v?
bool connected_around(const ReferenceMesh& m, const Ids& s, std::uint32_t v) {
    Ids reached{s.front()}, todo{s.front()};
    while (!todo.empty()) {
        const std::uint32_t t = todo.back();
        todo.pop_back();
        for (int f = 0; f < 4; ++f) {
            if (f == m.corner(t, v)) continue;
            const std::uint32_t n = m.across(t, f);
            if (n == kNone || std::find(s.begin(), s.end(), n) == s.end() ||
                std::find(reached.begin(), reached.end(), n) != reached.end())
                continue;
            reached.push_back(n);
            todo.push_back(n);
        }
    }
    return reached.size() == s.size();
}

CAUTERY_PROP(Solver, PaperModeMatchesReference, 500, ()) {
    const Scenario s = *gen_scenario().as("scenario");
    Carver c = play(s);
    const SolverOptions o = *gen_paper_options().as("paper options");
    for (const Pick& pick : solver_targets(8)) {
        const auto chosen = c.choose(pick);
        if (!chosen) return;
        const std::uint32_t t = *chosen;
        const Plan plan = solve(c.mesh(), TetId(t), o);
        const ReferenceResult ref =
            paper_solve(c.model(), t, o.max_path_depth, o.extended_paths, true);
        count("reference strategies", to_string(ref.strategy));
        const bool same =
            plan.resolved() == ref.found &&
            (!ref.found || (plan.tets.size() == ref.tets.size() && plan.strategy == ref.strategy));
        if (!same)
            c.fail("tet " + std::to_string(t) + " (" + ref.singularity + "): solve() gives " +
                       to_string(plan.strategy) + " " + ids_text(ids_of(plan.tets)) +
                       ", the paper reference " + to_string(ref.strategy) + " " +
                       ids_text(ref.tets),
                   c.state(), t, o);
        if (*choice(0, 3) > 0) c.remove(t, o);
    }
}

CAUTERY_PROP(Solver, LocalAndShapedPlans, 100, ()) {
    const Scenario s = *gen_scenario().as("scenario");
    Carver c = play(s);
    const ReferenceMesh& m = c.model();
    for (const Pick& pick : solver_targets(8)) {
        const auto chosen = c.choose(pick);
        if (!chosen) return;
        const std::uint32_t t = *chosen;
        for (SolverMode mode : {SolverMode::paper, SolverMode::full}) {
            SolverOptions o = s.options;
            o.mode = mode;
            o.restrict_to_target_vertices = true;
            const Plan plan = solve(c.mesh(), TetId(t), o);
            count(mode == SolverMode::paper ? "paper-mode strategies" : "full-mode strategies",
                  to_string(plan.strategy));
            if (!plan.resolved()) continue;
            const Ids set = ids_of(plan.tets);
            auto bad = [&](const std::string& why) {
                c.fail("plan " + ids_text(set) + " (" + to_string(plan.strategy) + ") for tet " +
                           std::to_string(t) + ": " + why,
                       c.state(), t, o);
            };
            for (std::uint32_t x : set)
                if (!m.touches(x, t))
                    bad("tet " + std::to_string(x) + " shares no vertex with the target");
            if (!m.manifold_after_removing(set))
                bad("not removable:\n" + m.report_after_removing(set).summary());
            const Classification& cl = plan.classification;
            if (plan.strategy == Strategy::single && set.size() != 1)
                bad("a single plan of several tets");
            if (plan.strategy == Strategy::simple_path) {
                const std::uint32_t v = cl.vertex.value();
                if (cl.kind != SingularityKind::vertex && cl.kind != SingularityKind::multiple)
                    bad("a path for a tet without a vertex singularity");
                if (cl.kind == SingularityKind::vertex) {
                    for (std::uint32_t x : set)
                        if (!m.has(x, v))
                            bad("path tet " + std::to_string(x) + " misses vertex " +
                                std::to_string(v));
                    if (!connected_around(m, set, v))
                        bad("the path is not connected around its vertex");
                    bool exits = false;
                    for (std::uint32_t x : set)
                        for (int f = 0; f < 4; ++f)
                            exits =
                                exits || (x != t && f != m.corner(x, v) && m.surface_face(x, f));
                    if (!exits) bad("the path never reaches the surface at its vertex");
                }
                if (set.size() > static_cast<std::size_t>(o.max_path_depth))
                    bad("longer than max_path_depth " + std::to_string(o.max_path_depth));
            }
            if ((plan.strategy == Strategy::half_adjacency ||
                 plan.strategy == Strategy::whole_adjacency) &&
                cl.kind == SingularityKind::edge)
                for (std::uint32_t x : set)
                    if (!m.has(x, cl.edge.a.value()) || !m.has(x, cl.edge.b.value()))
                        bad("fan tet " + std::to_string(x) + " is not around the singular edge");
        }
        if (*choice(0, 2)) c.remove(t, s.options);
    }
}

}  // namespace
}  // namespace cautery::props
