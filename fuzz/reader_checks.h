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

//! A reader of one file: read_gmsh, read_vtk, read_vtu, read_medit.
using OneFileReader = ReadResult (*)(std::string_view text, const std::string& name);

//! \brief The first half of a one-file reader's target: `read` on the fuzzer's bytes as file
//! "input.<extension>" (run_reader), and its result checked (check_read_result). Returns
//! whether a mesh was read (into `out`).
bool read_input(const std::string& reader, OneFileReader read, const std::string& extension,
                std::string_view text, std::initializer_list<const char*> formats, ReadResult& out);

//! \brief The second half: `written`, what the writer `how` made of `original`, must be read
//! back (as "again.<extension>") to `original` (check_round_trip).
void check_reads_back(const std::string& reader, OneFileReader read, const std::string& extension,
                      const std::string& how, const std::string& written, const MeshData& original,
                      bool keeps_removed_at, EntitiesKept entities);

}  // namespace cautery::fuzz
