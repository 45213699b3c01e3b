// VTK XML unstructured grids (.vtu): DataArrays in ascii, inline base64 "binary" (UInt32 or
// UInt64 headers, either byte order) or uncompressed appended data (raw or base64).
// Tetrahedra (type 10) are kept, higher-order ones (24, 71, 78) by their corners, other cells
// counted and skipped; the integer CellData arrays named like MeshData's per-tet fields
// (io/mesh_fields.h: removed_at, gmsh:physical, CellEntityIds, ..., gmsh:geometrical) fill
// them. Elements VTK and ParaView put inside <DataArray> (<InformationKey>) are skipped.
// Compressed files are refused.
#pragma once

#include <string>
#include <string_view>

#include "core/mesh_data.h"
#include "io/parse_error.h"
#include "io/read_result.h"

namespace cautery {

//! \brief Reads a .vtu file from `text`; `name` is used in errors. Several <Piece>s are
//! concatenated. Throws ParseError.
ReadResult read_vtu(std::string_view text, const std::string& name);

//! \brief The mesh as a .vtu file: ascii, or inline base64 binary (`binary`, UInt64
//! headers, little-endian). Points are Float64, connectivity and offsets Int64; removed_at,
//! labels (gmsh:physical) and entities (gmsh:geometrical), when present, Int32 CellData. Throws
//! std::invalid_argument for an inconsistent mesh.
std::string to_vtu(const MeshData& mesh, bool binary = false);

}  // namespace cautery
