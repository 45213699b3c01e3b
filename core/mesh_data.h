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
    //! Optional per-tet region label: the tissue or material a tet belongs to (Gmsh physical
    //! tag, MEDIT reference, TetGen region attribute, VTK cell array `gmsh:physical` or
    //! `CellEntityIds`). 0 means unlabelled; empty means no labels at all (readers give empty
    //! when every tet has 0). A removal never looks at it; ids are stable, so it stays valid.
    std::vector<std::int32_t> labels;
    //! Optional per-tet Gmsh elementary tag (the geometric volume a tet was meshed in), kept
    //! beside the physical one so that a .msh file comes back with both. Same rules as labels.
    std::vector<std::int32_t> entities;

    friend bool operator==(const MeshData&, const MeshData&) = default;
};

//! \brief Is tet t alive in `data`? Yes when removed_at is empty, shorter than the tet list (a
//! missing entry counts as alive), or removed_at[t] < 0.
[[nodiscard]] inline bool is_alive(const MeshData& data, std::size_t t) {
    return t >= data.removed_at.size() || data.removed_at[t] < 0;
}

}  // namespace cautery
