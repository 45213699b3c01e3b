// Fuzz target: short removal sequences on small meshes (at most 300 tets), the fast one. The
// same operations and the same checks after each as removal_sequence (the heuristics, the plan
// checks, the independent validator on the touched stars), without the exact search and without
// periodic whole-mesh checks, so that an execution costs a fraction of a millisecond. Format:
// fuzz/README.md, "removal_fast".
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fuzz/failure.h"
#include "fuzz/fuzz_meshes.h"
#include "fuzz/removal_harness.h"
#include "fuzz/removal_input.h"
#include "fuzz/removal_mutator.h"

namespace {

using namespace cautery;
using namespace cautery::fuzz;

// Version 1: the mesh (an index into fast_meshes()), then at most 8 operations: long carving
// sequences are removal_sequence's job.
constexpr RemovalFormat kFormat{1, 1, 8};
constexpr RemovalLimits kLimits{12, false};
constexpr std::size_t kMaxTets = 300;

// The meshes of the table with at most kMaxTets tets: the 150-tet TetGen families that stay
// that small, the two smaller grids, and two reference files.
const std::vector<MeshKey>& fast_meshes() {
    static const std::vector<MeshKey> keys = [] {
        std::vector<MeshKey> k;
        for (const MeshKey& key : all_mesh_keys()) {
            const std::string& f = family_names()[key.family];
            const bool small_tetgen = is_tetgen_family(key.family) && key.size == 0 &&
                                      f != "torus" && f != "liver" && f != "sphere";
            if (small_tetgen || (f == "grid" && key.size <= 1) || f == "ref-cube_low_res" ||
                f == "ref-msh4_cube")
                k.push_back(key);
        }
        return k;
    }();
    return keys;
}

// CAUTERY_FUZZ_STATS=1: at exit, the inputs run and the operations they carried out (the
// throughput figures report operations per CPU second beside executions).
std::size_t g_inputs = 0, g_operations = 0;
void print_stats() {
    std::fprintf(stderr, "cautery fuzz stats: %zu inputs run, %zu operations\n", g_inputs,
                 g_operations);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
    init_mesh_table(argc, argv, fast_meshes(), /*always=*/true);
    for (const MeshKey& key : fast_meshes())
        if (fuzz_mesh(key).data.tets.size() > kMaxTets)
            report_and_abort("removal_fast: " + key.name() + " has " +
                             std::to_string(fuzz_mesh(key).data.tets.size()) + " tets (at most " +
                             std::to_string(kMaxTets) + ")");
    if (std::getenv("CAUTERY_FUZZ_STATS") != nullptr) std::atexit(print_stats);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static RemovalInput input;
    if (!decode(kFormat, data, size, input)) return -1;  // not this encoding: keep it out
    static RemovalHarness h;
    const auto& keys = fast_meshes();
    h.reset(fuzz_mesh(keys[input.header[0] % keys.size()]), full_check_from_env(FullCheck::local));
    const bool thorough = explain_rejections({data, size});
    h.set_explain(thorough);
    h.set_cross_checks(thorough);
    for (const RemovalOp& op : input.operations()) h.run(op, kLimits);
    finish_input(h);
    ++g_inputs;
    g_operations += input.operations().size();
    return 0;
}

// The structure-aware mutator's format (removal_mutator_hooks.cc, libFuzzer builds).
const cautery::fuzz::RemovalFormat& cautery::fuzz::removal_target_format() { return kFormat; }
