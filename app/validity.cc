// Reading and admitting with progress and timings; the admission report as JSON.
#include "app/validity.h"

#include "app/mesh_files.h"
#include "core/text.h"

namespace cautery::app {

MeshCheck::MeshCheck(const std::string& command, const std::string& path)
    : command_(command),
      path_(path),
      progress_("cautery " + command + ": " + path, 5),
      since_(std::chrono::steady_clock::now()) {}

void MeshCheck::begin(const std::string& name) {
    end();
    seconds_.emplace_back(name, 0.0);
    since_ = std::chrono::steady_clock::now();
    open_ = true;
    progress_.phase(name == "read" ? "reading" : "checking " + name);
}

void MeshCheck::end() {
    if (!open_) return;
    seconds_.back().second =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - since_).count();
    open_ = false;
}

ReadResult MeshCheck::read() {
    begin("read");
    ReadResult r = load_mesh(path_, command_);
    end();
    return r;
}

AdmissionReport MeshCheck::admit(const MeshData& data, bool allow_inverted, bool pair_search) {
    AdmissionOptions options;
    options.allow_inverted = allow_inverted;
    options.pair_search = pair_search;
    options.on_check = [this](std::string_view check) { begin(std::string(check)); };
    AdmissionReport report = cautery::admit(data, options);
    end();
    progress_.finish();
    return report;
}

nlohmann::json MeshCheck::seconds() const {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [name, s] : seconds_) j[name] = s;
    return j;
}

std::string read_notes(const ReadResult& read) {
    std::vector<std::string> notes;
    if (read.skipped_elements)
        notes.push_back(cat(plural(read.skipped_elements, "other element"), " skipped"));
    if (read.higher_order_tets)
        notes.push_back(cat(plural(read.higher_order_tets, "higher-order tet"),
                            " read by their 4 corners (straight-sided; the other nodes unused)"));
    if (notes.empty()) return "";
    return " (" + join(notes, "; ", [](const std::string& s) { return s; }) + ")";
}

nlohmann::json to_json(const AdmissionReport& report) {
    using nlohmann::json;
    json conformal_problems = json::array();
    for (const auto& p : report.conformal.problems)
        conformal_problems.push_back({{"tets", p.tets}, {"why", p.why}});
    json vertices = json::array();
    for (const auto& p : report.manifold.vertices)
        vertices.push_back({{"vertex", p.vertex}, {"why", p.why}});
    json edges = json::array();
    for (const auto& p : report.manifold.edges)
        edges.push_back({{"a", p.a}, {"b", p.b}, {"why", p.why}});
    return {
        {"valid", report.valid()},
        {"verdict", report.verdict()},
        {"alive_tets", report.alive_tets},
        {"conformal",
         {{"ok", report.conformal_ok()},
          {"problems", conformal_problems},
          {"intersecting_pairs", report.intersecting_pairs},
          {"candidate_pairs", report.intersection_candidates},
          {"intersections",
           {{"proved_absent", report.embedding.proved},
            {"pairs_searched", report.pairs_searched},
            {"boundary_triangles", report.embedding.boundary_triangles},
            {"boundary_pieces", report.embedding.components},
            {"not_proved_because", report.embedding.why_not}}}}},
        {"inverted",
         {{"ok", report.orientation_ok()},
          {"allowed", report.inverted_allowed},
          {"count", report.inverted.size()},
          {"tets", report.inverted}}},
        {"manifold",
         {{"ok", report.manifold_ok()},
          {"checked", report.manifold_checked},
          {"bad_vertices", report.bad_vertices()},
          {"bad_edges", report.bad_edges()},
          {"vertices", vertices},
          {"edges", edges}}},
    };
}

nlohmann::json read_json(const std::string& path, const ReadResult& read) {
    return {{"file", path},
            {"format", read.format},
            {"vertices", read.mesh.points.size()},
            {"tets", read.mesh.tets.size()},
            {"skipped_elements", read.skipped_elements},
            {"higher_order_tets", read.higher_order_tets}};
}

}  // namespace cautery::app
