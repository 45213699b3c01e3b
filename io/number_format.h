// Internal: shortest round-trip text for doubles and integers (std::to_chars, no locale),
// and the checks every writer makes before it emits a mesh.
#pragma once

#include <charconv>
#include <cstdint>
#include <string>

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

}  // namespace cautery::io_detail
