// The combinatorial half of conformality, brute force from the raw arrays (std::map and
// std::vector only; nothing from the fast path).
//
// Checked over the alive tets (removed_at empty, or removed_at[t] < 0; tets beyond the end of a
// too-short removed_at count as alive and the length mismatch is reported):
//  * every vertex index is < points.size(),
//  * no tet repeats a vertex,
//  * no two tets have the same vertex set (in any order),
//  * no triangular face lies in more than two tets.
// Tets failing either of the first two checks are left out of the last two.
#include "core/conformal_validator.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/text.h"

namespace cautery {
namespace {

template <std::size_t N>
std::string list_text(const std::array<std::uint32_t, N>& a) {
    std::string s = "(";
    for (std::size_t i = 0; i < N; ++i) s += cat(i ? "," : "", a[i]);
    s += ")";
    return s;
}

}  // namespace

std::string ConformalReport::summary() const {
    std::string s;
    for (const auto& p : problems) {
        if (p.tets.empty()) {
            s += "mesh: ";
        } else {
            s += p.tets.size() == 1 ? "tet " : "tets ";
            for (std::size_t i = 0; i < p.tets.size(); ++i) s += cat(i ? ", " : "", p.tets[i]);
            s += ": ";
        }
        s += cat(p.why, "\n");
    }
    return s;
}

ConformalReport check_conformal_combinatorial(const MeshData& data) {
    ConformalReport report;
    if (!data.removed_at.empty() && data.removed_at.size() != data.tets.size())
        report.problems.push_back({{},
                                   cat("removed_at has ", data.removed_at.size(), " entries for ",
                                       data.tets.size(), " tets")});

    std::map<std::array<std::uint32_t, 4>, std::vector<std::uint32_t>> by_vertex_set;
    std::map<std::array<std::uint32_t, 3>, std::vector<std::uint32_t>> by_face;
    for (std::size_t t = 0; t < data.tets.size(); ++t) {
        if (!is_alive(data, t)) continue;
        const auto id = static_cast<std::uint32_t>(t);
        const auto& tet = data.tets[t];
        bool well_formed = true;
        for (auto v : tet)
            if (v >= data.points.size()) {
                report.problems.push_back(
                    {{id},
                     cat("vertex index ", v, " out of range (", data.points.size(), " points)")});
                well_formed = false;
            }
        auto sorted = tet;
        std::sort(sorted.begin(), sorted.end());
        for (std::size_t i = 1; i < 4; ++i)
            if (sorted[i] == sorted[i - 1] && (i == 1 || sorted[i - 1] != sorted[i - 2])) {
                report.problems.push_back({{id}, cat("repeated vertex ", sorted[i])});
                well_formed = false;
            }
        if (!well_formed) continue;
        by_vertex_set[sorted].push_back(id);
        for (std::size_t skip = 0; skip < 4; ++skip) {
            std::array<std::uint32_t, 3> face{};
            std::size_t k = 0;
            for (std::size_t i = 0; i < 4; ++i)
                if (i != skip) face[k++] = sorted[i];
            by_face[face].push_back(id);
        }
    }
    for (const auto& [vs, tets] : by_vertex_set)
        if (tets.size() > 1)
            report.problems.push_back({tets, cat("duplicate tets: ", tets.size(),
                                                 " tets with vertices ", list_text(vs))});
    for (const auto& [face, tets] : by_face)
        if (tets.size() > 2)
            report.problems.push_back(
                {tets, cat("face ", list_text(face), " in ", tets.size(), " tets")});
    return report;
}

}  // namespace cautery
