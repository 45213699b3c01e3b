// admit(): the validators in turn, and the verdict in words.
#include "geom/admission.h"

#include <algorithm>
#include <map>
#include <vector>

#include "core/text.h"
#include "geom/conformal_geometry.h"
#include "geom/intersections.h"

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

}  // namespace

std::string AdmissionReport::verdict() const {
    if (valid()) return "valid";
    if (empty()) return "no tetrahedra";
    std::vector<std::string> failed;
    if (!manifold_ok()) failed.push_back("not manifold");
    if (!conformal_ok()) failed.push_back("not conformal");
    if (!orientation_ok()) failed.push_back(plural(inverted.size(), "inverted tet"));
    return join(failed, " and ", [](const std::string& s) { return s; });
}

std::string AdmissionReport::inverted_text(std::size_t max_ids) const {
    std::vector<std::uint32_t> first(
        inverted.begin(),
        inverted.begin() + static_cast<std::ptrdiff_t>(std::min(max_ids, inverted.size())));
    return cat(plural(inverted.size(), "inverted tet"),
               " (negative orientation): ", join(first, ", ", [](std::uint32_t t) { return t; }),
               inverted.size() > first.size() ? ", ..." : "");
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
    for (const auto& p : conformal.problems) lines.push_back(p.line());
    if (!orientation_ok()) lines.push_back(inverted_text());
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

AdmissionReport admit(const MeshData& data, const AdmissionOptions& options) {
    auto starting = [&](std::string_view check) {
        if (options.on_check) options.on_check(check);
    };
    AdmissionReport report;
    report.alive_tets = count_alive(data);
    report.inverted_allowed = options.allow_inverted;
    starting("conformal");
    std::vector<TetFace> faces = grouped_faces(data);  // matched once, for three checks
    report.conformal = check_conformal_combinatorial(data, faces);
    starting("geometry");
    GeometryReport geometry = check_geometry(data, faces);
    for (auto& p : geometry.problems) report.conformal.problems.push_back(std::move(p));
    report.inverted = std::move(geometry.inverted);
    report.manifold_checked = indices_in_range(data);
    starting("manifold");
    if (report.manifold_checked) report.manifold = check_manifold(data);
    starting("intersections");
    // The proof's precondition is everything else checked and passed (geom/embedding.h).
    const bool provable =
        !report.empty() && report.conformal.ok() && report.inverted.empty() && report.manifold_ok();
    if (provable) report.embedding = prove_embedding(data, faces);
    faces = {};
    if (!report.embedding.proved || options.pair_search) {
        const IntersectionReport overlaps = find_intersections(data);
        report.pairs_searched = true;
        report.intersecting_pairs = overlaps.found;
        report.intersection_candidates = overlaps.candidates;
        overlaps.append_to(report.conformal);
    }
    return report;
}

}  // namespace cautery
