// Exact orientation with CGAL's filtered predicates (interval arithmetic first, exact
// multiprecision arithmetic when the interval cannot decide), and the geometric half of
// conformality built on it.
#include "geom/conformal_geometry.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace cautery {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

bool finite(const Point3& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

Kernel::Point_3 to_cgal(const Point3& p) { return {p.x, p.y, p.z}; }

std::string tets_text(const std::vector<std::uint32_t>& tets) {
    std::string s = tets.size() == 1 ? "tet " : "tets ";
    for (std::size_t i = 0; i < tets.size(); ++i) {
        if (i) s += ", ";
        s += std::to_string(tets[i]);
    }
    return s;
}

std::string face_text(const std::array<std::uint32_t, 3>& f) {
    std::string s = "(";
    for (std::size_t i = 0; i < 3; ++i) {
        if (i) s += ",";
        s += std::to_string(f[i]);
    }
    s += ")";
    return s;
}

}  // namespace

int orientation_sign(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
    if (!finite(a) || !finite(b) || !finite(c) || !finite(d))
        throw std::invalid_argument("orientation_sign: non-finite coordinate");
    switch (CGAL::orientation(to_cgal(a), to_cgal(b), to_cgal(c), to_cgal(d))) {
        case CGAL::POSITIVE: return 1;
        case CGAL::NEGATIVE: return -1;
        default: return 0;
    }
}

std::string GeometryReport::summary() const {
    std::string s;
    for (const auto& p : problems) {
        s += p.tets.empty() ? std::string("mesh") : tets_text(p.tets);
        s += ": ";
        s += p.why;
        s += "\n";
    }
    return s;
}

GeometryReport check_geometry(const MeshData& data) {
    GeometryReport report;
    struct Side {
        std::uint32_t tet;
        std::uint32_t opposite;  //!< the tet's vertex not on the face
    };
    std::map<std::array<std::uint32_t, 3>, std::vector<Side>> faces;
    std::set<std::uint32_t> flat;

    for (std::size_t t = 0; t < data.tets.size(); ++t) {
        if (!is_alive(data, t)) continue;
        const auto id = static_cast<std::uint32_t>(t);
        const auto& tet = data.tets[t];
        if (std::any_of(tet.begin(), tet.end(),
                        [&](std::uint32_t v) { return v >= data.points.size(); }))
            continue;  // the combinatorial check reports it
        bool evaluable = true;
        for (auto v : tet)
            if (!finite(data.points[v])) {
                std::string why = "vertex ";
                why += std::to_string(v);
                why += " has a non-finite coordinate";
                report.problems.push_back({{id}, why});
                evaluable = false;
                break;
            }
        if (!evaluable) continue;

        auto sorted = tet;
        std::sort(sorted.begin(), sorted.end());
        const bool repeats = std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
        const int sign = orientation_sign(data.points[tet[0]], data.points[tet[1]],
                                          data.points[tet[2]], data.points[tet[3]]);
        if (sign == 0) {
            report.problems.push_back({{id},
                                       repeats ? "zero volume (repeated vertex)"
                                               : "zero volume (its four points are coplanar)"});
            flat.insert(id);
        }
        if (repeats) continue;
        for (std::size_t skip = 0; skip < 4; ++skip) {
            std::array<std::uint32_t, 3> face{};
            std::size_t k = 0;
            for (std::size_t i = 0; i < 4; ++i)
                if (i != skip) face[k++] = sorted[i];
            faces[face].push_back({id, sorted[skip]});
        }
    }

    std::set<std::pair<std::uint32_t, std::uint32_t>> reported;  // each tet pair once
    for (const auto& [face, sides] : faces) {
        if (sides.size() != 2) continue;
        const Side& s0 = sides[0];
        const Side& s1 = sides[1];
        if (flat.count(s0.tet) || flat.count(s1.tet)) continue;
        const Point3& a = data.points[face[0]];
        const Point3& b = data.points[face[1]];
        const Point3& c = data.points[face[2]];
        const int o0 = orientation_sign(a, b, c, data.points[s0.opposite]);
        const int o1 = orientation_sign(a, b, c, data.points[s1.opposite]);
        // Neither is zero here: a zero would make that tet flat, and flat tets were skipped.
        if (o0 * o1 < 0) continue;
        const std::pair<std::uint32_t, std::uint32_t> key{std::min(s0.tet, s1.tet),
                                                          std::max(s0.tet, s1.tet)};
        if (!reported.insert(key).second) continue;
        std::string why = "on the same side of their shared face ";
        why += face_text(face);
        why += " (the mesh folds over)";
        report.problems.push_back({{key.first, key.second}, why});
    }
    return report;
}

ConformalReport check_conformal(const MeshData& data) {
    ConformalReport report = check_conformal_combinatorial(data);
    GeometryReport geometry = check_geometry(data);
    for (auto& p : geometry.problems) report.problems.push_back(std::move(p));
    return report;
}

bool is_conformal(const MeshData& data) { return check_conformal(data).ok(); }

std::string conformal_summary(const MeshData& data) { return check_conformal(data).summary(); }

}  // namespace cautery
