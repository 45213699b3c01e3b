// The verdicts the property tests and the exhaustive check share: each takes what the fast path
// answered and what the independent checkers found (the validator's report of the same removal,
// the surface recounted by ReferenceMesh) and returns what is wrong, or "" when nothing is.
// The caller decides how the validator's report is made (a region check after a real or a
// hypothetical removal) and what to do with a verdict.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/manifold_validator.h"
#include "core/plan.h"
#include "core/solver.h"
#include "core/tet_mesh.h"
#include "props/reference_mesh.h"

namespace cautery::props {

using Ids = std::vector<std::uint32_t>;

[[nodiscard]] Ids ids_of(const std::vector<TetId>& tets);
[[nodiscard]] std::vector<TetId> tet_ids(const Ids& ids);
//! "{1, 2, 3}"
[[nodiscard]] std::string ids_text(const Ids& ids);

//! \brief 3.3.1: is_removable(mesh, t) against `brute`, the validator's report of the mesh after
//! removing t alone.
[[nodiscard]] std::string judge_single_test(const TetMesh& mesh, const ReferenceMesh& m,
                                            std::uint32_t t, const ManifoldReport& brute);

//! \brief 3.3.2: is_removable_set and test_removable_set on `set` (sorted, alive) against
//! `brute`, the validator's report after removing the set: the same verdict, the same bad
//! edges, and every vertex the set test rejects has a broken link (a pinch shows up as a bad
//! edge, so the converse need not hold).
[[nodiscard]] std::string judge_set_test(const TetMesh& mesh, const Ids& set,
                                         const ManifoldReport& brute);

//! \brief 3.4.1: classify(mesh, t) names what `brute` (the report after removing t alone) finds
//! broken, by the number of faces of t on the surface `m` recounts.
[[nodiscard]] std::string judge_classification(const TetMesh& mesh, const ReferenceMesh& m,
                                               std::uint32_t t, const ManifoldReport& brute);

//! \brief A plan's contract and shape, in the model `m` of the mesh it was made for: the target
//! and its classification; resolved: holds the target, sorted, alive, local when restricted,
//! no exact search in paper mode, no extended path when they are off; a single plan is one tet;
//! a simple path for a vertex singularity lies in its star, is connected around the vertex,
//! reaches the surface there and is at most max_path_depth long; a fan plan lies around the
//! singular edge; unresolved: empty. Removability is the caller's to judge.
[[nodiscard]] std::string judge_plan(const TetMesh& mesh, const ReferenceMesh& m,
                                     std::uint32_t target, const Plan& plan,
                                     const SolverOptions& options);

}  // namespace cautery::props
