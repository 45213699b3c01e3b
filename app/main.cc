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

    // Under --json every failure answers on stdout too, usage errors included.
    std::string command = "cautery";
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--json") set_json_errors(true);
        if (command == "cautery" && !arg.empty() && arg[0] != '-') command = arg;
    }
    auto answer = [&](const std::string& message, int code) {
        if (json_errors()) std::cout << error_json(command, message, code).dump(2) << '\n';
        return code;
    };
    try {
        app.parse(argc, argv);
    } catch (const CLI::RuntimeError& e) {
        return e.get_exit_code();  // a subcommand ended with exit_with(); it printed why
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);  // prints help, the version, or the usage error
        if (code == 0) return kExitOk;
        return answer(e.what(), kExitBadInput);
    } catch (const std::bad_alloc&) {
        std::cerr << "cautery: out of memory\n";
        return answer("out of memory", kExitBadInput);
    } catch (const std::exception& e) {
        std::cerr << "cautery: internal error: " << e.what() << '\n';
        return answer(std::string("internal error: ") + e.what(), kExitInternal);
    }
    return kExitOk;
}
