#include "geom/near_tip.h"

#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/Orthogonal_incremental_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <boost/iterator/function_output_iterator.hpp>
#include <cmath>

namespace cautery {

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using CPoint = Kernel::Point_3;

//! Tree keys are tet ids; this maps them to their centroid.
struct CentroidMap {
    using key_type = std::uint32_t;
    using value_type = CPoint;
    using reference = const CPoint&;
    using category = boost::readable_property_map_tag;
    const std::vector<CPoint>* points = nullptr;
    friend reference get(const CentroidMap& m, key_type k) { return (*m.points)[k]; }
};

using BaseTraits = CGAL::Search_traits_3<Kernel>;
using Traits = CGAL::Search_traits_adapter<std::uint32_t, CentroidMap, BaseTraits>;
using Tree = CGAL::Kd_tree<Traits>;
using Sphere = CGAL::Fuzzy_sphere<Traits>;
using Distance =
    CGAL::Distance_adapter<std::uint32_t, CentroidMap, CGAL::Euclidean_distance<BaseTraits>>;
using Incremental = CGAL::Orthogonal_incremental_neighbor_search<Traits, Distance>;

double squared(const CPoint& c, const Point3& p) {
    const double dx = c.x() - p.x, dy = c.y() - p.y, dz = c.z() - p.z;
    return dx * dx + dy * dy + dz * dz;
}

//! The tree's output: keeps the alive tets within the radius (an assignable functor, as CGAL
//! copies the iterator around).
struct Collect {
    const std::vector<CPoint>* centroids;
    const NearTipIndex::Alive* alive;
    std::vector<TetHit>* out;
    Point3 p;
    double r2;
    void operator()(std::uint32_t k) const {
        const double d2 = squared((*centroids)[k], p);
        if (d2 <= r2 && (*alive)(TetId(k))) out->push_back({TetId(k), d2});
    }
};

//! The nearest alive tet among those within the sphere so far: (squared distance, id).
struct Best {
    TetId tet = kNoTet;
    double d2 = 0;
};

//! The tree's output for a bounded nearest query: keeps the best alive tet within the radius.
struct KeepNearest {
    const std::vector<CPoint>* centroids;
    const NearTipIndex::Alive* alive;
    Best* best;
    Point3 p;
    double r2;
    void operator()(std::uint32_t k) const {
        const double d2 = squared((*centroids)[k], p);
        if (!(d2 <= r2)) return;  // as within()'s filter: a NaN distance is never inside
        const TetId t(k);
        if (best->tet.valid() && (d2 > best->d2 || (d2 == best->d2 && t > best->tet))) return;
        if (!(*alive)(t)) return;
        *best = {t, d2};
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
    std::vector<CPoint> centroids;  // by tet id, every tet
    std::vector<std::uint32_t> keys;
    std::unique_ptr<Tree> tree;
    std::size_t rebuilds = 0;
    //! The typical distance between indexed centroids: the cube root of their bounding box's
    //! volume per tet (0 when they span no volume). nearest() looks within a few of them first.
    double spacing = 0;

    void set_centroid(std::uint32_t t, const Point3& c) { centroids[t] = CPoint(c.x, c.y, c.z); }

    void build(const Alive& alive) {
        keys.clear();
        for (std::uint32_t i = 0; i < centroids.size(); ++i)
            if (alive(TetId(i))) keys.push_back(i);
        tree.reset();
        if (keys.empty()) return;  // CGAL's tree must not be built empty: no tree, no hits
        tree = std::make_unique<Tree>(keys.begin(), keys.end(), Tree::Splitter(),
                                      Traits(CentroidMap{&centroids}));
        tree->build();
        CPoint lo = centroids[keys.front()], hi = lo;
        for (std::uint32_t k : keys) {
            const CPoint& c = centroids[k];
            lo = CPoint(std::min(lo.x(), c.x()), std::min(lo.y(), c.y()), std::min(lo.z(), c.z()));
            hi = CPoint(std::max(hi.x(), c.x()), std::max(hi.y(), c.y()), std::max(hi.z(), c.z()));
        }
        const double volume = (hi.x() - lo.x()) * (hi.y() - lo.y()) * (hi.z() - lo.z());
        spacing = volume > 0 && std::isfinite(volume)
                      ? std::cbrt(volume / static_cast<double>(keys.size()))
                      : 0;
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
    if (!(radius > 0) || !impl_->tree) return;
    const double r2 = radius * radius;
    const auto& centroids = impl_->centroids;
    // A slightly larger sphere, then the exact filter in double: the boundary is ours to define.
    const Sphere query(CPoint(p.x, p.y, p.z), radius * (1 + 1e-9), 0.0, impl_->tree->traits());
    impl_->tree->search(
        boost::make_function_output_iterator(Collect{&centroids, &alive, &out, p, r2}), query);
    // Sorted by squared distance (held in `distance` until the end), then id.
    std::sort(out.begin(), out.end(), [](const TetHit& a, const TetHit& b) {
        return a.distance < b.distance || (a.distance == b.distance && a.tet < b.tet);
    });
    for (TetHit& h : out) h.distance = std::sqrt(h.distance);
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

TetHit NearTipIndex::bounded_nearest(const Point3& p, const Alive& alive, double radius) const {
    // When an alive centroid lies within the sphere, the nearest of those (by our squared
    // distance, then id) is the nearest of all: every other alive centroid is farther than the
    // radius. The sphere is a little larger for the tree, the filter is ours (as in within()).
    Best best;
    const Sphere query(CPoint(p.x, p.y, p.z), radius * (1 + 1e-9), 0.0, impl_->tree->traits());
    impl_->tree->search(boost::make_function_output_iterator(
                            KeepNearest{&impl_->centroids, &alive, &best, p, radius * radius}),
                        query);
    return best.tet.valid() ? TetHit{best.tet, std::sqrt(best.d2)} : TetHit{kNoTet, 0};
}

TetHit NearTipIndex::nearest(const Point3& p, const Alive& alive, TetId hint) const {
    if (!impl_->tree) return {kNoTet, 0};
    const double spacing = impl_->spacing;
    // The hint's own distance bounds the answer's: one sphere through its centroid holds it
    // (unless the hint is not indexed, or so far that the sphere would hold too many).
    if (hint.valid() && hint.value() < impl_->centroids.size() && alive(hint)) {
        const double r = std::sqrt(squared(impl_->centroids[hint.value()], p));
        if (r <= 4 * spacing) {
            const TetHit h = bounded_nearest(p, alive, r);
            if (h.tet.valid()) return h;
        }
    }
    // Spheres of a few centroid spacings, then the incremental search, which allocates and
    // costs a few microseconds: only a point far from every alive centroid needs it.
    for (const double scale : {0.5, 1.0, 2.0, 4.0}) {
        if (!(spacing > 0)) break;
        const TetHit h = bounded_nearest(p, alive, scale * spacing);
        if (h.tet.valid()) return h;
    }
    Incremental search(*impl_->tree, CPoint(p.x, p.y, p.z), 0.0, true,
                       Distance(CentroidMap{&impl_->centroids}));
    // The search's own distances may round differently from ours: keep going past the first
    // alive hit while the tree's distance could still tie with it, and compare in our terms.
    TetHit best{kNoTet, 0};
    double best_d2 = 0, best_tree = 0;
    for (auto it = search.begin(); it != search.end(); ++it) {
        if (best.tet.valid() && it->second > best_tree * (1 + 1e-12)) break;
        const TetId t(it->first);
        if (!alive(t)) continue;
        const double d2 = squared(impl_->centroids[it->first], p);
        if (!best.tet.valid() || d2 < best_d2 || (d2 == best_d2 && t < best.tet)) {
            if (!best.tet.valid()) best_tree = it->second;
            best = {t, 0};
            best_d2 = d2;
        }
    }
    if (best.tet.valid()) best.distance = std::sqrt(best_d2);
    return best;
}

TetHit NearTipIndex::nearest(const Point3& p, const Alive& alive) const {
    return nearest(p, alive, kNoTet);
}

TetHit NearTipIndex::nearest(const Point3& p, const TetMesh& mesh, TetId hint) const {
    return nearest(p, alive_in(mesh), hint);
}

void NearTipIndex::rebuild(const Alive& alive) {
    impl_->build(alive);
    ++impl_->rebuilds;
}

bool NearTipIndex::rebuild_if_mostly_dead(const TetMesh& mesh) {
    // Removal only: the indexed tets that died are indexed - alive now.
    const std::size_t alive = mesh.num_alive_tets(), indexed = impl_->keys.size();
    if (alive >= indexed || 2 * (indexed - alive) <= indexed) return false;
    rebuild(alive_in(mesh));
    return true;
}

std::size_t NearTipIndex::indexed() const { return impl_->keys.size(); }
std::size_t NearTipIndex::rebuilds() const { return impl_->rebuilds; }

Point3 NearTipIndex::centroid(TetId t) const {
    const CPoint& c = impl_->centroids.at(t.value());
    return {c.x(), c.y(), c.z()};
}

NearTipIndex::Alive alive_in(const TetMesh& mesh) {
    return [&mesh](TetId t) { return mesh.alive(t); };
}

}  // namespace cautery
