#include "sim/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace cautery::sim {

namespace {

Fraction ratio(std::size_t num, std::size_t den) {
    if (den == 0) return std::nullopt;
    return static_cast<double>(num) / static_cast<double>(den);
}

std::optional<double> mean(std::size_t sum, std::size_t count) {
    if (count == 0) return std::nullopt;
    return static_cast<double>(sum) / static_cast<double>(count);
}

//! Nearest-rank percentile of sorted values.
std::optional<double> percentile(const std::vector<double>& sorted, double p) {
    if (sorted.empty()) return std::nullopt;
    const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(sorted.size())));
    return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

Report::Tail tail(std::vector<double> times) {
    std::sort(times.begin(), times.end());
    return {percentile(times, 0.5), percentile(times, 0.99), percentile(times, 0.999),
            times.empty() ? std::nullopt : std::optional<double>(times.back())};
}

bool is_vertex_problem(const Operation& op) {
    return op.kind == SingularityKind::vertex && op.surface_faces == 1;
}
bool is_edge_problem(const Operation& op) { return op.kind == SingularityKind::edge; }

}  // namespace

namespace {

//! The counts behind one table row: operations, solved by the table's two strategies or by the
//! exact search, unresolved, taken (solved by another operation's plan), and tets removed.
struct Tally {
    std::size_t count = 0, first = 0, second = 0, exact = 0, unresolved = 0, taken = 0, tets = 0;
    void add(const Operation& op, Strategy a = Strategy::unresolved,
             Strategy b = Strategy::unresolved) {
        const bool solved = op.strategy != Strategy::unresolved;
        ++count;
        tets += op.cardinality;
        unresolved += !solved;
        taken += solved && op.taken;
        first += solved && op.strategy == a;
        second += solved && op.strategy == b;
        exact += op.strategy == Strategy::exact;
    }
    // A taken operation's tets are another's: it is left out of the mean cardinality.
    [[nodiscard]] std::optional<double> mean_cardinality() const {
        return mean(tets, count - unresolved - taken);
    }
};

//! The vertex or edge table's row: count, the two strategies, exact, unresolved, cardinality.
template <class Row>
Row problem_row(const Tally& t) {
    return {t.count,
            ratio(t.first, t.count),
            ratio(t.second, t.count),
            ratio(t.exact, t.count),
            ratio(t.unresolved, t.count),
            t.mean_cardinality()};
}

}  // namespace

Report make_report(const RunLog& log, const std::string& name, const std::string& solver) {
    Report r;
    r.name = name;
    r.solver = solver;
    r.operations = log.operations.size();
    Tally all, problems, vertex, edge, other;
    std::size_t removable = 0;
    for (const Operation& op : log.operations) {
        all.add(op);
        if (op.kind == SingularityKind::none) {
            ++removable;
            continue;
        }
        problems.add(op);
        if (is_vertex_problem(op))
            vertex.add(op, Strategy::simple_path, Strategy::extended_path);
        else if (is_edge_problem(op))
            edge.add(op, Strategy::half_adjacency, Strategy::whole_adjacency);
        else
            other.add(op);
    }
    const std::size_t n = r.operations;
    r.importance = {ratio(removable, n), ratio(vertex.count, n), ratio(edge.count, n),
                    ratio(other.count, n)};
    r.vertex = problem_row<decltype(r.vertex)>(vertex);
    r.edge = problem_row<decltype(r.edge)>(edge);
    r.other = {other.count, ratio(other.count - other.unresolved, other.count),
               ratio(other.unresolved, other.count), other.mean_cardinality()};
    r.global = {ratio(all.unresolved, n), all.mean_cardinality(),
                ratio(problems.unresolved, problems.count), problems.mean_cardinality()};
    r.step_time_us = tail(log.step_time_us);
    std::vector<double> clean;
    for (std::size_t i = 0; i < log.step_time_us.size(); ++i)
        if (i >= log.step_preempted.size() || !log.step_preempted[i])
            clean.push_back(log.step_time_us[i]);
    r.steps_preempted = log.step_time_us.size() - clean.size();
    r.unpreempted_step_time_us = tail(std::move(clean));
    r.steps_over_budget = log.steps_over_budget;
    r.step_budget_units = log.step_budget_units;
    r.search_quota_units = log.search_quota_units;
    r.deferred = log.deferred;
    r.taken = log.taken;
    r.cut_short = log.cut_short;
    r.manifold_after_every_step = log.manifold_after_every_step;
    r.steps = log.steps;
    r.removed_tets = log.removed_tets;
    r.first_unresolved = log.first_unresolved;
    r.retries = log.retries;
    r.retries_resolved = log.retries_resolved;
    r.max_force = log.max_force;
    return r;
}

// --- JSON ---

namespace {

using Json = nlohmann::ordered_json;

Json value(const std::optional<double>& x) { return x ? Json(*x) : Json(nullptr); }

Json to_json(const Report::Tail& t) {
    return {{"p50", value(t.p50)},
            {"p99", value(t.p99)},
            {"p999", value(t.p999)},
            {"max", value(t.max)}};
}

Json to_json(const Report& r, bool with_name) {
    Json j;
    if (with_name) {
        j["name"] = r.name;
        j["solver"] = r.solver;
    }
    j["operations"] = r.operations;
    j["importance"] = {{"removable", value(r.importance.removable)},
                       {"vertex_problems", value(r.importance.vertex_problems)},
                       {"edge_problems", value(r.importance.edge_problems)},
                       {"other_problems", value(r.importance.other_problems)}};
    j["vertex"] = {{"simple_path", value(r.vertex.simple_path)},
                   {"extended_path", value(r.vertex.extended_path)},
                   {"unresolved", value(r.vertex.unresolved)},
                   {"mean_cardinality", value(r.vertex.mean_cardinality)},
                   {"exact", value(r.vertex.exact)}};
    j["edge"] = {{"half_adjacency", value(r.edge.half_adjacency)},
                 {"whole_adjacency", value(r.edge.whole_adjacency)},
                 {"unresolved", value(r.edge.unresolved)},
                 {"mean_cardinality", value(r.edge.mean_cardinality)},
                 {"exact", value(r.edge.exact)}};
    j["other"] = {{"resolved", value(r.other.resolved)},
                  {"unresolved", value(r.other.unresolved)},
                  {"mean_cardinality", value(r.other.mean_cardinality)}};
    j["global"] = {{"unsolved", value(r.global.unsolved)},
                   {"mean_cardinality", value(r.global.mean_cardinality)},
                   {"problems_unsolved", value(r.global.problems_unsolved)},
                   {"problems_mean_cardinality", value(r.global.problems_mean_cardinality)}};
    j["step_time_us"] = to_json(r.step_time_us);
    j["unpreempted_step_time_us"] = to_json(r.unpreempted_step_time_us);
    j["steps_preempted"] = r.steps_preempted;
    j["steps_over_budget"] = r.steps_over_budget;
    j["step_budget_units"] = r.step_budget_units;
    j["search_quota_units"] = r.search_quota_units;
    j["deferred"] = r.deferred;
    j["taken"] = r.taken;
    j["cut_short"] = r.cut_short;
    j["manifold_after_every_step"] =
        r.manifold_after_every_step ? Json(*r.manifold_after_every_step) : Json(nullptr);
    return j;
}

}  // namespace

std::string report_json(const Report& report, bool with_name) {
    return to_json(report, with_name).dump(2) + "\n";
}

std::string reports_json(std::span<const Report> reports) {
    Json list = Json::array();
    for (const Report& r : reports) list.push_back(to_json(r, true));
    Json j;
    j["meshes"] = std::move(list);
    return j.dump(2) + "\n";
}

// --- terminal ---

namespace {

std::string pct(const Fraction& f) {
    if (!f) return "-";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f%%", 100.0 * *f);
    return buf;
}
std::string num(const std::optional<double>& x, int digits = 1) {
    if (!x) return "-";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", digits, *x);
    return buf;
}
std::string count(std::size_t n) { return std::to_string(n); }

//! A plain text table: a header row, then rows; the first `left` columns are left-aligned.
class Table {
   public:
    Table(std::vector<std::string> header, std::size_t left) : left_(left) {
        rows_.push_back(std::move(header));
    }
    void row(std::vector<std::string> cells) { rows_.push_back(std::move(cells)); }
    void print(std::ostream& out) const {
        std::vector<std::size_t> width;
        for (const auto& r : rows_)
            for (std::size_t c = 0; c < r.size(); ++c) {
                if (width.size() <= c) width.push_back(0);
                width[c] = std::max(width[c], r[c].size());
            }
        for (std::size_t i = 0; i < rows_.size(); ++i) {
            std::string line = " ";
            for (std::size_t c = 0; c < rows_[i].size(); ++c) {
                const std::string& s = rows_[i][c];
                const std::string pad(width[c] - s.size(), ' ');
                line += "  " + (c < left_ ? s + pad : pad + s);
            }
            while (!line.empty() && line.back() == ' ') line.pop_back();
            out << line << "\n";
        }
    }

   private:
    std::size_t left_;
    std::vector<std::vector<std::string>> rows_;
};

std::vector<std::string> importance_cells(const Report& r) {
    return {count(r.operations), pct(r.importance.removable), pct(r.importance.vertex_problems),
            pct(r.importance.edge_problems), pct(r.importance.other_problems)};
}
std::vector<std::string> vertex_cells(const Report& r) {
    return {count(r.vertex.count), pct(r.vertex.simple_path), pct(r.vertex.extended_path),
            pct(r.vertex.exact),   pct(r.vertex.unresolved),  num(r.vertex.mean_cardinality)};
}
std::vector<std::string> edge_cells(const Report& r) {
    return {count(r.edge.count), pct(r.edge.half_adjacency), pct(r.edge.whole_adjacency),
            pct(r.edge.exact),   pct(r.edge.unresolved),     num(r.edge.mean_cardinality)};
}
std::vector<std::string> other_cells(const Report& r) {
    return {count(r.other.count), pct(r.other.resolved), pct(r.other.unresolved),
            num(r.other.mean_cardinality)};
}
std::vector<std::string> global_cells(const Report& r) {
    return {pct(r.global.unsolved), num(r.global.mean_cardinality, 2),
            pct(r.global.problems_unsolved), num(r.global.problems_mean_cardinality, 2)};
}

std::vector<std::string> join(std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

// The paper's rows (it has no problem counts, no exact column and no other problems).
std::vector<std::string> paper_importance_cells(const PaperRow& p) {
    return {count(static_cast<std::size_t>(p.operations)), pct(p.removable), pct(p.vertex_problems),
            pct(p.edge_problems), "-"};
}
std::vector<std::string> paper_vertex_cells(const PaperRow& p) {
    return {"-", pct(p.simple_path),       pct(p.extended_path),
            "-", pct(p.vertex_unresolved), num(p.vertex_cardinality)};
}
std::vector<std::string> paper_edge_cells(const PaperRow& p) {
    return {"-", pct(p.half_adjacency),  pct(p.whole_adjacency),
            "-", pct(p.edge_unresolved), num(p.edge_cardinality)};
}
std::vector<std::string> paper_other_cells(const PaperRow&) { return {"-", "-", "-", "-"}; }
std::vector<std::string> paper_global_cells(const PaperRow& p) {
    return {pct(p.unsolved), num(p.mean_cardinality, 2), pct(p.problems_unsolved),
            num(p.problems_mean_cardinality, 2)};
}

//! One of the paper's tables: its title and header, our cells for a report, the paper's for
//! one of its rows.
struct Section {
    const char* title;
    std::vector<std::string> header;
    std::vector<std::string> (*ours)(const Report&);
    std::vector<std::string> (*paper)(const PaperRow&);
};

const Section kSections[] = {
    {"Importance of the algorithm",
     {"operations", "removable", "pbs. on vertices", "pbs. on edges", "other pbs."},
     importance_cells,
     paper_importance_cells},
    {"Algorithm on the vertices",
     {"problems", "simple path", "extended path", "exact", "non resolved", "average card."},
     vertex_cells,
     paper_vertex_cells},
    {"Algorithm on the edges",
     {"problems", "half adjacency", "whole adjacency", "exact", "non resolved", "average card."},
     edge_cells,
     paper_edge_cells},
    {"Other problems (no surface face; not in the paper)",
     {"problems", "resolved", "non resolved", "average card."},
     other_cells,
     paper_other_cells},
    {"Global figures (general, then problems only)",
     {"non solved", "average card.", "pbs. non solved", "pbs. average card."},
     global_cells,
     paper_global_cells},
};

void print_context(std::ostream& out, const Report& r) {
    char buf[256];
    std::snprintf(
        buf, sizeof buf,
        "  %zu steps, %zu tets removed, max penalty force %.3g; %zu operations unresolved "
        "at first attempt, %zu retries, %zu of those targets solved then\n",
        r.steps, r.removed_tets, r.max_force, r.first_unresolved, r.retries, r.retries_resolved);
    out << buf;
    const auto line = [&](const char* what, const Report::Tail& t) {
        out << "  " << what << ": p50 " << num(t.p50) << " us, p99 " << num(t.p99) << " us, p99.9 "
            << num(t.p999) << " us, max " << num(t.max) << " us\n";
    };
    line("step time", r.step_time_us);
    const std::string clean =
        "the " + std::to_string(r.steps - r.steps_preempted) + " steps the machine did not preempt";
    line(clean.c_str(), r.unpreempted_step_time_us);
    out << "  steps over budget: " << r.steps_over_budget << " (budget " << r.step_budget_units
        << " work units a step, of which " << r.search_quota_units
        << " for the exact searches); deferred: " << r.deferred << " (" << r.taken
        << " taken meanwhile by another target's plan); heuristics cut short by a whole budget: "
        << r.cut_short << "\n";
    out << "  manifold after every step: "
        << (r.manifold_after_every_step ? (*r.manifold_after_every_step ? "yes" : "NO")
                                        : "not validated (use --validate)")
        << "\n";
}

}  // namespace

void print_report(std::ostream& out, const Report& r) {
    bool first = true;
    for (const Section& s : kSections) {
        out << "\n" << s.title;
        if (first) out << " (" << r.name << ", solver " << r.solver << ")";
        out << "\n";
        first = false;
        Table t(s.header, 0);
        t.row(s.ours(r));
        t.print(out);
    }
    out << "\n";
    print_context(out, r);
}

void print_paper_comparison(std::ostream& out, std::span<const std::vector<Report>> ours) {
    for (const Section& s : kSections) {
        out << "\n" << s.title << "\n";
        Table t(join({"mesh", "source"}, s.header), 2);
        for (std::size_t i = 0; i < kPaperResults.size(); ++i) {
            const PaperRow& p = kPaperResults[i];
            t.row(join({p.mesh, "paper"}, s.paper(p)));
            if (i < ours.size())
                for (const Report& r : ours[i])
                    t.row(join({"", "ours, " + r.solver + " (" + r.name + ")"}, s.ours(r)));
        }
        t.print(out);
    }
    out << "\nRuns\n";
    for (const auto& per_mesh : ours)
        for (const Report& r : per_mesh) {
            out << " " << r.name << ", solver " << r.solver << ":\n";
            print_context(out, r);
        }
}

void print_definitions(std::ostream& out) {
    out << "\nDefinitions: an operation is a target tet handed to the solver (the alive tets\n"
           "whose centroid is within the cautery radius of the tip, nearest first). A target left\n"
           "unresolved is retried when its neighbourhood changes but counted once, with the\n"
           "outcome of its last attempt.\n"
           "Importance: fractions of the operations. Vertex problem: one surface face and the\n"
           "opposite vertex on the surface; edge problem: two surface faces and the opposite edge\n"
           "on the surface; other: no surface face but a corner on the surface. Vertex/edge/\n"
           "other tables: fractions of their problems; average card.: tets removed per solved\n"
           "problem. Global: non solved over all operations, average card. over the solved ones\n"
           "(removable targets count 1); then the same over the problems only. exact: the full\n"
           "solver's exhaustive fallback (not in the paper).\n";
}

}  // namespace cautery::sim
