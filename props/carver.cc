#include "props/carver.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numbers>
#include <random>
#include <sstream>

#include "core/manifold_validator.h"
#include "geom/conformal_geometry.h"
#include "geom/near_tip.h"
#include "io/mesh_io.h"
#include "props/judges.h"

namespace cautery::props {

namespace {

const char* mode_code(SolverMode m) { return m == SolverMode::paper ? "paper" : "full"; }
const char* criterion_code(Criterion c) {
    return c == Criterion::cardinality ? "cardinality" : "volume";
}

}  // namespace

const char* to_string(SingularClass c) {
    switch (c) {
        case SingularClass::vertex: return "vertex";
        case SingularClass::edge: return "edge";
        case SingularClass::zero_one: return "0-face, one surface corner";
        case SingularClass::zero_many: return "0-face, several surface corners";
    }
    return "?";
}

std::optional<SingularClass> singular_class(const ReferenceMesh& m, std::uint32_t t) {
    std::vector<int> faces;
    for (int f = 0; f < 4; ++f)
        if (m.surface_face(t, f)) faces.push_back(f);
    const auto& c = m.tet(t);
    switch (faces.size()) {
        case 0: {
            int n = 0;
            for (std::uint32_t v : c) n += m.surface_vertex(v) ? 1 : 0;
            if (n == 0) return std::nullopt;
            return n == 1 ? SingularClass::zero_one : SingularClass::zero_many;
        }
        case 1:
            if (m.surface_vertex(c[static_cast<std::size_t>(faces[0])]))
                return SingularClass::vertex;
            return std::nullopt;
        case 2:
            if (m.surface_edge(c[static_cast<std::size_t>(faces[0])],
                               c[static_cast<std::size_t>(faces[1])]))
                return SingularClass::edge;
            return std::nullopt;
        default: return std::nullopt;
    }
}

std::string to_code(const Pick& p) {
    switch (p.kind) {
        case PickKind::random: return "Pick::random(" + std::to_string(p.a) + ")";
        case PickKind::tool:
            return "Pick::tool(" + std::to_string(p.a) + ", " + std::to_string(p.b) + ")";
        case PickKind::singular:
            return "Pick::singular(" + std::to_string(p.a) + ", " + std::to_string(p.b) + ")";
        case PickKind::undo: return "Pick::undo()";
    }
    return "?";
}
void showValue(const Pick& p, std::ostream& os) { os << to_code(p); }

std::string to_code(const CarveSpec& c) {
    const char* style = c.style == CarveSpec::Style::tool     ? "tool"
                        : c.style == CarveSpec::Style::random ? "random"
                                                              : "mixed";
    return "CarveSpec{" + std::to_string(c.steps) + ", " + std::to_string(c.seed) +
           ", CarveSpec::Style::" + style + "}";
}
void showValue(const CarveSpec& c, std::ostream& os) { os << to_code(c); }

std::string to_code(const SolverOptions& o) {
    return std::string("SolverOptions{.mode = SolverMode::") + mode_code(o.mode) +
           ", .criterion = Criterion::" + criterion_code(o.criterion) +
           ", .max_path_depth = " + std::to_string(o.max_path_depth) +
           ", .restrict_to_target_vertices = " +
           (o.restrict_to_target_vertices ? "true" : "false") +
           ", .extended_paths = " + (o.extended_paths ? "true" : "false") +
           ", .exact_bound = " + std::to_string(o.exact_bound) +
           ", .exact_node_limit = " + std::to_string(o.exact_node_limit) + "}";
}

std::string reproducer(const MeshData& state, std::uint32_t target, const SolverOptions& options) {
    // Keep only the alive tets and the points they use; the target is renumbered with them.
    std::vector<std::uint32_t> remap(state.points.size(), kNone);
    MeshData d;
    std::uint32_t new_target = kNone;
    for (std::uint32_t t = 0; t < state.tets.size(); ++t) {
        if (!state.removed_at.empty() && state.removed_at[t] >= 0) continue;
        if (t == target) new_target = static_cast<std::uint32_t>(d.tets.size());
        std::array<std::uint32_t, 4> tv{};
        for (int i = 0; i < 4; ++i) {
            const std::uint32_t v = state.tets[t][static_cast<std::size_t>(i)];
            if (remap[v] == kNone) {
                remap[v] = static_cast<std::uint32_t>(d.points.size());
                d.points.push_back(state.points[v]);
            }
            tv[static_cast<std::size_t>(i)] = remap[v];
        }
        d.tets.push_back(tv);
    }
    std::ostringstream os;
    os.precision(17);
    if (d.tets.size() > 150) {
        static int counter = 0;
        const auto path = std::filesystem::temp_directory_path() /
                          ("cautery-props-state-" + std::to_string(++counter) + ".vtu");
        try {
            write_mesh(path.string(), d);
            os << "// The alive part of the mesh (" << d.tets.size() << " tets) is in "
               << path.string() << "\n// MeshData d = read_mesh(\"" << path.string()
               << "\").mesh;\n";
        } catch (const std::exception& e) {
            os << "// (could not write the state: " << e.what() << ")\n";
        }
    } else {
        os << "MeshData d;\nd.points = {";
        for (std::size_t i = 0; i < d.points.size(); ++i)
            os << (i ? ", " : "") << "{" << d.points[i].x << ", " << d.points[i].y << ", "
               << d.points[i].z << "}";
        os << "};\nd.tets = {";
        for (std::size_t i = 0; i < d.tets.size(); ++i)
            os << (i ? ", " : "") << "{" << d.tets[i][0] << ", " << d.tets[i][1] << ", "
               << d.tets[i][2] << ", " << d.tets[i][3] << "}";
        os << "};\n";
    }
    os << "TetMesh m = TetMesh::build(d);\n";
    if (new_target != kNone)
        os << "Plan p = solve(m, TetId(" << new_target << "), " << to_code(options) << ");\n";
    return os.str();
}

Carver::Carver(std::shared_ptr<const MeshData> base)
    : base_(std::move(base)),
      mesh_(TetMesh::build(*base_)),
      model_(*base_),
      near_tip_(std::make_shared<const NearTipIndex>(*base_)) {
    // The tool moves half a mean edge length per step.
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t t = 0; t < base_->tets.size() && t < 500; ++t)
        for (int i = 0; i < 4; ++i)
            for (int j = i + 1; j < 4; ++j, ++n)
                sum += std::sqrt(
                    squared_distance(base_->points[base_->tets[t][static_cast<std::size_t>(i)]],
                                     base_->points[base_->tets[t][static_cast<std::size_t>(j)]]));
    tool_step_ = n ? 0.5 * sum / static_cast<double>(n) : 0.1;
}

Point3 Carver::centroid(std::uint32_t t) const { return tet_centroid(*base_, t); }

std::optional<std::uint32_t> Carver::choose(const Pick& pick) {
    const std::vector<std::uint32_t> alive = model_.alive_tets();
    if (alive.empty() || pick.kind == PickKind::undo) return std::nullopt;
    switch (pick.kind) {
        case PickKind::random: return alive[pick.a % alive.size()];
        case PickKind::singular: {
            std::array<std::vector<std::uint32_t>, 4> classes;
            for (std::uint32_t t : alive)
                if (auto c = singular_class(model_, t))
                    classes[static_cast<std::size_t>(*c)].push_back(t);
            for (std::uint32_t k = 0; k < 4; ++k) {
                const auto& c = classes[(pick.a + k) % 4];
                if (!c.empty()) return c[pick.b % c.size()];
            }
            return alive[pick.b % alive.size()];  // nothing singular: any tet
        }
        case PickKind::tool: {
            if (!tip_) {
                std::vector<std::uint32_t> surface;
                for (std::uint32_t t : alive)
                    if (model_.surface_faces(t) > 0) surface.push_back(t);
                const auto& from = surface.empty() ? alive : surface;
                tip_ = centroid(from[pick.a % from.size()]);
            } else {
                const double phi = 2 * std::numbers::pi * (pick.a % 4096) / 4096.0;
                const double cz = 2.0 * (pick.b % 4096) / 4096.0 - 1.0;
                const double r = std::sqrt(std::max(0.0, 1 - cz * cz));
                *tip_ = *tip_ + tool_step_ * Point3{r * std::cos(phi), r * std::sin(phi), cz};
            }
            // The shared near-tip query (geom/near_tip.h), with the model's liveness.
            const TetHit hit =
                near_tip_->nearest(*tip_, [this](TetId t) { return model_.alive(t.value()); });
            // A tip that wandered out of the material comes back to it.
            if (hit.distance > 2 * tool_step_) tip_ = centroid(hit.tet.value());
            return hit.tet.value();
        }
        case PickKind::undo: break;
    }
    return std::nullopt;
}

MeshData Carver::state() const {
    MeshData d = *base_;
    d.removed_at = model_.removed_at();
    return d;
}

void Carver::fail(const std::string& what, const MeshData& before, std::uint32_t target,
                  const SolverOptions& options) const {
    std::string msg = what + "\n";
    if (!context.empty()) msg += "reached by: " + context + "\n";
    msg += "after " + std::to_string(log_.size()) + " steps of this carver\n";
    msg +=
        "reproducer (the state before the failing step):\n" + reproducer(before, target, options);
    throw CheckFailure(msg);
}

void Carver::check_region(const std::vector<std::uint32_t>& tets,
                          const std::function<MeshData()>& before, std::uint32_t target,
                          const SolverOptions& options) const {
    const std::vector<std::uint32_t> corners = model_.corners_of(tets);
    for (std::uint32_t v : corners) {
        for (std::uint32_t t : model_.incident(v))
            if (mesh_.alive(TetId(t)) != model_.alive(t))
                fail("tet " + std::to_string(t) + " is " +
                         (mesh_.alive(TetId(t)) ? "alive" : "dead") +
                         " in the mesh but should be " + (model_.alive(t) ? "alive" : "dead"),
                     before(), target, options);
        // Surface bookkeeping at the touched vertices, against the recount (property 7).
        if (mesh_.vertex_surface_face_count(VertexId(v)) != model_.vertex_surface_faces(v))
            fail("vertex " + std::to_string(v) + ": the mesh counts " +
                     std::to_string(mesh_.vertex_surface_face_count(VertexId(v))) +
                     " surface faces, the recount " +
                     std::to_string(model_.vertex_surface_faces(v)),
                 before(), target, options);
    }
    if (const ManifoldReport r = model_.report_after(tets); !r.ok())
        fail("not manifold after the step:\n" + r.summary(), before(), target, options);
    // Small meshes are cheap to check whole after every step.
    if (model_.num_alive() <= kWholeCheckTets) {
        try {
            check_all();
        } catch (const CheckFailure& e) {
            fail(e.what(), before(), target, options);
        }
    }
}

const StepRecord& Carver::remove(std::uint32_t target, const SolverOptions& options) {
    if (target >= model_.num_tets() || !model_.alive(target))
        fail("remove() of tet " + std::to_string(target) + ", which is not alive", state(), target,
             options);
    StepRecord rec;
    rec.target = target;
    rec.plan = solve(mesh_, TetId(target), options);
    const Plan& plan = rec.plan;
    // The state before this step, made only when something failed.
    auto before = [&] {
        MeshData d = state();
        if (rec.applied)
            for (TetId t : plan.tets) d.removed_at[t.value()] = -1;
        return d;
    };
    auto bad = [&](const std::string& why) {
        fail("plan for tet " + std::to_string(target) + " (" + to_string(plan.strategy) +
                 ", tets " + ids_text(ids_of(plan.tets)) + "): " + why,
             before(), target, options);
    };
    // Properties 2 and 5: the plan's contract and shape.
    if (const std::string why = judge_plan(mesh_, model_, target, plan, options); !why.empty())
        fail(why, before(), target, options);
    // Only a plan that must be refused needs a copy to compare with.
    const TetMesh snapshot = plan.resolved() ? TetMesh() : mesh_;
    rec.applied = apply_plan(mesh_, plan, step_);
    if (rec.applied != plan.resolved())
        bad(std::string("apply_plan returned ") + (rec.applied ? "true" : "false"));
    if (!rec.applied) {
        if (!(mesh_ == snapshot)) bad("a refused plan changed the mesh");
    } else {
        for (TetId t : plan.tets) {
            model_.kill(t.value(), step_);
            if (mesh_.alive(t) || mesh_.removed_at(t) != step_)
                bad("tet " + std::to_string(t.value()) + " not removed with stamp " +
                    std::to_string(step_));
        }
        if (mesh_.num_alive_tets() != model_.num_alive())
            bad("the mesh counts " + std::to_string(mesh_.num_alive_tets()) + " alive tets, not " +
                std::to_string(model_.num_alive()));
        check_region(ids_of(plan.tets), before, target, options);
        history_.push_back(plan);
        ++step_;
    }
    log_.push_back(std::move(rec));
    return log_.back();
}

bool Carver::undo() {
    if (history_.empty()) return false;
    const Plan plan = history_.back();
    auto before = [&] {
        MeshData d = state();
        for (TetId t : plan.tets) d.removed_at[t.value()] = 0;
        return d;
    };
    history_.pop_back();
    undo_plan(mesh_, plan);
    std::vector<std::uint32_t> ids;
    for (TetId t : plan.tets) {
        model_.revive(t.value());
        ids.push_back(t.value());
    }
    check_region(ids, before, kNone, {});
    StepRecord rec;
    rec.target = plan.target.value();
    rec.plan = plan;
    rec.undo = true;
    log_.push_back(std::move(rec));
    return true;
}

void Carver::run(const Pick& pick, const SolverOptions& options) {
    if (pick.kind == PickKind::undo) {
        undo();
        return;
    }
    if (const auto t = choose(pick)) remove(*t, options);
}

void Carver::run(const std::vector<Pick>& picks, const SolverOptions& options) {
    for (const Pick& p : picks) run(p, options);
}

void Carver::check_all() const {
    const MeshData d = mesh_.to_data();
    if (d.removed_at.size() != model_.num_tets())
        throw CheckFailure("to_data(): removed_at has " + std::to_string(d.removed_at.size()) +
                           " entries for " + std::to_string(model_.num_tets()) + " tets");
    for (std::uint32_t t = 0; t < model_.num_tets(); ++t)
        if ((d.removed_at[t] < 0) != model_.alive(t))
            throw CheckFailure("to_data(): tet " + std::to_string(t) + " is " +
                               (d.removed_at[t] < 0 ? "alive" : "dead") + ", the model says " +
                               (model_.alive(t) ? "alive" : "dead"));
    if (d.points != base_->points || d.tets != base_->tets)
        throw CheckFailure("to_data(): points or tets differ from the base mesh");
    if (const ManifoldReport r = check_manifold(d); !r.ok())
        throw CheckFailure("check_manifold of the whole mesh:\n" + r.summary());
    if (const std::string c = conformal_summary(d); !c.empty())
        throw CheckFailure("not conformal:\n" + c);
}

std::vector<Pick> carve_picks(const CarveSpec& carve) {
    std::mt19937_64 rng(carve.seed * 0x9E3779B97F4A7C15ull + 17);
    auto u32 = [&] { return static_cast<std::uint32_t>(rng() >> 32); };
    std::vector<Pick> picks;
    for (std::size_t i = 0; i < carve.steps; ++i) {
        switch (carve.style) {
            case CarveSpec::Style::tool: picks.push_back(Pick::tool(u32(), u32())); break;
            case CarveSpec::Style::random: picks.push_back(Pick::random(u32())); break;
            case CarveSpec::Style::mixed: {
                const std::uint32_t r = u32() % 10;
                if (r < 5)
                    picks.push_back(Pick::tool(u32(), u32()));
                else if (r < 8)
                    picks.push_back(Pick::random(u32()));
                else
                    picks.push_back(Pick::singular(u32(), u32()));
                break;
            }
        }
    }
    return picks;
}

Carver carve_afresh(const MeshSpec& spec, const CarveSpec& carve) {
    Carver c(base_mesh(spec));
    c.context = to_code(spec) + " carved by " + to_code(carve);
    c.run(carve_picks(carve), carve_options());
    try {
        c.check_all();
    } catch (const CheckFailure& e) {
        throw CheckFailure(std::string(e.what()) + "\nreached by: " + c.context);
    }
    return c;
}

std::shared_ptr<const Carver> carved(const MeshSpec& spec, const CarveSpec& carve) {
    static std::map<std::string, std::shared_ptr<const Carver>> cache;
    const std::string key = to_code(spec) + " " + to_code(carve);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
    if (cache.size() >= 128) cache.clear();  // bounded memory; entries are cheap to rebuild
    auto c = std::make_shared<const Carver>(carve_afresh(spec, carve));
    cache.emplace(key, c);
    return c;
}

}  // namespace cautery::props
