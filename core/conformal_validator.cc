// The combinatorial half of conformality, brute force from the raw arrays (plain vectors; nothing
// from the fast path).
//
// Checked over the alive tets (removed_at empty, or removed_at[t] < 0; tets beyond the end of a
// too-short removed_at count as alive and the length mismatch is reported):
//  * every vertex index is < points.size(),
//  * no tet repeats a vertex,
//  * no two tets have the same vertex set (in any order),
//  * no triangular face lies in more than two tets.
// Tets failing either of the first two checks are left out of the last two.
//
// Faces are matched by a counting sort on their smallest vertex (buckets of about twenty faces
// in a tet mesh) and a sort inside each bucket: linear in the mesh, and cache-friendly, where a
// map of faces was neither.
#include "core/conformal_validator.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/text.h"

namespace cautery {
namespace {

template <std::size_t N>
std::string list_text(const std::array<std::uint32_t, N>& a) {
    return cat("(", join(a, ",", [](std::uint32_t v) { return v; }), ")");
}

//! The tet's vertices ascending, and whether sorting them took an odd permutation.
std::array<std::uint32_t, 4> sorted_corners(const std::array<std::uint32_t, 4>& tet, bool& odd) {
    std::array<std::uint32_t, 4> s = tet;
    odd = false;
    for (std::size_t i = 1; i < 4; ++i)  // insertion sort: each swap flips the parity
        for (std::size_t j = i; j > 0 && s[j - 1] > s[j]; --j) {
            std::swap(s[j - 1], s[j]);
            odd = !odd;
        }
    return s;
}

}  // namespace

bool is_well_formed(const MeshData& data, std::size_t t) {
    if (!is_alive(data, t)) return false;
    const auto& tet = data.tets[t];
    for (std::size_t i = 0; i < 4; ++i) {
        if (tet[i] >= data.points.size()) return false;
        for (std::size_t j = i + 1; j < 4; ++j)
            if (tet[i] == tet[j]) return false;
    }
    return true;
}

std::vector<TetFace> grouped_faces(const MeshData& data) {
    // Bucket k holds the faces whose smallest vertex is k: counted, then placed.
    std::vector<std::size_t> start(data.points.size() + 1, 0);
    std::vector<char> keep(data.tets.size(), 0);
    for (std::size_t t = 0; t < data.tets.size(); ++t) {
        if (!is_well_formed(data, t)) continue;
        keep[t] = 1;
        bool odd = false;
        const auto s = sorted_corners(data.tets[t], odd);
        start[s[0] + 1] += 3;  // the three faces that keep s[0]
        start[s[1] + 1] += 1;  // the face without s[0]
    }
    for (std::size_t k = 1; k < start.size(); ++k) start[k] += start[k - 1];
    std::vector<TetFace> faces(start.back());
    std::vector<std::size_t> next(start.begin(), start.end() - 1);
    for (std::size_t t = 0; t < data.tets.size(); ++t) {
        if (!keep[t]) continue;
        bool odd = false;
        const auto s = sorted_corners(data.tets[t], odd);
        for (std::size_t skip = 0; skip < 4; ++skip) {
            TetFace f{};
            std::size_t k = 0;
            for (std::size_t i = 0; i < 4; ++i)
                if (i != skip) f.v[k++] = s[i];
            f.tet = static_cast<std::uint32_t>(t);
            f.opposite = s[skip];
            // (face, opposite) is the sorted order with s[skip] moved to the end: 3 - skip swaps.
            f.odd = odd != ((3 - skip) % 2 == 1);
            faces[next[f.v[0]]++] = f;
        }
    }
    for (std::size_t k = 0; k + 1 < start.size(); ++k)
        std::sort(faces.begin() + static_cast<std::ptrdiff_t>(start[k]),
                  faces.begin() + static_cast<std::ptrdiff_t>(start[k + 1]),
                  [](const TetFace& a, const TetFace& b) {
                      if (a.v != b.v) return a.v < b.v;
                      return a.tet < b.tet;
                  });
    return faces;
}

std::string ConformalProblem::line() const {
    if (tets.empty()) return cat("mesh: ", why);
    return cat(tets.size() == 1 ? "tet " : "tets ",
               join(tets, ", ", [](std::uint32_t t) { return t; }), ": ", why);
}

std::string ConformalReport::summary() const {
    std::string s;
    for (const auto& p : problems) s += cat(p.line(), "\n");
    return s;
}

ConformalReport check_conformal_combinatorial(const MeshData& data) {
    return check_conformal_combinatorial(data, grouped_faces(data));
}

ConformalReport check_conformal_combinatorial(const MeshData& data,
                                              const std::vector<TetFace>& faces) {
    ConformalReport report;
    if (!data.removed_at.empty() && data.removed_at.size() != data.tets.size())
        report.problems.push_back({{},
                                   cat("removed_at has ", data.removed_at.size(), " entries for ",
                                       data.tets.size(), " tets")});

    for (std::size_t t = 0; t < data.tets.size(); ++t) {
        if (!is_alive(data, t)) continue;
        const auto id = static_cast<std::uint32_t>(t);
        for (auto v : data.tets[t])
            if (v >= data.points.size())
                report.problems.push_back(
                    {{id},
                     cat("vertex index ", v, " out of range (", data.points.size(), " points)")});
        bool odd = false;
        const auto sorted = sorted_corners(data.tets[t], odd);
        for (std::size_t i = 1; i < 4; ++i)
            if (sorted[i] == sorted[i - 1] && (i == 1 || sorted[i - 1] != sorted[i - 2]))
                report.problems.push_back({{id}, cat("repeated vertex ", sorted[i])});
    }

    // Two tets with the same vertices share all four faces; each such set is reported from the
    // face that leaves out its largest vertex (opposite > v[2]), so once.
    std::vector<ConformalProblem> duplicates, crowded;
    std::vector<const TetFace*> last_faces;
    for_each_face_group(faces, [&](const TetFace* first, const TetFace* last) {
        const auto count = static_cast<std::size_t>(last - first);
        if (count < 2) return;
        if (count > 2) {
            std::vector<std::uint32_t> tets;
            for (const TetFace* f = first; f != last; ++f) tets.push_back(f->tet);
            crowded.push_back({tets, cat("face ", list_text(first->v), " in ", count, " tets")});
        }
        last_faces.clear();
        for (const TetFace* f = first; f != last; ++f)
            if (f->opposite > f->v[2]) last_faces.push_back(f);
        std::stable_sort(
            last_faces.begin(), last_faces.end(),
            [](const TetFace* a, const TetFace* b) { return a->opposite < b->opposite; });
        for (std::size_t i = 0, j = 0; i < last_faces.size(); i = j) {
            j = i + 1;
            while (j < last_faces.size() && last_faces[j]->opposite == last_faces[i]->opposite) ++j;
            if (j - i < 2) continue;
            std::vector<std::uint32_t> tets;
            for (std::size_t k = i; k < j; ++k) tets.push_back(last_faces[k]->tet);
            const std::array<std::uint32_t, 4> vs = {first->v[0], first->v[1], first->v[2],
                                                     last_faces[i]->opposite};
            duplicates.push_back(
                {tets, cat("duplicate tets: ", j - i, " tets with vertices ", list_text(vs))});
        }
    });
    for (auto& p : duplicates) report.problems.push_back(std::move(p));
    for (auto& p : crowded) report.problems.push_back(std::move(p));
    return report;
}

}  // namespace cautery
