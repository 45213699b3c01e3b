// Properties 7 and 9: after any sequence of removals and undos the surface bookkeeping of the
// fast mesh equals the surface recomputed from scratch (ReferenceMesh), and so does the whole
// mesh rebuilt from its own data; the same scenario gives the same plans and the same mesh, also
// when the mesh is rebuilt from its data halfway (no hidden state), and generation is repeatable.
#include <algorithm>
#include <string>

#include "core/invariants.h"
#include "props/generators.h"
#include "props/judges.h"
#include "props/prop_runner.h"

namespace cautery::props {
namespace {

void compare_surface(const Carver& c) {
    const TetMesh& mesh = c.mesh();
    const ReferenceMesh& m = c.model();
    auto bad = [&](const std::string& why) {
        c.fail("surface bookkeeping: " + why, c.state(), kNone, {});
    };
    if (mesh.num_alive_tets() != m.num_alive())
        bad(std::to_string(mesh.num_alive_tets()) + " alive tets, the recount " +
            std::to_string(m.num_alive()));
    if (mesh.num_surface_faces() != m.total_surface_faces())
        bad(std::to_string(mesh.num_surface_faces()) + " surface faces, the recount " +
            std::to_string(m.total_surface_faces()));
    for (std::uint32_t t = 0; t < m.num_tets(); ++t) {
        if (mesh.alive(TetId(t)) != m.alive(t) || mesh.removed_at(TetId(t)) != m.removed_at(t))
            bad("tet " + std::to_string(t) + " has stamp " +
                std::to_string(mesh.removed_at(TetId(t))) + ", the model " +
                std::to_string(m.removed_at(t)));
        if (!m.alive(t)) continue;
        for (int f = 0; f < 4; ++f)
            if (mesh.is_surface_face(TetId(t), f) != m.surface_face(t, f))
                bad("tet " + std::to_string(t) + " face " + std::to_string(f) +
                    ": is_surface_face " + (mesh.is_surface_face(TetId(t), f) ? "true" : "false"));
        if (mesh.surface_face_count(TetId(t)) != m.surface_faces(t))
            bad("tet " + std::to_string(t) + ": surface_face_count");
        const auto& v = m.tet(t);
        for (int i = 0; i < 4; ++i)
            for (int j = i + 1; j < 4; ++j) {
                const auto a = v[static_cast<std::size_t>(i)], b = v[static_cast<std::size_t>(j)];
                if (mesh.is_surface_edge(Edge(VertexId(a), VertexId(b))) != m.surface_edge(a, b))
                    bad("edge (" + std::to_string(a) + "," + std::to_string(b) +
                        "): is_surface_edge " + (m.surface_edge(a, b) ? "false" : "true"));
            }
    }
    for (std::uint32_t v = 0; v < m.num_vertices(); ++v) {
        if (mesh.vertex_surface_face_count(VertexId(v)) != m.vertex_surface_faces(v))
            bad("vertex " + std::to_string(v) + ": " +
                std::to_string(mesh.vertex_surface_face_count(VertexId(v))) +
                " surface faces, the recount " + std::to_string(m.vertex_surface_faces(v)));
        if (mesh.is_surface_vertex(VertexId(v)) != m.surface_vertex(v))
            bad("vertex " + std::to_string(v) + ": is_surface_vertex");
    }
    if (const std::string e = check_all_invariants(mesh); !e.empty())
        bad("check_all_invariants: " + e);
    // The state is a function of the data alone: a fresh build is the same mesh.
    if (!(mesh == TetMesh::build(mesh.to_data()))) bad("differs from TetMesh::build(to_data())");
    const TetMesh compact = mesh.compacted();
    if (compact.num_tets() != m.num_alive() ||
        compact.num_surface_faces() != m.total_surface_faces())
        bad("compacted() has other tets or another surface");
    // alive_data() (what compacted() builds from, and what the tools save): the alive tets in
    // id order, each corner at the point it had, every point used.
    const MeshData alive = mesh.alive_data();
    const Ids alive_tets = m.alive_tets();
    if (alive.tets.size() != alive_tets.size() || !alive.removed_at.empty())
        bad("alive_data() has " + std::to_string(alive.tets.size()) + " tets for " +
            std::to_string(alive_tets.size()) + " alive");
    std::vector<char> used(alive.points.size(), 0);
    for (std::size_t k = 0; k < alive.tets.size(); ++k)
        for (std::size_t i = 0; i < 4; ++i) {
            const std::uint32_t v = alive.tets[k][i];
            if (v >= alive.points.size() ||
                !(alive.points[v] == c.base().points[m.tet(alive_tets[k])[i]]))
                bad("alive_data(): corner " + std::to_string(i) + " of alive tet " +
                    std::to_string(alive_tets[k]) + " is not at its point");
            used[v] = 1;
        }
    if (std::find(used.begin(), used.end(), 0) != used.end())
        bad("alive_data() keeps a point no alive tet uses");
}

CAUTERY_PROP(Surface, BookkeepingMatchesRecount, 100, ()) {
    const Scenario s = *gen_scenario(true).as("scenario with undos");
    const Carver c = play(s);
    compare_surface(c);
    for (const StepRecord& r : c.log())
        count("steps", r.undo ? "undo" : r.applied ? "applied" : "refused");
}

CAUTERY_PROP(Determinism, SameScenarioSameResult, 40, ()) {
    const Scenario s = *gen_scenario(true).as("scenario with undos");
    // Generation is repeatable: a fresh mesh equals the cached one, bit for bit.
    if (!(make_mesh(s.mesh) == *base_mesh(s.mesh)))
        throw CheckFailure(to_code(s.mesh) + " generated twice differs");
    Carver a = carve_afresh(s.mesh, s.carve);
    Carver b = carve_afresh(s.mesh, s.carve);
    if (!(a.log() == b.log()) || !(a.mesh() == b.mesh()))
        throw CheckFailure("carving " + to_code(s.mesh) + " by " + to_code(s.carve) +
                           " twice differs");
    // c: the same state, rebuilt from its data (only the data carries over).
    Carver c = a;
    c.mutable_mesh() = TetMesh::build(a.mesh().to_data());
    const std::size_t from = a.log().size();
    a.run(s.picks, s.options);
    b.run(s.picks, s.options);
    c.run(s.picks, s.options);
    for (std::size_t i = from; i < a.log().size(); ++i) {
        if (!(a.log()[i] == b.log()[i]) || i >= c.log().size() || !(a.log()[i] == c.log()[i]))
            throw CheckFailure("step " + std::to_string(i - from) +
                               " of the picks differs between " +
                               "two runs or after a rebuild from to_data()");
    }
    if (a.log().size() != b.log().size() || a.log().size() != c.log().size())
        throw CheckFailure("the runs took different numbers of steps");
    if (!(a.mesh() == b.mesh()) || !(a.mesh() == c.mesh()) ||
        !(a.mesh().to_data() == b.mesh().to_data()))
        throw CheckFailure("the final meshes differ");
    count("steps compared", "picks", static_cast<long>(a.log().size() - from));
}

}  // namespace
}  // namespace cautery::props
