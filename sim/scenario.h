// A complete run, from its description: load or generate the mesh (refusing bad input with a
// clear message), aim the scene, build the gesture and the simulated device, run the loop, and
// compute the report. Also the built-in scenarios: the default liver run and the paper's
// experiment on its five meshes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/mesh_data.h"
#include "core/solver.h"
#include "core/tet_mesh.h"
#include "sim/gesture.h"
#include "sim/report.h"
#include "sim/scene.h"
#include "sim/simulator.h"

namespace cautery::sim {

//! \brief What kind of failure an InputError is; the command maps it to its exit code.
enum class ErrorKind {
    bad_input,     //!< unreadable file, bad argument, cannot write
    invalid_mesh,  //!< the mesh is not admitted (geom/admission.h): not manifold, not conformal
    internal,      //!< a bug, or a generator that failed
};

//! \brief Bad input: `what()` is the whole message for people; `kind()` what went wrong.
class InputError : public std::runtime_error {
   public:
    explicit InputError(const std::string& message, ErrorKind kind = ErrorKind::bad_input)
        : std::runtime_error(message), kind_(kind) {}
    [[nodiscard]] ErrorKind kind() const { return kind_; }

   private:
    ErrorKind kind_;
};

struct RunSpec {
    std::string name;                   //!< for the report (default: the file or shape name)
    std::optional<MeshData> mesh_data;  //!< the mesh itself, when set (checked like a file)
    std::string mesh_file;              //!< a mesh file, or empty to generate `shape`
    std::string shape = "liver";        //!< gen/ shape when no file is given
    std::size_t tets = 0;               //!< gen/ target (0: the shape's default)
    std::string gesture = "strokes";    //!< a built-in gesture name, or a CSV file
    std::size_t steps = 0;              //!< 0: kDefaultSteps for built-in gestures, all of a CSV
    std::uint64_t seed = 1;             //!< the mesh (gen/), the gesture and the noise
    double radius = 0;                  //!< 0: default_radius(); else must be > 0
    std::optional<Point3> work_centre;
    std::size_t max_operations = 0;
    SolverMode solver = SolverMode::full;
    bool validate = false;
    bool allow_inverted = false;  //!< admit a mesh with negatively oriented tets
    double noise_counts = 0;      //!< encoder noise (ignored for a CSV gesture: replays exactly)
    bool record_readings = false;
    bool record_plans = false;
    //! The solver's work budget per step, microseconds (counted units, see budgeted_solver.h);
    //! 0: none.
    double step_budget_us = kDefaultStepBudgetUs;
    //! The exact searches' share of it per step, microseconds; 0: the whole budget.
    double search_quota_us = kDefaultSearchQuotaUs;
};

//! Steps of a built-in gesture when none are asked for (at 1 kHz: 8 s of surgery).
inline constexpr std::size_t kDefaultSteps = 8000;

struct RunResult {
    MeshData input;
    TetMesh mesh;  //!< the carved mesh
    Scene scene;
    Gesture gesture;
    RunLog log;
    Report report;
    double seconds = 0;  //!< wall time of the loop
};

//! \brief The mesh of a spec, read or generated, and admitted (geom/admission.h).
//! \throws InputError (unreadable: bad_input; not admitted: invalid_mesh).
[[nodiscard]] MeshData load_input(const RunSpec& spec);

//! \brief Runs a spec. `on_step` is called after every step (progress, frames).
//! \throws InputError for bad input; SimulationError for a broken invariant.
[[nodiscard]] RunResult run_spec(const RunSpec& spec,
                                 const std::function<void(const Simulator&)>& on_step = {});

//! \brief `cautery sim` with no arguments: strokes on the liver of 8454 tets, 30 s of surgery.
[[nodiscard]] RunSpec default_scenario();

//! \brief The paper's experiment: mesh i of section 4 (0-based), with the paper's operation count
//! as the stop criterion, the strokes gesture, and the given solver.
[[nodiscard]] RunSpec paper_scenario(std::size_t mesh, SolverMode solver, std::uint64_t seed);

[[nodiscard]] const char* to_string(SolverMode mode);

}  // namespace cautery::sim
