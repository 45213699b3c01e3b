// `cautery gen SHAPE [--tets N] [--seed S] -o FILE`: a deterministic TetGen mesh (gen/) written
// in the format of FILE's extension. The same shape, size and seed give the same file.
#include <chrono>
#include <iostream>
#include <stdexcept>
#include <string>

#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/mesh_files.h"
#include "gen/generators.h"

namespace cautery::app {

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

}  // namespace cautery::app
