// What every reader fuzz target asserts: the reader either throws ParseError naming the file,
// a line inside it and a problem, or returns a mesh that is valid (indices in range, finite
// points, removed_at, labels and entities empty or one per tet, labels never all 0) which
// TetMesh::build accepts or refuses with
// MeshBuildError, and which the format's own writer writes back to the same mesh.
#pragma once

#include <functional>
#include <initializer_list>
#include <string>
#include <string_view>

#include "core/mesh_data.h"
#include "io/parse_error.h"
#include "io/read_result.h"

namespace cautery::fuzz {

//! \brief Prints "reader fuzz <reader>: <what>" and aborts.
[[noreturn]] void reader_fail(const std::string& reader, const std::string& what);

//! \brief The error must name `name` (one of the given files), a line that exists in its text
//! (0 for the file as a whole) and a problem.
void check_parse_error(const std::string& reader, const ParseError& e,
                       std::initializer_list<std::pair<std::string, std::string_view>> files);

//! \brief The result must be a valid mesh in one of the `formats`; TetMesh::build must
//! succeed (with consistent invariants) or throw MeshBuildError.
void check_read_result(const std::string& reader, const ReadResult& r,
                       std::initializer_list<const char*> formats);

//! \brief What a writer does with Gmsh's entities: keeps them (.vtk, .vtu), writes the labels in
//! their place when there are none (.msh), drops them (.mesh, .node/.ele), or changes them in a
//! way the caller does not check here (Gmsh 4.1 splitting an entity of several labels).
enum class EntitiesKept { kKept, kLabelsStandIn, kDropped, kNotCompared };

//! \brief `again` must equal `original`: points, tets, labels, removed_at when
//! `keeps_removed_at`, entities as `entities` says.
void check_round_trip(const std::string& reader, const std::string& how, const MeshData& original,
                      const MeshData& again, bool keeps_removed_at, EntitiesKept entities);

//! \brief Runs `read`; ParseError goes to check_parse_error, anything else thrown aborts.
//! Returns whether a mesh was read (into `out`).
bool run_reader(const std::string& reader, const std::function<ReadResult()>& read,
                std::initializer_list<std::pair<std::string, std::string_view>> files,
                ReadResult& out);

}  // namespace cautery::fuzz
