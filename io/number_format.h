// Internal: shortest round-trip text for doubles and integers (std::to_chars, no locale),
// and the checks every writer makes before it emits a mesh.
#pragma once

#include <array>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/mesh_data.h"

namespace cautery::io_detail {

//! \brief Appends the shortest decimal text that reads back as exactly `d`.
inline void append_double(std::string& out, double d) {
    char buf[40];
    const auto r = std::to_chars(buf, buf + sizeof buf, d);
    out.append(buf, r.ptr);
}

inline void append_int(std::string& out, std::int64_t v) {
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
}

//! \brief Throws std::invalid_argument unless `mesh` can be written faithfully: finite
//! coordinates, tet indices in range, removed_at empty or one entry per tet.
void check_writable(const MeshData& mesh);

//! \brief The tets a format without cell data writes: the alive ones (removed_at < 0, or all
//! when removed_at is empty). Writing the removed ones too would bring them back to life in
//! whoever reads the file. Points are all kept, so vertex ids stay those of `mesh`.
inline std::vector<std::array<std::uint32_t, 4>> alive_tets(const MeshData& mesh) {
    if (mesh.removed_at.empty()) return mesh.tets;
    std::vector<std::array<std::uint32_t, 4>> out;
    for (std::size_t t = 0; t < mesh.tets.size(); ++t)
        if (mesh.removed_at[t] < 0) out.push_back(mesh.tets[t]);
    return out;
}

}  // namespace cautery::io_detail
