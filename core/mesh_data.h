// Plain vertex + tetrahedron arrays: what file readers produce, what writers and generators
// consume, and what the independent validators judge. No adjacency, no invariants.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/geometry.h"

namespace cautery {

//! \brief A tetrahedral mesh as raw arrays. Tets index into `points` (0-based).
struct MeshData {
    std::vector<Point3> points;
    std::vector<std::array<std::uint32_t, 4>> tets;
    //! Optional per-tet value: the step at which the tet was removed, or -1 if it is alive.
    //! Empty means "no such data". Writers emit it as cell data when present.
    std::vector<std::int32_t> removed_at;

    friend bool operator==(const MeshData&, const MeshData&) = default;
};

//! \brief Is tet t alive in `data`? Yes when removed_at is empty, shorter than the tet list (a
//! missing entry counts as alive), or removed_at[t] < 0.
[[nodiscard]] inline bool is_alive(const MeshData& data, std::size_t t) {
    return t >= data.removed_at.size() || data.removed_at[t] < 0;
}

}  // namespace cautery
