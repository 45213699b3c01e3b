#include "sim/trocar.h"

#include <algorithm>
#include <cmath>

namespace cautery::sim {

Point3 Trocar::direction(double pitch, double yaw) const {
    const double cp = std::cos(pitch);
    return (std::sin(yaw) * cp) * u + std::sin(pitch) * v + (std::cos(yaw) * cp) * w;
}

Point3 Trocar::tip(const DeviceState& s) const {
    return origin + s.insertion * direction(s.pitch, s.yaw);
}

DeviceState Trocar::pose_for(const Point3& p) const {
    const Point3 d = p - origin;
    const double len = std::sqrt(dot(d, d));
    DeviceState s;
    s.insertion = len;
    if (len == 0) return s;
    const double du = dot(d, u) / len, dv = dot(d, v) / len, dw = dot(d, w) / len;
    s.pitch = std::asin(std::clamp(dv, -1.0, 1.0));
    s.yaw = std::atan2(du, dw);
    return s;
}

}  // namespace cautery::sim
