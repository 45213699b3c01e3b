// The gap between the paper's heuristics (and the full solver) and the exact minimum, on carved
// meshes: a cautery tip walks through each mesh; at every singular target the plan sizes are
// compared with solve_exact's proven minimum. Prints histograms, the share of targets where full
// mode finds the minimum, the heuristics' gaps by the size of their plan (what
// SolverOptions::exact_above is chosen from), and what each solve costs (time and exact nodes,
// full mode with and without the exact search for large plans, on the same targets).
//
//   props_gap_report [--steps N] [--seed S] [--bound B] [--above A] [SHAPE|FILE...]
//
// SHAPE is a generator name (liver3970, liver8454, liver9933, cylinder, ...); FILE a mesh in
// data/meshes (cylinder.msh). Default: liver3970 liver8454 liver9933 cylinder.msh.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <string>
#include <vector>

#include "core/classification.h"
#include "core/exact_solver.h"
#include "core/solver.h"
#include "props/carver.h"

namespace {

using namespace cautery;
using namespace cautery::props;

struct Histogram {
    std::map<std::string, int> bins;
    int total = 0;
    void add(const std::string& bin) {
        ++bins[bin];
        ++total;
    }
    void print(const char* title) const {
        std::printf("  %s (%d targets)\n", title, total);
        for (const auto& [bin, n] : bins)
            std::printf("    %-28s %6d  %5.1f%%\n", bin.c_str(), n,
                        total ? 100.0 * n / total : 0.0);
    }
};

std::string gap_bin(const Plan& plan, const ExactResult& exact) {
    if (!exact.complete) return exact.found ? "exact incomplete" : "exact gave up";
    if (!exact.found) return plan.resolved() ? "no set <= bound, plan found" : "no set <= bound";
    if (!plan.resolved()) return "unresolved (min " + std::to_string(exact.tets.size()) + ")";
    const long gap = static_cast<long>(plan.tets.size()) - static_cast<long>(exact.tets.size());
    return "gap " + std::string(gap < 10 ? " " : "") + std::to_string(gap);
}

// A solver's record over the singular targets: how often it meets the minimum, and its cost.
struct Record {
    int minimum_exists = 0, at_minimum = 0;  // targets with a set <= bound; plans of that size
    std::vector<double> us;                  // solve time per singular target
    std::size_t nodes = 0, max_nodes = 0, exact_runs = 0;
    // Exact searches for a resolved plan (exact_above): how many, of which how many found a
    // smaller set, and the most nodes one that found it took.
    std::size_t improving_runs = 0, improved = 0, max_improving_nodes = 0;
    double all_us = 0;  // solve time over every target met (removable ones too)

    void add(const Plan& heuristics, const Plan& plan, const ExactResult& exact, double t_us) {
        us.push_back(t_us);
        nodes += plan.exact_nodes;
        max_nodes = std::max(max_nodes, plan.exact_nodes);
        exact_runs += plan.exact_nodes > 0 ? 1 : 0;
        if (heuristics.resolved() && plan.exact_nodes > 0) {
            ++improving_runs;
            if (plan.strategy == Strategy::exact) {
                ++improved;
                max_improving_nodes = std::max(max_improving_nodes, plan.exact_nodes);
            }
        }
        if (!exact.complete || !exact.found) return;
        ++minimum_exists;
        at_minimum += plan.resolved() && plan.tets.size() == exact.tets.size() ? 1 : 0;
    }
    void print(const char* name) const {
        std::vector<double> s = us;
        std::sort(s.begin(), s.end());
        auto q = [&](double f) {
            return s.empty() ? 0.0
                             : s[std::min(s.size() - 1, static_cast<std::size_t>(f * s.size()))];
        };
        double sum = 0;
        for (double x : s) sum += x;
        std::printf(
            "  %-34s at the minimum %5d / %-5d (%5.1f%%); singular solve us: mean %.1f "
            "p50 %.1f p99 %.1f max %.1f; exact runs %zu, nodes mean %.1f max %zu; every "
            "target's solve, total %.0f us; searches for a smaller set %zu, found %zu (at most "
            "%zu nodes)\n",
            name, at_minimum, minimum_exists,
            minimum_exists ? 100.0 * at_minimum / minimum_exists : 0.0,
            s.empty() ? 0.0 : sum / static_cast<double>(s.size()), q(0.5), q(0.99),
            s.empty() ? 0.0 : s.back(), exact_runs,
            s.empty() ? 0.0 : static_cast<double>(nodes) / static_cast<double>(s.size()), max_nodes,
            all_us, improving_runs, improved, max_improving_nodes);
    }
};

template <class F>
double timed_us(F&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
}

std::size_t parse_count(const char* flag, const char* text, bool zero_ok) {
    char* end = nullptr;
    const unsigned long long v = std::strtoull(text, &end, 10);
    if (end == text || *end != '\0' || (v == 0 && !zero_ok)) {
        std::fprintf(stderr, "props_gap_report: %s '%s': expected a %s integer\n", flag, text,
                     zero_ok ? "non-negative" : "positive");
        std::exit(2);
    }
    return static_cast<std::size_t>(v);
}

}  // namespace

int main(int argc, char** argv) {
    std::size_t steps = 400, seed = 1, bound = 6, above = SolverOptions{}.exact_above;
    std::vector<std::string> shapes;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if ((a == "--steps" || a == "--seed" || a == "--bound" || a == "--above") && i + 1 < argc) {
            const std::size_t v = parse_count(argv[i], argv[i + 1], a == "--above");
            (a == "--steps" ? steps : a == "--seed" ? seed : a == "--bound" ? bound : above) = v;
            ++i;
        } else if (a == "-h" || a == "--help") {
            std::printf(
                "usage: props_gap_report [--steps N] [--seed S] [--bound B] [--above A] "
                "[SHAPE|FILE...]\n");
            return 0;
        } else if (!a.empty() && a[0] == '-') {
            std::fprintf(stderr, "props_gap_report: unknown option '%s' (try --help)\n", a.c_str());
            return 2;
        } else {
            shapes.push_back(a);
        }
    }
    if (shapes.empty()) shapes = {"liver3970", "liver8454", "liver9933", "cylinder.msh"};
    std::printf(
        "props_gap_report: %zu tool steps per mesh, seed %zu, reference exact bound %zu; full "
        "mode as shipped (SolverOptions{}) with exact_above %zu, against exact_above 0\n",
        steps, seed, bound, above);
    try {
        for (const std::string& shape : shapes) {
            const MeshSpec spec = shape.find('.') != std::string::npos
                                      ? MeshSpec::reference(shape)
                                      : MeshSpec::shape(shape, 0, seed);
            Carver c(base_mesh(spec));
            c.context = to_code(spec) + " tool walk, seed " + std::to_string(seed);
            SolverOptions full;  // what a user gets
            full.exact_above = above;
            SolverOptions before = full;  // the exact search only when the heuristics fail
            before.exact_above = 0;
            SolverOptions paper = full;
            paper.mode = SolverMode::paper;
            ExactOptions eo;
            eo.bound = static_cast<int>(bound);
            Histogram paper_gaps, full_gaps, before_gaps;
            Record full_record, before_record;
            std::map<std::string, int> kinds;
            // The heuristics alone: by the size of their plan, targets and those above the minimum.
            std::map<std::size_t, std::pair<int, int>> by_size;
            // As in the paper's tables, a target met again (the tip stays near an unresolved
            // tet) is counted once.
            std::vector<bool> seen(c.mesh().num_tets(), false);
            const auto picks = carve_picks({steps, seed, CarveSpec::Style::tool});
            for (const Pick& p : picks) {
                const auto t = c.choose(p);
                if (!t) break;
                const TetId target(*t);
                const Classification cl = classify(c.mesh(), target);
                const bool first = !seen[*t];
                seen[*t] = true;
                Plan after_plan, before_plan;
                const double after_us =
                    timed_us([&] { after_plan = solve(c.mesh(), target, full); });
                const double before_us =
                    timed_us([&] { before_plan = solve(c.mesh(), target, before); });
                full_record.all_us += after_us;
                before_record.all_us += before_us;
                if (first) ++kinds[to_string(cl.kind)];
                if (first && cl.kind != SingularityKind::none) {
                    const ExactResult exact = solve_exact(c.mesh(), target, eo);
                    paper_gaps.add(gap_bin(solve(c.mesh(), target, paper), exact));
                    full_gaps.add(gap_bin(after_plan, exact));
                    before_gaps.add(gap_bin(before_plan, exact));
                    const Plan h = solve_heuristics(c.mesh(), target, full);
                    full_record.add(h, after_plan, exact, after_us);
                    before_record.add(h, before_plan, exact, before_us);
                    if (h.resolved() && exact.complete && exact.found) {
                        auto& [n, above_min] = by_size[h.tets.size()];
                        ++n;
                        above_min += h.tets.size() > exact.tets.size() ? 1 : 0;
                    }
                }
                c.remove(*t, full);
            }
            c.check_all();
            std::printf("\n%s: %zu tets, %zu alive after the walk\n", shape.c_str(),
                        c.mesh().num_tets(), c.mesh().num_alive_tets());
            for (const auto& [k, n] : kinds) std::printf("  %-24s %6d\n", k.c_str(), n);
            paper_gaps.print("paper mode: plan size - exact minimum");
            before_gaps.print("full mode, exact_above 0: plan size - exact minimum");
            full_gaps.print("full mode: plan size - exact minimum");
            std::printf(
                "  the heuristics' plan size: targets (with a set <= bound), above the "
                "minimum\n");
            for (const auto& [size, counts] : by_size)
                std::printf("    %2zu tets %6d %6d\n", size, counts.first, counts.second);
            before_record.print("full mode, exact_above 0:");
            full_record.print(("full mode, exact_above " + std::to_string(above) + ":").c_str());
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "props_gap_report: %s\n", e.what());
        return 1;
    }
    return 0;
}
