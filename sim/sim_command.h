// PLACEHOLDER until the simulator lands: declares the hook through which sim/ adds the
// `cautery sim` subcommand to the command line. The sim engineer replaces this file.
#pragma once

#include <CLI/CLI.hpp>

//! \brief Adds the `sim` subcommand to `app`.
void register_sim_command(CLI::App& app);
