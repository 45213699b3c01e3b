// Measures the generators: count, time, tets per second; for a sheet also its thickness.
//   gen_measure SHAPE [TARGET [SEED]]
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "gen/generators.h"

// CPU time of this process and of its finished children (TetGen runs in child processes).
static double cpu_seconds() {
    double total = 0;
    for (int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
        rusage u{};
        getrusage(who, &u);
        total += static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
                 1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
    }
    return total;
}

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s SHAPE [TARGET [SEED]]\n", argv[0]);
        return 2;
    }
    const std::string shape = argv[1];
    const std::size_t target = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 0;
    const std::uint64_t seed = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 1;
    const double c0 = cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    const cautery::MeshData mesh = cautery::gen::generate(shape, target, seed);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = cpu_seconds() - c0;
    std::printf(
        "%s target %zu seed %llu: %zu tets, %zu points; wall %.3f s (%.0f tets/s), cpu %.3f s "
        "(%.0f tets/s)\n",
        shape.c_str(), target, static_cast<unsigned long long>(seed), mesh.tets.size(),
        mesh.points.size(), s, static_cast<double>(mesh.tets.size()) / s, cpu,
        static_cast<double>(mesh.tets.size()) / cpu);
    if (shape == "liver9933") {
        std::size_t inside = 0;
        double vin = 0, vall = 0;
        for (const auto& t : mesh.tets) {
            const auto& p = mesh.points;
            const cautery::Point3 c = 0.25 * (p[t[0]] + p[t[1]] + p[t[2]] + p[t[3]]);
            const double v = cautery::signed_volume(p[t[0]], p[t[1]], p[t[2]], p[t[3]]);
            vall += v;
            if (cautery::squared_distance(c, cautery::gen::kLiverRefinedCentre) <
                cautery::gen::kLiverRefinedRadius * cautery::gen::kLiverRefinedRadius) {
                ++inside;
                vin += v;
            }
        }
        std::printf(
            "  refined ball: %zu tets (%.0f%%) in %.0f%% of the volume; mean tet volume inside "
            "%.4g, outside %.4g\n",
            inside, 100.0 * inside / mesh.tets.size(), 100.0 * vin / vall, vin / inside,
            (vall - vin) / (mesh.tets.size() - inside));
    }
    if (shape == "sheet") {
        double zmax = 0;
        for (const auto& p : mesh.points) zmax = std::max(zmax, p.z);
        // Boundary faces: faces in one tet.
        std::map<std::array<std::uint32_t, 3>, int> faces;
        for (const auto& t : mesh.tets)
            for (int k = 0; k < 4; ++k) {
                std::array<std::uint32_t, 3> f{};
                for (int i = 0, j = 0; i < 4; ++i)
                    if (i != k) f[j++] = t[i];
                std::sort(f.begin(), f.end());
                ++faces[f];
            }
        std::vector<char> on_surface(mesh.points.size(), 0);
        for (const auto& [f, c] : faces)
            if (c == 1)
                for (auto v : f) on_surface[v] = 1;
        std::size_t touch_vertex = 0, touch_face = 0, interior_vertices = 0;
        for (const auto& t : mesh.tets) {
            bool v = false;
            for (auto x : t) v = v || on_surface[x];
            touch_vertex += v;
            int nf = 0;
            for (int k = 0; k < 4; ++k) {
                std::array<std::uint32_t, 3> f{};
                for (int i = 0, j = 0; i < 4; ++i)
                    if (i != k) f[j++] = t[i];
                std::sort(f.begin(), f.end());
                nf += faces[f] == 1;
            }
            touch_face += nf > 0;
        }
        for (char c : on_surface) interior_vertices += !c;
        const double layers = cautery::gen::mean_tets_crossed(mesh, 0.1, 0.9, 0.1, 0.9, 400, 7);
        const double n = static_cast<double>(mesh.tets.size());
        const double hops = cautery::gen::mean_edge_hops_across(mesh, 0.1, 0.9, 0.1, 0.9);
        std::printf("  edges from the bottom face to the top face: %.2f on average\n", hops);
        std::printf(
            "  thickness %.5f; line normal to the sheet crosses %.2f tets on average;\n"
            "  tets with a boundary vertex %.1f%%, with a boundary face %.1f%%; interior vertices "
            "%zu\n",
            zmax, layers, 100.0 * touch_vertex / n, 100.0 * touch_face / n, interior_vertices);
    }
    return 0;
}
