// Fuzz target: the heuristic solver against the exact one on small neighbourhoods. The input
// picks a small mesh, carves it a little, then asks for targets; for each, solve() and
// solve_exact() must agree as specified (fuzz/README.md, "differential_solver").
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/exact_solver.h"
#include "core/removability.h"
#include "core/solver.h"
#include "fuzz/byte_reader.h"
#include "fuzz/fuzz_meshes.h"
#include "fuzz/removal_harness.h"
#include "fuzz/removal_input.h"

namespace {

using namespace cautery;
using namespace cautery::fuzz;

constexpr std::uint8_t kVersion = 1;
constexpr std::size_t kMaxCarve = 24;
constexpr std::size_t kMaxQueries = 8;
constexpr std::array<std::size_t, 3> kNodeLimits = {300, 3000, 10000};

// Small meshes only: the exact search must be able to finish.
const std::vector<MeshKey>& small_meshes() {
    static const std::vector<MeshKey> keys = [] {
        std::vector<MeshKey> k;
        for (const MeshKey& key : all_mesh_keys()) {
            const std::string& f = family_names()[key.family];
            if ((is_tetgen_family(key.family) && key.size == 0) || (f == "grid" && key.size <= 1) ||
                f == "ref-cube_low_res" || f == "ref-msh4_cube" || f == "ref-liver")
                k.push_back(key);
        }
        return k;
    }();
    return keys;
}

std::string list(const std::vector<TetId>& tets) {
    std::string s = "{";
    for (std::size_t i = 0; i < tets.size(); ++i) {
        if (i > 0) s += ',';
        s += std::to_string(tets[i].value());
    }
    return s + "}";
}

bool shares_vertex(const MeshData& d, TetId a, TetId b) {
    for (auto u : d.tets[a.value()])
        for (auto v : d.tets[b.value()])
            if (u == v) return true;
    return false;
}

void query(RemovalHarness& h, TetId target, SolverOptions o, int bound, std::size_t limit,
           std::size_t quota) {
    const MeshData& data = h.base().data;
    if (o.mode == SolverMode::full) {  // the solver's own fallback then is the same search
        o.exact_bound = bound;
        o.exact_node_limit = limit;
    }
    const Plan plan = solve(h.mesh(), target, o);
    h.check_plan(plan, target, o);
    ExactOptions eo;
    eo.bound = bound;
    eo.node_limit = limit;
    eo.restrict_to_target_vertices = o.restrict_to_target_vertices;
    const ExactResult ex = solve_exact(h.mesh(), target, eo);

    const std::string where = "target " + std::to_string(target.value()) + ", " + describe(o) +
                              ": solve -> " + to_string(plan.strategy) + " " + list(plan.tets) +
                              "; solve_exact(bound " + std::to_string(bound) + ", nodes " +
                              std::to_string(limit) + ") -> found " + std::to_string(ex.found) +
                              " complete " + std::to_string(ex.complete) + " " + list(ex.tets) +
                              " after " + std::to_string(ex.nodes) + " nodes";

    // The exact answer on its own.
    if (!ex.found && !ex.tets.empty()) h.fail("exact: no set found means an empty set", where);
    if (ex.found) {
        if (!std::is_sorted(ex.tets.begin(), ex.tets.end()) ||
            std::adjacent_find(ex.tets.begin(), ex.tets.end()) != ex.tets.end())
            h.fail("exact: sorted distinct tets", where);
        if (!std::binary_search(ex.tets.begin(), ex.tets.end(), target))
            h.fail("exact: the set contains the target", where);
        if (ex.tets.size() > static_cast<std::size_t>(bound))
            h.fail("exact: the set fits the bound", where);
        for (TetId t : ex.tets) {
            if (!h.mesh().alive(t)) h.fail("exact: the set is alive", where);
            if (eo.restrict_to_target_vertices && !shares_vertex(data, t, target))
                h.fail("exact: the set stays in the target's vertex stars", where);
        }
        if (!is_removable_set(h.mesh(), ex.tets)) h.fail("exact: the set passes 3.3.2", where);
        if (!h.validator_accepts_removal(ex.tets))
            h.fail("exact: the set is removable per the independent validator", where);
    }

    // The resumable search (what a real-time caller spreads over several steps): on the unchanged
    // mesh, any quotas give exactly the one-call result and node count. Checked on the cheapest
    // queries (the smallest node limit), in quotas of 1 to 8 nodes taken from the input.
    if (limit == kNodeLimits[0]) {
        ExactSearch search(h.mesh(), target, eo);
        std::size_t calls = 0;
        while (!search.advance(quota)) ++calls;
        const ExactResult& r = search.result();
        if (search.target() != target || search.options().bound != bound ||
            search.nodes() != r.nodes)
            h.fail("resumable exact search: target, options and node count as given", where);
        if (r.tets != ex.tets || r.found != ex.found || r.complete != ex.complete ||
            r.nodes != ex.nodes)
            h.fail("resumable exact search in quotas of " + std::to_string(quota) +
                       " gives the one-call result",
                   where + "; resumed " + std::to_string(calls) + " times -> found " +
                       std::to_string(r.found) + " complete " + std::to_string(r.complete) + " " +
                       list(r.tets) + " after " + std::to_string(r.nodes) + " nodes");
    }

    // The heuristic's plan on its own.
    if (plan.resolved() && !h.validator_accepts_removal(plan.tets))
        h.fail("heuristic: the plan is removable per the independent validator", where);

    // Agreement.
    if (plan.resolved() && ex.found && ex.complete && plan.tets.size() < ex.tets.size())
        h.fail("heuristic never smaller than the exact minimum", where);
    if (plan.resolved() && !ex.found && ex.complete &&
        plan.tets.size() <= static_cast<std::size_t>(bound)) {
        const bool in_space = !eo.restrict_to_target_vertices ||
                              std::all_of(plan.tets.begin(), plan.tets.end(),
                                          [&](TetId t) { return shares_vertex(data, t, target); });
        if (in_space)
            h.fail("a complete exact search that finds nothing rules out the heuristic's plan",
                   where);
    }
    if (o.mode == SolverMode::full && bound > 0 && ex.found && !plan.resolved())
        h.fail("full mode resolves whatever its exact fallback can", where);
    if (plan.strategy == Strategy::exact && plan.tets != ex.tets)
        h.fail("an 'exact' plan is the exact solver's set", where);
    if (ex.found && ex.complete && ex.tets.size() == 1 && plan.strategy != Strategy::single)
        h.fail("a target removable alone gets the 'single' plan", where);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
    init_mesh_table(argc, argv, small_meshes());
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    ByteReader in(data, size);
    if (size < 3 || in.u8() != kVersion) return -1;
    const auto& keys = small_meshes();
    static RemovalHarness h;
    h.reset(fuzz_mesh(keys[in.u8() % keys.size()]), full_check_from_env());

    const std::size_t carve = in.u8() % (kMaxCarve + 1);
    for (std::size_t i = 0; i < carve; ++i) {
        const std::uint16_t k = in.u16();
        const TetId t = h.kth_alive(k);
        RemovalOp op;
        op.kind = OpKind::remove_kth;
        op.k[0] = k;
        h.begin_op("carve", op, {&t, 1});
        if (t.valid()) (void)h.remove_with_solver(t, default_fuzz_options());
    }
    for (std::size_t q = 0; q < kMaxQueries && !in.empty(); ++q) {
        const std::uint16_t k = in.u16();
        const std::uint8_t options_byte = in.u8();
        const SolverOptions o = solver_options_from_byte(options_byte);
        const std::uint8_t b = in.u8();
        const int bound = 1 + b % 6;
        const std::size_t limit = kNodeLimits[(b / 6) % kNodeLimits.size()];
        const bool apply = (b & 0x80) != 0;
        const TetId t = h.kth_alive(k);
        if (!t.valid()) break;
        RemovalOp op;
        op.kind = OpKind::remove_kth;
        op.k[0] = k;
        op.options = options_byte;
        h.begin_op("query", op, {&t, 1});
        const std::size_t quota = 1 + (k >> 8) % 8;
        query(h, t, o, bound, limit, quota);
        if (apply) {
            // A resumable search for the target, advanced by a quota of 0-7 nodes, then the
            // plan applied: if that removed the target, the search's next step ends it, not
            // found and not complete (exact_solver.h: a target that died stops the search).
            ExactOptions eo;
            eo.bound = bound;
            eo.node_limit = limit;
            eo.restrict_to_target_vertices = o.restrict_to_target_vertices;
            ExactSearch pending(h.mesh(), t, eo);
            const bool ended_before = pending.advance(quota - 1);
            if (h.remove_with_solver(t, o) && !ended_before) {
                const bool ended = pending.advance(quota);
                const ExactResult& r = pending.result();
                if (!ended || !pending.finished() || r.found || r.complete || !r.tets.empty())
                    h.fail("an exact search whose target died ends, not found and not complete",
                           "target " + std::to_string(t.value()) + ": advance() gives " +
                               std::to_string(ended) + ", found " + std::to_string(r.found) +
                               ", complete " + std::to_string(r.complete) + ", " +
                               std::to_string(r.tets.size()) + " tets");
            }
        }
    }
    finish_input(h);
    return 0;
}
