// Deterministic tetrahedral mesh generators built on TetGen 1.5: test shapes (cube, sphere,
// cylinder, thin sheet, torus, random point hull) and livers re-meshed from the surface of
// data/meshes/liver.msh (compiled into the library, so no data file is needed at run time).
//
// Every mesh is manifold and conformal (TetGen's output for a closed PLC, or the Delaunay
// tetrahedralization of a point set). Tets are positively oriented (signed_volume > 0) and every
// point is used by some tet.
//
// Determinism: the same (shape, target_tets, seed) gives the same MeshData, bit for bit, on the
// same build. The seed only perturbs the input: it moves the surface sample points of the
// analytic shapes within their faces (up to 0.2 of a sample step; flat faces stay exactly flat),
// places a few seeded points inside the liver (its surface is fixed), and draws the point cloud
// of "points". TetGen itself is deterministic.
//
// Each TetGen run happens in a forked child process (Debian's TetGen 1.5.0 crashes on its own
// error path), so a TetGen failure is a std::runtime_error, never an exit or a crash. Calls are
// thread-safe and serialized by one process-wide lock (a child forked while another thread
// allocates can deadlock under the sanitizers' allocators; see detail::generation_lock()).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/mesh_data.h"

namespace cautery::gen {

//! Largest target accepted by generate().
inline constexpr std::size_t kMaxTargetTets = 50'000'000;

//! The liver9933 mesh is refined inside this ball (the paper's mesh 5: fine where the cautery
//! works, coarse elsewhere). The centre is the liver surface vertex with the largest z (the top
//! of the liver, in liver.msh's frame); the ball holds about a third of the liver's volume.
inline constexpr Point3 kLiverRefinedCentre{-1.70672, 2.66369, 2.72858};
inline constexpr double kLiverRefinedRadius = 2.5;
//! Outside the ball the requested size grows linearly to the coarse size over this distance.
inline constexpr double kLiverRefinedTransition = 1.0;

//! Geometry of the fixed shapes, for callers that want to aim at them.
inline constexpr double kCylinderRadius =
    0.25;  //!< axis = z, base at z = 0 (like data/meshes/cylinder.msh)
inline constexpr double kCylinderHeight = 1.0;
inline constexpr double kTorusMajorRadius = 1.0;  //!< around the z axis, centred at the origin
inline constexpr double kTorusMinorRadius = 0.35;
inline constexpr double kSphereRadius = 1.0;  //!< centred at the origin
inline constexpr double kSheetSide = 1.0;  //!< [0,1]^2 x [0, thickness]; thickness from the target

//! \brief cube, sphere, cylinder, sheet, torus, liver, liver3970, liver8454, liver9933, points.
[[nodiscard]] std::vector<std::string> shape_names();

//! \brief The size generate() aims at when target_tets == 0.
//! \throws std::invalid_argument for an unknown shape.
[[nodiscard]] std::size_t default_target(const std::string& shape);

//! \brief Generates a mesh of `shape` with about `target_tets` tetrahedra (0: the shape's
//! default, see default_target()).
//!
//! The count is fitted by re-running TetGen (-pq<ratio>a<volume>Q): the analytic shapes fit one
//! length h that sets both the surface sampling and the volume bound (0.2 h^3), the livers fit
//! the volume bound, liver9933 its fine size, points its point count; secant steps on
//! log(count), and for targets above 40k two cheap pilot runs (target/16, target/4) first.
//! Measured over seeds 1-5: within +-5% from 500 tets up (livers +-2%), and from 200 up within
//! +-12% for the cube, sphere, cylinder, sheet and points; the fit accepts +-8% above 150k.
//! Quality: radius-edge ratio 1.4 for the cube, sheet and livers above ~7000 tets, 2.0 for the
//! curved shapes and smaller livers, coarser only when nothing else reaches a small target.
//! Shapes that cannot reach a tiny target give the closest mesh they can: the torus has at
//! least ~330 tets (its coarsest 6 x 4 lattice), the liver ~680 (its bare surface mesh, no
//! quality bound) and nothing between ~700 and ~2000 (its quality-bounded meshes start there),
//! liver9933 ~800, the sheet 50-60 (the 1 x 1 x 1.6 box; its edge is capped at 1, past which
//! the count grows again).
//!
//! Shapes:
//!  - cube: [0,1]^3.  sphere: a cube-sphere surface of radius 1.  cylinder: radius 0.25, height 1.
//!  - sheet: [0,1]^2 x [0,t], t = 1.6 h: two tets thick (a shortest edge path from the bottom
//!    face to the top face has two edges; see mean_edge_hops_across()). t shrinks with the
//!    target (0.15 at 3000 tets, 0.08 at 10k, 0.007 at 1M).
//!  - torus: radii 1 and 0.35 (genus 1).
//!  - points: Delaunay tetrahedralization of seeded uniform points in [0,1]^3 (their convex
//!    hull); the point count is fitted to the target.
//!  - liver: the liver surface re-meshed uniformly to the target (default 3970).
//!  - liver3970, liver8454: the same with those defaults (the paper's meshes 3 and 4);
//!    generate("liver3970", 0, s) == generate("liver", 3970, s).
//!  - liver9933: locally refined liver (the paper's mesh 5), fine inside the ball
//!    (kLiverRefinedCentre, kLiverRefinedRadius), coarse elsewhere; default 9933 tets, 70% of them
//!    inside the ball (32% of the volume; tets there are 5x smaller on average). A nonzero
//!    target refines the ball further.
//!
//! \throws std::invalid_argument for an unknown shape (the message lists the known ones) or a
//! target above kMaxTargetTets. \throws std::runtime_error when TetGen fails (or crashes).
[[nodiscard]] MeshData generate(const std::string& shape, std::size_t target_tets,
                                std::uint64_t seed);

//! \brief A triangulated closed surface.
struct Surface {
    std::vector<Point3> points;
    std::vector<std::array<std::uint32_t, 3>>
        triangles;  //!< outward (counter-clockwise seen from outside)
};

//! \brief The liver surface the liver shapes are meshed from: the 140 vertices and 276 boundary
//! triangles of data/meshes/liver.msh.
[[nodiscard]] Surface liver_surface();

//! \brief Thickness of a mesh along the z axis in tetrahedra: the average number of tets that a
//! line parallel to z crosses, over `lines` seeded lines through [x0,x1] x [y0,y1]. Brute force
//! (every tet tested against every line); meant for measurements and tests.
[[nodiscard]] double mean_tets_crossed(const MeshData& mesh, double x0, double x1, double y0,
                                       double y1, std::size_t lines, std::uint64_t seed);

//! \brief Thickness of a mesh along z in edges: the mean number of mesh edges on a shortest path
//! from a vertex of its bottom face (z == min z, with x and y in [x0,x1] x [y0,y1]) to a vertex
//! of its top face (z == max z). A single layer of tets between the faces gives 1.
[[nodiscard]] double mean_edge_hops_across(const MeshData& mesh, double x0, double x1, double y0,
                                           double y1);

}  // namespace cautery::gen
