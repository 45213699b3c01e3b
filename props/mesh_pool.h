// Where the property tests get their meshes: hand-built grids (testkit), TetGen meshes from gen/
// (cached per shape, size and seed, since TetGen runs cost milliseconds each), the manifold
// reference meshes of data/meshes, and the small stars of props/small_meshes.h (inner vertices
// and edges at the smallest sizes). Each base mesh is checked manifold and conformal once.
#pragma once

#include <cstdint>
#include <memory>
#include <ostream>
#include <string>

#include "core/mesh_data.h"

namespace cautery::props {

//! \brief A recipe for a base mesh; small values make small meshes (shrinking ends there).
struct MeshSpec {
    enum class Kind { grid, shape, reference, small };
    Kind kind = Kind::grid;
    int nx = 1, ny = 1, nz = 1;  //!< grid: cells per axis (6 tets per cell)
    //! shape: a gen::shape_names() entry; reference: a file; small: a small_meshes.h name
    std::string name;
    std::size_t target = 0;  //!< shape: the tet count asked of gen::generate
    std::uint64_t seed = 0;  //!< shape: gen's seed

    static MeshSpec grid(int x, int y, int z) { return {Kind::grid, x, y, z, {}, 0, 0}; }
    static MeshSpec shape(std::string n, std::size_t tets, std::uint64_t s) {
        return {Kind::shape, 1, 1, 1, std::move(n), tets, s};
    }
    static MeshSpec reference(std::string file) {
        return {Kind::reference, 1, 1, 1, std::move(file), 0, 0};
    }
    //! A geometric mesh of the small-mesh catalogue (stars of inner vertices and edges).
    static MeshSpec small(std::string name) {
        return {Kind::small, 1, 1, 1, std::move(name), 0, 0};
    }
    friend bool operator==(const MeshSpec&, const MeshSpec&) = default;
};

//! A pasteable C++ expression, e.g. `MeshSpec::shape("torus", 500, 2)`.
std::string to_code(const MeshSpec& spec);
void showValue(const MeshSpec& spec, std::ostream& os);

//! The manifold meshes of data/meshes used as bases (the non-manifold ones are not).
inline constexpr const char* kReferenceFiles[] = {"single_tetra.msh", "msh4_cube.msh",
                                                  "cube_low_res.msh", "liver.msh", "cylinder.msh"};

//! \brief The mesh of `spec`, built once per process and shared. Throws std::runtime_error
//! naming the spec when the mesh cannot be made or is not manifold and conformal.
[[nodiscard]] std::shared_ptr<const MeshData> base_mesh(const MeshSpec& spec);

//! \brief The same, built afresh every time (no cache), for determinism checks.
[[nodiscard]] MeshData make_mesh(const MeshSpec& spec);

//! Path of a file in data/meshes.
[[nodiscard]] std::string data_mesh_path(const std::string& file);

}  // namespace cautery::props
