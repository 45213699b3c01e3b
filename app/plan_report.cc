// Text and JSON forms of plans and classifications.
#include "app/plan_report.h"

#include <vector>

#include "core/text.h"

namespace cautery::app {

namespace {

std::string edge_text(const Edge& e) { return cat("(", e.a.value(), ", ", e.b.value(), ")"); }

nlohmann::json edge_json(const Edge& e) { return {e.a.value(), e.b.value()}; }

}  // namespace

std::string describe(const Classification& c) {
    std::string s;
    switch (c.kind) {
        case SingularityKind::none: s = "removable alone"; break;
        case SingularityKind::vertex:
            s = cat("vertex singularity at vertex ", c.vertex.value());
            break;
        case SingularityKind::edge: s = "edge singularity at edge " + edge_text(c.edge); break;
        case SingularityKind::multiple: {
            s = "several singularities:";
            if (!c.surface_vertices.empty()) {
                s += " surface vertices ";
                s += join(c.surface_vertices, ", ", [](VertexId v) { return v.value(); });
            }
            if (!c.surface_edges.empty()) {
                s += c.surface_vertices.empty() ? " surface edges " : "; surface edges ";
                s += join(c.surface_edges, ", ", edge_text);
            }
            break;
        }
    }
    s += cat(", ", c.surface_faces, c.surface_faces == 1 ? " surface face" : " surface faces");
    return s;
}

std::string json_name(SingularityKind k) {
    switch (k) {
        case SingularityKind::none: return "none";
        case SingularityKind::vertex: return "vertex";
        case SingularityKind::edge: return "edge";
        case SingularityKind::multiple: return "multiple";
    }
    return "unknown";
}

std::string json_name(Strategy s) {
    switch (s) {
        case Strategy::single: return "single";
        case Strategy::simple_path: return "simple_path";
        case Strategy::extended_path: return "extended_path";
        case Strategy::half_adjacency: return "half_adjacency";
        case Strategy::whole_adjacency: return "whole_adjacency";
        case Strategy::exact: return "exact";
        case Strategy::unresolved: return "unresolved";
    }
    return "unknown";
}

nlohmann::json to_json(const Classification& c) {
    nlohmann::json j = {{"kind", json_name(c.kind)}, {"surface_faces", c.surface_faces}};
    if (c.kind == SingularityKind::vertex) j["vertex"] = c.vertex.value();
    if (c.kind == SingularityKind::edge) j["edge"] = edge_json(c.edge);
    if (c.kind == SingularityKind::multiple) {
        std::vector<std::uint32_t> vertices;
        for (VertexId v : c.surface_vertices) vertices.push_back(v.value());
        nlohmann::json edges = nlohmann::json::array();
        for (const Edge& e : c.surface_edges) edges.push_back(edge_json(e));
        j["surface_vertices"] = vertices;
        j["surface_edges"] = edges;
    }
    return j;
}

nlohmann::json to_json(const Plan& plan) {
    std::vector<std::uint32_t> tets;
    for (TetId t : plan.tets) tets.push_back(t.value());
    return {{"target", plan.target.value()},
            {"classification", to_json(plan.classification)},
            {"strategy", json_name(plan.strategy)},
            {"tets", tets},
            {"candidates_tested", plan.candidates_tested}};
}

}  // namespace cautery::app
