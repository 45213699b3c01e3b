// The removal engine shared by the fuzz targets: carries out operations on a copy of a cached
// mesh (solver plans, cautery steps, batches, single removals, undo) and after each one checks
// the cheap local invariants and the independent validator on the touched region; any
// violation aborts with a message naming the broken invariant, the mesh and the operation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/plan.h"
#include "core/solver.h"
#include "core/tet_mesh.h"
#include "fuzz/fuzz_meshes.h"

namespace cautery::fuzz {

//! What the periodic and final full validation runs.
enum class FullCheck {
    //! check_manifold on the whole mesh (to_data()): literal, O(n log n) with a large constant.
    whole,
    //! The validator on every vertex touched during the input. Equivalent to `whole`
    //! because the cached mesh passed check_manifold and a vertex's verdict depends only on its
    //! star; plus check_all_invariants and the alive flags against the harness's own record.
    region,
};

//! The replay build (CAUTERY_FUZZ_REPLAY, run by ctest) checks the whole mesh literally; the
//! libFuzzer build uses the equivalent region check, which is what makes it fast.
#ifdef CAUTERY_FUZZ_REPLAY
inline constexpr FullCheck kDefaultFullCheck = FullCheck::whole;
#else
inline constexpr FullCheck kDefaultFullCheck = FullCheck::region;
#endif

//! \brief The full check mode from CAUTERY_FUZZ_FULL_CHECK=whole|region, else `fallback`.
[[nodiscard]] FullCheck full_check_from_env(FullCheck fallback = kDefaultFullCheck);

//! \brief The options the targets use where the input does not choose: the defaults, with
//! the small exact node limit of solver_options_from_byte().
[[nodiscard]] SolverOptions default_fuzz_options();

//! \brief Solver options from one input byte (mode, criterion, extended paths, restriction,
//! path depth, exact bound); the exact node limit is kept small so inputs stay fast.
[[nodiscard]] SolverOptions solver_options_from_byte(std::uint8_t b);
[[nodiscard]] std::string describe(const SolverOptions& o);

class RemovalHarness {
   public:
    RemovalHarness(const FuzzMesh& base, FullCheck full_check);

    //! \brief Names the operation that follows (for failure messages).
    void begin_op(std::string description);

    //! \brief The k-th alive tet (k modulo the alive count, in id order), or kNoTet.
    [[nodiscard]] TetId kth_alive(std::size_t k) const;
    [[nodiscard]] std::size_t alive_count() const { return alive_count_; }
    [[nodiscard]] const TetMesh& mesh() const { return mesh_; }
    [[nodiscard]] const FuzzMesh& base() const { return base_; }

    //! \brief solve() for `target`, checks the plan, applies it, validates. Returns the plan.
    //! With CAUTERY_FUZZ_SABOTAGE=raw-remove (a self-test) the target is removed alone instead,
    //! which the checks must catch as soon as that breaks the manifold.
    Plan remove_with_solver(TetId target, const SolverOptions& options);
    //! \brief A cautery step: every alive tet whose centroid is within `radius` of `centre`,
    //! nearest first (at most `max_tets`), removed through the solver.
    void cautery(const Point3& centre, double radius, const SolverOptions& options,
                 std::size_t max_tets);
    //! \brief 3.3.1 on one tet: removed when is_removable says so (the validator must agree);
    //! otherwise removed and restored, and the validator must reject it.
    void remove_single(TetId t);
    //! \brief 3.3.2 on a set: kept removed when is_removable_set says so (the validator must
    //! agree); otherwise removed and restored, and the validator must reject it.
    void remove_batch(std::vector<TetId> tets);
    //! \brief Restores the last removal still applied (LIFO), then validates.
    void undo();
    //! \brief The periodic check (see FullCheck). In region mode the periodic check compares
    //! the alive flags only, and `final_check` adds check_all_invariants and the validator on
    //! every vertex touched during the input; whole mode runs everything every time.
    void full_check(bool final_check = false);

    //! \brief Whether the independent validator accepts the mesh with `tets` removed as well
    //! (they are removed, judged and restored; the mesh is left as it was).
    [[nodiscard]] bool validator_accepts_removal(std::span<const TetId> tets);
    //! \brief The validator's verdict on the region around `tets` right now ("" when ok).
    [[nodiscard]] std::string region_problems(std::span<const TetId> tets);

    //! \brief Checks a plan just returned by solve() for `target` (before it is applied):
    //! consistency with 3.3.1/3.3.2, the 3.4 restriction, sorted distinct alive tets.
    void check_plan(const Plan& plan, TetId target, const SolverOptions& options);

    //! \brief Aborts: prints the invariant, mesh, operation and details.
    [[noreturn]] void fail(const std::string& invariant, const std::string& detail) const;

    //! \brief One line for replay logs: mesh, operations, tets removed, unresolved solves.
    [[nodiscard]] std::string summary() const;

    [[nodiscard]] std::size_t operations() const { return op_index_; }
    [[nodiscard]] std::size_t unresolved() const { return unresolved_; }

   private:
    void set_alive(TetId t, bool alive);
    //! `region_checked`: the caller already ran the validator on this region.
    void check_after_change(std::span<const TetId> tets, const char* what,
                            bool region_checked = false);
    //! While a cautery step runs, the region check of each plan is deferred to the end of the
    //! step (one validator run over the union of the touched stars): set, it collects the tets.
    std::vector<TetId>* deferred_region_ = nullptr;
    void next_epoch();
    std::string region_problems_at(const std::vector<std::uint32_t>& vertices);
    void remove_raw(std::span<const TetId> tets);
    void restore_raw(std::span<const TetId> tets);

    const FuzzMesh& base_;
    FullCheck full_check_;
    TetMesh mesh_;
    std::vector<char> alive_;  // the harness's own record of which tets it removed
    std::size_t alive_count_ = 0;
    std::vector<std::vector<TetId>> applied_;  // removals still in effect, for undo (LIFO)
    std::vector<std::uint32_t> touched_since_full_;
    MeshData scratch_;                     // the region handed to the validator
    std::vector<std::uint32_t> tet_mark_;  // dedupe stamps for tets and vertices
    std::vector<std::uint32_t> vertex_mark_;
    std::uint32_t epoch_ = 0;
    std::int32_t step_ = 0;
    std::size_t op_index_ = 0;
    std::size_t unresolved_ = 0;
    std::string op_;
    bool sabotage_ = false;  // CAUTERY_FUZZ_SABOTAGE=raw-remove: the self-test of the checks
};

}  // namespace cautery::fuzz
