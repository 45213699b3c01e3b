// read_mesh / write_mesh: file access and dispatch by extension.
#include "io/mesh_io.h"

#include <stdexcept>

#include "io/file.h"

namespace cautery {

namespace {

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

}  // namespace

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
        const FileContent pair[] = {{stem + ".node", t.node}, {stem + ".ele", t.ele}};
        return write_files(pair);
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
