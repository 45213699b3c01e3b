// The scene around an organ: its bounding box, its surface as first built (for aiming
// gestures), the trocar placed above it, the point gestures work around, and the cautery radius
// (by default, the radius of a ball holding about ten tets of the mesh's median volume).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "core/geometry.h"
#include "core/tet_mesh.h"
#include "sim/trocar.h"

namespace cautery::sim {

//! Tets (of the median volume) that a ball of the default radius holds.
inline constexpr double kDefaultBallTets = 10.0;

struct Scene {
    Point3 lo, hi;             //!< bounding box of the alive tets
    double diagonal = 0;       //!< |hi - lo|
    Trocar trocar;             //!< above the box: origin = (centre x, centre y, hi.z + diagonal)
    Point3 work_centre;        //!< where gestures aim (x, y used; z = the box's top)
    double radius = 0;         //!< cautery radius, mesh units
    double insertion_max = 0;  //!< the device's insertion range: [0, insertion_max]
    //! The surface triangles of the mesh when the scene was made.
    std::vector<std::array<Point3, 3>> surface;

    //! \brief Distances from the trocar along `dir` (unit) at which the ray first enters and
    //! last leaves the surface; nullopt when it misses. Brute force over the triangles.
    [[nodiscard]] std::optional<std::array<double, 2>> ray_hits(const Point3& dir) const;
    //! \brief Unit direction from the trocar toward the point (x, y, hi.z) on the box top.
    [[nodiscard]] Point3 aim(double x, double y) const;
};

//! \brief The radius of a ball holding kDefaultBallTets tets of the median alive tet volume.
//! \pre the mesh has an alive tet.
[[nodiscard]] double default_radius(const TetMesh& mesh);

//! \brief The scene around the alive tets of `mesh`. `radius` <= 0 means default_radius();
//! `work_centre` defaults to the centre of the box.
//! \throws std::invalid_argument when the mesh has no alive tet.
[[nodiscard]] Scene make_scene(const TetMesh& mesh, double radius = 0,
                               std::optional<Point3> work_centre = std::nullopt);

}  // namespace cautery::sim
