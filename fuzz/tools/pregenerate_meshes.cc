// Writes every TetGen family mesh of the fuzz table as corpus/meshes/<name>.msh (Gmsh 2.2,
// shortest round-trip doubles), so builds without TetGen (OSS-Fuzz, libc++) decode removal
// inputs to the same meshes. Usage: fuzz_pregenerate_meshes OUTPUT_DIR
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "fuzz/fuzz_meshes.h"
#include "io/mesh_io.h"

int main(int argc, char** argv) {
    using namespace cautery;
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s OUTPUT_DIR\n", argv[0]);
        return 2;
    }
    const std::filesystem::path dir(argv[1]);
    std::filesystem::create_directories(dir);
    int written = 0;
    for (const fuzz::MeshKey& key : fuzz::all_mesh_keys()) {
        if (!fuzz::is_tetgen_family(key.family)) continue;
        const std::string path = (dir / (key.name() + ".msh")).string();
        try {
            const MeshData mesh = fuzz::generate_family_mesh(key);
            write_mesh(path, mesh);
            // Read it back: the file must give exactly the generated mesh.
            if (read_mesh(path).mesh.tets != mesh.tets ||
                read_mesh(path).mesh.points != mesh.points) {
                std::fprintf(stderr, "%s: does not read back to the same mesh\n", path.c_str());
                return 1;
            }
            std::printf("%s: %zu points, %zu tets\n", path.c_str(), mesh.points.size(),
                        mesh.tets.size());
            ++written;
        } catch (const std::exception& e) {
            std::fprintf(stderr, "%s: %s\n", path.c_str(), e.what());
            return 1;
        }
    }
    std::printf("%d meshes written\n", written);
    return 0;
}
