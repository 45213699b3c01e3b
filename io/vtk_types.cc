// VTK scalar type tables (legacy and XML spellings).
#include "io/vtk_types.h"

#include <array>
#include <utility>

#include "io/text_scanner.h"

namespace cautery::io_detail {

std::optional<VtkScalarType> legacy_vtk_type(std::string_view name) {
    static constexpr std::array<std::pair<std::string_view, VtkScalarType>, 25> kTypes = {{
        {"bit", {0, false, false}},
        {"unsigned_char", {1, false, false}},
        {"char", {1, false, true}},
        {"signed_char", {1, false, true}},
        {"unsigned_short", {2, false, false}},
        {"short", {2, false, true}},
        {"unsigned_int", {4, false, false}},
        {"int", {4, false, true}},
        {"unsigned_long", {8, false, false}},
        {"long", {8, false, true}},
        {"unsigned_long_long", {8, false, false}},
        {"long_long", {8, false, true}},
        {"vtkidtype", {8, false, true}},
        {"float", {4, true, true}},
        {"double", {8, true, true}},
        {"vtktypeint8", {1, false, true}},
        {"vtktypeuint8", {1, false, false}},
        {"vtktypeint16", {2, false, true}},
        {"vtktypeuint16", {2, false, false}},
        {"vtktypeint32", {4, false, true}},
        {"vtktypeuint32", {4, false, false}},
        {"vtktypeint64", {8, false, true}},
        {"vtktypeuint64", {8, false, false}},
        {"vtktypefloat32", {4, true, true}},
        {"vtktypefloat64", {8, true, true}},
    }};
    for (const auto& [n, t] : kTypes)
        if (iequals(n, name)) return t;
    return std::nullopt;
}

std::optional<VtkScalarType> xml_vtk_type(std::string_view name) {
    static constexpr std::array<std::pair<std::string_view, VtkScalarType>, 10> kTypes = {{
        {"Int8", {1, false, true}},
        {"UInt8", {1, false, false}},
        {"Int16", {2, false, true}},
        {"UInt16", {2, false, false}},
        {"Int32", {4, false, true}},
        {"UInt32", {4, false, false}},
        {"Int64", {8, false, true}},
        {"UInt64", {8, false, false}},
        {"Float32", {4, true, true}},
        {"Float64", {8, true, true}},
    }};
    for (const auto& [n, t] : kTypes)
        if (n == name) return t;
    return std::nullopt;
}

}  // namespace cautery::io_detail
