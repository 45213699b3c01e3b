// The per-tet fields: checks, the alive part, VTK array names and cell types.
#include "io/mesh_fields.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace cautery::io_detail {

void check_writable(const MeshData& mesh) {
    for (std::size_t i = 0; i < mesh.points.size(); ++i) {
        const Point3& p = mesh.points[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            throw std::invalid_argument("point " + std::to_string(i) +
                                        " has a non-finite coordinate");
    }
    for (std::size_t t = 0; t < mesh.tets.size(); ++t)
        for (const std::uint32_t v : mesh.tets[t])
            if (v >= mesh.points.size())
                throw std::invalid_argument("tet " + std::to_string(t) + " references vertex " +
                                            std::to_string(v) + " of " +
                                            std::to_string(mesh.points.size()));
    const std::pair<const char*, const std::vector<std::int32_t>*> fields[] = {
        {"removed_at", &mesh.removed_at}, {"labels", &mesh.labels}, {"entities", &mesh.entities}};
    for (const auto& [name, field] : fields)
        if (!field->empty() && field->size() != mesh.tets.size())
            throw std::invalid_argument(std::string(name) + " has " +
                                        std::to_string(field->size()) + " entries for " +
                                        std::to_string(mesh.tets.size()) + " tets");
}

MeshData alive_part(const MeshData& mesh) {
    MeshData out;
    out.points = mesh.points;
    if (mesh.removed_at.empty()) {
        out.tets = mesh.tets;
        out.labels = mesh.labels;
        out.entities = mesh.entities;
        return out;
    }
    for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
        if (mesh.removed_at[t] >= 0) continue;
        out.tets.push_back(mesh.tets[t]);
        if (!mesh.labels.empty()) out.labels.push_back(mesh.labels[t]);
        if (!mesh.entities.empty()) out.entities.push_back(mesh.entities[t]);
    }
    none_if_all_zero(out.labels);
    none_if_all_zero(out.entities);
    return out;
}

void none_if_all_zero(std::vector<std::int32_t>& field) {
    if (std::all_of(field.begin(), field.end(), [](std::int32_t v) { return v == 0; }))
        field.clear();
}

std::optional<CellFieldMatch> cell_field_of(std::string_view array_name) {
    static constexpr std::array<std::pair<std::string_view, CellFieldMatch>, 6> kNames = {{
        {kRemovedAtArray, {CellField::kRemovedAt, 0}},
        {kLabelsArray, {CellField::kLabels, 0}},
        {"CellEntityIds", {CellField::kLabels, 1}},
        {"medit:ref", {CellField::kLabels, 2}},
        {"tetgen:ref", {CellField::kLabels, 3}},
        {kEntitiesArray, {CellField::kEntities, 0}},
    }};
    for (const auto& [name, match] : kNames)
        if (name == array_name) return match;
    return std::nullopt;
}

void CellFields::begin_piece(std::uint64_t first_cell) {
    first_cell_ = first_cell;
    in_piece_.clear();
}

int CellFields::best_rank(CellField f) const {
    int best = std::numeric_limits<int>::max();
    for (const Array& a : arrays_)
        if (a.match.field == f) best = std::min(best, a.match.rank);
    return best;
}

std::vector<NamedField> cell_arrays(const MeshData& mesh) {
    std::vector<NamedField> out;
    for (const NamedField f :
         {NamedField{kRemovedAtArray, &mesh.removed_at}, NamedField{kLabelsArray, &mesh.labels},
          NamedField{kEntitiesArray, &mesh.entities}})
        if (!f.values->empty()) out.push_back(f);
    return out;
}

bool CellFields::wants(std::string_view name, bool integer, std::uint64_t components,
                       std::string& problem) const {
    const auto m = cell_field_of(name);
    if (!m) return false;
    if (std::find(in_piece_.begin(), in_piece_.end(), name) != in_piece_.end()) {
        problem = "second " + std::string(name) + " array";
        return false;
    }
    if (m->field == CellField::kRemovedAt) {
        if (!integer) problem = "removed_at must have an integer type";
        if (components != 1) problem = "removed_at must have 1 component";
        return problem.empty();
    }
    return integer && components == 1 && m->rank <= best_rank(m->field);
}

void CellFields::add(std::string_view name, const std::vector<std::int32_t>& values) {
    const auto m = cell_field_of(name);
    if (!m) return;
    in_piece_.emplace_back(name);
    auto it = std::find_if(arrays_.begin(), arrays_.end(),
                           [&](const Array& a) { return a.name == name; });
    if (it == arrays_.end()) it = arrays_.insert(arrays_.end(), Array{std::string(name), *m, {}});
    const std::int32_t absent = m->field == CellField::kRemovedAt ? -1 : 0;
    it->per_cell.resize(static_cast<std::size_t>(first_cell_), absent);
    it->per_cell.insert(it->per_cell.end(), values.begin(), values.end());
}

void CellFields::give_to_tets(MeshData& mesh, const std::vector<std::uint64_t>& tet_cells) const {
    const std::pair<CellField, std::vector<std::int32_t>*> targets[] = {
        {CellField::kRemovedAt, &mesh.removed_at},
        {CellField::kLabels, &mesh.labels},
        {CellField::kEntities, &mesh.entities}};
    for (const auto& target : targets) {
        const CellField field = target.first;  // not a structured binding: a lambda uses it
        std::vector<std::int32_t>* out = target.second;
        out->clear();
        const int rank = best_rank(field);
        const auto it = std::find_if(arrays_.begin(), arrays_.end(), [&](const Array& a) {
            return a.match.field == field && a.match.rank == rank;
        });
        if (it == arrays_.end()) continue;
        const std::int32_t absent = field == CellField::kRemovedAt ? -1 : 0;
        out->reserve(tet_cells.size());
        for (const std::uint64_t c : tet_cells)
            out->push_back(c < it->per_cell.size() ? it->per_cell[c] : absent);
        if (field != CellField::kRemovedAt) none_if_all_zero(*out);
    }
}

namespace {

// The name of a VTK tetrahedron cell type, or null for other cells.
const char* vtk_tet_name(std::int64_t type) {
    switch (type) {
        case 10: return "tetra";
        case 24: return "quadratic tetra";
        case 71: return "Lagrange tetra";
        case 78: return "Bezier tetra";
        default: return nullptr;
    }
}

// Whether a tet cell of `type` may have `n` points: 4, 10 (quadratic), or a tetrahedral number
// (p+1)(p+2)(p+3)/6 >= 4 for a Lagrange or Bezier tet of order p.
bool tet_point_count_ok(std::int64_t type, std::size_t n) {
    if (type == 10) return n == 4;
    if (type == 24) return n == 10;
    for (std::size_t p = 1;; ++p) {
        const std::size_t k = (p + 1) * (p + 2) * (p + 3) / 6;
        if (k >= n) return k == n;
    }
}

}  // namespace

VtkCellProblem add_vtk_cell(ReadResult& r, std::vector<std::uint64_t>& tet_cells,
                            std::uint64_t cell, std::int64_t type,
                            std::span<const std::int64_t> points, std::uint64_t first_point,
                            std::uint64_t num_points) {
    const char* name = vtk_tet_name(type);
    if (name == nullptr) {
        ++r.skipped_elements;
        return {};
    }
    if (!tet_point_count_ok(type, points.size()))
        return {"cell " + std::to_string(cell) + " has type " + std::to_string(type) + " (" + name +
                    ") but " + std::to_string(points.size()) + " points",
                true};
    std::array<std::uint32_t, 4> tet{};
    for (std::size_t k = 0; k < 4; ++k) {
        const std::int64_t v = points[k];
        if (v < 0 || static_cast<std::uint64_t>(v) >= num_points)
            return {"cell " + std::to_string(cell) + " references point " + std::to_string(v) +
                        ", but there are " + std::to_string(num_points) + " points",
                    false};
        tet[k] = static_cast<std::uint32_t>(first_point + static_cast<std::uint64_t>(v));
    }
    r.mesh.tets.push_back(tet);
    tet_cells.push_back(cell);
    if (type != 10) ++r.higher_order_tets;
    return {};
}

}  // namespace cautery::io_detail
