// The property tests' own view of a mesh: face pairing, incidence and the surface recomputed
// from the raw MeshData arrays with std::map, sharing no code with TetMesh. The properties use it
// to judge the fast mesh's surface bookkeeping, and to ask the validator about a removal.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "core/manifold_validator.h"
#include "core/mesh_data.h"

namespace cautery::props {

inline constexpr std::uint32_t kNone = 0xffffffffu;

//! \brief Independent adjacency and surface of `base`, with its own alive flags.
//! Face f of a tet is the face opposite its corner f (the order stored in MeshData).
class ReferenceMesh {
   public:
    ReferenceMesh() = default;
    //! \brief Pairs faces by their sorted vertex triples. Tets dead in base.removed_at start
    //! dead. \pre no face in more than two tets, vertex indices in range.
    explicit ReferenceMesh(const MeshData& base);

    [[nodiscard]] std::size_t num_tets() const { return removed_at_.size(); }
    [[nodiscard]] std::size_t num_vertices() const { return topo_->incident.size(); }
    [[nodiscard]] const std::array<std::uint32_t, 4>& tet(std::uint32_t t) const {
        return topo_->tets[t];
    }
    [[nodiscard]] const Point3& point(std::uint32_t v) const { return topo_->points[v]; }
    [[nodiscard]] bool alive(std::uint32_t t) const { return removed_at_[t] < 0; }
    [[nodiscard]] std::int32_t removed_at(std::uint32_t t) const { return removed_at_[t]; }
    void kill(std::uint32_t t, std::int32_t step) { removed_at_[t] = step; }
    void revive(std::uint32_t t) { removed_at_[t] = -1; }
    [[nodiscard]] std::size_t num_alive() const;
    [[nodiscard]] std::vector<std::uint32_t> alive_tets() const;
    [[nodiscard]] const std::vector<std::int32_t>& removed_at() const { return removed_at_; }

    //! The tet across face f of t in the mesh as given (dead or alive), or kNone.
    [[nodiscard]] std::uint32_t across(std::uint32_t t, int f) const {
        return topo_->across[t][static_cast<std::size_t>(f)];
    }
    //! The alive tet across face f of t, or kNone.
    [[nodiscard]] std::uint32_t alive_across(std::uint32_t t, int f) const;
    //! Every tet (dead or alive) with v as a corner, ascending.
    [[nodiscard]] const std::vector<std::uint32_t>& incident(std::uint32_t v) const {
        return topo_->incident[v];
    }
    //! Local index of v in t, or -1.
    [[nodiscard]] int corner(std::uint32_t t, std::uint32_t v) const;
    [[nodiscard]] bool has(std::uint32_t t, std::uint32_t v) const { return corner(t, v) >= 0; }

    // --- the surface: faces of alive tets with no alive tet on the other side ---
    [[nodiscard]] bool surface_face(std::uint32_t t, int f) const;
    [[nodiscard]] int surface_faces(std::uint32_t t) const;
    [[nodiscard]] std::uint32_t vertex_surface_faces(std::uint32_t v) const;
    [[nodiscard]] bool surface_vertex(std::uint32_t v) const { return vertex_surface_faces(v) > 0; }
    [[nodiscard]] bool surface_edge(std::uint32_t a, std::uint32_t b) const;
    [[nodiscard]] std::size_t total_surface_faces() const;

    //! \brief The validator's check after the given tets changed (were removed or restored):
    //! check_manifold_after on the model's own state, which cuts out its region itself.
    [[nodiscard]] ManifoldReport report_after(std::span<const std::uint32_t> changed) const;
    //! \brief Brute force: the same check as if `set` (alive tets) were removed now.
    [[nodiscard]] ManifoldReport report_after_removing(std::span<const std::uint32_t> set) const;
    [[nodiscard]] bool manifold_after_removing(std::span<const std::uint32_t> set) const {
        return report_after_removing(set).ok();
    }

    //! \brief The pieces of `tets` (all containing v) connected through faces that contain v,
    //! each ascending, in the order of their first tet in `tets`.
    [[nodiscard]] std::vector<std::vector<std::uint32_t>> pieces_around(
        std::uint32_t v, std::span<const std::uint32_t> tets) const;

    //! The distinct corners of the given tets, ascending.
    [[nodiscard]] std::vector<std::uint32_t> corners_of(std::span<const std::uint32_t> set) const;
    //! Does t share a corner with u?
    [[nodiscard]] bool touches(std::uint32_t t, std::uint32_t u) const;

   private:
    // The parts that never change are shared between copies (carved states are copied a lot).
    struct Topology {
        std::vector<Point3> points;
        std::vector<std::array<std::uint32_t, 4>> tets;
        std::vector<std::array<std::uint32_t, 4>> across;
        std::vector<std::vector<std::uint32_t>> incident;
    };
    std::shared_ptr<const Topology> topo_;
    std::vector<std::int32_t> removed_at_;
    // The base's tets with removed_at filled in for each check (the validator reads MeshData);
    // shared by the copies, which run one check at a time.
    std::shared_ptr<MeshData> scratch_;
};

}  // namespace cautery::props
