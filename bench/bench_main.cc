// cautery_bench: the per-step cost of removing tets with the paper's algorithm, its growth with
// mesh size (Complexity fits), the baselines (a) global brute-force check, (b) local brute-force
// check, (c) bookkeeping only, the exact solver, and mesh build speed and memory per tet.
// Flags of its own (--cautery_*) come first; the rest go to Google Benchmark. See README.md.
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <memory>
#include <new>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "bench/alloc_counter.h"
#include "bench/lattice_mesh.h"
#include "bench/mesh_cache.h"
#include "bench/timing.h"
#include "bench/workload.h"
#include "core/exact_solver.h"
#include "core/manifold_validator.h"
#include "core/removability.h"
#include "core/solver.h"
#include "gen/generators.h"
#include "sim/simulator.h"

namespace cautery::bench {
namespace {

struct Config {
    std::vector<std::string> shapes{"cube", "liver"};
    std::vector<std::size_t> sizes{1000, 10000, 100000, 1000000};
    std::uint64_t seed = 1;
    std::string cache;
    int step_strokes = 256;    //!< strokes of the step benchmark (after the carving strokes)
    int latency_strokes = 64;  //!< of which replayed attempt by attempt
    //! The same in full mode, where an unresolved target can cost a second: fewer strokes
    //! (0: not measured).
    int full_latency_strokes = 16;
    //! The simulator's step budget in the step benchmark (0: none).
    double step_budget_us = sim::kDefaultStepBudgetUs;
    //! Its search quota (0: the whole budget).
    double search_quota_us = sim::kDefaultSearchQuotaUs;
};

// The step budget and search quota of the step benchmark (Config).
double g_step_budget_us = sim::kDefaultStepBudgetUs;
double g_search_quota_us = sim::kDefaultSearchQuotaUs;

[[noreturn]] void usage_error(const std::string& problem) {
    std::fprintf(stderr,
                 "cautery_bench: %s\n"
                 "usage: cautery_bench [--cautery_shapes=cube,liver] "
                 "[--cautery_sizes=1000,10000,100000,1000000]\n"
                 "       [--cautery_seed=N] [--cautery_cache=DIR] [--cautery_step_strokes=N]\n"
                 "       [--cautery_latency_strokes=N]"
                 " [--cautery_full_latency_strokes=N] [--cautery_step_budget_us=N]\n"
                 "       [--cautery_search_quota_us=N]\n"
                 "       [--benchmark_* flags]\n",
                 problem.c_str());
    std::exit(2);
}

std::vector<std::string> split(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream in(s);
    for (std::string item; std::getline(in, item, ',');)
        if (!item.empty()) out.push_back(item);
    return out;
}

std::uint64_t parse_unsigned(const std::string& flag, const std::string& text, std::uint64_t max) {
    if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
        usage_error(flag + ": '" + text + "' is not a non-negative integer");
    errno = 0;
    const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
    if (errno != 0 || v > max) usage_error(flag + ": " + text + " is out of range");
    return v;
}

// Takes the --cautery_* flags out of argv (leaving the others for Google Benchmark).
Config parse_flags(int& argc, char** argv) {
    Config c;
    const auto known = gen::shape_names();
    int kept = 1;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg.rfind("--cautery_", 0) != 0) {
            argv[kept++] = argv[i];
            continue;
        }
        const auto eq = arg.find('=');
        if (eq == std::string::npos) usage_error(arg + ": expected --cautery_NAME=VALUE");
        const std::string name = arg.substr(0, eq);
        const std::string value = arg.substr(eq + 1);
        if (name == "--cautery_shapes") {
            c.shapes = split(value);
            if (c.shapes.empty()) usage_error(name + ": no shape given");
            for (const auto& s : c.shapes)
                if (s != kLatticeShape && std::find(known.begin(), known.end(), s) == known.end())
                    usage_error(name + ": unknown shape '" + s + "' (gen/'s, or " + kLatticeShape +
                                ")");
        } else if (name == "--cautery_sizes") {
            c.sizes.clear();
            for (const auto& s : split(value)) {
                const auto n = parse_unsigned(name, s, gen::kMaxTargetTets);
                if (n == 0) usage_error(name + ": sizes must be positive");
                c.sizes.push_back(n);
            }
            if (c.sizes.empty()) usage_error(name + ": no size given");
            std::sort(c.sizes.begin(), c.sizes.end());
            c.sizes.erase(std::unique(c.sizes.begin(), c.sizes.end()), c.sizes.end());
        } else if (name == "--cautery_seed") {
            c.seed = parse_unsigned(name, value, UINT64_MAX);
        } else if (name == "--cautery_cache") {
            if (value.empty()) usage_error(name + ": empty directory");
            c.cache = value;
        } else if (name == "--cautery_step_budget_us") {
            c.step_budget_us = static_cast<double>(parse_unsigned(name, value, 1000000000));
        } else if (name == "--cautery_search_quota_us") {
            c.search_quota_us = static_cast<double>(parse_unsigned(name, value, 1000000000));
        } else if (name == "--cautery_step_strokes") {
            c.step_strokes = static_cast<int>(parse_unsigned(name, value, 100000));
        } else if (name == "--cautery_latency_strokes") {
            c.latency_strokes = static_cast<int>(parse_unsigned(name, value, 100000));
            if (c.latency_strokes == 0) usage_error(name + ": at least one stroke");
        } else if (name == "--cautery_full_latency_strokes") {
            c.full_latency_strokes = static_cast<int>(parse_unsigned(name, value, 100000));
        } else {
            usage_error("unknown flag " + name);
        }
    }
    argc = kept;
    argv[argc] = nullptr;
    return c;
}

// The workloads, by shape and requested size (the benchmark argument).
std::map<std::pair<std::string, std::int64_t>, std::unique_ptr<Workload>> g_workloads;

Workload& workload(const std::string& shape, std::int64_t size) {
    return *g_workloads.at({shape, size});
}

// A removal stamp that grows across the run (apply_plan wants step >= 0).
std::int32_t g_step = 1;
std::int32_t next_step() {
    if (g_step == INT32_MAX) g_step = 1;
    return g_step++;
}

double percentile(std::vector<double>& v, double p) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())));
    return v[std::min(v.size() - 1, rank == 0 ? 0 : rank - 1)];
}

// What a steady_clock::now() pair costs: per-call timings include it.
double clock_overhead_ns() {
    constexpr int n = 100000;
    const auto t0 = Clock::now();
    for (int i = 0; i < n; ++i) benchmark::DoNotOptimize(Clock::now());
    return seconds_between(t0, Clock::now()) * 1e9 / n;
}

// --- benchmark bodies -----------------------------------------------------------------------

// The mesh size, for the Complexity fit and (as a counter) for the report's x axis.
void finish(benchmark::State& state, const Workload& w) {
    state.SetComplexityN(static_cast<std::int64_t>(w.num_tets()));
    state.counters["tets"] = static_cast<double>(w.num_tets());
}

// How many samples measure() had to retry, or to report as CPU time (see timing.h).
struct Preemption {
    std::size_t samples = 0, retries = 0, cpu_fallbacks = 0;
    void note(const Measurement& m) {
        ++samples;
        retries += static_cast<std::size_t>(m.retries);
        cpu_fallbacks += m.fell_back_to_cpu ? 1 : 0;
    }
    void report(benchmark::State& state) const {
        state.counters["preempted_retries"] = static_cast<double>(retries);
        state.counters["cpu_time_samples"] = static_cast<double>(cpu_fallbacks);
    }
};

// The timed work of one batch, out of line so that callgrind can count exactly what is timed:
// `valgrind --tool=callgrind --toggle-collect='*timed_batch*' cautery_bench ...` (one call per
// batch; divide by the calls of TetMesh::remove, or of solve, for a figure per call).
template <class Work>
[[gnu::noinline]] void timed_batch(Work& work, const std::vector<TetId>& batch) {
    work(batch);
}

// Removal mutates the mesh, so targets are removed a batch at a time: work(batch) is timed,
// undo(batch) restores the mesh (untimed; also before a retry of a preempted batch). The batch
// then counts as batch.size() iterations of equal manual time: the reported time is per call,
// the clock is read twice per batch (not per call), and --benchmark_min_time keeps its meaning.
template <class Work, class Undo>
void batched(benchmark::State& state, const std::vector<std::vector<TetId>>& batches, Work&& work,
             Undo&& undo) {
    std::size_t next = 0, left = 0;
    double per_call = 0;
    Preemption preemption;
    for (auto _ : state) {
        if (left == 0) {
            const auto& batch = batches[next++ % batches.size()];
            const Measurement m = measure([&] { timed_batch(work, batch); }, [&] { undo(batch); });
            undo(batch);
            preemption.note(m);
            per_call = m.seconds / static_cast<double>(batch.size());
            left = batch.size();
        }
        --left;
        state.SetIterationTime(per_call);
    }
    preemption.report(state);
}

// 3.3.1 alone, on every target found (all outcomes). Reads only: plain timing.
void single_test(benchmark::State& state, const std::string& shape) {
    Workload& w = workload(shape, state.range(0));
    const auto& targets = w.probe_targets;
    std::size_t i = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(is_removable(w.mesh, targets[i]));
        if (++i == targets.size()) i = 0;
    }
    finish(state, w);
    state.counters["targets"] = static_cast<double>(targets.size());
}

// The plan vectors of solve_apply must exist before the first batch; sized here once.
void size_for(std::vector<Plan>& plans, std::vector<char>& applied,
              const std::vector<std::vector<TetId>>& batches) {
    std::size_t longest = 0;
    for (const auto& b : batches) longest = std::max(longest, b.size());
    plans.resize(longest);
    applied.assign(longest, 0);
}

// solve + apply_plan per target of one outcome, timed as a caller writes it: `Plan p =
// solve(mesh, t); apply_plan(mesh, p, step);`. The plans are kept for the untimed undo, each
// built in its slot as a local `Plan p` is (solve()'s result initializes plans[i] itself, no
// move: a move-assignment into the slot was ~70 instructions a call that no caller runs), the
// slot's previous plan destroyed first, as the local would be at the end of its scope.
void solve_apply(benchmark::State& state, const std::string& shape, Outcome outcome) {
    Workload& w = workload(shape, state.range(0));
    const auto& batches = w.batches[static_cast<std::size_t>(outcome)];
    std::vector<Plan> plans;
    std::vector<char> applied;
    size_for(plans, applied, batches);
    std::size_t calls = 0, removed = 0, tested = 0;
    batched(
        state, batches,
        [&](const std::vector<TetId>& batch) {
            const std::int32_t step = next_step();
            for (std::size_t i = 0; i < batch.size(); ++i) {
                Plan* slot = &plans[i];
                std::destroy_at(slot);
                try {
                    ::new (static_cast<void*>(slot)) Plan(solve(w.mesh, batch[i]));
                } catch (...) {
                    ::new (static_cast<void*>(slot)) Plan();  // the vector destroys it again
                    throw;
                }
                applied[i] = apply_plan(w.mesh, *slot, step) ? 1 : 0;
            }
        },
        [&](const std::vector<TetId>& batch) {
            for (std::size_t i = batch.size(); i-- > 0;)
                if (applied[i]) {
                    undo_plan(w.mesh, plans[i]);
                    applied[i] = 0;
                }
        });
    // One more pass for the counters (untimed).
    for (const auto& batch : batches) {
        for (TetId t : batch) {
            const Plan plan = solve(w.mesh, t);
            tested += plan.candidates_tested;
            removed += plan.tets.size();
            ++calls;
        }
    }
    finish(state, w);
    state.counters["targets"] = static_cast<double>(w.batch_targets(outcome));
    state.counters["batches"] = static_cast<double>(batches.size());
    state.counters["tets_per_call"] =
        calls ? static_cast<double>(removed) / static_cast<double>(calls) : 0;
    // Set tests (and exact-search nodes) per call: where the time of a singular target goes.
    state.counters["tests_per_call"] =
        calls ? static_cast<double>(tested) / static_cast<double>(calls) : 0;
}

// The exact reference solver on the targets that are not removable alone (it changes nothing;
// passes over fixed groups of targets keep the iteration estimate stable, as calls range from
// microseconds to a second).
void exact_solver(benchmark::State& state, const std::string& shape) {
    Workload& w = workload(shape, state.range(0));
    std::vector<std::vector<TetId>> groups;
    for (std::size_t i = 0; i < w.singular_targets.size(); i += 8)
        groups.emplace_back(w.singular_targets.begin() + static_cast<std::ptrdiff_t>(i),
                            w.singular_targets.begin() + static_cast<std::ptrdiff_t>(std::min(
                                                             i + 8, w.singular_targets.size())));
    std::size_t found = 0, nodes = 0, calls = 0;
    batched(
        state, groups,
        [&](const std::vector<TetId>& group) {
            for (TetId t : group) {
                const ExactResult r = solve_exact(w.mesh, t);
                found += r.found ? 1 : 0;
                nodes += r.nodes;
                ++calls;
            }
        },
        [](const std::vector<TetId>&) {});
    finish(state, w);
    state.counters["targets"] = static_cast<double>(w.singular_targets.size());
    state.counters["found_fraction"] =
        calls ? static_cast<double>(found) / static_cast<double>(calls) : 0;
    state.counters["nodes_per_call"] =
        calls ? static_cast<double>(nodes) / static_cast<double>(calls) : 0;
}

// The step times of one stroke played by the simulator from the carved mesh (then undone). A
// step cannot be undone alone, so a stroke with a preempted step is played again, up to 4 times
// (the run is deterministic: every try must remove the same tets in the same order, checked);
// each step keeps its wall time from the first try in which it was not preempted, else the
// thread CPU time of its last try.
struct StrokeTimes {
    std::vector<double> us;  //!< per step
    sim::RunLog log;         //!< of the first try
    std::size_t retries = 0, cpu_fallbacks = 0;
};

bool same_removals(const sim::RunLog& a, const sim::RunLog& b) {
    if (a.plans.size() != b.plans.size() || a.steps != b.steps) return false;
    for (std::size_t i = 0; i < a.plans.size(); ++i)
        if (a.plans[i].step != b.plans[i].step || a.plans[i].target != b.plans[i].target ||
            a.plans[i].tets != b.plans[i].tets)
            return false;
    return true;
}

StrokeTimes time_stroke(Workload& w, const StrokePath& path, const sim::SimOptions& options) {
    StrokeTimes out;
    std::vector<double> cpu;
    std::vector<char> clean;
    for (int attempt = 0; attempt < 4; ++attempt) {
        StrokeRun run(w, path, options);
        for (std::size_t k = 0;; ++k) {
            bool more = false;
            const TimedRegion r = time_region([&] { more = run.step(); });
            if (run.log().steps == k) break;  // the device's session was over: no step ran
            if (k == out.us.size()) {
                out.us.push_back(0);
                cpu.push_back(0);
                clean.push_back(0);
            }
            if (!clean[k] && !r.preempted) {
                out.us[k] = r.seconds * 1e6;
                clean[k] = 1;
            }
            cpu[k] = std::min(r.cpu_seconds, r.seconds) * 1e6;
            if (!more) break;
        }
        if (attempt == 0)
            out.log = run.log();
        else if (!same_removals(out.log, run.log()))
            throw std::logic_error("a replayed stroke removed different tets: not deterministic");
        run.undo();
        if (std::all_of(clean.begin(), clean.end(), [](char c) { return c != 0; })) break;
        ++out.retries;
    }
    for (std::size_t k = 0; k < out.us.size(); ++k)
        if (!clean[k]) {
            out.us[k] = cpu[k];
            ++out.cpu_fallbacks;
        }
    return out;
}

// sim::Simulator::step(), the code `cautery sim` runs (the near-tip query, the solver's work, the
// plans applied, the tissue contact and force, the cheap invariants), along every stroke of the
// workload, each from the carved mesh and played until nothing is deferred (its drain steps
// included). One repetition is one iteration that plays every stroke once, whatever the number
// of drain steps the budget and quota give (so two settings see the same strokes), and reports
// the mean step as its time; the counters see every step of the run.
void sim_step(benchmark::State& state, const std::string& shape, const SolverOptions& solver) {
    Workload& w = workload(shape, state.range(0));
    sim::SimOptions options = sim_options(w, solver);
    options.step_budget_us = g_step_budget_us;
    options.search_quota_us = g_search_quota_us;
    std::vector<double> step_us;
    // The calibration of the budget's work units: a least-squares line of step time against
    // the step's counted work (sums for the slope).
    double su = 0, st = 0, suu = 0, sut = 0, max_units = 0;
    std::size_t attempts = 0, tets = 0, steps = 0, operations = 0;
    std::size_t retries = 0, fallbacks = 0, over_budget = 0, deferred = 0;
    for (auto _ : state) {
        for (const StrokePath& path : w.strokes) {
            const StrokeTimes stroke = time_stroke(w, path, options);
            const sim::RunLog& log = stroke.log;
            steps += log.steps;
            operations += log.operations.size();
            attempts += log.operations.size() + log.retries;
            tets += log.removed_tets;
            over_budget += log.steps_over_budget;
            deferred += log.deferred;
            retries += stroke.retries;
            fallbacks += stroke.cpu_fallbacks;
            for (std::size_t k = 0; k < stroke.us.size(); ++k) {
                const double us = stroke.us[k];
                const double units =
                    k < log.step_work.size() ? static_cast<double>(log.step_work[k]) : 0;
                su += units;
                st += us;
                suu += units * units;
                sut += units * us;
                max_units = std::max(max_units, units);
                step_us.push_back(us);
            }
        }
        state.SetIterationTime(st * 1e-6 / std::max(1.0, static_cast<double>(step_us.size())));
    }
    finish(state, w);
    state.counters["preempted_retries"] = static_cast<double>(retries);
    state.counters["cpu_time_samples"] = static_cast<double>(fallbacks);
    const double n = static_cast<double>(std::max<std::size_t>(1, steps));
    state.counters["attempts_per_step"] = static_cast<double>(attempts) / n;
    state.counters["operations"] = static_cast<double>(operations);
    state.counters["tets_per_step"] = static_cast<double>(tets) / n;
    state.counters["p50_us"] = percentile(step_us, 0.5);
    state.counters["p99_us"] = percentile(step_us, 0.99);
    state.counters["p999_us"] = percentile(step_us, 0.999);
    state.counters["max_us"] = step_us.empty() ? 0 : step_us.back();
    state.counters["steps"] = static_cast<double>(step_us.size());
    state.counters["steps_over_budget"] = static_cast<double>(over_budget);
    const double k = static_cast<double>(step_us.size());
    const double var = suu - su * su / std::max(1.0, k);
    state.counters["us_per_work_unit"] = var > 0 ? (sut - su * st / k) / var : 0;
    state.counters["work_units_per_step"] = su / std::max(1.0, k);
    state.counters["max_work_units"] = max_units;
    state.counters["budget_units"] = static_cast<double>(sim::budget_units(options.step_budget_us));
    state.counters["deferred"] = static_cast<double>(deferred);
}

// The solver's latency, attempt by attempt: each stroke is played by the simulator (untimed) and
// undone, then the targets of the plans it applied are solved and applied again in the same
// order, each solve() + apply_plan() timed on its own (a preempted one undone and timed again).
// One pass; the manual time is the mean attempt.
void attempt_latency(benchmark::State& state, const std::string& shape,
                     const SolverOptions& options, std::size_t strokes) {
    Workload& w = workload(shape, state.range(0));
    const std::size_t paths = std::min(strokes, w.strokes.size());
    const sim::SimOptions sim = sim_options(w, options);
    std::vector<double> all, alone, singular;
    std::vector<Plan> applied;
    Preemption preemption;
    for (auto _ : state) {
        all.clear();
        alone.clear();
        singular.clear();
        double total = 0;
        for (std::size_t p = 0; p < paths; ++p) {
            std::vector<sim::AppliedPlan> played;
            {
                StrokeRun run(w, w.strokes[p], sim);
                while (run.step()) {
                }
                played = run.log().plans;
                run.undo();
            }
            for (const sim::AppliedPlan& a : played) {
                if (!w.mesh.alive(a.target)) continue;
                Plan plan;
                bool ok = false;
                const Measurement m = measure(
                    [&] {
                        plan = solve(w.mesh, a.target, options);
                        ok = apply_plan(w.mesh, plan, a.step);
                    },
                    [&] {
                        if (ok) undo_plan(w.mesh, plan);
                    });
                preemption.note(m);
                const double us = m.seconds * 1e6;
                total += us;
                all.push_back(us);
                (plan.strategy == Strategy::single ? alone : singular).push_back(us);
                if (ok) applied.push_back(std::move(plan));
            }
            for (auto it = applied.rbegin(); it != applied.rend(); ++it) undo_plan(w.mesh, *it);
            applied.clear();
        }
        state.SetIterationTime(total * 1e-6 /
                               static_cast<double>(std::max<std::size_t>(1, all.size())));
    }
    finish(state, w);
    preemption.report(state);
    const double n = static_cast<double>(std::max<std::size_t>(1, all.size()));
    state.counters["samples"] = static_cast<double>(all.size());
    state.counters["strokes"] = static_cast<double>(paths);
    state.counters["removable_fraction"] = static_cast<double>(alone.size()) / n;
    state.counters["singular_resolved_fraction"] = static_cast<double>(singular.size()) / n;
    state.counters["p50_us"] = percentile(all, 0.5);
    state.counters["p99_us"] = percentile(all, 0.99);
    state.counters["p999_us"] = percentile(all, 0.999);
    state.counters["max_us"] = all.empty() ? 0 : all.back();
    state.counters["removable_p50_us"] = percentile(alone, 0.5);
    state.counters["singular_resolved_p50_us"] = percentile(singular, 0.5);
    state.counters["singular_resolved_p999_us"] = percentile(singular, 0.999);
}

// Baseline (a): stamp the tet removed, then check the whole mesh with the brute-force
// validator (and put it back if that fails): the obvious alternative. A call takes
// milliseconds to seconds, so on a busy machine it is mostly reported as thread CPU time.
void baseline_global(benchmark::State& state, const std::string& shape) {
    Workload& w = workload(shape, state.range(0));
    const auto& batches = w.batches[static_cast<std::size_t>(Outcome::removable)];
    std::size_t b = 0, i = 0, accepted = 0, calls = 0;
    Preemption preemption;
    for (auto _ : state) {
        const TetId t = batches[b][i];
        if (++i == batches[b].size()) i = 0, b = (b + 1) % batches.size();
        bool ok = false;
        const Measurement m = measure(
            [&] {
                w.mesh_data.removed_at[t.value()] = next_step();
                ok = check_manifold(w.mesh_data).ok();
                if (!ok) w.mesh_data.removed_at[t.value()] = TetMesh::kAlive;
            },
            [&] { w.mesh_data.removed_at[t.value()] = TetMesh::kAlive; }, 2);
        w.mesh_data.removed_at[t.value()] = TetMesh::kAlive;
        preemption.note(m);
        accepted += ok ? 1 : 0;
        ++calls;
        state.SetIterationTime(m.seconds);
    }
    finish(state, w);
    preemption.report(state);
    state.counters["accepted_fraction"] =
        calls ? static_cast<double>(accepted) / static_cast<double>(calls) : 0;
}

// The three removal families without a solver: each removable target by `remove(w, t, step)`
// (true when it removed t), restored after its batch, untimed, in the TetMesh and the raw-array
// mirror alike.
template <class Remove>
void remove_each(benchmark::State& state, const std::string& shape, Remove&& remove) {
    Workload& w = workload(shape, state.range(0));
    std::vector<char> done;
    std::size_t removed = 0, calls = 0;
    const auto& batches = w.batches[static_cast<std::size_t>(Outcome::removable)];
    for (const auto& b : batches) done.resize(std::max(done.size(), b.size()));
    batched(
        state, batches,
        [&](const std::vector<TetId>& batch) {
            const std::int32_t step = next_step();
            for (std::size_t i = 0; i < batch.size(); ++i)
                done[i] = remove(w, batch[i], step) ? 1 : 0;
        },
        [&](const std::vector<TetId>& batch) {
            for (std::size_t i = batch.size(); i-- > 0;) {
                ++calls;
                if (!done[i]) continue;
                ++removed;
                w.mesh.restore(batch[i]);
                w.mesh_data.removed_at[batch[i].value()] = TetMesh::kAlive;
                done[i] = 0;
            }
        });
    finish(state, w);
    state.counters["accepted_fraction"] =
        calls ? static_cast<double>(removed) / static_cast<double>(calls) : 0;
}

// Baseline (b): remove, then the independent validator's post-removal check
// (check_manifold_after) on the raw-array mirror.
void baseline_local(benchmark::State& state, const std::string& shape) {
    remove_each(state, shape, [](Workload& w, TetId t, std::int32_t step) {
        return remove_with_check(w.mesh, w.mesh_data, t, step);
    });
}

// Baseline (c), the floor: TetMesh::remove only (bookkeeping, no check), as SOFA carves.
void baseline_floor(benchmark::State& state, const std::string& shape) {
    remove_each(state, shape, [](Workload& w, TetId t, std::int32_t step) {
        w.mesh.remove(t, step);
        return true;
    });
}

// Not a baseline of the issue but the lower bound of a correct removal of a removable tet:
// the 3.3.1 test, then TetMesh::remove, with no Plan (shows what solve + apply_plan add).
void test_then_remove(benchmark::State& state, const std::string& shape) {
    remove_each(state, shape, [](Workload& w, TetId t, std::int32_t step) {
        if (!is_removable(w.mesh, t)) return false;
        w.mesh.remove(t, step);
        return true;
    });
}

// TetMesh::build (adjacency, incidence, surface) from the generated arrays; memory per tet from
// the allocations the build leaves behind.
void mesh_build(benchmark::State& state, const std::string& shape) {
    Workload& w = workload(shape, state.range(0));
    const double tets = static_cast<double>(w.num_tets());
    double live = 0, peak = 0, allocations = 0, malloc_live = 0;
    {
        const struct mallinfo2 before = mallinfo2();
        HeapMeasurement heap;
        auto m = std::make_unique<TetMesh>(TetMesh::build(w.data));
        live = static_cast<double>(heap.live_bytes());
        peak = static_cast<double>(heap.peak_bytes());
        allocations = static_cast<double>(heap.allocations());
        const struct mallinfo2 after = mallinfo2();
        malloc_live = static_cast<double>(after.uordblks + after.hblkhd) -
                      static_cast<double>(before.uordblks + before.hblkhd);
        // The unique_ptr's block holds the TetMesh object itself, so sizeof is counted too.
    }
    std::optional<TetMesh> m;
    for (auto _ : state) {
        m.emplace(TetMesh::build(w.data));
        benchmark::DoNotOptimize(m->num_surface_faces());
        state.PauseTiming();
        m.reset();
        state.ResumeTiming();
    }
    finish(state, w);
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(w.num_tets()));
    state.counters["bytes_per_tet"] = live / tets;
    state.counters["malloc_bytes_per_tet"] = malloc_live / tets;
    state.counters["peak_bytes_per_tet"] = peak / tets;
    state.counters["allocations"] = allocations;
    state.counters["input_bytes_per_tet"] =
        static_cast<double>(w.data.points.size() * sizeof(Point3) +
                            w.data.tets.size() * sizeof(w.data.tets[0])) /
        tets;
    state.counters["vertices_per_tet"] = static_cast<double>(w.data.points.size()) / tets;
}

// --- registration ---------------------------------------------------------------------------

// Registers `name` with one argument per mesh size for which `present` holds, and a Complexity
// fit when there are two sizes or more.
template <class F>
benchmark::internal::Benchmark* add_family(const std::string& name, const Config& c,
                                           const std::string& shape, F&& body,
                                           const std::function<bool(const Workload&)>& present,
                                           benchmark::TimeUnit unit, bool manual) {
    std::vector<std::int64_t> args;
    for (std::size_t size : c.sizes)
        if (present(workload(shape, static_cast<std::int64_t>(size))))
            args.push_back(static_cast<std::int64_t>(size));
    if (args.empty()) return nullptr;
    auto* b = benchmark::RegisterBenchmark(name.c_str(), std::forward<F>(body));
    for (auto a : args) b->Arg(a);
    b->Unit(unit);
    if (manual) b->UseManualTime();
    if (args.size() >= 2) b->Complexity(benchmark::oAuto);
    return b;
}

bool always(const Workload&) { return true; }

void register_all(const Config& c) {
    constexpr std::array<Outcome, kOutcomeCount> outcomes = {
        Outcome::removable,     Outcome::interior,       Outcome::simple_path,
        Outcome::extended_path, Outcome::half_adjacency, Outcome::whole_adjacency,
        Outcome::exact,         Outcome::unresolved};
    auto has_batches = [](Outcome o) {
        return [o](const Workload& w) { return !w.batches[static_cast<std::size_t>(o)].empty(); };
    };
    SolverOptions paper;
    paper.mode = SolverMode::paper;
    struct Mode {
        std::string label;
        SolverOptions options;
        std::size_t strokes;
    };
    const Mode modes[] = {{"", SolverOptions{}, static_cast<std::size_t>(c.full_latency_strokes)},
                          {"_paper", paper, static_cast<std::size_t>(c.latency_strokes)}};
    for (const auto& shape : c.shapes) {
        add_family(
            "single_test/" + shape, c, shape,
            [shape](benchmark::State& s) { single_test(s, shape); },
            [](const Workload& w) { return !w.probe_targets.empty(); }, benchmark::kNanosecond,
            false);
        for (Outcome o : outcomes)
            add_family(
                std::string("solve_apply/") + outcome_name(o) + "/" + shape, c, shape,
                [shape, o](benchmark::State& s) { solve_apply(s, shape, o); }, has_batches(o),
                benchmark::kNanosecond, true);
        add_family(
            "exact_solver/" + shape, c, shape,
            [shape](benchmark::State& s) { exact_solver(s, shape); },
            [](const Workload& w) { return !w.singular_targets.empty(); }, benchmark::kMicrosecond,
            true);
        for (const auto& [label, options, strokes] : modes) {
            // One repetition is one pass over every stroke, in one iteration (the drain steps
            // depend on the budget and quota).
            if (auto* b = add_family(
                    "sim_step" + label + "/" + shape, c, shape,
                    [shape, options = options](benchmark::State& s) {
                        sim_step(s, shape, options);
                    },
                    always, benchmark::kMicrosecond, true))
                b->Iterations(1);
            if (strokes == 0) continue;
            if (auto* b = add_family(
                    "attempt_latency" + label + "/" + shape, c, shape,
                    [shape, options = options, strokes = strokes](benchmark::State& s) {
                        attempt_latency(s, shape, options, strokes);
                    },
                    always, benchmark::kMicrosecond, true))
                b->Iterations(1)->Repetitions(1);  // one pass of distinct attempts is the sample
        }
        add_family(
            "baseline_c_floor/" + shape, c, shape,
            [shape](benchmark::State& s) { baseline_floor(s, shape); },
            has_batches(Outcome::removable), benchmark::kNanosecond, true);
        add_family(
            "test_then_remove/" + shape, c, shape,
            [shape](benchmark::State& s) { test_then_remove(s, shape); },
            has_batches(Outcome::removable), benchmark::kNanosecond, true);
        add_family(
            "baseline_b_local/" + shape, c, shape,
            [shape](benchmark::State& s) { baseline_local(s, shape); },
            has_batches(Outcome::removable), benchmark::kMicrosecond, true);
        add_family(
            "baseline_a_global/" + shape, c, shape,
            [shape](benchmark::State& s) { baseline_global(s, shape); },
            has_batches(Outcome::removable), benchmark::kMillisecond, true);
        add_family(
            "build/" + shape, c, shape, [shape](benchmark::State& s) { mesh_build(s, shape); },
            always, benchmark::kMillisecond, false);
    }
}

}  // namespace
}  // namespace cautery::bench

int main(int argc, char** argv) {
    using namespace cautery::bench;
    Config config = parse_flags(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;

    std::fprintf(stderr, "cautery_bench: seed %llu (replay with --cautery_seed=%llu)\n",
                 static_cast<unsigned long long>(config.seed),
                 static_cast<unsigned long long>(config.seed));
    const std::string cache = cache_directory(config.cache);
    WorkloadOptions options;
    options.seed = config.seed;
    options.step_strokes = config.step_strokes;
    g_step_budget_us = config.step_budget_us;
    g_search_quota_us = config.search_quota_us;
    try {
        for (const auto& shape : config.shapes)
            for (std::size_t size : config.sizes) {
                MeshSpec spec{shape, size, config.seed};
                auto w = std::make_unique<Workload>(
                    make_workload(spec, load_or_generate(spec, cache), options));
                const std::string key = "cautery.mesh." + shape + "." + std::to_string(size);
                std::fprintf(stderr, "cautery_bench: %s: %s\n", key.c_str(), w->describe().c_str());
                benchmark::AddCustomContext(key, w->describe());
                if (w->batches[static_cast<std::size_t>(Outcome::removable)].empty())
                    throw std::runtime_error(key + ": no removable target found");
                g_workloads[{shape, static_cast<std::int64_t>(size)}] = std::move(w);
            }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "cautery_bench: %s\n", e.what());
        return 1;
    }
    benchmark::AddCustomContext("cautery.seed", std::to_string(config.seed));
    benchmark::AddCustomContext("cautery.step_budget_us", std::to_string(config.step_budget_us));
    benchmark::AddCustomContext("cautery.step_budget_units",
                                std::to_string(cautery::sim::budget_units(config.step_budget_us)));
    benchmark::AddCustomContext("cautery.search_quota_us", std::to_string(config.search_quota_us));
    benchmark::AddCustomContext("cautery.cache", cache);
    benchmark::AddCustomContext("cautery.solver",
                                "SolverOptions{} (mode full, cardinality, "
                                "path depth 10, exact bound 6)");
    benchmark::AddCustomContext("cautery.clock_overhead_ns", std::to_string(clock_overhead_ns()));
    register_all(config);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
