// A removal plan: what a solve returns and what apply_plan() carries out, all or nothing.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/classification.h"
#include "core/tet_mesh.h"

namespace cautery {

//! How a plan was found. The first five are the paper's; `exact` is the bounded exhaustive
//! search used as a fallback (beyond the paper).
enum class Strategy {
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
    TetId target = kNoTet;
    std::vector<TetId> tets;  //!< contains target unless unresolved; sorted by id
    Classification classification;
    Strategy strategy = Strategy::unresolved;
    std::size_t candidates_tested = 0;  //!< set tests run while solving

    [[nodiscard]] bool resolved() const { return strategy != Strategy::unresolved; }
};

//! \brief Removes every tet of a resolved plan, stamping them with `step`; all or nothing.
//! Returns false and leaves the mesh unchanged when the plan is unresolved or stale (a tet
//! already dead, or listed twice).
bool apply_plan(TetMesh& mesh, const Plan& plan, std::int32_t step);

//! \brief Restores the tets of a plan applied last. \pre the plan's tets are dead.
void undo_plan(TetMesh& mesh, const Plan& plan);

}  // namespace cautery
