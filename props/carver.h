// Carving: a random sequence of valid removals, as the property tests generate it. A Pick names a
// target (a uniformly random alive tet, the tet nearest a moving cautery tip, or a tet chosen
// because it is singular) or an undo; the Carver solves, applies, and after every applied plan
// checks the mesh with the independent validator (property 1), so every carved mesh is known good.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/plan.h"
#include "core/solver.h"
#include "core/tet_mesh.h"
#include "geom/near_tip.h"
#include "props/mesh_pool.h"
#include "props/reference_mesh.h"

namespace cautery::props {

//! What a property check found wrong; the message says what, where, and how to replay it.
class CheckFailure : public std::runtime_error {
   public:
    using std::runtime_error::runtime_error;
};

enum class PickKind {
    random,    //!< alive tet number a (mod the alive count), in id order
    tool,      //!< the tip moves one step in direction (a, b); the alive tet nearest it
    singular,  //!< a tet that cannot go alone: class a (mod 4) preferred, number b of that class
    undo,      //!< undo the last applied plan
};

//! The classes of singular tets, found from the independent surface (ReferenceMesh).
enum class SingularClass {
    vertex = 0,     //!< one surface face, the opposite corner on the surface
    edge = 1,       //!< two surface faces, the opposite edge on the surface
    zero_one = 2,   //!< no surface face, one corner on the surface
    zero_many = 3,  //!< no surface face, several corners on the surface
};
[[nodiscard]] const char* to_string(SingularClass c);
//! The class of alive tet t, or nothing when the paper's 3.3.1 lets it go alone.
[[nodiscard]] std::optional<SingularClass> singular_class(const ReferenceMesh& m, std::uint32_t t);

struct Pick {
    PickKind kind = PickKind::random;
    std::uint32_t a = 0, b = 0;
    static Pick random(std::uint32_t a) { return {PickKind::random, a, 0}; }
    static Pick tool(std::uint32_t a, std::uint32_t b) { return {PickKind::tool, a, b}; }
    static Pick singular(std::uint32_t a, std::uint32_t b) { return {PickKind::singular, a, b}; }
    static Pick undo() { return {PickKind::undo, 0, 0}; }
    friend bool operator==(const Pick&, const Pick&) = default;
};
std::string to_code(const Pick& p);
void showValue(const Pick& p, std::ostream& os);

//! How a base mesh is carved before a property's own sequence: `steps` picks drawn from a PRNG
//! seeded with `seed`. Cached per (mesh, carve), so shrinking and other properties reuse it.
struct CarveSpec {
    enum class Style { tool, random, mixed };
    std::size_t steps = 0;
    std::uint64_t seed = 0;
    Style style = Style::tool;
    friend bool operator==(const CarveSpec&, const CarveSpec&) = default;
};
std::string to_code(const CarveSpec& c);
void showValue(const CarveSpec& c, std::ostream& os);

std::string to_code(const SolverOptions& o);

//! \brief The base of generated options: the solver's defaults with a smaller exact search (a
//! search node costs tens of microseconds; a hopeless target then costs milliseconds).
inline SolverOptions small_exact_options() {
    SolverOptions o;
    o.exact_node_limit = 2000;
    return o;
}

//! \brief The options of pre-carving: full mode without the exact fallback. Pre-carving is there
//! to make complicated surfaces quickly; a target nothing cheap resolves simply stays.
inline SolverOptions carve_options() {
    SolverOptions o;
    o.exact_bound = 0;
    return o;
}

//! One applied (or refused) step, for determinism checks and reports.
struct StepRecord {
    std::uint32_t target = kNone;
    Plan plan;
    bool applied = false;
    bool undo = false;
    friend bool operator==(const StepRecord& x, const StepRecord& y) {
        return x.target == y.target && x.applied == y.applied && x.undo == y.undo &&
               x.plan.tets == y.plan.tets && x.plan.strategy == y.plan.strategy;
    }
};

class Carver {
   public:
    explicit Carver(std::shared_ptr<const MeshData> base);

    [[nodiscard]] const TetMesh& mesh() const { return mesh_; }
    [[nodiscard]] TetMesh& mutable_mesh() { return mesh_; }
    [[nodiscard]] const ReferenceMesh& model() const { return model_; }
    [[nodiscard]] ReferenceMesh& mutable_model() { return model_; }
    [[nodiscard]] const MeshData& base() const { return *base_; }
    [[nodiscard]] const std::vector<Plan>& history() const { return history_; }
    [[nodiscard]] const std::vector<StepRecord>& log() const { return log_; }
    [[nodiscard]] std::int32_t next_step() const { return step_; }
    //! The text pasted into failure messages: how this state was reached.
    std::string context;

    //! \brief The target a pick names in the current mesh (nothing for undo or an empty mesh).
    //! Moves the tool tip for tool picks.
    std::optional<std::uint32_t> choose(const Pick& pick);
    //! \brief Solves for `target`, applies the plan when resolved, and checks the result.
    //! Throws CheckFailure when the plan or the mesh after it is wrong.
    const StepRecord& remove(std::uint32_t target, const SolverOptions& options);
    //! \brief Undoes the last applied plan (core's undo_plan) and checks. False if none.
    bool undo();
    //! \brief choose() then remove() or undo().
    void run(const Pick& pick, const SolverOptions& options);
    void run(const std::vector<Pick>& picks, const SolverOptions& options);

    //! \brief Whole-mesh checks: alive flags agree with the model, check_manifold and
    //! conformality (core's combinatorial and geom's exact geometric) of mesh().to_data().
    void check_all() const;
    //! \brief Throws CheckFailure with `what`, the context and a reproducer of `before` (the
    //! state before the failing step) that solves `target` with `options`.
    [[noreturn]] void fail(const std::string& what, const MeshData& before, std::uint32_t target,
                           const SolverOptions& options) const;
    //! The model's state as MeshData: the base mesh with the model's removed_at.
    [[nodiscard]] MeshData state() const;
    //! Up to this many alive tets, every step is followed by the whole-mesh check_all().
    static constexpr std::size_t kWholeCheckTets = 50;

    //! Centroid of tet t.
    [[nodiscard]] Point3 centroid(std::uint32_t t) const;
    [[nodiscard]] const std::optional<Point3>& tool_tip() const { return tip_; }
    [[nodiscard]] double tool_step() const { return tool_step_; }

   private:
    void check_region(const std::vector<std::uint32_t>& tets,
                      const std::function<MeshData()>& before, std::uint32_t target,
                      const SolverOptions& options) const;

    std::shared_ptr<const MeshData> base_;
    TetMesh mesh_;
    ReferenceMesh model_;
    std::vector<Plan> history_;
    std::vector<StepRecord> log_;
    std::int32_t step_ = 0;
    std::optional<Point3> tip_;
    double tool_step_ = 0;
    // Over the base mesh's tets, shared by the copies (the liveness is the model's).
    std::shared_ptr<const NearTipIndex> near_tip_;
};

//! \brief The base mesh of `spec` carved by `carve` (every step checked), cached per process.
[[nodiscard]] std::shared_ptr<const Carver> carved(const MeshSpec& spec, const CarveSpec& carve);
//! \brief The same without the cache, for determinism checks.
[[nodiscard]] Carver carve_afresh(const MeshSpec& spec, const CarveSpec& carve);

//! \brief The picks a CarveSpec stands for.
[[nodiscard]] std::vector<Pick> carve_picks(const CarveSpec& carve);

//! \brief A C++ snippet that rebuilds the alive part of `state` and solves `target` in it.
[[nodiscard]] std::string reproducer(const MeshData& state, std::uint32_t target,
                                     const SolverOptions& options);

}  // namespace cautery::props
