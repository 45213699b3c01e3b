// The structure-aware mutator of the removal inputs: it decodes an input (removal_input.h),
// edits its operations (an argument nudged, an operation inserted, deleted, duplicated, moved
// or changed in kind, a header byte, a block copied) and encodes it again, so that a mutation
// changes one thing and leaves the rest of the sequence meaning what it meant. A byte-level
// pass (libFuzzer's own mutator, handed in) runs now and then for variety; its result is
// re-encoded canonically too. removal_mutator_hooks.cc turns these into libFuzzer's
// LLVMFuzzerCustomMutator and LLVMFuzzerCustomCrossOver for the targets that link it.
#pragma once

#include <cstddef>
#include <cstdint>

#include "fuzz/removal_input.h"

namespace cautery::fuzz {

//! libFuzzer's byte mutator (LLVMFuzzerMutate) or a stand-in: mutates data[0..size) in place
//! within max_size bytes, returns the new size.
using ByteMutator = std::size_t (*)(std::uint8_t* data, std::size_t size, std::size_t max_size);

//! \brief Mutates the input in data[0..size) in place (at most max_size bytes); returns the new
//! size. Deterministic in `seed`. Whatever it is given (even another version), the result
//! decodes under `format`. `bytes` may be null (no byte-level pass).
[[nodiscard]] std::size_t mutate_removal_input(const RemovalFormat& format, std::uint8_t* data,
                                               std::size_t size, std::size_t max_size,
                                               unsigned seed, ByteMutator bytes);

//! \brief A child of two inputs: the first's header, a prefix of its operations, then a run of
//! the second's, then possibly the rest of the first's. Written to out (at most max_out_size
//! bytes); returns its size, 0 when either parent does not decode.
[[nodiscard]] std::size_t cross_over_removal_inputs(const RemovalFormat& format,
                                                    const std::uint8_t* data1, std::size_t size1,
                                                    const std::uint8_t* data2, std::size_t size2,
                                                    std::uint8_t* out, std::size_t max_out_size,
                                                    unsigned seed);

//! \brief The format of the target this binary is (defined by each removal target; read by the
//! hooks).
[[nodiscard]] const RemovalFormat& removal_target_format();

}  // namespace cautery::fuzz
