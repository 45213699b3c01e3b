// Trocar kinematics: the instrument passes through a fixed insertion point; pitch and yaw tilt
// the shaft about it and the insertion depth is the distance from it to the tip. Converts a
// device reading to the tip position and back.
#pragma once

#include "core/geometry.h"
#include "sim/device.h"

namespace cautery::sim {

//! \brief The insertion point and the frame the angles are measured in: at pitch = yaw = 0 the
//! shaft points along `w`; yaw turns it toward `u`, pitch toward `v`. (u, v, w) is orthonormal.
struct Trocar {
    Point3 origin;
    Point3 u{1, 0, 0};
    Point3 v{0, 1, 0};
    Point3 w{0, 0, -1};

    //! \brief Unit shaft direction for the given angles:
    //! sin(yaw) cos(pitch) u + sin(pitch) v + cos(yaw) cos(pitch) w.
    [[nodiscard]] Point3 direction(double pitch, double yaw) const;
    //! \brief The tip: origin + insertion * direction(pitch, yaw).
    [[nodiscard]] Point3 tip(const DeviceState& s) const;
    //! \brief The pitch, yaw and insertion that put the tip at `p` (inverse of tip()); time,
    //! roll and pedal are left at their defaults. \pre p != origin.
    [[nodiscard]] DeviceState pose_for(const Point3& p) const;
};

}  // namespace cautery::sim
