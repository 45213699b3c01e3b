// Test helpers for the remedies of 3.4.2 and 3.4.3 run on their own: a sink that records what a
// remedy offers (and answers as the test says), one that keeps the best candidate under the
// cardinality criterion judged by the independent validator instead of the set test, and the
// surface read from the raw arrays by brute force. Header-only, for the unit tests of core/.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "core/candidate_sink.h"
#include "core/classification.h"
#include "core/solver_options.h"
#include "core/tet_mesh.h"
#include "testkit/carving.h"

namespace cautery::testkit {

//! Records every offer in order. Accepts a candidate when `accept` says so (never by default);
//! settled_below() and stopped() answer from `settled` and `stop_after` (never by default).
class RecordingSink final : public CandidateSink {
   public:
    struct Offer {
        TetSet set;
        Strategy strategy;
    };
    std::function<bool(const TetSet&)> accept;
    std::function<bool(std::size_t)> settled;
    std::size_t stop_after = 0;  //!< stopped() once this many offers were made (0: never)
    std::vector<Offer> offers;

    bool consider(const TetSet& s, Strategy strategy) override {
        const bool kept = accept && accept(s);
        offers.push_back({s, strategy});
        return kept;
    }
    [[nodiscard]] bool settled_below(std::size_t size) const override {
        return settled && settled(size);
    }
    [[nodiscard]] bool stopped() const override {
        return stop_after > 0 && offers.size() >= stop_after;
    }
};

//! The solver's policy under the cardinality criterion (keep a strictly smaller candidate that
//! is removable; settled at the kept size), with the validator judging removability.
class ValidatorJudgedSink final : public CandidateSink {
   public:
    explicit ValidatorJudgedSink(const TetMesh& mesh) : mesh_(mesh) {}
    bool consider(const TetSet& s, Strategy strategy) override {
        if (best && s.size() >= best->size()) return false;
        if (!report_after_removing(mesh_, s.tets()).ok()) return false;
        best = s;
        best_strategy = strategy;
        return true;
    }
    [[nodiscard]] bool settled_below(std::size_t size) const override {
        return best && size >= best->size();
    }
    [[nodiscard]] bool stopped() const override { return false; }

    std::optional<TetSet> best;
    Strategy best_strategy = Strategy::unresolved;

   private:
    const TetMesh& mesh_;
};

//! \brief f(mesh, target, classification) for every singular alive tet of the 3x3x2 Kuhn grids
//! carved by `steps` solver removals (no exact search) with seeds 1..seeds.
template <class F>
void for_each_carved_singular_target(unsigned seeds, int steps, F&& f) {
    SolverOptions carve;
    carve.exact_bound = 0;
    for (unsigned seed = 1; seed <= seeds; ++seed) {
        const TetMesh m = carved_grid(3, 3, 2, seed, steps, carve);
        for (std::uint32_t i = 0; i < m.num_tets(); ++i) {
            if (!m.alive(TetId(i))) continue;
            const Classification c = classify(m, TetId(i));
            if (c.kind != SingularityKind::none) f(m, TetId(i), c);
        }
    }
}

//! The alive tets other than `target` that share a vertex with it (the search space of the
//! locality criterion), by id.
inline std::vector<TetId> tets_around(const TetMesh& m, TetId target) {
    std::vector<TetId> local;
    for (std::uint32_t i = 0; i < m.num_tets(); ++i) {
        const TetId t(i);
        if (t == target || !m.alive(t)) continue;
        bool touches = false;
        for (VertexId v : m.vertices(target)) touches = touches || m.contains(t, v);
        if (touches) local.push_back(t);
    }
    return local;
}

//! The connected components of the star of `u` minus `without`, by brute force: the alive tets
//! with corner u, joined when they share three corners (a face containing u). Each component in
//! id order, the components in the order of their first tet.
inline std::vector<std::vector<std::uint32_t>> raw_star_components(
    const MeshData& data, std::uint32_t u, const std::set<std::uint32_t>& without = {}) {
    std::vector<std::uint32_t> star;
    for (std::uint32_t t = 0; t < data.tets.size(); ++t) {
        const auto& c = data.tets[t];
        if (is_alive(data, t) && !without.count(t) && std::find(c.begin(), c.end(), u) != c.end())
            star.push_back(t);
    }
    const auto shared = [&](std::uint32_t s, std::uint32_t t) {
        int n = 0;
        for (std::uint32_t a : data.tets[s])
            for (std::uint32_t b : data.tets[t]) n += a == b ? 1 : 0;
        return n;
    };
    std::vector<int> comp(star.size(), -1);
    std::vector<std::vector<std::uint32_t>> result;
    for (std::size_t s = 0; s < star.size(); ++s) {
        if (comp[s] >= 0) continue;
        const int k = static_cast<int>(result.size());
        std::vector<std::size_t> stack{s};
        comp[s] = k;
        while (!stack.empty()) {
            const std::size_t x = stack.back();
            stack.pop_back();
            for (std::size_t y = 0; y < star.size(); ++y)
                if (comp[y] < 0 && shared(star[x], star[y]) == 3) comp[y] = k, stack.push_back(y);
        }
        std::vector<std::uint32_t>& c = result.emplace_back();
        for (std::size_t y = 0; y < star.size(); ++y)
            if (comp[y] == k) c.push_back(star[y]);  // ascending: star is
    }
    return result;
}

//! The surface of the alive tets of `data`, by brute force: each face (sorted corners) that
//! belongs to exactly one alive tet.
inline std::set<std::array<std::uint32_t, 3>> raw_surface_faces(const MeshData& data) {
    std::map<std::array<std::uint32_t, 3>, int> count;
    for (std::size_t i = 0; i < data.tets.size(); ++i) {
        if (!is_alive(data, i)) continue;
        for (int skip = 0; skip < 4; ++skip) {
            std::array<std::uint32_t, 3> f{};
            int k = 0;
            for (int c = 0; c < 4; ++c)
                if (c != skip)
                    f[static_cast<std::size_t>(k++)] = data.tets[i][static_cast<std::size_t>(c)];
            std::sort(f.begin(), f.end());
            ++count[f];
        }
    }
    std::set<std::array<std::uint32_t, 3>> surface;
    for (const auto& [f, n] : count)
        if (n == 1) surface.insert(f);
    return surface;
}

}  // namespace cautery::testkit
