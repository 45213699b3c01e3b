// The `cautery` command: check, gen, remove, info and sim subcommands (CLI11). Results go to
// stdout, errors to stderr; the exit status is one of app/exit_codes.h.
#include <iostream>
#include <new>
#include <string>

#include <CLI/CLI.hpp>

#include "app/commands.h"
#include "app/exit_codes.h"

#ifndef CAUTERY_VERSION
#define CAUTERY_VERSION "unknown"
#endif

int main(int argc, char** argv) {
    using namespace cautery::app;
    CLI::App app{
        "cautery: removes tetrahedra from a tetrahedral mesh while keeping it a manifold\n"
        "(Forest, Delingette, Ayache: \"Removing Tetrahedra from a Manifold Mesh\").",
        "cautery"};
    app.set_version_flag("--version", std::string("cautery ") + CAUTERY_VERSION);
    app.require_subcommand(1);
    app.fallthrough(false);
    app.footer(
        "Run `cautery COMMAND --help` for the options of a command.\n"
        "Exit status: 0 ok; 1 mesh not manifold or not conformal; 2 unreadable file or bad\n"
        "arguments; 3 (remove) some target unresolved; 4 internal error.\n"
        "Licence: AGPL-3.0-or-later (core/ alone: MIT).");

    register_check_command(app);
    register_gen_command(app);
    register_remove_command(app);
    register_info_command(app);
    register_sim_command(app);

    try {
        app.parse(argc, argv);
    } catch (const CLI::RuntimeError& e) {
        return e.get_exit_code();  // a subcommand ended with exit_with(); it printed why
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);  // prints help, the version, or the usage error
        return code == 0 ? kExitOk : kExitBadInput;
    } catch (const std::bad_alloc&) {
        std::cerr << "cautery: out of memory\n";
        return kExitBadInput;
    } catch (const std::exception& e) {
        std::cerr << "cautery: internal error: " << e.what() << '\n';
        return kExitInternal;
    }
    return kExitOk;
}
