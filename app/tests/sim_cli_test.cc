// `cautery sim` through the built binary (ctest label e2e): bad input gets a clear error and the
// documented exit code; a run writes its report, carved mesh, frames, picture and recording,
// judged by the io readers and the independent validator; no arguments runs the liver scenario.
// Sanitizer builds define CAUTERY_E2E_LIGHT (fewer steps).
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "app/tests/cli_run.h"
#include "core/manifold_validator.h"
#include "io/mesh_io.h"

#ifndef CAUTERY_E2E_LIGHT
#define CAUTERY_E2E_LIGHT 0
#endif

namespace cautery {
namespace {

using namespace cli_test;

Outcome run_cli(std::vector<std::string> args) {
    args.insert(args.begin(), "sim");
    return cautery(args);
}

std::string data_file(const std::string& name) { return kMeshes + name; }

TEST(CliSim, BadInputGivesAClearErrorAndNonZeroExit) {
    const fs::path dir = scratch();
    {
        std::ofstream(dir / "bad.csv")
            << "time,pitch,yaw,insertion,roll,pedal\n0,0,0,1,0,0\n0.001,0,zero,1,0,0\n";
    }
    struct Case {
        std::vector<std::string> args;
        int code;
        std::string message;
    };
    const std::vector<Case> cases{
        {{"--mesh", (dir / "missing.msh").string()}, 2, "missing.msh:0: cannot open"},
        {{"--mesh", data_file("6_tetra_bad.msh"), "--allow-inverted"},
         1,
         "not manifold; the simulator needs a manifold, conformal mesh"},
        {{"--mesh", data_file("6_tetra_bad.msh")}, 1, "not manifold and 1 inverted tet;"},
        {{"--mesh", data_file("single_tetra.msh")}, 1, "1 inverted tet; the simulator needs"},
        {{"--mesh", data_file("Armadillo_Tetra_4406.vtu")},
         1,
         "not manifold; the simulator needs a manifold, conformal mesh"},
        {{"--shape", "cube", "--gesture", (dir / "bad.csv").string()},
         2,
         "bad.csv:3: yaw: 'zero' is not a number"},
        {{"--shape", "cube", "--gesture", "twirl"}, 2, "neither a built-in gesture"},
        {{"--shape", "cube", "--radius", "0"}, 2, "--radius must be a positive number"},
        {{"--shape", "cube", "--radius", "-0.5"}, 2, "--radius must be a positive number"},
        {{"--shape", "dodecahedron"}, 2, "unknown shape"},
        {{"--shape", "cube", "--save", (dir / "out.stl").string()}, 2, "use .vtk or .vtu"},
        {{"--shape", "cube", "--report", (dir / "no/such/dir/r.json").string()},
         2,
         "does not exist"},
        {{"--shape", "cube", "--solver", "fast"}, 2, "--solver must be full or paper"},
        {{"--shape", "cube", "--steps", "1000000000000"}, 2, "--steps is above the limit"},
        {{"--paper", "--shape", "cube"}, 2, "--paper runs the paper's own setup"},
        // Strict numbers: no sign turned into a huge count, no zero meaning "the default".
        {{"--shape", "cube", "--steps", "0"}, 2, "--steps: must be at least 1"},
        {{"--shape", "cube", "--steps", "-5"}, 2, "--steps: '-5' is not a whole number"},
        {{"--shape", "cube", "--tets", "-5"}, 2, "--tets: '-5' is not a whole number"},
        {{"--shape", "cube", "--seed", "-1"}, 2, "--seed: '-1' is not a whole number"},
        {{"--shape", "cube", "--operations", "-1"}, 2, "--operations: '-1'"},
        {{"--shape", "cube", "--frames", (dir / "f").string(), "--frame-every", "0"},
         2,
         "--frame-every: must be at least 1"},
    };
    for (const Case& c : cases) {
        std::string joined;
        for (const auto& a : c.args) joined += a + " ";
        SCOPED_TRACE(joined);
        const Outcome o = run_cli(c.args);
        EXPECT_EQ(o.code, c.code) << o.err;
        EXPECT_NE(o.err.find(c.message), std::string::npos) << o.err;
    }
    // CLI11's own checks: a flag without its value, --mesh with --shape.
    EXPECT_NE(run_cli({"--steps"}).code, 0);
    EXPECT_NE(run_cli({"--mesh", data_file("liver.msh"), "--shape", "cube"}).code, 0);
}

TEST(CliSim, AnOutputNamingAnInputIsRefusedUnlessInPlace) {
    const fs::path dir = scratch();
    const fs::path mesh = dir / "organ.vtu";
    fs::copy_file(data_file("liver.msh"), dir / "organ.msh");
    write_mesh(mesh.string(), read_mesh((dir / "organ.msh").string()).mesh);
    const std::string before = slurp(mesh);
    fs::create_symlink("organ.vtu", dir / "alias.vtu");
    for (const fs::path& save : {mesh, dir / "." / "organ.vtu", dir / "alias.vtu"}) {
        const Outcome o =
            run_cli({"--mesh", mesh.string(), "--steps", "100", "--save", save.string()});
        EXPECT_EQ(o.code, 2) << save;
        EXPECT_TRUE(contains(o.err, "--save")) << o.err;
        EXPECT_TRUE(contains(o.err, "--in-place")) << o.err;
        EXPECT_FALSE(contains(o.out, "seed")) << "ran before refusing:\n" << o.out;
    }
    EXPECT_EQ(slurp(mesh), before);
    // A recording over the gesture it replays is an input too.
    const Outcome rec =
        run_cli({"--mesh", mesh.string(), "--steps", "100", "--record", (dir / "g.csv").string()});
    ASSERT_EQ(rec.code, 0) << rec.err;
    const Outcome over = run_cli({"--mesh", mesh.string(), "--gesture", (dir / "g.csv").string(),
                                  "--record", (dir / "g.csv").string()});
    EXPECT_EQ(over.code, 2) << over.err;
    const Outcome ok =
        run_cli({"--mesh", mesh.string(), "--steps", "300", "--save", mesh.string(), "--in-place"});
    ASSERT_EQ(ok.code, 0) << ok.err;
    EXPECT_EQ(read_mesh(mesh.string()).mesh.tets.size(), 596u);
}

TEST(CliSim, UnwritableOutputsFailBeforeTheRun) {
    const fs::path dir = scratch();
    fs::create_directories(dir / "taken.vtu");
    fs::create_directories(dir / "taken.png");
    const std::vector<std::vector<std::string>> cases = {
        {"--save", (dir / "taken.vtu").string()},      {"--save", (dir / "no" / "x.vtu").string()},
        {"--png", (dir / "no" / "x.png").string()},    {"--png", (dir / "taken.png").string()},
        {"--record", (dir / "no" / "x.csv").string()}, {"--report", (dir / "taken.vtu").string()},
    };
    for (const auto& c : cases) {
        std::vector<std::string> args = {"--mesh", data_file("liver.msh"), "--steps", "30000"};
        args.insert(args.end(), c.begin(), c.end());
        const Outcome o = run_cli(args);
        EXPECT_EQ(o.code, 2) << c[0] << " " << c[1] << "\n" << o.err;
        EXPECT_TRUE(contains(o.err, c[0] + " ")) << o.err;
        EXPECT_FALSE(contains(o.out, "seed")) << "ran before checking " << c[0] << ":\n" << o.out;
    }
}

TEST(CliSim, OutputsReplaceTheFilesTheyNameNotWriteIntoThem) {
    // The report and the recording are written to a temporary file renamed over the target
    // (io/file.h write_file): a reader never sees half a file, and an old file is replaced, not
    // overwritten in place, so a hard link to it keeps the old contents.
    const fs::path dir = scratch();
    for (const char* name : {"r.json", "session.csv"}) {
        std::ofstream(dir / name) << "old\n";
        fs::create_hard_link(dir / name, dir / (std::string("kept-") + name));
    }
    const Outcome o = run_cli({"--mesh", data_file("liver.msh"), "--gesture", "sweep", "--steps",
                               "300", "--report", (dir / "r.json").string(), "--record",
                               (dir / "session.csv").string()});
    ASSERT_EQ(o.code, 0) << o.err;
    for (const char* name : {"r.json", "session.csv"}) {
        EXPECT_EQ(slurp(dir / (std::string("kept-") + name)), "old\n") << name;
        EXPECT_NE(slurp(dir / name), "old\n") << name;
        EXPECT_EQ(fs::hard_link_count(dir / name), 1u) << name;
    }
    std::ifstream rj(dir / "r.json");
    EXPECT_TRUE(nlohmann::json::parse(rj).at("operations").is_number());
    EXPECT_EQ(slurp(dir / "session.csv").rfind("time,pitch,yaw,insertion,roll,pedal", 0), 0u)
        << slurp(dir / "session.csv").substr(0, 200);
}

TEST(CliSim, WritesTheReportTheMeshTheFramesThePictureAndTheRecording) {
    const fs::path dir = scratch();
    const std::string steps = CAUTERY_E2E_LIGHT ? "600" : "2000";
    const Outcome o = run_cli({"--mesh", data_file("liver.msh"), "--gesture", "sweep", "--steps",
                               steps, "--validate", "--report", (dir / "r.json").string(), "--save",
                               (dir / "carved.vtu").string(), "--frames", (dir / "frames").string(),
                               "--frame-every", "200", "--png", (dir / "cut.png").string(),
                               "--record", (dir / "session.csv").string()});
    ASSERT_EQ(o.code, 0) << o.err;
    EXPECT_NE(o.out.find("seed 1"), std::string::npos) << "the seed must be printed";
    EXPECT_NE(o.out.find("Importance of the algorithm"), std::string::npos);
    EXPECT_NE(o.out.find("Global figures"), std::string::npos);

    std::ifstream rj(dir / "r.json");
    const nlohmann::json j = nlohmann::json::parse(rj);
    EXPECT_EQ(j["manifold_after_every_step"], true);
    ASSERT_TRUE(j["operations"].is_number());
    const double sum = j["importance"]["removable"].get<double>() +
                       j["importance"]["vertex_problems"].get<double>() +
                       j["importance"]["edge_problems"].get<double>() +
                       j["importance"]["other_problems"].get<double>();
    EXPECT_NEAR(sum, 1.0, 1e-9);

    const MeshData carved = read_mesh((dir / "carved.vtu").string()).mesh;
    ASSERT_EQ(carved.removed_at.size(), carved.tets.size());
    EXPECT_GT(std::count_if(carved.removed_at.begin(), carved.removed_at.end(),
                            [](int s) { return s >= 0; }),
              0);
    EXPECT_TRUE(check_manifold(carved).ok());

    std::size_t frames = 0;
    for (const auto& e : fs::directory_iterator(dir / "frames")) {
        if (e.path().extension() == ".pvd") continue;
        EXPECT_TRUE(check_manifold(read_mesh(e.path().string()).mesh).ok()) << e.path();
        ++frames;
    }
    EXPECT_EQ(frames, std::stoul(steps) / 200);
    // The collection names every frame, in order, with its step as the time.
    const std::string pvd = slurp(dir / "frames" / "frames.pvd");
    EXPECT_TRUE(contains(pvd, "type=\"Collection\"")) << pvd;
    std::size_t listed = 0;
    for (std::size_t at = pvd.find("<DataSet"); at != std::string::npos;
         at = pvd.find("<DataSet", at + 1)) {
        const std::string line = pvd.substr(at, pvd.find('>', at) - at);
        char file[32];
        std::snprintf(file, sizeof file, "frame_%06zu.vtu", listed);
        EXPECT_TRUE(contains(line, "timestep=\"" + std::to_string(200 * (listed + 1)) + "\""))
            << line;
        EXPECT_TRUE(contains(line, std::string("file=\"") + file + "\"")) << line;
        EXPECT_TRUE(fs::exists(dir / "frames" / file)) << file;
        ++listed;
    }
    EXPECT_EQ(listed, frames) << pvd;

    std::ifstream png(dir / "cut.png", std::ios::binary);
    char magic[8] = {};
    png.read(magic, 8);
    EXPECT_EQ(std::string(magic + 1, 3), "PNG");

    // The recording replays to the same carved mesh.
    const Outcome again =
        run_cli({"--mesh", data_file("liver.msh"), "--gesture", (dir / "session.csv").string(),
                 "--save", (dir / "again.vtu").string()});
    ASSERT_EQ(again.code, 0) << again.err;
    EXPECT_EQ(read_mesh((dir / "again.vtu").string()).mesh, carved);
}

TEST(CliSim, NoArgumentsRunsTheLiverScenarioAndPrintsTheTables) {
    const Outcome o = CAUTERY_E2E_LIGHT ? run_cli({"--steps", "3000"}) : run_cli({});
    ASSERT_EQ(o.code, 0) << o.err;
    for (const char* table : {"Importance of the algorithm", "Algorithm on the vertices",
                              "Algorithm on the edges", "Global figures"})
        EXPECT_NE(o.out.find(table), std::string::npos) << table;
    EXPECT_NE(o.out.find("liver"), std::string::npos);
}

}  // namespace
}  // namespace cautery
