// 3.4.3 on its own: solve_edge_singularity() hands its candidates to a recording sink, checked
// against the fan of the singular edge read from the raw arrays by brute force (two sides that
// meet only at the target and make up the whole fan, each a chain from the target to the
// surface; the preferred side first; the whole fan last); with the independent validator as the
// judge, the remedy finds the solver's plan. Cases: the paper's figure 2 (the fan around a
// cube's diagonal opened by one removal) and carved grids.
#include "core/edge_singularity.h"

#include <gtest/gtest.h>

#include <set>

#include "core/classification.h"
#include "core/solver.h"
#include "testkit/carving.h"
#include "testkit/grid_mesh.h"
#include "testkit/remedies.h"

namespace cautery {
namespace {

std::set<std::uint32_t> tet_ids(const TetSet& s) {
    std::set<std::uint32_t> r;
    for (TetId t : s) r.insert(t.value());
    return r;
}

double raw_volume(const MeshData& d, const std::set<std::uint32_t>& tets) {
    double v = 0;
    for (std::uint32_t t : tets) {
        const auto& c = d.tets[t];
        const Point3 &p = d.points[c[0]], &q = d.points[c[1]], &r = d.points[c[2]],
                     &s = d.points[c[3]];
        const double ax = q.x - p.x, ay = q.y - p.y, az = q.z - p.z;
        const double bx = r.x - p.x, by = r.y - p.y, bz = r.z - p.z;
        const double cx = s.x - p.x, cy = s.y - p.y, cz = s.z - p.z;
        v += std::abs(ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) +
                      az * (bx * cy - by * cx)) /
             6;
    }
    return v;
}

// Checks the three offers a refusing sink gets for target t singular at edge e.
void check_fan_offers(const TetMesh& m, TetId target, Edge e, Criterion criterion) {
    const MeshData d = m.to_data();
    const auto surface = testkit::raw_surface_faces(d);
    auto holds = [&](std::uint32_t t, std::uint32_t u) {
        return std::find(d.tets[t].begin(), d.tets[t].end(), u) != d.tets[t].end();
    };
    std::set<std::uint32_t> fan;  // alive tets holding both ends of e
    for (std::uint32_t t = 0; t < d.tets.size(); ++t)
        if (is_alive(d, t) && holds(t, e.a.value()) && holds(t, e.b.value())) fan.insert(t);
    // Does t have a surface face holding e (an end of the fan)?
    auto ends_fan = [&](std::uint32_t t) {
        for (const auto& f : surface) {
            int in = 0;
            for (std::uint32_t x : f) in += holds(t, x) ? 1 : 0;
            if (in == 3 && std::count(f.begin(), f.end(), e.a.value()) &&
                std::count(f.begin(), f.end(), e.b.value()))
                return true;
        }
        return false;
    };
    // Two tets of the fan are next to each other when they share a face (three corners).
    auto next_to = [&](std::uint32_t s, std::uint32_t t) {
        int n = 0;
        for (std::uint32_t x : d.tets[s]) n += holds(t, x) ? 1 : 0;
        return n == 3;
    };

    SolverOptions o;
    o.criterion = criterion;
    testkit::RecordingSink sink;
    solve_edge_singularity(m, target, e, o, sink);
    ASSERT_EQ(sink.offers.size(), 3u);
    EXPECT_EQ(sink.offers[0].strategy, Strategy::half_adjacency);
    EXPECT_EQ(sink.offers[1].strategy, Strategy::half_adjacency);
    EXPECT_EQ(sink.offers[2].strategy, Strategy::whole_adjacency);
    const auto first = tet_ids(sink.offers[0].set), second = tet_ids(sink.offers[1].set);
    EXPECT_EQ(tet_ids(sink.offers[2].set), fan);
    std::set<std::uint32_t> both, either;
    std::set_intersection(first.begin(), first.end(), second.begin(), second.end(),
                          std::inserter(both, both.end()));
    std::set_union(first.begin(), first.end(), second.begin(), second.end(),
                   std::inserter(either, either.end()));
    EXPECT_EQ(both, std::set<std::uint32_t>{target.value()});
    EXPECT_EQ(either, fan);
    for (const auto* side : {&first, &second}) {
        // A chain from the target: each tet but the far end has a successor next to it, and the
        // far end (only it) reaches the surface along e.
        int ends = 0;
        for (std::uint32_t t : *side) {
            int neighbours = 0;
            for (std::uint32_t u : *side) neighbours += u != t && next_to(t, u) ? 1 : 0;
            EXPECT_LE(neighbours, 2);
            if (side->size() > 1) {
                EXPECT_GE(neighbours, 1) << "side not connected at " << t;
            }
            if (t != target.value()) ends += ends_fan(t) ? 1 : 0;
        }
        EXPECT_EQ(ends, 1);
    }
    if (criterion == Criterion::cardinality) {
        EXPECT_LE(first.size(), second.size());
    } else {
        EXPECT_LE(raw_volume(d, first), raw_volume(d, second));
    }
}

struct CubeFan {
    TetMesh mesh;
    std::array<TetId, 6> fan{};
    Edge diagonal;
};

// Figure 2 (left): the six Kuhn tets of one cube around its diagonal, fan[0] removed.
CubeFan opened_cube_fan() {
    CubeFan c{TetMesh::build(testkit::grid_mesh(1, 1, 1)), {}, {}};
    const std::array<std::array<int, 3>, 6> ring = {
        {{0, 1, 2}, {0, 2, 1}, {2, 0, 1}, {2, 1, 0}, {1, 2, 0}, {1, 0, 2}}};
    for (int i = 0; i < 6; ++i) c.fan[i] = testkit::kuhn_tet(c.mesh, 1, 1, {0, 0, 0}, ring[i]);
    c.diagonal = Edge(VertexId(testkit::grid_vertex(1, 1, 0, 0, 0)),
                      VertexId(testkit::grid_vertex(1, 1, 1, 1, 1)));
    c.mesh.remove(c.fan[0], 0);
    return c;
}

TEST(EdgeSingularity, Figure2TheSidesOfAnOpenedFan) {
    const CubeFan c = opened_cube_fan();
    for (int i : {2, 3, 4}) {
        SCOPED_TRACE("fan[" + std::to_string(i) + "]");
        check_fan_offers(c.mesh, c.fan[i], c.diagonal, Criterion::cardinality);
        check_fan_offers(c.mesh, c.fan[i], c.diagonal, Criterion::volume);
    }
    // Next to an end of the fan the sides have 2 and 4 tets: the 2 first.
    testkit::RecordingSink sink;
    solve_edge_singularity(c.mesh, c.fan[2], c.diagonal, {}, sink);
    ASSERT_EQ(sink.offers.size(), 3u);
    EXPECT_EQ(tet_ids(sink.offers[0].set),
              (std::set<std::uint32_t>{c.fan[1].value(), c.fan[2].value()}));
    EXPECT_EQ(sink.offers[1].set.size(), 4u);
}

TEST(EdgeSingularity, AKeptSideEndsTheRemedy) {
    const CubeFan c = opened_cube_fan();
    for (std::size_t keep_at : {1u, 2u, 3u}) {
        testkit::RecordingSink sink;
        sink.accept = [&](const TetSet&) { return sink.offers.size() + 1 == keep_at; };
        solve_edge_singularity(c.mesh, c.fan[3], c.diagonal, {}, sink);
        EXPECT_EQ(sink.offers.size(), keep_at);
    }
}

// Edge-singular targets of carved grids, each with its mesh and singular edge.
template <class F>
void for_each_edge_target(F&& f) {
    testkit::for_each_carved_singular_target(
        8, 40, [&](const TetMesh& m, TetId t, const Classification& c) {
            if (c.kind == SingularityKind::edge) f(m, t, c.edge);
        });
}

TEST(EdgeSingularity, CarvedGridsAgainstTheRawFan) {
    int targets = 0;
    for_each_edge_target([&](const TetMesh& m, TetId t, Edge e) {
        SCOPED_TRACE("target " + std::to_string(t.value()));
        check_fan_offers(m, t, e, Criterion::cardinality);
        check_fan_offers(m, t, e, Criterion::volume);
        ++targets;
    });
    EXPECT_GT(targets, 10);
}

TEST(EdgeSingularity, JudgedByTheValidatorItFindsTheSolversPlan) {
    int resolved = 0;
    for_each_edge_target([&](const TetMesh& m, TetId t, Edge e) {
        SolverOptions paper;
        paper.mode = SolverMode::paper;
        testkit::ValidatorJudgedSink judge(m);
        solve_edge_singularity(m, t, e, paper, judge);
        const Plan p = solve_heuristics(m, t, paper);
        ASSERT_EQ(judge.best.has_value(), p.resolved()) << "target " << t.value();
        if (!p.resolved()) return;
        ++resolved;
        EXPECT_EQ(judge.best->tets(), p.tets) << "target " << t.value();
        EXPECT_EQ(judge.best_strategy, p.strategy) << "target " << t.value();
    });
    EXPECT_GT(resolved, 10);
}

}  // namespace
}  // namespace cautery
