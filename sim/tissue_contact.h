// The penalty force: how deep the tip is inside the tissue, measured along the shaft, found by
// walking through the tets (from the nearest alive centroid to the tip, then back up the shaft
// to where it enters the tissue). No biomechanics: the force is stiffness * depth, pushing the
// instrument back out along its shaft.
#pragma once

#include "core/geometry.h"
#include "core/tet_mesh.h"
#include "geom/near_tip.h"

namespace cautery::sim {

struct Contact {
    TetId tet = kNoTet;  //!< the alive tet holding the tip, or kNoTet when it is outside
    double depth = 0;    //!< length of the shaft inside the tissue, ending at the tip
};

//! \brief Locates the tip by a straight walk from the tet whose centroid is nearest; when the
//! walk leaves the tissue first, the tip counts as outside (exact for convex regions, an
//! approximation in a carved cavity, which is enough for a penalty force). `shaft` is the unit
//! direction from the trocar to the tip.
[[nodiscard]] Contact tissue_contact(const TetMesh& mesh, const NearTipIndex& index,
                                     const Point3& tip, const Point3& shaft);

//! \brief -stiffness * depth * shaft.
[[nodiscard]] Point3 penalty_force(const Contact& contact, const Point3& shaft, double stiffness);

}  // namespace cautery::sim
