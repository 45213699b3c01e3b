// PLACEHOLDER until the simulator lands: `cautery sim` says it is not built yet and exits 2.
// The sim engineer replaces this file.
#include "sim/sim_command.h"

#include <iostream>

void register_sim_command(CLI::App& app) {
    CLI::App* sub = app.add_subcommand("sim", "Cautery simulation (not built yet).");
    sub->allow_extras();
    sub->callback([] {
        std::cerr << "sim: not built yet\n";
        throw CLI::RuntimeError(2);
    });
}
