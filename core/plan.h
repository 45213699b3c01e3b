// A removal plan: what a solve returns and what apply_plan() carries out, all or nothing.
#pragma once

#include <cstdint>
#include <string>

#include "core/classification.h"
#include "core/tet_list.h"
#include "core/tet_mesh.h"

namespace cautery {

//! How a plan was found. The first five are the paper's; `exact` is the bounded exhaustive
//! search used as a fallback (beyond the paper).
enum class Strategy : std::uint8_t {
    single,           //!< the target alone (3.3.1)
    simple_path,      //!< a path to the surface around the singular vertex (3.4.2)
    extended_path,    //!< such a path plus one component of a split vertex star (3.4.2)
    half_adjacency,   //!< one side of the fan around the singular edge (3.4.3)
    whole_adjacency,  //!< the whole fan around the singular edge (3.4.3)
    exact,            //!< the exact reference solver's minimum set
    unresolved,       //!< nothing found: the plan is empty
};

[[nodiscard]] const char* to_string(Strategy s);

struct Plan {
    //! Every member from its initializer below. (User-provided: with the implicit constructor
    //! gcc zeroed the whole object with a rep stos before storing the initializers, about a
    //! third of a removable solve's instructions above its 3.3.1 test.)
    Plan() noexcept {}
    TetId target = kNoTet;
    Strategy strategy = Strategy::unresolved;
    //! The heuristics stopped at SolverOptions::max_set_tests or max_work with candidates left
    //! untested (or their search not walked to the end).
    bool cut_short = false;
    //! Contains target unless unresolved; sorted by id. Held inline up to TetList::kInline
    //! tets: a solve allocates nothing for them.
    TetList tets;
    Classification classification;
    //! Work done: the set tests the heuristics ran plus the exact search's nodes.
    std::size_t candidates_tested = 0;
    std::size_t exact_nodes = 0;  //!< of which exact-search nodes (adopt_exact() adds them)
    //! The same work in the units of core/work_units.h (set tests by their size, 3.4.2's walk,
    //! exact nodes).
    std::size_t work = 0;

    [[nodiscard]] bool resolved() const { return strategy != Strategy::unresolved; }
};

//! \brief Removes every tet of a resolved plan, stamping them with `step`; all or nothing.
//! Returns false and leaves the mesh unchanged when the plan is unresolved or stale (a tet
//! already dead, or listed twice).
bool apply_plan(TetMesh& mesh, const Plan& plan, std::int32_t step);

//! \brief Is the plan still good on the mesh as it is now (other plans may have been applied
//! since it was found)? True when it is resolved, its tets are distinct, alive and include the
//! target, and the 3.3.2 set test passes on them: then apply_plan() keeps the mesh manifold.
//! Costs one set test. \pre the mesh is manifold.
[[nodiscard]] bool revalidate_plan(const TetMesh& mesh, const Plan& plan);

//! \brief Restores the tets of a plan applied last. \pre the plan's tets are dead.
void undo_plan(TetMesh& mesh, const Plan& plan);

}  // namespace cautery
