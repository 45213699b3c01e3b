// End-to-end checks of the simulator (ctest label e2e), judged by the independent validators:
// every built-in gesture on every paper mesh and reference mesh stays manifold and conformal
// after every step; runs replay from their seed and from a recorded CSV; a plunge pierces the
// thin sheet; nothing is removed outside the cautery radius but plan tets in the stars of their
// targets' vertices. (`cautery sim` itself is tested in app/tests/sim_cli_test.cc.)
//
// Sanitizer builds define CAUTERY_E2E_LIGHT (fewer steps); CAUTERY_E2E_STEPS overrides the
// number of steps of the gesture runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/manifold_validator.h"
#include "core/removability.h"
#include "gen/generators.h"
#include "geom/conformal_geometry.h"
#include "geom/near_tip.h"
#include "io/mesh_io.h"
#include "sim/scenario.h"
#include "sim/simulated_device.h"

#ifndef CAUTERY_E2E_LIGHT
#define CAUTERY_E2E_LIGHT 0
#endif

namespace cautery::sim {
namespace {

namespace fs = std::filesystem;

std::size_t gesture_steps() {
    if (const char* s = std::getenv("CAUTERY_E2E_STEPS")) return std::strtoull(s, nullptr, 10);
    return CAUTERY_E2E_LIGHT ? 500 : 2000;
}

fs::path tmp_dir() {
    const fs::path d = fs::path(CAUTERY_TEST_TMP) /
                       ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(d);
    return d;
}

std::string data_file(const std::string& name) {
    return std::string(CAUTERY_DATA_DIR) + "/meshes/" + name;
}

//! Meshes are generated once per process.
const MeshData& paper_mesh(const std::string& shape) {
    static std::map<std::string, MeshData> cache;
    auto it = cache.find(shape);
    if (it == cache.end()) it = cache.emplace(shape, gen::generate(shape, 0, 1)).first;
    return it->second;
}

MeshData input_mesh(const std::string& name) {
    if (name.find('.') != std::string::npos) return read_mesh(data_file(name)).mesh;
    return paper_mesh(name);
}

//! Euler characteristic V - E + F of the boundary of the alive tets, counted from scratch.
long surface_euler(const MeshData& d) {
    std::map<std::array<std::uint32_t, 3>, int> faces;
    for (std::size_t t = 0; t < d.tets.size(); ++t) {
        if (!d.removed_at.empty() && d.removed_at[t] >= 0) continue;
        for (int skip = 0; skip < 4; ++skip) {
            std::array<std::uint32_t, 3> f{};
            for (int i = 0, j = 0; i < 4; ++i)
                if (i != skip) f[j++] = d.tets[t][i];
            std::sort(f.begin(), f.end());
            ++faces[f];
        }
    }
    std::set<std::uint32_t> vertices;
    std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
    long triangles = 0;
    for (const auto& [f, n] : faces) {
        if (n != 1) continue;
        ++triangles;
        vertices.insert(f.begin(), f.end());
        edges.insert({f[0], f[1]});
        edges.insert({f[0], f[2]});
        edges.insert({f[1], f[2]});
    }
    return static_cast<long>(vertices.size()) - static_cast<long>(edges.size()) + triangles;
}

RunSpec spec_for(const std::string& mesh, const std::string& gesture, std::size_t steps) {
    RunSpec s;
    s.name = mesh;
    s.mesh_data = input_mesh(mesh);
    s.gesture = gesture;
    s.steps = steps;
    s.seed = 3;
    s.allow_inverted = true;  // the reference meshes as written (SOFA's single_tetra is inverted)
    return s;
}

// --- every gesture on every mesh, validator on ---

class EveryGesture : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryGesture, StaysManifoldAndConformalAfterEveryStep) {
    const std::string mesh = GetParam();
    for (const std::string& gesture : gesture_names()) {
        SCOPED_TRACE(mesh + ", gesture " + gesture + ", seed 3");
        RunSpec spec = spec_for(mesh, gesture, gesture_steps());
        spec.validate = true;
        const RunResult r = run_spec(spec);
        ASSERT_TRUE(r.log.manifold_after_every_step.has_value());
        EXPECT_TRUE(*r.log.manifold_after_every_step) << r.log.validation_failure;
        // Judge the end ourselves too, rather than trusting the simulator's flag.
        const MeshData end = r.mesh.to_data();
        const ManifoldReport m = check_manifold(end);
        EXPECT_TRUE(m.ok()) << m.summary();
        EXPECT_TRUE(is_conformal(end)) << conformal_summary(end);
        EXPECT_EQ(r.log.steps - r.log.drain_steps, gesture_steps());
        if (gesture != "random") {
            EXPECT_GT(r.log.removed_tets, 0u) << "the cautery removed nothing";
        }
    }
}

INSTANTIATE_TEST_SUITE_P(PaperMeshes, EveryGesture,
                         ::testing::Values("cylinder", "sheet", "liver3970", "liver8454",
                                           "liver9933"));
INSTANTIATE_TEST_SUITE_P(ReferenceMeshes, EveryGesture,
                         ::testing::Values("liver.msh", "cylinder.msh", "cube_low_res.msh",
                                           "msh4_cube.msh", "single_tetra.msh"),
                         [](const auto& info) {
                             std::string n = info.param;
                             std::replace(n.begin(), n.end(), '.', '_');
                             return n;
                         });

// --- replay ---

nlohmann::json without_timing(const Report& r) {
    nlohmann::json j = nlohmann::json::parse(report_json(r));
    for (const char* k : {"step_time_us", "unpreempted_step_time_us", "steps_preempted"})
        j.erase(k);
    return j;
}

TEST(Replay, SameSeedSameReportAndMesh) {
    RunSpec spec = spec_for("liver3970", "random", CAUTERY_E2E_LIGHT ? 1500 : 6000);
    spec.noise_counts = 3;
    spec.seed = 11;
    const RunResult a = run_spec(spec), b = run_spec(spec);
    ASSERT_GT(a.report.operations, 10u) << "too short a run to mean anything";
    EXPECT_EQ(without_timing(a.report), without_timing(b.report));
    EXPECT_EQ(a.mesh.to_data(), b.mesh.to_data());
    spec.seed = 12;
    const RunResult c = run_spec(spec);
    EXPECT_NE(a.mesh.to_data(), c.mesh.to_data()) << "the seed should matter";
}

TEST(Replay, TheSeedAloneChangesTheEncoderNoise) {
    // "sweep" is not seeded: with noise the seed is all that tells two runs apart, so the device
    // readings of seeds 5 and 6 differ, and seed 5 twice gives the same ones; without noise the
    // seed changes nothing.
    const auto readings = [](std::uint64_t seed, double noise) {
        RunSpec spec = spec_for("liver.msh", "sweep", 300);
        spec.noise_counts = noise;
        spec.seed = seed;
        spec.record_readings = true;
        return run_spec(spec).log.readings;
    };
    const auto five = readings(5, 3);
    ASSERT_EQ(five.size(), 300u);
    EXPECT_EQ(readings(5, 3), five);
    EXPECT_NE(readings(6, 3), five) << "the seed should reach the encoder noise";
    EXPECT_EQ(readings(5, 0), readings(6, 0));
}

TEST(Replay, RecordedCsvReplaysExactly) {
    RunSpec spec = spec_for("liver3970", "strokes", CAUTERY_E2E_LIGHT ? 1500 : 5000);
    spec.noise_counts = 2;
    spec.record_readings = true;
    spec.record_plans = true;
    const RunResult first = run_spec(spec);
    ASSERT_GT(first.report.operations, 10u);
    const fs::path csv = tmp_dir() / "session.csv";
    write_gesture_csv(csv.string(), first.log.readings);

    RunSpec replay = spec_for("liver3970", csv.string(), 0);
    replay.record_readings = true;
    replay.record_plans = true;
    const RunResult second = run_spec(replay);
    EXPECT_EQ(second.log.readings, first.log.readings);
    EXPECT_EQ(second.mesh.to_data(), first.mesh.to_data());
    EXPECT_EQ(without_timing(second.report), without_timing(first.report));
    ASSERT_EQ(second.log.plans.size(), first.log.plans.size());
    for (std::size_t i = 0; i < first.log.plans.size(); ++i) {
        EXPECT_EQ(second.log.plans[i].tets, first.log.plans[i].tets) << i;
        EXPECT_EQ(second.log.plans[i].step, first.log.plans[i].step) << i;
    }
}

// The whole removal sequence: every applied plan, its step and its tets.
void expect_same_removals(const RunLog& a, const RunLog& b, const std::string& what) {
    ASSERT_EQ(a.plans.size(), b.plans.size()) << what;
    for (std::size_t i = 0; i < a.plans.size(); ++i) {
        EXPECT_EQ(a.plans[i].step, b.plans[i].step) << what << ", plan " << i;
        EXPECT_EQ(a.plans[i].target, b.plans[i].target) << what << ", plan " << i;
        ASSERT_EQ(a.plans[i].tets, b.plans[i].tets) << what << ", plan " << i;
    }
    EXPECT_EQ(a.steps, b.steps) << what;
}

TEST(Replay, TheRemovalSequenceIsTheSameAcrossRunsAndBudgetsThatDoNotBind) {
    RunSpec spec = spec_for("liver3970", "strokes", CAUTERY_E2E_LIGHT ? 1500 : 4000);
    spec.record_plans = true;
    // The default budget, twice: the same run (the budget counts work, it reads no clock).
    const RunResult a = run_spec(spec), b = run_spec(spec);
    ASSERT_GT(a.log.plans.size(), 20u) << "too short a run to mean anything";
    expect_same_removals(a.log, b.log, "the default budget, twice");
    EXPECT_EQ(without_timing(a.report), without_timing(b.report));
    // No budget, and one that never binds: the same removals, nothing deferred.
    spec.step_budget_us = 0;
    const RunResult none = run_spec(spec);
    spec.step_budget_us = 1e12;
    spec.search_quota_us = 1e12;  // the search quota binds on its own
    const RunResult vast = run_spec(spec);
    expect_same_removals(none.log, vast.log, "no budget against a budget that never binds");
    EXPECT_EQ(none.log.deferred, 0u);
    EXPECT_EQ(vast.log.deferred, 0u);
    EXPECT_EQ(vast.log.cut_short, 0u);
    // A budget that binds hard (one unit a step, raised to the smallest the solver works with)
    // defers targets; its run still replays exactly and stays manifold after every step.
    spec.step_budget_us = 1e-6;
    spec.search_quota_us = kDefaultSearchQuotaUs;
    spec.validate = true;
    const RunResult tight = run_spec(spec), again = run_spec(spec);
    const std::size_t smallest = min_budget_units(SolverOptions{});
    EXPECT_EQ(tight.log.step_budget_units, smallest);
    EXPECT_EQ(tight.log.search_quota_units, smallest);  // at most the budget
    EXPECT_GT(tight.log.deferred, 0u);
    EXPECT_EQ(tight.log.steps_over_budget, 0u);
    for (std::uint32_t w : tight.log.step_work) ASSERT_LE(w, smallest);
    EXPECT_TRUE(tight.log.manifold_after_every_step.value_or(false))
        << tight.log.validation_failure;
    expect_same_removals(tight.log, again.log, "a binding budget, twice");
}

// --- piercing the thin sheet (section 3.1) ---

TEST(Plunge, PiercesTheThinSheet) {
    RunSpec spec = spec_for("sheet", "plunge", 2000);
    spec.validate = true;
    const RunResult r = run_spec(spec);
    ASSERT_EQ(surface_euler(r.input), 2) << "the sheet should start as a sphere";
    const MeshData end = r.mesh.to_data();
    EXPECT_EQ(surface_euler(end), 0) << "a hole through the sheet makes its surface a torus";
    EXPECT_TRUE(check_manifold(end).ok());
    EXPECT_TRUE(r.log.manifold_after_every_step.value_or(false)) << r.log.validation_failure;

    // The same tip path with one-by-one removal (3.3.1 only) cannot pierce it.
    TetMesh naive = TetMesh::build(r.input);
    NearTipIndex index(naive);
    DeviceOptions options;
    options.insertion_quantum = r.scene.diagonal * 1e-5;
    options.limits.insertion_max = r.scene.insertion_max;
    SimulatedDevice device(r.gesture, options);
    DeviceState s;
    std::int32_t step = 0;
    std::size_t removed = 0;
    while (device.read(s)) {
        if (s.pedal)
            for (const TetHit& h : index.within(r.scene.trocar.tip(s), r.scene.radius, naive))
                if (naive.alive(h.tet) && is_removable(naive, h.tet)) {
                    naive.remove(h.tet, step);
                    ++removed;
                }
        ++step;
    }
    EXPECT_GT(removed, 0u);
    const MeshData one_by_one = naive.to_data();
    EXPECT_TRUE(check_manifold(one_by_one).ok());
    EXPECT_EQ(surface_euler(one_by_one), 2) << "one-by-one removal should not make a hole";
}

// --- locality ---

TEST(Locality, OnlyTargetsInTheRadiusAndPlanTetsInTheirStars) {
    for (const std::string gesture : {"strokes", "random", "plunge"}) {
        SCOPED_TRACE(gesture);
        RunSpec spec = spec_for("liver8454", gesture, CAUTERY_E2E_LIGHT ? 1500 : 6000);
        spec.record_plans = true;
        const RunResult r = run_spec(spec);
        const MeshData& in = r.input;
        const MeshData end = r.mesh.to_data();
        ASSERT_FALSE(r.log.plans.empty());
        std::map<std::uint32_t, std::int32_t> planned;  // tet -> step of its plan
        for (const AppliedPlan& p : r.log.plans) {
            const auto& tv = in.tets[p.target.value()];
            Point3 c{0, 0, 0};
            for (std::uint32_t v : tv) c = c + in.points[v];
            c = 0.25 * c;
            EXPECT_LE(std::sqrt(squared_distance(c, p.tip)), r.scene.radius * (1 + 1e-12))
                << "target " << p.target.value() << " at step " << p.step;
            const std::set<std::uint32_t> target_vertices(tv.begin(), tv.end());
            EXPECT_TRUE(std::find(p.tets.begin(), p.tets.end(), p.target) != p.tets.end());
            for (TetId t : p.tets) {
                const auto& x = in.tets[t.value()];
                EXPECT_TRUE(
                    std::any_of(x.begin(), x.end(),
                                [&](std::uint32_t v) { return target_vertices.count(v) > 0; }))
                    << "tet " << t.value() << " of the plan for " << p.target.value()
                    << " is outside the stars of its vertices";
                EXPECT_TRUE(planned.emplace(t.value(), p.step).second) << "tet removed twice";
            }
        }
        for (std::size_t t = 0; t < end.tets.size(); ++t) {
            const auto it = planned.find(static_cast<std::uint32_t>(t));
            if (it == planned.end()) {
                EXPECT_LT(end.removed_at[t], 0) << "tet " << t << " died outside any plan";
            } else {
                EXPECT_EQ(end.removed_at[t], it->second) << "tet " << t;
            }
        }
    }
}

}  // namespace
}  // namespace cautery::sim
