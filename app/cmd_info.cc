// `cautery info MESH [--json]`: what is in a mesh file (counts, surface, components, regions,
// bounding box, format, skipped and higher-order elements). Works on any readable mesh, valid or
// not.
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/mesh_files.h"
#include "app/mesh_stats.h"
#include "app/validity.h"
#include "core/text.h"

namespace cautery::app {

namespace {

nlohmann::json info_json(const std::string& path, const ReadResult& read, const MeshStats& s) {
    nlohmann::json j = read_json(path, read);
    j["vertices"] = s.points;
    j["used_vertices"] = s.used_vertices;
    j["alive_tets"] = s.alive_tets;
    j["removed_tets"] = s.removed_tets;
    j["bad_tets"] = s.bad_tets;
    j["surface_faces"] = s.surface_faces;
    j["surface_vertices"] = s.surface_vertices;
    j["overfull_faces"] = s.overfull_faces;
    j["components"] = s.components;
    nlohmann::json regions = nlohmann::json::array();
    for (const auto& [label, count] : s.regions)
        regions.push_back({{"label", label}, {"tets", count.tets}, {"alive_tets", count.alive}});
    j["regions"] = regions;
    if (s.has_points)
        j["bounding_box"] = {{"min", {s.lo.x, s.lo.y, s.lo.z}}, {"max", {s.hi.x, s.hi.y, s.hi.z}}};
    else
        j["bounding_box"] = nullptr;
    return j;
}

//! The text form: one "name: value" row each, the values aligned.
std::vector<std::pair<std::string, std::string>> info_rows(const std::string& path,
                                                           const ReadResult& read,
                                                           const MeshStats& s) {
    std::vector<std::pair<std::string, std::string>> rows = {{"file", path},
                                                             {"format", read.format}};
    rows.emplace_back(
        "vertices",
        cat(s.points,
            s.used_vertices != s.points ? cat(" (", s.used_vertices, " used by alive tets)") : ""));
    rows.emplace_back(
        "tets", cat(s.alive_tets, s.removed_tets ? cat(" alive, ", s.removed_tets, " removed (",
                                                       s.tets, " in the file)")
                                                 : ""));
    if (read.higher_order_tets)
        rows.emplace_back("higher order", cat(read.higher_order_tets,
                                              " tets read by their 4 corners (straight-sided)"));
    if (s.bad_tets)
        rows.emplace_back("bad tets",
                          cat(s.bad_tets, " (vertex index out of range or repeated, ignored)"));
    rows.emplace_back("skipped elements", cat(read.skipped_elements, " (not tetrahedra)"));
    rows.emplace_back("surface", cat(s.surface_faces, " faces, ", s.surface_vertices, " vertices"));
    if (s.overfull_faces)
        rows.emplace_back("overfull faces", cat(s.overfull_faces, " (in more than two tets)"));
    rows.emplace_back("components", cat(s.components, " (tets connected through faces)"));
    if (s.regions.empty()) rows.emplace_back("regions", "none (no region labels)");
    for (const auto& [label, count] : s.regions)
        rows.emplace_back(label == 0 ? std::string("region 0 (none)") : cat("region ", label),
                          cat(plural(count.alive, "tet"),
                              count.alive != count.tets ? cat(" alive of ", count.tets) : ""));
    if (s.has_points)
        rows.emplace_back("bounding box", cat("[", s.lo.x, ", ", s.hi.x, "] x [", s.lo.y, ", ",
                                              s.hi.y, "] x [", s.lo.z, ", ", s.hi.z, "]"));
    else
        rows.emplace_back("bounding box", "none (no alive tets)");
    return rows;
}

}  // namespace

void run_info(const InfoOptions& o) {
    const ReadResult read = load_mesh(o.mesh, "info");
    const MeshStats s = compute_stats(read.mesh);
    if (o.json) {
        std::cout << info_json(o.mesh, read, s).dump(2) << '\n';
        return;
    }
    const auto rows = info_rows(o.mesh, read, s);
    std::size_t width = 0;
    for (const auto& [name, value] : rows) width = std::max(width, name.size());
    for (const auto& [name, value] : rows)
        std::cout << name << ":" << std::string(width + 2 - name.size(), ' ') << value << '\n';
}

}  // namespace cautery::app
