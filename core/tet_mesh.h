// The tetrahedral mesh: vertices, tets, face adjacency (the neighbour opposite each vertex of
// each tet), vertex-to-tet incidence, and the surface bookkeeping that removal keeps current.
// Removal marks a tet dead; ids stay stable until compacted() is asked for.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/assert.h"
#include "core/geometry.h"
#include "core/ids.h"
#include "core/mesh_data.h"

namespace cautery {

//! \brief An undirected edge, stored with a < b.
struct Edge {
    VertexId a, b;
    Edge() = default;
    Edge(VertexId u, VertexId v) : a(u < v ? u : v), b(u < v ? v : u) {}
    friend bool operator==(const Edge&, const Edge&) = default;
    friend auto operator<=>(const Edge&, const Edge&) = default;
};

//! \brief Thrown by TetMesh::build when the tets cannot form a mesh with face adjacency.
class MeshBuildError : public std::runtime_error {
   public:
    using std::runtime_error::runtime_error;
};

//! Local numbering: face i of a tet is the face opposite its vertex i.
inline constexpr std::array<std::array<int, 3>, 4> kFaceVertices = {
    {{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}}};

class TetMesh {
   public:
    static constexpr std::int32_t kAlive = -1;

    TetMesh() = default;

    //! \brief Builds adjacency, incidence and surface in O(n) expected time.
    //! Accepts non-manifold input (the validators report it) but throws MeshBuildError for
    //! a vertex index out of range, a repeated vertex in a tet, or a face in more than two tets.
    //! Tets already marked removed in `data.removed_at` (>= 0) start dead.
    static TetMesh build(const MeshData& data);

    [[nodiscard]] std::size_t num_vertices() const { return points_.size(); }
    //! Number of tet ids, dead ones included.
    [[nodiscard]] std::size_t num_tets() const { return removed_at_.size(); }
    [[nodiscard]] std::size_t num_alive_tets() const { return alive_count_; }
    [[nodiscard]] std::size_t num_surface_faces() const { return surface_face_total_; }

    [[nodiscard]] const Point3& point(VertexId v) const {
        CAUTERY_ASSERT(v.value() < points_.size(), "vertex id out of range");
        return points_[v.value()];
    }
    [[nodiscard]] VertexId vertex(TetId t, int i) const {
        CAUTERY_ASSERT(t.value() < num_tets() && i >= 0 && i < 4, "tet id or corner out of range");
        return tet_vertices_[4 * t.value() + i];
    }
    [[nodiscard]] std::array<VertexId, 4> vertices(TetId t) const {
        return {vertex(t, 0), vertex(t, 1), vertex(t, 2), vertex(t, 3)};
    }
    //! \brief Local index (0..3) of v in t, or -1.
    [[nodiscard]] int local_index(TetId t, VertexId v) const {
        for (int i = 0; i < 4; ++i)
            if (vertex(t, i) == v) return i;
        return -1;
    }
    [[nodiscard]] bool contains(TetId t, VertexId v) const { return local_index(t, v) >= 0; }

    [[nodiscard]] bool alive(TetId t) const {
        CAUTERY_ASSERT(t.value() < num_tets(), "tet id out of range");
        return removed_at_[t.value()] == kAlive;
    }
    //! The step stamp given when t was removed, or kAlive.
    [[nodiscard]] std::int32_t removed_at(TetId t) const { return removed_at_[t.value()]; }

    //! \brief The alive tet across face i of t (opposite vertex i), or kNoTet.
    [[nodiscard]] TetId neighbor(TetId t, int i) const {
        const TetId n = raw_neighbor(t, i);
        return (n.valid() && alive(n)) ? n : kNoTet;
    }
    //! \brief The neighbour across face i in the mesh as built, dead or alive.
    [[nodiscard]] TetId raw_neighbor(TetId t, int i) const {
        CAUTERY_ASSERT(t.value() < num_tets() && i >= 0 && i < 4, "tet id or face out of range");
        return neighbors_[4 * t.value() + i];
    }

    //! \brief Every tet built with v as a corner, dead ones included (filter with alive()), in
    //! increasing id order.
    [[nodiscard]] std::span<const TetId> incident_tets(VertexId v) const {
        CAUTERY_ASSERT(v.value() < num_vertices(), "vertex id out of range");
        return {incidence_.data() + incidence_offsets_[v.value()],
                incidence_.data() + incidence_offsets_[v.value() + 1]};
    }
    //! \brief Calls f(TetId) for each alive tet containing v (the star of v).
    template <class F>
    void for_each_star_tet(VertexId v, F&& f) const {
        for (TetId t : incident_tets(v))
            if (alive(t)) f(t);
    }

    // --- surface bookkeeping (a surface face belongs to exactly one alive tet) ---
    [[nodiscard]] bool is_surface_face(TetId t, int i) const { return !neighbor(t, i).valid(); }
    //! Number of faces of alive tet t on the surface (0..4).
    [[nodiscard]] int surface_face_count(TetId t) const {
        int n = 0;
        for (int i = 0; i < 4; ++i) n += is_surface_face(t, i) ? 1 : 0;
        return n;
    }
    //! O(1): the number of surface faces incident to v is kept by remove()/restore().
    [[nodiscard]] bool is_surface_vertex(VertexId v) const {
        return vertex_surface_faces_[v.value()] > 0;
    }
    [[nodiscard]] std::uint32_t vertex_surface_face_count(VertexId v) const {
        return vertex_surface_faces_[v.value()];
    }
    //! True when some surface face contains both ends of e. O(size of the star of e.a).
    [[nodiscard]] bool is_surface_edge(Edge e) const;

    //! \brief Removes alive tet t, stamping it with `step`. \pre alive(t), step >= 0.
    void remove(TetId t, std::int32_t step);
    //! \brief Undoes remove(t). \pre !alive(t).
    void restore(TetId t);

    //! \brief The current mesh as raw arrays; every tet is kept, with removed_at filled in.
    [[nodiscard]] MeshData to_data() const;
    //! \brief Only the alive tets and the vertices they use, renumbered densely.
    [[nodiscard]] MeshData alive_data() const;
    //! \brief Compaction on request: a new mesh of the alive tets only, ids renumbered.
    [[nodiscard]] TetMesh compacted() const { return build(alive_data()); }

    friend bool operator==(const TetMesh&, const TetMesh&) = default;

   private:
    void add_tet_surface(TetId t, int face, int delta);

    std::vector<Point3> points_;
    std::vector<VertexId> tet_vertices_;            // 4 per tet
    std::vector<TetId> neighbors_;                  // 4 per tet, as built
    std::vector<std::int32_t> removed_at_;          // kAlive or the removal stamp
    std::vector<std::uint32_t> incidence_offsets_;  // CSR, num_vertices + 1
    std::vector<TetId> incidence_;
    std::vector<std::uint32_t> vertex_surface_faces_;
    std::size_t alive_count_ = 0;
    std::size_t surface_face_total_ = 0;
};

}  // namespace cautery
