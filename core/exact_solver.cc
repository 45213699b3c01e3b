#include "core/exact_solver.h"

#include <algorithm>
#include <utility>

#include "core/removability.h"

namespace cautery {

ExactSearch::ExactSearch(const TetMesh& mesh, TetId target, const ExactOptions& options)
    : mesh_(mesh), target_(target), options_(options), target_vertices_(mesh.vertices(target)) {}

namespace {

std::uint64_t hash_of(const TetList& s) {
    std::uint64_t h = 0x9E3779B97F4A7C15ULL;
    for (TetId t : s) {
        h = (h ^ t.value()) * 0xFF51AFD7ED558CCDULL;
        h ^= h >> 29;
    }
    return h;
}

}  // namespace

bool ExactSearch::SeenSets::insert(const TetList& s) {
    if (2 * (count_ + 1) > slots_.size()) grow();
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = hash_of(s) & mask;; i = (i + 1) & mask) {
        if (epoch_of_[i] != epoch_) {
            slots_[i] = s;
            epoch_of_[i] = epoch_;
            ++count_;
            return true;
        }
        if (slots_[i] == s) return false;
    }
}

void ExactSearch::SeenSets::clear() {
    count_ = 0;
    if (++epoch_ == 0) {  // wrapped: every stamp is stale, and 0 is never current
        std::fill(epoch_of_.begin(), epoch_of_.end(), 0);
        epoch_ = 1;
    }
}

void ExactSearch::SeenSets::grow() {
    std::vector<TetList> old_slots = std::move(slots_);
    std::vector<std::uint32_t> old_epoch = std::move(epoch_of_);
    const std::size_t n = std::max<std::size_t>(64, 2 * old_slots.size());
    slots_.assign(n, TetList());
    epoch_of_.assign(n, 0);
    count_ = 0;
    for (std::size_t i = 0; i < old_slots.size(); ++i)
        if (old_epoch[i] == epoch_) (void)insert(old_slots[i]);
}

bool ExactSearch::allowed(TetId t) const {
    if (!mesh_.alive(t)) return false;
    if (!options_.restrict_to_target_vertices) return true;
    for (VertexId v : target_vertices_)
        if (mesh_.contains(t, v)) return true;
    return false;
}

bool ExactSearch::all_alive(const TetSet& s) const {
    return std::all_of(s.begin(), s.end(), [&](TetId t) { return mesh_.alive(t); });
}

bool ExactSearch::advance(std::size_t node_quota) {
    if (finished_) return true;
    if (!mesh_.alive(target_)) {
        // The target went with another plan: nothing left to search for.
        finished_ = true;
        stack_.clear();
        choice_pool_.clear();
        visited_.clear();
        return true;
    }
    std::size_t used = 0;
    while (!finished_) {
        if (!bound_started_) {
            if (bound_ > options_.bound) {
                finish(false);
                break;
            }
            visited_.clear();
            stack_.clear();
            choice_pool_.clear();
            hit_limit_ = false;
            pending_ = TetSet();
            pending_.insert(target_);
            have_pending_ = true;
            bound_started_ = true;
        }
        if (have_pending_) {
            if (used == node_quota) return false;
            ++used;
            have_pending_ = false;
            if (++result_.nodes > options_.node_limit) {
                hit_limit_ = true;  // unwind the whole bound, as the recursion did
                stack_.clear();
                choice_pool_.clear();
                end_bound();
                continue;
            }
            evaluate(std::move(pending_));
            continue;
        }
        if (!stack_.empty()) {
            Frame& f = stack_.back();
            while (f.next < f.last) {
                TetSet next = f.set;
                next.insert(choice_pool_[f.next++]);
                if (!visited_.insert(next.tets())) continue;
                pending_ = std::move(next);
                have_pending_ = true;
                break;
            }
            if (!have_pending_) {
                choice_pool_.resize(f.first);
                stack_.pop_back();
            }
            continue;
        }
        end_bound();  // this bound searched to the end without a removable set
    }
    return true;
}

void ExactSearch::evaluate(TetSet s) {
    if (!all_alive(s)) return;  // the mesh changed under the search: a dead end
    if (s.size() == static_cast<std::size_t>(bound_)) {
        if (is_removable_set(mesh_, s.tets())) {
            pending_ = std::move(s);
            finish(true);
        }
        return;
    }
    SetTestResult& test = test_;
    test_removable_set(mesh_, s.tets(), test);
    if (test.removable) {
        pending_ = std::move(s);
        finish(true);
        return;
    }
    // Every failing element must be mended by a tet still to add that contains it (a vertex's
    // link and an edge's fan change only with the tets around them): its choices. Branch on the
    // element with the fewest (the first such, edges before vertices); one with none cannot be
    // mended inside the search space.
    std::vector<std::vector<TetId>>& lists = choice_lists_;
    lists.resize(test.bad_edges.size() + test.bad_vertices.size());
    std::size_t n = 0, best = 0;
    for (const Edge& e : test.bad_edges) {
        std::vector<TetId>& c = lists[n];
        c.clear();
        for (TetId t : mesh_.incident_tets(e.a))
            if (allowed(t) && !s.contains(t) && mesh_.contains(t, e.b)) c.push_back(t);
        if (c.size() < lists[best].size()) best = n;
        ++n;
    }
    for (VertexId v : test.bad_vertices) {
        std::vector<TetId>& c = lists[n];
        c.clear();
        for (TetId t : mesh_.incident_tets(v))
            if (allowed(t) && !s.contains(t)) c.push_back(t);
        if (c.size() < lists[best].size()) best = n;
        ++n;
    }
    if (n == 0 || lists[best].empty()) return;
    auto in = [](const std::vector<TetId>& list, TetId t) {
        return std::find(list.begin(), list.end(), t) != list.end();
    };
    const std::size_t room = static_cast<std::size_t>(bound_) - s.size();  // tets still to add
    const std::vector<TetId>& choices = lists[best];
    const std::size_t first = choice_pool_.size();
    if (room == 1) {
        // The last tet must mend every failing element: only those in every list can succeed
        // (the others would fail their set test; the order, and so the set found, is kept).
        for (TetId t : choices)
            if (std::all_of(lists.begin(), lists.begin() + static_cast<std::ptrdiff_t>(n),
                            [&](const std::vector<TetId>& list) { return in(list, t); }))
                choice_pool_.push_back(t);
        if (choice_pool_.size() == first) return;
    } else {
        // Failing elements with pairwise disjoint choices need a tet each: more than `room`
        // of them and no set within the bound extends this one.
        std::size_t disjoint = 0;
        picked_.assign(n, false);
        for (std::size_t i = 0; i < n; ++i) {
            bool apart = true;
            for (std::size_t j = 0; j < i && apart; ++j) {
                if (!picked_[j]) continue;
                for (TetId t : lists[i])
                    if (in(lists[j], t)) {
                        apart = false;
                        break;
                    }
            }
            picked_[i] = apart;
            disjoint += apart ? 1 : 0;
        }
        if (disjoint > room) return;
        choice_pool_.insert(choice_pool_.end(), choices.begin(), choices.end());
    }
    stack_.push_back(Frame{std::move(s), first, choice_pool_.size(), first});
}

void ExactSearch::end_bound() {
    if (hit_limit_) exhausted_everywhere_ = false;
    bound_started_ = false;
    if (result_.nodes > options_.node_limit)
        finish(false);
    else
        ++bound_;
}

void ExactSearch::finish(bool found) {
    finished_ = true;
    if (found) {
        result_.found = true;
        result_.tets = pending_.tets();
        // Every smaller bound was searched to the end unless the limit cut it short.
        result_.complete = exhausted_everywhere_;
    } else {
        result_.complete = exhausted_everywhere_ && result_.nodes <= options_.node_limit;
    }
    have_pending_ = false;
    stack_.clear();
    choice_pool_.clear();
    visited_.clear();
}

ExactResult solve_exact(const TetMesh& mesh, TetId target, const ExactOptions& options) {
    CAUTERY_ASSERT(mesh.alive(target), "solve_exact() of a dead tet");
    ExactSearch search(mesh, target, options);
    search.run();
    return search.result();
}

}  // namespace cautery
