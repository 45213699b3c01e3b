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
//
// What grows with the hits of a step is counted too (2026-12-24, issue 11): on the 1M liver a
// step's time fits 0.25 us a unit plus 0.62 us a hit plus 0.42 us a tet removed, so a removable
// target (hit, 3.3.1 test, removal, the simulator's cheap invariants around it) costs about 4
// units of time, though only about 0.2 unit of instructions: it touches tets and vertices no
// other work of the step has brought into the cache (bench/README, 2026-12-24 core3).
//
// The 3.4.2 search's own walk is counted too (2026-12-24, core4): callgrind of sim_step on the
// 10k liver (full mode, --toggle-collect=solve_vertex_singularity): of its 201.6 M instructions
// 145.0 M are the candidates' consider() (set tests 140.9 M), 55.1 M the search itself (its
// breadth-first walk, the paths built, the stars split into components and the extensions
// built, all inlined) over 1.007 M tets walked in 8.6 k searches: 55 instructions a tet, so a
// unit (about 1.3 k instructions) is 24 tets walked. 3.4.3's fan walk is not counted: a fan
// side is walked once and then offered, its set test counting a unit a tet of it.
#pragma once

#include <cstddef>

namespace cautery {

//! The work units of one 3.3.2 set test on a set of `tets` tets.
[[nodiscard]] constexpr std::size_t set_test_work(std::size_t tets) { return tets + 2; }

//! The work units of one exact-search node (ExactSearch counts nodes; a node is one set test
//! with every failing element listed, plus the choices around them).
inline constexpr std::size_t kExactNodeWork = 6;

//! The work units of meeting `hits` targets in a step: per hit its share of the near-tip
//! query, the checks whether it is alive, deferred or known unresolved, its operation and, when
//! it must wait, its queue entry; a unit for every 4 hits (rounded up).
[[nodiscard]] constexpr std::size_t meet_work(std::size_t hits) { return (hits + 3) / 4; }

//! The 3.3.1 test of a target (and the plan of one removable alone).
inline constexpr std::size_t kSingleTestWork = 2;

//! classify() (3.4.1) of a target the 3.3.1 test does not remove.
inline constexpr std::size_t kClassifyWork = 2;

//! The check whether a target counted unresolved is worth a retry: a walk over the stars of
//! its vertices and of their vertices.
inline constexpr std::size_t kRetryCheckWork = 2;

//! Tets a remedy's own walk visits per work unit (3.4.2: a breadth-first node, a tet of a path
//! built, a tet of a star scanned for its components or put in one, a tet of an extension built).
inline constexpr std::size_t kWalkTetsPerUnit = 24;

//! The work units of a walk over `tets` tets: a unit begun counts whole.
[[nodiscard]] constexpr std::size_t walk_work(std::size_t tets) {
    return (tets + kWalkTetsPerUnit - 1) / kWalkTetsPerUnit;
}

//! The work units of applying a plan of `tets` tets: per tet its removal (the surface counters),
//! its record, and the simulator's cheap invariants around it after the step.
[[nodiscard]] constexpr std::size_t apply_work(std::size_t tets) { return 2 * tets; }

}  // namespace cautery
