// `cautery info MESH [--json]`: what is in a mesh file (counts, surface, components, bounding
// box, format, skipped elements). Works on any readable mesh, valid or not.
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/mesh_files.h"
#include "app/mesh_stats.h"

namespace cautery::app {

namespace {

struct InfoOptions {
    std::string mesh;
    bool json = false;
};

void run_info(const InfoOptions& o) {
    const ReadResult read = load_mesh(o.mesh, "info");
    const MeshStats s = compute_stats(read.mesh);
    if (o.json) {
        nlohmann::json j = {
            {"file", o.mesh},
            {"format", read.format},
            {"skipped_elements", read.skipped_elements},
            {"vertices", s.points},
            {"used_vertices", s.used_vertices},
            {"tets", s.tets},
            {"alive_tets", s.alive_tets},
            {"removed_tets", s.removed_tets},
            {"bad_tets", s.bad_tets},
            {"surface_faces", s.surface_faces},
            {"surface_vertices", s.surface_vertices},
            {"overfull_faces", s.overfull_faces},
            {"components", s.components},
        };
        if (s.has_points)
            j["bounding_box"] = {{"min", {s.lo.x, s.lo.y, s.lo.z}},
                                 {"max", {s.hi.x, s.hi.y, s.hi.z}}};
        else
            j["bounding_box"] = nullptr;
        std::cout << j.dump(2) << '\n';
        return;
    }
    std::cout << "file:             " << o.mesh << '\n'
              << "format:           " << read.format << '\n'
              << "vertices:         " << s.points;
    if (s.used_vertices != s.points) std::cout << " (" << s.used_vertices << " used by alive tets)";
    std::cout << '\n' << "tets:             " << s.alive_tets;
    if (s.removed_tets)
        std::cout << " alive, " << s.removed_tets << " removed (" << s.tets << " in the file)";
    std::cout << '\n';
    if (s.bad_tets)
        std::cout << "bad tets:         " << s.bad_tets
                  << " (vertex index out of range, ignored)\n";
    std::cout << "skipped elements: " << read.skipped_elements << " (not tetrahedra)\n"
              << "surface:          " << s.surface_faces << " faces, " << s.surface_vertices
              << " vertices\n";
    if (s.overfull_faces)
        std::cout << "overfull faces:   " << s.overfull_faces << " (in more than two tets)\n";
    std::cout << "components:       " << s.components << " (tets connected through faces)\n";
    if (s.has_points)
        std::cout << "bounding box:     [" << s.lo.x << ", " << s.hi.x << "] x [" << s.lo.y << ", "
                  << s.hi.y << "] x [" << s.lo.z << ", " << s.hi.z << "]\n";
    else
        std::cout << "bounding box:     none (no alive tets)\n";
}

}  // namespace

void register_info_command(CLI::App& app) {
    auto o = std::make_shared<InfoOptions>();
    CLI::App* sub = app.add_subcommand(
        "info", "Counts, surface size, connected components and bounding box of a mesh.");
    sub->add_option("MESH", o->mesh, "mesh file (.msh, .vtk, .vtu, .node/.ele, .mesh)")->required();
    sub->add_flag("--json", o->json, "print the numbers as JSON on stdout");
    sub->footer("Exit status: 0 done, 2 unreadable.");
    sub->callback([o] { run_info(*o); });
}

}  // namespace cautery::app
