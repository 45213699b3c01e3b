// The tables from a hand-made operation log, with every expected value worked out by hand from
// the definitions in report.h; and the JSON keys the issue asks for.
#include "sim/report.h"

#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace cautery::sim {
namespace {

Operation op(SingularityKind kind, int faces, Strategy s, std::size_t card) {
    Operation o;
    o.kind = kind;
    o.surface_faces = faces;
    o.strategy = s;
    o.cardinality = card;
    return o;
}

RunLog ten_operations() {
    using K = SingularityKind;
    using S = Strategy;
    RunLog log;
    for (int i = 0; i < 6; ++i) log.operations.push_back(op(K::none, i % 4, S::single, 1));
    log.operations.push_back(op(K::vertex, 1, S::simple_path, 3));
    log.operations.push_back(op(K::vertex, 1, S::unresolved, 0));
    log.operations.push_back(op(K::edge, 2, S::whole_adjacency, 4));
    log.operations.push_back(op(K::vertex, 0, S::exact, 2));  // no surface face: "other"
    log.step_time_us = {5, 1, 4, 2, 3, 100, 6, 7, 8, 9};
    log.steps = 10;
    log.steps_over_budget = 2;
    log.deferred = 3;
    return log;
}

TEST(Report, TablesFollowTheDefinitions) {
    const Report r = make_report(ten_operations(), "m", "full");
    EXPECT_EQ(r.operations, 10u);
    EXPECT_DOUBLE_EQ(*r.importance.removable, 0.6);
    EXPECT_DOUBLE_EQ(*r.importance.vertex_problems, 0.2);
    EXPECT_DOUBLE_EQ(*r.importance.edge_problems, 0.1);
    EXPECT_DOUBLE_EQ(*r.importance.other_problems, 0.1);
    EXPECT_EQ(r.vertex.count, 2u);
    EXPECT_DOUBLE_EQ(*r.vertex.simple_path, 0.5);
    EXPECT_DOUBLE_EQ(*r.vertex.extended_path, 0.0);
    EXPECT_DOUBLE_EQ(*r.vertex.unresolved, 0.5);
    EXPECT_DOUBLE_EQ(*r.vertex.mean_cardinality, 3.0);  // over the solved one only
    EXPECT_DOUBLE_EQ(*r.edge.whole_adjacency, 1.0);
    EXPECT_DOUBLE_EQ(*r.edge.half_adjacency, 0.0);
    EXPECT_DOUBLE_EQ(*r.edge.mean_cardinality, 4.0);
    EXPECT_EQ(r.other.count, 1u);
    EXPECT_DOUBLE_EQ(*r.other.resolved, 1.0);
    EXPECT_DOUBLE_EQ(*r.other.mean_cardinality, 2.0);
    EXPECT_DOUBLE_EQ(*r.global.unsolved, 0.1);
    EXPECT_DOUBLE_EQ(*r.global.mean_cardinality, (6 + 3 + 4 + 2) / 9.0);
    EXPECT_DOUBLE_EQ(*r.global.problems_unsolved, 0.25);
    EXPECT_DOUBLE_EQ(*r.global.problems_mean_cardinality, 3.0);
    // Nearest rank over {1..9, 100}: p50 is the 5th value, p99 and p99.9 the 10th.
    EXPECT_DOUBLE_EQ(*r.step_time_us.p50, 5.0);
    EXPECT_DOUBLE_EQ(*r.step_time_us.p99, 100.0);
    EXPECT_DOUBLE_EQ(*r.step_time_us.p999, 100.0);
    EXPECT_DOUBLE_EQ(*r.step_time_us.max, 100.0);
    EXPECT_FALSE(r.manifold_after_every_step.has_value());
}

TEST(Report, ATakenOperationIsSolvedButOwnsNoTets) {
    RunLog log = ten_operations();
    // A vertex problem removed by another target's plan (a simple path) while deferred.
    Operation taken = op(SingularityKind::vertex, 1, Strategy::simple_path, 0);
    taken.taken = true;
    log.operations.push_back(taken);
    const Report r = make_report(log, "m", "full");
    EXPECT_EQ(r.vertex.count, 3u);
    EXPECT_DOUBLE_EQ(*r.vertex.simple_path, 2.0 / 3);  // solved, by that plan's strategy
    EXPECT_DOUBLE_EQ(*r.vertex.unresolved, 1.0 / 3);
    EXPECT_DOUBLE_EQ(*r.vertex.mean_cardinality, 3.0);  // still the one set of 3 tets
    EXPECT_DOUBLE_EQ(*r.global.unsolved, 1.0 / 11);
    EXPECT_DOUBLE_EQ(*r.global.mean_cardinality, (6 + 3 + 4 + 2) / 9.0);
    EXPECT_DOUBLE_EQ(*r.global.problems_unsolved, 1.0 / 5);
    EXPECT_DOUBLE_EQ(*r.global.problems_mean_cardinality, 3.0);
}

TEST(Report, TheTailIsNearestRank) {
    RunLog log;
    for (int i = 2000; i >= 1; --i) log.step_time_us.push_back(i);  // any order
    const Report r = make_report(log, "m", "full");
    EXPECT_DOUBLE_EQ(*r.step_time_us.p50, 1000.0);
    EXPECT_DOUBLE_EQ(*r.step_time_us.p99, 1980.0);   // ceil(0.99 * 2000)
    EXPECT_DOUBLE_EQ(*r.step_time_us.p999, 1998.0);  // ceil(0.999 * 2000)
    EXPECT_DOUBLE_EQ(*r.step_time_us.max, 2000.0);
}

TEST(Report, EmptyTablesAreNullNotZero) {
    RunLog log;
    log.operations.push_back(op(SingularityKind::none, 3, Strategy::single, 1));
    const Report r = make_report(log, "m", "paper");
    EXPECT_FALSE(r.vertex.simple_path.has_value());
    EXPECT_FALSE(r.edge.mean_cardinality.has_value());
    EXPECT_FALSE(r.step_time_us.p50.has_value());
    const nlohmann::json j = nlohmann::json::parse(report_json(r));
    EXPECT_TRUE(j["vertex"]["simple_path"].is_null());
    EXPECT_EQ(j["importance"]["removable"], 1.0);
    EXPECT_TRUE(j["manifold_after_every_step"].is_null());
}

//! The cells of the row under `title`'s header line in print_report's text, split at blanks.
std::vector<std::string> text_row(const std::string& text, const std::string& title) {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line) && line.rfind(title, 0) != 0) {
    }
    std::getline(in, line);  // the header
    std::getline(in, line);  // our row
    std::istringstream cells(line);
    std::vector<std::string> out;
    for (std::string c; cells >> c;) out.push_back(c);
    return out;
}

TEST(Report, TheTextAndTheJsonCarryTheTablesValues) {
    // ten_operations() with the step times 2000 down to 1: every value by hand (the first
    // test's tables; nearest rank p50 1000, p99 ceil(0.99 * 2000) = 1980, p99.9 1998).
    RunLog log = ten_operations();
    log.step_time_us.clear();
    for (int i = 2000; i >= 1; --i) log.step_time_us.push_back(i);
    log.steps = 2000;
    const Report r = make_report(log, "m", "full");
    std::ostringstream out;
    print_report(out, r);
    const std::string text = out.str();
    using Cells = std::vector<std::string>;
    EXPECT_EQ(text_row(text, "Importance of the algorithm"),
              (Cells{"10", "60.0%", "20.0%", "10.0%", "10.0%"}))
        << text;
    // problems, simple path, extended path, exact, non resolved, average card.
    EXPECT_EQ(text_row(text, "Algorithm on the vertices"),
              (Cells{"2", "50.0%", "0.0%", "0.0%", "50.0%", "3.0"}))
        << text;
    // problems, half adjacency, whole adjacency, exact, non resolved, average card.
    EXPECT_EQ(text_row(text, "Algorithm on the edges"),
              (Cells{"1", "0.0%", "100.0%", "0.0%", "0.0%", "4.0"}))
        << text;
    EXPECT_EQ(text_row(text, "Other problems"), (Cells{"1", "100.0%", "0.0%", "2.0"})) << text;
    // 1 of 10 unsolved, 15 tets over the 9 solved; 1 of the 4 problems, 9 tets over 3.
    EXPECT_EQ(text_row(text, "Global figures"), (Cells{"10.0%", "1.67", "25.0%", "3.00"})) << text;
    EXPECT_NE(text.find("  step time: p50 1000.0 us, p99 1980.0 us, p99.9 1998.0 us, max "
                        "2000.0 us\n"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("  the 2000 steps the machine did not preempt: p50 1000.0 us, p99 1980.0 "
                        "us, p99.9 1998.0 us, max 2000.0 us\n"),
              std::string::npos)
        << text;

    const nlohmann::json j = nlohmann::json::parse(report_json(r));
    EXPECT_EQ(j["vertex"]["simple_path"], 0.5);
    EXPECT_EQ(j["vertex"]["extended_path"], 0.0);
    EXPECT_EQ(j["vertex"]["exact"], 0.0);
    EXPECT_EQ(j["vertex"]["unresolved"], 0.5);
    EXPECT_EQ(j["vertex"]["mean_cardinality"], 3.0);
    EXPECT_EQ(j["edge"]["half_adjacency"], 0.0);
    EXPECT_EQ(j["edge"]["whole_adjacency"], 1.0);
    EXPECT_EQ(j["edge"]["exact"], 0.0);
    EXPECT_EQ(j["edge"]["unresolved"], 0.0);
    EXPECT_EQ(j["edge"]["mean_cardinality"], 4.0);
    EXPECT_EQ(j["other"]["resolved"], 1.0);
    EXPECT_EQ(j["other"]["unresolved"], 0.0);
    EXPECT_EQ(j["other"]["mean_cardinality"], 2.0);
    EXPECT_EQ(j["global"]["unsolved"], 0.1);
    EXPECT_EQ(j["global"]["problems_unsolved"], 0.25);
    EXPECT_EQ(j["global"]["problems_mean_cardinality"], 3.0);
    for (const char* tail : {"step_time_us", "unpreempted_step_time_us"}) {
        EXPECT_EQ(j[tail]["p50"], 1000.0) << tail;
        EXPECT_EQ(j[tail]["p99"], 1980.0) << tail;
        EXPECT_EQ(j[tail]["p999"], 1998.0) << tail;
        EXPECT_EQ(j[tail]["max"], 2000.0) << tail;
    }
}

TEST(Report, JsonHasTheIssuesKeys) {
    RunLog log = ten_operations();
    log.manifold_after_every_step = true;
    const nlohmann::json j = nlohmann::json::parse(report_json(make_report(log, "m", "full")));
    EXPECT_EQ(j["operations"], 10);
    for (const char* k : {"removable", "vertex_problems", "edge_problems", "other_problems"})
        EXPECT_TRUE(j["importance"][k].is_number()) << k;
    for (const char* k : {"simple_path", "extended_path", "unresolved", "mean_cardinality"})
        EXPECT_TRUE(j["vertex"][k].is_number()) << k;
    for (const char* k : {"half_adjacency", "whole_adjacency", "unresolved", "mean_cardinality"})
        EXPECT_TRUE(j["edge"][k].is_number()) << k;
    for (const char* k :
         {"unsolved", "mean_cardinality", "problems_unsolved", "problems_mean_cardinality"})
        EXPECT_TRUE(j["global"][k].is_number()) << k;
    for (const char* k : {"p50", "p99", "p999", "max"})
        EXPECT_TRUE(j["step_time_us"][k].is_number()) << k;
    EXPECT_EQ(j["steps_over_budget"], 2);
    EXPECT_EQ(j["deferred"], 3);
    EXPECT_EQ(j["manifold_after_every_step"], true);
    EXPECT_FALSE(j.contains("name"));

    const std::vector<Report> two{make_report(log, "a", "paper"), make_report(log, "b", "full")};
    const nlohmann::json all = nlohmann::json::parse(reports_json(two));
    ASSERT_EQ(all["meshes"].size(), 2u);
    EXPECT_EQ(all["meshes"][0]["name"], "a");
    EXPECT_EQ(all["meshes"][1]["solver"], "full");
    EXPECT_EQ(all["meshes"][1]["operations"], 10);
}

}  // namespace
}  // namespace cautery::sim
