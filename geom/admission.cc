// admit(): the validators in turn, and the verdict in words.
#include "geom/admission.h"

#include <algorithm>
#include <map>

#include "core/text.h"
#include "geom/conformal_geometry.h"

namespace cautery {

namespace {

bool indices_in_range(const MeshData& data) {
    const std::size_t n = data.points.size();
    return std::all_of(data.tets.begin(), data.tets.end(), [n](const auto& tet) {
        return std::all_of(tet.begin(), tet.end(), [n](std::uint32_t v) { return v < n; });
    });
}

std::size_t count_alive(const MeshData& data) {
    std::size_t n = 0;
    for (std::size_t t = 0; t < data.tets.size(); ++t) n += is_alive(data, t) ? 1 : 0;
    return n;
}

std::string tets_text(const std::vector<std::uint32_t>& tets) {
    if (tets.empty()) return "mesh";
    return cat(tets.size() == 1 ? "tet " : "tets ",
               join(tets, ", ", [](std::uint32_t t) { return t; }));
}

}  // namespace

std::string AdmissionReport::verdict() const {
    if (valid()) return "valid";
    if (empty()) return "no tetrahedra";
    if (!conformal_ok() && !manifold_ok()) return "not manifold and not conformal";
    return conformal_ok() ? "not manifold" : "not conformal";
}

std::vector<std::uint32_t> AdmissionReport::bad_vertices() const {
    std::vector<std::uint32_t> out;
    for (const auto& p : manifold.vertices) out.push_back(p.vertex);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

std::vector<std::pair<std::uint32_t, std::uint32_t>> AdmissionReport::bad_edges() const {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
    for (const auto& p : manifold.edges) out.emplace_back(std::min(p.a, p.b), std::max(p.a, p.b));
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

std::vector<std::string> AdmissionReport::problem_lines() const {
    std::vector<std::string> lines;
    if (empty()) lines.push_back("mesh: no alive tetrahedron (nothing to carve)");
    // One line per vertex or edge, with all its reasons: a pinched vertex fails several tests.
    std::map<std::uint32_t, std::string> by_vertex;
    for (const auto& p : manifold.vertices) {
        std::string& why = by_vertex[p.vertex];
        why += (why.empty() ? "" : "; ") + p.why;
    }
    for (const auto& [v, why] : by_vertex) lines.push_back(cat("vertex ", v, ": ", why));
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::string> by_edge;
    for (const auto& p : manifold.edges) {
        std::string& why = by_edge[{std::min(p.a, p.b), std::max(p.a, p.b)}];
        why += (why.empty() ? "" : "; ") + p.why;
    }
    for (const auto& [e, why] : by_edge)
        lines.push_back(cat("edge (", e.first, ", ", e.second, "): ", why));
    if (!manifold_checked)
        lines.push_back("manifold check skipped: a tet has a vertex index out of range");
    for (const auto& p : conformal.problems) lines.push_back(tets_text(p.tets) + ": " + p.why);
    return lines;
}

std::string AdmissionReport::problems_text(std::size_t max_lines, const std::string& indent,
                                           const std::string& more_hint) const {
    const std::vector<std::string> lines = problem_lines();
    std::string out;
    for (std::size_t i = 0; i < lines.size() && i < max_lines; ++i) out += indent + lines[i] + "\n";
    if (lines.size() > max_lines) {
        out += cat(indent, "... and ", lines.size() - max_lines, " more");
        out += more_hint.empty() ? "\n" : " " + more_hint + "\n";
    }
    return out;
}

AdmissionReport admit(const MeshData& data) {
    AdmissionReport report;
    report.alive_tets = count_alive(data);
    report.conformal = check_conformal(data);
    report.manifold_checked = indices_in_range(data);
    if (report.manifold_checked) report.manifold = check_manifold(data);
    return report;
}

}  // namespace cautery
