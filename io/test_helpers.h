// Shared helpers for the io tests: bitwise mesh comparison, ParseError expectations, file
// access to the data folder. Test-only; not installed.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/mesh_data.h"
#include "io/mesh_io.h"
#include "io/parse_error.h"

namespace cautery::testing {

inline std::string data_path(const std::string& rel) {
    return std::string(CAUTERY_DATA_DIR) + "/" + rel;
}

//! \brief Equal points bit for bit (so -0.0 differs from 0.0), equal tets, removed_at, labels
//! and entities.
inline ::testing::AssertionResult same_mesh(const MeshData& a, const MeshData& b) {
    if (a.points.size() != b.points.size())
        return ::testing::AssertionFailure()
               << "point counts " << a.points.size() << " vs " << b.points.size();
    for (std::size_t i = 0; i < a.points.size(); ++i) {
        const Point3 &p = a.points[i], &q = b.points[i];
        const double pc[3] = {p.x, p.y, p.z}, qc[3] = {q.x, q.y, q.z};
        for (int k = 0; k < 3; ++k)
            if (std::bit_cast<std::uint64_t>(pc[k]) != std::bit_cast<std::uint64_t>(qc[k]))
                return ::testing::AssertionFailure()
                       << "point " << i << " coordinate " << k << ": " << pc[k] << " vs " << qc[k];
    }
    if (a.tets != b.tets) return ::testing::AssertionFailure() << "tets differ";
    if (a.removed_at != b.removed_at)
        return ::testing::AssertionFailure() << "removed_at differs (" << a.removed_at.size()
                                             << " vs " << b.removed_at.size() << " entries)";
    if (a.labels != b.labels)
        return ::testing::AssertionFailure()
               << "labels differ (" << a.labels.size() << " vs " << b.labels.size() << " entries)";
    if (a.entities != b.entities)
        return ::testing::AssertionFailure() << "entities differ (" << a.entities.size() << " vs "
                                             << b.entities.size() << " entries)";
    return ::testing::AssertionSuccess();
}

//! \brief One writer of io/ with its reader: what came back, and which format it was.
struct WriterRun {
    std::string writer;  //!< "vtk ascii", "gmsh", ...
    ReadResult back;
};

//! \brief `m` written by every writer (default options) and read back by its reader.
inline std::vector<WriterRun> through_every_writer(const MeshData& m) {
    const TetgenText t = to_tetgen(m);
    return {{"vtk ascii", read_vtk(to_vtk(m), "t.vtk")},
            {"vtk binary", read_vtk(to_vtk(m, true), "t.vtk")},
            {"vtu ascii", read_vtu(to_vtu(m), "t.vtu")},
            {"vtu binary", read_vtu(to_vtu(m, true), "t.vtu")},
            {"gmsh", read_gmsh(to_gmsh(m), "t.msh")},
            {"medit", read_medit(to_medit(m), "t.mesh")},
            {"tetgen", read_tetgen(t.node, t.ele, "t.node", "t.ele")}};
}

//! \brief `f()` throws a ParseError at `line` whose problem contains `phrase`.
template <class F>
::testing::AssertionResult fails_with(F&& f, std::size_t line, std::string_view phrase) {
    try {
        f();
    } catch (const ParseError& e) {
        if (e.line() != line || e.problem().find(phrase) == std::string::npos)
            return ::testing::AssertionFailure()
                   << "expected line " << line << " and '" << phrase << "', got: " << e.what();
        const std::string expected_prefix = e.file() + ":" + std::to_string(line) + ": ";
        if (std::string(e.what()) != expected_prefix + e.problem())
            return ::testing::AssertionFailure() << "badly formatted what(): " << e.what();
        return ::testing::AssertionSuccess();
    } catch (const std::exception& e) {
        return ::testing::AssertionFailure() << "not a ParseError: " << e.what();
    }
    return ::testing::AssertionFailure() << "no exception";
}

}  // namespace cautery::testing
