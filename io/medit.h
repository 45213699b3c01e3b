// MEDIT / INRIA .mesh files (ASCII): MeshVersionFormatted, Dimension 3, Vertices (x y z ref),
// Tetrahedra (4 one-based vertex indices + ref: the ref is the tet's label), TetrahedraP2 read
// by their 4 corners, other element kinds counted and skipped, index and normal lists skipped,
// '#' comments, End.
#pragma once

#include <string>
#include <string_view>

#include "core/mesh_data.h"
#include "io/parse_error.h"
#include "io/read_result.h"

namespace cautery {

//! \brief Reads an ASCII MEDIT mesh from `text`; `name` is used in errors. Throws
//! ParseError.
ReadResult read_medit(std::string_view text, const std::string& name);

//! \brief The mesh as an ASCII MEDIT file: every vertex (reference 0), each tet with its label as
//! its reference (0 without labels). removed_at is not stored: only the alive tets are written.
//! Entities are not stored. Throws std::invalid_argument for an inconsistent mesh.
std::string to_medit(const MeshData& mesh);

}  // namespace cautery
