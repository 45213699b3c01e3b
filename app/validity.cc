// The combined validity report: runs the independent validators and formats what they found.
#include "app/validity.h"

#include <algorithm>
#include <map>
#include <ostream>

#include "app/text.h"
#include "geom/conformal_geometry.h"

namespace cautery::app {

namespace {

bool indices_in_range(const MeshData& data) {
    const std::size_t n = data.points.size();
    return std::all_of(data.tets.begin(), data.tets.end(), [n](const auto& tet) {
        return std::all_of(tet.begin(), tet.end(), [n](std::uint32_t v) { return v < n; });
    });
}

std::string tets_text(const std::vector<std::uint32_t>& tets) {
    if (tets.empty()) return "mesh";
    return cat(tets.size() == 1 ? "tet " : "tets ",
               join(tets, ", ", [](std::uint32_t t) { return t; }));
}

}  // namespace

std::string ValidityReport::verdict() const {
    if (valid()) return "valid";
    if (!conformal_ok() && !manifold_ok()) return "not manifold and not conformal";
    return conformal_ok() ? "not manifold" : "not conformal";
}

std::vector<std::uint32_t> ValidityReport::bad_vertices() const {
    std::vector<std::uint32_t> out;
    for (const auto& p : manifold.vertices) out.push_back(p.vertex);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> ValidityReport::bad_edges() const {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
    for (const auto& p : manifold.edges) out.emplace_back(std::min(p.a, p.b), std::max(p.a, p.b));
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

ValidityReport check_validity(const MeshData& data) {
    ValidityReport report;
    report.conformal = check_conformal(data);
    report.manifold_checked = indices_in_range(data);
    if (report.manifold_checked) report.manifold = check_manifold(data);
    return report;
}

void print_problems(std::ostream& out, const ValidityReport& report, std::size_t max_lines,
                    const std::string& indent) {
    std::size_t printed = 0, total = 0;
    auto line = [&](const std::string& text) {
        ++total;
        if (printed < max_lines) {
            out << indent << text << '\n';
            ++printed;
        }
    };
    // One line per vertex or edge, with all its reasons: a pinched vertex fails several tests.
    std::map<std::uint32_t, std::string> by_vertex;
    for (const auto& p : report.manifold.vertices) {
        std::string& why = by_vertex[p.vertex];
        why += (why.empty() ? "" : "; ") + p.why;
    }
    for (const auto& [v, why] : by_vertex) line(cat("vertex ", v, ": ", why));
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::string> by_edge;
    for (const auto& p : report.manifold.edges) {
        std::string& why = by_edge[{std::min(p.a, p.b), std::max(p.a, p.b)}];
        why += (why.empty() ? "" : "; ") + p.why;
    }
    for (const auto& [e, why] : by_edge) line(cat("edge (", e.first, ", ", e.second, "): ", why));
    if (!report.manifold_checked)
        line("manifold check skipped: a tet has a vertex index out of range");
    for (const auto& p : report.conformal.problems) line(cat(tets_text(p.tets), ": ", p.why));
    if (total > printed)
        out << indent << "... and " << total - printed << " more (--json lists them all)\n";
}

nlohmann::json to_json(const ValidityReport& report) {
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
        {"conformal", {{"ok", report.conformal_ok()}, {"problems", conformal_problems}}},
        {"manifold",
         {{"ok", report.manifold_ok()},
          {"checked", report.manifold_checked},
          {"bad_vertices", report.bad_vertices()},
          {"bad_edges", report.bad_edges()},
          {"vertices", vertices},
          {"edges", edges}}},
    };
}

}  // namespace cautery::app
