// Counts the bytes the process really takes from the heap while a measurement is on: the bench
// binary replaces the global operator new/delete, so memory per tet is measured, not estimated.
#pragma once

#include <cstddef>
#include <cstdint>

namespace cautery::bench {

//! \brief Counts heap traffic while alive (one at a time). Counting is off otherwise, so the
//! timed benchmarks pay nothing for the hook beyond one load of a flag per allocation.
//! Sizes are malloc_usable_size, so allocator rounding is included (malloc headers are not).
class HeapMeasurement {
   public:
    HeapMeasurement();
    ~HeapMeasurement();
    HeapMeasurement(const HeapMeasurement&) = delete;
    HeapMeasurement& operator=(const HeapMeasurement&) = delete;

    //! Bytes allocated minus bytes freed since construction.
    [[nodiscard]] std::int64_t live_bytes() const;
    //! The highest live_bytes() reached so far.
    [[nodiscard]] std::int64_t peak_bytes() const;
    //! Number of operator new calls since construction.
    [[nodiscard]] std::int64_t allocations() const;
};

}  // namespace cautery::bench
