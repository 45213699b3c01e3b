// Reading and writing mesh files for the subcommands, with the checks and error reporting they
// share.
#include "app/mesh_files.h"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <new>

#include <nlohmann/json.hpp>

#include "app/exit_codes.h"
#include "io/file.h"
#include "io/mesh_io.h"
#include "io/parse_error.h"

namespace cautery::app {

namespace {

namespace fs = std::filesystem;

std::string lower_extension(const std::string& path) {
    const auto slash = path.find_last_of('/');
    const auto dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
    std::string ext = path.substr(dot);
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return ext;
}

[[noreturn]] void unreadable(const std::string& command, const std::string& path, std::size_t line,
                             const std::string& problem, const std::string& message) {
    nlohmann::json doc = error_json(command, message, kExitBadInput,
                                    {{"file", path}, {"line", line}, {"problem", problem}});
    doc["file"] = path;
    doc["valid"] = false;
    fail_with(command, kExitBadInput, message, doc, /*prefixed=*/false);
}

}  // namespace

ReadResult load_mesh(const std::string& path, const std::string& command) {
    try {
        return read_mesh(path);
    } catch (const ParseError& e) {
        unreadable(command, e.file(), e.line(), e.problem(), e.what());
    } catch (const std::bad_alloc&) {
        unreadable(command, path, 0, "out of memory", path + ":0: out of memory");
    } catch (const std::exception& e) {  // readers promise ParseError; be safe anyway
        unreadable(command, path, 0, e.what(), path + ":0: " + e.what());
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

std::vector<std::string> mesh_files(const std::string& path) {
    const std::string ext = lower_extension(path);
    if (ext != ".node" && ext != ".ele") return {path};
    const std::string stem = path.substr(0, path.size() - ext.size());
    return {stem + ".node", stem + ".ele"};
}

bool same_file(const std::string& a, const std::string& b) {
    struct stat sa {};
    struct stat sb {};
    const bool a_exists = ::stat(a.c_str(), &sa) == 0;
    const bool b_exists = ::stat(b.c_str(), &sb) == 0;
    if (a_exists && b_exists) return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
    if (a_exists != b_exists) return false;
    std::error_code ea, eb;
    const fs::path pa = fs::weakly_canonical(fs::absolute(a, ea), ea);
    const fs::path pb = fs::weakly_canonical(fs::absolute(b, eb), eb);
    return !ea && !eb && pa == pb;
}

void check_outputs(const std::string& command, const std::vector<Output>& outputs,
                   const std::vector<std::string>& inputs, bool in_place) {
    for (const Output& out : outputs)
        for (const std::string& file : out.files)
            for (const std::string& input : inputs)
                if (!in_place && same_file(file, input))
                    fail(command, kExitBadInput,
                         out.flag + " " + file + " names the input " + input +
                             "; give --in-place to overwrite it",
                         {{"flag", out.flag}, {"file", file}, {"input", input}});
    for (const Output& out : outputs)
        for (const std::string& file : out.files) {
            try {
                check_writable_path(file);
            } catch (const WriteError& e) {
                fail(command, kExitBadInput, out.flag + " " + e.what(),
                     {{"flag", out.flag}, {"file", file}, {"reason", e.reason()}});
            }
        }
}

void save_mesh(const std::string& path, const MeshData& data, const std::string& command) {
    try {
        write_mesh(path, data);
    } catch (const std::bad_alloc&) {
        fail(command, kExitBadInput, path + ": out of memory while writing");
    } catch (const std::exception& e) {
        fail(command, kExitBadInput, e.what());  // names the file already
    }
}

}  // namespace cautery::app
