// The solver's counted work, in units that follow cost: a 3.3.2 set test costs more the more
// tets its set has, while an exact-search node costs about the same whatever its set (its set
// test lists every failing element and the search scans their stars for choices). A budget in
// these units bounds time, not just a count of calls; nothing here reads the clock.
//
// Measured with callgrind on the bench's sim_step workload (10k cube and liver, full mode,
// 2026-12-21): a heuristic set test of n tets costs about 1.3k instructions x (n + 2) (n = 2:
// 5.7-6.6k, 5: 9.2-9.3k, 10: 14.6-15.2k, 20 and more: 22-30k); an exact node 5.8k-12.2k for
// sets of 1 to 6 tets, with no trend in the size (mean about 7.5k). So a unit is about one tet
// of a set test, a set test costs its tets + 2 and an exact node 6.
#pragma once

#include <cstddef>

namespace cautery {

//! The work units of one 3.3.2 set test on a set of `tets` tets.
[[nodiscard]] constexpr std::size_t set_test_work(std::size_t tets) { return tets + 2; }

//! The work units of one exact-search node (ExactSearch counts nodes; a node is one set test
//! with every failing element listed, plus the choices around them).
inline constexpr std::size_t kExactNodeWork = 6;

}  // namespace cautery
