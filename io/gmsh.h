// Gmsh .msh files, ASCII only: the legacy format ($NOD/$ELM), 2.x ($MeshFormat 2.2) and 4.1
// (entity blocks). Tetrahedra (element type 4) are kept; other elements are counted and
// skipped, as are $PhysicalNames, $Entities, $Comments and unknown sections.
#pragma once

#include <string>
#include <string_view>

#include "core/mesh_data.h"
#include "io/parse_error.h"
#include "io/read_result.h"

namespace cautery {

//! \brief Reads a Gmsh mesh (legacy, 2.x or 4.1 ASCII) from `text`; `name` is used in
//! errors. Node ids may be any distinct integers; they become 0-based indices in file order.
//! Throws ParseError.
ReadResult read_gmsh(std::string_view text, const std::string& name);

//! \brief The mesh as a Gmsh 2.2 ASCII file (1-based node ids; tets as type 4 with physical
//! and elementary tag 1). removed_at is not stored: only the alive tets are written. Throws
//! std::invalid_argument for an inconsistent mesh (index out of range, non-finite point, removed_at
//! of the wrong size).
std::string to_gmsh(const MeshData& mesh);

}  // namespace cautery
