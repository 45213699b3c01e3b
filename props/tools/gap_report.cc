// The gap between the paper's heuristics (and the full solver) and the exact minimum, on carved
// livers: a cautery tip walks through each mesh; at every singular target the plan sizes are
// compared with solve_exact's proven minimum. Prints histograms for docs and the props note.
//
//   props_gap_report [--steps N] [--seed S] [--bound B] [SHAPE...]   (default: the four livers)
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

std::size_t parse_count(const char* flag, const char* text) {
    char* end = nullptr;
    const unsigned long long v = std::strtoull(text, &end, 10);
    if (end == text || *end != '\0' || v == 0) {
        std::fprintf(stderr, "props_gap_report: %s '%s': expected a positive integer\n", flag,
                     text);
        std::exit(2);
    }
    return static_cast<std::size_t>(v);
}

}  // namespace

int main(int argc, char** argv) {
    std::size_t steps = 400, seed = 1, bound = 6;
    std::vector<std::string> shapes;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if ((a == "--steps" || a == "--seed" || a == "--bound") && i + 1 < argc) {
            const std::size_t v = parse_count(argv[i], argv[i + 1]);
            (a == "--steps" ? steps : a == "--seed" ? seed : bound) = v;
            ++i;
        } else if (a == "-h" || a == "--help") {
            std::printf("usage: props_gap_report [--steps N] [--seed S] [--bound B] [SHAPE...]\n");
            return 0;
        } else if (!a.empty() && a[0] == '-') {
            std::fprintf(stderr, "props_gap_report: unknown option '%s' (try --help)\n", a.c_str());
            return 2;
        } else {
            shapes.push_back(a);
        }
    }
    if (shapes.empty()) shapes = {"liver", "liver3970", "liver8454", "liver9933"};
    std::printf("props_gap_report: %zu tool steps per mesh, seed %zu, exact bound %zu\n", steps,
                seed, bound);
    try {
        for (const std::string& shape : shapes) {
            const MeshSpec spec = MeshSpec::shape(shape, 0, seed);
            Carver c(base_mesh(spec));
            c.context = to_code(spec) + " tool walk, seed " + std::to_string(seed);
            SolverOptions full;
            full.exact_node_limit = 20000;
            SolverOptions paper = full;
            paper.mode = SolverMode::paper;
            ExactOptions eo;
            eo.bound = static_cast<int>(bound);
            Histogram paper_gaps, full_gaps;
            std::map<std::string, int> kinds;
            // As in the paper's tables, a target met again (the tip stays near an unresolved
            // tet) is counted once.
            std::vector<bool> seen(c.mesh().num_tets(), false);
            const auto picks = carve_picks({steps, seed, CarveSpec::Style::tool});
            for (const Pick& p : picks) {
                const auto t = c.choose(p);
                if (!t) break;
                const Classification cl = classify(c.mesh(), TetId(*t));
                const bool first = !seen[*t];
                seen[*t] = true;
                if (first) ++kinds[to_string(cl.kind)];
                if (first && cl.kind != SingularityKind::none) {
                    const ExactResult exact = solve_exact(c.mesh(), TetId(*t), eo);
                    paper_gaps.add(gap_bin(solve(c.mesh(), TetId(*t), paper), exact));
                    full_gaps.add(gap_bin(solve(c.mesh(), TetId(*t), full), exact));
                }
                c.remove(*t, full);
            }
            c.check_all();
            std::printf("\n%s: %zu tets, %zu alive after the walk\n", shape.c_str(),
                        c.mesh().num_tets(), c.mesh().num_alive_tets());
            for (const auto& [k, n] : kinds) std::printf("  %-24s %6d\n", k.c_str(), n);
            paper_gaps.print("paper mode: plan size - exact minimum");
            full_gaps.print("full mode: plan size - exact minimum");
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "props_gap_report: %s\n", e.what());
        return 1;
    }
    return 0;
}
