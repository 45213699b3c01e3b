// read_mesh / write_mesh: file access and dispatch by extension.
#include "io/mesh_io.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace cautery {

namespace {

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// The extension (without the dot, lower case) and the path without it.
std::pair<std::string, std::string> split_extension(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    const std::size_t dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {"", path};
    std::string ext = path.substr(dot + 1);
    for (char& c : ext)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return {ext, path.substr(0, dot)};
}

void write_file(const std::string& path, const std::string& bytes) {
    File f(std::fopen(path.c_str(), "wb"));
    if (!f) throw std::runtime_error(path + ": cannot write (" + std::strerror(errno) + ")");
    if (std::fwrite(bytes.data(), 1, bytes.size(), f.get()) != bytes.size() ||
        std::fflush(f.get()) != 0)
        throw std::runtime_error(path + ": cannot write (" + std::strerror(errno) + ")");
}

}  // namespace

std::string read_file(const std::string& path) {
    errno = 0;
    File f(std::fopen(path.c_str(), "rb"));
    if (!f) throw ParseError(path, 0, std::string("cannot open (") + std::strerror(errno) + ")");
    std::string out;
    char buf[1 << 16];
    for (;;) {
        const std::size_t n = std::fread(buf, 1, sizeof buf, f.get());
        out.append(buf, n);
        if (n < sizeof buf) break;
    }
    if (std::ferror(f.get()))
        throw ParseError(path, 0, std::string("cannot open (") + std::strerror(errno) + ")");
    return out;
}

ReadResult read_mesh(const std::string& path) {
    const auto [ext, stem] = split_extension(path);
    if (ext == "msh") return read_gmsh(read_file(path), path);
    if (ext == "vtk") return read_vtk(read_file(path), path);
    if (ext == "vtu") return read_vtu(read_file(path), path);
    if (ext == "mesh") return read_medit(read_file(path), path);
    if (ext == "node" || ext == "ele") {
        const std::string node = stem + ".node", ele = stem + ".ele";
        return read_tetgen(read_file(node), read_file(ele), node, ele);
    }
    throw ParseError(path, 0,
                     "unknown mesh file extension '" + ext +
                         "' (expected .msh, .vtk, .vtu, .mesh, .node or .ele)");
}

void write_mesh(const std::string& path, const MeshData& mesh) {
    const auto [ext, stem] = split_extension(path);
    if (ext == "vtk") return write_file(path, to_vtk(mesh, false));
    if (ext == "vtu") return write_file(path, to_vtu(mesh, false));
    if (ext == "msh") return write_file(path, to_gmsh(mesh));
    if (ext == "mesh") return write_file(path, to_medit(mesh));
    if (ext == "node" || ext == "ele") {
        const TetgenText t = to_tetgen(mesh);
        write_file(stem + ".node", t.node);
        write_file(stem + ".ele", t.ele);
        return;
    }
    throw std::invalid_argument(path + ": unknown mesh file extension '" + ext +
                                "' (expected .vtk, .vtu, .msh, .mesh, .node or .ele)");
}

void write_vtu(const std::string& path, const MeshData& mesh, bool binary) {
    write_file(path, to_vtu(mesh, binary));
}

void write_vtk(const std::string& path, const MeshData& mesh, bool binary) {
    write_file(path, to_vtk(mesh, binary));
}

}  // namespace cautery
