#include "sim/surface_plot.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace cautery::sim {

namespace {

void append(std::string& out, double d) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, d);
    out.append(buf, r.ptr);
}

//! gnuplot's string literal for `s` (single quotes; a quote is doubled).
std::string quoted(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
    return q + "'";
}

int run_gnuplot(const std::string& script_path) {
    const char* argv[] = {"gnuplot", script_path.c_str(), nullptr};
    pid_t pid = 0;
    const int rc =
        posix_spawnp(&pid, "gnuplot", nullptr, nullptr, const_cast<char* const*>(argv), environ);
    if (rc != 0) return -rc;
    int status = 0;
    while (waitpid(pid, &status, 0) < 0)
        if (errno != EINTR) return -errno;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

}  // namespace

void plot_surface_png(const TetMesh& mesh, const std::string& png_path, const std::string& title) {
    std::string original, cut;
    std::size_t n_original = 0, n_cut = 0;
    for (std::uint32_t i = 0; i < mesh.num_tets(); ++i) {
        const TetId t(i);
        if (!mesh.alive(t)) continue;
        for (int f = 0; f < 4; ++f) {
            if (!mesh.is_surface_face(t, f)) continue;
            // A face with a (now dead) neighbour as built was inside the organ: the cut made it.
            const bool exposed = mesh.raw_neighbor(t, f).valid();
            std::string& out = exposed ? cut : original;
            (exposed ? n_cut : n_original) += 1;
            // Outward orientation (away from the tet's fourth corner), so that gnuplot's
            // lighting shades every face the same way round.
            std::array<Point3, 3> tri;
            for (int k = 0; k < 3; ++k) tri[k] = mesh.point(mesh.vertex(t, kFaceVertices[f][k]));
            if (dot(cross(tri[1] - tri[0], tri[2] - tri[0]),
                    mesh.point(mesh.vertex(t, f)) - tri[0]) > 0)
                std::swap(tri[1], tri[2]);
            for (const Point3& p : tri) {
                append(out, p.x);
                out += ' ';
                append(out, p.y);
                out += ' ';
                append(out, p.z);
                out += '\n';
            }
            out += '\n';
        }
    }
    if (n_original + n_cut == 0) throw std::runtime_error(png_path + ": nothing left to draw");

    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path dir = fs::temp_directory_path(ec) /
                         ("cautery-plot-" + std::to_string(static_cast<long>(::getpid())));
    fs::create_directories(dir, ec);
    if (ec)
        throw std::runtime_error(png_path + ": cannot make a temporary directory: " + ec.message());
    const fs::path data = dir / "surface.dat", script = dir / "plot.gp";
    {
        std::ofstream d(data);
        // Two data blocks (index 0: original surface, 1: cut), separated by two blank lines.
        d << original << "\n\n" << (n_cut > 0 ? cut : std::string("\n"));
        std::ofstream g(script);
        g << "set terminal pngcairo size 1000,800 enhanced font 'sans,11'\n"
          << "set output " << quoted(png_path) << "\n"
          << "set title " << quoted(title) << " noenhanced\n"
          << "set view 55, 30, 1.6\nset view equal xyz\nunset border\nunset tics\nunset key\n"
          << "set pm3d depthorder border lc rgb '#9a928a' lw 0.1\n"
          << "set pm3d lighting primary 0.45 specular 0.15\n"
          << "splot " << quoted(data.string())
          << " index 0 with polygons fs solid 1.0 fc rgb '#c8c0b8'";
        if (n_cut > 0)
            g << ", " << quoted(data.string())
              << " index 1 with polygons fs solid 1.0 fc rgb '#e02818'";
        g << "\n";
        if (!d || !g)
            throw std::runtime_error(png_path + ": cannot write the gnuplot input in " +
                                     dir.string());
    }
    const int rc = run_gnuplot(script.string());
    fs::remove_all(dir, ec);
    if (rc < 0)
        throw std::runtime_error(png_path + ": cannot run gnuplot (" + std::strerror(-rc) +
                                 "); install it (Debian: gnuplot-nox)");
    if (rc != 0)
        throw std::runtime_error(png_path + ": gnuplot failed (exit status " + std::to_string(rc) +
                                 ")");
    if (!fs::exists(png_path, ec)) throw std::runtime_error(png_path + ": gnuplot wrote no file");
}

}  // namespace cautery::sim
