// The geometric half of conformality, on exact orientations (geom/orientation.h): one
// orientation per tet; the faces matched by core's grouped_faces, each face's side read from
// its tet's orientation and the face's parity.
#include "geom/conformal_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/text.h"
#include "geom/intersections.h"

namespace cautery {
namespace {

std::string face_text(const std::array<std::uint32_t, 3>& f) {
    return cat("(", join(f, ",", [](std::uint32_t v) { return v; }), ")");
}

}  // namespace

std::string GeometryReport::summary() const { return ConformalReport{problems}.summary(); }

GeometryReport check_geometry(const MeshData& data) {
    return check_geometry(data, grouped_faces(data));
}

GeometryReport check_geometry(const MeshData& data, const std::vector<TetFace>& faces) {
    GeometryReport report;
    // The orientation of each judged tet (0: not judged, or flat); a face's side follows from it
    // and the parity of the face's vertex order (TetFace::odd), with no predicate of its own.
    std::vector<signed char> sign(data.tets.size(), 0);
    for (std::size_t t = 0; t < data.tets.size(); ++t) {
        if (!is_alive(data, t)) continue;
        const auto id = static_cast<std::uint32_t>(t);
        const auto& tet = data.tets[t];
        if (std::any_of(tet.begin(), tet.end(),
                        [&](std::uint32_t v) { return v >= data.points.size(); }))
            continue;  // the combinatorial check reports it
        const auto bad = std::find_if(tet.begin(), tet.end(),
                                      [&](std::uint32_t v) { return !is_finite(data.points[v]); });
        if (bad != tet.end()) {
            report.problems.push_back({{id}, cat("vertex ", *bad, " has a non-finite coordinate")});
            continue;
        }
        auto sorted = tet;
        std::sort(sorted.begin(), sorted.end());
        const bool repeats = std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
        const int s = orientation_sign(data.points[tet[0]], data.points[tet[1]],
                                       data.points[tet[2]], data.points[tet[3]]);
        if (s == 0)
            report.problems.push_back({{id},
                                       repeats ? "zero volume (repeated vertex)"
                                               : "zero volume (its four points are coplanar)"});
        else if (s < 0)
            report.inverted.push_back(id);
        sign[t] = static_cast<signed char>(s);
    }

    std::vector<std::pair<std::uint32_t, std::uint32_t>> reported;  // each tet pair once
    for_each_face_group(faces, [&](const TetFace* first, const TetFace* last) {
        if (last - first != 2) return;
        const TetFace& f0 = first[0];
        const TetFace& f1 = first[1];
        const int s0 = sign[f0.tet] * (f0.odd ? -1 : 1);
        const int s1 = sign[f1.tet] * (f1.odd ? -1 : 1);
        // Zero: a flat tet or one not judged, reported already.
        if (s0 == 0 || s1 == 0 || s0 != s1) return;
        const std::pair<std::uint32_t, std::uint32_t> key{std::min(f0.tet, f1.tet),
                                                          std::max(f0.tet, f1.tet)};
        if (std::find(reported.begin(), reported.end(), key) != reported.end()) return;
        reported.push_back(key);  // only duplicate tets share a second face: the list stays short
        report.problems.push_back({{key.first, key.second},
                                   cat("on the same side of their shared face ", face_text(f0.v),
                                       " (the mesh folds over)")});
    });
    return report;
}

ConformalReport check_conformal(const MeshData& data) {
    const std::vector<TetFace> faces = grouped_faces(data);
    ConformalReport report = check_conformal_combinatorial(data, faces);
    GeometryReport geometry = check_geometry(data, faces);
    for (auto& p : geometry.problems) report.problems.push_back(std::move(p));
    find_intersections(data).append_to(report);
    return report;
}

bool is_conformal(const MeshData& data) { return check_conformal(data).ok(); }

std::string conformal_summary(const MeshData& data) { return check_conformal(data).summary(); }

}  // namespace cautery
