// Legacy VTK .vtk files: UNSTRUCTURED_GRID in ASCII or BINARY (big-endian), cells in the
// classic layout or the 5.x OFFSETS/CONNECTIVITY one. Tetrahedra (cell type 10) are kept,
// higher-order ones (24, 71, 78) by their corners, other cells counted and skipped.
// Point/cell/field data is skipped except the integer cell arrays that fill MeshData's
// per-tet fields (io/mesh_fields.h): removed_at, the labels (gmsh:physical, CellEntityIds,
// medit:ref, tetgen:ref) and the entities (gmsh:geometrical).
#pragma once

#include <string>
#include <string_view>

#include "core/mesh_data.h"
#include "io/parse_error.h"
#include "io/read_result.h"

namespace cautery {

//! \brief Reads a legacy VTK unstructured grid from `text` (the whole file, which for BINARY
//! files holds raw bytes); `name` is used in errors. Throws ParseError.
ReadResult read_vtk(std::string_view text, const std::string& name);

//! \brief The mesh as a legacy VTK 3.0 file, ASCII or BINARY (doubles, 32-bit cells), every tet,
//! with removed_at, labels (gmsh:physical) and entities (gmsh:geometrical) as integer
//! CELL_DATA when present. Throws std::invalid_argument for an
//! inconsistent mesh (or, in binary, one with more than 2^31 - 1 points).
std::string to_vtk(const MeshData& mesh, bool binary = false);

}  // namespace cautery
