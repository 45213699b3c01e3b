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
#include "props/judges.h"
#include "props/prop_runner.h"
#include "props/set_shapes.h"

namespace cautery::props {
namespace {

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

CAUTERY_PROP(Removability, SingleTetMatchesBruteForce, 100, ()) {
    const Scenario s = *gen_scenario().as("scenario");
    const Carver c = play(s);
    for (std::uint32_t t : judged_tets(c, 150)) {
        const ManifoldReport brute = c.model().report_after_removing(Ids{t});
        count("judged tets (surface faces, removable)",
              std::to_string(c.model().surface_faces(t)) + " faces, " +
                  (brute.ok() ? "removable" : "not removable"));
        if (const std::string why = judge_single_test(c.mesh(), c.model(), t, brute); !why.empty())
            c.fail(why, c.state(), t, s.options);
    }
}

//! A random set of alive tets of one of the shapes of set_shapes.h.
Ids random_set(Carver& c) {
    const auto seed = c.choose(*gen_pick(false).as("seed tet"));
    if (!seed) return {};
    // The shapes that break set tests (bow-ties, edge-only pairs) twice as often as the others.
    constexpr SetShape kSetShapeDraws[] = {
        SetShape::blob,      SetShape::star_part,  SetShape::scattered,
        SetShape::bow_tie,   SetShape::bow_tie,    SetShape::edge_only,
        SetShape::edge_only, SetShape::whole_star, SetShape::tunnel};
    const SetShape shape =
        kSetShapeDraws[*choice(0, static_cast<int>(std::size(kSetShapeDraws))).as("set shape")];
    const auto size = static_cast<std::size_t>(*choice(1, 9).as("set size"));
    const Ids set = grow_set(c.model(), *seed, shape, size, [](std::uint32_t n) {
        return *rc::gen::inRange<std::uint32_t>(0, n);
    });
    count("set shapes", to_string(shape));
    if (shape == SetShape::bow_tie && shares_only_an_inner_vertex(c.model(), set))
        count("set shapes", "bow-tie at an inner vertex");
    return set;
}

CAUTERY_PROP(Removability, SetTestMatchesBruteForce, 200, ()) {
    const Scenario s = *gen_scenario().as("scenario");
    Carver c = play(s);
    const int sets = *choice(1, 8).as("sets");
    for (int k = 0; k < sets; ++k) {
        const Ids set = random_set(c);
        if (set.empty()) return;
        const ManifoldReport brute = c.model().report_after_removing(set);
        count("sets", std::string(brute.ok() ? "removable" : "not removable") + ", size " +
                          std::to_string(set.size()));
        if (const std::string why = judge_set_test(c.mesh(), set, brute); !why.empty())
            c.fail(why, c.state(), set.front(), s.options);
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
        const ManifoldReport brute = m.report_after_removing(Ids{t});
        count("classified", to_string(classify(c.mesh(), TetId(t)).kind));
        if (const std::string why = judge_classification(c.mesh(), m, t, brute); !why.empty())
            c.fail(why, c.state(), t, s.options);
    }
}

}  // namespace
}  // namespace cautery::props
