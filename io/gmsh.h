// Gmsh .msh files: the legacy format ($NOD/$ELM), 2.x ($MeshFormat 2.2) and 4.1 (entity
// blocks), ASCII and binary (either byte order: the header's integer 1 tells). Tetrahedra
// (element type 4) are kept, higher-order ones (11, 29-31, 71-75) by their 4 corners; other
// elements are counted and skipped, as are $PhysicalNames, $Comments and unknown sections.
// Both tags of a tet are kept: its physical group as its label, its elementary entity as its
// entity (4.1: the element block's entity, and the first physical group $Entities gives that
// volume).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>

#include "core/mesh_data.h"
#include "io/parse_error.h"
#include "io/read_result.h"

namespace cautery {

//! \brief Reads a Gmsh mesh (legacy, 2.x or 4.1, ASCII or binary) from `text`; `name` is used
//! in errors (binary ones give the byte offset too). Node ids may be any distinct positive
//! integers; they become 0-based indices in file order. Throws ParseError.
ReadResult read_gmsh(std::string_view text, const std::string& name);

//! \brief Which .msh a writer makes.
struct GmshWriteOptions {
    enum class Version { k22, k41 };
    Version version = Version::k22;  //!< 2.2 is read by every tool; 4.1 is Gmsh's default
    bool binary = false;
    bool big_endian = false;  //!< binary only (Gmsh writes its machine's order; readers check)
};

//! \brief The mesh as a .msh file (2.2 ASCII unless `options` say otherwise): every point (node
//! id = index + 1, so vertex ids stay), the alive tets as type 4 with the tags gmsh_tags()
//! gives. removed_at is not stored. In 4.1, where a physical group belongs to an entity, each
//! (entity, label) pair is a volume: an entity holding tets of several labels keeps its tag for
//! the first and gets unused tags for the others. Throws std::invalid_argument for an
//! inconsistent mesh (index out of range, non-finite point, a per-tet field of the wrong size).
std::string to_gmsh(const MeshData& mesh, const GmshWriteOptions& options = {});

//! \brief The physical and elementary tags of tet `t` in a written .msh: the label (0 without
//! labels) and the entity, or without entities the label again: Gmsh ties physical groups to
//! elementary entities, so each region must be its own entity to stay apart in Gmsh.
std::pair<std::int32_t, std::int32_t> gmsh_tags(const MeshData& mesh, std::size_t t);

}  // namespace cautery
