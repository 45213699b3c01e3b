// The simulator's seeded random numbers: the tree's SplitMix64 and the distributions the
// simulator needs, written out by hand so that a seed gives the same run with any standard
// library (std::*_distribution is implementation-defined).
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

#include "core/split_mix64.h"

namespace cautery::sim {

//! \brief The tree's SplitMix64 stream (core/split_mix64.h) with the simulator's
//! distributions on top.
class Random : public SplitMix64 {
   public:
    using SplitMix64::SplitMix64;

    //! \brief Standard normal, Box-Muller (one value per call; the second is dropped to keep
    //! the stream easy to reason about).
    double normal() {
        const double u1 = 1.0 - uniform();  // (0, 1]: log() stays finite
        const double u2 = uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
    }
    //! \brief True with probability p.
    bool chance(double p) { return uniform() < p; }
};

}  // namespace cautery::sim
