// VTK XML unstructured grids (.vtu): DataArrays in ascii, inline base64 "binary" or appended
// data (raw or base64), UInt32 or UInt64 headers, either byte order, uncompressed or
// compressed by vtkZLibDataCompressor. Tetrahedra (type 10) are kept, higher-order ones (24,
// 71, 78) by their corners, other cells counted and skipped; the integer CellData arrays named
// like MeshData's per-tet fields (io/mesh_fields.h: removed_at, gmsh:physical, CellEntityIds,
// ..., gmsh:geometrical) fill them. Elements VTK and ParaView put inside <DataArray> and
// <Piece> that are not read (<InformationKey>, <FieldData>, ...) are skipped.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "core/mesh_data.h"
#include "io/parse_error.h"
#include "io/read_result.h"

namespace cautery {

//! \brief Reads a .vtu file from `text`; `name` is used in errors. Several <Piece>s are
//! concatenated. Throws ParseError.
ReadResult read_vtu(std::string_view text, const std::string& name);

//! \brief How a .vtu file is written.
struct VtuWriteOptions {
    enum class Encoding { kAscii, kBinary, kAppendedRaw, kAppendedBase64 };
    Encoding encoding = Encoding::kAscii;  //!< kBinary: inline base64
    bool zlib = false;                     //!< vtkZLibDataCompressor (not with kAscii)
    bool header64 = true;                  //!< header_type UInt64, else UInt32
    bool big_endian = false;
    std::size_t block_size = 32768;  //!< uncompressed bytes per zlib block (VTK's default)
};

//! \brief The mesh as a .vtu file. Points are Float64, connectivity and offsets Int64;
//! removed_at, labels (gmsh:physical) and entities (gmsh:geometrical), when present, Int32
//! CellData. Every tet is written. Throws std::invalid_argument for an inconsistent mesh, zlib
//! with ascii, or an array too large for a UInt32 header.
std::string to_vtu(const MeshData& mesh, const VtuWriteOptions& options);

//! \brief to_vtu with ascii arrays, or inline base64 ones (`binary`: UInt64 headers,
//! little-endian, uncompressed).
std::string to_vtu(const MeshData& mesh, bool binary = false);

}  // namespace cautery
