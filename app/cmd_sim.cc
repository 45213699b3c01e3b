// `cautery sim`: runs the simulator (sim/) on a mesh (a file, a generated shape, or the built-in
// liver scenario) or the paper's experiment (--paper), prints the paper's tables, and writes the
// report, the carved mesh, frames, a picture and a recording on request. The simulator throws
// sim::InputError with a kind; this file maps it to the exit code (app/exit_codes.h).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <new>
#include <optional>
#include <string>
#include <vector>

#include "app/cmd_sim.h"
#include "app/exit_codes.h"
#include "app/mesh_files.h"
#include "gen/generators.h"
#include "io/file.h"
#include "io/mesh_io.h"
#include "sim/gesture.h"
#include "sim/paper_results.h"
#include "sim/progress.h"
#include "sim/report.h"
#include "sim/scenario.h"
#include "sim/surface_plot.h"

namespace cautery::app {

namespace {

namespace fs = std::filesystem;
using namespace cautery::sim;

constexpr std::size_t kMaxSteps = 100'000'000;

std::string extension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

//! write_file (atomic), with the flag that named the file in the error.
void write_output(const std::string& flag, const std::string& path, std::string_view bytes) {
    try {
        write_file(path, bytes);
    } catch (const WriteError& e) {
        throw InputError(flag + " " + e.what());
    }
}

//! The files written under --frames DIR: the frames and the collection that lists them.
std::string frame_name(std::size_t frame) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06zu.vtu", frame);
    return name;
}
constexpr const char* kCollection = "frames.pvd";

//! A ParaView collection (.pvd): each frame with its simulation step as its time, so that
//! ParaView plays the cut as a time series.
std::string pvd_text(const std::vector<std::size_t>& steps) {
    std::string s =
        "<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        "  <Collection>\n";
    for (std::size_t i = 0; i < steps.size(); ++i)
        s += "    <DataSet timestep=\"" + std::to_string(steps[i]) +
             "\" group=\"\" part=\"0\" file=\"" + frame_name(i) + "\"/>\n";
    s += "  </Collection>\n</VTKFile>\n";
    return s;
}

//! Every output must not name an input (unless --in-place) and must be writable: checked
//! before the run, not after it. Makes the --frames directory.
void check_files(const SimArgs& a) {
    std::vector<std::string> inputs;
    if (!a.mesh.empty()) inputs = mesh_files(a.mesh);
    if (!a.gesture.empty() && !is_builtin_gesture(a.gesture)) inputs.push_back(a.gesture);
    auto files = [](const std::string& path) {
        return path.empty() ? std::vector<std::string>{} : std::vector<std::string>{path};
    };
    std::vector<Output> outputs = {{"--report", files(a.report)},
                                   {"--save", files(a.save)},
                                   {"--png", files(a.png)},
                                   {"--record", files(a.record)}};
    if (!a.frames.empty()) {
        std::error_code ec;
        fs::create_directories(a.frames, ec);
        if (ec || !fs::is_directory(a.frames))
            throw InputError("--frames " + a.frames + ": cannot make the directory" +
                             (ec ? ": " + ec.message() : std::string()));
        outputs.push_back({"--frames",
                           {(fs::path(a.frames) / frame_name(0)).string(),
                            (fs::path(a.frames) / kCollection).string()}});
    }
    check_outputs("sim", outputs, inputs, a.in_place);
}

void check_args(const SimArgs& a) {
    if (a.radius && (!(*a.radius > 0) || !std::isfinite(*a.radius))) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%g", *a.radius);
        throw InputError(std::string("--radius must be a positive number (got ") + buf + ")");
    }
    if (!a.solver.empty() && a.solver != "full" && a.solver != "paper")
        throw InputError("--solver must be full or paper (got '" + a.solver + "')");
    if (a.frame_every == 0) throw InputError("--frame-every must be at least 1");
    if (a.steps > kMaxSteps)
        throw InputError("--steps is above the limit of " + std::to_string(kMaxSteps) +
                         " (28 hours of surgery at 1 kHz)");
    if (!(a.step_budget_us >= 0) || !std::isfinite(a.step_budget_us))
        throw InputError("--step-budget-us must be a non-negative number of microseconds");
    if (!(a.search_quota_us >= 0) || !std::isfinite(a.search_quota_us))
        throw InputError("--search-quota-us must be a non-negative number of microseconds");
    if (!(a.noise >= 0) || !std::isfinite(a.noise))
        throw InputError("--noise must be a non-negative number of encoder counts");
    if (a.tets > gen::kMaxTargetTets)
        throw InputError("--tets is above the limit of " + std::to_string(gen::kMaxTargetTets));
    if (!a.save.empty() && extension(a.save) != ".vtk" && extension(a.save) != ".vtu")
        throw InputError("--save " + a.save +
                         ": use .vtk or .vtu (they keep the removal step per tet)");
    if (!a.png.empty() && extension(a.png) != ".png")
        throw InputError("--png " + a.png + ": the file name must end in .png");
}

SolverMode solver_of(const std::string& s) {
    return s == "paper" ? SolverMode::paper : SolverMode::full;
}

std::string describe(const RunSpec& s, const Scene& scene, const RunResult& r) {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "cautery sim: %s (%zu tets, %zu vertices), gesture %s, seed %llu, radius %.4g, "
                  "solver %s, step budget %g us (%zu work units), search quota %g us (%zu)%s\n",
                  r.report.name.c_str(), r.input.tets.size(), r.input.points.size(),
                  s.gesture.c_str(), static_cast<unsigned long long>(s.seed), scene.radius,
                  to_string(s.solver), s.step_budget_us, budget_units(s.step_budget_us),
                  s.search_quota_us, budget_units(s.search_quota_us),
                  s.validate ? ", validating every step" : "");
    return buf;
}

void run_single(const SimArgs& a, std::ostream& out, std::ostream& err) {
    RunSpec spec;
    const bool defaults = a.mesh.empty() && a.shape.empty();
    if (defaults) {
        spec = default_scenario();
    } else if (!a.mesh.empty()) {
        spec.mesh_file = a.mesh;
    } else {
        spec.shape = a.shape;
        spec.tets = a.tets;
    }
    if (!a.gesture.empty()) spec.gesture = a.gesture;
    if (a.steps > 0) spec.steps = a.steps;
    spec.seed = a.seed;
    spec.radius = a.radius.value_or(0);
    spec.solver = solver_of(a.solver);
    spec.validate = a.validate;
    spec.allow_inverted = a.allow_inverted;
    spec.noise_counts = a.noise;
    spec.max_operations = a.operations;
    spec.step_budget_us = a.step_budget_us;
    spec.search_quota_us = a.search_quota_us;
    spec.record_readings = !a.record.empty();
    if (!is_builtin_gesture(spec.gesture) && a.noise > 0)
        err << "cautery sim: --noise is ignored for a recorded gesture (it replays exactly)\n";
    out << "cautery sim: seed " << spec.seed << " (the same seed replays the same run)\n"
        << std::flush;

    const std::size_t expected = spec.steps > 0 ? spec.steps : kDefaultSteps;
    Progress progress("sim", is_builtin_gesture(spec.gesture) ? expected : 0);
    std::vector<std::size_t> frame_steps;
    std::string frame_error;
    auto on_step = [&](const Simulator& sim) {
        progress.update(sim.log().steps, sim.log().operations.size());
        if (!a.frames.empty() && frame_error.empty() && sim.log().steps % a.frame_every == 0) {
            try {
                write_mesh((fs::path(a.frames) / frame_name(frame_steps.size())).string(),
                           sim.mesh().alive_data());
                frame_steps.push_back(sim.log().steps);
            } catch (const std::exception& e) {
                frame_error = e.what();
            }
        }
    };
    RunResult r = run_spec(spec, on_step);
    progress.finish();
    if (!frame_error.empty()) throw InputError("--frames: " + frame_error);
    if (!a.frames.empty())
        write_output("--frames", (fs::path(a.frames) / kCollection).string(),
                     pvd_text(frame_steps));

    out << describe(spec, r.scene, r);
    char buf[200];
    std::snprintf(buf, sizeof buf, "  loop: %zu steps (%.1f s of surgery at 1 kHz) in %.2f s\n",
                  r.log.steps, static_cast<double>(r.log.steps) / 1000.0, r.seconds);
    out << buf;
    print_report(out, r.report);
    print_definitions(out);

    if (!a.report.empty()) {
        write_output("--report", a.report, report_json(r.report));
        out << "wrote " << a.report << "\n";
    }
    if (!a.save.empty()) {
        try {
            MeshData carved = r.mesh.to_data();  // with the input's regions
            carved.labels = r.input.labels;
            carved.entities = r.input.entities;
            write_mesh(a.save, carved);  // atomic
        } catch (const std::exception& e) {
            throw InputError(std::string("--save: ") + e.what());
        }
        out << "wrote " << a.save
            << " (cell data removed_at: the step that removed each tet, -1 alive)\n";
    }
    if (!a.frames.empty())
        out << "wrote " << frame_steps.size() << " frames to " << a.frames << " (open "
            << kCollection << " in ParaView: a time series by step)\n";
    if (!a.record.empty()) {
        write_output("--record", a.record, to_gesture_csv(r.log.readings));
        out << "wrote " << a.record << " (replay it with --gesture " << a.record << ")\n";
    }
    if (!a.png.empty()) {
        try {
            AtomicFile png(a.png);  // gnuplot writes the temporary; it replaces the target
            plot_surface_png(r.mesh, png.temporary_path(),
                             r.report.name + " after " + spec.gesture + " (cut in red)");
            png.commit();
        } catch (const std::exception& e) {
            throw InputError(std::string("--png: ") + e.what());
        }
        out << "wrote " << a.png << "\n";
    }
    if (r.log.manifold_after_every_step == false)
        throw InputError("internal error: validation failed " + r.log.validation_failure,
                         ErrorKind::internal);
}

void run_paper(const SimArgs& a, std::ostream& out) {
    if (!a.mesh.empty() || !a.shape.empty() || !a.gesture.empty() || a.steps > 0 || a.radius ||
        !a.save.empty() || !a.frames.empty() || !a.png.empty() || !a.record.empty() ||
        a.operations > 0 || a.noise > 0)
        throw InputError(
            "--paper runs the paper's own setup; it takes only --seed, --solver, "
            "--step-budget-us, --search-quota-us, --report and --validate");
    std::vector<SolverMode> solvers;
    if (a.solver.empty())
        solvers = {SolverMode::paper, SolverMode::full};
    else
        solvers = {solver_of(a.solver)};
    out << "cautery sim --paper: the paper's five meshes, strokes, the paper's operation counts, "
           "seed "
        << a.seed << "\n"
        << std::flush;
    std::vector<std::vector<Report>> ours(kPaperResults.size());
    std::vector<Report> flat;
    std::string failed;
    for (std::size_t i = 0; i < kPaperResults.size(); ++i) {
        const MeshData mesh = load_input(paper_scenario(i, SolverMode::full, a.seed));  // once
        for (SolverMode mode : solvers) {
            RunSpec spec = paper_scenario(i, mode, a.seed);
            spec.mesh_data = mesh;
            spec.validate = a.validate;
            spec.step_budget_us = a.step_budget_us;
            spec.search_quota_us = a.search_quota_us;
            Progress progress("sim --paper " + spec.name + " " + to_string(mode),
                              spec.max_operations, "operations");
            RunResult r = run_spec(spec, [&](const Simulator& sim) {
                progress.update(sim.log().operations.size(), sim.log().operations.size());
            });
            progress.finish();
            char buf[300];
            std::snprintf(buf, sizeof buf,
                          "  %s (%zu tets), solver %s: %zu operations in %zu steps, radius %.4g, "
                          "%.2f s\n",
                          spec.name.c_str(), r.input.tets.size(), to_string(mode),
                          r.report.operations, r.log.steps, r.scene.radius, r.seconds);
            out << buf << std::flush;
            if (r.log.manifold_after_every_step == false)
                failed += spec.name + " (" + to_string(mode) + "): validation failed " +
                          r.log.validation_failure + "\n";
            ours[i].push_back(r.report);
            flat.push_back(r.report);
        }
    }
    print_paper_comparison(out, ours);
    print_definitions(out);
    if (!a.report.empty()) {
        write_output("--report", a.report, reports_json(flat));
        out << "wrote " << a.report << "\n";
    }
    if (!failed.empty()) throw InputError("internal error:\n" + failed, ErrorKind::internal);
}

int exit_code(ErrorKind kind) {
    switch (kind) {
        case ErrorKind::bad_input: return kExitBadInput;
        case ErrorKind::invalid_mesh: return kExitInvalid;
        case ErrorKind::internal: return kExitInternal;
    }
    return kExitInternal;
}

void run_sim_command(const SimArgs& args, std::ostream& out, std::ostream& err) {
    // fail() is called outside the try (the ExitRequest it throws goes to main()).
    ErrorKind kind = ErrorKind::internal;
    std::string message;
    try {
        check_args(args);
        check_files(args);
        if (args.paper)
            run_paper(args, out);
        else
            run_single(args, out, err);
        return;
    } catch (const InputError& e) {
        kind = e.kind();
        message = e.what();
    } catch (const SimulationError& e) {
        message = std::string("internal error: ") + e.what();
    } catch (const std::bad_alloc&) {
        kind = ErrorKind::bad_input;
        message = "out of memory";
    } catch (const std::exception& e) {
        message = std::string("internal error: ") + e.what();
    }
    fail("sim", exit_code(kind), message);
}

}  // namespace

void run_sim(const SimArgs& args) { run_sim_command(args, std::cout, std::cerr); }

}  // namespace cautery::app
