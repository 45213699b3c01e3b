// Fuzz target: a removal sequence on a cached mesh, the deep one (every mesh of the table, the
// exact fallback, periodic full checks). The input picks the mesh and then a versioned list of
// operations (solver removals, cautery steps, batches, single removals, undo);
// removal_harness.h checks every step. Format: fuzz/README.md, "removal_sequence".
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_meshes.h"
#include "fuzz/removal_harness.h"
#include "fuzz/removal_input.h"
#include "fuzz/removal_mutator.h"

namespace {

using namespace cautery;
using namespace cautery::fuzz;

// Version 1: family, size, seed, period, then at most 48 operations (each op costs).
constexpr RemovalFormat kFormat{1, 4, 48};
constexpr RemovalLimits kLimits{24, true};

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
    init_mesh_table(argc, argv, all_mesh_keys());
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static RemovalInput input;
    if (!decode(kFormat, data, size, input)) return -1;  // not this encoding: keep it out
    const auto& hdr = input.header;
    const std::size_t period = 1 + hdr[3] % 8;
    static RemovalHarness h;
    h.reset(fuzz_mesh(mesh_key(hdr[0], hdr[1], hdr[2])), full_check_from_env());
    const bool thorough = explain_rejections({data, size});
    h.set_explain(thorough);
    h.set_cross_checks(thorough);
    std::size_t n = 0;
    for (const RemovalOp& op : input.operations()) {
        h.run(op, kLimits);
        if (++n % period == 0) h.full_check();
    }
    finish_input(h);
    return 0;
}

// The structure-aware mutator's format (removal_mutator_hooks.cc, libFuzzer builds).
const cautery::fuzz::RemovalFormat& cautery::fuzz::removal_target_format() { return kFormat; }
