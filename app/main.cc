// The `cautery` command line: check, gen, remove, info and sim, their options and help (CLI11),
// and main(). Each subcommand runs in its own file (app/commands.h); this is the only file of the
// command, with cli_numbers.cc, that includes CLI11 (a header-only library that costs seconds of
// compile time in every file that includes it). Results go to stdout, errors to stderr; the exit
// status is one of app/exit_codes.h.
#include <iostream>
#include <memory>
#include <new>
#include <string>

#include <CLI/CLI.hpp>

#include "app/cli_numbers.h"
#include "app/cmd_sim.h"
#include "app/commands.h"
#include "app/exit_codes.h"
#include "gen/generators.h"

#ifndef CAUTERY_VERSION
#define CAUTERY_VERSION "unknown"
#endif

namespace cautery::app {
namespace {

void register_check_command(CLI::App& app) {
    auto o = std::make_shared<CheckOptions>();
    CLI::App* sub = app.add_subcommand(
        "check",
        "Is the mesh conformal and manifold? Prints the offending vertices, edges and tets.");
    sub->add_option("MESH", o->mesh, "mesh file (.msh, .vtk, .vtu, .node/.ele, .mesh)")->required();
    sub->add_flag("--json", o->json, "print the full report as JSON on stdout");
    sub->add_flag("--allow-inverted", o->allow_inverted,
                  "accept tets with a negative orientation (still listed)");
    sub->add_flag("--pair-search", o->pair_search,
                  "test every pair of tets with touching boxes for an intersection, even when the "
                  "boundary surface proves there is none");
    sub->add_option("--max-lines", o->max_lines, "problems printed before the count of the rest")
        ->check(whole_number())
        ->capture_default_str();
    sub->footer(
        "Valid: at least one tet; conformal (no repeated vertex or index out of range, no\n"
        "duplicate tets, no face in three tets, no flat tet, every inner face between its two "
        "tets,\n"
        "no two tets meeting outside their shared face, edge or vertex: exact predicates); every\n"
        "tet positively oriented (det[b-a, c-a, d-a] > 0, as VTK, Gmsh and MEDIT order corners);\n"
        "manifold (vertex links spheres or disks, edge fans connected). When all else passes,\n"
        "the absence of intersections is first proved from the boundary surface (its triangles\n"
        "meet only where they share vertices, no piece of it inside another part of the mesh);\n"
        "the pair search runs when that proof fails, or always with --pair-search. Higher-order "
        "tets are "
        "read\n"
        "by their 4 corners, and said so.\n"
        "Exit status: 0 valid, 1 not valid (no tets, not manifold, not conformal, inverted tets),\n"
        "2 unreadable. Vertex and tet numbers are 0-based indices in file order.");
    sub->callback([o] { run_check(*o); });
}

void register_gen_command(CLI::App& app) {
    auto o = std::make_shared<GenOptions>();
    CLI::App* sub =
        app.add_subcommand("gen", "Generate a tetrahedral mesh of a shape with TetGen.");
    sub->add_option("SHAPE", o->shape, "the shape to mesh")
        ->required()
        ->check(CLI::IsMember(gen::shape_names()));
    sub->add_option("--tets", o->tets, "about how many tets (0: the shape's default)")
        ->check(whole_number())
        ->capture_default_str();
    sub->add_option("--seed", o->seed, "perturbs the input points; same seed, same mesh")
        ->check(whole_number())
        ->capture_default_str();
    sub->add_option("-o,--output", o->output, "output file (.vtk, .vtu, .msh, .mesh, .node)")
        ->required();
    sub->footer(
        "liver3970, liver8454, liver9933: the paper's meshes 3-5 (re-meshed from the surface of\n"
        "liver.msh; liver9933 is refined near its top). .node also writes the .ele beside it.\n"
        "Exit status: 0 written, 2 bad arguments or cannot write, 4 TetGen failed.");
    sub->callback([o] { run_gen(*o); });
}

void register_remove_command(CLI::App& app) {
    auto o = std::make_shared<RemoveOptions>();
    CLI::App* sub = app.add_subcommand(
        "remove", "Remove tets and keep the mesh manifold: solve and apply each target in turn.");
    sub->add_option("MESH", o->mesh, "mesh file (.msh, .vtk, .vtu, .node/.ele, .mesh)")->required();
    sub->add_option("--tet", o->target_texts,
                    "target tet id (0-based); repeat, or give a comma list")
        ->required()
        ->allow_extra_args(false);
    sub->add_option("-o,--output", o->output,
                    "write the carved mesh (.vtk, .vtu, .msh, .mesh, .node); never the input, "
                    "unless --in-place");
    sub->add_flag("--in-place", o->in_place,
                  "allow -o to name the input (without -o: write the result over the input)");
    sub->add_flag("--json", o->json, "print the plans as JSON on stdout");
    sub->add_option("--solver", o->solver, "the published algorithm, or more (see below)")
        ->check(CLI::IsMember({"paper", "full"}))
        ->capture_default_str();
    sub->add_option("--criterion", o->criterion, "minimum number of tets, or minimum volume")
        ->check(CLI::IsMember({"cardinality", "volume"}))
        ->capture_default_str();
    sub->add_option("--max-depth", o->max_path_depth, "3.4.2: search depth limit, in tets")
        ->capture_default_str()
        ->check(CLI::Range(1, 1000));
    sub->add_option("--exact-bound", o->exact_bound, "full: largest set the exact fallback tries")
        ->capture_default_str()
        ->check(CLI::Range(0, 64));
    sub->add_flag("--any-vertex", o->any_vertex,
                  "candidates need not share a vertex with the target");
    sub->add_flag("--allow-inverted", o->allow_inverted,
                  "accept a mesh with negatively oriented tets");
    sub->add_flag("--no-verify", o->no_verify,
                  "trust the input: skip the admission check of the mesh and the final manifold "
                  "check of the carved part");
    sub->add_option("--max-lines", o->max_lines, "problems printed when refusing a mesh")
        ->check(whole_number())
        ->capture_default_str();
    sub->footer(
        "Targets are solved and applied in turn: target i at step i (after any removal steps the\n"
        "file has already). A target removed by an earlier plan is reported as such.\n"
        "--solver paper: the published algorithm (3.4.2 one singular vertex, 3.4.3 one singular\n"
        "edge); full (default): also 0-surface-face tets with several singularities, and the "
        "exact\n"
        "solver when the heuristics find nothing. -o: .vtk/.vtu keep every tet, with removed_at\n"
        "cell data (-1 alive, else the step); .msh/.mesh/.node get the alive tets only (every\n"
        "vertex kept, so vertex ids stay). Region labels are kept in every format.\n"
        "Exit status: 0 every target removed, 1 the mesh is not conformal or not manifold "
        "(refused),\n"
        "2 unreadable file, bad arguments (e.g. a tet id out of range: nothing is written) or "
        "cannot\n"
        "write, 3 some target unresolved (the others are applied and written), 4 internal error.");
    sub->callback([o] {
        o->targets = whole_number_list(o->target_texts, "--tet");
        run_remove(*o);
    });
}

void register_info_command(CLI::App& app) {
    auto o = std::make_shared<InfoOptions>();
    CLI::App* sub = app.add_subcommand(
        "info", "Counts, surface size, connected components, regions and bounding box of a mesh.");
    sub->add_option("MESH", o->mesh, "mesh file (.msh, .vtk, .vtu, .node/.ele, .mesh)")->required();
    sub->add_flag("--json", o->json, "print the numbers as JSON on stdout");
    sub->footer("Exit status: 0 done, 2 unreadable.");
    sub->callback([o] { run_info(*o); });
}

void add_sim_flags(CLI::App& cmd, SimArgs& a) {
    auto* mesh =
        cmd.add_option("--mesh", a.mesh, "Mesh file to carve (.msh .vtk .vtu .mesh .node)");
    auto* shape = cmd.add_option("--shape", a.shape,
                                 "Generated shape instead: cube, sphere, cylinder, sheet, torus, "
                                 "liver, liver3970, liver8454, liver9933, points");
    mesh->excludes(shape);
    cmd.add_option("--tets", a.tets, "Tets of the generated shape (default: the shape's)")
        ->check(whole_number())
        ->needs(shape);
    cmd.add_option(
        "--gesture", a.gesture,
        "sweep, plunge, scrape, strokes (default), random, or a CSV file of timed device "
        "states (time,pitch,yaw,insertion,roll,pedal)");
    cmd.add_option("--steps", a.steps,
                   "Simulation steps at 1 kHz (default 8000; all of a CSV; 30000 for the default "
                   "scenario)")
        ->check(positive_whole_number());
    cmd.add_option("--seed", a.seed,
                   "Seed of the generated mesh, the gesture and the noise (default 1)")
        ->check(whole_number());
    cmd.add_option("--radius", a.radius,
                   "Cautery radius in mesh units (default: a ball holding ~10 median tets)");
    // The outputs: a file (or directory) name each.
    const struct {
        const char* flag;
        std::string SimArgs::*path;
        const char* help;
    } outputs[] = {
        {"--report", &SimArgs::report, "Write the tables as JSON to this file"},
        {"--save", &SimArgs::save, "Write the carved mesh (.vtk/.vtu, removal step per tet)"},
        {"--frames", &SimArgs::frames,
         "Write a .vtu frame of the alive tets every N steps into DIR"},
        {"--png", &SimArgs::png, "Draw the carved surface with gnuplot into this PNG"},
        {"--record", &SimArgs::record,
         "Write the device readings as a gesture CSV (replays the run exactly)"},
    };
    for (const auto& o : outputs) cmd.add_option(o.flag, a.*o.path, o.help);
    cmd.add_option("--frame-every", a.frame_every, "Steps between frames (default 100)")
        ->check(positive_whole_number());
    cmd.add_flag("--validate", a.validate,
                 "Run the independent manifold validator after every step (and the conformality "
                 "check at the start and the end)");
    cmd.add_option("--solver", a.solver,
                   "full (default: every singularity, exact fallback) or paper (as published)");
    cmd.add_flag("--paper", a.paper,
                 "Run the paper's experiment on its five meshes and print our tables beside its");
    cmd.add_option("--noise", a.noise, "Encoder noise, standard deviation in counts (default 0)");
    cmd.add_option("--operations", a.operations, "Stop after this many operations")
        ->check(whole_number());
    cmd.add_flag("--allow-inverted", a.allow_inverted,
                 "Accept a mesh with negatively oriented tets");
    cmd.add_flag("--in-place", a.in_place,
                 "Allow an output (--save, --record, ...) to name an input file");
    cmd.add_option("--step-budget-us", a.step_budget_us,
                   "The solver's work budget per step in microseconds, converted to counted work "
                   "units (default 100, of a 1 ms haptic tick; 0: none). Work past it is deferred "
                   "to later steps");
    cmd.add_option("--search-quota-us", a.search_quota_us,
                   "Of that budget, the exact searches' share per step in microseconds (default "
                   "25; 0: the whole budget). A search goes on over later steps");
}

void register_sim_command(CLI::App& app) {
    CLI::App* cmd = app.add_subcommand(
        "sim",
        "Surgery simulator: a simulated Laparoscopic Impulse Engine carves a mesh with an "
        "ultrasound cautery; prints the paper's tables. No arguments: strokes on a liver.");
    auto args = std::make_shared<SimArgs>();
    add_sim_flags(*cmd, *args);
    cmd->footer(
        "Exit status: 0 done, 1 the mesh is not manifold or not conformal (refused), 2 bad\n"
        "arguments, unreadable file or cannot write, 4 internal error (a validation failed).");
    cmd->callback([args] { run_sim(*args); });
}

}  // namespace
}  // namespace cautery::app

int main(int argc, char** argv) {
    using namespace cautery::app;
    CLI::App app{
        "cautery: removes tetrahedra from a tetrahedral mesh while keeping it a manifold\n"
        "(Forest, Delingette, Ayache: \"Removing Tetrahedra from a Manifold Mesh\").",
        "cautery"};
    app.set_version_flag("--version", std::string("cautery ") + CAUTERY_VERSION);
    app.require_subcommand(1);
    app.fallthrough(false);
    app.footer(
        "Run `cautery COMMAND --help` for the options of a command.\n"
        "Exit status: 0 ok; 1 mesh not manifold or not conformal; 2 unreadable file or bad\n"
        "arguments; 3 (remove) some target unresolved; 4 internal error.\n"
        "Licence: AGPL-3.0-or-later (core/ alone: MIT).");

    register_check_command(app);
    register_gen_command(app);
    register_remove_command(app);
    register_info_command(app);
    register_sim_command(app);

    // Under --json every failure answers on stdout too, usage errors included.
    std::string command = "cautery";
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--json") set_json_errors(true);
        if (command == "cautery" && !arg.empty() && arg[0] != '-') command = arg;
    }
    auto answer = [&](const std::string& message, int code) {
        if (json_errors()) std::cout << error_json(command, message, code).dump(2) << '\n';
        return code;
    };
    try {
        app.parse(argc, argv);
    } catch (const ExitRequest& e) {
        return e.code;  // a subcommand ended with exit_with(); it printed why
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);  // prints help, the version, or the usage error
        if (code == 0) return kExitOk;
        return answer(e.what(), kExitBadInput);
    } catch (const std::bad_alloc&) {
        std::cerr << "cautery: out of memory\n";
        return answer("out of memory", kExitBadInput);
    } catch (const std::exception& e) {
        std::cerr << "cautery: internal error: " << e.what() << '\n';
        return answer(std::string("internal error: ") + e.what(), kExitInternal);
    }
    return kExitOk;
}
