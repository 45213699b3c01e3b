// The geometric half of conformality (definition 2.1 of the paper), judged with exact
// predicates: every alive tet has a non-empty interior, and every inner face separates its two
// tets; and, in geom/intersections.h, no two tets meeting outside what they share. Together with
// core's check_conformal_combinatorial this is the full conformality check.
// CGAL is an implementation detail: nothing here exposes it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/conformal_validator.h"
#include "core/geometry.h"
#include "core/mesh_data.h"
#include "geom/orientation.h"

namespace cautery {

struct GeometryReport {
    std::vector<ConformalProblem> problems;  //!< tets involved and the reason
    //! Tets with a negative orientation (det[b-a, c-a, d-a] < 0 for corners a, b, c, d in file
    //! order): sound as geometry, but against the convention of VTK, Gmsh and MEDIT (the fourth
    //! corner on the positive side of the first three). Not a problem above: a policy.
    std::vector<std::uint32_t> inverted;
    [[nodiscard]] bool ok() const { return problems.empty(); }
    //! One line per problem, for people.
    [[nodiscard]] std::string summary() const;
};

//! \brief Checks the alive tets of `data` (removed_at < 0, or all when removed_at is empty):
//!  * every tet has non-zero volume (its four points are not exactly coplanar);
//!  * for every inner face (a face shared by exactly two alive tets) the two opposite vertices
//!    lie strictly on opposite sides of the face's plane.
//! Tets with a point whose coordinates are not finite are reported and skipped. Tets with an
//! out-of-range vertex index are skipped silently, and faces in more than two tets are not
//! judged: both are check_conformal_combinatorial's to report. Tets repeating a vertex are
//! reported as flat. A flat tet takes no part in the face test (it is reported already).
//! Tets with a negative orientation are listed in `inverted`.
//! This is the local half of "two tets meet only in a common face, edge or vertex"; the global
//! half, overlaps between tets that share no face, is find_intersections (geom/intersections.h).
[[nodiscard]] GeometryReport check_geometry(const MeshData& data);

//! \brief The same, given grouped_faces(data) (computed once for this and core's check).
[[nodiscard]] GeometryReport check_geometry(const MeshData& data,
                                            const std::vector<TetFace>& faces);

//! \brief check_conformal_combinatorial, check_geometry and find_intersections, in one report
//! (inverted tets are not a conformality problem).
[[nodiscard]] ConformalReport check_conformal(const MeshData& data);

//! \brief Whether `data` is conformal: combinatorially and geometrically.
[[nodiscard]] bool is_conformal(const MeshData& data);

//! \brief check_conformal(data).summary(): empty when conformal, else one line per problem.
[[nodiscard]] std::string conformal_summary(const MeshData& data);

}  // namespace cautery
