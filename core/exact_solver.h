// Beyond the paper: the true minimum-cardinality removable set containing a target, searched
// exhaustively (with pruning) among the tets that contain a vertex of the target. The search is
// an object with an explicit stack (ExactSearch), advanced by a counted node quota at a time, so
// that a real-time caller can spread one search over several steps; solve_exact() runs it to
// the end in one call.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/set_removability.h"
#include "core/tet_list.h"
#include "core/tet_mesh.h"
#include "core/tet_set.h"

namespace cautery {

struct ExactOptions {
    int bound = 6;                            //!< largest set size searched
    std::size_t node_limit = 200000;          //!< search nodes before giving up (in all)
    bool restrict_to_target_vertices = true;  //!< search the stars of the target's vertices only
};

struct ExactResult {
    std::vector<TetId> tets;  //!< a minimum removable set (sorted), empty if none found
    bool found = false;
    //! True when the search finished: `found == false` then proves no set of size <= bound
    //! exists, and `found == true` proves the set is minimum (on a mesh that did not change
    //! while the search ran; see ExactSearch).
    bool complete = false;
    std::size_t nodes = 0;  //!< search nodes counted (at most node_limit + 1)
};

//! \brief The exact search as a resumable object. Iterative deepening on the set size
//! (1..bound); at each node the 3.3.2 set test either accepts the set or names the vertices and
//! edges it leaves singular, and the search branches on the tets around the one with fewest
//! choices (complete: any removable superset must change the removed part of that element's
//! star). Each node is one set test; a node costs about what one set test costs.
//!
//! advance(quota) evaluates at most `quota` nodes and returns; the next call continues where it
//! stopped. Split into any quotas, an unchanged mesh gives exactly the result (and node count)
//! of one call with an unlimited quota, which is what solve_exact() does.
//!
//! The mesh may change between calls (other plans applied): the search then reads the current
//! mesh, never a dead tet (a set holding one is a dead end). A set it finds passed the set test
//! on the mesh at that moment; the caller must still check the plan on the mesh it applies it to
//! (revalidate_plan() in plan.h). `complete` is a proof only when the mesh did not change around
//! the target while the search ran; a caller that changed it and wants a proof starts a new
//! ExactSearch. A target that died stops the search (finished, not found, not complete).
//! \pre mesh is manifold when advance() is called; the mesh outlives the search.
class ExactSearch {
   public:
    ExactSearch(const TetMesh& mesh, TetId target, const ExactOptions& options = {});

    //! \brief Evaluates at most `node_quota` more nodes (0: none). Returns finished().
    bool advance(std::size_t node_quota);
    //! \brief Runs to the end (no quota).
    void run() { (void)advance(static_cast<std::size_t>(-1)); }

    //! True once the search ended: a set found, the bounds exhausted, the node limit reached,
    //! or the target dead.
    [[nodiscard]] bool finished() const { return finished_; }
    //! The outcome; before finished(), `found` and `complete` are false and `nodes` counts the
    //! nodes so far.
    [[nodiscard]] const ExactResult& result() const { return result_; }
    [[nodiscard]] std::size_t nodes() const { return result_.nodes; }
    [[nodiscard]] TetId target() const { return target_; }
    [[nodiscard]] const ExactOptions& options() const { return options_; }

   private:
    // One branching node of the depth-first search: its set and the tets to add next, which are
    // choice_pool_[next, last) (frames are stacked, so their choices are too).
    struct Frame {
        TetSet set;
        std::size_t first = 0, last = 0, next = 0;
    };
    // The sets met in the current bound: an open-addressing hash set that keeps its storage from
    // one bound to the next (a slot is taken when it holds the current epoch).
    class SeenSets {
       public:
        //! Inserts s; false when it was there already.
        bool insert(const TetList& s);
        void clear();

       private:
        void grow();
        std::vector<TetList> slots_;
        std::vector<std::uint32_t> epoch_of_;
        std::uint32_t epoch_ = 1;
        std::size_t count_ = 0;
    };

    bool allowed(TetId t) const;
    bool all_alive(const TetSet& s) const;
    void evaluate(TetSet s);
    void end_bound();
    void finish(bool found);

    const TetMesh& mesh_;
    TetId target_;
    ExactOptions options_;
    std::array<VertexId, 4> target_vertices_;
    ExactResult result_;
    int bound_ = 1;
    bool bound_started_ = false;
    bool hit_limit_ = false;
    bool exhausted_everywhere_ = true;
    bool finished_ = false;
    bool have_pending_ = false;
    TetSet pending_;  // the next node to evaluate, when have_pending_
    std::vector<Frame> stack_;
    std::vector<TetId> choice_pool_;
    SeenSets visited_;
    // evaluate()'s scratch: the set test's findings, the choices of each failing element, which
    // of them are disjoint.
    SetTestResult test_;
    std::vector<std::vector<TetId>> choice_lists_;
    std::vector<bool> picked_;
};

//! \brief Runs an ExactSearch to the end. \pre mesh is manifold and mesh.alive(target).
[[nodiscard]] ExactResult solve_exact(const TetMesh& mesh, TetId target,
                                      const ExactOptions& options = {});

}  // namespace cautery
