// Reading and admitting a mesh the way the commands do (a progress line on a terminal, the
// seconds each step took), and the admission report (geom/admission.h) as they show it: JSON
// with every problem. `cautery check` prints it; `cautery remove` refuses a mesh it does not pass.
#pragma once

#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/progress.h"
#include "geom/admission.h"
#include "io/read_result.h"

namespace cautery::app {

//! \brief One command's reading and admission of one mesh file.
class MeshCheck {
   public:
    MeshCheck(const std::string& command, const std::string& path);
    //! \brief load_mesh (fails the command when the file is unreadable).
    [[nodiscard]] ReadResult read();
    //! \brief admit(data), with the progress line following its checks.
    [[nodiscard]] AdmissionReport admit(const MeshData& data, bool allow_inverted,
                                        bool pair_search = false);
    //! \brief Erases the progress line.
    void finish() { progress_.finish(); }
    //! \brief {"read": s, "conformal": s, ...}: the seconds of each step so far.
    [[nodiscard]] nlohmann::json seconds() const;

   private:
    void begin(const std::string& name);
    void end();

    std::string command_, path_;
    PhaseProgress progress_;
    std::vector<std::pair<std::string, double>> seconds_;
    std::chrono::steady_clock::time_point since_;
    bool open_ = false;
};

//! \brief What the reader did beside reading tets, for the first line of a command's output:
//! " (12 other elements skipped; 40 second-order tets read by their 4 corners)", or "".
[[nodiscard]] std::string read_notes(const ReadResult& read);

//! \brief {"valid", "verdict", "alive_tets", "conformal": {"ok", "problems": [{"tets", "why"}],
//! "intersecting_pairs", "candidate_pairs"}, "inverted": {"ok", "allowed", "count", "tets"},
//! "manifold": {"ok", "checked", "bad_vertices": [v], "bad_edges": [[a, b]],
//! "vertices": [{"vertex", "why"}], "edges": [{"a", "b", "why"}]}} with every problem.
[[nodiscard]] nlohmann::json to_json(const AdmissionReport& report);

//! \brief {"file", "format", "vertices", "tets", "skipped_elements", "higher_order_tets"}.
[[nodiscard]] nlohmann::json read_json(const std::string& path, const ReadResult& read);

}  // namespace cautery::app
