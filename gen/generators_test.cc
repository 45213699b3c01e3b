// Tests of the TetGen generators. Every mesh is judged twice: by core's independent validators
// (check_manifold, check_conformal_combinatorial) and by a brute-force check written here for
// these tests alone (it also checks that the tets are positive and fill their boundary).
#include "gen/generators.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "core/conformal_validator.h"
#include "core/manifold_validator.h"
#include "core/tet_mesh.h"
#include "gen/tetgen_runner.h"

namespace cautery::gen {
namespace {

using Tri = std::array<std::uint32_t, 3>;

Tri sorted(Tri f) {
    std::sort(f.begin(), f.end());
    return f;
}

// The faces of tet t, each oriented outward (t positively oriented).
std::array<Tri, 4> outward_faces(const std::array<std::uint32_t, 4>& t) {
    return {{{t[1], t[2], t[3]}, {t[0], t[3], t[2]}, {t[0], t[1], t[3]}, {t[0], t[2], t[1]}}};
}

// Boundary faces (in exactly one tet), outward.
std::vector<Tri> boundary_faces(const MeshData& m) {
    std::map<Tri, std::pair<int, Tri>> faces;
    for (const auto& t : m.tets)
        for (const Tri& f : outward_faces(t)) {
            auto& e = faces[sorted(f)];
            ++e.first;
            e.second = f;
        }
    std::vector<Tri> out;
    for (const auto& [key, e] : faces)
        if (e.first == 1) out.push_back(e.second);
    return out;
}

// Connected components of `items` where two items are joined when share(i, j).
template <class Share>
int components(std::size_t n, Share&& share) {
    std::vector<int> comp(n, -1);
    int count = 0;
    for (std::size_t s = 0; s < n; ++s) {
        if (comp[s] >= 0) continue;
        comp[s] = count;
        std::vector<std::size_t> stack{s};
        while (!stack.empty()) {
            const std::size_t i = stack.back();
            stack.pop_back();
            for (std::size_t j = 0; j < n; ++j)
                if (comp[j] < 0 && share(i, j)) {
                    comp[j] = count;
                    stack.push_back(j);
                }
        }
        ++count;
    }
    return count;
}

// Every problem found, one string each; empty means manifold and conformal.
// - tets: indices in range, four distinct vertices, positive volume, no face in three tets;
// - every used vertex's link (the faces opposite it) is a sphere (inner vertex) or a disk
//   (boundary vertex): every link edge in one or two link triangles, the link connected, no
//   pinched link vertex, Euler characteristic 2 (closed) or 1 (with boundary);
// - every edge's tets form one fan (connected through faces containing the edge);
// - the tets fill the volume their boundary encloses (no overlap, no fold).
std::vector<std::string> mesh_problems(const MeshData& m) {
    std::vector<std::string> problems;
    const auto complain = [&problems](const std::string& s) {
        if (problems.size() < 20) problems.push_back(s);
    };
    std::vector<std::vector<std::uint32_t>> star(m.points.size());
    double volume = 0;
    for (std::uint32_t t = 0; t < m.tets.size(); ++t) {
        const auto& v = m.tets[t];
        bool ok = true;
        for (int i = 0; i < 4; ++i) {
            if (v[i] >= m.points.size()) ok = false;
            for (int j = 0; j < i; ++j) ok = ok && v[i] != v[j];
        }
        if (!ok) {
            complain("tet " + std::to_string(t) + " has a bad or repeated vertex");
            continue;
        }
        const double vol =
            signed_volume(m.points[v[0]], m.points[v[1]], m.points[v[2]], m.points[v[3]]);
        if (!(vol > 0)) complain("tet " + std::to_string(t) + " has volume " + std::to_string(vol));
        volume += vol;
        for (auto x : v) star[x].push_back(t);
    }
    std::map<Tri, int> face_count;
    for (const auto& t : m.tets)
        for (const Tri& f : outward_faces(t)) ++face_count[sorted(f)];
    for (const auto& [f, c] : face_count)
        if (c > 2) complain("a face is in " + std::to_string(c) + " tets");

    for (std::uint32_t v = 0; v < m.points.size(); ++v) {
        if (star[v].empty()) {
            complain("vertex " + std::to_string(v) + " is in no tet");
            continue;
        }
        std::vector<Tri> link;
        for (std::uint32_t t : star[v]) {
            Tri f{};
            int k = 0;
            for (auto x : m.tets[t])
                if (x != v) f[k++] = x;
            link.push_back(sorted(f));
        }
        std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
        std::set<std::uint32_t> verts;
        for (const Tri& f : link) {
            for (int i = 0; i < 3; ++i) verts.insert(f[i]);
            ++edges[{f[0], f[1]}];
            ++edges[{f[0], f[2]}];
            ++edges[{f[1], f[2]}];
        }
        bool boundary = false, bad_edge = false;
        for (const auto& [e, c] : edges) {
            boundary = boundary || c == 1;
            bad_edge = bad_edge || c > 2;
        }
        const auto shares_edge = [&link](std::size_t i, std::size_t j) {
            int common = 0;
            for (auto a : link[i])
                for (auto b : link[j]) common += a == b;
            return common == 2;
        };
        const int pieces = components(link.size(), shares_edge);
        const long euler = static_cast<long>(verts.size()) - static_cast<long>(edges.size()) +
                           static_cast<long>(link.size());
        const std::string name = "vertex " + std::to_string(v);
        if (bad_edge) complain(name + ": a link edge is in more than two link triangles");
        if (pieces != 1) complain(name + ": link has " + std::to_string(pieces) + " components");
        if (euler != (boundary ? 1 : 2))
            complain(name + ": link Euler characteristic " + std::to_string(euler) +
                     (boundary ? " (disk expected)" : " (sphere expected)"));
        for (auto w : verts) {  // the link triangles around w must form one fan
            std::vector<std::size_t> around;
            for (std::size_t i = 0; i < link.size(); ++i)
                if (std::find(link[i].begin(), link[i].end(), w) != link[i].end())
                    around.push_back(i);
            const int fans = components(around.size(), [&](std::size_t i, std::size_t j) {
                return shares_edge(around[i], around[j]);
            });
            if (fans != 1) complain(name + ": link vertex " + std::to_string(w) + " is pinched");
        }
    }

    // Edge fans.
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> edge_tets;
    for (std::uint32_t t = 0; t < m.tets.size(); ++t)
        for (int i = 0; i < 4; ++i)
            for (int j = i + 1; j < 4; ++j) {
                const auto a = std::min(m.tets[t][i], m.tets[t][j]),
                           b = std::max(m.tets[t][i], m.tets[t][j]);
                edge_tets[{a, b}].push_back(t);
            }
    for (const auto& entry : edge_tets) {
        const auto& e = entry.first;
        const auto& ts = entry.second;  // not a structured binding: lambdas capture it below
        const auto shares_face = [&](std::size_t i, std::size_t j) {
            int common = 0;
            for (auto a : m.tets[ts[i]])
                for (auto b : m.tets[ts[j]]) common += a == b;
            return common == 3;  // both contain e, so the shared face contains e
        };
        const int fans = components(ts.size(), shares_face);
        if (fans != 1)
            complain("edge " + std::to_string(e.first) + "-" + std::to_string(e.second) +
                     ": fan of " + std::to_string(ts.size()) + " tets falls into " +
                     std::to_string(fans) + " pieces");
    }

    // Filling: the tets' volume equals the volume enclosed by the boundary faces.
    double enclosed = 0;
    for (const Tri& f : boundary_faces(m))
        enclosed += signed_volume({0, 0, 0}, m.points[f[0]], m.points[f[1]], m.points[f[2]]);
    if (std::abs(enclosed - volume) > 1e-9 * std::max(1.0, std::abs(volume)))
        complain("tets hold volume " + std::to_string(volume) + " but the boundary encloses " +
                 std::to_string(enclosed));
    return problems;
}

std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += x + "\n";
    return s;
}

// V - E + F of the boundary surface.
long surface_euler(const MeshData& m) {
    const std::vector<Tri> faces = boundary_faces(m);
    std::set<std::uint32_t> verts;
    std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (const Tri& f : faces)
        for (int i = 0; i < 3; ++i) {
            verts.insert(f[i]);
            edges.insert({std::min(f[i], f[(i + 1) % 3]), std::max(f[i], f[(i + 1) % 3])});
        }
    return static_cast<long>(verts.size()) - static_cast<long>(edges.size()) +
           static_cast<long>(faces.size());
}

double total_volume(const MeshData& m) {
    double v = 0;
    for (const auto& t : m.tets)
        v += signed_volume(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]);
    return v;
}

void expect_valid(const std::string& what, const MeshData& m) {
    ASSERT_FALSE(m.tets.empty()) << what;
    EXPECT_TRUE(m.removed_at.empty()) << what;
    const std::vector<std::string> problems = mesh_problems(m);
    EXPECT_TRUE(problems.empty()) << what << " is not a manifold conformal mesh:\n"
                                  << join(problems);
    const ManifoldReport manifold = check_manifold(m);
    EXPECT_TRUE(manifold.ok()) << what << ": check_manifold says\n" << manifold.summary();
    const ConformalReport conformal = check_conformal_combinatorial(m);
    EXPECT_TRUE(conformal.ok()) << what << ": check_conformal_combinatorial says\n"
                                << conformal.summary();
    TetMesh mesh;
    ASSERT_NO_THROW(mesh = TetMesh::build(m)) << what;
    EXPECT_EQ(mesh.num_alive_tets(), m.tets.size()) << what;
    EXPECT_EQ(mesh.num_surface_faces(), boundary_faces(m).size()) << what;
}

// Meshes several tests look at, generated once per test run (asan runs are slow).
const MeshData& cached(const std::string& shape, std::size_t target, std::uint64_t seed) {
    static std::map<std::tuple<std::string, std::size_t, std::uint64_t>, MeshData> cache;
    const auto key = std::make_tuple(shape, target, seed);
    auto it = cache.find(key);
    if (it == cache.end()) it = cache.emplace(key, generate(shape, target, seed)).first;
    return it->second;
}

void expect_near(const std::string& what, std::size_t n, std::size_t target, double tolerance) {
    const double ratio = static_cast<double>(n) / static_cast<double>(target);
    EXPECT_NEAR(ratio, 1.0, tolerance) << what << ": " << n << " tets for a target of " << target;
}

// ---------------------------------------------------------------------------------------------

TEST(Generators, ShapeNames) {
    const std::vector<std::string> expected = {"cube",      "sphere", "cylinder",  "sheet",
                                               "torus",     "liver",  "liver3970", "liver8454",
                                               "liver9933", "points"};
    EXPECT_EQ(shape_names(), expected);
}

// Every analytic shape at 1000 tets: valid, within +-15%.
TEST(Generators, EveryShapeAtASmallSizeIsValidAndNearTheTarget) {
    for (const std::string shape : {"cube", "sphere", "cylinder", "sheet", "torus", "points"}) {
        SCOPED_TRACE(shape);
        const MeshData& m = cached(shape, 1000, 1);
        expect_valid(shape, m);
        expect_near(shape, m.tets.size(), 1000, 0.15);
    }
    // The liver's surface is fixed (140 vertices): its smallest quality meshes have ~2000 tets.
    const MeshData& liver = cached("liver", 2500, 1);
    expect_valid("liver", liver);
    expect_near("liver", liver.tets.size(), 2500, 0.15);
}

// 200 tets is below what some shapes can do. Documented tolerances: the cube, sphere, cylinder,
// sheet and point set still fit +-15%; the torus cannot go below its coarsest 6 x 4 lattice
// (~330 tets) nor the liver below its bare surface mesh (~680 tets, no quality bound).
TEST(Generators, TinyTargetsGiveTheClosestMeshTheShapeAllows) {
    for (const std::string shape : {"cube", "sphere", "cylinder", "sheet", "points"}) {
        const MeshData m = generate(shape, 200, 3);
        expect_valid(shape, m);
        expect_near(shape, m.tets.size(), 200, 0.15);
    }
    const MeshData torus = generate("torus", 200, 3);
    expect_valid("torus", torus);
    EXPECT_LE(torus.tets.size(), 700u);
    const MeshData liver = generate("liver", 200, 3);
    expect_valid("liver", liver);
    EXPECT_LE(liver.tets.size(), 750u);
}

// Runs f in a child process (its own process group, so the TetGen child it forks dies with it);
// true when the child exits with status 0 within `seconds`. A hang becomes a failure.
template <class F>
bool finishes_within(double seconds, F&& f) {
    const pid_t pid = ::fork();
    if (pid < 0) return false;
    if (pid == 0) {
        ::setpgid(0, 0);
        ::_exit(f() ? 0 : 1);
    }
    ::setpgid(pid, pid);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    int status = 0;
    while (std::chrono::steady_clock::now() < deadline) {
        if (::waitpid(pid, &status, WNOHANG) == pid)
            return WIFEXITED(status) && WEXITSTATUS(status) == 0;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ::kill(-pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    return false;
}

// Regression (found by the props generators): below the sheet's floor the fit used to follow the
// count up a branch where the sheet grows thicker than wide, and never returned. Now a target
// of 5 or 12 gives the coarsest sheet, quickly.
TEST(Generators, SheetBelowItsFloorGivesTheCoarsestSheet) {
    for (const auto& [target, seed] :
         {std::pair<std::size_t, std::uint64_t>{5, 0}, {12, 1}, {5, 2}}) {
        // Copies: clang 14 cannot capture a structured binding in a lambda.
        const bool ok = finishes_within(60, [&, target = target, seed = seed] {
            const MeshData m = generate("sheet", target, seed);
            if (m.tets.empty() || m.tets.size() > 100) return false;
            return check_conformal_combinatorial(m).ok() && check_manifold(m).ok();
        });
        EXPECT_TRUE(ok) << "generate(\"sheet\", " << target << ", " << seed
                        << ") did not give a valid mesh of at most 100 tets within 60 s";
    }
}

TEST(Generators, ZeroMeansTheDefaultSize) {
    EXPECT_EQ(default_target("cube"), 10'000u);
    EXPECT_EQ(default_target("liver9933"), 9933u);
    const MeshData m = generate("points", 0, 5);
    expect_near("points", m.tets.size(), default_target("points"), 0.15);
}

TEST(Generators, Deterministic) {  // one shape per code path, against the meshes made earlier
    for (const std::string shape : {"cube", "torus", "sheet", "points", "liver"}) {
        const std::size_t target = shape == "liver" ? 2500 : 1000;
        const MeshData& a = cached(shape, target, 1);
        const MeshData b = generate(shape, target, 1);
        EXPECT_TRUE(a == b) << shape << " differs between two runs";
    }
}

TEST(Generators, TheSeedChangesTheMesh) {
    for (const std::string shape :
         {"cube", "sphere", "cylinder", "sheet", "torus", "points", "liver"}) {
        const std::size_t target = shape == "liver" ? 2500 : 1000;
        const MeshData& a = cached(shape, target, 1);
        const MeshData& b = cached(shape, target, 2);
        EXPECT_FALSE(a == b) << shape << ": seeds 1 and 2 give the same mesh";
        EXPECT_NE(a.points, b.points) << shape;
    }
}

TEST(Generators, SurfaceTopology) {
    EXPECT_EQ(surface_euler(cached("torus", 1000, 1)), 0);  // genus 1
    EXPECT_EQ(surface_euler(cached("torus", 3000, 1)), 0);
    EXPECT_EQ(surface_euler(cached("sphere", 1000, 1)), 2);
    EXPECT_EQ(surface_euler(cached("cube", 1000, 1)), 2);
    EXPECT_EQ(surface_euler(cached("cylinder", 1000, 1)), 2);
    EXPECT_EQ(surface_euler(cached("sheet", 1000, 1)), 2);
    EXPECT_EQ(surface_euler(cached("points", 1000, 1)), 2);
    EXPECT_EQ(surface_euler(cached("liver", 2500, 1)), 2);
}

TEST(Generators, ShapesHaveTheirVolumes) {
    constexpr double pi = std::numbers::pi;
    EXPECT_NEAR(total_volume(cached("cube", 1000, 1)), 1.0, 1e-9);
    // Polyhedral approximations lie inside the smooth shapes, a little smaller; at 3000 tets
    // (measured: sphere 93%, torus 80%, cylinder 94%; at 1000 tets 77%, 58%, 86%):
    const double sphere = total_volume(cached("sphere", 3000, 1));
    EXPECT_LT(sphere, 4.0 / 3.0 * pi);
    EXPECT_GT(sphere, 0.9 * 4.0 / 3.0 * pi);
    const double torus = total_volume(cached("torus", 3000, 1));
    EXPECT_LT(torus, 2 * pi * pi * kTorusMajorRadius * kTorusMinorRadius * kTorusMinorRadius);
    EXPECT_GT(torus,
              0.75 * 2 * pi * pi * kTorusMajorRadius * kTorusMinorRadius * kTorusMinorRadius);
    const double cylinder = total_volume(cached("cylinder", 3000, 1));
    EXPECT_LT(cylinder, pi * kCylinderRadius * kCylinderRadius * kCylinderHeight);
    EXPECT_GT(cylinder, 0.9 * pi * kCylinderRadius * kCylinderRadius * kCylinderHeight);
    // Random points in the unit cube: the hull holds most of it (89% with ~470 points).
    const double hull = total_volume(cached("points", 3000, 1));
    EXPECT_LT(hull, 1.0);
    EXPECT_GT(hull, 0.85);
}

// The sheet is two tets thick: a shortest path of mesh edges from its bottom face to its top face
// has two edges (vertices on three levels: bottom, middle, top), and almost every tet touches the
// surface. (For scale: one layer of tets, all vertices on the surface, gives one edge, and a
// vertical line then crosses about 3.3 tets; two layers give about 6.9.)
TEST(Generators, SheetIsTwoTetsThick) {
    for (std::size_t target : {3000, 10000}) {
        SCOPED_TRACE(target);
        const MeshData& m = cached("sheet", target, 1);
        expect_valid("sheet", m);
        expect_near("sheet", m.tets.size(), target, 0.15);
        double zmax = 0, xmax = 0;
        for (const Point3& p : m.points) {
            zmax = std::max(zmax, p.z);
            xmax = std::max(xmax, p.x);
        }
        EXPECT_EQ(xmax, kSheetSide);
        EXPECT_LT(zmax, 0.2 * kSheetSide);  // thin (0.15 at 3000 tets, 0.08 at 10000)
        EXPECT_NEAR(total_volume(m), zmax * kSheetSide * kSheetSide, 1e-9);
        const double hops = mean_edge_hops_across(m, 0.1, 0.9, 0.1, 0.9);
        EXPECT_GE(hops, 1.7);
        EXPECT_LE(hops, 2.3);
        // Tets with a vertex on the surface.
        std::vector<char> on_surface(m.points.size(), 0);
        for (const Tri& f : boundary_faces(m))
            for (auto v : f) on_surface[v] = 1;
        std::size_t touching = 0;
        for (const auto& t : m.tets)
            touching +=
                (on_surface[t[0]] || on_surface[t[1]] || on_surface[t[2]] || on_surface[t[3]]) ? 1
                                                                                               : 0;
        EXPECT_GT(static_cast<double>(touching), 0.97 * static_cast<double>(m.tets.size()));
        const double crossed = mean_tets_crossed(m, 0.1, 0.9, 0.1, 0.9, 50, 3);
        EXPECT_GT(crossed, 5.0);
        EXPECT_LT(crossed, 9.0);
    }
}

TEST(Generators, MeanTetsCrossedCountsAStackOfCubes) {
    // Two unit cubes stacked along z, each cut into 6 tets around its main diagonal (every
    // vertical line through a cube crosses 3 of its tets).
    MeshData m;
    for (int z = 0; z <= 2; ++z)
        for (int y = 0; y <= 1; ++y)
            for (int x = 0; x <= 1; ++x) m.points.push_back({double(x), double(y), double(z)});
    const auto id = [](int x, int y, int z) {
        return static_cast<std::uint32_t>(x + 2 * y + 4 * z);
    };
    for (int z = 0; z < 2; ++z) {
        const std::array<std::array<int, 3>, 6> orders = {
            {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
        for (const auto& o : orders) {  // path 000 -> e_o0 -> e_o0 + e_o1 -> 111
            std::array<int, 3> c{0, 0, 0};
            std::array<std::uint32_t, 4> t{};
            t[0] = id(0, 0, z);
            for (int k = 0; k < 3; ++k) {
                c[o[k]] = 1;
                t[k + 1] = id(c[0], c[1], z + c[2]);
            }
            if (signed_volume(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) < 0)
                std::swap(t[2], t[3]);
            m.tets.push_back(t);
        }
    }
    ASSERT_TRUE(mesh_problems(m).empty()) << join(mesh_problems(m));
    EXPECT_NEAR(mean_tets_crossed(m, 0.01, 0.99, 0.01, 0.99, 100, 1), 6.0, 1e-12);
    EXPECT_NEAR(mean_edge_hops_across(m, 0, 1, 0, 1), 2.0, 1e-12);
}

// The paper's livers: meshes 3 and 4 (uniform) and 5 (refined inside a ball).
TEST(Generators, LiversHaveThePapersSizes) {
    const std::pair<const char*, std::size_t> livers[] = {
        {"liver3970", 3970}, {"liver8454", 8454}, {"liver9933", 9933}};
    for (const auto& [name, count] : livers) {
        const MeshData& m = cached(name, 0, 1);
        expect_valid(name, m);
        expect_near(name, m.tets.size(), count, 0.10);
        EXPECT_EQ(surface_euler(m), 2) << name;
    }
}

TEST(Generators, Liver9933IsFineInsideTheBallAndCoarseOutside) {
    const MeshData& m = cached("liver9933", 0, 1);
    EXPECT_TRUE(m == generate("liver9933", 0, 1)) << "liver9933 differs between two runs";
    double vin = 0, vout = 0;
    std::size_t nin = 0, nout = 0;
    for (const auto& t : m.tets) {
        const Point3 c = 0.25 * (m.points[t[0]] + m.points[t[1]] + m.points[t[2]] + m.points[t[3]]);
        const double v =
            signed_volume(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]);
        if (squared_distance(c, kLiverRefinedCentre) < kLiverRefinedRadius * kLiverRefinedRadius) {
            vin += v;
            ++nin;
        } else {
            vout += v;
            ++nout;
        }
    }
    ASSERT_GT(nin, 0u);
    ASSERT_GT(nout, 0u);
    // The ball holds about a third of the liver and most of its tets, each several times smaller.
    EXPECT_GT(vin / (vin + vout), 0.2);
    EXPECT_LT(vin / (vin + vout), 0.45);
    EXPECT_GT(nin, nout);
    EXPECT_GT((vout / nout) / (vin / nin), 3.0);
    // The centre is on the liver's surface.
    bool found = false;
    for (const Point3& p : liver_surface().points) found = found || p == kLiverRefinedCentre;
    EXPECT_TRUE(found);
}

TEST(Generators, UnknownShapeThrowsNamingIt) {
    try {
        (void)generate("dodecahedron", 100, 1);
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("dodecahedron"), std::string::npos) << what;
        for (const std::string& name : shape_names())
            EXPECT_NE(what.find(name), std::string::npos) << what;
    }
    EXPECT_THROW((void)default_target("dodecahedron"), std::invalid_argument);
}

TEST(Generators, AbsurdSizesThrow) {
    EXPECT_THROW((void)generate("cube", kMaxTargetTets + 1, 1), std::invalid_argument);
    EXPECT_THROW((void)generate("cube", static_cast<std::size_t>(-1), 1), std::invalid_argument);
}

// TetGen failures become exceptions, whatever TetGen does (Debian's 1.5.0 crashes in its own
// error path: the runner keeps it in a child process).
TEST(Generators, TetGenFailureIsARuntimeError) {
    detail::Plc plc;  // two unit cubes, the second shifted by half: their faces cross
    for (double s : {0.0, 0.5})
        for (int i = 0; i < 8; ++i)
            plc.points.push_back({(i & 1) + s, ((i >> 1) & 1) + s, ((i >> 2) & 1) + s});
    for (std::uint32_t o : {0u, 8u})
        for (const auto& f : std::vector<std::vector<std::uint32_t>>{{0, 2, 3, 1},
                                                                     {4, 5, 7, 6},
                                                                     {0, 1, 5, 4},
                                                                     {2, 6, 7, 3},
                                                                     {0, 4, 6, 2},
                                                                     {1, 3, 7, 5}})
            plc.facets.push_back({f[0] + o, f[1] + o, f[2] + o, f[3] + o});
    try {
        (void)detail::run_tetgen(plc, "pQ");
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("TetGen"), std::string::npos) << what;
        EXPECT_NE(what.find("it said: "), std::string::npos) << what;  // TetGen's own words
    }
    // Degenerate input that TetGen may answer with no tets at all: no exception but an empty mesh
    // or a runtime_error, and no undefined behaviour on the way (the asan preset checks that).
    detail::Plc flat;
    flat.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
    try {
        const MeshData m = detail::run_tetgen(flat, "Q");
        EXPECT_TRUE(m.tets.empty());
    } catch (const std::runtime_error&) {
    }
    // And the runner still works afterwards.
    plc.points.resize(8);
    plc.facets.resize(6);
    EXPECT_EQ(detail::run_tetgen(plc, "pQ").points.size(), 8u);
}

// A run past its time limit is stopped and reported (the fuzz target's guard against TetGen
// inputs that never finish); without a limit the same job completes.
TEST(Generators, TetGenPastItsTimeLimitIsStopped) {
    detail::Plc cube;
    for (int i = 0; i < 8; ++i)
        cube.points.push_back({double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)});
    cube.facets = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                   {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    const auto start = std::chrono::steady_clock::now();
    try {
        (void)detail::run_tetgen(cube, "pQq1.4a0.000002", nullptr, 0.2);  // ~3 million tets
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("did not finish within 0.2 s"), std::string::npos) << what;
    }
    const double took =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(took, 60.0) << "the limit did not stop the run";
    EXPECT_EQ(detail::run_tetgen(cube, "pQ", nullptr, 30).points.size(), 8u);
}

// Concurrent calls are safe (serialized) and give the same meshes as serial ones.
TEST(Generators, ConcurrentCallsAgreeWithSerialOnes) {
    const std::vector<std::pair<std::string, std::size_t>> jobs = {
        {"cube", 1000}, {"torus", 1000}, {"sheet", 1000}, {"points", 1000}};
    std::vector<MeshData> results(jobs.size());
    std::vector<std::thread> threads;
    for (std::size_t i = 0; i < jobs.size(); ++i)
        threads.emplace_back([&, i] { results[i] = generate(jobs[i].first, jobs[i].second, 1); });
    for (auto& t : threads) t.join();
    for (std::size_t i = 0; i < jobs.size(); ++i)
        EXPECT_TRUE(results[i] == cached(jobs[i].first, jobs[i].second, 1)) << jobs[i].first;
}

// The compiled-in surface is the boundary of data/meshes/liver.msh, as data/liver/ keeps it.
TEST(Generators, LiverSurfaceIsTheBoundaryOfLiverMsh) {
    const Surface s = liver_surface();
    EXPECT_EQ(s.points.size(), 140u);
    EXPECT_EQ(s.triangles.size(), 276u);

    // Read liver.msh ($NOD / $ELM) and take the faces that belong to one tet.
    std::ifstream in(std::string(CAUTERY_DATA_DIR) + "/meshes/liver.msh");
    ASSERT_TRUE(in) << "cannot open liver.msh";
    std::string tag;
    std::map<int, Point3> nodes;
    std::vector<std::array<int, 4>> tets;
    while (in >> tag) {
        if (tag == "$NOD") {
            int n;
            in >> n;
            for (int i = 0; i < n; ++i) {
                int id;
                Point3 p;
                in >> id >> p.x >> p.y >> p.z;
                nodes[id] = p;
            }
        } else if (tag == "$ELM") {
            int n;
            in >> n;
            for (int i = 0; i < n; ++i) {
                int id, type, phys, elem, count;
                std::array<int, 4> t{};
                in >> id >> type >> phys >> elem >> count >> t[0] >> t[1] >> t[2] >> t[3];
                tets.push_back(t);
            }
        }
    }
    ASSERT_EQ(tets.size(), 596u);
    std::map<std::array<int, 3>, int> count;
    for (const auto& t : tets)
        for (int k = 0; k < 4; ++k) {
            std::array<int, 3> f{};
            for (int i = 0, j = 0; i < 4; ++i)
                if (i != k) f[j++] = t[i];
            std::sort(f.begin(), f.end());
            ++count[f];
        }
    std::set<std::array<double, 9>> expected, got;
    const auto key = [](Point3 a, Point3 b, Point3 c) {  // a triangle by its sorted corners
        std::array<Point3, 3> p{a, b, c};
        std::sort(p.begin(), p.end(), [](const Point3& u, const Point3& v) {
            return std::tie(u.x, u.y, u.z) < std::tie(v.x, v.y, v.z);
        });
        return std::array<double, 9>{p[0].x, p[0].y, p[0].z, p[1].x, p[1].y,
                                     p[1].z, p[2].x, p[2].y, p[2].z};
    };
    for (const auto& [f, c] : count)
        if (c == 1) expected.insert(key(nodes[f[0]], nodes[f[1]], nodes[f[2]]));
    for (const auto& t : s.triangles)
        got.insert(key(s.points[t[0]], s.points[t[1]], s.points[t[2]]));
    EXPECT_EQ(got, expected);

    // Outward and consistently oriented: every directed edge once, positive enclosed volume.
    std::set<std::pair<std::uint32_t, std::uint32_t>> directed;
    double volume = 0;
    for (const auto& t : s.triangles) {
        for (int i = 0; i < 3; ++i) EXPECT_TRUE(directed.insert({t[i], t[(i + 1) % 3]}).second);
        volume += signed_volume({0, 0, 0}, s.points[t[0]], s.points[t[1]], s.points[t[2]]);
    }
    for (const auto& [a, b] : directed) EXPECT_TRUE(directed.count({b, a})) << a << " " << b;
    EXPECT_GT(volume, 30.0);

    // data/liver/liver_surface.smesh holds the same numbers.
    std::ifstream smesh(std::string(CAUTERY_DATA_DIR) + "/liver/liver_surface.smesh");
    ASSERT_TRUE(smesh) << "cannot open liver_surface.smesh";
    std::vector<std::string> lines;
    for (std::string line; std::getline(smesh, line);)
        if (!line.empty() && line[0] != '#') lines.push_back(line);
    std::istringstream head(lines.at(0));
    std::size_t np = 0;
    head >> np;
    ASSERT_EQ(np, s.points.size());
    for (std::size_t i = 0; i < np; ++i) {
        std::istringstream row(lines.at(1 + i));
        std::size_t id;
        Point3 p;
        row >> id >> p.x >> p.y >> p.z;
        EXPECT_EQ(p, s.points[i]) << "vertex " << i;
    }
    std::istringstream fhead(lines.at(1 + np));
    std::size_t nf = 0;
    fhead >> nf;
    ASSERT_EQ(nf, s.triangles.size());
    for (std::size_t i = 0; i < nf; ++i) {
        std::istringstream row(lines.at(2 + np + i));
        std::size_t k;
        std::array<std::uint32_t, 3> t{};
        row >> k >> t[0] >> t[1] >> t[2];
        EXPECT_EQ(t, s.triangles[i]) << "triangle " << i;
    }
}

// The checker above must be able to say no.
TEST(Generators, TheCheckerRejectsBadMeshes) {
    MeshData two;  // two tets sharing only a vertex: a pinched vertex link
    two.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
    two.tets = {{0, 1, 2, 3}, {0, 4, 6, 5}};
    for (auto& t : two.tets)
        if (signed_volume(two.points[t[0]], two.points[t[1]], two.points[t[2]], two.points[t[3]]) <
            0)
            std::swap(t[2], t[3]);
    EXPECT_FALSE(mesh_problems(two).empty());

    MeshData bowtie;  // two tets sharing only an edge: the edge fan has two pieces
    bowtie.points = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0.5}, {1, 1, 0.5}, {-1, 0, 0.5}, {-1, -1, 0.5}};
    bowtie.tets = {{0, 1, 2, 3}, {0, 1, 4, 5}};
    for (auto& t : bowtie.tets)
        if (signed_volume(bowtie.points[t[0]], bowtie.points[t[1]], bowtie.points[t[2]],
                          bowtie.points[t[3]]) < 0)
            std::swap(t[2], t[3]);
    EXPECT_FALSE(mesh_problems(bowtie).empty());

    MeshData overlap = cached("cube", 1000, 1);  // a copy of a tet on top of the mesh
    overlap.tets.push_back(overlap.tets.front());
    std::swap(overlap.tets.back()[0], overlap.tets.back()[1]);
    std::swap(overlap.tets.back()[2], overlap.tets.back()[3]);
    EXPECT_FALSE(mesh_problems(overlap).empty());

    MeshData inverted = cached("cube", 1000, 1);
    std::swap(inverted.tets[0][0], inverted.tets[0][1]);
    EXPECT_FALSE(mesh_problems(inverted).empty());
}

}  // namespace
}  // namespace cautery::gen
