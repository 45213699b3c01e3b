// What the benchmarks run on: a cached TetGen mesh, carved by the simulator (cautery strokes) so
// that it has a cut surface like in surgery, with targets of each solver outcome picked from it,
// grouped in batches that do not interact (so a batch can be removed, timed, and restored as a
// whole), and the strokes of the simulator-step benchmark, played by sim::Simulator itself.
// Everything random follows one seed.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bench/mesh_cache.h"
#include "core/mesh_data.h"
#include "core/plan.h"
#include "core/solver.h"
#include "core/split_mix64.h"
#include "core/tet_mesh.h"
#include "geom/near_tip.h"
#include "sim/simulated_device.h"
#include "sim/simulator.h"
#include "sim/trocar.h"

namespace cautery::bench {

//! The seeded stream of the workloads (core/split_mix64.h): the same numbers everywhere.
using Rng = SplitMix64;

//! What solve() did with a target; `removable` are surface-layer tets removable alone,
//! `interior` removable tets with no vertex on the surface.
enum class Outcome {
    removable,
    interior,
    simple_path,
    extended_path,
    half_adjacency,
    whole_adjacency,
    exact,
    unresolved,
};
inline constexpr std::size_t kOutcomeCount = 8;
[[nodiscard]] const char* outcome_name(Outcome o);
[[nodiscard]] Outcome outcome_of(const TetMesh& mesh, const Plan& plan);

struct WorkloadOptions {
    std::uint64_t seed = 1;
    std::size_t max_targets = 256;       //!< per outcome
    std::size_t batch_size = 32;         //!< targets removed together between restores
    std::size_t max_candidates = 30000;  //!< tets solved while looking for targets
    std::size_t max_full_solves = 16;    //!< full-mode solves (slow) while looking for targets
    int carve_strokes = 4;               //!< cautery strokes of the carving prelude
    int carve_steps = 4;                 //!< steps per carving stroke
    int sim_steps = 8;       //!< timed steps per stroke (continuing each carving stroke)
    int step_strokes = 256;  //!< more strokes of the step benchmark, each from the carved mesh
    int stroke_steps = 12;   //!< steps of each of those
    //! Per step the tip sweeps sideways and digs, in units of the tet spacing.
    double sweep_per_step = 0.6;
    double dig_per_step = 0.15;
};

//! \brief One cautery stroke as the simulator plays it: a trocar outside the surface, on the
//! line the stroke enters along, and the tip at each step (one device reading a step, 1 kHz).
struct StrokePath {
    sim::Trocar trocar;
    std::vector<Point3> tips;
};

struct Workload {
    MeshSpec spec;
    double generate_seconds = 0;
    bool from_cache = false;
    MeshData data;        //!< the mesh as generated, for the build benchmark
    TetMesh mesh;         //!< carved; every benchmark leaves it exactly as it found it
    MeshData mesh_data;   //!< mesh.to_data(), for the brute-force baselines
    double spacing = 0;   //!< cbrt(volume / tets): the typical tet size
    double diagonal = 0;  //!< of the bounding box
    double radius = 0;    //!< the simulator's default cautery radius (sim::default_radius)
    //! The near-tip query over every tet of the mesh as built (dead ones are filtered), shared
    //! by every simulator run on the mesh.
    std::unique_ptr<NearTipIndex> index;
    std::size_t carved_tets = 0;  //!< removed by the carving prelude
    std::size_t candidates_solved = 0;
    std::array<std::size_t, kOutcomeCount> found{};  //!< targets found per outcome
    //! Per outcome: batches of targets whose plans do not interact.
    std::array<std::vector<std::vector<TetId>>, kOutcomeCount> batches;
    std::vector<TetId> probe_targets;     //!< every target found, for the single-tet test
    std::vector<TetId> singular_targets;  //!< targets not removable alone, for the exact solver
    //! The step benchmark's strokes, each played from the carved mesh and then undone: the
    //! carving strokes carried on, then the others.
    std::vector<StrokePath> strokes;
    double setup_seconds = 0;

    [[nodiscard]] std::size_t num_tets() const { return data.tets.size(); }
    [[nodiscard]] std::size_t batch_targets(Outcome o) const;
    //! One line for the benchmark context: sizes, carving, targets found.
    [[nodiscard]] std::string describe() const;
};

//! \brief Builds, carves and prepares the workload. Checks that batches restore the mesh
//! exactly (throws std::logic_error if not: that would be a bug in core's restore()).
[[nodiscard]] Workload make_workload(const MeshSpec& spec, CachedMesh mesh,
                                     const WorkloadOptions& options);

//! \brief The simulator options of a benchmark run on `w`: its radius, the organ's stiffness,
//! every applied plan recorded (to undo the run), no validation.
[[nodiscard]] sim::SimOptions sim_options(const Workload& w, const SolverOptions& solver);

//! \brief One stroke played by the real simulator (sim::Simulator, the code `cautery sim`
//! runs) through a simulated device replaying the stroke's poses exactly, on the workload's mesh
//! and near-tip index. undo() restores every tet the run removed, newest first.
class StrokeRun {
   public:
    StrokeRun(Workload& w, const StrokePath& path, const sim::SimOptions& options);
    //! \brief One simulator step; false once the stroke is over.
    bool step() { return sim_.step(); }
    [[nodiscard]] const sim::Simulator& simulator() const { return sim_; }
    [[nodiscard]] const sim::RunLog& log() const { return sim_.log(); }
    void undo();

   private:
    TetMesh& mesh_;
    sim::SimulatedDevice device_;
    sim::Simulator sim_;
};

//! \brief Baseline (b): removes t from `mesh` and from its raw-array mirror (removed_at), then
//! runs the independent validator's post-removal check (check_manifold_after) on the mirror;
//! restores t in both and returns false if that finds a problem.
bool remove_with_check(TetMesh& mesh, MeshData& mirror, TetId t, std::int32_t step);

}  // namespace cautery::bench
