#include "sim/spatial_index.h"

#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/Orthogonal_incremental_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>
#include <iterator>

namespace cautery::sim {

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using CPoint = Kernel::Point_3;

//! Tree keys are indices into the centroid array; this maps them to their point.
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

}  // namespace

Point3 centroid(const TetMesh& mesh, TetId t) {
    const auto v = mesh.vertices(t);
    return 0.25 * (mesh.point(v[0]) + mesh.point(v[1]) + mesh.point(v[2]) + mesh.point(v[3]));
}

struct SpatialIndex::Impl {
    std::vector<CPoint> centroids;  // by tet id (all tets, so keys are tet ids)
    std::vector<std::uint32_t> keys;
    std::unique_ptr<Tree> tree;
    std::size_t alive_at_build = 0;
    std::size_t rebuilds = 0;

    void build(const TetMesh& mesh) {
        keys.clear();
        for (std::uint32_t i = 0; i < mesh.num_tets(); ++i)
            if (mesh.alive(TetId(i))) keys.push_back(i);
        alive_at_build = keys.size();
        tree.reset();
        if (keys.empty()) return;  // CGAL's tree must not be built empty: no tree, no hits
        tree = std::make_unique<Tree>(keys.begin(), keys.end(), Tree::Splitter(),
                                      Traits(CentroidMap{&centroids}));
        tree->build();
    }
};

SpatialIndex::SpatialIndex(const TetMesh& mesh) : mesh_(mesh), impl_(std::make_unique<Impl>()) {
    impl_->centroids.reserve(mesh.num_tets());
    for (std::uint32_t i = 0; i < mesh.num_tets(); ++i) {
        const Point3 c = centroid(mesh, TetId(i));
        impl_->centroids.emplace_back(c.x, c.y, c.z);
    }
    impl_->build(mesh);
}

SpatialIndex::~SpatialIndex() = default;

void SpatialIndex::rebuild() {
    impl_->build(mesh_);
    ++impl_->rebuilds;
}

void SpatialIndex::maybe_rebuild() {
    // Removal only: the tets of the tree that died are alive_at_build - alive now.
    const std::size_t alive = mesh_.num_alive_tets();
    if (alive < impl_->alive_at_build &&
        2 * (impl_->alive_at_build - alive) > impl_->alive_at_build)
        rebuild();
}

std::vector<TetHit> SpatialIndex::within(const Point3& p, double radius) {
    maybe_rebuild();
    std::vector<TetHit> hits;
    if (!(radius > 0) || !impl_->tree) return hits;
    std::vector<std::uint32_t> found;
    // A slightly larger sphere, then the exact filter in double: the boundary is ours to define.
    const Sphere query(CPoint(p.x, p.y, p.z), radius * (1 + 1e-9), 0.0, impl_->tree->traits());
    impl_->tree->search(std::back_inserter(found), query);
    for (std::uint32_t k : found) {
        const TetId t(k);
        if (!mesh_.alive(t)) continue;
        const CPoint& c = impl_->centroids[k];
        const Point3 d{c.x() - p.x, c.y() - p.y, c.z() - p.z};
        const double dist = std::sqrt(dot(d, d));
        if (dist <= radius) hits.push_back({t, dist});
    }
    std::sort(hits.begin(), hits.end(), [](const TetHit& a, const TetHit& b) {
        return a.distance < b.distance || (a.distance == b.distance && a.tet < b.tet);
    });
    return hits;
}

TetHit SpatialIndex::nearest(const Point3& p) {
    maybe_rebuild();
    if (mesh_.num_alive_tets() == 0 || !impl_->tree) return {kNoTet, 0};
    Incremental search(*impl_->tree, CPoint(p.x, p.y, p.z), 0.0, true,
                       Distance(CentroidMap{&impl_->centroids}));
    for (auto it = search.begin(); it != search.end(); ++it) {
        const TetId t(it->first);
        if (mesh_.alive(t)) return {t, std::sqrt(it->second)};
    }
    return {kNoTet, 0};
}

std::size_t SpatialIndex::rebuilds() const { return impl_->rebuilds; }
std::size_t SpatialIndex::indexed() const { return impl_->keys.size(); }

}  // namespace cautery::sim
