// The one seeded random stream of the tree: SplitMix64 (Steele, Lea, Flood) and the few
// conversions its users need, written out by hand so that a seed gives the same numbers with any
// compiler and standard library (std::*_distribution is implementation-defined). Used by the
// generators, the simulator, the benchmarks and the fuzzers' mesh table; core's algorithm itself
// uses no randomness.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace cautery {

//! \brief SplitMix64: a small, fast, well-mixed 64-bit generator; a copy replays its stream.
class SplitMix64 {
   public:
    explicit SplitMix64(std::uint64_t seed) : state_(seed) {}

    //! \brief The next 64 random bits.
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    //! \brief Uniform in [0, 1), 53 bits.
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    //! \brief Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    //! \brief next() % n, for n > 0 (the modulo bias is below 2^-40 for n < 2^24).
    std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }
    //! \brief Fisher-Yates, from the back, with below().
    template <class T>
    void shuffle(std::vector<T>& v) {
        for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[below(i)]);
    }

   private:
    std::uint64_t state_;
};

}  // namespace cautery
