#include "gen/generators.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "core/split_mix64.h"
#include "gen/liver_surface_data.h"
#include "gen/tetgen_runner.h"

namespace cautery::gen {

namespace {

using detail::Plc;
using detail::run_tetgen;
using detail::SizeField;

constexpr double kPi = std::numbers::pi;

// Seeded randomness: the tree's one SplitMix64 (core/split_mix64.h), so the numbers do not
// depend on the standard library's distribution implementations.
using Rng = SplitMix64;

std::uint64_t mix_seed(std::uint64_t seed, const std::string& shape) {
    std::uint64_t h = 1469598103934665603ULL;  // FNV-1a of the shape name, then the seed
    for (unsigned char c : shape) h = (h ^ c) * 1099511628211ULL;
    Rng r(h ^ seed);
    return r.next();
}

// CAUTERY_GEN_TRACE=1 prints every fitting run to stderr.
bool trace() {
    static const bool on = [] {
        const char* v = std::getenv("CAUTERY_GEN_TRACE");
        return v != nullptr && *v != '\0' && *v != '0';
    }();
    return on;
}

// Edge length of a regular tetrahedron of volume v.
double edge_for_volume(double v) { return std::cbrt(6.0 * std::numbers::sqrt2 * v); }

// ---------------------------------------------------------------------------------------------
// Fitting the tet count. `run(p)` meshes with parameter p (a maximum tet volume, a size, a
// point count...); the count falls as p grows, roughly like p^-exponent, with jumps (TetGen's
// refinement is discrete). Secant steps on (x, y) = (log p, log n), kept inside the bracket
// once there is one. Every run is kept in a history, which later fits may use.
struct FitOptions {
    double tolerance = 0.05;  // stop when |n / target - 1| <= tolerance
    int max_runs = 6;
    double exponent = 1.0;  // first guess of -dy/dx
};

struct Trial {
    double x, y;
};

// The next x to try for `goal`, from what the history says.
double next_x(const std::vector<Trial>& history, double goal, double exponent) {
    std::optional<Trial> lo, hi;  // lo: too many tets (largest such x), hi: too few (smallest)
    for (const Trial& t : history) {
        if (t.y > goal && (!lo || t.x > lo->x)) lo = t;
        if (t.y < goal && (!hi || t.x < hi->x)) hi = t;
    }
    if (lo && hi) {
        const double span = hi->x - lo->x;
        if (span <= 0) return 0.5 * (lo->x + hi->x);  // not monotone here: split the difference
        const double slope = (hi->y - lo->y) / span;
        const double x = slope < 0 ? lo->x + (goal - lo->y) / slope : lo->x + 0.5 * span;
        return std::clamp(x, lo->x + 0.1 * span, hi->x - 0.1 * span);
    }
    // One-sided: step beyond the extreme trial on the side of the goal (the smallest x when every
    // trial has too few tets), along the slope of it and its nearest neighbour in x.
    const bool need_more = !lo.has_value();  // every trial has too few tets: go to smaller x
    const Trial extreme = need_more ? *hi : *lo;
    double slope = -exponent;
    std::optional<Trial> neighbour;
    for (const Trial& t : history)
        if (std::abs(t.x - extreme.x) > 1e-9 &&
            (!neighbour || std::abs(t.x - extreme.x) < std::abs(neighbour->x - extreme.x)))
            neighbour = t;
    if (neighbour) {
        const double s = (neighbour->y - extreme.y) / (neighbour->x - extreme.x);
        if (s < -0.3) slope = std::max(s, -4 * exponent);
    }
    double step = std::clamp((goal - extreme.y) / slope, -std::log(16.0), std::log(16.0));
    // Always move on by at least 5% of p: on a plateau the slope says nothing.
    if (need_more)
        step = std::min(step, -0.05);
    else
        step = std::max(step, 0.05);
    return extreme.x + step;
}

MeshData fit_count(const std::function<MeshData(double)>& run, double x, std::size_t target,
                   const FitOptions& opt, std::vector<Trial>& history) {
    const double goal = std::log(static_cast<double>(target));
    std::optional<MeshData> best;
    double best_err = INFINITY;
    for (int run_index = 0; run_index < opt.max_runs; ++run_index) {
        MeshData mesh = run(std::exp(x));
        const double y = std::log(static_cast<double>(std::max<std::size_t>(mesh.tets.size(), 1)));
        history.push_back({x, y});
        if (trace())
            std::fprintf(stderr, "[gen] fit run %d: p=%.6g -> %zu tets (target %zu)\n", run_index,
                         std::exp(x), mesh.tets.size(), target);
        const double err = std::abs(y - goal);
        if (err < best_err) {
            best_err = err;
            best = std::move(mesh);
        }
        if (std::abs(std::exp(y - goal) - 1.0) <= opt.tolerance) break;
        x = next_x(history, goal, opt.exponent);
    }
    return std::move(*best);
}

// Where n = A p^-e + B p^-(e-1) (a volume term and a surface term, for e = 3; a count and a
// constant for e = 1), fitted exactly through two trials, reaches `target`; nullopt if the model
// does not fit (A <= 0, or no crossing).
std::optional<double> two_term_x(const Trial& t1, const Trial& t2, double goal, double e) {
    const double p1 = std::exp(t1.x), p2 = std::exp(t2.x), n1 = std::exp(t1.y), n2 = std::exp(t2.y);
    const double a11 = std::pow(p1, -e), a12 = std::pow(p1, 1 - e), a21 = std::pow(p2, -e),
                 a22 = std::pow(p2, 1 - e);
    const double det = a11 * a22 - a12 * a21;
    if (std::abs(det) < 1e-300) return std::nullopt;
    const double A = (n1 * a22 - a12 * n2) / det, B = (a11 * n2 - a21 * n1) / det;
    if (!(A > 0)) return std::nullopt;
    const auto f = [&](double x) {
        return std::log(A * std::exp(-e * x) + B * std::exp((1 - e) * x)) - goal;
    };
    const Trial& nearest = std::abs(t1.y - goal) < std::abs(t2.y - goal) ? t1 : t2;
    double lo = nearest.x - 8, hi = nearest.x + 8;  // f(lo) > 0 > f(hi) when the model crosses
    const double flo = f(lo), fhi = f(hi);
    if (!(flo > 0) || !(fhi < 0)) return std::nullopt;
    for (int k = 0; k < 100; ++k) {
        const double mid = 0.5 * (lo + hi);
        const double fm = f(mid);
        if (std::isnan(fm)) return std::nullopt;
        (fm > 0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

// Fits `target` starting from p0. Large targets first take one run at target / 16 and one at
// target / 4 (together a third of a full-size run), fit the two-term model through them and start
// the full-size runs where it predicts the target: typically one full-size run is enough.
MeshData fit(const std::function<MeshData(double)>& run, double p0, std::size_t target,
             FitOptions opt, std::vector<Trial>* trials = nullptr) {
    std::vector<Trial> local;
    std::vector<Trial>& history = trials != nullptr ? *trials : local;
    const double goal = std::log(static_cast<double>(target));
    double x = std::log(p0);
    if (target < 5000) opt.max_runs = std::max(opt.max_runs, 10);  // jumpy, and runs are cheap
    if (target > 40'000) {
        FitOptions once = opt;
        once.max_runs = 1;
        (void)fit_count(run, x + std::log(16.0) / opt.exponent, target / 16, once, history);
        (void)fit_count(run, next_x(history, goal - std::log(4.0), opt.exponent), target / 4, once,
                        history);
        x = two_term_x(history[0], history[1], goal, opt.exponent)
                .value_or(next_x(history, goal, opt.exponent));
        if (target > 150'000) {  // each run is costly: accept a wider band, fewer runs
            opt.tolerance = std::max(opt.tolerance, 0.08);
            opt.max_runs = 3;
        }
    }
    return fit_count(run, x, target, opt, history);
}

// ---------------------------------------------------------------------------------------------
// Seeded points strictly inside a domain, away from its boundary and from each other (the
// liver's seed perturbation: its surface is fixed).
class PointSpacer {
   public:
    explicit PointSpacer(double spacing) : cell_(spacing), min2_(spacing * spacing) {}
    bool try_add(const Point3& p) {
        const auto c = cell_of(p);
        for (std::int64_t dx = -1; dx <= 1; ++dx)
            for (std::int64_t dy = -1; dy <= 1; ++dy)
                for (std::int64_t dz = -1; dz <= 1; ++dz) {
                    auto it = grid_.find(key(c[0] + dx, c[1] + dy, c[2] + dz));
                    if (it == grid_.end()) continue;
                    for (const Point3& q : it->second)
                        if (squared_distance(p, q) < min2_) return false;
                }
        grid_[key(c[0], c[1], c[2])].push_back(p);
        return true;
    }

   private:
    std::array<std::int64_t, 3> cell_of(const Point3& p) const {
        return {static_cast<std::int64_t>(std::floor(p.x / cell_)),
                static_cast<std::int64_t>(std::floor(p.y / cell_)),
                static_cast<std::int64_t>(std::floor(p.z / cell_))};
    }
    static std::uint64_t key(std::int64_t x, std::int64_t y, std::int64_t z) {
        const auto u = [](std::int64_t v) { return static_cast<std::uint64_t>(v) & 0x1FFFFF; };
        return (u(x) << 42) | (u(y) << 21) | u(z);
    }
    double cell_, min2_;
    std::unordered_map<std::uint64_t, std::vector<Point3>> grid_;
};

// Adds up to `count` seeded points of the box [lo, hi] for which inside(p) holds.
void add_interior_points(Plc& plc, std::size_t count, double spacing, const Point3& lo,
                         const Point3& hi, const std::function<bool(const Point3&)>& inside,
                         Rng& rng) {
    PointSpacer spacer(spacing);
    std::size_t added = 0;
    for (std::size_t attempt = 0; attempt < 30 * count && added < count; ++attempt) {
        const Point3 p{rng.uniform(lo.x, hi.x), rng.uniform(lo.y, hi.y), rng.uniform(lo.z, hi.z)};
        if (!inside(p) || !spacer.try_add(p)) continue;
        plc.points.push_back(p);
        ++added;
    }
}

// The seed moves surface sample points by up to kJitter of a lattice step per coordinate. At
// 0.2 no triangle of a lattice square can fold over (a corner is 0.71 steps from the opposite
// diagonal; jitter moves it and the diagonal by at most 0.28 each); 0.3 could, and did: TetGen
// then reports intersecting facets.
constexpr double kJitter = 0.2;

// ---------------------------------------------------------------------------------------------
// Meshing.
std::string number(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

// A fixed PLC (the liver) meshed to a target count: the quality ladder, then the volume-bound
// fit.
MeshData mesh_fixed_plc(const Plc& plc, double volume, std::size_t target) {
    FitOptions opt;  // liver runs are cheap: fit closely (the paper's counts)
    opt.tolerance = 0.02;
    opt.max_runs = 8;
    // Coarser quality bounds reach smaller counts; the bare constrained Delaunay mesh ("", no
    // refinement, ~680 tets) is the last resort: TetGen's 'a' implies a quality bound of 2.0,
    // so nothing between ~2000 (q6.0) and the bare mesh can be fitted.
    static constexpr const char* kLadder[] = {"q1.4", "q2.0", "q3.0", "q6.0", ""};
    const double t = static_cast<double>(target);
    const auto distance = [t](const MeshData& m) {
        return std::abs(std::log(static_cast<double>(std::max<std::size_t>(m.tets.size(), 1)) / t));
    };
    std::optional<MeshData> closest;  // when even the coarsest rung is above the target
    for (const char* quality : kLadder) {
        // Without a volume bound: the fewest tets this quality allows.
        MeshData coarsest = run_tetgen(plc, std::string("pQ") + quality);
        const double n_min = static_cast<double>(coarsest.tets.size());
        if (trace())
            std::fprintf(stderr, "[gen] %zu points, %zu facets, pQ%s: %zu tets\n",
                         plc.points.size(), plc.facets.size(), quality, coarsest.tets.size());
        if (std::abs(n_min / t - 1.0) <= opt.tolerance) return coarsest;
        if (n_min > t || *quality == '\0') {
            if (!closest || distance(coarsest) < distance(*closest)) closest = std::move(coarsest);
            continue;
        }
        // Measured on the liver: n ~ n_min + 6 volume / a (its features keep tets well below a).
        const double a0 = 6.0 * volume / (t - n_min);
        return fit(
            [&](double a) {
                return run_tetgen(plc, std::string("pQ") + quality + "a" + number(a));
            },
            a0, target, opt);
    }
    return std::move(*closest);
}

// The analytic shapes: the surface is sampled at spacing h and the volume bound is tied to h^3,
// so that TetGen hardly splits the surface and the count varies smoothly with h (a free volume
// bound over a coarse surface makes the count jump by 20-50% as whole surface refinement
// levels switch on). One scalar h is fitted, starting from n = volume / (c h^3) where c, the
// mean tet volume over h^3, was measured per shape at 10k tets (curved surfaces make TetGen
// refine near them: c is smaller there).
constexpr double kVolumeBoundOverEdge3 = 0.2;  // a = 0.2 h^3 (a regular tet of edge h: 0.118 h^3)

// Quality ladders: flat faces take q1.4; on curved surfaces TetGen refines hard near the facet
// ridges, and q2.0 leaves room for a finer surface at the same count (a 5000-tet torus holds 85%
// of the smooth torus's volume at q2.0, 79% at q1.4; a 1500-tet sphere 88% against 77%).
const std::vector<const char*> kFlatLadder = {"q1.4", "q2.0", "q3.0"};
const std::vector<const char*> kCurvedLadder = {"q2.0", "q3.0"};

MeshData mesh_sampled(const std::function<Plc(double)>& surface, double volume, std::size_t target,
                      double c, const std::vector<const char*>& ladder) {
    FitOptions opt;
    opt.exponent = 3.0;
    const double t = static_cast<double>(target);
    const double h0 = std::cbrt(volume / (c * t));
    // Small targets: the coarsest lattice (h huge) at q1.4 may already have too many tets (a
    // coarse torus: ~1400). Then try coarser quality bounds, and keep the closest if none fits.
    std::optional<MeshData> closest;
    const auto distance = [t](const MeshData& m) {
        return std::abs(std::log(static_cast<double>(std::max<std::size_t>(m.tets.size(), 1)) / t));
    };
    for (const char* quality : ladder) {
        // h_s sets the surface lattice, h the volume bound.
        const auto run = [&](double h_s, double h) {
            const Plc plc = surface(h_s);
            return run_tetgen(
                plc, std::string("pQ") + quality + "a" + number(kVolumeBoundOverEdge3 * h * h * h));
        };
        if (target < 5000) {
            MeshData coarsest = run(1e3 * h0, 1e3 * h0);
            if (trace())
                std::fprintf(stderr, "[gen] coarsest lattice, %s: %zu tets\n", quality,
                             coarsest.tets.size());
            if (static_cast<double>(coarsest.tets.size()) > t * (1 + opt.tolerance)) {
                if (!closest || coarsest.tets.size() < closest->tets.size())
                    closest = std::move(coarsest);
                continue;
            }
        }
        std::vector<Trial> trials;
        MeshData best = fit([&](double h) { return run(h, h); }, h0, target, opt, &trials);
        if (distance(best) <= std::log1p(opt.tolerance) || target > 50'000) return best;
        // Small targets: the lattice is coarse and its resolution jumps (n = 2 -> 3 more than
        // doubles a sphere). Keep the finest lattice that gave too few tets, fit the volume bound
        // alone over it, and keep the closer result.
        std::optional<double> lattice;
        for (const Trial& tr : trials)
            if (tr.y < std::log(t) && (!lattice || tr.x < *lattice)) lattice = tr.x;
        if (lattice) {
            const double h_s = std::exp(*lattice);
            if (trace()) std::fprintf(stderr, "[gen] lattice fixed at h = %.6g\n", h_s);
            MeshData refit = fit([&](double h) { return run(h_s, h); }, 0.9 * h_s, target, opt);
            if (distance(refit) < distance(best)) best = std::move(refit);
        }
        return best;
    }
    return std::move(*closest);
}

int segments(double length, double h, int at_least) {
    const double n = std::round(length / h);
    return n < at_least ? at_least : n > 1e6 ? 1'000'000 : static_cast<int>(n);
}

// The surface of a lattice box {0..n[0]} x {0..n[1]} x {0..n[2]}: calls vertex(l) for each
// lattice point on it (once per point, index order of first use) and emits two triangles per
// lattice square, outward.
template <class VertexFn>
std::vector<std::vector<std::uint32_t>> lattice_box_surface(std::array<int, 3> n,
                                                            VertexFn&& vertex) {
    std::unordered_map<std::uint64_t, std::uint32_t> index;
    std::uint32_t next = 0;
    const auto id = [&](std::array<int, 3> l) {
        const std::uint64_t key = (static_cast<std::uint64_t>(l[0]) << 42) |
                                  (static_cast<std::uint64_t>(l[1]) << 21) |
                                  static_cast<std::uint64_t>(l[2]);
        auto [it, fresh] = index.try_emplace(key, next);
        if (fresh) {
            vertex(l);
            ++next;
        }
        return it->second;
    };
    std::vector<std::vector<std::uint32_t>> facets;
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
            // u, v span the face with u x v pointing outward.
            const int b = (axis + 1) % 3, c = (axis + 2) % 3;
            const int ua = side == 1 ? b : c, va = side == 1 ? c : b;
            for (int i = 0; i < n[ua]; ++i)
                for (int j = 0; j < n[va]; ++j) {
                    const auto at = [&](int di, int dj) {
                        std::array<int, 3> l{};
                        l[axis] = side == 1 ? n[axis] : 0;
                        l[ua] = i + di;
                        l[va] = j + dj;
                        return id(l);
                    };
                    const std::uint32_t p00 = at(0, 0), p10 = at(1, 0), p11 = at(1, 1),
                                        p01 = at(0, 1);
                    if ((i + j) % 2 == 0) {  // alternate the diagonals
                        facets.push_back({p00, p10, p11});
                        facets.push_back({p00, p11, p01});
                    } else {
                        facets.push_back({p00, p10, p01});
                        facets.push_back({p10, p11, p01});
                    }
                }
        }
    return facets;
}

// Lattice coordinate k of n, jittered by up to +-kJitter of a step unless it is on the boundary
// (0 or n): a point moves within its face, an edge point along its edge, corners stay.
double jittered(int k, int n, Rng& rng) {
    return (k == 0 || k == n) ? static_cast<double>(k) : k + rng.uniform(-kJitter, kJitter);
}

// The box [0,size.x] x [0,size.y] x [0,size.z], faces triangulated on an n[0] x n[1] x n[2]
// lattice whose points the seed moves within their faces (the faces stay exactly planar).
Plc box_surface(const Point3& size, std::array<int, 3> n, Rng rng) {
    Plc plc;
    const double len[3] = {size.x, size.y, size.z};
    plc.facets = lattice_box_surface(n, [&](std::array<int, 3> l) {
        double c[3];
        for (int k = 0; k < 3; ++k) c[k] = jittered(l[k], n[k], rng) / n[k] * len[k];
        plc.points.push_back({c[0], c[1], c[2]});
    });
    return plc;
}

MeshData make_cube(std::size_t target, Rng& rng) {
    const Rng base = rng;
    return mesh_sampled(
        [&](double h) {
            const int n = segments(1.0, h, 1);
            return box_surface({1, 1, 1}, {n, n, n}, base);
        },
        1.0, target, 0.085, kFlatLadder);
}

// A cube-sphere: the surface of an n x n x n lattice cube, pushed radially onto the sphere with
// the equal-angle map (more uniform triangles than an icosphere, and any n).
Plc sphere_surface(int n, Rng rng) {
    Plc plc;
    plc.facets = lattice_box_surface({n, n, n}, [&](std::array<int, 3> l) {
        double c[3];
        for (int k = 0; k < 3; ++k)
            c[k] = std::tan((2.0 * jittered(l[k], n, rng) / n - 1.0) * kPi / 4);
        const double len = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
        plc.points.push_back(
            {kSphereRadius * c[0] / len, kSphereRadius * c[1] / len, kSphereRadius * c[2] / len});
    });
    return plc;
}

MeshData make_sphere(std::size_t target, Rng& rng) {
    const Rng base = rng;
    const double volume = 4.0 / 3.0 * kPi * std::pow(kSphereRadius, 3);
    // A cube face spans a quarter circle (pi/2 R) on the sphere: n = pi R / (2 h).
    return mesh_sampled(
        [&](double h) { return sphere_surface(segments(kPi * kSphereRadius / 2, h, 2), base); },
        volume, target, 0.03, kCurvedLadder);
}

// Closed cylinder: side triangulated on an nt x nz grid (the seed turns every point by up to
// +-kJitter of a step around the axis and moves inner rows along it), caps as planar polygons.
Plc cylinder_surface(double h, Rng rng) {
    const double R = kCylinderRadius, H = kCylinderHeight;
    const int nt = segments(2 * kPi * R, h, 6);
    const int nz = segments(H, h, 1);
    Plc plc;
    for (int j = 0; j <= nz; ++j)
        for (int i = 0; i < nt; ++i) {
            const double th = 2 * kPi * (i + rng.uniform(-kJitter, kJitter)) / nt;
            const double z = H * jittered(j, nz, rng) / nz;
            plc.points.push_back({R * std::cos(th), R * std::sin(th), z});
        }
    const auto id = [nt](int i, int j) { return static_cast<std::uint32_t>(j * nt + (i % nt)); };
    std::vector<std::uint32_t> bottom, top;
    for (int i = 0; i < nt; ++i) {
        bottom.push_back(id(nt - 1 - i, 0));  // clockwise seen from +z: outward is -z
        top.push_back(id(i, nz));
    }
    plc.facets.push_back(bottom);
    plc.facets.push_back(top);
    for (int j = 0; j < nz; ++j)
        for (int i = 0; i < nt; ++i) {  // (d/dtheta) x (d/dz) is outward
            plc.facets.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            plc.facets.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    return plc;
}

MeshData make_cylinder(std::size_t target, Rng& rng) {
    const Rng base = rng;
    const double volume = kPi * kCylinderRadius * kCylinderRadius * kCylinderHeight;
    return mesh_sampled([&](double h) { return cylinder_surface(h, base); }, volume, target, 0.03,
                        kCurvedLadder);
}

// Torus around z: nu x nv parameter grid, the seed moves every point by up to +-kJitter of a step
// in both angles.
Plc torus_surface(double h, Rng rng) {
    const double R = kTorusMajorRadius, r = kTorusMinorRadius;
    const int nu = segments(2 * kPi * R, h, 6);
    const int nv = segments(2 * kPi * r, h, 4);
    Plc plc;
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            const double th = 2 * kPi * (i + rng.uniform(-kJitter, kJitter)) / nu;
            const double ph = 2 * kPi * (j + rng.uniform(-kJitter, kJitter)) / nv;
            const double rho = R + r * std::cos(ph);
            plc.points.push_back({rho * std::cos(th), rho * std::sin(th), r * std::sin(ph)});
        }
    const auto id = [nu, nv](int i, int j) {
        return static_cast<std::uint32_t>((i % nu) * nv + (j % nv));
    };
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {  // (d/dtheta) x (d/dphi) is the outward normal
            plc.facets.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            plc.facets.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        }
    return plc;
}

MeshData make_torus(std::size_t target, Rng& rng) {
    const Rng base = rng;
    const double volume = 2 * kPi * kPi * kTorusMajorRadius * kTorusMinorRadius * kTorusMinorRadius;
    return mesh_sampled([&](double h) { return torus_surface(h, base); }, volume, target, 0.02,
                        kCurvedLadder);
}

// The sheet [0,1]^2 x [0, t] with t = kSheetThicknessOverEdge * h: the same lattice box as the
// cube, with kSheetWallRows rows of points up its walls. The count goes like t / h^3 ~ 1 / h^2.
constexpr double kSheetThicknessOverEdge = 1.6;
constexpr int kSheetWallRows = 2;
// Past h = 1 the sheet is one lattice cell wide and grows thicker than it is wide, and TetGen's
// quality bound then adds tets again: the count turns up (h = 3: ~25 tets, h = 30: ~190,
// h = 3000: ~18k), so a fit chasing a small target would climb that branch without end. With h
// clamped here the count has a floor, the coarsest sheet (1 x 1 x 1.6, 50-60 tets), that the fit
// settles on for any smaller target.
constexpr double kSheetMaxEdge = 1.0;

double sheet_thickness(double h) { return kSheetThicknessOverEdge * h; }

MeshData make_sheet(std::size_t target, Rng& rng) {
    const Rng base = rng;
    FitOptions opt;
    opt.exponent = 2.0;
    // n = t / (c h^3) = kSheetThicknessOverEdge / (c h^2), c measured at 10k tets.
    const double h0 = std::sqrt(kSheetThicknessOverEdge / (0.066 * static_cast<double>(target)));
    return fit(
        [&](double h) {
            h = std::min(h, kSheetMaxEdge);
            const int n = segments(kSheetSide, h, 1);
            const Plc plc = box_surface({kSheetSide, kSheetSide, sheet_thickness(h)},
                                        {n, n, kSheetWallRows}, base);
            return run_tetgen(plc, "pQq1.4a" + number(kVolumeBoundOverEdge3 * h * h * h));
        },
        std::min(h0, 0.25), target, opt);
}

// Delaunay tetrahedralization of seeded uniform points in [0,1]^3 (their convex hull). About
// 6.3 tets per point at these sizes; the count is fitted on the number of points (a prefix of
// one seeded sequence).
MeshData make_points(std::size_t target, Rng& rng) {
    const Rng base = rng;
    FitOptions opt;
    opt.exponent = 1.0;
    // Parameter p = 1 / points, so that the count falls as p grows.
    return fit(
        [&](double p) {
            const auto n = std::max<std::size_t>(5, static_cast<std::size_t>(std::lround(1.0 / p)));
            Rng r = base;
            Plc plc;
            plc.points.reserve(n);
            for (std::size_t i = 0; i < n; ++i) {
                const double x = r.uniform(), y = r.uniform(), z = r.uniform();
                plc.points.push_back({x, y, z});
            }
            return run_tetgen(plc, "Q");
        },
        6.3 / static_cast<double>(target), target, opt);
}

// ---------------------------------------------------------------------------------------------
// The liver.

double liver_volume() {
    double v = 0;
    for (const auto& t : detail::kLiverSurfaceTriangles) {
        const auto& a = detail::kLiverSurfaceVertices[t[0]];
        const auto& b = detail::kLiverSurfaceVertices[t[1]];
        const auto& c = detail::kLiverSurfaceVertices[t[2]];
        v += signed_volume({0, 0, 0}, {a[0], a[1], a[2]}, {b[0], b[1], b[2]}, {c[0], c[1], c[2]});
    }
    return v;
}

double point_triangle_distance2(const Point3& p, const Point3& a, const Point3& b,
                                const Point3& c) {
    const Point3 ab = b - a, ac = c - a, ap = p - a;
    const Point3 n = cross(ab, ac);
    const double nn = dot(n, n);
    // Inside the prism over the triangle: the plane distance.
    const double u = dot(cross(p - b, c - b), n), v = dot(cross(p - c, a - c), n),
                 w = dot(cross(ap, ab), n);
    if (nn > 0 && u >= 0 && v >= 0 && w >= 0) {
        const double d = dot(ap, n);
        return d * d / nn;
    }
    const auto seg = [&p](const Point3& s, const Point3& e) {
        const Point3 se = e - s;
        const double l2 = dot(se, se);
        const double f = l2 > 0 ? std::clamp(dot(p - s, se) / l2, 0.0, 1.0) : 0.0;
        return squared_distance(p, s + f * se);
    };
    return std::min({seg(a, b), seg(b, c), seg(c, a)});
}

// Inside the liver surface (winding number) and at least `margin` away from it.
bool inside_liver(const Surface& s, const Point3& p, double margin) {
    double solid = 0;
    for (const auto& t : s.triangles) {
        const Point3 a = s.points[t[0]] - p, b = s.points[t[1]] - p, c = s.points[t[2]] - p;
        const double la = std::sqrt(dot(a, a)), lb = std::sqrt(dot(b, b)),
                     lc = std::sqrt(dot(c, c));
        const double num = dot(a, cross(b, c));
        const double den = la * lb * lc + dot(a, b) * lc + dot(b, c) * la + dot(c, a) * lb;
        solid += 2 * std::atan2(num, den);
    }
    if (solid < 2 * kPi) return false;  // winding number below 1/2
    for (const auto& t : s.triangles)
        if (point_triangle_distance2(p, s.points[t[0]], s.points[t[1]], s.points[t[2]]) <
            margin * margin)
            return false;
    return true;
}

Plc liver_plc() {
    const Surface s = liver_surface();
    Plc plc;
    plc.points = s.points;
    for (const auto& t : s.triangles) plc.facets.push_back({t[0], t[1], t[2]});
    return plc;
}

void add_liver_points(Plc& plc, std::size_t count, double spacing, Rng& rng) {
    const Surface s = liver_surface();
    Point3 lo = s.points[0], hi = s.points[0];
    for (const Point3& p : s.points) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    add_interior_points(
        plc, count, spacing, lo, hi,
        [&s, spacing](const Point3& p) { return inside_liver(s, p, spacing); }, rng);
}

MeshData make_liver(std::size_t target, Rng& rng) {
    const double volume = liver_volume();
    const double h = edge_for_volume(volume / static_cast<double>(target));
    Plc plc = liver_plc();
    add_liver_points(plc, std::clamp<std::size_t>(target / 200, 1, 200), std::max(h, 0.3), rng);
    return mesh_fixed_plc(plc, volume, target);
}

// The locally refined liver: TetGen's -m with a background mesh (the liver at q2.0, no seed)
// whose point sizes are `fine` inside the ball, growing linearly to kLiverCoarseSize over
// kLiverRefinedTransition. The count is fitted on `fine`.
constexpr double kLiverCoarseSize = 0.6;  // about the density of liver3970 away from the ball

MeshData make_liver_refined(std::size_t target, Rng& rng) {
    Plc plc = liver_plc();
    SizeField field;
    field.mesh = run_tetgen(plc, "pQq2.0");
    add_liver_points(plc, 20, kLiverCoarseSize, rng);
    std::vector<double> distance;
    for (const Point3& p : field.mesh.points)
        distance.push_back(std::sqrt(squared_distance(p, kLiverRefinedCentre)));
    FitOptions opt;
    opt.tolerance = 0.02;
    opt.max_runs = 8;
    opt.exponent = 3.0;
    return fit(
        [&](double fine) {
            field.sizes.clear();
            for (double d : distance) {
                const double f =
                    std::clamp((d - kLiverRefinedRadius) / kLiverRefinedTransition, 0.0, 1.0);
                field.sizes.push_back(fine + (kLiverCoarseSize - fine) * f);
            }
            return run_tetgen(plc, "pQq2.0m", &field);
        },
        0.19 * std::cbrt(9933.0 / static_cast<double>(target)), target, opt);
}

// ---------------------------------------------------------------------------------------------

struct ShapeInfo {
    const char* name;
    std::size_t default_target;
    MeshData (*make)(std::size_t, Rng&);
};

constexpr ShapeInfo kShapes[] = {
    {"cube", 10'000, make_cube},
    {"sphere", 10'000, make_sphere},
    {"cylinder", 10'000, make_cylinder},
    {"sheet", 10'000, make_sheet},
    {"torus", 10'000, make_torus},
    {"liver", 3970, make_liver},
    {"liver3970", 3970, make_liver},
    {"liver8454", 8454, make_liver},
    {"liver9933", 9933, make_liver_refined},
    {"points", 10'000, make_points},
};

const ShapeInfo& find_shape(const std::string& shape) {
    for (const ShapeInfo& s : kShapes)
        if (shape == s.name) return s;
    std::string known;
    for (const ShapeInfo& s : kShapes) known += (known.empty() ? "" : ", ") + std::string(s.name);
    throw std::invalid_argument("unknown shape '" + shape + "' (known shapes: " + known + ")");
}

}  // namespace

std::vector<std::string> shape_names() {
    std::vector<std::string> names;
    for (const ShapeInfo& s : kShapes) names.emplace_back(s.name);
    return names;
}

std::size_t default_target(const std::string& shape) { return find_shape(shape).default_target; }

MeshData generate(const std::string& shape, std::size_t target_tets, std::uint64_t seed) {
    const ShapeInfo& info = find_shape(shape);
    const std::lock_guard<std::recursive_mutex> hold(detail::generation_lock());  // see there
    if (target_tets > kMaxTargetTets)
        throw std::invalid_argument("target of " + std::to_string(target_tets) + " tets for '" +
                                    shape + "' is out of range (1.." +
                                    std::to_string(kMaxTargetTets) + ", or 0 for the default)");
    const std::size_t target = target_tets == 0 ? info.default_target : target_tets;
    Rng rng(mix_seed(seed,
                     shape == "liver3970" || shape == "liver8454" ? std::string("liver") : shape));
    return info.make(target, rng);
}

Surface liver_surface() {
    Surface s;
    for (const auto& p : detail::kLiverSurfaceVertices) s.points.push_back({p[0], p[1], p[2]});
    for (const auto& t : detail::kLiverSurfaceTriangles) s.triangles.push_back(t);
    return s;
}

double mean_tets_crossed(const MeshData& mesh, double x0, double x1, double y0, double y1,
                         std::size_t lines, std::uint64_t seed) {
    if (lines == 0) return 0;
    Rng rng(seed);
    std::size_t crossings = 0;
    const auto orient = [](double ax, double ay, double bx, double by, double px, double py) {
        return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
    };
    for (std::size_t l = 0; l < lines; ++l) {
        const double px = rng.uniform(x0, x1), py = rng.uniform(y0, y1);
        for (const auto& t : mesh.tets) {
            // The vertical line meets the tet iff (px, py) is in the projected tet, the union of
            // the four projected corner triangles.
            bool hit = false;
            for (int skip = 0; skip < 4 && !hit; ++skip) {
                std::array<const Point3*, 3> c{};
                for (int i = 0, k = 0; i < 4; ++i)
                    if (i != skip) c[k++] = &mesh.points[t[i]];
                const double d0 = orient(c[0]->x, c[0]->y, c[1]->x, c[1]->y, px, py);
                const double d1 = orient(c[1]->x, c[1]->y, c[2]->x, c[2]->y, px, py);
                const double d2 = orient(c[2]->x, c[2]->y, c[0]->x, c[0]->y, px, py);
                hit = (d0 >= 0 && d1 >= 0 && d2 >= 0) || (d0 <= 0 && d1 <= 0 && d2 <= 0);
                if (hit && d0 == 0 && d1 == 0 && d2 == 0) hit = false;  // degenerate projection
            }
            crossings += hit ? 1 : 0;
        }
    }
    return static_cast<double>(crossings) / static_cast<double>(lines);
}

double mean_edge_hops_across(const MeshData& mesh, double x0, double x1, double y0, double y1) {
    if (mesh.points.empty()) return 0;
    double zmin = mesh.points[0].z, zmax = zmin;
    for (const Point3& p : mesh.points) {
        zmin = std::min(zmin, p.z);
        zmax = std::max(zmax, p.z);
    }
    std::vector<std::vector<std::uint32_t>> adj(mesh.points.size());
    for (const auto& t : mesh.tets)
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j)
                if (i != j) adj[t[i]].push_back(t[j]);
    // Breadth-first from the whole top face at once.
    std::vector<std::uint32_t> dist(mesh.points.size(), UINT32_MAX), queue;
    for (std::uint32_t v = 0; v < mesh.points.size(); ++v)
        if (mesh.points[v].z == zmax) {
            dist[v] = 0;
            queue.push_back(v);
        }
    for (std::size_t head = 0; head < queue.size(); ++head)
        for (std::uint32_t w : adj[queue[head]])
            if (dist[w] == UINT32_MAX) {
                dist[w] = dist[queue[head]] + 1;
                queue.push_back(w);
            }
    double sum = 0;
    std::size_t count = 0;
    for (std::uint32_t v = 0; v < mesh.points.size(); ++v) {
        const Point3& p = mesh.points[v];
        if (p.z == zmin && p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1 &&
            dist[v] != UINT32_MAX) {
            sum += dist[v];
            ++count;
        }
    }
    return count == 0 ? 0 : sum / static_cast<double>(count);
}

}  // namespace cautery::gen
