// The subcommands of `cautery`: each one's options, as parsed, and the function that runs it (in
// cmd_<name>.cc). app/cli.cc, the only file of the command that sees CLI11, declares the options
// and calls these. A subcommand ends with exit_with() (app/exit_codes.h) unless it succeeds.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/solver_options.h"
#include "sim/budgeted_solver.h"

namespace cautery::app {

//! \brief `cautery check MESH [--json]`: conformal and manifold? Exit 0, 1 (not), 2 (unreadable).
struct CheckOptions {
    std::string mesh;
    bool json = false;
    bool allow_inverted = false;
    std::size_t max_lines = 20;
};
void run_check(const CheckOptions& o);

//! \brief `cautery gen SHAPE [--tets N] [--seed S] -o FILE`: a TetGen mesh of a known shape.
struct GenOptions {
    std::string shape;
    std::size_t tets = 0;
    std::uint64_t seed = 1;
    std::string output;
};
void run_gen(const GenOptions& o);

//! \brief `cautery info MESH [--json]`: counts, surface, components, bounding box, format.
struct InfoOptions {
    std::string mesh;
    bool json = false;
};
void run_info(const InfoOptions& o);

//! \brief `cautery remove MESH --tet ID... [-o OUT] [--json]`: solve and apply each target.
struct RemoveOptions {
    std::string mesh;
    std::vector<std::string> target_texts;  //!< --tet as given: ids or comma lists of them
    std::vector<std::int64_t> targets;      //!< parsed from target_texts
    std::string output;
    bool in_place = false;
    bool json = false;
    std::string solver = "full";
    std::string criterion = "cardinality";
    int max_path_depth = SolverOptions{}.max_path_depth;
    int exact_bound = SolverOptions{}.exact_bound;
    bool any_vertex = false;
    bool no_verify = false;
    bool allow_inverted = false;
    std::size_t max_lines = 20;
};
void run_remove(RemoveOptions o);

//! \brief `cautery sim [...]`: the surgery simulator (sim/) and the paper's tables.
struct SimArgs {
    std::string mesh;               //!< --mesh FILE
    std::string shape;              //!< --shape NAME
    std::size_t tets = 0;           //!< --tets N (with --shape)
    std::string gesture;            //!< --gesture NAME|FILE (default strokes)
    std::size_t steps = 0;          //!< --steps N (0: the default)
    std::uint64_t seed = 1;         //!< --seed S
    std::optional<double> radius;   //!< --radius R
    std::string report;             //!< --report FILE.json
    std::string save;               //!< --save FILE (.vtk/.vtu)
    std::string frames;             //!< --frames DIR
    std::size_t frame_every = 100;  //!< --frame-every N
    std::string png;                //!< --png FILE
    std::string record;             //!< --record FILE.csv
    bool validate = false;          //!< --validate
    std::string solver;             //!< --solver full|paper (default full; --paper: both)
    bool paper = false;             //!< --paper
    double noise = 0;               //!< --noise COUNTS
    std::size_t operations = 0;     //!< --operations N (stop after N operations)
    bool in_place = false;          //!< --in-place: an output may name an input
    double step_budget_us = sim::kDefaultStepBudgetUs;  //!< --step-budget-us US (0: no budget)
    bool allow_inverted = false;                        //!< --allow-inverted
};
void run_sim(const SimArgs& a);

}  // namespace cautery::app
