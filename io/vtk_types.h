// Internal: the scalar types VTK files name (legacy: "float", "vtktypeint64"...; XML:
// "Float32", "Int64"...), with their binary sizes, and decoding of one binary value.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "io/binary_codec.h"

namespace cautery::io_detail {

struct VtkScalarType {
    std::size_t size = 0;  // bytes per value in binary form; 0 for "bit"
    bool is_float = false;
    bool is_signed = false;
};

//! \brief A legacy .vtk type name (case-insensitive), or nothing if unknown/unsupported.
std::optional<VtkScalarType> legacy_vtk_type(std::string_view name);
//! \brief A VTK XML type name ("Float32", "Int64", ...), or nothing.
std::optional<VtkScalarType> xml_vtk_type(std::string_view name);

//! \brief The integer at `p`; false if it does not fit in int64 (huge unsigned 64-bit).
inline bool load_int(const char* p, const VtkScalarType& t, bool big_endian, std::int64_t& out) {
    const std::uint64_t raw = load_uint(p, t.size, big_endian);
    if (t.is_signed) {
        out = sign_extend(raw, t.size);
        return true;
    }
    if (raw > static_cast<std::uint64_t>(INT64_MAX)) return false;
    out = static_cast<std::int64_t>(raw);
    return true;
}

}  // namespace cautery::io_detail
