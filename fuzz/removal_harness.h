// The removal engine shared by the fuzz targets: carries out operations on a copy of a cached
// mesh (solver plans, cautery steps, batches, single removals, undo) and after each one checks
// the cheap local invariants and the independent validator on the touched region; any
// violation aborts with a message naming the broken invariant, the mesh and the operations.
// Built for speed: one harness serves every input (its buffers are reused, so a steady run
// allocates nothing of its own), operations are recorded as they come and put into words only
// when a check fails.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

#include "core/manifold_validator.h"
#include "core/mesh_data.h"
#include "core/plan.h"
#include "core/set_removability.h"
#include "core/solver.h"
#include "core/tet_mesh.h"
#include "fuzz/fuzz_meshes.h"
#include "fuzz/removal_input.h"

namespace cautery::fuzz {

//! What the periodic and final full validation runs.
enum class FullCheck {
    //! check_manifold on the whole mesh (to_data()): literal, O(n log n) with a large constant.
    whole,
    //! The validator on every vertex touched during the input. Equivalent to `whole`
    //! because the cached mesh passed check_manifold and a vertex's verdict depends only on its
    //! star; plus check_all_invariants and the alive flags against the harness's own record.
    region,
    //! Nothing beyond the checks after each operation, and at the end the alive flags against
    //! the record (O(n), no validator): every touched vertex was validated after its last change
    //! already. The fast target's mode.
    local,
};

//! The replay build (CAUTERY_FUZZ_REPLAY, run by ctest) checks the whole mesh literally; the
//! libFuzzer build uses the equivalent region check, which is what makes it fast.
#ifdef CAUTERY_FUZZ_REPLAY
inline constexpr FullCheck kDefaultFullCheck = FullCheck::whole;
#else
inline constexpr FullCheck kDefaultFullCheck = FullCheck::region;
#endif

//! Whether this translation unit is part of a replay build (the target sources are compiled
//! with CAUTERY_FUZZ_REPLAY there; the support library is shared).
#ifdef CAUTERY_FUZZ_REPLAY
inline constexpr bool kReplayBuild = true;
#else
inline constexpr bool kReplayBuild = false;
#endif

//! \brief Whether an input's rejected trial removals are explained both ways
//! (RemovalHarness::set_explain) and its plans cross-checked
//! (RemovalHarness::set_cross_checks): always in the replay build (`replay`: CI and the
//! coverage report); in libFuzzer builds for one input in eight, chosen by its bytes so that an
//! input always runs the same checks, which keeps the words out of most executions.
//! CAUTERY_FUZZ_EXPLAIN=all or none overrides both.
[[nodiscard]] bool explain_rejections(std::span<const std::uint8_t> input,
                                      bool replay = kReplayBuild);

//! \brief The full check mode from CAUTERY_FUZZ_FULL_CHECK=whole|region|local, else `fallback`.
[[nodiscard]] FullCheck full_check_from_env(FullCheck fallback = kDefaultFullCheck);

//! \brief The options the targets use where the input does not choose: the defaults, with
//! the small exact node limit of solver_options_from_byte().
[[nodiscard]] SolverOptions default_fuzz_options();

//! \brief Solver options from one input byte (mode, criterion, extended paths, restriction,
//! path depth, exact bound); the exact node limit is kept small so inputs stay fast. With
//! `exact` false the exact fallback stays off whatever bits 6-7 say (the fast target).
[[nodiscard]] SolverOptions solver_options_from_byte(std::uint8_t b, bool exact = true);
[[nodiscard]] std::string describe(const SolverOptions& o);

//! \brief How a target runs decoded operations.
struct RemovalLimits {
    std::size_t max_cautery_tets = 24;  //!< tets one cautery step may target
    bool exact = true;                  //!< whether the options byte may enable the exact search
};

class RemovalHarness {
   public:
    //! \brief Starts an input on `base`: every tet alive, nothing recorded. The buffers of the
    //! previous input are reused. `base` must outlive the input.
    void reset(const FuzzMesh& base, FullCheck full_check);

    //! \brief For the input that reset() started: whether every rejected trial removal (3.3.1 or
    //! 3.3.2 said no, the validator agreed) is also explained both ways and the explanations
    //! compared: the set test's list of failing edges and vertices (test_removable_set, before
    //! the removal) against the validator's report in words (after it). See explain_rejection().
    void set_explain(bool on) { explain_ = on; }

    //! \brief For the input that reset() started: whether each plan is also cross-checked
    //! against a second call: every solve under a counted budget (SolverOptions::max_work,
    //! max_set_tests) that did not cut it short is solved again without the caps and must give
    //! the same plan and the same counted work (a budget that does not bind changes nothing),
    //! and a plan must revalidate (revalidate_plan), a plan of several tets with its tets in
    //! reverse order too. The targets sample it like set_explain() (explain_rejections()).
    void set_cross_checks(bool on) { cross_checks_ = on; }

    //! \brief Records the operation that follows (for failure messages; no formatting here):
    //! a label ("remove", "carve", "query", ...), the decoded operation, the tets it resolved to.
    void begin_op(const char* label, const RemovalOp& op = {}, std::span<const TetId> tets = {});

    //! \brief Carries out one decoded operation: resolves its k-th alive tets, records it, then
    //! removes through the solver, runs a cautery step, a batch, a single removal or an undo.
    void run(const RemovalOp& op, const RemovalLimits& limits);

    //! \brief The end of an input: the final full check (see FullCheck).
    void finish();

    //! \brief The k-th alive tet (k modulo the alive count, in id order), or kNoTet.
    [[nodiscard]] TetId kth_alive(std::size_t k) const;
    [[nodiscard]] std::size_t alive_count() const { return alive_count_; }
    [[nodiscard]] const TetMesh& mesh() const { return mesh_; }
    [[nodiscard]] const FuzzMesh& base() const { return *base_; }

    //! \brief solve() for `target`, checks the plan, applies it, validates. Returns whether the
    //! plan was resolved. With CAUTERY_FUZZ_SABOTAGE=raw-remove (a self-test) the target is
    //! removed alone instead, which the checks must catch as soon as that breaks the manifold.
    bool remove_with_solver(TetId target, const SolverOptions& options);
    //! \brief A cautery step: every alive tet whose centroid is within `radius` of `centre`,
    //! nearest first (at most `max_tets`), removed through the solver.
    void cautery(const Point3& centre, double radius, const SolverOptions& options,
                 std::size_t max_tets);
    //! \brief 3.3.1 on one tet: removed when is_removable says so (the validator must agree);
    //! otherwise removed and restored, and the validator must reject it.
    void remove_single(TetId t);
    //! \brief 3.3.2 on a set (repeats dropped): kept removed when is_removable_set says so (the
    //! validator must agree); otherwise removed and restored, and the validator must reject it.
    void remove_batch(std::span<const TetId> tets);
    //! \brief Restores the last removal still applied (LIFO), then validates.
    void undo();
    //! \brief The periodic check (see FullCheck). In region mode the periodic check compares
    //! the alive flags only, and `final_check` adds check_all_invariants and the validator on
    //! every vertex touched during the input; whole mode runs everything every time.
    void full_check(bool final_check = false);

    //! \brief Whether the independent validator accepts the mesh with `tets` removed as well
    //! (they are removed, judged and restored; the mesh is left as it was).
    [[nodiscard]] bool validator_accepts_removal(std::span<const TetId> tets);

    //! \brief Checks a plan just returned by solve() for `target` (before it is applied):
    //! consistency with 3.3.1/3.3.2, the 3.4 restriction, sorted distinct alive tets.
    void check_plan(const Plan& plan, TetId target, const SolverOptions& options);

    //! \brief Aborts: prints the invariant, mesh, the operations so far and details.
    [[noreturn]] void fail(const std::string& invariant, const std::string& detail) const;

    //! \brief One line for replay logs: mesh, operations, tets removed, unresolved solves.
    [[nodiscard]] std::string summary() const;

    [[nodiscard]] std::size_t operations() const { return op_index_; }
    [[nodiscard]] std::size_t unresolved() const { return unresolved_; }

   private:
    //! An operation as recorded: enough to describe it when a check fails.
    struct LoggedOp {
        const char* label = "";
        RemovalOp op;
        std::array<TetId, kMaxBatch> tets{};
        std::uint8_t num_tets = 0;
    };
    static constexpr std::size_t kLogCapacity = 80;

    [[nodiscard]] bool alive_in_record(TetId t) const { return record_.removed_at[t.value()] < 0; }
    [[nodiscard]] std::string describe_op(const LoggedOp& op) const;
    [[nodiscard]] SolverOptions options_of(const RemovalOp& op) const;
    void set_alive(TetId t, bool alive);
    //! The validator's verdict after `tets` changed (removed or restored), on the record: only
    //! whether it accepts (nothing put into words, no allocation), and the report in words (for
    //! a failure's message: the same checks on the same record, so the same verdict).
    [[nodiscard]] bool validates(std::span<const TetId> tets);
    [[nodiscard]] ManifoldReport validate(std::span<const TetId> tets);
    //! The checks after `tets` changed: the alive flags and local invariants of TetMesh, then
    //! the validator on the record unless `judged`: the caller ran it already, or the record is
    //! back in a state it had after an earlier operation (a rejected trial removal restored).
    //! The validator reads only the record, so judging that state again could not find anything.
    void check_after_change(std::span<const TetId> tets, const char* what, bool judged = false);
    void check_local(std::span<const TetId> tets, const char* what);
    //! A removal a removability test (`test`, 3.3.1 or 3.3.2) judged `removable`: made, then the
    //! validator must agree both ways; kept when removable, else restored.
    void judge_trial(std::span<const TetId> tets, bool removable, const char* test);
    //! A trial removal of `tets` both tests rejected, made: the validator's report must name
    //! the edges set_detail_ names (the same fans fall apart), every vertex it names, and
    //! otherwise only ends of those edges (a fan that falls apart pinches its ends' links).
    void explain_rejection(std::span<const TetId> tets, const char* test);
    void remove_raw(std::span<const TetId> tets);
    void restore_raw(std::span<const TetId> tets);
    void push_applied(std::span<const TetId> tets);
    //! The final whole check's last part: TetMesh::compacted() against the record.
    void check_compacted();

    const FuzzMesh* base_ = nullptr;
    FullCheck full_check_ = FullCheck::region;
    RemovalLimits limits_;  // of the operation running (run()); defaults otherwise
    TetMesh mesh_;
    //! The harness's own record of the mesh: the base arrays, with removed_at < 0 for the tets
    //! it believes alive, kept up to date tet by tet; the validator judges this, not TetMesh.
    MeshData record_;
    std::size_t alive_count_ = 0;
    // Removals still in effect, for undo (LIFO): their tets, flat, and where each one ends.
    std::vector<TetId> applied_tets_;
    std::vector<std::size_t> applied_ends_;
    std::vector<std::uint32_t> touched_;  // tets changed since the last full check
    // Reused buffers.
    std::vector<std::uint32_t> changed_;
    std::vector<TetId> deferred_;  // a cautery step's removals, validated at its end
    bool deferring_ = false;
    std::vector<TetHit> hits_;
    NearTipIndex::Alive alive_in_record_ = [this](TetId t) { return alive_in_record(t); };
    std::vector<TetId> set_;
    SetTestResult set_detail_;   // the set test's list of what fails, for the set being judged
    bool explain_ = false;       // set_explain()
    bool cross_checks_ = false;  // set_cross_checks()
    Plan undo_plan_;
    Plan reversed_;  // check_plan(): the plan's tets in reverse order
    std::int32_t step_ = 0;
    std::size_t op_index_ = 0;
    std::size_t unresolved_ = 0;
    std::array<LoggedOp, kLogCapacity> log_;
    bool sabotage_ = false;  // CAUTERY_FUZZ_SABOTAGE=raw-remove: the self-test of the checks
};

//! \brief The end of a target's input: the final full check and, in the replay build, a line
//! with the harness's summary.
inline void finish_input(RemovalHarness& h) {
    h.finish();
#ifdef CAUTERY_FUZZ_REPLAY
    std::fprintf(stderr, "  %s\n", h.summary().c_str());
#endif
}

}  // namespace cautery::fuzz
