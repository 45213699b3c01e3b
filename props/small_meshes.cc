// The catalogue is built from three kinds of pieces: hand-placed geometric meshes (regular rings,
// bipyramids, grids, the paper's figures), meshes enumerated combinatorially (cones over every
// small triangulated sphere and disk), and one TetGen sheet. Enumerated meshes isomorphic to a
// geometric one are left out, so no mesh is explored twice.
#include "props/small_meshes.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <numeric>
#include <set>
#include <stdexcept>

#include "core/manifold_validator.h"
#include "core/split_mix64.h"
#include "gen/generators.h"
#include "testkit/grid_mesh.h"

namespace cautery::props {

namespace {

constexpr std::uint32_t kNo = 0xffffffffu;

template <std::size_t N>
using Simplex = std::array<std::uint32_t, N>;

// For each simplex and each corner i, the simplex across the ridge opposite i, or kNo.
template <std::size_t N>
std::vector<Simplex<N>> ridge_neighbours(const std::vector<Simplex<N>>& s) {
    std::map<std::array<std::uint32_t, N - 1>, std::vector<std::pair<std::uint32_t, int>>> ridges;
    for (std::uint32_t t = 0; t < s.size(); ++t)
        for (std::size_t i = 0; i < N; ++i) {
            std::array<std::uint32_t, N - 1> key{};
            for (std::size_t k = 0, j = 0; k < N; ++k)
                if (k != i) key[j++] = s[t][k];
            std::sort(key.begin(), key.end());
            ridges[key].emplace_back(t, static_cast<int>(i));
        }
    std::vector<Simplex<N>> nb(s.size());
    for (auto& n : nb) n.fill(kNo);
    for (const auto& [key, in] : ridges) {
        if (in.size() > 2) throw std::invalid_argument("small_meshes: a ridge in 3 or more cells");
        if (in.size() == 2) {
            nb[in[0].first][static_cast<std::size_t>(in[0].second)] = in[1].first;
            nb[in[1].first][static_cast<std::size_t>(in[1].second)] = in[0].first;
        }
    }
    return nb;
}

template <std::size_t N>
struct Relabelling {
    std::vector<Simplex<N>> code;      // the simplices in the new labels, each and all sorted
    std::vector<std::uint32_t> label;  // new label of each old vertex (kNo if unused)
};

// Labels the corners of simplex `start` 0..N-1 in `order`, then walks the simplices breadth
// first across ridges, the ridges of each simplex taken by the label of the corner they omit;
// each newly met vertex takes the next label. Two flags related by an isomorphism give the same
// code, so the least code over all flags is a canonical form. False if not ridge-connected.
template <std::size_t N>
bool relabel(const std::vector<Simplex<N>>& s, const std::vector<Simplex<N>>& nb,
             std::size_t num_vertices, std::uint32_t start, const std::array<int, N>& order,
             Relabelling<N>& out) {
    out.label.assign(num_vertices, kNo);
    std::uint32_t next = 0;
    for (std::size_t k = 0; k < N; ++k)
        out.label[s[start][static_cast<std::size_t>(order[k])]] = next++;
    std::vector<char> seen(s.size(), 0);
    std::vector<std::uint32_t> queue{start};
    seen[start] = 1;
    for (std::size_t q = 0; q < queue.size(); ++q) {
        const std::uint32_t t = queue[q];
        std::array<std::size_t, N> corners{};
        std::iota(corners.begin(), corners.end(), std::size_t{0});
        std::sort(corners.begin(), corners.end(), [&](std::size_t a, std::size_t b) {
            return out.label[s[t][a]] < out.label[s[t][b]];
        });
        for (std::size_t i : corners) {
            const std::uint32_t n = nb[t][i];
            if (n == kNo || seen[n]) continue;
            for (std::uint32_t v : s[n])
                if (out.label[v] == kNo) out.label[v] = next++;
            seen[n] = 1;
            queue.push_back(n);
        }
    }
    if (queue.size() != s.size()) return false;
    out.code.clear();
    for (const auto& x : s) {
        Simplex<N> y{};
        for (std::size_t k = 0; k < N; ++k) y[k] = out.label[x[k]];
        std::sort(y.begin(), y.end());
        out.code.push_back(y);
    }
    std::sort(out.code.begin(), out.code.end());
    return true;
}

template <std::size_t N>
std::vector<std::array<int, N>> orders() {
    std::array<int, N> p{};
    std::iota(p.begin(), p.end(), 0);
    std::vector<std::array<int, N>> all;
    do all.push_back(p);
    while (std::next_permutation(p.begin(), p.end()));
    return all;
}

template <std::size_t N>
std::size_t vertex_count(const std::vector<Simplex<N>>& s) {
    std::uint32_t n = 0;
    for (const auto& x : s)
        for (std::uint32_t v : x) n = std::max(n, v + 1);
    return n;
}

template <std::size_t N>
std::vector<Simplex<N>> canonical(const std::vector<Simplex<N>>& s) {
    const auto nb = ridge_neighbours(s);
    const std::size_t nv = vertex_count(s);
    std::vector<Simplex<N>> best;
    Relabelling<N> r;
    for (std::uint32_t t = 0; t < s.size(); ++t)
        for (const auto& o : orders<N>())
            if (relabel(s, nb, nv, t, o, r) && (best.empty() || r.code < best)) best = r.code;
    return best;
}

// --- enumerated triangulations ---

std::vector<Triangle> bipyramid(int ring) {
    std::vector<Triangle> tris;
    const auto r = [&](int i) { return static_cast<std::uint32_t>(2 + (i % ring)); };
    for (int i = 0; i < ring; ++i) {
        tris.push_back({0, r(i), r(i + 1)});
        tris.push_back({1, r(i), r(i + 1)});
    }
    return tris;
}

// Every flip of an edge (a, b) whose triangles are (a, b, c), (a, b, d) into (c, d), where
// that keeps the surface simplicial (no edge (c, d) yet, a and b keep degree 3 or more).
std::vector<std::vector<Triangle>> flips(const std::vector<Triangle>& tris) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> edges;
    std::map<std::uint32_t, int> degree;
    for (std::size_t t = 0; t < tris.size(); ++t)
        for (int i = 0; i < 3; ++i)
            for (int j = i + 1; j < 3; ++j) {
                auto a = tris[t][static_cast<std::size_t>(i)];
                auto b = tris[t][static_cast<std::size_t>(j)];
                edges[{std::min(a, b), std::max(a, b)}].push_back(t);
            }
    for (const auto& [e, ts] : edges) {
        ++degree[e.first];
        ++degree[e.second];
    }
    std::vector<std::vector<Triangle>> out;
    for (const auto& [e, ts] : edges) {
        if (ts.size() != 2 || degree[e.first] < 4 || degree[e.second] < 4) continue;
        auto third = [&, e = e](std::size_t t) {  // a copy: clang 14 cannot capture a binding
            for (std::uint32_t v : tris[t])
                if (v != e.first && v != e.second) return v;
            return kNo;
        };
        const std::uint32_t c = third(ts[0]), d = third(ts[1]);
        if (edges.count({std::min(c, d), std::max(c, d)})) continue;
        std::vector<Triangle> next;
        for (std::size_t t = 0; t < tris.size(); ++t)
            if (t != ts[0] && t != ts[1]) next.push_back(tris[t]);
        next.push_back({e.first, c, d});
        next.push_back({e.second, c, d});
        out.push_back(std::move(next));
    }
    return out;
}

// --- meshes ---

Point3 on_circle(double angle, double radius, double z) {
    return {radius * std::cos(angle), radius * std::sin(angle), z};
}

// Orients every tet positively (for the meshes whose points embed them).
void orient(MeshData& m) {
    for (auto& t : m.tets)
        if (signed_volume(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]) < 0)
            std::swap(t[2], t[3]);
}

// The cone from a new vertex over a triangulated surface (a sphere gives an inner vertex's
// star, a disk a surface vertex's star). Points: the surface on the unit sphere (or the upper
// half for a disk), the apex at the origin: a layout, not an embedding.
MeshData cone(const std::vector<Triangle>& tris) {
    MeshData m;
    const auto n = static_cast<std::uint32_t>(vertex_count(tris));
    for (std::uint32_t i = 0; i < n; ++i) {
        const double z = 1 - 2 * (i + 0.5) / n;
        const double r = std::sqrt(std::max(0.0, 1 - z * z));
        m.points.push_back(on_circle(i * std::numbers::pi * (3 - std::sqrt(5.0)), r, z));
    }
    m.points.push_back({0, 0, 0});
    for (const auto& t : tris) m.tets.push_back({n, t[0], t[1], t[2]});
    return m;
}

// The cone from (0, 0, 1) over a planar triangulated disk in z = 0 (an embedding).
MeshData planar_cone(std::vector<Point3> disk, const std::vector<Triangle>& tris) {
    MeshData m;
    m.points = std::move(disk);
    const auto apex = static_cast<std::uint32_t>(m.points.size());
    m.points.push_back({0.1, 0.05, 1});
    for (const auto& t : tris) m.tets.push_back({apex, t[0], t[1], t[2]});
    orient(m);
    return m;
}

// k tets around the edge (0, 1) from (0, 0, -1) to (0, 0, 1); closed: a ring (an inner edge),
// open: a half fan (the edge on the surface).
MeshData edge_fan(int k, bool closed) {
    MeshData m;
    m.points = {{0, 0, -1}, {0, 0, 1}};
    const int ring = closed ? k : k + 1;
    const double step = closed ? 2 * std::numbers::pi / k : 0.9 * std::numbers::pi / k;
    for (int i = 0; i < ring; ++i) m.points.push_back(on_circle(i * step, 1, 0));
    for (int i = 0; i < k; ++i)
        m.tets.push_back({0, 1, static_cast<std::uint32_t>(2 + i),
                          static_cast<std::uint32_t>(2 + (i + 1) % ring)});
    orient(m);
    return m;
}

// Like edge_fan, but the tets differ in volume (uneven angles and radii) and every third is
// negatively oriented: under the volume criterion a fan's sides are ordered otherwise than by
// their sizes, and a sum of signed volumes otherwise than by the volumes.
MeshData uneven_fan(int k, bool closed) {
    constexpr std::array<double, 8> kWeight{1, 3, 1.5, 2, 1, 4, 2.5, 1.2};
    constexpr std::array<double, 8> kRadius{1, 0.5, 1.6, 0.8, 1.3, 0.6, 1.1, 0.7};
    MeshData m;
    m.points = {{0, 0, -1}, {0, 0, 1}};
    const int ring = closed ? k : k + 1;
    double total = 0;
    for (int i = 0; i < k; ++i) total += kWeight[static_cast<std::size_t>(i % 8)];
    const double span = closed ? 2 * std::numbers::pi : 0.9 * std::numbers::pi;
    double angle = 0;
    for (int i = 0; i < ring; ++i) {
        m.points.push_back(on_circle(angle, kRadius[static_cast<std::size_t>(i % 8)], 0));
        angle += span * kWeight[static_cast<std::size_t>(i % 8)] / total;
    }
    for (int i = 0; i < k; ++i)
        m.tets.push_back({0, 1, static_cast<std::uint32_t>(2 + i),
                          static_cast<std::uint32_t>(2 + (i + 1) % ring)});
    orient(m);
    for (std::size_t i = 1; i < m.tets.size(); i += 3) std::swap(m.tets[i][2], m.tets[i][3]);
    return m;
}

// A grid whose inner and surface points are moved by up to 0.15 of a cell in each coordinate
// (seeded; no tet turns over): its tets differ in volume, so the volume criterion weighs every
// path of a vertex search, also those a search that strays from the vertex's star would add.
MeshData jittered_grid(int nx, int ny, int nz, std::uint64_t seed) {
    MeshData m = testkit::grid_mesh(nx, ny, nz);
    const MeshData flat = m;
    SplitMix64 rng(seed);
    for (Point3& p : m.points) {
        p.x += rng.uniform(-0.15, 0.15);
        p.y += rng.uniform(-0.15, 0.15);
        p.z += rng.uniform(-0.15, 0.15);
    }
    for (std::size_t t = 0; t < m.tets.size(); ++t) {
        const auto vol = [&](const MeshData& d) {
            const auto& c = d.tets[t];
            return signed_volume(d.points[c[0]], d.points[c[1]], d.points[c[2]], d.points[c[3]]);
        };
        if (vol(m) * vol(flat) <= 0) throw std::logic_error("small_meshes: a jittered tet turned");
    }
    return m;
}

// The 2x2x2 grid with a tet (c, x, y, z) of the centre c's star subdivided at its centroid p,
// and then the tet (c, x, y, p) at its centroid q: c, p and q are inner vertices with a common
// triangle, so the tets (c, p, q, x) and (c, p, q, y) have no face on the surface and one corner
// on it, listed last (3.3.1's case of no face, at the fourth corner).
MeshData subdivided_grid() {
    MeshData m = testkit::grid_mesh(2, 2, 2);
    const std::uint32_t c = testkit::grid_vertex(2, 2, 1, 1, 1);
    const auto add_centroid = [&](const std::array<std::uint32_t, 4>& t) {
        Point3 g{0, 0, 0};
        for (std::uint32_t v : t) {
            g.x += m.points[v].x / 4;
            g.y += m.points[v].y / 4;
            g.z += m.points[v].z / 4;
        }
        m.points.push_back(g);
        return static_cast<std::uint32_t>(m.points.size() - 1);
    };
    std::size_t t0 = 0;
    while (std::find(m.tets[t0].begin(), m.tets[t0].end(), c) == m.tets[t0].end()) ++t0;
    std::array<std::uint32_t, 3> o{};
    std::size_t k = 0;
    for (std::uint32_t v : m.tets[t0])
        if (v != c) o[k++] = v;
    const std::uint32_t x = o[0], y = o[1], z = o[2];
    const std::uint32_t p = add_centroid({c, x, y, z});
    const std::uint32_t q = add_centroid({c, x, y, p});
    m.tets[t0] = {p, x, y, z};
    for (const std::array<std::uint32_t, 4>& t : std::vector<std::array<std::uint32_t, 4>>{
             {c, p, y, z}, {c, x, p, z}, {q, x, y, p}, {c, p, q, y}, {c, p, q, x}, {c, x, y, q}})
        m.tets.push_back(t);
    return m;
}

// The star of the centre of a bipyramid over a regular `ring`-gon (an octahedron for 4).
MeshData bipyramid_star(int ring) {
    MeshData m;
    m.points = {{0, 0, 1}, {0, 0, -1}};
    for (int i = 0; i < ring; ++i)
        m.points.push_back(on_circle(2 * std::numbers::pi * i / ring, 1, 0));
    m.points.push_back({0.01, 0.02, 0.03});
    for (const auto& t : bipyramid(ring))
        m.tets.push_back({static_cast<std::uint32_t>(ring + 2), t[0], t[1], t[2]});
    orient(m);
    return m;
}

MeshData tetrahedron_star() {
    MeshData m;
    m.points = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}, {0.01, 0.02, 0.03}};
    m.tets = {{4, 1, 2, 3}, {4, 0, 2, 3}, {4, 0, 1, 3}, {4, 0, 1, 2}};
    orient(m);
    return m;
}

// Figure 2, right: a triangle cut into four, coned from a vertex above it; the middle tet has
// one face on the surface and its opposite corner (the apex) on the surface.
MeshData fig2_vertex() {
    return planar_cone(
        {{0, 0, 0}, {2, 0, 0}, {1, 1.7, 0}, {1, 0, 0}, {1.5, 0.85, 0}, {0.5, 0.85, 0}},
        {{3, 4, 5}, {0, 3, 5}, {3, 1, 4}, {5, 4, 2}});
}

// Figure 4: a surface vertex whose star is a planisphere of two rings (6 + 18 triangles);
// removing a tet over the middle makes a hole the vertex search must lead to the border.
MeshData planisphere() {
    std::vector<Point3> disk{{0, 0, 0}};
    for (int i = 0; i < 6; ++i) disk.push_back(on_circle(std::numbers::pi * i / 3, 1, 0));
    for (int j = 0; j < 12; ++j) disk.push_back(on_circle(std::numbers::pi * j / 6, 2, 0));
    const auto r1 = [](int i) { return static_cast<std::uint32_t>(1 + (i % 6)); };
    const auto r2 = [](int j) { return static_cast<std::uint32_t>(7 + (j % 12)); };
    std::vector<Triangle> tris;
    for (int i = 0; i < 6; ++i) {
        tris.push_back({0, r1(i), r1(i + 1)});
        tris.push_back({r1(i), r2(2 * i), r2(2 * i + 1)});
        tris.push_back({r1(i), r2(2 * i + 1), r1(i + 1)});
        tris.push_back({r1(i + 1), r2(2 * i + 1), r2(2 * i + 2)});
    }
    return planar_cone(std::move(disk), tris);
}

// The tets of `cell` of a grid, ascending.
std::vector<std::uint32_t> cell_tets(int nx, int ny, int x, int y, int z) {
    const std::uint32_t first = testkit::grid_cell_first_tet(nx, ny, x, y, z);
    return {first, first + 1, first + 2, first + 3, first + 4, first + 5};
}

// The first (in lexicographic order) set of `k` tets of `cell` whose removal leaves the mesh
// manifold: a start state from which the rest of the cell is a few steps away.
std::vector<std::uint32_t> manifold_part(const MeshData& m, const std::vector<std::uint32_t>& cell,
                                         std::size_t k) {
    std::vector<char> pick(cell.size(), 0);
    std::fill(pick.begin(), pick.begin() + static_cast<std::ptrdiff_t>(k), 1);
    do {
        MeshData d = m;
        d.removed_at.assign(d.tets.size(), -1);
        std::vector<std::uint32_t> part;
        for (std::size_t i = 0; i < cell.size(); ++i)
            if (pick[i]) {
                part.push_back(cell[i]);
                d.removed_at[cell[i]] = 0;
            }
        if (check_manifold(d).ok()) return part;
    } while (std::prev_permutation(pick.begin(), pick.end()));
    throw std::logic_error("small_meshes: no manifold part of the cell");
}

std::vector<SmallMesh> build_catalogue() {
    std::vector<SmallMesh> out;
    // Depths: the default run's, the sanitizer build's, scripts/exhaustive's.
    struct Depths {
        int normal, sanitized, deep;
    };
    constexpr Depths kAll{kEveryState, kEveryState, kEveryState};
    auto add = [&](std::string name, std::string family, MeshData m, Depths d, bool geometric,
                   std::vector<std::uint32_t> start = {}) {
        // The volume criterion decides only where volumes are real: the embedded meshes.
        out.push_back({std::move(name), std::move(family), std::move(m), std::move(start), d.normal,
                       d.sanitized, d.deep, geometric, geometric});
    };
    const std::string vstar = "stars of an inner vertex";
    const std::string estar = "stars of an inner edge";
    const std::string sstar = "stars of a surface vertex";
    const std::string fans = "fans around a surface edge";
    const std::string blocks = "grids and sheets";
    const std::string paper = "the paper's figures";

    add("vertex-star-tetrahedron", vstar, tetrahedron_star(), kAll, true);
    for (int ring = 3; ring <= 6; ++ring)
        add(ring == 4 ? "vertex-star-octahedron" : "vertex-star-bipyramid-" + std::to_string(ring),
            vstar, bipyramid_star(ring), kAll, true);
    // edge-star-6 is also the 1 x 1 x 1 grid (the six Kuhn tets around the cube's diagonal).
    for (int k = 3; k <= 12; ++k)
        add(k == 4 ? "edge-star-4-octahedron" : "edge-star-" + std::to_string(k), estar,
            edge_fan(k, true), kAll, true);
    add("fig2-edge", paper, edge_fan(3, false), kAll, true);
    add("fig2-vertex", paper, fig2_vertex(), kAll, true);
    add("fig4-planisphere", paper, planisphere(), {3, 1, 5}, true);
    for (int k = 2; k <= 8; ++k)
        if (k != 3)
            add("surface-edge-fan-" + std::to_string(k), fans, edge_fan(k, false), kAll, true);
    // Tets of unequal volume and mixed orientation, for the volume criterion.
    add("edge-star-7-uneven", estar, uneven_fan(7, true), kAll, false);
    out.back().volumes = true;
    add("surface-edge-fan-6-uneven", fans, uneven_fan(6, false), kAll, false);
    out.back().volumes = true;

    // Cones over every sphere with at most 8 vertices (at most 12 tets around the inner
    // vertex), and over the disks they give: minus one vertex's star, or minus one triangle
    // (those of 8-vertex spheres, 11 tets each, only in the long run).
    std::set<std::vector<std::array<std::uint32_t, 4>>> known;
    for (const auto& e : out) known.insert(canonical_tets(e.mesh));
    auto add_new = [&](std::string name, const std::string& family, MeshData m, Depths d) {
        if (known.insert(canonical_tets(m)).second)
            add(std::move(name), family, std::move(m), d, false);
    };
    int disks = 0;
    for (int n = 4; n <= 8; ++n) {
        const auto spheres = sphere_triangulations(n);
        for (std::size_t i = 0; i < spheres.size(); ++i) {
            const auto& s = spheres[i];
            add_new("vertex-star-" + std::to_string(n) + "v-" + std::to_string(i + 1), vstar,
                    cone(s), kAll);
            for (std::uint32_t w = 0; w < static_cast<std::uint32_t>(n); ++w) {
                std::vector<Triangle> disk;
                for (const auto& t : s)
                    if (t[0] != w && t[1] != w && t[2] != w) disk.push_back(t);
                // Relabel densely: w's number goes to the last vertex.
                for (auto& t : disk)
                    for (auto& v : t)
                        if (v == static_cast<std::uint32_t>(n - 1)) v = w;
                add_new("surface-star-" + std::to_string(++disks), sstar, cone(disk), kAll);
            }
            for (std::size_t t = 0; t < s.size(); ++t) {
                std::vector<Triangle> disk = s;
                disk.erase(disk.begin() + static_cast<std::ptrdiff_t>(t));
                add_new("surface-star-" + std::to_string(++disks), sstar, cone(disk),
                        n < 8 ? kAll : Depths{kSkip, kSkip, kEveryState});
            }
        }
    }

    // Under the sanitizers (about five times slower, and the run's budget is tight) the stars of
    // 12 tets and the surface stars of 8 or more are left out: what the sanitizers look for
    // (memory and arithmetic errors in core's paths) shows on the smaller ones as well.
    for (auto& e : out)
        if (e.sanitized_depth == kEveryState &&
            (e.mesh.tets.size() >= 12 || (e.family == sstar && e.mesh.tets.size() >= 8)))
            e.sanitized_depth = kSkip;

    // The quick pass: the inner stars, the fans and figure 2, as deep as the default run.
    for (auto& e : out)
        if (e.family == vstar || e.family == estar || e.family == fans ||
            e.name.rfind("fig2", 0) == 0)
            e.smoke_depth = e.depth;

    add("grid-2x1x1", blocks, testkit::grid_mesh(2, 1, 1), kAll, true);
    add("grid-2x2x1", blocks, testkit::grid_mesh(2, 2, 1), {3, 2, 6}, true);
    add("grid-2x2x1-jittered", blocks, jittered_grid(2, 2, 1, 1), {2, 1, 6}, true);
    add("grid-2x2x2", blocks, testkit::grid_mesh(2, 2, 2), {2, 0, 3}, true);
    add("grid-2x2x2-subdivided", blocks, subdivided_grid(), {0, 0, 1}, true);
    out.back().smoke_depth = 0;
    {
        MeshData sheet = gen::generate("sheet", 50, 1);
        sheet.removed_at.clear();
        add("sheet-two-tets-thick", blocks, std::move(sheet), {1, kSkip, 2}, true);
    }
    // 3.1: piercing right through a slab (the middle cell of a 3 x 3 x 1 grid) and cutting a
    // bar in two (the middle cell of a 3 x 1 x 1 grid) cannot be done one tet at a time; the
    // explorations start with part of the middle cell gone.
    {
        MeshData slab = testkit::grid_mesh(3, 3, 1);
        auto start = manifold_part(slab, cell_tets(3, 3, 1, 1, 0), 4);
        add("pierce-through", paper, std::move(slab), {2, 1, 4}, true, std::move(start));
        MeshData bar = testkit::grid_mesh(3, 1, 1);
        auto half = manifold_part(bar, cell_tets(3, 1, 1, 0, 0), 3);
        add("two-components", paper, std::move(bar), {5, 3, 8}, true, std::move(half));
    }
    // Figure 3: a target (testkit::kFigure3Target) no set within the stars of its corners mends.
    {
        MeshData fig3 = testkit::figure3_grid();
        std::vector<std::uint32_t> dead;
        for (std::uint32_t t = 0; t < fig3.tets.size(); ++t)
            if (fig3.removed_at[t] >= 0) dead.push_back(t);
        fig3.removed_at.clear();
        add("fig3-no-local-solution", paper, std::move(fig3), {0, 0, 2}, true, std::move(dead));
        out.back().smoke_depth = 0;
    }
    return out;
}

}  // namespace

std::vector<std::vector<Triangle>> sphere_triangulations(int n) {
    if (n < 4 || n > 9) throw std::invalid_argument("sphere_triangulations: n must be 4..9");
    std::vector<Triangle> first =
        n == 4 ? std::vector<Triangle>{{1, 2, 3}, {0, 2, 3}, {0, 1, 3}, {0, 1, 2}}
               : bipyramid(n - 2);
    // Any two triangulations with n vertices are joined by flips (Wagner), so a search over flips
    // from one of them meets every class.
    std::set<std::vector<Triangle>> seen{canonical(first)};
    std::vector<std::vector<Triangle>> todo{*seen.begin()};
    while (!todo.empty()) {
        const auto t = std::move(todo.back());
        todo.pop_back();
        for (auto& f : flips(t)) {
            auto c = canonical(f);
            if (seen.insert(c).second) todo.push_back(std::move(c));
        }
    }
    return {seen.begin(), seen.end()};
}

std::vector<std::array<std::uint32_t, 4>> canonical_tets(const MeshData& mesh) {
    return canonical<4>(mesh.tets);
}

std::vector<std::vector<std::uint32_t>> tet_symmetries(const MeshData& mesh) {
    const auto& s = mesh.tets;
    if (s.empty()) return {};
    const auto nb = ridge_neighbours<4>(s);
    const std::size_t nv = std::max(mesh.points.size(), vertex_count<4>(s));
    std::map<std::array<std::uint32_t, 4>, std::uint32_t> index;
    for (std::uint32_t t = 0; t < s.size(); ++t) {
        auto k = s[t];
        std::sort(k.begin(), k.end());
        index[k] = t;
    }
    Relabelling<4> base, other;
    if (!relabel<4>(s, nb, nv, 0, {0, 1, 2, 3}, base)) return {};
    std::vector<std::vector<std::uint32_t>> out;
    for (std::uint32_t t = 0; t < s.size(); ++t)
        for (const auto& o : orders<4>()) {
            if (!relabel<4>(s, nb, nv, t, o, other) || other.code != base.code) continue;
            // sigma(v) = the vertex whose label here is v's label in the base relabelling.
            std::vector<std::uint32_t> by_label(nv, kNo), sigma(nv, kNo);
            for (std::uint32_t v = 0; v < nv; ++v)
                if (other.label[v] != kNo) by_label[other.label[v]] = v;
            for (std::uint32_t v = 0; v < nv; ++v)
                if (base.label[v] != kNo) sigma[v] = by_label[base.label[v]];
            std::vector<std::uint32_t> perm(s.size());
            for (std::uint32_t x = 0; x < s.size(); ++x) {
                std::array<std::uint32_t, 4> image{};
                for (int k = 0; k < 4; ++k)
                    image[static_cast<std::size_t>(k)] = sigma[s[x][static_cast<std::size_t>(k)]];
                std::sort(image.begin(), image.end());
                perm[x] = index.at(image);
            }
            out.push_back(std::move(perm));
        }
    // The identity first.
    std::vector<std::uint32_t> id(s.size());
    std::iota(id.begin(), id.end(), 0u);
    auto it = std::find(out.begin(), out.end(), id);
    if (it != out.end()) std::iter_swap(out.begin(), it);
    return out;
}

const std::vector<SmallMesh>& small_mesh_catalogue() {
    static const std::vector<SmallMesh> catalogue = build_catalogue();
    return catalogue;
}

const SmallMesh& small_mesh(const std::string& name) {
    for (const auto& m : small_mesh_catalogue())
        if (m.name == name) return m;
    throw std::invalid_argument("no small mesh called '" + name + "'");
}

const std::vector<std::string>& small_base_mesh_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const auto& m : small_mesh_catalogue())
            if (m.geometric && (m.family.rfind("stars", 0) == 0 || m.name == "fig4-planisphere"))
                n.push_back(m.name);
        return n;
    }();
    return names;
}

}  // namespace cautery::props
