#include "sim/scene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace cautery::sim {

namespace {

//! Möller-Trumbore: the ray parameter where origin + s dir crosses triangle (a, b, c), if any.
std::optional<double> ray_triangle(const Point3& origin, const Point3& dir, const Point3& a,
                                   const Point3& b, const Point3& c) {
    const Point3 e1 = b - a, e2 = c - a;
    const Point3 p = cross(dir, e2);
    const double det = dot(e1, p);
    if (std::abs(det) < 1e-300) return std::nullopt;
    const double inv = 1.0 / det;
    const Point3 s = origin - a;
    const double bu = dot(s, p) * inv;
    if (bu < 0 || bu > 1) return std::nullopt;
    const Point3 q = cross(s, e1);
    const double bv = dot(dir, q) * inv;
    if (bv < 0 || bu + bv > 1) return std::nullopt;
    const double t = dot(e2, q) * inv;
    if (t < 0) return std::nullopt;
    return t;
}

}  // namespace

std::optional<std::array<double, 2>> Scene::ray_hits(const Point3& dir) const {
    double first = std::numeric_limits<double>::infinity(), last = -first;
    for (const auto& tri : surface) {
        if (auto s = ray_triangle(trocar.origin, dir, tri[0], tri[1], tri[2])) {
            first = std::min(first, *s);
            last = std::max(last, *s);
        }
    }
    if (!(first <= last)) return std::nullopt;
    return std::array<double, 2>{first, last};
}

Point3 Scene::aim(double x, double y) const {
    const Point3 d = Point3{x, y, hi.z} - trocar.origin;
    return (1.0 / std::sqrt(dot(d, d))) * d;
}

double default_radius(const TetMesh& mesh) {
    std::vector<double> volumes;
    volumes.reserve(mesh.num_alive_tets());
    for (std::uint32_t i = 0; i < mesh.num_tets(); ++i) {
        const TetId t(i);
        if (!mesh.alive(t)) continue;
        const auto v = mesh.vertices(t);
        volumes.push_back(std::abs(
            signed_volume(mesh.point(v[0]), mesh.point(v[1]), mesh.point(v[2]), mesh.point(v[3]))));
    }
    if (volumes.empty()) throw std::invalid_argument("the mesh has no tetrahedron");
    auto mid = volumes.begin() + static_cast<std::ptrdiff_t>(volumes.size() / 2);
    std::nth_element(volumes.begin(), mid, volumes.end());
    return std::cbrt(kDefaultBallTets * *mid * 3.0 / (4.0 * std::numbers::pi));
}

Scene make_scene(const TetMesh& mesh, double radius, std::optional<Point3> work_centre) {
    Scene s;
    const double inf = std::numeric_limits<double>::infinity();
    s.lo = {inf, inf, inf};
    s.hi = {-inf, -inf, -inf};
    for (std::uint32_t i = 0; i < mesh.num_tets(); ++i) {
        const TetId t(i);
        if (!mesh.alive(t)) continue;
        for (VertexId v : mesh.vertices(t)) {
            const Point3& p = mesh.point(v);
            s.lo = {std::min(s.lo.x, p.x), std::min(s.lo.y, p.y), std::min(s.lo.z, p.z)};
            s.hi = {std::max(s.hi.x, p.x), std::max(s.hi.y, p.y), std::max(s.hi.z, p.z)};
        }
        for (int f = 0; f < 4; ++f) {
            if (!mesh.is_surface_face(t, f)) continue;
            std::array<Point3, 3> tri;
            for (int k = 0; k < 3; ++k) tri[k] = mesh.point(mesh.vertex(t, kFaceVertices[f][k]));
            s.surface.push_back(tri);
        }
    }
    if (mesh.num_alive_tets() == 0) throw std::invalid_argument("the mesh has no tetrahedron");
    const Point3 d = s.hi - s.lo;
    s.diagonal = std::sqrt(dot(d, d));
    const Point3 centre = 0.5 * (s.lo + s.hi);
    s.trocar.origin = {centre.x, centre.y, s.hi.z + s.diagonal};
    s.work_centre = work_centre ? Point3{work_centre->x, work_centre->y, s.hi.z}
                                : Point3{centre.x, centre.y, s.hi.z};
    s.radius = radius > 0 ? radius : default_radius(mesh);
    s.insertion_max = 3.0 * s.diagonal;
    return s;
}

}  // namespace cautery::sim
