#include "gen/tetgen_runner.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <utility>

#define TETLIBRARY
#include <tetgen.h>  // a system header (-isystem): its own warnings do not fail our build

// Set by the sanitizers' runtime when it is linked in (libFuzzer registers its crash dump there).
extern "C" void __sanitizer_set_death_callback(void (*callback)(void)) __attribute__((weak));

namespace cautery::gen::detail {

namespace {

bool write_all(int fd, const void* buffer, std::size_t size) {
    const char* p = static_cast<const char*>(buffer);
    while (size > 0) {
        const ssize_t n = write(fd, p, size);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        p += n;
        size -= static_cast<std::size_t>(n);
    }
    return true;
}

// Reads both pipes to their end (both at once, so that neither side can block the other).
// With a time limit (seconds > 0), gives up when it has passed: returns false then.
bool drain(int data_fd, int text_fd, std::string& data, std::string& text, double seconds) {
    using Clock = std::chrono::steady_clock;
    const auto deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(
                           std::chrono::duration<double>(seconds > 0 ? seconds : 0));
    pollfd fds[2] = {{data_fd, POLLIN, 0}, {text_fd, POLLIN, 0}};
    std::string* sink[2] = {&data, &text};
    int open_count = 2;
    char buffer[1 << 16];
    while (open_count > 0) {
        int wait_ms = -1;
        if (seconds > 0) {
            const auto left =
                std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
            if (left.count() <= 0) return false;
            wait_ms = static_cast<int>(
                std::min<std::chrono::milliseconds::rep>(left.count() + 1, 1 << 30));
        }
        const int ready = poll(fds, 2, wait_ms);
        if (ready < 0) {
            if (errno == EINTR) continue;
            return true;
        }
        if (ready == 0) continue;  // the deadline is checked above
        for (int i = 0; i < 2; ++i) {
            if (fds[i].fd < 0 || fds[i].revents == 0) continue;
            const ssize_t n = read(fds[i].fd, buffer, sizeof buffer);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) {
                fds[i].fd = -1;  // end of file (or error): stop polling it
                --open_count;
            } else {
                sink[i]->append(buffer, static_cast<std::size_t>(n));
            }
        }
    }
    return true;
}

std::string describe(int code) {
    switch (code) {
        case 1: return "out of memory";
        case 2: return "internal error";
        case 3: return "the input surface intersects itself";
        case 4: return "a very small input feature size was detected";
        case 5: return "two very close input facets were detected";
        case 10: return "input error";
        default: return "error code " + std::to_string(code);
    }
}

void fill_points(tetgenio& io, const std::vector<Point3>& points) {
    io.numberofpoints = static_cast<int>(points.size());
    io.pointlist = new double[3 * points.size()];
    for (std::size_t i = 0; i < points.size(); ++i) {
        io.pointlist[3 * i + 0] = points[i].x;
        io.pointlist[3 * i + 1] = points[i].y;
        io.pointlist[3 * i + 2] = points[i].z;
    }
}

MeshData to_mesh(const tetgenio& out) {
    if (out.numberofcorners != 4)
        throw std::runtime_error("TetGen returned " + std::to_string(out.numberofcorners) +
                                 " corners per tet");
    const auto np = static_cast<std::size_t>(out.numberofpoints);
    const auto nt = static_cast<std::size_t>(out.numberoftetrahedra);
    std::vector<Point3> all(np);
    for (std::size_t i = 0; i < np; ++i)
        all[i] = {out.pointlist[3 * i], out.pointlist[3 * i + 1], out.pointlist[3 * i + 2]};

    // Keep only used points, in their TetGen order.
    std::vector<std::uint32_t> remap(np, UINT32_MAX);
    for (std::size_t k = 0; k < 4 * nt; ++k) {
        const int v = out.tetrahedronlist[k] - out.firstnumber;
        if (v < 0 || static_cast<std::size_t>(v) >= np)
            throw std::runtime_error("TetGen returned a tet with vertex index out of range");
        remap[static_cast<std::size_t>(v)] = 0;
    }
    MeshData mesh;
    mesh.points.reserve(np);
    for (std::size_t i = 0; i < np; ++i)
        if (remap[i] == 0) {
            remap[i] = static_cast<std::uint32_t>(mesh.points.size());
            mesh.points.push_back(all[i]);
        }
    mesh.tets.resize(nt);
    for (std::size_t t = 0; t < nt; ++t) {
        std::array<std::uint32_t, 4> tet{};
        for (int i = 0; i < 4; ++i)
            tet[i] =
                remap[static_cast<std::size_t>(out.tetrahedronlist[4 * t + i] - out.firstnumber)];
        const auto& p = mesh.points;
        if (signed_volume(p[tet[0]], p[tet[1]], p[tet[2]], p[tet[3]]) < 0)
            std::swap(tet[2], tet[3]);
        mesh.tets[t] = tet;
    }
    return mesh;
}

// The Debian build of TetGen 1.5.0 cannot fail safely in-process: on an error it frees its memory
// pools in terminatetetgen() and again while unwinding, so the process dies (SIGSEGV) before the
// thrown int reaches any catch; a failed internal assert() aborts. So TetGen runs in a forked
// child, which sends the mesh (or its error code) back through a pipe; whatever TetGen prints
// comes back through a second pipe, for the error message.
struct ChildResult {
    bool waited = false;     // false if the host ignores SIGCHLD (the child was reaped for us)
    bool timed_out = false;  // the time limit passed: the child was killed
    int status = 0;
    std::string data, text;
};

ChildResult run_child(const std::string& switches, tetgenio& in, tetgenio* background,
                      double time_limit) {
    tetgenio out;
    ChildResult r;
    int data_pipe[2], text_pipe[2];
    if (pipe(data_pipe) != 0) throw std::runtime_error("TetGen runner: pipe() failed");
    if (pipe(text_pipe) != 0) {
        close(data_pipe[0]);
        close(data_pipe[1]);
        throw std::runtime_error("TetGen runner: pipe() failed");
    }
    std::fflush(stdout);
    std::fflush(stderr);
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid < 0) {
        for (int fd : {data_pipe[0], data_pipe[1], text_pipe[0], text_pipe[1]}) close(fd);
        throw std::runtime_error("TetGen runner: fork() failed");
    }
    if (pid == 0) {  // child: never returns, never runs the parent's exit handlers
        // Dies with its parent: a host killed mid-run (a fuzzer's timeout, Ctrl-C) must not leave
        // TetGen running on its own (one was found still busy 17 minutes after its fuzzer).
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (getppid() != parent) _exit(4);  // the parent was gone before prctl took effect
        // Keep only our pipes: a child must not hold the write ends of pipes that other threads
        // are waiting on (they would see no end of file until this child is gone).
        constexpr int kDataFd = 3;
        const int data_fd = fcntl(data_pipe[1], F_DUPFD, kDataFd + 1);  // out of the way first
        dup2(text_pipe[1], STDOUT_FILENO);
        dup2(text_pipe[1], STDERR_FILENO);
        dup2(data_fd, kDataFd);
        close_range(kDataFd + 1, ~0U, 0);
        data_pipe[1] = kDataFd;
        std::setvbuf(stdout, nullptr, _IONBF, 0);  // TetGen's last words must survive a crash
        // TetGen's death is reported by the parent; the host's crash handlers (a fuzzer's, which
        // would save the current input as a "crash" of the host) must not run here.
        for (int sig : {SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL}) std::signal(sig, SIG_DFL);
        if (&__sanitizer_set_death_callback != nullptr) __sanitizer_set_death_callback(nullptr);
        std::int64_t header[3] = {0, 0, 0};
        MeshData mesh;
        try {
            std::string sw = switches;  // tetrahedralize() wants a mutable C string
            tetrahedralize(sw.data(), &in, &out, nullptr, background);
            mesh = to_mesh(out);
            header[1] = static_cast<std::int64_t>(mesh.points.size());
            header[2] = static_cast<std::int64_t>(mesh.tets.size());
        } catch (int code) {  // what the library build throws (when it survives its own cleanup)
            header[0] = code == 0 ? -1 : code;
        } catch (const std::exception& e) {
            std::printf("%s\n", e.what());
            header[0] = 2;
        }
        std::fflush(stdout);
        bool ok = write_all(data_pipe[1], header, sizeof header);
        if (ok && header[0] == 0) {
            ok = write_all(data_pipe[1], mesh.points.data(), mesh.points.size() * sizeof(Point3)) &&
                 write_all(data_pipe[1], mesh.tets.data(), mesh.tets.size() * sizeof(mesh.tets[0]));
        }
        _exit(ok ? 0 : 3);
    }
    close(data_pipe[1]);
    close(text_pipe[1]);
    if (!drain(data_pipe[0], text_pipe[0], r.data, r.text, time_limit)) {
        kill(pid, SIGKILL);
        r.timed_out = true;
    }
    close(data_pipe[0]);
    close(text_pipe[0]);
    for (;;) {
        if (waitpid(pid, &r.status, 0) == pid) {
            r.waited = true;
            break;
        }
        if (errno != EINTR) break;  // ECHILD: SIGCHLD ignored by the host, child reaped already
    }
    return r;
}

}  // namespace

std::recursive_mutex& generation_lock() {
    static std::recursive_mutex lock;
    return lock;
}

MeshData run_tetgen(const Plc& plc, const std::string& switches, const SizeField* background,
                    double time_limit_seconds) {
    const std::lock_guard<std::recursive_mutex> hold(generation_lock());
    tetgenio in;
    tetgenio bg;
    in.firstnumber = 0;
    fill_points(in, plc.points);
    if (!plc.facets.empty()) {
        in.numberoffacets = static_cast<int>(plc.facets.size());
        in.facetlist = new tetgenio::facet[plc.facets.size()];
        for (std::size_t f = 0; f < plc.facets.size(); ++f) {
            tetgenio::facet& facet = in.facetlist[f];
            tetgenio::init(&facet);
            facet.numberofpolygons = 1;
            facet.polygonlist = new tetgenio::polygon[1];
            tetgenio::polygon& poly = facet.polygonlist[0];
            tetgenio::init(&poly);
            const auto& verts = plc.facets[f];
            poly.numberofvertices = static_cast<int>(verts.size());
            poly.vertexlist = new int[verts.size()];
            for (std::size_t k = 0; k < verts.size(); ++k)
                poly.vertexlist[k] = static_cast<int>(verts[k]);
        }
    }
    if (background != nullptr) {
        bg.firstnumber = 0;
        fill_points(bg, background->mesh.points);
        bg.numberoftetrahedra = static_cast<int>(background->mesh.tets.size());
        bg.numberofcorners = 4;
        bg.tetrahedronlist = new int[4 * background->mesh.tets.size()];
        for (std::size_t t = 0; t < background->mesh.tets.size(); ++t)
            for (int i = 0; i < 4; ++i)
                bg.tetrahedronlist[4 * t + i] = static_cast<int>(background->mesh.tets[t][i]);
        bg.numberofpointmtrs = 1;
        bg.pointmtrlist = new double[background->sizes.size()];
        for (std::size_t i = 0; i < background->sizes.size(); ++i)
            bg.pointmtrlist[i] = background->sizes[i];
    }

    ChildResult r =
        run_child(switches, in, background != nullptr ? &bg : nullptr, time_limit_seconds);
    const std::string what_ran = "TetGen (switches '" + switches + "', " +
                                 std::to_string(plc.points.size()) + " points, " +
                                 std::to_string(plc.facets.size()) + " facets)";
    if (r.timed_out) {
        char limit[32];
        std::snprintf(limit, sizeof limit, "%g", time_limit_seconds);
        throw std::runtime_error(what_ran + " did not finish within " + limit +
                                 " s and was stopped");
    }
    std::string& data = r.data;
    const bool waited = r.waited;
    const int status = r.status;
    std::string text;
    const auto failure = [&](const std::string& what) {
        std::string message = what_ran + " failed: " + what;
        // Quiet TetGen says nothing about what went wrong: run it again, talkative, for its words.
        text = r.text;
        if (text.empty() && switches.find('Q') != std::string::npos) {
            std::string loud = switches;
            loud.erase(std::remove(loud.begin(), loud.end(), 'Q'), loud.end());
            text =
                run_child(loud, in, background != nullptr ? &bg : nullptr, time_limit_seconds).text;
            if (text.size() > 1500)
                text = "..." + text.substr(text.size() - 1500);  // the end says it
        }
        while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
        if (!text.empty())
            message += "; it said: " + (text.size() > 2000 ? text.substr(0, 2000) + "..." : text);
        return std::runtime_error(message);
    };
    std::int64_t header[3] = {0, 0, 0};
    if (data.size() >= sizeof header) std::memcpy(header, data.data(), sizeof header);
    if (data.size() >= sizeof header && header[0] != 0)
        throw failure(describe(static_cast<int>(header[0])));
    if (waited && WIFSIGNALED(status))
        throw failure("it crashed (signal " + std::to_string(WTERMSIG(status)) + ")");
    if ((waited && (!WIFEXITED(status) || WEXITSTATUS(status) != 0)) || data.size() < sizeof header)
        throw failure("its process ended abnormally");
    const auto np = static_cast<std::size_t>(header[1]);
    const auto nt = static_cast<std::size_t>(header[2]);
    const std::size_t point_bytes = np * sizeof(Point3), tet_bytes = nt * 4 * sizeof(std::uint32_t);
    if (data.size() != sizeof header + point_bytes + tet_bytes) throw failure("truncated result");
    MeshData mesh;
    mesh.points.resize(np);
    mesh.tets.resize(nt);
    if (point_bytes > 0) std::memcpy(mesh.points.data(), data.data() + sizeof header, point_bytes);
    if (tet_bytes > 0)
        std::memcpy(mesh.tets.data(), data.data() + sizeof header + point_bytes, tet_bytes);
    return mesh;
}

}  // namespace cautery::gen::detail
