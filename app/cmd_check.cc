// `cautery check MESH [--json]`: reads a mesh and judges it with the independent validators
// through the one admission check (geom/admission.h: at least one tet; conformal: combinatorial +
// exact geometric; manifold: vertex links and edge fans).
#include <iostream>
#include <memory>
#include <string>

#include "app/cli_numbers.h"
#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/mesh_files.h"
#include "app/validity.h"
#include "core/text.h"

namespace cautery::app {

namespace {

struct CheckOptions {
    std::string mesh;
    bool json = false;
    bool allow_inverted = false;
    std::size_t max_lines = 20;
};

void run_check(const CheckOptions& o) {
    MeshCheck check("check", o.mesh);
    const ReadResult read = check.read();
    const MeshData& data = read.mesh;
    const AdmissionReport report = check.admit(data, o.allow_inverted);

    if (o.json) {
        nlohmann::json j = to_json(report);
        j.update(read_json(o.mesh, read));
        j["seconds"] = check.seconds();
        std::cout << j.dump(2) << '\n';
    } else {
        std::cout << o.mesh << ": " << read.format << ", " << data.points.size() << " vertices, "
                  << plural(data.tets.size(), "tet") << read_notes(read) << '\n';
        std::cout << "conformal: " << (report.conformal_ok() ? "yes" : "NO") << " ("
                  << plural(report.conformal.problems.size(), "problem") << "; "
                  << report.intersecting_pairs << " intersecting of "
                  << plural(report.intersection_candidates, "pair") << " with touching boxes)\n";
        std::cout << "orientation: ";
        if (report.inverted.empty())
            std::cout << "every tet positive\n";
        else
            std::cout << report.inverted_text()
                      << (report.inverted_allowed ? " (allowed)\n"
                                                  : " (--allow-inverted accepts them)\n");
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
    sub->add_flag("--allow-inverted", o->allow_inverted,
                  "accept tets with a negative orientation (still listed)");
    sub->add_option("--max-lines", o->max_lines, "problems printed before the count of the rest")
        ->check(whole_number())
        ->capture_default_str();
    sub->footer(
        "Valid: at least one tet; conformal (no repeated vertex or index out of range, no\n"
        "duplicate tets, no face in three tets, no flat tet, every inner face between its two "
        "tets,\n"
        "no two tets meeting outside their shared face, edge or vertex: exact predicates); every\n"
        "tet positively oriented (det[b-a, c-a, d-a] > 0, as VTK, Gmsh and MEDIT order corners);\n"
        "manifold (vertex links spheres or disks, edge fans connected). Higher-order tets are "
        "read\n"
        "by their 4 corners, and said so.\n"
        "Exit status: 0 valid, 1 not valid (no tets, not manifold, not conformal, inverted tets),\n"
        "2 unreadable. Vertex and tet numbers are 0-based indices in file order.");
    sub->callback([o] { run_check(*o); });
}

}  // namespace cautery::app
