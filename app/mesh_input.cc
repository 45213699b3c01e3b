// Reading and writing mesh files for the subcommands, with the error reporting they share.
#include "app/mesh_input.h"

#include <algorithm>
#include <cctype>
#include <iostream>
#include <new>

#include <nlohmann/json.hpp>

#include "app/exit_codes.h"
#include "io/mesh_io.h"
#include "io/parse_error.h"

namespace cautery::app {

namespace {

std::string lower_extension(const std::string& path) {
    const auto slash = path.find_last_of('/');
    const auto dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string ext = path.substr(dot);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return ext;
}

[[noreturn]] void unreadable(const std::string& path, std::size_t line, const std::string& problem,
                             const std::string& message, bool json) {
    std::cerr << message << '\n';
    if (json) {
        const nlohmann::json j = {
            {"file", path},
            {"valid", false},
            {"error", {{"file", path}, {"line", line}, {"problem", problem}}}};
        std::cout << j.dump(2) << '\n';
    }
    exit_with(kExitBadInput);
}

}  // namespace

ReadResult load_mesh(const std::string& path, bool json) {
    try {
        return read_mesh(path);
    } catch (const ParseError& e) {
        unreadable(e.file(), e.line(), e.problem(), e.what(), json);
    } catch (const std::bad_alloc&) {
        unreadable(path, 0, "out of memory", path + ":0: out of memory", json);
    } catch (const std::exception& e) {  // readers promise ParseError; be safe anyway
        unreadable(path, 0, e.what(), path + ":0: " + e.what(), json);
    }
}

bool writable_extension(const std::string& path) {
    const std::string ext = lower_extension(path);
    return ext == ".vtk" || ext == ".vtu" || ext == ".node" || ext == ".ele" || ext == ".msh" ||
           ext == ".mesh";
}

bool keeps_removed_at(const std::string& path) {
    const std::string ext = lower_extension(path);
    return ext == ".vtk" || ext == ".vtu";
}

void save_mesh(const std::string& path, const MeshData& data) {
    try {
        write_mesh(path, data);
    } catch (const std::exception& e) {
        std::cerr << e.what() << '\n';  // names the file already
        exit_with(kExitBadInput);
    }
}

}  // namespace cautery::app
