// The subcommands of `cautery`, one file each (cmd_<name>.cc); main.cc registers them all.
// A subcommand ends with exit_with() unless it succeeds.
#pragma once

#include <CLI/CLI.hpp>

namespace cautery::app {

//! \brief `cautery check MESH [--json]`: conformal and manifold? Exit 0, 1 (not), 2 (unreadable).
void register_check_command(CLI::App& app);
//! \brief `cautery gen SHAPE [--tets N] [--seed S] -o FILE`: a TetGen mesh of a known shape.
void register_gen_command(CLI::App& app);
//! \brief `cautery remove MESH --tet ID... [-o OUT] [--json]`: solve and apply each target.
void register_remove_command(CLI::App& app);
//! \brief `cautery info MESH [--json]`: counts, surface, components, bounding box, format.
void register_info_command(CLI::App& app);
//! \brief `cautery sim [...]`: the surgery simulator (sim/) and the paper's tables.
void register_sim_command(CLI::App& app);

}  // namespace cautery::app
