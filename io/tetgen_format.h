// TetGen .node + .ele pairs: node lines "index x y z [attributes] [marker]", tetrahedron
// lines "index n1 n2 n3 n4 [n5..n10] [attributes]", '#' comments. Node indices are whatever
// the .node file uses (0- or 1-based, or not contiguous); .ele refers to them.
#pragma once

#include <string>
#include <string_view>

#include "core/mesh_data.h"
#include "io/parse_error.h"
#include "io/read_result.h"

namespace cautery {

//! \brief Reads a TetGen mesh from the texts of its .node and .ele files; the names are
//! used in errors. 10-node tetrahedra keep their 4 corners (counted as higher-order). The
//! first tetrahedron attribute (TetGen's region attribute) becomes the labels when every value
//! of it is an integer; other attributes are skipped. Throws ParseError.
ReadResult read_tetgen(std::string_view node_text, std::string_view ele_text,
                       const std::string& node_name, const std::string& ele_name);

//! \brief The two texts of a TetGen mesh.
struct TetgenText {
    std::string node;
    std::string ele;
};

//! \brief The mesh as TetGen .node and .ele texts (1-based, every point, no point attributes or
//! markers; the labels as the one tetrahedron attribute when there are labels). removed_at is
//! not stored: only the alive tets are written. Entities are not stored. Throws
//! std::invalid_argument for an inconsistent mesh.
TetgenText to_tetgen(const MeshData& mesh);

}  // namespace cautery
