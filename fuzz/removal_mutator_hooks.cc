// libFuzzer's custom mutator hooks for the removal targets (linked into their libFuzzer builds
// only): operations are mutated, not bytes (removal_mutator.h). CAUTERY_FUZZ_MUTATOR=bytes
// falls back to libFuzzer's byte mutator and its own crossover, for comparisons.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "fuzz/removal_mutator.h"

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

namespace {

bool structure_aware() {
    static const bool on = [] {
        const char* env = std::getenv("CAUTERY_FUZZ_MUTATOR");
        return env == nullptr || std::strcmp(env, "bytes") != 0;
    }();
    return on;
}

}  // namespace

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size,
                                               std::size_t max_size, unsigned int seed) {
    if (!structure_aware()) return LLVMFuzzerMutate(data, size, max_size);
    return cautery::fuzz::mutate_removal_input(cautery::fuzz::removal_target_format(), data, size,
                                               max_size, seed, LLVMFuzzerMutate);
}

extern "C" std::size_t LLVMFuzzerCustomCrossOver(const std::uint8_t* data1, std::size_t size1,
                                                 const std::uint8_t* data2, std::size_t size2,
                                                 std::uint8_t* out, std::size_t max_out_size,
                                                 unsigned int seed) {
    // Refused (0): libFuzzer then picks another mutation, its default ones in `bytes` mode
    // (LLVMFuzzerMutate includes its own corpus crossover), which makes that mode libFuzzer's
    // plain behaviour.
    if (!structure_aware()) return 0;
    return cautery::fuzz::cross_over_removal_inputs(cautery::fuzz::removal_target_format(), data1,
                                                    size1, data2, size2, out, max_out_size, seed);
}
