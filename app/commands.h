// The subcommands of `cautery`: each one's options, as parsed, and the function that runs it (in
// cmd_<name>.cc; sim's in app/cmd_sim.h, which needs sim/'s headers). app/cli.cc, the only file of
// the command that sees CLI11, declares the options and calls these. A subcommand ends with
// exit_with() (app/exit_codes.h) unless it succeeds.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/solver_options.h"

namespace cautery::app {

//! \brief `cautery check MESH [--json]`: conformal and manifold? Exit 0, 1 (not), 2 (unreadable).
struct CheckOptions {
    std::string mesh;
    bool json = false;
    bool allow_inverted = false;
    bool pair_search = false;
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

}  // namespace cautery::app
