// How `cautery remove` shows a plan: the classification of the target (singular vertex or edge,
// surface faces), the strategy that found the set, and its tets; as text or as JSON.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "core/classification.h"
#include "core/plan.h"

namespace cautery::app {

//! \brief e.g. "vertex singularity at vertex 17, 1 surface face".
[[nodiscard]] std::string describe(const Classification& c);

//! \brief snake_case names for JSON: "none", "vertex", "edge", "multiple"; "single",
//! "simple_path", "extended_path", "half_adjacency", "whole_adjacency", "exact", "unresolved".
[[nodiscard]] std::string json_name(SingularityKind k);
[[nodiscard]] std::string json_name(Strategy s);

//! \brief {"kind", "surface_faces", "vertex"?, "edge"?, "surface_vertices"?, "surface_edges"?}.
[[nodiscard]] nlohmann::json to_json(const Classification& c);

//! \brief {"target", "classification", "strategy", "tets", "candidates_tested"}.
[[nodiscard]] nlohmann::json to_json(const Plan& plan);

}  // namespace cautery::app
