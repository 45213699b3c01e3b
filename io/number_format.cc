// check_writable: the preconditions every writer enforces.
#include "io/number_format.h"

#include <cmath>
#include <stdexcept>

namespace cautery::io_detail {

void check_writable(const MeshData& mesh) {
    for (std::size_t i = 0; i < mesh.points.size(); ++i) {
        const Point3& p = mesh.points[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            throw std::invalid_argument("point " + std::to_string(i) +
                                        " has a non-finite coordinate");
    }
    for (std::size_t t = 0; t < mesh.tets.size(); ++t)
        for (const std::uint32_t v : mesh.tets[t])
            if (v >= mesh.points.size())
                throw std::invalid_argument("tet " + std::to_string(t) + " references vertex " +
                                            std::to_string(v) + " of " +
                                            std::to_string(mesh.points.size()));
    if (!mesh.removed_at.empty() && mesh.removed_at.size() != mesh.tets.size())
        throw std::invalid_argument("removed_at has " + std::to_string(mesh.removed_at.size()) +
                                    " entries for " + std::to_string(mesh.tets.size()) + " tets");
}

}  // namespace cautery::io_detail
