#include "core/exact_solver.h"

#include <algorithm>
#include <set>

#include "core/removability.h"
#include "core/tet_set.h"

namespace cautery {

namespace {

// Any removable superset of S must change the removed part of the star of each element that
// S leaves singular (that element's state depends on nothing else). So branching on the
// tets around one failing vertex or edge is complete; we pick the element with fewest choices.
class ExactSearch {
   public:
    ExactSearch(const TetMesh& mesh, TetId target, const ExactOptions& options)
        : mesh_(mesh),
          target_(target),
          options_(options),
          target_vertices_(mesh.vertices(target)) {}

    ExactResult run() {
        ExactResult result;
        bool exhausted_everywhere = true;
        for (int bound = 1; bound <= options_.bound; ++bound) {
            visited_.clear();
            hit_limit_ = false;
            TetSet start;
            start.insert(target_);
            if (search(start, static_cast<std::size_t>(bound))) {
                result.found = true;
                result.tets = found_.tets();
                // Every smaller bound was searched to the end unless the limit cut it short.
                result.complete = exhausted_everywhere;
                break;
            }
            if (hit_limit_) exhausted_everywhere = false;
            if (nodes_ > options_.node_limit) break;
        }
        if (!result.found) result.complete = exhausted_everywhere && nodes_ <= options_.node_limit;
        result.nodes = nodes_;
        return result;
    }

   private:
    bool allowed(TetId t) const {
        if (!mesh_.alive(t)) return false;
        if (!options_.restrict_to_target_vertices) return true;
        for (VertexId v : target_vertices_)
            if (mesh_.contains(t, v)) return true;
        return false;
    }

    std::vector<TetId> choices_for_edge(Edge e, const TetSet& s) const {
        std::vector<TetId> c;
        for (TetId t : mesh_.incident_tets(e.a))
            if (allowed(t) && !s.contains(t) && mesh_.contains(t, e.b)) c.push_back(t);
        return c;
    }
    std::vector<TetId> choices_for_vertex(VertexId v, const TetSet& s) const {
        std::vector<TetId> c;
        for (TetId t : mesh_.incident_tets(v))
            if (allowed(t) && !s.contains(t)) c.push_back(t);
        return c;
    }

    bool search(const TetSet& s, std::size_t bound) {
        if (++nodes_ > options_.node_limit) {
            hit_limit_ = true;
            return false;
        }
        if (s.size() == bound) {
            if (is_removable_set(mesh_, s.tets())) {
                found_ = s;
                return true;
            }
            return false;
        }
        const SetTestResult test = test_removable_set(mesh_, s.tets());
        if (test.removable) {
            found_ = s;
            return true;
        }
        // Fewest choices first; an element with none cannot be mended inside the search space.
        std::vector<TetId> best_choices;
        bool have = false;
        auto consider = [&](std::vector<TetId> c) {
            if (!have || c.size() < best_choices.size()) {
                best_choices = std::move(c);
                have = true;
            }
        };
        for (const Edge& e : test.bad_edges) consider(choices_for_edge(e, s));
        for (VertexId v : test.bad_vertices) consider(choices_for_vertex(v, s));
        for (TetId t : best_choices) {
            TetSet next = s;
            next.insert(t);
            if (!visited_.insert(next.tets()).second) continue;
            if (search(next, bound)) return true;
            if (hit_limit_) return false;
        }
        return false;
    }

    const TetMesh& mesh_;
    TetId target_;
    ExactOptions options_;
    std::array<VertexId, 4> target_vertices_;
    std::set<std::vector<TetId>> visited_;
    TetSet found_;
    std::size_t nodes_ = 0;
    bool hit_limit_ = false;
};

}  // namespace

ExactResult solve_exact(const TetMesh& mesh, TetId target, const ExactOptions& options) {
    CAUTERY_ASSERT(mesh.alive(target), "solve_exact() of a dead tet");
    return ExactSearch(mesh, target, options).run();
}

}  // namespace cautery
