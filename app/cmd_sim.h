// `cautery sim`: its options, as parsed, and the function that runs it (cmd_sim.cc). Apart from
// app/commands.h because it needs sim/'s headers, which the other subcommands do not.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "sim/budgeted_solver.h"

namespace cautery::app {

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
    double step_budget_us = sim::kDefaultStepBudgetUs;    //!< --step-budget-us US (0: no budget)
    double search_quota_us = sim::kDefaultSearchQuotaUs;  //!< --search-quota-us US (0: budget)
    bool allow_inverted = false;                          //!< --allow-inverted
};
void run_sim(const SimArgs& a);

}  // namespace cautery::app
