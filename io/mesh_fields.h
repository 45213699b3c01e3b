// Internal: the per-tet fields of MeshData (removed_at, labels, entities) as every reader and
// writer treats them: the checks before writing, what a format without cell data writes, the
// VTK cell-array names that carry them, and the VTK cells that are tetrahedra.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/mesh_data.h"
#include "io/read_result.h"

namespace cautery::io_detail {

//! \brief The most points any reader accepts: indices are 32-bit.
inline constexpr std::uint64_t kMaxPoints = std::numeric_limits<std::uint32_t>::max();

//! \brief Throws std::invalid_argument unless `mesh` can be written faithfully: finite
//! coordinates, tet indices in range, removed_at, labels and entities empty or one per tet.
void check_writable(const MeshData& mesh);

//! \brief What a format without removed_at writes: every point (so vertex ids stay those of
//! `mesh`), the alive tets (removed_at < 0, or all when it is empty) with their labels and
//! entities, and no removed_at. Writing the removed tets too would bring them back to life.
MeshData alive_part(const MeshData& mesh);

//! \brief Empties `field` when every entry is 0 (unlabelled): "no labels" has one spelling.
void none_if_all_zero(std::vector<std::int32_t>& field);

//! \brief Entry `t` of an optional per-tet field; `fallback` when the field is empty.
inline std::int32_t entry_or(const std::vector<std::int32_t>& field, std::size_t t,
                             std::int32_t fallback = 0) {
    return field.empty() ? fallback : field[t];
}

//! \brief The MeshData field a VTK cell array fills, by the array's name.
enum class CellField { kRemovedAt, kLabels, kEntities };
struct CellFieldMatch {
    CellField field;
    int rank;  //!< lower is preferred when several arrays name the same field
};
//! \brief removed_at; labels from `gmsh:physical` (meshio's name for Gmsh's physical tag, the
//! one our writers use), `CellEntityIds` (vmtk), `medit:ref`, `tetgen:ref` (meshio); entities
//! from `gmsh:geometrical`. Nothing for any other name.
std::optional<CellFieldMatch> cell_field_of(std::string_view array_name);
//! \brief The names the writers give the fields.
inline constexpr std::string_view kRemovedAtArray = "removed_at";
inline constexpr std::string_view kLabelsArray = "gmsh:physical";
inline constexpr std::string_view kEntitiesArray = "gmsh:geometrical";

//! \brief A field as a VTK writer writes it: its array name and values.
struct NamedField {
    std::string_view name;
    const std::vector<std::int32_t>* values;
};
//! \brief The fields of `mesh` that are present, in the order the VTK writers write them.
std::vector<NamedField> cell_arrays(const MeshData& mesh);

//! \brief The per-cell integer arrays of a VTK file that fill MeshData fields, gathered while
//! reading and given to the tets at the end (cells that are not tets drop out). A .vtu file
//! of several pieces numbers its cells on across the pieces.
class CellFields {
   public:
    //! \brief The cells that follow are numbered from `first_cell` (a new .vtu piece).
    void begin_piece(std::uint64_t first_cell);
    //! \brief Whether to read the cell array `name` of that type and component count. False
    //! for arrays that fill no field, label arrays that are not one integer per cell, and
    //! label arrays ranked below one read already. Sets `problem` (and returns false) when the
    //! file is wrong: a second array of one name in a piece, or a removed_at that is not one
    //! integer per cell.
    bool wants(std::string_view name, bool integer, std::uint64_t components,
               std::string& problem) const;
    //! \brief The values of the array `name` (wants() held) for the cells of this piece.
    void add(std::string_view name, const std::vector<std::int32_t>& values);
    //! \brief Fills mesh.removed_at, labels and entities from the best-ranked array of each
    //! field for the tets that were cells `tet_cells` (one cell index per tet). Cells without
    //! a value (a piece without the array) read as removed_at -1 and label 0; labels that are
    //! all 0 become none.
    void give_to_tets(MeshData& mesh, const std::vector<std::uint64_t>& tet_cells) const;

   private:
    struct Array {
        std::string name;
        CellFieldMatch match;
        std::vector<std::int32_t> per_cell;  // from cell 0; shorter where pieces lack it
    };
    [[nodiscard]] int best_rank(CellField f) const;

    std::vector<Array> arrays_;
    std::vector<std::string> in_piece_;  // names read in the current piece
    std::uint64_t first_cell_ = 0;
};

//! \brief Adds VTK cell `cell` (of `type`, whose point indices are `points`) to `r`: a tetrahedron
//! (type 10) becomes a tet, a higher-order one (quadratic 24, Lagrange 71, Bezier 78) a tet of
//! its first 4 points (its corners; counted in higher_order_tets), anything else counts as a
//! skipped element. A tet's cell index goes to `tet_cells`. Indices are checked against the
//! `num_points` points from `first_point` on (a .vtu piece's).
struct VtkCellProblem {
    std::string problem;   //!< empty when the cell was fine
    bool in_type = false;  //!< the type does not fit the point count (else: a point index)
};
VtkCellProblem add_vtk_cell(ReadResult& r, std::vector<std::uint64_t>& tet_cells,
                            std::uint64_t cell, std::int64_t type,
                            std::span<const std::int64_t> points, std::uint64_t first_point,
                            std::uint64_t num_points);

}  // namespace cautery::io_detail
