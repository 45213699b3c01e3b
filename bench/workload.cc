#include "bench/workload.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "core/classification.h"
#include "core/manifold_validator.h"
#include "sim/scene.h"

namespace cautery::bench {

const char* outcome_name(Outcome o) {
    switch (o) {
        case Outcome::removable: return "removable";
        case Outcome::interior: return "interior";
        case Outcome::simple_path: return "simple_path";
        case Outcome::extended_path: return "extended_path";
        case Outcome::half_adjacency: return "half_adjacency";
        case Outcome::whole_adjacency: return "whole_adjacency";
        case Outcome::exact: return "exact";
        case Outcome::unresolved: return "unresolved";
    }
    return "?";
}

namespace {

bool touches_surface(const TetMesh& mesh, TetId t) {
    for (VertexId v : mesh.vertices(t))
        if (mesh.is_surface_vertex(v)) return true;
    return false;
}

std::size_t index_of(Outcome o) { return static_cast<std::size_t>(o); }

double mesh_volume(const TetMesh& mesh) {
    double v = 0;
    for (std::size_t i = 0; i < mesh.num_tets(); ++i) {
        const auto c = mesh.vertices(TetId(static_cast<std::uint32_t>(i)));
        v += std::abs(
            signed_volume(mesh.point(c[0]), mesh.point(c[1]), mesh.point(c[2]), mesh.point(c[3])));
    }
    return v;
}

Point3 normalized(const Point3& p) {
    const double n = std::sqrt(dot(p, p));
    return n > 0 ? (1.0 / n) * p : Point3{0, 0, 1};
}

// A cautery stroke: the tip enters through a surface face and sweeps sideways (towards the
// middle of the mesh, so that it stays in tissue) while digging slowly, cutting a groove.
struct Stroke {
    Point3 start;
    Point3 inward;   // unit, into the mesh
    Point3 lateral;  // unit, perpendicular to inward
};

using FaceList = std::vector<std::pair<TetId, int>>;

FaceList surface_faces(const TetMesh& mesh) {
    FaceList faces;
    for (std::size_t i = 0; i < mesh.num_tets(); ++i) {
        const TetId t(static_cast<std::uint32_t>(i));
        if (!mesh.alive(t)) continue;
        for (int f = 0; f < 4; ++f)
            if (mesh.is_surface_face(t, f)) faces.emplace_back(t, f);
    }
    if (faces.empty()) throw std::runtime_error("mesh has no surface face to carve from");
    return faces;
}

Stroke random_stroke(const TetMesh& mesh, const FaceList& faces, const Point3& middle, Rng& rng) {
    const auto [t, f] = faces[rng.below(faces.size())];
    const Point3 a = mesh.point(mesh.vertex(t, kFaceVertices[f][0]));
    const Point3 b = mesh.point(mesh.vertex(t, kFaceVertices[f][1]));
    const Point3 c = mesh.point(mesh.vertex(t, kFaceVertices[f][2]));
    const Point3 opposite = mesh.point(mesh.vertex(t, f));
    Point3 n = normalized(cross(b - a, c - a));
    if (dot(n, opposite - a) < 0) n = -1.0 * n;
    const Point3 start = (1.0 / 3.0) * (a + b + c);
    Point3 towards = middle - start;
    towards = towards - dot(towards, n) * n;
    if (dot(towards, towards) < 1e-20)
        towards = cross(n, std::abs(n.x) < 0.9 ? Point3{1, 0, 0} : Point3{0, 1, 0});
    return {start, n, normalized(towards)};
}

// Steps [first, first + count) of a stroke, with the trocar a diagonal away along the line the
// tip enters on (so the shaft comes in through the face the stroke starts from).
StrokePath stroke_path(const Stroke& s, int first, int count, const WorkloadOptions& o,
                       double spacing, double diagonal) {
    StrokePath p;
    p.trocar.w = s.inward;
    p.trocar.u = s.lateral;
    p.trocar.v = cross(s.inward, s.lateral);
    p.trocar.origin = s.start - diagonal * s.inward;
    for (int k = first; k < first + count; ++k)
        p.tips.push_back(s.start + ((0.25 + o.dig_per_step * k) * spacing) * s.inward +
                         (o.sweep_per_step * k * spacing) * s.lateral);
    return p;
}

// The vertices within `depth` rings of the target's corners: what a solve of it may read
// (solve() looks at the stars of the target's vertices, set tests at the stars of the
// candidates' vertices: depth 2; a single removal only at the target's 1-ring).
void ring(const TetMesh& mesh, TetId target, int depth, std::vector<std::uint32_t>& stamp,
          std::uint32_t epoch, std::vector<VertexId>& out) {
    out.clear();
    auto add = [&](VertexId v) {
        if (stamp[v.value()] == epoch) return;
        stamp[v.value()] = epoch;
        out.push_back(v);
    };
    for (VertexId v : mesh.vertices(target)) add(v);
    std::size_t begin = 0;
    for (int d = 0; d < depth; ++d) {
        const std::size_t end = out.size();
        for (std::size_t i = begin; i < end; ++i)
            for (TetId t : mesh.incident_tets(out[i]))
                for (VertexId w : mesh.vertices(t)) add(w);
        begin = end;
    }
}

bool same_plan(const Plan& a, const Plan& b) {
    return a.strategy == b.strategy && a.tets == b.tets;
}

}  // namespace

Outcome outcome_of(const TetMesh& mesh, const Plan& plan) {
    switch (plan.strategy) {
        case Strategy::single:
            return touches_surface(mesh, plan.target) ? Outcome::removable : Outcome::interior;
        case Strategy::simple_path: return Outcome::simple_path;
        case Strategy::extended_path: return Outcome::extended_path;
        case Strategy::half_adjacency: return Outcome::half_adjacency;
        case Strategy::whole_adjacency: return Outcome::whole_adjacency;
        case Strategy::exact: return Outcome::exact;
        case Strategy::unresolved: return Outcome::unresolved;
    }
    return Outcome::unresolved;
}

sim::SimOptions sim_options(const Workload& w, const SolverOptions& solver) {
    sim::SimOptions o;
    o.radius = w.radius;
    o.solver = solver;
    o.stiffness = 1.0 / w.diagonal;
    o.record_plans = true;
    return o;
}

namespace {

// The stroke's poses, one reading a step, replayed exactly: no quantization, no noise, limits
// wide enough for any stroke of the workload.
sim::SimulatedDevice stroke_device(const Workload& w, const StrokePath& path) {
    sim::Gesture g;
    g.name = "bench stroke";
    for (std::size_t k = 0; k < path.tips.size(); ++k) {
        sim::DeviceState s = path.trocar.pose_for(path.tips[k]);
        s.time = static_cast<double>(k) / 1000.0;
        s.pedal = true;
        g.samples.push_back(s);
    }
    sim::DeviceOptions o;
    o.rate_hz = 1000;
    o.angle_quantum = 0;
    o.insertion_quantum = 0;
    o.limits.pitch = o.limits.yaw = 1.5;
    o.limits.insertion_max = 10 * w.diagonal;
    return sim::SimulatedDevice(std::move(g), o);
}

}  // namespace

StrokeRun::StrokeRun(Workload& w, const StrokePath& path, const sim::SimOptions& options)
    : mesh_(w.mesh),
      device_(stroke_device(w, path)),
      sim_(w.mesh, *w.index, device_, path.trocar, options) {}

void StrokeRun::undo() {
    const auto& plans = sim_.log().plans;
    for (auto p = plans.rbegin(); p != plans.rend(); ++p)
        for (auto t = p->tets.rbegin(); t != p->tets.rend(); ++t) mesh_.restore(*t);
}

bool remove_with_check(TetMesh& mesh, MeshData& mirror, TetId t, std::int32_t step) {
    mesh.remove(t, step);
    mirror.removed_at[t.value()] = step;
    const std::uint32_t changed[1] = {t.value()};
    if (check_manifold_after(mirror, changed).ok()) return true;
    mesh.restore(t);
    mirror.removed_at[t.value()] = TetMesh::kAlive;
    return false;
}

std::size_t Workload::batch_targets(Outcome o) const {
    std::size_t n = 0;
    for (const auto& b : batches[index_of(o)]) n += b.size();
    return n;
}

std::string Workload::describe() const {
    std::ostringstream s;
    s << data.tets.size() << " tets, " << data.points.size() << " points, TetGen "
      << generate_seconds << " s" << (from_cache ? " (cached)" : "") << "; carved " << carved_tets
      << " tets; spacing " << spacing << ", cautery radius " << radius << "; " << strokes.size()
      << " step strokes; targets:";
    for (std::size_t o = 0; o < kOutcomeCount; ++o)
        s << " " << outcome_name(static_cast<Outcome>(o)) << "="
          << batch_targets(static_cast<Outcome>(o)) << "/" << batches[o].size();
    s << "; setup " << setup_seconds << " s";
    return s.str();
}

Workload make_workload(const MeshSpec& spec, CachedMesh cached, const WorkloadOptions& options) {
    const auto t0 = std::chrono::steady_clock::now();
    Workload w;
    w.spec = spec;
    w.generate_seconds = cached.generate_seconds;
    w.from_cache = cached.from_cache;
    w.data = std::move(cached.data);
    w.mesh = TetMesh::build(w.data);
    if (w.mesh.num_tets() == 0) throw std::runtime_error(spec.file_name() + ": empty mesh");
    w.spacing = std::cbrt(mesh_volume(w.mesh) / static_cast<double>(w.mesh.num_tets()));
    w.radius = sim::default_radius(w.mesh);
    w.index = std::make_unique<NearTipIndex>(w.mesh);
    Rng rng(options.seed ^ (0x51ed27ull * (spec.target + 1)));
    Point3 lo = w.mesh.point(VertexId(0)), hi = lo;
    for (std::size_t v = 0; v < w.mesh.num_vertices(); ++v) {
        const Point3& p = w.mesh.point(VertexId(static_cast<std::uint32_t>(v)));
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    w.diagonal = std::sqrt(squared_distance(lo, hi));
    const Point3 middle = 0.5 * (lo + hi);

    // Carving prelude: the simulator cuts a few grooves (kept), so that targets sit on a surface
    // made by removal; the step benchmark then carries each stroke on, and plays more strokes
    // from the carved mesh.
    const FaceList faces = surface_faces(w.mesh);
    std::vector<Stroke> strokes;
    for (int c = 0; c < options.carve_strokes; ++c)
        strokes.push_back(random_stroke(w.mesh, faces, middle, rng));
    const sim::SimOptions carve = sim_options(w, SolverOptions{});
    for (const Stroke& st : strokes) {
        StrokeRun run(w, stroke_path(st, 0, options.carve_steps, options, w.spacing, w.diagonal),
                      carve);
        while (run.step()) {
        }
        w.carved_tets += run.log().removed_tets;
    }
    for (const Stroke& st : strokes)
        w.strokes.push_back(stroke_path(st, options.carve_steps, options.sim_steps, options,
                                        w.spacing, w.diagonal));
    for (int c = 0; c < options.step_strokes; ++c)
        w.strokes.push_back(stroke_path(random_stroke(w.mesh, faces, middle, rng), 0,
                                        options.stroke_steps, options, w.spacing, w.diagonal));

    // Candidates: the neighbourhood of the channels first, then the rest of the surface layer.
    std::vector<TetId> pool;
    std::vector<char> pooled(w.mesh.num_tets(), 0);
    {
        std::vector<TetId> near;
        for (const Stroke& st : strokes)
            for (const Point3& tip : stroke_path(st, 0, options.carve_steps + options.sim_steps,
                                                 options, w.spacing, w.diagonal)
                                         .tips)
                for (const TetHit& h : w.index->within(tip, 3 * w.radius, w.mesh))
                    near.push_back(h.tet);
        rng.shuffle(near);
        for (TetId t : near)
            if (!pooled[t.value()] && w.mesh.alive(t)) {
                pooled[t.value()] = 1;
                pool.push_back(t);
            }
        std::vector<TetId> layer;
        for (std::size_t i = 0; i < w.mesh.num_tets(); ++i) {
            const TetId t(static_cast<std::uint32_t>(i));
            if (!pooled[i] && w.mesh.alive(t) && touches_surface(w.mesh, t)) layer.push_back(t);
        }
        rng.shuffle(layer);
        // Alternate: half the targets from the cut walls, half from anywhere on the surface
        // (spread out, so that large independent batches exist).
        std::vector<TetId> merged;
        for (std::size_t i = 0; i < std::max(pool.size(), layer.size()); ++i) {
            if (i < pool.size()) merged.push_back(pool[i]);
            if (i < layer.size()) merged.push_back(layer[i]);
        }
        pool = std::move(merged);
    }
    std::array<std::vector<std::pair<TetId, Plan>>, kOutcomeCount> found;
    auto full = [&](Outcome o) { return found[index_of(o)].size() >= options.max_targets; };
    auto singular_full = [&] {
        for (Outcome o : {Outcome::simple_path, Outcome::extended_path, Outcome::half_adjacency,
                          Outcome::whole_adjacency, Outcome::exact, Outcome::unresolved})
            if (!full(o)) return false;
        return true;
    };
    // Paper mode first (fast); the full mode differs only where the paper gives up, and its
    // exact fallback can take up to a second, so it runs a bounded number of times (a count,
    // not a time, so that the targets do not depend on the machine).
    SolverOptions paper;
    paper.mode = SolverMode::paper;
    std::size_t full_solves = 0;
    for (TetId t : pool) {
        if (w.candidates_solved >= options.max_candidates) break;
        const Classification c = classify(w.mesh, t);
        if (c.kind == SingularityKind::none ? full(Outcome::removable) : singular_full()) continue;
        ++w.candidates_solved;
        Plan plan = solve(w.mesh, t, paper);
        if (!plan.resolved()) {
            if ((full(Outcome::exact) && full(Outcome::unresolved)) ||
                full_solves >= options.max_full_solves)
                continue;
            ++full_solves;
            plan = solve(w.mesh, t);
        }
        const Outcome o = outcome_of(w.mesh, plan);
        if (!full(o)) found[index_of(o)].emplace_back(t, std::move(plan));
    }
    // Interior tets: removable alone, far from any surface.
    for (std::size_t tries = 0; tries < 50 * options.max_targets && !full(Outcome::interior);
         ++tries) {
        const TetId t(static_cast<std::uint32_t>(rng.below(w.mesh.num_tets())));
        if (pooled[t.value()] || !w.mesh.alive(t) || touches_surface(w.mesh, t)) continue;
        pooled[t.value()] = 1;
        Plan plan = solve(w.mesh, t);
        if (outcome_of(w.mesh, plan) == Outcome::interior)
            found[index_of(Outcome::interior)].emplace_back(t, std::move(plan));
    }

    // Batches of targets whose 2-rings are disjoint (at most 64 batches: one bit per batch).
    std::vector<std::uint64_t> used(w.mesh.num_vertices(), 0);
    std::vector<std::uint32_t> stamp(w.mesh.num_vertices(), 0);
    std::uint32_t epoch = 0;
    std::vector<VertexId> region;
    const TetMesh reference = w.mesh;
    for (std::size_t o = 0; o < kOutcomeCount; ++o) {
        w.found[o] = found[o].size();
        std::fill(used.begin(), used.end(), 0);
        auto& batches = w.batches[o];
        std::vector<std::vector<const Plan*>> expected;
        // A single removal reads and changes only the target's 1-ring; a solver path reads the
        // stars of the candidates' vertices too: the 2-ring.
        const bool alone = o == index_of(Outcome::removable) || o == index_of(Outcome::interior);
        // The slow outcomes (milliseconds per call) go one per batch: nothing to amortize.
        const bool slow = o == index_of(Outcome::exact) || o == index_of(Outcome::unresolved);
        const std::size_t batch_size = slow ? 1 : options.batch_size;
        for (const auto& [t, plan] : found[o]) {
            ring(w.mesh, t, alone ? 1 : 2, stamp, ++epoch, region);
            for (std::size_t b = 0; b < 64; ++b) {
                if (b < batches.size() && batches[b].size() >= batch_size) continue;
                const std::uint64_t bit = std::uint64_t{1} << b;
                bool clash = false;
                for (VertexId v : region) clash = clash || (used[v.value()] & bit) != 0;
                if (clash) continue;
                for (VertexId v : region) used[v.value()] |= bit;
                if (b == batches.size()) {
                    batches.emplace_back();
                    expected.emplace_back();
                }
                batches[b].push_back(t);
                expected[b].push_back(&plan);
                break;
            }
        }
        // Check the independence empirically: solved in sequence, each target must get the plan
        // it gets alone; drop any that does not.
        for (std::size_t b = 0; b < batches.size(); ++b) {
            std::vector<TetId> kept;
            std::vector<Plan> applied;
            for (std::size_t i = 0; i < batches[b].size(); ++i) {
                Plan plan = solve(w.mesh, batches[b][i]);
                if (!same_plan(plan, *expected[b][i])) continue;
                kept.push_back(batches[b][i]);
                if (apply_plan(w.mesh, plan, 0)) applied.push_back(std::move(plan));
            }
            for (auto it = applied.rbegin(); it != applied.rend(); ++it) undo_plan(w.mesh, *it);
            batches[b] = std::move(kept);
        }
        std::erase_if(batches, [](const auto& b) { return b.empty(); });
        for (const auto& [t, plan] : found[o]) {
            w.probe_targets.push_back(t);
            if (o != index_of(Outcome::removable) && o != index_of(Outcome::interior))
                w.singular_targets.push_back(t);
        }
    }
    if (!(w.mesh == reference))
        throw std::logic_error(spec.file_name() + ": undo_plan did not restore the mesh exactly");
    rng.shuffle(w.probe_targets);
    rng.shuffle(w.singular_targets);
    w.mesh_data = w.mesh.to_data();
    w.setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return w;
}

}  // namespace cautery::bench
