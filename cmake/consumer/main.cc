// Uses the installed package: builds a 3x3x3 grid of Kuhn cells, removes its centre cell's tets
// one solve at a time, checks the result with the independent validator, writes it with io/
// and reads it back. Prints "removed N tets, manifold" when all is well; exits 1 otherwise.
#include <cautery/io/mesh_io.h>
#include <cautery/manifold_validator.h>
#include <cautery/plan.h>
#include <cautery/solver.h>
#include <cautery/tet_mesh.h>

#include <array>
#include <cstdio>
#include <exception>

namespace {

cautery::MeshData grid(int n) {
    cautery::MeshData m;
    const auto id = [n](int x, int y, int z) {
        return static_cast<std::uint32_t>(x + (n + 1) * (y + (n + 1) * z));
    };
    for (int z = 0; z <= n; ++z)
        for (int y = 0; y <= n; ++y)
            for (int x = 0; x <= n; ++x) m.points.push_back({double(x), double(y), double(z)});
    // The six tets of a cell around its diagonal, one per order of the three axis steps.
    const std::array<std::array<int, 3>, 6> orders{
        {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
    for (int z = 0; z < n; ++z)
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x)
                for (const auto& order : orders) {
                    std::array<int, 3> c{x, y, z};
                    std::array<std::uint32_t, 4> t{id(x, y, z), 0, 0, 0};
                    for (int k = 0; k < 3; ++k) {
                        ++c[order[k]];
                        t[k + 1] = id(c[0], c[1], c[2]);
                    }
                    m.tets.push_back(t);
                }
    return m;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: consumer OUT.vtk\n");
        return 2;
    }
    try {
        cautery::TetMesh mesh = cautery::TetMesh::build(grid(3));
        const std::size_t before = mesh.num_alive_tets();
        // The centre cell (1, 1, 1) is cell 13: its tets are 78..83, all interior.
        std::int32_t step = 0;
        for (std::uint32_t t = 78; t < 84; ++t) {
            if (!mesh.alive(cautery::TetId(t))) continue;
            const cautery::Plan plan = cautery::solve(mesh, cautery::TetId(t));
            if (!plan.resolved() || !cautery::apply_plan(mesh, plan, step++)) {
                std::fprintf(stderr, "tet %u: no plan\n", t);
                return 1;
            }
        }
        const cautery::MeshData out = mesh.to_data();
        if (!cautery::check_manifold(out).ok()) {
            std::fprintf(stderr, "not manifold after the removals\n");
            return 1;
        }
        cautery::write_mesh(argv[1], out);
        const cautery::ReadResult back = cautery::read_mesh(argv[1]);
        if (back.mesh.tets.size() != out.tets.size()) {
            std::fprintf(stderr, "read back %zu tets, wrote %zu\n", back.mesh.tets.size(),
                         out.tets.size());
            return 1;
        }
        std::printf("removed %zu tets, manifold\n", before - mesh.num_alive_tets());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
}
