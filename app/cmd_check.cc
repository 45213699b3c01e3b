// `cautery check MESH [--json]`: reads a mesh and judges it with the independent validators
// through the one admission check (geom/admission.h: at least one tet; conformal: combinatorial +
// exact geometric; manifold: vertex links and edge fans).
#include <iostream>
#include <string>

#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/mesh_files.h"
#include "app/validity.h"
#include "core/text.h"

namespace cautery::app {

void run_check(const CheckOptions& o) {
    MeshCheck check("check", o.mesh);
    const ReadResult read = check.read();
    const MeshData& data = read.mesh;
    const AdmissionReport report = check.admit(data, o.allow_inverted, o.pair_search);

    if (o.json) {
        nlohmann::json j = to_json(report);
        j.update(read_json(o.mesh, read));
        j["seconds"] = check.seconds();
        std::cout << j.dump(2) << '\n';
    } else {
        std::cout << o.mesh << ": " << read.format << ", " << data.points.size() << " vertices, "
                  << plural(data.tets.size(), "tet") << read_notes(read) << '\n';
        std::cout << "conformal: " << (report.conformal_ok() ? "yes" : "NO") << " ("
                  << plural(report.conformal.problems.size(), "problem") << "; ";
        if (report.pairs_searched)
            std::cout << report.intersecting_pairs << " intersecting of "
                      << plural(report.intersection_candidates, "pair") << " with touching boxes";
        if (report.pairs_searched && report.embedding.proved) std::cout << "; ";
        if (report.embedding.proved)
            std::cout << "no two tets overlap, proved from the boundary surface ("
                      << plural(report.embedding.boundary_triangles, "triangle") << ", "
                      << plural(report.embedding.components, "piece") << ")";
        std::cout << ")\n";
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

}  // namespace cautery::app
