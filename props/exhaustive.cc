// Bounded exhaustive checking (the small-scope hypothesis): for every mesh of the small-mesh
// catalogue (props/small_meshes.h), every state reachable from its start by removals the
// validator accepts (one tet, a set of two or three tets, or a plan of the solver), up to a
// number of removed tets, each state once up to the mesh's symmetries. At every state:
//  - TetMesh::build of the state: its alive count and every vertex's surface faces against the
//    recount;
//  - 3.3.1: is_removable and classify of every alive tet, against remove-and-validate;
//  - 3.3.2: is_removable_set and test_removable_set of every set of two tets, and of every set
//    of three that hangs together through shared vertices (every set of three up to 20 alive
//    tets), against remove-and-validate;
//  - the solver, for every alive tet: the paper mode's and the full mode's plans keep their
//    contract and shape and are removable by the validator; the paper mode's plan matches
//    paper_reference.h (the same set, or for an extended path the same size; on the meshes
//    marked `volumes` also under the volume criterion, the same volume); the minimum removable set
//    among the target's stars is found by this file's own search, judged by the validator (and by
//    plain enumeration where it is small); solve_exact agrees with it whenever it says its search
//    was complete; the full mode's plan is never smaller, and larger by at most kAllowedGap; the
//    same without the locality restriction up to 24 alive tets.
// The validator's verdict on a removal is the conjunction of its verdicts at the corners of the
// removed tets, each a function of the alive tets around that corner only: those are memoized
// (each computed once by check_manifold_after), and every state is also checked whole.
#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "core/exact_solver.h"
#include "core/manifold_validator.h"
#include "core/solver.h"
#include "core/tet_mesh.h"
#include "props/carver.h"
#include "props/judges.h"
#include "props/paper_reference.h"
#include "props/reference_mesh.h"
#include "props/small_meshes.h"

namespace cautery::props {
namespace {

//! How much larger than the minimum the full mode's plan may be, by default (props/README.md,
//! "The gap"): none. Since full mode also runs the exact search for a plan of more than
//! SolverOptions::exact_above tets, its plan is the minimum at every target of the catalogue
//! (the heuristics' plans of 2 and 3 tets are minimal there, and the exact search never runs out
//! of nodes); was 4 before that.
constexpr int kAllowedGap = 0;
//! The searches for minimum sets look this far, like the solver's exact fallback.
constexpr int kBound = 6;
constexpr std::size_t kMaxTets = 128;

// A set of tets of a mesh of at most kMaxTets tets.
struct Mask {
    std::array<std::uint64_t, 2> w{};

    void set(std::uint32_t t) { w[t >> 6] |= std::uint64_t{1} << (t & 63); }
    [[nodiscard]] bool has(std::uint32_t t) const { return (w[t >> 6] >> (t & 63)) & 1; }
    [[nodiscard]] int count() const { return std::popcount(w[0]) + std::popcount(w[1]); }
    [[nodiscard]] bool empty() const { return (w[0] | w[1]) == 0; }
    [[nodiscard]] Mask minus(const Mask& b) const { return {{w[0] & ~b.w[0], w[1] & ~b.w[1]}}; }
    [[nodiscard]] Ids ids() const {
        Ids out;
        for (std::uint32_t k = 0; k < 2; ++k)
            for (std::uint64_t x = w[k]; x; x &= x - 1)
                out.push_back(64 * k + static_cast<std::uint32_t>(std::countr_zero(x)));
        return out;
    }
    static Mask of(const Ids& ids) {
        Mask m;
        for (std::uint32_t t : ids) m.set(t);
        return m;
    }
    friend Mask operator|(const Mask& a, const Mask& b) {
        return {{a.w[0] | b.w[0], a.w[1] | b.w[1]}};
    }
    friend Mask operator&(const Mask& a, const Mask& b) {
        return {{a.w[0] & b.w[0], a.w[1] & b.w[1]}};
    }
    friend bool operator==(const Mask&, const Mask&) = default;
    friend auto operator<=>(const Mask&, const Mask&) = default;
};

struct MaskHash {
    std::size_t operator()(const Mask& m) const {
        return std::hash<std::uint64_t>()(m.w[0] * 0x9E3779B97F4A7C15ull ^
                                          (m.w[1] + 0x632BE59BD9B4E019ull));
    }
};

//! The validator's verdicts on removals from one base mesh, memoized per vertex.
class Judge {
   public:
    explicit Judge(const MeshData& base) : data_(base) {
        data_.removed_at.assign(base.tets.size(), -1);
        for (std::uint32_t t = 0; t < base.tets.size(); ++t)
            for (std::uint32_t v : base.tets[t]) {
                if (v >= star_.size()) star_.resize(v + 1);
                star_[v].set(t);
            }
    }

    [[nodiscard]] const Mask& star(std::uint32_t v) const { return star_[v]; }
    [[nodiscard]] std::size_t validator_runs() const { return runs_; }

    //! The validator's report at the corners of `set`, with `dead` (which holds set) removed.
    ManifoldReport report(const Mask& dead, const Mask& set) {
        ManifoldReport r;
        std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
        for (const Local* l : locals(dead, set)) {
            r.vertices.insert(r.vertices.end(), l->vertex_problems.begin(),
                              l->vertex_problems.end());
            for (const EdgeProblem& e : l->edge_problems)
                if (edges.emplace(e.a, e.b).second) r.edges.push_back(e);
        }
        std::sort(r.edges.begin(), r.edges.end(), [](const EdgeProblem& x, const EdgeProblem& y) {
            return std::pair(x.a, x.b) < std::pair(y.a, y.b);
        });
        return r;
    }
    bool ok(const Mask& dead, const Mask& set) {
        for (const Local* l : locals(dead, set))
            if (!l->ok) return false;
        return true;
    }
    //! The failing vertices and edges (as pairs; a vertex as (v, v)) at the corners of `set`.
    std::vector<std::pair<std::uint32_t, std::uint32_t>> failures(const Mask& dead,
                                                                  const Mask& set) {
        std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
        for (const Local* l : locals(dead, set)) {
            if (!l->vertex_problems.empty()) out.emplace_back(l->vertex, l->vertex);
            for (const EdgeProblem& e : l->edge_problems) out.emplace_back(e.a, e.b);
        }
        return out;
    }

   private:
    struct Local {
        std::uint32_t vertex = 0;
        bool ok = true;
        std::vector<VertexProblem> vertex_problems;
        std::vector<EdgeProblem> edge_problems;  // the bad edges at this vertex
    };
    struct Key {
        std::uint32_t v;
        Mask local;
        friend bool operator==(const Key&, const Key&) = default;
    };
    struct KeyHash {
        std::size_t operator()(const Key& k) const { return MaskHash()(k.local) * 31 + k.v; }
    };

    // The verdicts at the corners of `set`. The verdict at v depends only on which tets around v
    // are alive; those not known yet come from one check_manifold_after of the removal of `set`.
    std::vector<const Local*> locals(const Mask& dead, const Mask& set) {
        std::vector<std::uint32_t> vs;
        for (std::uint32_t t : set.ids())
            for (std::uint32_t v : data_.tets[t]) vs.push_back(v);
        std::sort(vs.begin(), vs.end());
        vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
        std::vector<const Local*> out(vs.size(), nullptr);
        bool missing = false;
        for (std::size_t i = 0; i < vs.size(); ++i) {
            const auto it = memo_.find(Key{vs[i], dead & star_[vs[i]]});
            if (it != memo_.end())
                out[i] = &it->second;
            else
                missing = true;
        }
        if (!missing) return out;
        for (std::uint32_t t = 0; t < data_.tets.size(); ++t)
            data_.removed_at[t] = dead.has(t) ? 0 : -1;
        const ManifoldReport r = check_manifold_after(data_, set.ids());
        ++runs_;
        for (std::size_t i = 0; i < vs.size(); ++i) {
            if (out[i]) continue;
            const std::uint32_t v = vs[i];
            Local& l = memo_[Key{v, dead & star_[v]}];
            l.vertex = v;
            for (const auto& p : r.vertices)
                if (p.vertex == v) l.vertex_problems.push_back(p);
            for (const auto& e : r.edges)
                if (e.a == v || e.b == v) l.edge_problems.push_back(e);
            l.ok = l.vertex_problems.empty() && l.edge_problems.empty();
            out[i] = &l;
        }
        return out;
    }

    MeshData data_;
    std::vector<Mask> star_;
    std::unordered_map<Key, Local, KeyHash> memo_;
    std::size_t runs_ = 0;
};

struct Totals {
    long states = 0, single_checks = 0, set_checks = 0, plans = 0, paper_compared = 0;
    long volume_compared = 0;
    long minima = 0, minima_enumerated = 0, exact_compared = 0, exact_incomplete = 0;
    long minimum_unknown = 0, validator_runs = 0;
    long unrestricted_smaller = 0;  // targets whose minimum needs a tet outside their stars
    long set_repeats = 0, target_repeats = 0;  // (state, set) pairs whose neighbourhood was seen
    std::map<std::string, long> gaps;          // full mode against the minimum
    std::map<std::string, double> phases;      // seconds per part of the check

    void add(const Totals& o);
};

constexpr long Totals::*kCounters[] = {&Totals::states,
                                       &Totals::single_checks,
                                       &Totals::set_checks,
                                       &Totals::plans,
                                       &Totals::paper_compared,
                                       &Totals::volume_compared,
                                       &Totals::unrestricted_smaller,
                                       &Totals::minima,
                                       &Totals::minima_enumerated,
                                       &Totals::exact_compared,
                                       &Totals::exact_incomplete,
                                       &Totals::minimum_unknown,
                                       &Totals::set_repeats,
                                       &Totals::target_repeats,
                                       &Totals::validator_runs};

void Totals::add(const Totals& o) {
    for (long Totals::*c : kCounters) this->*c += o.*c;
    for (const auto& [k, n] : o.gaps) gaps[k] += n;
    for (const auto& [k, n] : o.phases) phases[k] += n;
}

struct RunOptions {
    bool long_run = false;
    bool smoke = false;
    int depth = -1;  // overrides every mesh's depth
    int max_gap = kAllowedGap;
    bool symmetry = true;
    bool keep_going = false;
    std::vector<std::string> only;  // name prefixes
    int shard = 0, shards = 1;
};

class Failure : public std::runtime_error {
   public:
    using std::runtime_error::runtime_error;
};

//! The smallest removable set holding the target (within its stars when restricted), or the
//! proof that there is none of at most kBound tets; `known` is false when the search ran out of
//! nodes.
struct Minimum {
    bool known = true;
    bool found = false;
    int size = 0;
    Mask set;
};

class Explorer {
   public:
    Explorer(const SmallMesh& sm, const RunOptions& opts)
        : sm_(sm), opts_(opts), judge_(sm.mesh), model0_(sm.mesh) {
        if (sm.mesh.tets.size() > kMaxTets)
            throw std::invalid_argument(sm.name + ": more than 128 tets");
        const std::size_t n = sm.mesh.tets.size();
        shares_.assign(n * n, 0);
        for (std::size_t a = 0; a < n; ++a)
            for (std::size_t b = 0; b < n; ++b)
                for (std::uint32_t v : sm.mesh.tets[a])
                    for (std::uint32_t u : sm.mesh.tets[b]) shares_[a * n + b] |= (u == v);
        // N(t): the tets sharing a vertex with t (what 3.3.1 and 3.3.2 read around t, and the
        // validator around its corners); N2(t): those sharing a vertex with N(t) (what the
        // solver reads: the stars of the target's corners and of its candidates' corners).
        near_.assign(n, Mask{});
        for (std::uint32_t a = 0; a < n; ++a)
            for (std::uint32_t b = 0; b < n; ++b)
                if (shares(a, b)) near_[a].set(b);
        near2_.assign(n, Mask{});
        for (std::uint32_t a = 0; a < n; ++a)
            for (std::uint32_t b : near_[a].ids()) near2_[a] = near2_[a] | near_[b];
        if (opts.symmetry) symmetries_ = tet_symmetries(sm.mesh);
        if (symmetries_.empty()) {
            std::vector<std::uint32_t> id(n);
            for (std::uint32_t t = 0; t < n; ++t) id[t] = t;
            symmetries_.push_back(id);
        }
    }

    [[nodiscard]] std::size_t symmetry_count() const { return symmetries_.size(); }
    //! Tets removed beyond the start; kSkip when this run leaves the mesh out.
    [[nodiscard]] int depth() const {
        if (opts_.depth >= 0) return opts_.depth;
#ifdef CAUTERY_PROPS_SANITIZED
        const int normal = sm_.sanitized_depth;
#else
        const int normal = sm_.depth;
#endif
        if (opts_.smoke) return sm_.smoke_depth;
        return opts_.long_run ? sm_.long_depth : normal;
    }

    //! Explores every state; throws Failure at the first problem unless keep_going.
    Totals run(std::vector<std::string>& failures) {
        failures_ = &failures;
        const Mask start = Mask::of(sm_.start_dead);
        const int max_dead =
            std::min<int>(start.count() + depth(), static_cast<int>(sm_.mesh.tets.size()));
        std::vector<std::vector<Mask>> levels(static_cast<std::size_t>(max_dead) + 1);
        std::unordered_set<Mask, MaskHash> seen;
        seen.insert(canonical(start));
        levels[static_cast<std::size_t>(start.count())].push_back(start);
        for (auto& level : levels) {
            for (std::size_t i = 0; i < level.size(); ++i) {
                const Mask dead = level[i];
                for (const Mask& next : check_state(dead)) {
                    if (next.count() > max_dead || !seen.insert(canonical(next)).second) continue;
                    levels[static_cast<std::size_t>(next.count())].push_back(next);
                }
            }
            std::vector<Mask>().swap(level);
        }
        totals_.validator_runs = static_cast<long>(judge_.validator_runs());
        return totals_;
    }

   private:
    bool shares(std::uint32_t a, std::uint32_t b) const {
        return shares_[a * sm_.mesh.tets.size() + b] != 0;
    }

    Mask canonical(const Mask& dead) const {
        Mask best = dead;
        const Ids ids = dead.ids();
        for (const auto& perm : symmetries_) {
            Mask image;
            for (std::uint32_t t : ids) image.set(perm[t]);
            best = std::min(best, image);
        }
        return best;
    }

    MeshData state_data(const Mask& dead) const {
        MeshData d = sm_.mesh;
        d.removed_at.assign(d.tets.size(), -1);
        for (std::uint32_t t : dead.ids()) d.removed_at[t] = 0;
        return d;
    }

    void problem(const std::string& what, const Mask& dead, std::uint32_t target,
                 const SolverOptions& options) {
        std::string msg = sm_.name + ", removed " + ids_text(dead.ids()) + ": " + what +
                          "\nreproducer (the state):\n" +
                          reproducer(state_data(dead), target, options);
        failures_->push_back(msg);
        if (!opts_.keep_going) throw Failure(msg);
    }

    // The smallest removable sets holding `target` among `allowed`, by plain enumeration.
    Minimum enumerated_minimum(const Mask& dead, std::uint32_t target, const Mask& allowed) {
        Ids pool;
        for (std::uint32_t t : allowed.ids())
            if (t != target) pool.push_back(t);
        Minimum out;
        for (int size = 1; size <= kBound; ++size) {
            const std::size_t k = static_cast<std::size_t>(size - 1);
            if (k > pool.size()) break;
            std::vector<char> pick(pool.size(), 0);
            std::fill(pick.begin(), pick.begin() + static_cast<std::ptrdiff_t>(k), 1);
            do {
                Mask s;
                s.set(target);
                for (std::size_t i = 0; i < pool.size(); ++i)
                    if (pick[i]) s.set(pool[i]);
                if (judge_.ok(dead | s, s)) {
                    out.found = true;
                    out.size = size;
                    out.set = s;
                    return out;
                }
            } while (std::prev_permutation(pick.begin(), pick.end()));
        }
        return out;
    }

    // Iterative deepening over sets holding the target: a set the validator rejects at vertex v
    // (edge e) stays rejected until another tet around v (e) goes, so branching on the tets
    // around the failing element with the fewest choices is complete.
    Minimum searched_minimum(const Mask& dead, std::uint32_t target, const Mask& allowed) {
        constexpr long kNodeLimit = 400000;
        long nodes = 0;
        std::unordered_set<Mask, MaskHash> visited;
        Mask found;
        std::function<bool(const Mask&, int)> dfs = [&](const Mask& s, int bound) {
            if (++nodes > kNodeLimit) return false;
            const auto fails = judge_.failures(dead | s, s);
            if (fails.empty()) {
                found = s;
                return true;
            }
            if (s.count() == bound) return false;
            Mask best;
            bool have = false;
            for (const auto& [a, b] : fails) {
                const Mask c = (allowed & judge_.star(a) & judge_.star(b)).minus(s);
                if (!have || c.count() < best.count()) {
                    best = c;
                    have = true;
                }
            }
            for (std::uint32_t t : best.ids()) {
                Mask next = s;
                next.set(t);
                if (!visited.insert(next).second) continue;
                if (dfs(next, bound)) return true;
                if (nodes > kNodeLimit) return false;
            }
            return false;
        };
        Minimum out;
        for (int bound = 1; bound <= kBound; ++bound) {
            visited.clear();
            Mask s;
            s.set(target);
            if (dfs(s, bound)) {
                out.found = true;
                out.size = found.count();
                out.set = found;
                return out;
            }
            if (nodes > kNodeLimit) {
                out.known = false;
                return out;
            }
        }
        return out;
    }

    Minimum minimum(const Mask& dead, std::uint32_t target, bool restrict) {
        Mask allowed;
        for (std::uint32_t t = 0; t < sm_.mesh.tets.size(); ++t)
            if (!dead.has(t)) allowed.set(t);
        if (restrict) {
            Mask around;
            for (std::uint32_t v : sm_.mesh.tets[target]) around = around | judge_.star(v);
            allowed = allowed & around;
        }
        ++totals_.minima;
        const Minimum searched = searched_minimum(dead, target, allowed);
        if (allowed.count() <= 14) {
            ++totals_.minima_enumerated;
            const Minimum listed = enumerated_minimum(dead, target, allowed);
            if (listed.found != searched.found || listed.size != searched.size)
                problem("the minimum search finds " +
                            (searched.found ? std::to_string(searched.size) : std::string("none")) +
                            ", enumeration " +
                            (listed.found ? std::to_string(listed.size) : std::string("none")) +
                            " (a bug of this check)",
                        dead, target, {});
            return listed;
        }
        if (!searched.known) ++totals_.minimum_unknown;
        return searched;
    }

    // solve_exact against the minimum; and its set judged.
    void compare_exact(const Mask& dead, const TetMesh& mesh, std::uint32_t t, bool restrict,
                       const Minimum& min) {
        ExactOptions eo;
        eo.bound = kBound;
        eo.restrict_to_target_vertices = restrict;
        const ExactResult e = solve_exact(mesh, TetId(t), eo);
        SolverOptions shown;
        shown.restrict_to_target_vertices = restrict;
        const std::string what =
            std::string("solve_exact") + (restrict ? "" : " without the restriction") + " of tet " +
            std::to_string(t) + " gives " + (e.found ? ids_text(ids_of(e.tets)) : "nothing") +
            (e.complete ? " (complete)" : " (incomplete)") + "; the minimum is " +
            (min.found ? ids_text(min.set.ids()) : "none of at most 6 tets");
        if (e.found) {
            const Mask s = Mask::of(ids_of(e.tets));
            bool local = true;
            for (std::uint32_t x : s.ids()) local = local && shares(x, t);
            if (!s.has(t) || s.count() != static_cast<int>(e.tets.size()) || s.count() > kBound ||
                (restrict && !local) || !(s & dead).empty())
                problem(what + ": not a set of alive tets holding the target", dead, t, shown);
            if (!judge_.ok(dead | s, s)) problem(what + ": not removable", dead, t, shown);
        }
        if (!e.complete) {
            ++totals_.exact_incomplete;
            return;
        }
        if (!min.known) return;
        ++totals_.exact_compared;
        if (e.found != min.found || (e.found && static_cast<int>(e.tets.size()) != min.size))
            problem(what, dead, t, shown);
    }

    // The paper mode under the volume criterion against the reference: the same outcome, a set
    // of the same volume (sets of equal volume may come in another order), removable.
    void check_volume_criterion(const TetMesh& mesh, const ReferenceMesh& model, const Mask& dead,
                                std::uint32_t t) {
        SolverOptions o;
        o.mode = SolverMode::paper;
        o.criterion = Criterion::volume;
        const Plan plan = solve(mesh, TetId(t), o);
        ++totals_.plans;
        ++totals_.volume_compared;
        if (const std::string why = judge_plan(mesh, model, t, plan, o); !why.empty())
            problem(why, dead, t, o);
        const ReferenceResult ref =
            paper_solve(model, t, o.max_path_depth, true, true, Criterion::volume);
        const Ids got = ids_of(plan.tets);
        bool same = plan.resolved() == ref.found;
        if (same && ref.found) {
            const double want = reference_volume(model, ref.tets);
            same = std::abs(reference_volume(model, got) - want) <= 1e-9 * want;
        }
        if (!same)
            problem("tet " + std::to_string(t) + " (" + ref.singularity +
                        "), volume criterion: the paper mode gives " + to_string(plan.strategy) +
                        " " + ids_text(got) + " (volume " +
                        std::to_string(reference_volume(model, got)) + "), the paper reference " +
                        to_string(ref.strategy) + " " + ids_text(ref.tets) + " (volume " +
                        std::to_string(reference_volume(model, ref.tets)) + ")",
                    dead, t, o);
        if (plan.resolved()) {
            const Mask s = Mask::of(got);
            if (!judge_.ok(dead | s, s))
                problem("the volume-criterion plan " + ids_text(got) + " for tet " +
                            std::to_string(t) + " is not removable",
                        dead, t, o);
        }
    }

    // Adds the seconds since the last call to phase `name`.
    void lap(const char* name) {
        const auto now = std::chrono::steady_clock::now();
        totals_.phases[name] += std::chrono::duration<double>(now - lap_).count();
        lap_ = now;
    }

    std::vector<Mask> check_state(const Mask& dead) {
        ++totals_.states;
        lap_ = std::chrono::steady_clock::now();
        std::vector<Mask> next;
        const MeshData d = state_data(dead);
        if (const ManifoldReport r = check_manifold(d); !r.ok())
            problem("the state is not manifold (a bug of this check):\n" + r.summary(), dead, kNone,
                    {});
        const TetMesh mesh = TetMesh::build(d);
        ReferenceMesh model = model0_;
        for (std::uint32_t t : dead.ids()) model.kill(t, 0);
        Ids alive;
        for (std::uint32_t t = 0; t < d.tets.size(); ++t)
            if (!dead.has(t)) alive.push_back(t);
        // TetMesh::build of a state with removed tets: its counts and surface against the recount.
        if (mesh.num_alive_tets() != alive.size())
            problem("TetMesh::build counts " + std::to_string(mesh.num_alive_tets()) +
                        " alive tets, the state has " + std::to_string(alive.size()),
                    dead, kNone, {});
        for (std::uint32_t v = 0; v < d.points.size(); ++v)
            if (mesh.vertex_surface_face_count(VertexId(v)) != model.vertex_surface_faces(v))
                problem("TetMesh::build gives vertex " + std::to_string(v) + " " +
                            std::to_string(mesh.vertex_surface_face_count(VertexId(v))) +
                            " surface faces, the recount " +
                            std::to_string(model.vertex_surface_faces(v)),
                        dead, kNone, {});
        // alive_data(): the alive tets in order, each corner at its own point.
        {
            const MeshData a = mesh.alive_data();
            bool same = a.tets.size() == alive.size();
            for (std::size_t k = 0; same && k < alive.size(); ++k)
                for (std::size_t i = 0; i < 4; ++i) {
                    const Point3& p = a.points.at(a.tets[k][i]);
                    const Point3& q = d.points[d.tets[alive[k]][i]];
                    same = same && p.x == q.x && p.y == q.y && p.z == q.z;
                }
            if (!same)
                problem("alive_data() does not give the alive tets at their points", dead, kNone,
                        {});
        }
        lap("the state");

        // 3.3.1 and 3.4.1.
        for (std::uint32_t t : alive) {
            Mask s;
            s.set(t);
            auto [seen, fresh] = sets_seen_.try_emplace(Local{s, dead & near_[t]}, false);
            if (!fresh) {
                ++totals_.set_repeats;
            } else {
                const ManifoldReport brute = judge_.report(dead | s, s);
                ++totals_.single_checks;
                std::string why = judge_single_test(mesh, model, t, brute);
                if (why.empty()) why = judge_classification(mesh, model, t, brute);
                if (!why.empty()) problem(why, dead, t, {});
                seen->second = brute.ok();
            }
            if (seen->second) next.push_back(dead | s);
        }
        lap("3.3.1");
        // 3.3.2.
        auto judge_set = [&](const Ids& set) {
            const Mask s = Mask::of(set);
            Mask around;
            for (std::uint32_t t : set) around = around | near_[t];
            auto [seen, fresh] = sets_seen_.try_emplace(Local{s, dead & around}, false);
            if (!fresh) {
                ++totals_.set_repeats;
            } else {
                const ManifoldReport brute = judge_.report(dead | s, s);
                ++totals_.set_checks;
                if (const std::string why = judge_set_test(mesh, set, brute); !why.empty())
                    problem(why, dead, set.front(), {});
                seen->second = brute.ok();
            }
            if (seen->second) next.push_back(dead | s);
        };
        const bool all_triples = alive.size() <= 20;
        for (std::size_t i = 0; i < alive.size(); ++i)
            for (std::size_t j = i + 1; j < alive.size(); ++j) {
                const std::uint32_t a = alive[i], b = alive[j];
                judge_set({a, b});
                for (std::size_t k = j + 1; k < alive.size(); ++k) {
                    const std::uint32_t c = alive[k];
                    const int links = shares(a, b) + shares(a, c) + shares(b, c);
                    if (all_triples || links >= 2) judge_set({a, b, c});
                }
            }
        lap("3.3.2");
        // The solver.
        const SolverOptions paper = [] {
            SolverOptions o;
            o.mode = SolverMode::paper;
            return o;
        }();
        const SolverOptions full;
        for (std::uint32_t t : alive) {
            Mask self;
            self.set(t);
            const bool small = alive.size() <= 24;  // the unrestricted checks read everything
            auto [seen, fresh] =
                targets_seen_.try_emplace(Local{self, small ? dead : dead & near2_[t]});
            if (!fresh) {
                ++totals_.target_repeats;
                for (const Mask& plan : seen->second)
                    if (!plan.empty()) next.push_back(dead | plan);
                continue;
            }
            const Plan pp = solve(mesh, TetId(t), paper);
            const Plan fp = solve(mesh, TetId(t), full);
            for (const auto& [plan, o] : {std::pair{&pp, &paper}, std::pair{&fp, &full}}) {
                ++totals_.plans;
                if (const std::string why = judge_plan(mesh, model, t, *plan, *o); !why.empty())
                    problem(why, dead, t, *o);
                if (!plan->resolved()) continue;
                const Mask s = Mask::of(ids_of(plan->tets));
                if (!judge_.ok(dead | s, s))
                    problem(std::string(o == &paper ? "the paper" : "the full") + "-mode plan " +
                                ids_text(ids_of(plan->tets)) + " (" + to_string(plan->strategy) +
                                ") for tet " + std::to_string(t) + " is not removable:\n" +
                                judge_.report(dead | s, s).summary(),
                            dead, t, *o);
                seen->second[o == &paper ? 0 : 1] = s;
                next.push_back(dead | s);
            }
            // The full mode runs the paper's heuristics and more: never a larger plan.
            if (pp.resolved() && (!fp.resolved() || fp.tets.size() > pp.tets.size()))
                problem("the full mode's plan " + ids_text(ids_of(fp.tets)) + " (" +
                            to_string(fp.strategy) + ") for tet " + std::to_string(t) +
                            " is larger than the paper mode's " + ids_text(ids_of(pp.tets)),
                        dead, t, full);
            lap("plans");
            const ReferenceResult ref = paper_solve(model, t, paper.max_path_depth, true, true);
            ++totals_.paper_compared;
            // The same size and strategy; and the same set, but for an extended path (whose
            // order among equal-sized candidates the paper leaves open): the reference fixes the
            // search's order as core documents it (paper_reference.h).
            if (pp.resolved() != ref.found ||
                (ref.found &&
                 (pp.tets.size() != ref.tets.size() || pp.strategy != ref.strategy ||
                  (ref.strategy != Strategy::extended_path && ids_of(pp.tets) != ref.tets))))
                problem("tet " + std::to_string(t) + " (" + ref.singularity +
                            "): the paper mode gives " + to_string(pp.strategy) + " " +
                            ids_text(ids_of(pp.tets)) + ", the paper reference " +
                            to_string(ref.strategy) + " " + ids_text(ref.tets),
                        dead, t, paper);
            lap("paper reference");
            if (sm_.volumes && ref.strategy != Strategy::single)
                check_volume_criterion(mesh, model, dead, t);
            lap("volume criterion");

            const Minimum min = minimum(dead, t, true);
            lap("minimum");
            compare_exact(dead, mesh, t, true, min);
            lap("solve_exact");
            if (small) {
                const Minimum anywhere = minimum(dead, t, false);
                compare_exact(dead, mesh, t, false, anywhere);
                if (anywhere.known && min.known && min.found &&
                    (!anywhere.found || anywhere.size > min.size))
                    problem(
                        "the unrestricted minimum is larger than the restricted one (a bug "
                        "of this check)",
                        dead, t, {});
                if (anywhere.known && min.known && anywhere.found &&
                    (!min.found || anywhere.size < min.size))
                    ++totals_.unrestricted_smaller;
            }
            lap("unrestricted");
            if (!min.known) continue;
            const int size = static_cast<int>(fp.tets.size());
            std::string gap;
            if (!min.found) {
                gap = fp.resolved() ? "no set of <= 6, plan found" : "no set of <= 6";
                if (fp.resolved() && size <= kBound)
                    problem("the full mode's plan " + ids_text(ids_of(fp.tets)) +
                                " is smaller than the proven minimum (more than 6)",
                            dead, t, full);
            } else if (!fp.resolved()) {
                gap = "unresolved, minimum " + std::to_string(min.size);
                problem("the full mode gives up, yet " + ids_text(min.set.ids()) + " is removable",
                        dead, t, full);
            } else {
                gap = "gap " + std::to_string(size - min.size);
                if (size < min.size)
                    problem("the full mode's plan is smaller than the minimum", dead, t, full);
                if (min.size == 1 && fp.strategy != Strategy::single)
                    problem("the target can go alone, but the full mode's plan is " +
                                ids_text(ids_of(fp.tets)),
                            dead, t, full);
                if (size - min.size > opts_.max_gap)
                    problem("the full mode's plan " + ids_text(ids_of(fp.tets)) + " (" +
                                to_string(fp.strategy) + ") is " + std::to_string(size - min.size) +
                                " tets larger than the minimum " + ids_text(min.set.ids()),
                            dead, t, full);
            }
            ++totals_.gaps[gap];
        }
        return next;
    }

    const SmallMesh& sm_;
    const RunOptions& opts_;
    Judge judge_;
    ReferenceMesh model0_;
    std::vector<char> shares_;
    std::vector<Mask> near_, near2_;
    // What was checked, by the tets checked and the dead tets around them (the answers depend
    // on nothing else): a set's removability; a target's plans (paper, full) as successors.
    struct Local {
        Mask what, dead_around;
        friend bool operator==(const Local&, const Local&) = default;
    };
    struct LocalHash {
        std::size_t operator()(const Local& k) const {
            return MaskHash()(k.what) * 0x100000001B3ull ^ MaskHash()(k.dead_around);
        }
    };
    std::unordered_map<Local, bool, LocalHash> sets_seen_;
    std::unordered_map<Local, std::array<Mask, 2>, LocalHash> targets_seen_;
    std::vector<std::vector<std::uint32_t>> symmetries_;
    Totals totals_;
    std::vector<std::string>* failures_ = nullptr;
    std::chrono::steady_clock::time_point lap_;
};

bool selected(const SmallMesh& sm, std::size_t index, const RunOptions& o) {
    if (o.shards > 1 && static_cast<int>(index % static_cast<std::size_t>(o.shards)) != o.shard)
        return false;
    if (o.only.empty()) return true;
    for (const auto& p : o.only)
        if (sm.name.rfind(p, 0) == 0 || sm.family.rfind(p, 0) == 0) return true;
    return false;
}

int usage(int code) {
    std::printf(
        "Usage: props_exhaustive [--long | --smoke] [--depth N] [--max-gap N] [--no-symmetry] "
        "[--keep-going]\n"
        "                        [--shard I/N] [--list] [NAME-PREFIX...]\n\n"
        "Checks every state of the small meshes reachable by validated removals up to a depth\n"
        "(props/README.md). --long: the deeper depths (and more meshes) of scripts/exhaustive;\n"
        "--smoke: the quick pass (the stars, fans and figures that fail fast; seconds);\n"
        "--depth N: N removed tets beyond the start on every mesh; --max-gap N: how many tets\n"
        "more than the minimum the full mode's plan may hold (default %d); --shard I/N: the\n"
        "meshes whose index is I mod N; names or families select meshes by prefix.\n",
        kAllowedGap);
    return code;
}

int run_main(int argc, char** argv) {
    RunOptions o;
    bool list = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
            return argv[++i];
        };
        if (a == "--long")
            o.long_run = true;
        else if (a == "--smoke")
            o.smoke = true;
        else if (a == "--depth")
            o.depth = std::stoi(value());
        else if (a == "--no-symmetry")
            o.symmetry = false;
        else if (a == "--max-gap")
            o.max_gap = std::stoi(value());
        else if (a == "--keep-going")
            o.keep_going = true;
        else if (a == "--list")
            list = true;
        else if (a == "--shard") {
            const std::string v = value();
            const auto slash = v.find('/');
            if (slash == std::string::npos) throw std::invalid_argument("--shard wants I/N");
            o.shard = std::stoi(v.substr(0, slash));
            o.shards = std::stoi(v.substr(slash + 1));
            if (o.shards < 1 || o.shard < 0 || o.shard >= o.shards)
                throw std::invalid_argument("--shard " + v + ": want 0 <= I < N");
        } else if (a == "-h" || a == "--help")
            return usage(0);
        else if (!a.empty() && a[0] == '-') {
            std::fprintf(stderr, "props_exhaustive: unknown option '%s'\n", a.c_str());
            return usage(2);
        } else
            o.only.push_back(a);
    }
    const auto& catalogue = small_mesh_catalogue();
    Totals all;
    std::vector<std::string> failures;
    std::size_t meshes = 0;
    const auto t0 = std::chrono::steady_clock::now();
    std::printf("%-28s %5s %5s %5s %8s %9s %10s %8s %8s %7s\n", "mesh", "tets", "syms", "depth",
                "states", "3.3.1", "3.3.2", "plans", "minima", "seconds");
    // The quick pass takes the single states first (each made for a case the rest rarely
    // reaches), then the catalogue in its order.
    std::vector<std::size_t> order(catalogue.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    if (o.smoke)
        std::stable_partition(order.begin(), order.end(),
                              [&](std::size_t i) { return catalogue[i].smoke_depth == 0; });
    for (const std::size_t i : order) {
        const SmallMesh& sm = catalogue[i];
        if (!selected(sm, i, o)) continue;
        Explorer ex(sm, o);
        if (ex.depth() == kSkip) continue;
        if (list) {
            std::printf("%-28s %5zu %5zu %5d  %s\n", sm.name.c_str(), sm.mesh.tets.size(),
                        ex.symmetry_count(), ex.depth(), sm.family.c_str());
            continue;
        }
        ++meshes;
        const auto m0 = std::chrono::steady_clock::now();
        Totals t;
        try {
            t = ex.run(failures);
        } catch (const Failure&) {
            break;
        }
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - m0).count();
        std::printf("%-28s %5zu %5zu %5d %8ld %9ld %10ld %8ld %8ld %7.2f\n", sm.name.c_str(),
                    sm.mesh.tets.size(), ex.symmetry_count(), ex.depth(), t.states, t.single_checks,
                    t.set_checks, t.plans, t.minima, s);
        std::fflush(stdout);
        all.add(t);
    }
    if (list) return 0;
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf(
        "\nexhaustive: %zu meshes, %ld distinct states%s; %ld single-tet checks (3.3.1, 3.4.1), "
        "%ld set checks (3.3.2), %ld plans judged, %ld paper-mode plans compared with the "
        "reference (%ld also under the volume criterion), %ld minima (%ld also by enumeration, "
        "%ld beyond the search's node limit; %ld smaller without the restriction), %ld "
        "solve_exact results compared (%ld incomplete); %ld validator runs; %.1f s\n",
        meshes, all.states, o.symmetry ? " (up to symmetry)" : "", all.single_checks,
        all.set_checks, all.plans, all.paper_compared, all.volume_compared, all.minima,
        all.minima_enumerated, all.minimum_unknown, all.unrestricted_smaller, all.exact_compared,
        all.exact_incomplete, all.validator_runs, secs);
    std::printf(
        "(skipped as already checked in the same neighbourhood: %ld (state, set) pairs, %ld "
        "(state, target) pairs)\n",
        all.set_repeats, all.target_repeats);
    std::printf("full mode against the minimum (restricted, allowed gap %d):\n", o.max_gap);
    for (const auto& [k, n] : all.gaps) std::printf("  %-36s %9ld\n", k.c_str(), n);
    std::printf("seconds by part:");
    for (const auto& [k, n] : all.phases) std::printf(" %s %.2f;", k.c_str(), n);
    std::printf("\n");
    if (!failures.empty()) {
        std::printf("\nexhaustive: %zu FAILURES; the first:\n%s\n", failures.size(),
                    failures.front().c_str());
        return 1;
    }
    return 0;
}

}  // namespace
}  // namespace cautery::props

int main(int argc, char** argv) {
    try {
        return cautery::props::run_main(argc, argv);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "props_exhaustive: %s\n", e.what());
        return 2;
    }
}
