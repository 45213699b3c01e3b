// The admission report as JSON.
#include "app/validity.h"

namespace cautery::app {

nlohmann::json to_json(const AdmissionReport& report) {
    using nlohmann::json;
    json conformal_problems = json::array();
    for (const auto& p : report.conformal.problems)
        conformal_problems.push_back({{"tets", p.tets}, {"why", p.why}});
    json vertices = json::array();
    for (const auto& p : report.manifold.vertices)
        vertices.push_back({{"vertex", p.vertex}, {"why", p.why}});
    json edges = json::array();
    for (const auto& p : report.manifold.edges)
        edges.push_back({{"a", p.a}, {"b", p.b}, {"why", p.why}});
    return {
        {"valid", report.valid()},
        {"verdict", report.verdict()},
        {"alive_tets", report.alive_tets},
        {"conformal", {{"ok", report.conformal_ok()}, {"problems", conformal_problems}}},
        {"manifold",
         {{"ok", report.manifold_ok()},
          {"checked", report.manifold_checked},
          {"bad_vertices", report.bad_vertices()},
          {"bad_edges", report.bad_edges()},
          {"vertices", vertices},
          {"edges", edges}}},
    };
}

}  // namespace cautery::app
