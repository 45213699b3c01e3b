#include "sim/scenario.h"

#include <chrono>
#include <new>

#include "gen/generators.h"
#include "geom/admission.h"
#include "io/mesh_io.h"
#include "io/parse_error.h"
#include "sim/gesture.h"
#include "sim/paper_results.h"
#include "sim/simulated_device.h"

namespace cautery::sim {

namespace {

std::string input_name(const RunSpec& spec) {
    if (!spec.name.empty()) return spec.name;
    if (spec.mesh_data) return "mesh";
    return spec.mesh_file.empty() ? spec.shape : spec.mesh_file;
}

}  // namespace

const char* to_string(SolverMode mode) { return mode == SolverMode::paper ? "paper" : "full"; }

MeshData load_input(const RunSpec& spec) {
    MeshData data;
    const std::string name = spec.mesh_data           ? input_name(spec)
                             : spec.mesh_file.empty() ? "shape " + spec.shape
                                                      : spec.mesh_file;
    if (spec.mesh_data) {
        data = *spec.mesh_data;
    } else if (!spec.mesh_file.empty()) {
        try {
            data = read_mesh(spec.mesh_file).mesh;
        } catch (const ParseError& e) {
            throw InputError(e.what());
        } catch (const std::bad_alloc&) {
            throw InputError(spec.mesh_file + ":0: out of memory");
        } catch (const std::exception& e) {
            throw InputError(spec.mesh_file + ":0: " + e.what());
        }
    } else {
        try {
            data = gen::generate(spec.shape, spec.tets, spec.seed);
        } catch (const std::invalid_argument& e) {
            throw InputError(std::string("--shape: ") + e.what());
        } catch (const std::exception& e) {
            throw InputError("generating " + spec.shape + " failed: " + e.what(),
                             ErrorKind::internal);
        }
    }
    AdmissionOptions admission_options;
    admission_options.allow_inverted = spec.allow_inverted;
    const AdmissionReport admission = admit(data, admission_options);
    if (admission.empty())
        throw InputError(name + ": the mesh has no tetrahedron", ErrorKind::invalid_mesh);
    if (!admission.valid())
        throw InputError(name + ": " + admission.verdict() +
                             "; the simulator needs a manifold, conformal mesh:\n" +
                             admission.problems_text(8),
                         ErrorKind::invalid_mesh);
    return data;
}

RunResult run_spec(const RunSpec& spec, const std::function<void(const Simulator&)>& on_step) {
    if (spec.radius < 0 || !std::isfinite(spec.radius))
        throw InputError("--radius must be a positive number");
    if (!(spec.step_budget_us >= 0) || !std::isfinite(spec.step_budget_us))
        throw InputError("--step-budget-us must be a non-negative number of microseconds");
    if (!(spec.search_quota_us >= 0) || !std::isfinite(spec.search_quota_us))
        throw InputError("--search-quota-us must be a non-negative number of microseconds");
    RunResult result;
    // A recorded gesture is read first: a malformed file fails before any mesh work.
    const bool builtin = is_builtin_gesture(spec.gesture);
    if (!builtin) {
        try {
            result.gesture = read_gesture_csv(spec.gesture);
        } catch (const ParseError& e) {
            if (e.line() == 0 && !spec.gesture.ends_with(".csv"))
                throw InputError("--gesture: '" + spec.gesture +
                                 "' is neither a built-in gesture (sweep, plunge, scrape, "
                                 "strokes, random) nor a readable CSV file (" +
                                 e.problem() + ")");
            throw InputError(e.what());
        }
    }
    result.input = load_input(spec);
    try {
        result.mesh = TetMesh::build(result.input);
    } catch (const MeshBuildError& e) {
        throw InputError(input_name(spec) + ": " + e.what(), ErrorKind::invalid_mesh);
    }
    result.scene = make_scene(result.mesh, spec.radius, spec.work_centre);

    const std::size_t steps = spec.steps > 0 ? spec.steps : kDefaultSteps;
    DeviceOptions device;
    device.rate_hz = 1000;
    device.insertion_quantum = result.scene.diagonal * 1e-5;
    device.limits.insertion_max = result.scene.insertion_max;
    device.seed = spec.seed;
    if (builtin) {
        result.gesture = make_gesture(spec.gesture, result.scene, steps, device.rate_hz, spec.seed);
        device.noise_counts = spec.noise_counts;
    }
    SimulatedDevice dev(result.gesture, device);

    SimOptions options;
    options.radius = result.scene.radius;
    options.max_steps = builtin || spec.steps > 0 ? steps : 0;
    options.max_operations = spec.max_operations;
    options.solver.mode = spec.solver;
    options.validate = spec.validate;
    options.record_readings = spec.record_readings;
    options.record_plans = spec.record_plans;
    options.step_budget_us = spec.step_budget_us;
    options.search_quota_us = spec.search_quota_us;
    // Keep the stiffness in force per unit of depth, relative to the organ's size.
    options.stiffness = 1.0 / result.scene.diagonal;

    Simulator sim(result.mesh, dev, result.scene.trocar, options);
    const auto t0 = std::chrono::steady_clock::now();
    sim.run(on_step);
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    result.log = sim.log();
    result.report = make_report(result.log, input_name(spec), to_string(spec.solver));
    return result;
}

RunSpec default_scenario() {
    RunSpec s;
    s.name = "liver8454";
    s.shape = "liver8454";
    s.gesture = "strokes";
    s.steps = 30000;
    return s;
}

RunSpec paper_scenario(std::size_t mesh, SolverMode solver, std::uint64_t seed) {
    static const char* const kShapes[] = {"cylinder", "sheet", "liver3970", "liver8454",
                                          "liver9933"};
    RunSpec s;
    s.shape = kShapes[mesh];
    s.name = s.shape;
    s.gesture = "strokes";
    s.seed = seed;
    s.solver = solver;
    s.max_operations = static_cast<std::size_t>(kPaperResults[mesh].operations);
    s.steps = 300000;  // a cap (5 minutes of surgery); the operation count ends the run first
    if (s.shape == "liver9933") s.work_centre = gen::kLiverRefinedCentre;  // where it is refined
    return s;
}

}  // namespace cautery::sim
