// The admission report (geom/admission.h) as the commands show it: JSON with every problem.
// `cautery check` prints it; `cautery remove` refuses a mesh that it does not pass.
#pragma once

#include <nlohmann/json.hpp>

#include "geom/admission.h"

namespace cautery::app {

//! \brief {"valid", "verdict", "alive_tets", "conformal": {"ok", "problems": [{"tets", "why"}]},
//! "manifold": {"ok", "checked", "bad_vertices": [v], "bad_edges": [[a, b]],
//! "vertices": [{"vertex", "why"}], "edges": [{"a", "b", "why"}]}} with every problem.
[[nodiscard]] nlohmann::json to_json(const AdmissionReport& report);

}  // namespace cautery::app
