// `cautery gen SHAPE [--tets N] [--seed S] -o FILE`: a deterministic TetGen mesh (gen/) written
// in the format of FILE's extension. The same shape, size and seed give the same file.
#include <chrono>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

#include "app/cli_numbers.h"
#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/mesh_files.h"
#include "gen/generators.h"

namespace cautery::app {

namespace {

struct GenOptions {
    std::string shape;
    std::size_t tets = 0;
    std::uint64_t seed = 1;
    std::string output;
};

void run_gen(const GenOptions& o) {
    if (!writable_extension(o.output))
        fail("gen", kExitBadInput,
             o.output + ": unknown output format (use .vtk, .vtu, .msh, .mesh or .node/.ele)");
    if (o.tets > gen::kMaxTargetTets)
        fail("gen", kExitBadInput,
             "--tets " + std::to_string(o.tets) + " is above the limit of " +
                 std::to_string(gen::kMaxTargetTets));
    check_outputs("gen", {{"-o", mesh_files(o.output)}}, {}, false);
    std::cout << "generating " << o.shape << " (target "
              << (o.tets ? std::to_string(o.tets)
                         : std::to_string(gen::default_target(o.shape)) + ", the default")
              << " tets, seed " << o.seed << ")\n"
              << std::flush;
    const auto start = std::chrono::steady_clock::now();
    MeshData mesh;
    try {
        mesh = gen::generate(o.shape, o.tets, o.seed);
    } catch (const std::invalid_argument& e) {
        fail("gen", kExitBadInput, e.what());
    } catch (const std::exception& e) {
        fail("gen", kExitInternal, "generating " + o.shape + " failed: " + e.what());
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    save_mesh(o.output, mesh, "gen");
    std::cout << "wrote " << o.output << ": " << mesh.points.size() << " vertices, "
              << mesh.tets.size() << " tets (shape " << o.shape << ", seed " << o.seed << ", "
              << seconds << " s)\n";
}

}  // namespace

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

}  // namespace cautery::app
