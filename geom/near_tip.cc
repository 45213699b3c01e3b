// The near-tip index: a uniform grid of cells about two centroids wide, the centroids stored
// cell by cell (a counting sort), so that a query reads a few contiguous runs of memory and
// allocates nothing. within() scans the cells the sphere's box covers and skips those whose box
// the sphere misses; nearest() scans rings of cells around the point until no unseen cell could
// hold anything nearer. The filters are ours in double (d2 <= r2, ties by id), so the answers are
// those of a brute-force scan; the cell bounds only ever add margin.
#include "geom/near_tip.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace cautery {

namespace {

double squared(const Point3& c, const Point3& p) {
    const double dx = c.x - p.x, dy = c.y - p.y, dz = c.z - p.z;
    return dx * dx + dy * dy + dz * dz;
}

double coord(const Point3& p, std::size_t d) { return d == 0 ? p.x : d == 1 ? p.y : p.z; }

//! The nearest alive tet seen so far: (squared distance, id).
struct Best {
    TetId tet = kNoTet;
    double d2 = 0;
    //! Whether the best so far is nearer than (t, d2_t) (or the same distance, lower id).
    [[nodiscard]] bool beats(TetId t, double d2_t) const {
        return tet.valid() && (d2_t > d2 || (d2_t == d2 && t > tet));
    }
};

}  // namespace

Point3 tet_centroid(const TetMesh& mesh, TetId t) {
    const auto v = mesh.vertices(t);
    return 0.25 * (mesh.point(v[0]) + mesh.point(v[1]) + mesh.point(v[2]) + mesh.point(v[3]));
}

Point3 tet_centroid(const MeshData& data, std::uint32_t t) {
    const auto& v = data.tets.at(t);
    return 0.25 * (data.points.at(v[0]) + data.points.at(v[1]) + data.points.at(v[2]) +
                   data.points.at(v[3]));
}

struct NearTipIndex::Impl {
    std::vector<Point3> centroids;  // by tet id, every tet
    std::size_t indexed = 0;        // tets alive at the build
    std::size_t rebuilds = 0;

    // The grid over the indexed tets with finite centroids (a centroid with a NaN or infinite
    // coordinate is never within any distance, nor nearest).
    Point3 lo{0, 0, 0};
    double h = 1, inv_h = 1;
    std::array<std::int64_t, 3> dim{0, 0, 0};
    double slack = 0;                  // an absolute margin for the cell bounds' rounding
    std::vector<std::uint32_t> start;  // cell c holds entries [start[c], start[c + 1])
    std::vector<Point3> cell_points;   // the centroids, cell by cell
    std::vector<std::uint32_t> cell_ids;

    void set_centroid(std::uint32_t t, const Point3& c) { centroids[t] = c; }

    [[nodiscard]] bool empty() const { return cell_ids.empty(); }

    //! The cell along axis d holding coordinate x, clamped to the grid (NaN: 0).
    [[nodiscard]] std::int64_t cell(double x, std::size_t d) const {
        const double f = std::floor((x - coord(lo, d)) * inv_h);
        if (!(f > 0)) return 0;
        const auto top = static_cast<double>(dim[d] - 1);
        return f >= top ? dim[d] - 1 : static_cast<std::int64_t>(f);
    }
    [[nodiscard]] std::size_t index(std::int64_t x, std::int64_t y, std::int64_t z) const {
        return static_cast<std::size_t>(x + dim[0] * (y + dim[1] * z));
    }
    //! The plane between cells i - 1 and i along axis d.
    [[nodiscard]] double face(std::int64_t i, std::size_t d) const {
        return coord(lo, d) + static_cast<double>(i) * h;
    }
    //! Cell i's bounds along axis d, widened by the slack: its centroids lie within them.
    [[nodiscard]] double cell_lo(std::int64_t i, std::size_t d) const { return face(i, d) - slack; }
    [[nodiscard]] double cell_hi(std::int64_t i, std::size_t d) const {
        return face(i + 1, d) + slack;
    }

    void build(const Alive& alive) {
        std::vector<std::uint32_t> keys;
        indexed = 0;
        for (std::uint32_t i = 0; i < centroids.size(); ++i) {
            if (!alive(TetId(i))) continue;
            ++indexed;
            const Point3& c = centroids[i];
            if (std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z)) keys.push_back(i);
        }
        start.clear();
        cell_points.clear();
        cell_ids.clear();
        dim = {0, 0, 0};
        if (keys.empty()) return;
        Point3 hi = centroids[keys.front()];
        lo = hi;
        for (const std::uint32_t k : keys) {
            const Point3& c = centroids[k];
            lo = {std::min(lo.x, c.x), std::min(lo.y, c.y), std::min(lo.z, c.z)};
            hi = {std::max(hi.x, c.x), std::max(hi.y, c.y), std::max(hi.z, c.z)};
        }
        const Point3 extent = hi - lo;
        const double n = static_cast<double>(keys.size());
        const double widest = std::max({extent.x, extent.y, extent.z});
        const double volume = extent.x * extent.y * extent.z;
        // About two centroids a cell; a flat or thin cloud by its widest extent.
        h = volume > 0 && std::isfinite(volume) ? std::cbrt(2 * volume / n)
                                                : (widest > 0 ? widest / std::cbrt(n) : 1.0);
        if (!(h > 0) || !std::isfinite(h)) h = std::isfinite(widest) && widest > 0 ? widest : 1.0;
        // No more cells than 4 per centroid (the bounds of thin clouds), and none too many.
        for (;;) {
            double cells = 1;
            for (std::size_t d = 0; d < 3; ++d) {
                dim[d] = static_cast<std::int64_t>(std::floor(coord(extent, d) / h)) + 1;
                cells *= static_cast<double>(dim[d]);
            }
            if (cells <= 4 * n + 64) break;
            h *= 1.25;
        }
        inv_h = 1 / h;
        const double magnitude = std::max({std::fabs(lo.x), std::fabs(lo.y), std::fabs(lo.z),
                                           std::fabs(hi.x), std::fabs(hi.y), std::fabs(hi.z)});
        slack = 1e-12 * (magnitude + h) + 1e-300;
        const std::size_t cells = static_cast<std::size_t>(dim[0] * dim[1] * dim[2]);
        std::vector<std::uint32_t> cell_of(keys.size());
        start.assign(cells + 1, 0);
        for (std::size_t i = 0; i < keys.size(); ++i) {
            const Point3& c = centroids[keys[i]];
            cell_of[i] =
                static_cast<std::uint32_t>(index(cell(c.x, 0), cell(c.y, 1), cell(c.z, 2)));
            ++start[cell_of[i] + 1];
        }
        for (std::size_t c = 0; c < cells; ++c) start[c + 1] += start[c];
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        cell_points.resize(keys.size());
        cell_ids.resize(keys.size());
        for (std::size_t i = 0; i < keys.size(); ++i) {  // ascending ids within a cell
            const std::uint32_t at = fill[cell_of[i]]++;
            cell_points[at] = centroids[keys[i]];
            cell_ids[at] = keys[i];
        }
    }

    //! Calls f(entry) for every entry of the cells [a, b] (inclusive, per axis).
    template <class F>
    void scan(const std::array<std::int64_t, 3>& a, const std::array<std::int64_t, 3>& b,
              F&& f) const {
        for (std::int64_t z = a[2]; z <= b[2]; ++z)
            for (std::int64_t y = a[1]; y <= b[1]; ++y) {
                const std::size_t first = index(a[0], y, z), last = index(b[0], y, z);
                for (std::uint32_t e = start[first]; e < start[last + 1]; ++e) f(e);
            }
    }
};

NearTipIndex::NearTipIndex(const TetMesh& mesh) : impl_(std::make_unique<Impl>()) {
    impl_->centroids.resize(mesh.num_tets());
    for (std::uint32_t i = 0; i < mesh.num_tets(); ++i)
        impl_->set_centroid(i, tet_centroid(mesh, TetId(i)));
    impl_->build(alive_in(mesh));
}

NearTipIndex::NearTipIndex(const MeshData& data) : impl_(std::make_unique<Impl>()) {
    impl_->centroids.resize(data.tets.size());
    for (std::uint32_t i = 0; i < data.tets.size(); ++i)
        impl_->set_centroid(i, tet_centroid(data, i));
    impl_->build(
        [&data](TetId t) { return data.removed_at.empty() || data.removed_at.at(t.value()) < 0; });
}

NearTipIndex::~NearTipIndex() = default;
NearTipIndex::NearTipIndex(NearTipIndex&&) noexcept = default;
NearTipIndex& NearTipIndex::operator=(NearTipIndex&&) noexcept = default;

void NearTipIndex::within(const Point3& p, double radius, const Alive& alive,
                          std::vector<TetHit>& out) const {
    out.clear();
    const Impl& g = *impl_;
    if (!(radius > 0) || g.empty()) return;
    if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))) return;
    const double r2 = radius * radius;
    // The cells the sphere's box covers, a little wider than the sphere: the filter is ours.
    const double reach = radius * (1 + 1e-9) + g.slack;
    std::array<std::int64_t, 3> a{}, b{};
    for (std::size_t d = 0; d < 3; ++d) {
        const double x = coord(p, d);
        if (x + reach < coord(g.lo, d) - g.slack || x - reach > g.cell_hi(g.dim[d] - 1, d))
            return;  // the sphere misses the grid
        a[d] = g.cell(x - reach, d);
        b[d] = g.cell(x + reach, d);
    }
    for (std::int64_t z = a[2]; z <= b[2]; ++z)
        for (std::int64_t y = a[1]; y <= b[1]; ++y)
            for (std::int64_t x = a[0]; x <= b[0]; ++x) {
                // Skip a cell whose box the (widened) sphere misses.
                double gap2 = 0;
                const std::array<std::int64_t, 3> c = {x, y, z};
                for (std::size_t d = 0; d < 3; ++d) {
                    const double q = coord(p, d);
                    const double below = g.cell_lo(c[d], d) - q, above = q - g.cell_hi(c[d], d);
                    const double gap = std::max({below, above, 0.0});
                    gap2 += gap * gap;
                }
                if (gap2 > reach * reach) continue;
                const std::size_t cell = g.index(x, y, z);
                for (std::uint32_t e = g.start[cell]; e < g.start[cell + 1]; ++e) {
                    const double d2 = squared(g.cell_points[e], p);
                    const TetId t(g.cell_ids[e]);
                    if (d2 <= r2 && alive(t)) out.push_back({t, d2});
                }
            }
    // Sorted by squared distance (held in `distance` until the end), then id.
    std::sort(out.begin(), out.end(), [](const TetHit& u, const TetHit& v) {
        return u.distance < v.distance || (u.distance == v.distance && u.tet < v.tet);
    });
    for (TetHit& hit : out) hit.distance = std::sqrt(hit.distance);
}

std::vector<TetHit> NearTipIndex::within(const Point3& p, double radius, const Alive& alive) const {
    std::vector<TetHit> out;
    within(p, radius, alive, out);
    return out;
}

std::vector<TetHit> NearTipIndex::within(const Point3& p, double radius,
                                         const TetMesh& mesh) const {
    return within(p, radius, alive_in(mesh));
}

TetHit NearTipIndex::nearest(const Point3& p, const Alive& alive) const {
    const Impl& g = *impl_;
    if (g.empty()) return {kNoTet, 0};
    if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))) return {kNoTet, 0};
    const std::array<std::int64_t, 3> centre = {g.cell(p.x, 0), g.cell(p.y, 1), g.cell(p.z, 2)};
    // How far p is outside the grid's box along each axis (0 inside), less the slack.
    std::array<double, 3> outside{};
    for (std::size_t d = 0; d < 3; ++d) {
        const double q = coord(p, d);
        outside[d] = std::max({0.0, g.face(0, d) - g.slack - q, q - g.face(g.dim[d], d) - g.slack});
    }
    Best best;
    auto visit = [&](std::uint32_t e) {
        const double d2 = squared(g.cell_points[e], p);
        const TetId t(g.cell_ids[e]);
        if (!(d2 == d2) || best.beats(t, d2) || !alive(t)) return;  // NaN: never
        best = {t, d2};
    };
    // Ring k: the cells at Chebyshev distance k from the centre cell, clamped to the grid.
    const std::int64_t last_ring =
        std::max({centre[0], g.dim[0] - 1 - centre[0], centre[1], g.dim[1] - 1 - centre[1],
                  centre[2], g.dim[2] - 1 - centre[2]});
    for (std::int64_t k = 0; k <= last_ring; ++k) {
        std::array<std::int64_t, 3> a{}, b{};
        for (std::size_t d = 0; d < 3; ++d) {
            a[d] = std::max<std::int64_t>(centre[d] - k, 0);
            b[d] = std::min<std::int64_t>(centre[d] + k, g.dim[d] - 1);
        }
        // The shell: the slabs z = c - k and z = c + k whole, then for the z between, the rows
        // y = c - k and y = c + k whole, then the two end cells of each other row.
        for (std::int64_t z = a[2]; z <= b[2]; ++z) {
            const bool z_face = z == centre[2] - k || z == centre[2] + k;
            for (std::int64_t y = a[1]; y <= b[1]; ++y) {
                const bool y_face = y == centre[1] - k || y == centre[1] + k;
                if (z_face || y_face) {
                    g.scan({a[0], y, z}, {b[0], y, z}, visit);
                } else {
                    if (centre[0] - k >= 0)
                        g.scan({centre[0] - k, y, z}, {centre[0] - k, y, z}, visit);
                    if (k > 0 && centre[0] + k < g.dim[0])
                        g.scan({centre[0] + k, y, z}, {centre[0] + k, y, z}, visit);
                }
            }
        }
        if (!best.tet.valid()) continue;
        // Every cell not yet seen lies beyond one face of the box of rings 0..k that has more
        // grid behind it: no nearer centroid can be there once that face, with the point's gaps
        // to the grid along the other axes, is farther than the best (the bounds carry the
        // slack). The gaps matter for a point outside the grid, as a tip away from the tissue.
        double bound2 = std::numeric_limits<double>::infinity();
        for (std::size_t d = 0; d < 3; ++d) {
            const double q = coord(p, d);
            double others = 0;
            for (std::size_t e = 0; e < 3; ++e)
                if (e != d) others += outside[e] * outside[e];
            // An unseen centroid below the box is below its face plus the slack; above, above
            // its face less the slack.
            if (centre[d] - k > 0) {
                const double gap = std::max(0.0, q - (g.face(centre[d] - k, d) + g.slack));
                bound2 = std::min(bound2, gap * gap + others);
            }
            if (centre[d] + k < g.dim[d] - 1) {
                const double gap = std::max(0.0, g.face(centre[d] + k + 1, d) - g.slack - q);
                bound2 = std::min(bound2, gap * gap + others);
            }
        }
        const double bound = std::sqrt(bound2);
        if (bound * bound > best.d2 * (1 + 1e-9)) break;
    }
    return best.tet.valid() ? TetHit{best.tet, std::sqrt(best.d2)} : TetHit{kNoTet, 0};
}

TetHit NearTipIndex::nearest(const Point3& p, const TetMesh& mesh) const {
    return nearest(p, alive_in(mesh));
}

void NearTipIndex::rebuild(const Alive& alive) {
    impl_->build(alive);
    ++impl_->rebuilds;
}

bool NearTipIndex::rebuild_if_mostly_dead(const TetMesh& mesh) {
    // Removal only: the indexed tets that died are indexed - alive now.
    const std::size_t alive = mesh.num_alive_tets(), indexed = impl_->indexed;
    if (alive >= indexed || 2 * (indexed - alive) <= indexed) return false;
    rebuild(alive_in(mesh));
    return true;
}

std::size_t NearTipIndex::indexed() const { return impl_->indexed; }
std::size_t NearTipIndex::rebuilds() const { return impl_->rebuilds; }

Point3 NearTipIndex::centroid(TetId t) const { return impl_->centroids.at(t.value()); }

NearTipIndex::Alive alive_in(const TetMesh& mesh) {
    return [&mesh](TetId t) { return mesh.alive(t); };
}

}  // namespace cautery
