// `cautery check MESH [--json]`: reads a mesh and judges it with the independent validators
// through the one admission check (geom/admission.h: at least one tet; conformal: combinatorial +
// exact geometric; manifold: vertex links and edge fans).
#include <iostream>
#include <memory>
#include <string>

#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/mesh_files.h"
#include "app/validity.h"

namespace cautery::app {

namespace {

struct CheckOptions {
    std::string mesh;
    bool json = false;
    std::size_t max_lines = 20;
};

void run_check(const CheckOptions& o) {
    const ReadResult read = load_mesh(o.mesh, "check");
    const MeshData& data = read.mesh;
    const AdmissionReport report = admit(data);

    if (o.json) {
        nlohmann::json j = to_json(report);
        j["file"] = o.mesh;
        j["format"] = read.format;
        j["vertices"] = data.points.size();
        j["tets"] = data.tets.size();
        j["skipped_elements"] = read.skipped_elements;
        std::cout << j.dump(2) << '\n';
    } else {
        std::cout << o.mesh << ": " << read.format << ", " << data.points.size() << " vertices, "
                  << data.tets.size() << (data.tets.size() == 1 ? " tet" : " tets");
        if (read.skipped_elements)
            std::cout << " (" << read.skipped_elements << " other elements skipped)";
        std::cout << '\n';
        std::cout << "conformal: " << (report.conformal_ok() ? "yes" : "NO") << " ("
                  << report.conformal.problems.size() << " problems)\n";
        std::cout << "manifold: ";
        if (!report.manifold_checked)
            std::cout << "NOT CHECKED (vertex index out of range)\n";
        else
            std::cout << (report.manifold_ok() ? "yes" : "NO") << " ("
                      << report.bad_vertices().size() << " bad vertices, "
                      << report.bad_edges().size() << " bad edges)\n";
        std::cout << report.problems_text(o.max_lines, "  ", "(--json lists them all)");
        std::cout << "verdict: " << report.verdict() << '\n';
    }
    if (!report.valid()) exit_with(kExitInvalid);
}

}  // namespace

void register_check_command(CLI::App& app) {
    auto o = std::make_shared<CheckOptions>();
    CLI::App* sub = app.add_subcommand(
        "check",
        "Is the mesh conformal and manifold? Prints the offending vertices, edges and tets.");
    sub->add_option("MESH", o->mesh, "mesh file (.msh, .vtk, .vtu, .node/.ele, .mesh)")->required();
    sub->add_flag("--json", o->json, "print the full report as JSON on stdout");
    sub->add_option("--max-lines", o->max_lines, "problems printed before the count of the rest")
        ->capture_default_str();
    sub->footer(
        "Exit status: 0 valid, 1 not manifold or not conformal, 2 unreadable.\n"
        "Vertex and tet numbers are 0-based indices in file order.");
    sub->callback([o] { run_check(*o); });
}

}  // namespace cautery::app
