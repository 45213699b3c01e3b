// The shared assertions of the reader fuzz targets.
#include "fuzz/reader_checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>
#include <vector>

#include "core/conformal_validator.h"
#include "core/invariants.h"
#include "core/manifold_validator.h"
#include "core/tet_mesh.h"
#include "fuzz/failure.h"

namespace cautery::fuzz {

void reader_fail(const std::string& reader, const std::string& what) {
    report_and_abort("reader " + reader + ": " + what);
}

namespace {

// The validator's entry points agree on whatever a reader accepts, manifold or not (hostile
// files give the non-manifold states, repeated vertices and duplicate tets that no removal
// builds): check_manifold (`whole`), the region check after a change of every alive tet
// (check_manifold_after, and its verdict alone, is_manifold_after), the check around every
// vertex the alive tets use (check_manifold_around), and the link descriptions the tools print
// (describe_link: `other` exactly at the vertices with a reported problem; a sphere or a disk
// is connected, with the Euler characteristic and boundary its kind means).
void check_validator_views(const std::string& reader, const MeshData& m,
                           const ManifoldReport& whole) {
    std::vector<std::uint32_t> alive, used;
    for (std::size_t t = 0; t < m.tets.size(); ++t) {
        if (!is_alive(m, t)) continue;
        alive.push_back(static_cast<std::uint32_t>(t));
        used.insert(used.end(), m.tets[t].begin(), m.tets[t].end());
    }
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    const std::string words = whole.summary();
    if (const ManifoldReport after = check_manifold_after(m, alive); after.summary() != words)
        reader_fail(reader, "check_manifold_after of every alive tet reports\n" + after.summary() +
                                "but check_manifold\n" + words);
    if (is_manifold_after(m, alive) != whole.ok())
        reader_fail(reader, std::string("is_manifold_after of every alive tet says ") +
                                (whole.ok() ? "no" : "yes") + ", check_manifold\n" + words);
    if (const ManifoldReport around = check_manifold_around(m, used); around.summary() != words)
        reader_fail(reader, "check_manifold_around every used vertex reports\n" + around.summary() +
                                "but check_manifold\n" + words);
    // describe_link reads the whole mesh each time: at most 32 vertices, spread over the list.
    const std::size_t step = used.size() <= 32 ? 1 : used.size() / 32;
    for (std::size_t i = 0; i < used.size(); i += step) {
        const std::uint32_t v = used[i];
        const LinkSummary link = describe_link(m, v);
        const bool reported = std::any_of(whole.vertices.begin(), whole.vertices.end(),
                                          [&](const VertexProblem& p) { return p.vertex == v; });
        const auto where = [&] {
            return "vertex " + std::to_string(v) + ": describe_link gives " +
                   std::to_string(link.vertices) + " vertices, " + std::to_string(link.edges) +
                   " edges, " + std::to_string(link.triangles) + " triangles, " +
                   std::to_string(link.boundary_edges) + " boundary edges, " +
                   std::to_string(link.components) + " components; check_manifold\n" + words;
        };
        if ((link.kind == LinkKind::other) != reported)
            reader_fail(reader, std::string("describe_link's kind is ") +
                                    (reported ? "not 'other'" : "'other'") +
                                    " where check_manifold " +
                                    (reported ? "reports" : "reports nothing") + ": " + where());
        const bool closed = link.kind == LinkKind::sphere, open = link.kind == LinkKind::disk;
        if ((closed || open) && (link.components != 1 || link.euler() != (closed ? 2 : 1) ||
                                 (link.boundary_edges == 0) != closed))
            reader_fail(reader, std::string("a ") + (closed ? "sphere" : "disk") +
                                    " link is connected, with Euler characteristic " +
                                    (closed ? "2 and no" : "1 and a") + " boundary: " + where());
        if (link.kind == LinkKind::empty)
            reader_fail(reader, "a vertex of an alive tet has an empty link: " + where());
    }
}

}  // namespace

void check_parse_error(const std::string& reader, const ParseError& e,
                       std::initializer_list<std::pair<std::string, std::string_view>> files) {
    const auto it = std::find_if(files.begin(), files.end(),
                                 [&](const auto& f) { return f.first == e.file(); });
    if (it == files.end())
        reader_fail(reader,
                    "ParseError names file '" + e.file() + "', not the one read: " + e.what());
    if (e.problem().empty())
        reader_fail(reader, std::string("ParseError without a problem: ") + e.what());
    const std::size_t lines =
        1 + static_cast<std::size_t>(std::count(it->second.begin(), it->second.end(), '\n'));
    if (e.line() > lines)
        reader_fail(reader, "ParseError at line " + std::to_string(e.line()) + " of a text with " +
                                std::to_string(lines) + " lines: " + e.what());
    const std::string what = e.what();
    if (what.rfind(e.file() + ":", 0) != 0)
        reader_fail(reader, "what() does not start with 'FILE:': " + what);
}

void check_read_result(const std::string& reader, const ReadResult& r,
                       std::initializer_list<const char*> formats) {
    if (std::none_of(formats.begin(), formats.end(), [&](const char* f) { return r.format == f; }))
        reader_fail(reader, "unexpected format name '" + r.format + "'");
    const MeshData& m = r.mesh;
    for (std::size_t i = 0; i < m.points.size(); ++i) {
        const Point3& p = m.points[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            reader_fail(reader, "point " + std::to_string(i) + " is not finite");
    }
    for (std::size_t t = 0; t < m.tets.size(); ++t)
        for (auto v : m.tets[t])
            if (v >= m.points.size())
                reader_fail(reader, "tet " + std::to_string(t) + " uses vertex " +
                                        std::to_string(v) + " of " +
                                        std::to_string(m.points.size()));
    for (const auto& [name, field] :
         {std::pair{"removed_at", &m.removed_at}, std::pair{"labels", &m.labels},
          std::pair{"entities", &m.entities}}) {
        if (!field->empty() && field->size() != m.tets.size())
            reader_fail(reader, std::string(name) + " has " + std::to_string(field->size()) +
                                    " entries for " + std::to_string(m.tets.size()) + " tets");
        if (field != &m.removed_at && !field->empty() &&
            std::all_of(field->begin(), field->end(), [](std::int32_t v) { return v == 0; }))
            reader_fail(reader, std::string(name) + " are all 0 (that is: none) but not empty");
    }
    if (r.higher_order_tets > m.tets.size())
        reader_fail(reader, std::to_string(r.higher_order_tets) + " higher-order tets of " +
                                std::to_string(m.tets.size()));
    // The independent validators judge whatever a reader accepts (they are what `cautery check`
    // runs on a user's file, so no hostile mesh may crash them), and they agree with the fast
    // path: a mesh with no removed tet that they call combinatorially conformal is one
    // TetMesh::build accepts. (They judge the alive tets only; build takes every tet.)
    const ConformalReport conformal = check_conformal_combinatorial(m);
    const bool all_alive =
        std::all_of(m.removed_at.begin(), m.removed_at.end(), [](std::int32_t s) { return s < 0; });
    // Its verdict has no counterpart here, but its other entry points must agree with it.
    check_validator_views(reader, m, check_manifold(m));
    try {
        const TetMesh mesh = TetMesh::build(m);
        if (auto e = check_all_invariants(mesh); !e.empty())
            reader_fail(reader, "TetMesh built from the result breaks its invariants: " + e);
    } catch (const MeshBuildError& e) {
        // A repeated vertex or a face in three tets: refused cleanly, as documented, and a
        // conformality problem the validator must have found.
        if (all_alive && conformal.ok())
            reader_fail(reader, std::string("TetMesh::build refused a mesh the conformal validator "
                                            "accepts: ") +
                                    e.what());
    }
}

void check_round_trip(const std::string& reader, const std::string& how, const MeshData& original,
                      const MeshData& again, bool keeps_removed_at, EntitiesKept entities) {
    if (again.points != original.points)
        reader_fail(reader, how + ": points differ after the round trip");
    if (again.tets != original.tets)
        reader_fail(reader, how + ": tets differ after the round trip");
    if (keeps_removed_at && again.removed_at != original.removed_at)
        reader_fail(reader, how + ": removed_at differs after the round trip");
    if (again.labels != original.labels)
        reader_fail(reader, how + ": labels differ after the round trip");
    const std::vector<std::int32_t>& want_entities =
        entities == EntitiesKept::kDropped                                      ? again.entities
        : entities == EntitiesKept::kLabelsStandIn && original.entities.empty() ? original.labels
                                                                                : original.entities;
    if (entities != EntitiesKept::kNotCompared &&
        (entities == EntitiesKept::kDropped ? !again.entities.empty()
                                            : again.entities != want_entities))
        reader_fail(reader, how + ": entities differ after the round trip");
}

bool run_reader(const std::string& reader, const std::function<ReadResult()>& read,
                std::initializer_list<std::pair<std::string, std::string_view>> files,
                ReadResult& out) {
    try {
        out = read();
        return true;
    } catch (const ParseError& e) {
        check_parse_error(reader, e, files);
    } catch (const std::exception& e) {
        reader_fail(reader, std::string("threw ") + typeid(e).name() +
                                " instead of ParseError: " + e.what());
    } catch (...) {
        reader_fail(reader, "threw a non-standard exception");
    }
    return false;
}

bool read_input(const std::string& reader, OneFileReader read, const std::string& extension,
                std::string_view text, std::initializer_list<const char*> formats,
                ReadResult& out) {
    const std::string name = "input." + extension;
    if (!run_reader(
            reader, [&] { return read(text, name); }, {{name, text}}, out))
        return false;
    check_read_result(reader, out, formats);
    return true;
}

void check_reads_back(const std::string& reader, OneFileReader read, const std::string& extension,
                      const std::string& how, const std::string& written, const MeshData& original,
                      bool keeps_removed_at, EntitiesKept entities) {
    const std::string name = "again." + extension;
    ReadResult again;
    if (!run_reader(
            reader, [&] { return read(written, name); }, {{name, written}}, again))
        reader_fail(reader, "rejects what " + how + " wrote from its own result");
    check_round_trip(reader, how, original, again.mesh, keeps_removed_at, entities);
}

}  // namespace cautery::fuzz
