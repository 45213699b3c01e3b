// The simulator's seeded random numbers: SplitMix64 and the few distributions it needs, written
// out by hand so that a seed gives the same run with any standard library (std::*_distribution
// is implementation-defined).
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

namespace cautery::sim {

//! \brief SplitMix64 (Steele, Lea, Flood): a small, fast, well-mixed 64-bit generator.
class Random {
   public:
    explicit Random(std::uint64_t seed) : state_(seed) {}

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
    //! \brief Standard normal, Box-Muller (one value per call; the second is dropped to keep
    //! the stream easy to reason about).
    double normal() {
        const double u1 = 1.0 - uniform();  // (0, 1]: log() stays finite
        const double u2 = uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
    }
    //! \brief True with probability p.
    bool chance(double p) { return uniform() < p; }

   private:
    std::uint64_t state_;
};

}  // namespace cautery::sim
