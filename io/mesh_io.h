// The io layer's front door: read or write a mesh file, choosing the format by extension
// (.msh Gmsh, .vtk legacy VTK, .vtu VTK XML, .node/.ele TetGen, .mesh MEDIT). The per-format
// headers included here offer the in-memory readers and string writers.
#pragma once

#include <string>

#include "core/mesh_data.h"
#include "io/file.h"
#include "io/gmsh.h"
#include "io/medit.h"
#include "io/parse_error.h"
#include "io/read_result.h"
#include "io/tetgen_format.h"
#include "io/vtk.h"
#include "io/vtu.h"

namespace cautery {

//! \brief Reads the mesh at `path`, by its extension (case-insensitive): .msh, .vtk, .vtu,
//! .mesh, or .node/.ele (either name reads both files of the pair). Throws ParseError: line 0
//! for an unknown extension or a file that cannot be opened ("cannot open").
ReadResult read_mesh(const std::string& path);

//! \brief Writes `mesh` to `path`, by its extension: .vtk (ASCII legacy), .vtu (ASCII XML),
//! .msh (Gmsh 2.2), .mesh (MEDIT), .node or .ele (writes both x.node and x.ele). .vtk and .vtu
//! keep removed_at as cell data. Throws std::invalid_argument for an unknown extension or an
//! inconsistent mesh, WriteError (a std::runtime_error) when the file cannot be written; the
//! write is atomic (io/file.h): a failure leaves an existing file as it was. The .node/.ele
//! pair is written together (both temporaries complete before either is renamed).
void write_mesh(const std::string& path, const MeshData& mesh);

//! \brief Writes a .vtu file, ASCII or with inline base64 binary arrays.
void write_vtu(const std::string& path, const MeshData& mesh, bool binary);

//! \brief Writes a legacy .vtk file, ASCII or BINARY.
void write_vtk(const std::string& path, const MeshData& mesh, bool binary);

}  // namespace cautery
