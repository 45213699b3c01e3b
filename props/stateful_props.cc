// Property 10: a stateful test (rc::state). The model is the set of alive tets (with their
// stamps) and an undo stack, judged by the brute-force validator; its transitions solve on a mesh
// built afresh from the model's data. The system under test is one long-lived TetMesh changed in
// place by the commands: remove one tet, remove a batch (a simulator step: every tet near a
// point), undo the last plan (core's undo_plan), save and reload through io/.
#include <rapidcheck/state.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>

#include "core/manifold_validator.h"
#include "core/plan.h"
#include "core/solver.h"
#include "geom/conformal_geometry.h"
#include "geom/near_tip.h"
#include "io/mesh_io.h"
#include "props/generators.h"
#include "props/judges.h"
#include "props/prop_runner.h"

namespace cautery::props {
namespace {

struct Model {
    std::shared_ptr<const MeshData> base;
    std::shared_ptr<const NearTipIndex> near_tip;  //!< over base's tets
    ReferenceMesh ref;                             //!< alive flags and stamps
    std::vector<std::vector<TetId>> applied;       //!< plans, last on top
    std::int32_t next_step = 0;
    SolverOptions options;

    [[nodiscard]] MeshData data() const {
        MeshData d = *base;
        d.removed_at = ref.removed_at();
        return d;
    }
    //! The alive tet named by (kind, a): a random one, or a singular one when there is any.
    [[nodiscard]] std::optional<std::uint32_t> target(bool singular, std::uint32_t a) const {
        const auto alive = ref.alive_tets();
        if (alive.empty()) return std::nullopt;
        if (singular) {
            std::vector<std::uint32_t> s;
            for (std::uint32_t t : alive)
                if (singular_class(ref, t)) s.push_back(t);
            if (!s.empty()) return s[a % s.size()];
        }
        return alive[a % alive.size()];
    }
    //! Solves `target` on a fresh build of the model's state and records the plan.
    Plan remove(std::uint32_t target) {
        const Plan plan = solve(TetMesh::build(data()), TetId(target), options);
        if (plan.resolved()) {
            for (TetId t : plan.tets) ref.kill(t.value(), next_step);
            applied.push_back(plan.tets);
            ++next_step;
        }
        return plan;
    }
    //! The alive tets near the centroid of alive tet number a, nearest first (at most 12): the
    //! shared near-tip query (geom/near_tip.h) with the model's liveness.
    [[nodiscard]] std::vector<std::uint32_t> batch(std::uint32_t a, int reach) const {
        const auto alive = ref.alive_tets();
        if (alive.empty()) return {};
        const std::uint32_t centre = alive[a % alive.size()];
        const Point3 p = tet_centroid(*base, centre);
        // The radius: `reach` times the distance to the nearest other centroid (1 if none).
        const TetHit other = near_tip->nearest(
            p, [&](TetId t) { return t.value() != centre && ref.alive(t.value()); });
        const double unit = other.tet.valid() ? other.distance : 1.0;
        std::vector<std::uint32_t> out;
        for (const TetHit& h :
             near_tip->within(p, reach * unit, [&](TetId t) { return ref.alive(t.value()); }))
            if (out.size() < 12) out.push_back(h.tet.value());
        return out;
    }
};

struct Sut {
    TetMesh mesh;
    std::vector<Plan> applied;
};

using Command = rc::state::Command<Model, Sut>;

//! The SUT must now be exactly the mesh a fresh build of the model gives, and manifold where the
//! command changed it.
void expect_matches(const Model& s1, const Sut& sut, const std::vector<TetId>& touched,
                    const std::string& what) {
    const MeshData d = s1.data();
    if (!(sut.mesh == TetMesh::build(d)))
        throw CheckFailure(what + ": the mesh differs from a fresh build of the model's state");
    const ManifoldReport r = s1.ref.report_after(ids_of(touched));
    if (!r.ok()) throw CheckFailure(what + ": not manifold:\n" + r.summary());
    if (s1.ref.num_alive() <= Carver::kWholeCheckTets) {
        if (const ManifoldReport all = check_manifold(d); !all.ok())
            throw CheckFailure(what + ": check_manifold:\n" + all.summary());
    }
}

struct RemoveOne : Command {
    bool singular = *rc::gen::arbitrary<bool>();
    std::uint32_t a = *any_u32();

    void checkPreconditions(const Model& s0) const override { RC_PRE(s0.ref.num_alive() > 0u); }
    void apply(Model& s0) const override {
        if (const auto t = s0.target(singular, a)) s0.remove(*t);
    }
    void run(const Model& s0, Sut& sut) const override {
        const auto t = s0.target(singular, a);
        RC_ASSERT(t.has_value());
        Model s1 = s0;
        const Plan want = s1.remove(*t);
        const TetMesh before = sut.mesh;
        const Plan plan = solve(sut.mesh, TetId(*t), s0.options);
        // The long-lived mesh plans exactly as a fresh one: no state beyond the data.
        if (plan.tets != want.tets || plan.strategy != want.strategy)
            throw CheckFailure("tet " + std::to_string(*t) + ": the mesh plans " +
                               to_string(plan.strategy) + ", a fresh build " +
                               to_string(want.strategy));
        const bool done = apply_plan(sut.mesh, plan, s0.next_step);
        RC_ASSERT(done == plan.resolved());
        if (!done) {
            RC_ASSERT(sut.mesh == before);
            return;
        }
        sut.applied.push_back(plan);
        expect_matches(s1, sut, plan.tets, "remove " + std::to_string(*t));
    }
    void show(std::ostream& os) const override {
        os << "RemoveOne(" << (singular ? "singular" : "random") << ", " << a << ")";
    }
};

struct RemoveBatch : Command {
    std::uint32_t a = *any_u32();
    int reach = *choice(1, 4);

    void checkPreconditions(const Model& s0) const override { RC_PRE(s0.ref.num_alive() > 0u); }
    void apply(Model& s0) const override {
        for (std::uint32_t t : s0.batch(a, reach))
            if (s0.ref.alive(t)) s0.remove(t);
    }
    void run(const Model& s0, Sut& sut) const override {
        Model s1 = s0;
        std::vector<TetId> touched;
        for (std::uint32_t t : s0.batch(a, reach)) {
            if (!s1.ref.alive(t)) continue;  // went with an earlier plan of this step
            const Plan want = s1.remove(t);
            const Plan plan = solve(sut.mesh, TetId(t), s0.options);
            if (plan.tets != want.tets)
                throw CheckFailure("batch: tet " + std::to_string(t) +
                                   " planned otherwise than on a fresh build");
            if (apply_plan(sut.mesh, plan, s1.next_step - 1) != plan.resolved())
                throw CheckFailure("batch: apply_plan of tet " + std::to_string(t));
            if (plan.resolved()) {
                sut.applied.push_back(plan);
                touched.insert(touched.end(), plan.tets.begin(), plan.tets.end());
            }
        }
        expect_matches(s1, sut, touched, "batch at " + std::to_string(a));
    }
    void show(std::ostream& os) const override {
        os << "RemoveBatch(" << a << ", reach " << reach << ")";
    }
};

struct Undo : Command {
    void checkPreconditions(const Model& s0) const override { RC_PRE(!s0.applied.empty()); }
    void apply(Model& s0) const override {
        for (TetId t : s0.applied.back()) s0.ref.revive(t.value());
        s0.applied.pop_back();
    }
    void run(const Model& s0, Sut& sut) const override {
        RC_ASSERT(!sut.applied.empty());
        const Plan plan = sut.applied.back();
        RC_ASSERT(plan.tets == s0.applied.back());
        sut.applied.pop_back();
        undo_plan(sut.mesh, plan);
        Model s1 = s0;
        apply(s1);
        expect_matches(s1, sut, plan.tets,
                       "undo of the plan for tet " + std::to_string(plan.target.value()));
    }
    void show(std::ostream& os) const override { os << "Undo"; }
};

struct SaveReload : Command {
    int format = *choice(0, 5);

    void run(const Model& s0, Sut& sut) const override {
        const MeshData d = sut.mesh.to_data();
        MeshData back;
        switch (format) {
            case 0: back = read_vtk(to_vtk(d, false), "state.vtk").mesh; break;
            case 1: back = read_vtk(to_vtk(d, true), "state.vtk").mesh; break;
            case 2: back = read_vtu(to_vtu(d, false), "state.vtu").mesh; break;
            case 3: back = read_vtu(to_vtu(d, true), "state.vtu").mesh; break;
            default: {
                const auto path = std::filesystem::temp_directory_path() /
                                  ("cautery-props-state-" + std::to_string(::getpid()) + ".vtu");
                write_mesh(path.string(), d);
                back = read_mesh(path.string()).mesh;
                std::filesystem::remove(path);
            }
        }
        if (!(back == d))
            throw CheckFailure("save and reload (format " + std::to_string(format) +
                               ") changed the mesh");
        sut.mesh = TetMesh::build(back);
        expect_matches(s0, sut, {}, "reload");
    }
    void show(std::ostream& os) const override { os << "SaveReload(format " << format << ")"; }
};

CAUTERY_PROP(Stateful, CommandsKeepTheModel, 80, ()) {
    const MeshSpec spec = *gen_mesh_spec().as("mesh");
    const CarveSpec carve = *gen_carve_spec().as("carve");
    const auto carved_state = carved(spec, carve);
    Model s0;
    s0.base = base_mesh(spec);
    s0.near_tip = std::make_shared<const NearTipIndex>(*s0.base);
    s0.ref = carved_state->model();
    s0.next_step = carved_state->next_step();
    s0.options = *gen_options().as("options");
    Sut sut{carved_state->mesh(), carved_state->history()};
    for (const Plan& p : sut.applied) s0.applied.push_back(p.tets);
    rc::state::check(
        s0, sut,
        rc::state::gen::execOneOfWithArgs<RemoveOne, RemoveOne, RemoveBatch, Undo, SaveReload>());
    // The end state, whole: manifold and conformal.
    const MeshData d = sut.mesh.to_data();
    if (const ManifoldReport r = check_manifold(d); !r.ok())
        throw CheckFailure("after the commands: check_manifold:\n" + r.summary());
    if (const std::string c = conformal_summary(d); !c.empty())
        throw CheckFailure("after the commands: not conformal:\n" + c);
    count("alive tets at the end", sut.mesh.num_alive_tets() < 100 ? "< 100" : ">= 100");
}

}  // namespace
}  // namespace cautery::props
