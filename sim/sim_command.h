// The `cautery sim` subcommand: runs the simulator on a mesh (a file, a generated shape, or the
// built-in liver scenario) or the paper's experiment (--paper), prints the paper's tables, and
// writes the report, the carved mesh, frames, a picture and a recording on request.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

#include <CLI/CLI.hpp>

//! \brief Adds the `sim` subcommand to `app`. It ends with CLI::RuntimeError(code) when the run
//! fails (code: 1 mesh not manifold/conformal, 2 bad input, 4 internal error), after printing why.
void register_sim_command(CLI::App& app);

namespace cautery::sim {

//! \brief The flags of `cautery sim`, parsed.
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
};

//! \brief Adds the flags of `cautery sim` to `cmd`, filling `args`.
void add_sim_flags(CLI::App& cmd, SimArgs& args);

//! \brief Runs `cautery sim` with parsed flags: results to `out`, errors to `err`. Returns the
//! exit code (0 on success).
int run_sim_command(const SimArgs& args, std::ostream& out, std::ostream& err);

}  // namespace cautery::sim
