// `cautery remove MESH --tet ID... [-o OUT] [--json]`: refuses a mesh that is not conformal and
// manifold; otherwise solves and applies each target in turn (3.4), prints each plan, checks the
// carved region with the independent validator and writes the result.
#include <algorithm>
#include <cstdint>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/mesh_files.h"
#include "app/plan_report.h"
#include "app/validity.h"
#include "core/manifold_validator.h"
#include "core/solver.h"
#include "core/tet_mesh.h"
#include "core/text.h"

namespace cautery::app {

namespace {

enum class Outcome { removed, already_removed, unresolved };

struct TargetResult {
    std::int64_t target;
    std::int32_t step;
    Outcome outcome;
    Plan plan;                      // when solved (removed or unresolved)
    std::int32_t removed_at = -1;   // already_removed: the step stamp found on the target
    bool removed_in_input = false;  // already_removed: dead in the file itself
};

std::string tets_list(const std::vector<TetId>& tets) {
    return join(tets, ", ", [](TetId t) { return t.value(); });
}

void print_text(const TargetResult& r, const std::vector<TargetResult>& earlier,
                std::int32_t base) {
    std::cout << "target " << r.target << " (step " << r.step << "): ";
    switch (r.outcome) {
        case Outcome::already_removed:
            if (r.removed_in_input)
                std::cout << "already removed in the input (removed_at " << r.removed_at << ")\n";
            else
                std::cout << "already removed at step " << r.removed_at << " by the plan of target "
                          << earlier[static_cast<std::size_t>(r.removed_at - base)].target << "\n";
            return;
        case Outcome::removed:
            std::cout << "removed " << plural(r.plan.tets.size(), "tet") << " ["
                      << tets_list(r.plan.tets) << "]\n";
            break;
        case Outcome::unresolved:
            std::cout << "UNRESOLVED: no removable set found, nothing removed\n";
            break;
    }
    std::cout << "  classification: " << describe(r.plan.classification) << '\n'
              << "  strategy: " << to_string(r.plan.strategy) << " ("
              << plural(r.plan.candidates_tested, "candidate") << " tested)\n";
}

nlohmann::json result_json(const TargetResult& r) {
    nlohmann::json j;
    if (r.outcome == Outcome::already_removed) {
        j = {{"target", r.target},
             {"removed_at", r.removed_at},
             {"removed_in_input", r.removed_in_input}};
    } else {
        j = to_json(r.plan);
    }
    j["step"] = r.step;
    j["status"] = r.outcome == Outcome::removed           ? "removed"
                  : r.outcome == Outcome::already_removed ? "already_removed"
                                                          : "unresolved";
    return j;
}

//! The first step of this run: one past the largest removal stamp the file carries, so that new
//! steps come after the old ones. Fails when the run's last step would not fit in removed_at's
//! 32 bits (a file may carry stamps up to 2147483647).
std::int32_t first_step(const MeshData& data, std::size_t targets, const std::string& file) {
    std::int64_t base = 0;
    std::size_t at = 0;
    for (std::size_t t = 0; t < data.removed_at.size(); ++t)
        if (data.removed_at[t] >= base) {
            base = std::int64_t{data.removed_at[t]} + 1;
            at = t;
        }
    constexpr std::int64_t kMax = std::numeric_limits<std::int32_t>::max();
    const std::int64_t last = base + static_cast<std::int64_t>(targets) - 1;
    if (last > kMax)
        fail("remove", kExitBadInput,
             cat(file, ": tet ", at, " has removed_at ", base - 1, ", so the ", targets,
                 " new steps would pass ", kMax,
                 ", the largest step removed_at holds; nothing was written"),
             {{"file", file}, {"tet", at}, {"removed_at", base - 1}});
    return static_cast<std::int32_t>(base);
}

}  // namespace

void run_remove(RemoveOptions o) {
    if (o.in_place && o.output.empty()) o.output = o.mesh;
    if (!o.output.empty() && !writable_extension(o.output))
        fail("remove", kExitBadInput,
             o.output + ": unknown output format (use .vtk, .vtu, .msh, .mesh or .node/.ele)");
    if (!o.output.empty())
        check_outputs("remove", {{"-o", mesh_files(o.output)}}, mesh_files(o.mesh), o.in_place);
    MeshCheck check("remove", o.mesh);
    ReadResult read = check.read();
    MeshData& data = read.mesh;

    // Every id is checked before anything is solved, so a bad one leaves nothing written.
    for (std::int64_t id : o.targets)
        if (id < 0 || static_cast<std::uint64_t>(id) >= data.tets.size())
            fail("remove", kExitBadInput,
                 cat("--tet ", id, " is out of range: ", o.mesh, " has ", data.tets.size(),
                     " tets (ids 0 to ", static_cast<std::int64_t>(data.tets.size()) - 1, ")"),
                 {{"file", o.mesh}, {"tet", id}, {"tets", data.tets.size()}});
    const std::int32_t base = first_step(data, o.targets.size(), o.mesh);

    // --no-verify trusts the input: no admission check before, no region check after.
    if (!o.no_verify) {
        const AdmissionReport validity = check.admit(data, o.allow_inverted);
        if (!validity.valid()) {
            const std::string message =
                cat("refusing ", o.mesh, ": ", validity.verdict(), "\n",
                    validity.problems_text(o.max_lines, "  ", "(--json lists them all)"));
            nlohmann::json doc = to_json(validity);
            doc["file"] = o.mesh;
            doc["refused"] = true;
            doc.update(error_json("remove", "refusing " + o.mesh + ": " + validity.verdict(),
                                  kExitInvalid));
            fail_with("remove", kExitInvalid, message, doc);
        }
    }

    TetMesh mesh;
    try {
        mesh = TetMesh::build(data);
    } catch (const MeshBuildError& e) {  // the admission check should have caught it first
        fail("remove", kExitInvalid, o.mesh + ": " + e.what(), {{"file", o.mesh}});
    }

    SolverOptions options;
    options.mode = o.solver == "paper" ? SolverMode::paper : SolverMode::full;
    options.criterion = o.criterion == "volume" ? Criterion::volume : Criterion::cardinality;
    options.max_path_depth = o.max_path_depth;
    options.exact_bound = o.exact_bound;
    options.restrict_to_target_vertices = !o.any_vertex;

    check.finish();
    if (!o.json)
        std::cout << o.mesh << ": " << read.format << read_notes(read) << ", " << data.points.size()
                  << " vertices, " << mesh.num_alive_tets() << " alive tets; "
                  << (o.no_verify ? "not checked (--no-verify)" : "valid (conformal, manifold)")
                  << '\n';

    std::vector<TargetResult> results;
    std::vector<std::uint32_t> changed;  // tets removed by this run, for the final check
    std::size_t removed = 0, unresolved = 0, already = 0;
    for (std::size_t i = 0; i < o.targets.size(); ++i) {
        TargetResult r{o.targets[i], base + static_cast<std::int32_t>(i), Outcome::removed, {}, -1,
                       false};
        const TetId t(static_cast<std::uint32_t>(r.target));
        if (!mesh.alive(t)) {
            r.outcome = Outcome::already_removed;
            r.removed_at = mesh.removed_at(t);
            r.removed_in_input = r.removed_at < base;
            ++already;
        } else {
            r.plan = solve(mesh, t, options);
            if (!r.plan.resolved()) {
                r.outcome = Outcome::unresolved;
                ++unresolved;
            } else if (!apply_plan(mesh, r.plan, r.step)) {
                fail(
                    "remove", kExitInternal,
                    cat("internal error: the plan for target ", r.target, " could not be applied"));
            } else {
                removed += r.plan.tets.size();
                for (TetId x : r.plan.tets) changed.push_back(x.value());
            }
        }
        if (!o.json) print_text(r, results, base);
        results.push_back(std::move(r));
    }

    // The carved mesh keeps every tet (removed_at says which are gone) and the file's regions;
    // a format without cell data gets the alive tets, every vertex kept (ids stay).
    MeshData carved = mesh.to_data();
    carved.labels = data.labels;  // tet ids are stable: the regions stay as they were read
    carved.entities = data.entities;
    bool verified = false;
    if (!o.no_verify && !changed.empty()) {
        const ManifoldReport around = check_manifold_after(carved, changed);
        if (!around.ok())
            fail("remove", kExitInternal,
                 "internal error: the carved mesh is not manifold:\n" + around.summary());
        verified = true;
    }

    if (!o.output.empty()) save_mesh(o.output, carved, "remove");

    if (o.json) {
        nlohmann::json plans = nlohmann::json::array();
        for (const auto& r : results) plans.push_back(result_json(r));
        nlohmann::json j = {
            {"file", o.mesh},
            {"format", read.format},
            {"vertices", data.points.size()},
            {"tets", data.tets.size()},
            {"valid", true},
            {"solver",
             {{"mode", o.solver},
              {"criterion", o.criterion},
              {"max_path_depth", o.max_path_depth},
              {"exact_bound", o.exact_bound},
              {"restrict_to_target_vertices", !o.any_vertex}}},
            {"plans", plans},
            {"removed_tets", removed},
            {"already_removed", already},
            {"unresolved", unresolved},
            {"alive_tets", mesh.num_alive_tets()},
            {"verified", verified},
            {"output", o.output.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.output)},
        };
        std::cout << j.dump(2) << '\n';
    } else {
        std::cout << "summary: " << plural(o.targets.size(), "target") << ", " << removed
                  << " tets removed, " << already << " already removed, " << unresolved
                  << " unresolved; " << mesh.num_alive_tets() << " tets alive"
                  << (verified ? "; carved region checked manifold" : "") << '\n';
        if (!o.output.empty())
            std::cout << "wrote " << o.output
                      << (keeps_removed_at(o.output) ? " (every tet, with removed_at cell data)"
                                                     : " (alive tets only, every vertex kept)")
                      << '\n';
    }
    if (unresolved) exit_with(kExitUnresolved);
}

}  // namespace cautery::app
