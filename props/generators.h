// RapidCheck generators for the property tests: base meshes, pre-carving, pick sequences and
// solver options, all small at small sizes and shrinking towards a 1-cell grid, no pre-carving,
// short sequences and the default options; plus Scenario, the usual bundle of them.
#pragma once

#include <rapidcheck.h>

#include <array>
#include <ostream>
#include <string>
#include <vector>

#include "core/solver.h"
#include "props/carver.h"
#include "props/mesh_pool.h"
#include "props/small_meshes.h"

namespace cautery::props {

//! gen/ shapes, ordered by the smallest mesh each makes (so shrinking reaches small ones).
inline constexpr std::array<const char*, 7> kShapes = {"points", "cube",  "sheet", "cylinder",
                                                       "sphere", "liver", "torus"};
inline constexpr std::array<std::size_t, 10> kTargets = {5,   12,  30,   60,   120,
                                                         250, 500, 1000, 2000, 3000};
inline constexpr std::array<std::size_t, 6> kCarveSteps = {0, 5, 15, 40, 100, 250};

// rc::gen::inRange narrows its range with the size (at size 0 it gives `lo`); that is what we
// want for magnitudes (mesh size, carving length). Choices between kinds use the whole range at
// every size, and still shrink towards `lo`.
inline rc::Gen<int> choice(int lo, int hi) {
    return rc::gen::resize(100, rc::gen::inRange(lo, hi));
}
//! Any 32-bit value at every size (rc::gen::arbitrary gives only 0 at size 0); shrinks to 0.
inline rc::Gen<std::uint32_t> any_u32() {
    return rc::gen::resize(100, rc::gen::arbitrary<std::uint32_t>());
}

//! \brief A base mesh: a grid (kinds 0-2), a small star with an inner vertex or edge (3-4, so
//! that even the smallest cases have inner vertices and edges), a gen/ shape (5-10) or a
//! reference file (11).
inline rc::Gen<MeshSpec> gen_mesh_spec() {
    return rc::gen::apply(
        [](int kind, int x, int y, int z, int shape, int target, int seed, int file, int small) {
            if (kind < 3) return MeshSpec::grid(x, y, z);
            if (kind < 5) {
                const auto& names = small_base_mesh_names();
                return MeshSpec::small(names[static_cast<std::size_t>(small) % names.size()]);
            }
            if (kind < 11) {
                const std::string name = kShapes[static_cast<std::size_t>(shape)];
                std::size_t tets = kTargets[static_cast<std::size_t>(target)];
                return MeshSpec::shape(name, tets, static_cast<std::uint64_t>(seed));
            }
            return MeshSpec::reference(kReferenceFiles[static_cast<std::size_t>(file)]);
        },
        choice(0, 12), rc::gen::inRange(1, 5), rc::gen::inRange(1, 5), rc::gen::inRange(1, 4),
        choice(0, static_cast<int>(kShapes.size())),
        rc::gen::scale(1.6, rc::gen::inRange(0, static_cast<int>(kTargets.size()))), choice(0, 4),
        rc::gen::inRange(0, static_cast<int>(std::size(kReferenceFiles))), choice(0, 1000));
}

inline rc::Gen<CarveSpec> gen_carve_spec() {
    return rc::gen::apply(
        [](int steps, int seed, int style) {
            return CarveSpec{kCarveSteps[static_cast<std::size_t>(steps)],
                             static_cast<std::uint64_t>(seed),
                             static_cast<CarveSpec::Style>(style)};
        },
        rc::gen::scale(1.6, rc::gen::inRange(0, static_cast<int>(kCarveSteps.size()))),
        choice(0, 4), choice(0, 3));
}

//! \brief One pick; undo only when `with_undo`.
inline rc::Gen<Pick> gen_pick(bool with_undo) {
    return rc::gen::apply(
        [with_undo](int kind, std::uint32_t a, std::uint32_t b) {
            // Shrinks towards random picks.
            if (kind < 3) return Pick::random(a);
            if (kind < 7) return Pick::tool(a, b);
            if (kind < 10 || !with_undo) return Pick::singular(a, b);
            return Pick::undo();
        },
        choice(0, 11), any_u32(), any_u32());
}

//! \brief Up to about size / 3 picks.
inline rc::Gen<std::vector<Pick>> gen_picks(bool with_undo) {
    return rc::gen::scale(0.35, rc::gen::container<std::vector<Pick>>(gen_pick(with_undo)));
}

//! \brief Solver options around the defaults (which they shrink to): either mode, both
//! criteria, path depths 1..10, with or without the extended heuristic and the restriction.
inline rc::Gen<SolverOptions> gen_options() {
    return rc::gen::apply(
        [](int mode, int criterion, int depth_cut, int extended, int restrict, int bound) {
            SolverOptions o = small_exact_options();
            o.mode = mode < 2 ? SolverMode::full : SolverMode::paper;
            o.criterion = criterion < 4 ? Criterion::cardinality : Criterion::volume;
            o.max_path_depth = 10 - depth_cut;
            o.extended_paths = extended < 3;
            o.restrict_to_target_vertices = restrict < 4;
            o.exact_bound = 6 - bound;
            return o;
        },
        choice(0, 4), choice(0, 5), choice(0, 10), choice(0, 4), choice(0, 5), choice(0, 4));
}

//! \brief Options for the paper's algorithm only (restriction on; either criterion).
inline rc::Gen<SolverOptions> gen_paper_options() {
    return rc::gen::apply(
        [](int depth_cut, bool no_extended, int criterion) {
            SolverOptions o = small_exact_options();
            o.mode = SolverMode::paper;
            o.max_path_depth = 10 - depth_cut;
            o.extended_paths = !no_extended;
            o.criterion = criterion < 2 ? Criterion::cardinality : Criterion::volume;
            return o;
        },
        choice(0, 10), rc::gen::arbitrary<bool>(), choice(0, 3));
}

//! Targets for the solver properties: mostly singular tets, so the heuristics run.
inline std::vector<Pick> solver_targets(std::size_t n) {
    return *rc::gen::container<std::vector<Pick>>(
                n,
                rc::gen::apply(
                    [](bool any, std::uint32_t a, std::uint32_t b) {
                        return any ? Pick::tool(a, b) : Pick::singular(a, b);
                    },
                    rc::gen::weightedElement<bool>({{4, false}, {1, true}}), any_u32(), any_u32()))
                .as("targets");
}

//! \brief A base mesh, its pre-carving, a property's own picks and options.
struct Scenario {
    MeshSpec mesh;
    CarveSpec carve;
    std::vector<Pick> picks;
    SolverOptions options;
};

inline std::string picks_code(const std::vector<Pick>& picks) {
    std::string s = "{";
    for (std::size_t i = 0; i < picks.size(); ++i) s += (i ? ", " : "") + to_code(picks[i]);
    return s + "}";
}

inline void showValue(const Scenario& s, std::ostream& os) {
    os << "\n// Replay (props/ helpers): the carved mesh, then the picks\n"
       << "Carver c = carve_afresh(" << to_code(s.mesh) << ", " << to_code(s.carve) << ");\n"
       << "c.run(std::vector<Pick>" << picks_code(s.picks) << ", " << to_code(s.options) << ");\n";
}

inline rc::Gen<Scenario> gen_scenario(bool with_undo = true) {
    return rc::gen::build<Scenario>(rc::gen::set(&Scenario::mesh, gen_mesh_spec()),
                                    rc::gen::set(&Scenario::carve, gen_carve_spec()),
                                    rc::gen::set(&Scenario::picks, gen_picks(with_undo)),
                                    rc::gen::set(&Scenario::options, gen_options()));
}

//! \brief The carved mesh of a scenario (cached), copied so the property may change it, with
//! the scenario's own picks applied (each step checked).
inline Carver play(const Scenario& s) {
    Carver c = *carved(s.mesh, s.carve);
    c.context = to_code(s.mesh) + " carved by " + to_code(s.carve) + ", then picks " +
                picks_code(s.picks) + " with " + to_code(s.options);
    c.run(s.picks, s.options);
    return c;
}

}  // namespace cautery::props
