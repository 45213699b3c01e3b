// What the benchmarks run on: a cached TetGen mesh, carved by a simulated cautery so that it has
// a cut surface like in surgery (cautery strokes), with targets of each solver outcome picked from
// it, grouped in batches that do not interact (so a batch can be removed, timed, and restored as a
// whole), and the tip path of the simulator-step benchmark. Everything random follows one seed.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "bench/centroid_grid.h"
#include "bench/mesh_cache.h"
#include "core/mesh_data.h"
#include "core/plan.h"
#include "core/solver.h"
#include "core/tet_mesh.h"

namespace cautery::bench {

//! \brief splitmix64: small, fast, and the same numbers on every platform and standard library
//! (std::uniform_int_distribution is not), so a seed replays anywhere.
class Rng {
   public:
    explicit Rng(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    //! Uniform in [0, n), n > 0 (modulo bias is below 1e-12 for the sizes used here).
    std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }
    template <class T>
    void shuffle(std::vector<T>& v) {
        for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[below(i)]);
    }

   private:
    std::uint64_t state_;
};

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
    int sim_steps = 8;         //!< timed steps per stroke (continuing each carving stroke)
    int latency_strokes = 64;  //!< strokes of the latency benchmark (distinct attempts)
    //! Per step the tip sweeps sideways and digs, in units of the tet spacing.
    double sweep_per_step = 0.6;
    double dig_per_step = 0.15;
    double tip_radius = 1.75;   //!< in units of the tet spacing
    int attempts_per_step = 6;  //!< the paper: "5 or 6" tets tested per step
};

struct Workload {
    MeshSpec spec;
    double generate_seconds = 0;
    bool from_cache = false;
    MeshData data;       //!< the mesh as generated, for the build benchmark
    TetMesh mesh;        //!< carved; every benchmark leaves it exactly as it found it
    MeshData mesh_data;  //!< mesh.to_data(), for the brute-force baselines
    double spacing = 0;  //!< cbrt(volume / tets): the typical tet size
    double tip_radius = 0;
    CentroidGrid grid;
    std::size_t carved_tets = 0;  //!< removed by the carving prelude
    std::size_t candidates_solved = 0;
    std::array<std::size_t, kOutcomeCount> found{};  //!< targets found per outcome
    //! Per outcome: batches of targets whose plans do not interact.
    std::array<std::vector<std::vector<TetId>>, kOutcomeCount> batches;
    std::vector<TetId> probe_targets;     //!< every target found, for the single-tet test
    std::vector<TetId> singular_targets;  //!< targets not removable alone, for the exact solver
    std::vector<Point3> tips;             //!< the simulator benchmark's tip path
    //! Strokes of the latency benchmark: each replayed from the carved mesh, then restored.
    std::vector<std::vector<Point3>> latency_paths;
    int attempts_per_step = 6;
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

//! Scratch buffers of a simulator step, reused so that a step allocates only in the solver.
struct StepScratch {
    std::vector<TetId> near;
    std::vector<std::pair<double, TetId>> ranked;
};

//! \brief One simulator step (the paper's section 4): find the tets whose centroid is within
//! `radius` of the tip, and try to remove up to `attempts` of them, nearest first, each by
//! solve() + apply_plan(). The removed tets are appended to `removed` (for restoring later).
//! Returns the number of attempts made.
int simulator_step(TetMesh& mesh, const CentroidGrid& grid, const Point3& tip, double radius,
                   int attempts, std::int32_t step, StepScratch& scratch,
                   std::vector<TetId>& removed, const SolverOptions& options = {});

//! \brief Restores `removed` in reverse order and clears it.
void restore_all(TetMesh& mesh, std::vector<TetId>& removed);

//! \brief Baseline (b): removes t from `mesh` and from its raw-array mirror (removed_at), then
//! runs the independent validator's post-removal check (check_manifold_after) on the mirror;
//! restores t in both and returns false if that finds a problem.
bool remove_with_check(TetMesh& mesh, MeshData& mirror, TetId t, std::int32_t step);

}  // namespace cautery::bench
