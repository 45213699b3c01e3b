// Internal: the only place that talks to TetGen. tetgen.h defines macros (REAL, fsymself, ...)
// and is included in tetgen_runner.cc only.
#pragma once

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/mesh_data.h"

namespace cautery::gen::detail {

//! A piecewise linear complex: points (surface vertices, then free points that TetGen keeps
//! as interior vertices) and facets (one planar polygon each, vertex indices into points).
struct Plc {
    std::vector<Point3> points;
    std::vector<std::vector<std::uint32_t>> facets;
};

//! A background mesh with a desired local mesh size at each of its points (TetGen's -m).
struct SizeField {
    MeshData mesh;
    std::vector<double> sizes;  //!< one per point
};

//! \brief Runs TetGen on `plc` with `switches` (e.g. "pq1.4a0.01Q"; without 'p' the points are
//! tetrahedralized as a Delaunay point set and facets are ignored). With `background` (and 'm'
//! in the switches) its sizes drive the refinement.
//! Output tets are positively oriented; unused points are dropped (the order of the others kept).
//! TetGen runs in a forked child process (its error path crashes in-process, see the .cc), so a
//! failure, a crash or a failed assert in TetGen becomes a std::runtime_error carrying what TetGen
//! printed. Thread-safe: runs hold generation_lock() (see there).
//! \brief The process-wide lock that generate() holds for its whole run, and run_tetgen() for
//! each run. A forked child inherits every lock as it was at the fork: glibc's malloc handles this,
//! but the sanitizers' allocators (GCC 12) do not, so a child forked while another thread is
//! inside malloc can deadlock. Generating under one lock keeps our own threads out of the way;
//! in sanitizer builds, other threads of the host should not allocate during a generate() call.
[[nodiscard]] std::recursive_mutex& generation_lock();

//! `time_limit_seconds` > 0: a TetGen run that takes longer is killed and reported as a
//! std::runtime_error ("did not finish within ... s"); 0 waits as long as TetGen takes.
[[nodiscard]] MeshData run_tetgen(const Plc& plc, const std::string& switches,
                                  const SizeField* background = nullptr,
                                  double time_limit_seconds = 0);

}  // namespace cautery::gen::detail
