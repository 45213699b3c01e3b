// A test tool: io/'s readers and writers from the command line, for the round trips with other
// programs (io/clients/real_clients.py: meshio, Gmsh, VTK).
//   io_mesh_file_tool dump FILE          the mesh as JSON: format, points (17 digits), tets,
//                                        labels, entities, removed_at, skipped, higher-order tets
//   io_mesh_file_tool write IN OUT [OPTION...]   reads IN, writes OUT by its extension
// Options of write: --vtu ascii|binary|appended|appended-base64, --zlib, --header32,
// --big-endian, --block-size N (.vtu); --msh 22|41, --binary, --big-endian (.msh);
// --vtk-binary (.vtk). Exit 0, or 1 with the error on stderr.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "io/file.h"
#include "io/mesh_io.h"

namespace {

using namespace cautery;

void print_ints(const char* name, const std::vector<std::int32_t>& v) {
    std::printf(",\n\"%s\": [", name);
    for (std::size_t i = 0; i < v.size(); ++i) std::printf(i ? ",%d" : "%d", v[i]);
    std::printf("]");
}

int dump(const std::string& path) {
    const ReadResult r = read_mesh(path);
    std::printf("{\"format\": \"%s\",\n\"skipped_elements\": %zu,\n\"higher_order_tets\": %zu",
                r.format.c_str(), r.skipped_elements, r.higher_order_tets);
    std::printf(",\n\"points\": [");
    for (std::size_t i = 0; i < r.mesh.points.size(); ++i) {
        const Point3& p = r.mesh.points[i];
        std::printf("%s[%.17g,%.17g,%.17g]", i ? "," : "", p.x, p.y, p.z);
    }
    std::printf("],\n\"tets\": [");
    for (std::size_t t = 0; t < r.mesh.tets.size(); ++t) {
        const auto& k = r.mesh.tets[t];
        std::printf("%s[%u,%u,%u,%u]", t ? "," : "", k[0], k[1], k[2], k[3]);
    }
    std::printf("]");
    print_ints("labels", r.mesh.labels);
    print_ints("entities", r.mesh.entities);
    print_ints("removed_at", r.mesh.removed_at);
    std::printf("}\n");
    return 0;
}

int write(const std::string& in, const std::string& out, const std::vector<std::string>& args) {
    const MeshData m = read_mesh(in).mesh;
    VtuWriteOptions vtu;
    GmshWriteOptions msh;
    bool vtk_binary = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        const std::string next = i + 1 < args.size() ? args[i + 1] : "";
        if (a == "--vtu") {
            using E = VtuWriteOptions::Encoding;
            vtu.encoding = next == "binary"            ? E::kBinary
                           : next == "appended"        ? E::kAppendedRaw
                           : next == "appended-base64" ? E::kAppendedBase64
                                                       : E::kAscii;
            ++i;
        } else if (a == "--zlib") {
            vtu.zlib = true;
        } else if (a == "--header32") {
            vtu.header64 = false;
        } else if (a == "--big-endian") {
            vtu.big_endian = msh.big_endian = true;
        } else if (a == "--block-size") {
            vtu.block_size = std::stoul(next);
            ++i;
        } else if (a == "--msh") {
            msh.version =
                next == "41" ? GmshWriteOptions::Version::k41 : GmshWriteOptions::Version::k22;
            ++i;
        } else if (a == "--binary") {
            msh.binary = true;
        } else if (a == "--vtk-binary") {
            vtk_binary = true;
        } else {
            std::fprintf(stderr, "unknown option %s\n", a.c_str());
            return 2;
        }
    }
    const std::string ext = out.substr(out.find_last_of('.') + 1);
    if (ext == "vtu") {
        write_file(out, to_vtu(m, vtu));
    } else if (ext == "msh") {
        write_file(out, to_gmsh(m, msh));
    } else if (ext == "vtk") {
        write_file(out, to_vtk(m, vtk_binary));
    } else {
        write_mesh(out, m);
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    try {
        if (args.size() == 2 && args[0] == "dump") return dump(args[1]);
        if (args.size() >= 3 && args[0] == "write")
            return write(args[1], args[2], std::vector<std::string>(args.begin() + 3, args.end()));
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
    std::fprintf(stderr, "usage: %s dump FILE | write IN OUT [OPTION...]\n", argv[0]);
    return 2;
}
