// End-to-end tests of the `cautery` command: run the built binary as a user would, check exit
// codes and key output lines, and judge the files it writes with the io readers and the
// independent validators (core/manifold_validator.h, geom/conformal_geometry.h).
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/tests/cli_run.h"
#include "core/manifold_validator.h"
#include "core/mesh_data.h"
#include "geom/conformal_geometry.h"
#include "io/mesh_io.h"
#include "testkit/grid_mesh.h"

namespace cautery {
namespace {

using namespace cli_test;

//! "  vertex V: ", how check starts the line of a bad vertex.
std::string vertex_line(std::uint32_t v) {
    std::string s = "  vertex ";
    s += std::to_string(v);
    s += ": ";
    return s;
}

//! The tets whose signed volume (floating point, computed here) is negative, in id order.
std::vector<std::uint32_t> negative_tets(const MeshData& d) {
    std::vector<std::uint32_t> out;
    for (std::size_t t = 0; t < d.tets.size(); ++t) {
        const auto& k = d.tets[t];
        if (signed_volume(d.points[k[0]], d.points[k[1]], d.points[k[2]], d.points[k[3]]) < 0)
            out.push_back(static_cast<std::uint32_t>(t));
    }
    return out;
}

//! `d` with its negative tets listed the other way round (two corners swapped): ids unchanged.
//! The test grids alternate orientations, and remove admits no inverted tet by default.
MeshData oriented(MeshData d) {
    for (const auto t : negative_tets(d)) std::swap(d.tets[t][1], d.tets[t][2]);
    return d;
}

//! `pairs` pairs of tets, each pair touching at one vertex only (both tets positively oriented),
//! written as scratch()/pinched.vtk: a mesh with `pairs` bad vertices, one problem line each.
fs::path write_pinched_pairs(int pairs) {
    MeshData d;
    for (int k = 0; k < pairs; ++k) {
        const double x = 10.0 * k;
        const auto base = static_cast<std::uint32_t>(d.points.size());
        d.points.insert(d.points.end(), {{x, 0, 0},
                                         {x + 1, 0, 0},
                                         {x, 1, 0},
                                         {x, 0, 1},
                                         {x - 1, 0, 0},
                                         {x, -1, 0},
                                         {x, 0, -1}});
        d.tets.push_back({base, base + 1, base + 2, base + 3});
        d.tets.push_back({base, base + 4, base + 6, base + 5});
    }
    const fs::path file = scratch() / "pinched.vtk";
    write_mesh(file.string(), d);
    return file;
}

std::vector<std::string> lines_starting(const std::string& text, const std::string& prefix) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        if (line.rfind(prefix, 0) == 0) out.push_back(line);
    return out;
}

//! The test's own oracle for "a vertex whose link is disconnected": the tets around v, joined
//! when they share a face through v, fall into more than one piece.
std::set<std::uint32_t> vertices_with_split_star(const MeshData& d) {
    std::map<std::uint32_t, std::vector<std::size_t>> star;
    for (std::size_t t = 0; t < d.tets.size(); ++t)
        for (auto v : d.tets[t]) star[v].push_back(t);
    std::set<std::uint32_t> out;
    for (const auto& [v, tets] : star) {
        std::vector<int> piece(tets.size(), -1);
        int pieces = 0;
        for (std::size_t s = 0; s < tets.size(); ++s) {
            if (piece[s] >= 0) continue;
            std::vector<std::size_t> todo{s};
            piece[s] = pieces;
            while (!todo.empty()) {
                const std::size_t i = todo.back();
                todo.pop_back();
                for (std::size_t j = 0; j < tets.size(); ++j) {
                    if (piece[j] >= 0) continue;
                    int common = 0;
                    for (auto a : d.tets[tets[i]])
                        for (auto b : d.tets[tets[j]]) common += a == b ? 1 : 0;
                    if (common >= 3) {  // both hold v, so the shared face goes through v
                        piece[j] = pieces;
                        todo.push_back(j);
                    }
                }
            }
            ++pieces;
        }
        if (pieces > 1) out.insert(v);
    }
    return out;
}

void expect_valid_mesh_file(const std::string& path) {
    const ReadResult r = read_mesh(path);
    const ManifoldReport m = check_manifold(r.mesh);
    EXPECT_TRUE(m.ok()) << path << ":\n" << m.summary();
    EXPECT_TRUE(is_conformal(r.mesh)) << path << ":\n" << conformal_summary(r.mesh);
}

// ---------------------------------------------------------------------------------------------
// check

struct Reference {
    const char* file;
    bool manifold;
    std::size_t vertices, tets;  // from data/meshes/README.md
};

// Verdicts and sizes as documented in data/meshes/README.md, not as computed here.
const Reference kReferences[] = {
    {"liver.msh", true, 181, 596},
    {"cylinder.msh", true, 510, 2430},
    {"cube_low_res.msh", true, 26, 44},
    {"msh4_cube.msh", true, 14, 24},
    {"single_tetra.msh", true, 4, 1},
    {"6_tetra_bad.msh", false, 17, 6},
    {"Armadillo_Tetra_4406.vtu", false, 1446, 4406},
};

// Names the parameter in test output (gtest would print its bytes).
void PrintTo(const Reference& ref, std::ostream* os) { *os << ref.file; }

class CliReferenceMesh : public ::testing::TestWithParam<Reference> {};

TEST_P(CliReferenceMesh, CheckGivesTheDocumentedVerdict) {
    const Reference& ref = GetParam();
    // Orientation is not in the README: counted here from signed volumes (SOFA's single_tetra
    // and one tet of 6_tetra_bad are listed negatively).
    const std::size_t inverted = negative_tets(read_mesh(kMeshes + ref.file).mesh).size();
    const bool valid = ref.manifold && inverted == 0;
    const Outcome r = cautery({"check", kMeshes + ref.file});
    EXPECT_EQ(r.code, valid ? 0 : 1) << r.out << r.err;
    EXPECT_TRUE(contains(r.out, valid          ? "verdict: valid"
                                : ref.manifold ? "verdict: "
                                               : "verdict: not manifold"))
        << r.out;
    EXPECT_EQ(contains(r.out, "inverted tet"), inverted > 0) << r.out;
    EXPECT_TRUE(contains(r.out, std::to_string(ref.vertices) + " vertices")) << r.out;
    // Accepting them leaves the rest of the verdict.
    const Outcome allowed = cautery({"check", "--allow-inverted", kMeshes + ref.file});
    EXPECT_EQ(allowed.code, ref.manifold ? 0 : 1) << allowed.out << allowed.err;
}

TEST_P(CliReferenceMesh, CheckJsonHasTheFields) {
    const Reference& ref = GetParam();
    const std::vector<std::uint32_t> inverted = negative_tets(read_mesh(kMeshes + ref.file).mesh);
    const bool valid = ref.manifold && inverted.empty();
    const Outcome r = cautery({"check", "--json", kMeshes + ref.file});
    EXPECT_EQ(r.code, valid ? 0 : 1) << r.err;
    const json j = parse_json(r.out);
    EXPECT_EQ(j.at("valid").get<bool>(), valid);
    EXPECT_EQ(j.at("inverted").at("count").get<std::size_t>(), inverted.size());
    EXPECT_EQ(j.at("inverted").at("tets").get<std::vector<std::uint32_t>>(), inverted);
    EXPECT_EQ(j.at("manifold").at("ok").get<bool>(), ref.manifold);
    EXPECT_TRUE(j.at("conformal").at("ok").get<bool>());  // all the references are conformal
    EXPECT_TRUE(j.at("conformal").at("problems").is_array());
    EXPECT_EQ(j.at("vertices").get<std::size_t>(), ref.vertices);
    EXPECT_EQ(j.at("tets").get<std::size_t>(), ref.tets);
    EXPECT_EQ(j.at("file").get<std::string>(), kMeshes + ref.file);
    EXPECT_TRUE(j.at("format").is_string());
    EXPECT_EQ(j.at("manifold").at("bad_vertices").empty(), ref.manifold);
    EXPECT_EQ(j.at("manifold").at("vertices").empty(), ref.manifold);
    // The embedding proof is tried only when everything else passed; the pair search, forced,
    // must agree with it.
    const json& ix = j.at("conformal").at("intersections");
    EXPECT_EQ(ix.at("proved_absent").get<bool>() || ix.at("pairs_searched").get<bool>(), true);
    if (valid) {
        EXPECT_TRUE(ix.at("proved_absent").get<bool>()) << ix.dump();
    }
    const Outcome forced = cautery({"check", "--json", "--pair-search", kMeshes + ref.file});
    const json f = parse_json(forced.out);
    EXPECT_EQ(forced.code, r.code);
    EXPECT_EQ(f.at("valid").get<bool>(), valid);
    EXPECT_TRUE(f.at("conformal").at("intersections").at("pairs_searched").get<bool>());
    EXPECT_EQ(f.at("conformal").at("intersecting_pairs").get<std::size_t>(), 0u);
}

INSTANTIATE_TEST_SUITE_P(DataMeshes, CliReferenceMesh, ::testing::ValuesIn(kReferences),
                         [](const auto& info) {
                             std::string n = info.param.file;
                             for (char& c : n)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return n;
                         });

TEST(CliCheck, EveryShippedMeshHasAnExpectedVerdict) {
    // A mesh added to data/meshes/ without a verdict above would go untested.
    std::set<std::string> known;
    for (const auto& ref : kReferences) known.insert(ref.file);
    for (const auto& entry : fs::directory_iterator(kMeshes)) {
        const std::string name = entry.path().filename().string();
        if (name == "README.md") continue;
        EXPECT_TRUE(known.count(name)) << name << " has no expected verdict in cli_test.cc";
    }
}

TEST(CliCheck, SixTetraBadNamesTheVerticesWhereTetsTouch) {
    // By hand from the file: the six tets share only single vertices, nodes 5, 6, 9, 11 and 15
    // (ids are 1..17 in order), i.e. 0-based vertices 4, 5, 8, 10, 14. No edge is shared.
    const std::set<std::uint32_t> expected{4, 5, 8, 10, 14};
    const Outcome text = cautery({"check", kMeshes + "6_tetra_bad.msh"});
    EXPECT_EQ(text.code, 1);
    const auto vertex_lines = lines_starting(text.out, "  vertex ");
    EXPECT_EQ(vertex_lines.size(), expected.size()) << text.out;
    for (auto v : expected) EXPECT_TRUE(contains(text.out, vertex_line(v))) << text.out;

    const json j = parse_json(cautery({"check", "--json", kMeshes + "6_tetra_bad.msh"}).out);
    EXPECT_EQ(j.at("manifold").at("bad_vertices").get<std::set<std::uint32_t>>(), expected);
    EXPECT_TRUE(j.at("manifold").at("bad_edges").empty());
    // Tet 5 is listed negatively: nodes 16, 5, 17, 15 = (6,6,0), (3,3,0), (6,3,3), (6,3,0),
    // det[b-a, c-a, d-a] = (-9, 9, 9) . (0, -3, 0) = -27 by hand; the other five are positive.
    EXPECT_EQ(negative_tets(read_mesh(kMeshes + "6_tetra_bad.msh").mesh),
              std::vector<std::uint32_t>{5});
    EXPECT_EQ(j.at("verdict").get<std::string>(), "not manifold and 1 inverted tet");
    EXPECT_EQ(j.at("inverted").at("tets").get<std::vector<std::uint32_t>>(),
              std::vector<std::uint32_t>{5});
}

TEST(CliCheck, ArmadilloNamesTheVertexWithADisconnectedLink) {
    const std::string path = kMeshes + "Armadillo_Tetra_4406.vtu";
    const std::set<std::uint32_t> expected = vertices_with_split_star(read_mesh(path).mesh);
    ASSERT_EQ(expected.size(), 1u);  // README: one vertex whose link is disconnected
    const Outcome r = cautery({"check", "--json", path});
    EXPECT_EQ(r.code, 1);
    const json j = parse_json(r.out);
    EXPECT_EQ(j.at("manifold").at("bad_vertices").get<std::set<std::uint32_t>>(), expected);
    const Outcome text = cautery({"check", path});
    EXPECT_TRUE(contains(text.out, vertex_line(*expected.begin()))) << text.out;
}

TEST(CliCheck, TextIsCappedButJsonListsEveryProblem) {
    // 25 pairs of tets, each pair touching at one vertex only: 25 bad vertices.
    const fs::path file = write_pinched_pairs(25);

    const Outcome text = cautery({"check", file.string()});
    EXPECT_EQ(text.code, 1);
    EXPECT_EQ(lines_starting(text.out, "  vertex ").size(), 20u) << text.out;
    EXPECT_TRUE(contains(text.out, "... and 5 more")) << text.out;

    const Outcome capped = cautery({"check", "--max-lines", "3", file.string()});
    EXPECT_EQ(lines_starting(capped.out, "  vertex ").size(), 3u) << capped.out;

    const json j = parse_json(cautery({"check", "--json", file.string()}).out);
    std::set<std::uint32_t> expected;
    for (std::uint32_t k = 0; k < 25; ++k) expected.insert(7 * k);
    EXPECT_EQ(j.at("manifold").at("bad_vertices").get<std::set<std::uint32_t>>(), expected);
}

TEST(CliCheck, FlatTetIsNotConformal) {
    MeshData d;
    d.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};  // four coplanar points
    d.tets = {{0, 1, 2, 3}};
    const fs::path file = scratch() / "flat.vtu";
    write_mesh(file.string(), d);
    const Outcome r = cautery({"check", file.string()});
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_TRUE(contains(r.out, "conformal: NO")) << r.out;
    EXPECT_TRUE(contains(r.out, "tet 0: ")) << r.out;
    const json j = parse_json(cautery({"check", "--json", file.string()}).out);
    EXPECT_FALSE(j.at("conformal").at("ok").get<bool>());
    ASSERT_FALSE(j.at("conformal").at("problems").empty());
    EXPECT_EQ(j.at("conformal").at("problems")[0].at("tets"), json::array({0}));
}

//! A Gmsh 2.2 ASCII file of `nodes` ("id x y z" lines) and `elements` (element lines).
std::string gmsh22(const std::vector<std::string>& nodes,
                   const std::vector<std::string>& elements) {
    std::string s =
        "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" + std::to_string(nodes.size()) + "\n";
    for (const auto& n : nodes) s += n + "\n";
    s += "$EndNodes\n$Elements\n" + std::to_string(elements.size()) + "\n";
    for (const auto& e : elements) s += e + "\n";
    return s + "$EndElements\n";
}

TEST(CliCheck, NoTetIsInvalid) {
    // Three nodes and one triangle (element type 2): a file with no tet is not a tet mesh.
    const fs::path file = scratch() / "triangle.msh";
    std::ofstream(file) << gmsh22({"1 0 0 0", "2 1 0 0", "3 0 1 0"}, {"1 2 2 0 1 1 2 3"});
    const Outcome r = cautery({"check", file.string()});
    EXPECT_EQ(r.code, 1) << r.out << r.err;
    EXPECT_TRUE(contains(r.out, "0 tets (1 other element skipped)")) << r.out;
    EXPECT_TRUE(contains(r.out, "verdict: no tetrahedra")) << r.out;
    const json j = parse_json(cautery({"check", "--json", file.string()}).out);
    EXPECT_EQ(j.at("valid"), false);
    EXPECT_EQ(j.at("alive_tets"), 0);
    EXPECT_EQ(j.at("skipped_elements"), 1);
}

TEST(CliCheck, HigherOrderTetsAreReadByTheirCornersAndSaidSo) {
    // One 10-node tet (Gmsh type 11): corners 1-4, positively oriented, then the six mid-edge
    // nodes. Read as the straight tet of its corners; the output says so.
    const fs::path file = scratch() / "tet10.msh";
    std::ofstream(file) << gmsh22(
        {"1 0 0 0", "2 1 0 0", "3 0 1 0", "4 0 0 1", "5 0.5 0 0", "6 0.5 0.5 0", "7 0 0.5 0",
         "8 0 0 0.5", "9 0 0.5 0.5", "10 0.5 0 0.5"},
        {"1 11 2 0 1 1 2 3 4 5 6 7 8 9 10"});
    const Outcome r = cautery({"check", file.string()});
    EXPECT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_TRUE(contains(r.out, "1 higher-order tet read by their 4 corners")) << r.out;
    const json j = parse_json(cautery({"check", "--json", file.string()}).out);
    EXPECT_EQ(j.at("higher_order_tets"), 1);
    EXPECT_EQ(j.at("tets"), 1);
    EXPECT_EQ(j.at("valid"), true);
}

TEST(CliCheck, MissingFileIsUnreadable) {
    const std::string path = (scratch() / "missing.msh").string();
    const Outcome r = cautery({"check", path});
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(contains(r.err, path + ":0: ")) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(CliCheck, GarbageIsUnreadableWithFileAndLine) {
    const fs::path file = scratch() / "garbage.msh";
    std::ofstream(file)
        << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0 0\n2 zero 0 0\n3 0 1 0\n"
           "$EndNodes\n$Elements\n0\n$EndElements\n";
    const Outcome r = cautery({"check", file.string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(contains(r.err, file.string() + ":7: ")) << r.err;  // the bad node is on line 7

    const Outcome j = cautery({"check", "--json", file.string()});
    EXPECT_EQ(j.code, 2);
    const json doc = parse_json(j.out);
    EXPECT_FALSE(doc.at("valid").get<bool>());
    EXPECT_EQ(doc.at("error").at("line").get<int>(), 7);
    EXPECT_FALSE(doc.at("error").at("problem").get<std::string>().empty());
}

TEST(CliCheck, RandomBytesAreUnreadableNotACrash) {
    const fs::path dir = scratch();
    std::uint64_t x = 0x9e3779b97f4a7c15ull;  // fixed seed: the same bytes every run
    for (const char* ext : {".msh", ".vtk", ".vtu", ".mesh", ".node"}) {
        std::string bytes;
        for (int i = 0; i < 4096; ++i) {
            x ^= x << 13, x ^= x >> 7, x ^= x << 17;
            bytes += static_cast<char>(x & 0xff);
        }
        const fs::path file = dir / (std::string("noise") + ext);
        std::ofstream(file, std::ios::binary) << bytes;
        const Outcome r = cautery({"check", file.string()});
        EXPECT_EQ(r.code, 2) << ext << "\n" << r.out << r.err;
        // .node names its .ele partner when that is what is missing: the stem is what counts.
        EXPECT_EQ(r.err.rfind((dir / "noise").string(), 0), 0u) << r.err;
    }
}

TEST(CliCheck, UnknownExtensionIsUnreadable) {
    const fs::path file = scratch() / "mesh.txt";
    std::ofstream(file) << "hello\n";
    const Outcome r = cautery({"check", file.string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(contains(r.err, file.string())) << r.err;
}

// ---------------------------------------------------------------------------------------------
// gen

class CliGenShape : public ::testing::TestWithParam<const char*> {};

TEST_P(CliGenShape, RoundTripIsValid) {
    const fs::path file = scratch() / (std::string(GetParam()) + ".vtu");
    const Outcome g =
        cautery({"gen", GetParam(), "--tets", "400", "--seed", "7", "-o", file.string()});
    ASSERT_EQ(g.code, 0) << g.out << g.err;
    EXPECT_TRUE(contains(g.out, "seed 7")) << g.out;
    ASSERT_TRUE(fs::exists(file));
    expect_valid_mesh_file(file.string());
    const Outcome c = cautery({"check", file.string()});
    EXPECT_EQ(c.code, 0) << c.out;
    // One piece of boundary, sound: the proof holds and no pair is searched.
    EXPECT_TRUE(contains(c.out, "proved from the boundary surface")) << c.out;
    EXPECT_FALSE(contains(c.out, "touching boxes")) << c.out;
    const Outcome forced = cautery({"check", "--pair-search", file.string()});
    EXPECT_EQ(forced.code, 0) << forced.out;
    EXPECT_TRUE(contains(forced.out, "0 intersecting of")) << forced.out;
    // The printed tet count is the file's.
    const ReadResult read = read_mesh(file.string());
    EXPECT_TRUE(contains(g.out, std::to_string(read.mesh.tets.size()) + " tets")) << g.out;
}

INSTANTIATE_TEST_SUITE_P(Shapes, CliGenShape,
                         ::testing::Values("cube", "sphere", "cylinder", "sheet", "torus", "liver",
                                           "points"),
                         [](const auto& info) { return std::string(info.param); });

TEST(CliGen, SameSeedSameFile) {
    const fs::path dir = scratch();
    for (const char* name : {"a.msh", "b.msh"})
        ASSERT_EQ(
            cautery({"gen", "torus", "--tets", "600", "--seed", "42", "-o", (dir / name).string()})
                .code,
            0);
    EXPECT_EQ(slurp(dir / "a.msh"), slurp(dir / "b.msh"));
}

TEST(CliGen, EveryWritableFormatReadsBackValid) {
    const fs::path dir = scratch();
    for (const char* name : {"c.vtk", "c.vtu", "c.msh", "c.mesh", "c.node"}) {
        const fs::path file = dir / name;
        const Outcome g = cautery({"gen", "cube", "--tets", "300", "-o", file.string()});
        ASSERT_EQ(g.code, 0) << name << g.err;
        expect_valid_mesh_file(file.string());
    }
    EXPECT_TRUE(fs::exists(dir / "c.ele"));
}

TEST(CliGen, BadArgumentsExitTwo) {
    const fs::path dir = scratch();
    EXPECT_EQ(cautery({"gen", "dodecahedron", "-o", (dir / "x.vtu").string()}).code, 2);
    const Outcome ext = cautery({"gen", "cube", "-o", (dir / "x.stl").string()});
    EXPECT_EQ(ext.code, 2);
    EXPECT_TRUE(contains(ext.err, "x.stl")) << ext.err;
    EXPECT_EQ(cautery({"gen", "cube"}).code, 2);  // no -o
    EXPECT_EQ(cautery({"gen", "cube", "--tets", "many", "-o", (dir / "x.vtu").string()}).code, 2);
    EXPECT_EQ(
        cautery({"gen", "cube", "--tets", "100000000000", "-o", (dir / "x.vtu").string()}).code, 2);
    const Outcome nodir =
        cautery({"gen", "cube", "-o", (dir / "no" / "such" / "dir.vtu").string()});
    EXPECT_EQ(nodir.code, 2);
    EXPECT_FALSE(contains(nodir.out, "generating")) << "the output is checked before TetGen runs";
    EXPECT_FALSE(fs::exists(dir / "x.vtu"));
}

// ---------------------------------------------------------------------------------------------
// remove

TEST(CliRemove, PlansAreAppliedAndTheOutputIsValid) {
    const fs::path out = scratch() / "carved.vtu";
    const std::vector<std::string> targets{"0", "5", "10", "100", "300", "595"};
    std::vector<std::string> args{"remove", kMeshes + "liver.msh", "--json", "-o", out.string()};
    for (const auto& t : targets) args.insert(args.end(), {"--tet", t});
    const Outcome r = cautery(args);
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    const json j = parse_json(r.out);
    ASSERT_EQ(j.at("plans").size(), targets.size());

    const ReadResult carved = read_mesh(out.string());
    ASSERT_EQ(carved.mesh.tets.size(), 596u);  // .vtu keeps every tet, with removed_at
    ASSERT_EQ(carved.mesh.removed_at.size(), 596u);
    std::map<std::uint32_t, std::int32_t> expected_step;  // tet -> the step that removed it
    for (std::size_t i = 0; i < targets.size(); ++i) {
        const json& p = j.at("plans")[i];
        const auto target = static_cast<std::uint32_t>(std::stoul(targets[i]));
        EXPECT_EQ(p.at("target").get<std::uint32_t>(), target);
        EXPECT_EQ(p.at("step").get<std::int32_t>(), static_cast<std::int32_t>(i));
        const std::string status = p.at("status").get<std::string>();
        if (status == "already_removed") {
            EXPECT_TRUE(expected_step.count(target))
                << "target " << target << " was not removed before";
            continue;
        }
        ASSERT_EQ(status, "removed") << p.dump();
        const auto tets = p.at("tets").get<std::vector<std::uint32_t>>();
        EXPECT_TRUE(std::count(tets.begin(), tets.end(), target)) << p.dump();
        EXPECT_TRUE(p.at("classification").contains("kind"));
        EXPECT_TRUE(p.at("classification").contains("surface_faces"));
        EXPECT_NE(p.at("strategy").get<std::string>(), "unresolved");
        for (auto t : tets) {
            EXPECT_FALSE(expected_step.count(t)) << "tet " << t << " planned twice";
            expected_step[t] = static_cast<std::int32_t>(i);
        }
    }
    for (std::uint32_t t = 0; t < 596; ++t) {
        const auto it = expected_step.find(t);
        EXPECT_EQ(carved.mesh.removed_at[t], it == expected_step.end() ? -1 : it->second)
            << "tet " << t;
    }
    EXPECT_EQ(j.at("alive_tets").get<std::size_t>(), 596 - expected_step.size());
    expect_valid_mesh_file(out.string());
    EXPECT_EQ(cautery({"check", out.string()}).code, 0);
}

TEST(CliRemove, TextShowsEachPlan) {
    const Outcome r = cautery({"remove", kMeshes + "liver.msh", "--tet", "3,3", "--tet", "100"});
    ASSERT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_EQ(lines_starting(r.out, "target 3 (step 0): removed ").size(), 1u) << r.out;
    EXPECT_EQ(lines_starting(r.out, "target 3 (step 1): already removed at step 0").size(), 1u)
        << r.out;
    EXPECT_EQ(lines_starting(r.out, "target 100 (step 2): ").size(), 1u) << r.out;
    EXPECT_EQ(lines_starting(r.out, "  classification: ").size(), 2u) << r.out;
    EXPECT_EQ(lines_starting(r.out, "  strategy: ").size(), 2u) << r.out;
}

TEST(CliRemove, AliveOnlyFormatsGetTheAliveTets) {
    const fs::path out = scratch() / "carved.msh";
    const Outcome r =
        cautery({"remove", kMeshes + "liver.msh", "--tet", "0,7,42", "--json", "-o", out.string()});
    ASSERT_EQ(r.code, 0) << r.err;
    const json j = parse_json(r.out);
    const ReadResult carved = read_mesh(out.string());
    EXPECT_EQ(carved.mesh.tets.size(), j.at("alive_tets").get<std::size_t>());
    EXPECT_LT(carved.mesh.tets.size(), 596u);
    expect_valid_mesh_file(out.string());
}

// .msh, .mesh and .node keep every vertex (so vertex ids stay those of the input) and the
// region labels of the tets they keep.
TEST(CliRemove, AliveOnlyFormatsKeepVertexIdsAndLabels) {
    const std::string input = std::string(CAUTERY_DATA_DIR) + "/io-tests/external/gmsh_two_22.msh";
    const MeshData in = read_mesh(input).mesh;
    ASSERT_FALSE(in.labels.empty());
    std::map<std::array<std::uint32_t, 4>, std::int32_t> label_of;
    for (std::size_t t = 0; t < in.tets.size(); ++t) label_of[in.tets[t]] = in.labels[t];
    for (const char* ext : {".msh", ".mesh", ".node"}) {
        SCOPED_TRACE(ext);
        const fs::path out = scratch() / (std::string("carved") + ext);
        const Outcome r = cautery({"remove", input, "--tet", "5", "-o", out.string()});
        ASSERT_EQ(r.code, 0) << r.err;
        const MeshData carved = read_mesh(out.string()).mesh;
        EXPECT_EQ(carved.points, in.points);
        EXPECT_LT(carved.tets.size(), in.tets.size());
        ASSERT_EQ(carved.labels.size(), carved.tets.size());
        for (std::size_t t = 0; t < carved.tets.size(); ++t) {
            const auto it = label_of.find(carved.tets[t]);
            ASSERT_NE(it, label_of.end()) << "tet " << t << " is not a tet of the input";
            EXPECT_EQ(carved.labels[t], it->second) << t;
        }
    }
}

TEST(CliRemove, EverySolverAndCriterionKeepsTheMeshValid) {
    const fs::path dir = scratch();
    for (const char* solver : {"paper", "full"})
        for (const char* criterion : {"cardinality", "volume"}) {
            const fs::path out = dir / (std::string(solver) + "-" + criterion + ".vtk");
            const Outcome r = cautery({"remove", kMeshes + "cylinder.msh", "--tet",
                                       "1,50,200,1000,2000", "--solver", solver, "--criterion",
                                       criterion, "--json", "-o", out.string()});
            ASSERT_TRUE(r.code == 0 || r.code == 3) << solver << " " << criterion << "\n" << r.err;
            const json j = parse_json(r.out);
            EXPECT_EQ(j.at("solver").at("mode").get<std::string>(), solver);
            EXPECT_EQ(j.at("unresolved").get<int>() > 0, r.code == 3);
            expect_valid_mesh_file(out.string());
        }
}

TEST(CliRemove, UnresolvedTargetExitsThreeAndKeepsTheRest) {
    // The carved grid of core's figure-3 test: tet 70 has no local solution (core proves it by
    // brute force). Tets removed there carry removed_at 0, so this run's steps start at 1.
    const MeshData d = oriented(testkit::figure3_grid());
    ASSERT_TRUE(check_manifold(d).ok());
    const fs::path dir = scratch();
    const fs::path in = dir / "figure3.vtu";
    const fs::path out = dir / "out.vtu";
    write_mesh(in.string(), d);

    const Outcome r = cautery({"remove", in.string(), "--tet", "70", "--tet", "0", "--tet", "71",
                               "--json", "-o", out.string()});
    EXPECT_EQ(r.code, 3) << r.out << r.err;
    const json j = parse_json(r.out);
    ASSERT_EQ(j.at("plans").size(), 3u);
    EXPECT_EQ(j.at("plans")[0].at("status"), "unresolved");
    EXPECT_EQ(j.at("plans")[0].at("step"), 1);
    EXPECT_TRUE(j.at("plans")[0].at("tets").empty());
    EXPECT_EQ(j.at("plans")[1].at("status"), "already_removed");
    EXPECT_EQ(j.at("plans")[1].at("removed_in_input"), true);
    EXPECT_EQ(j.at("unresolved"), 1);

    const ReadResult carved = read_mesh(out.string());  // written despite the unresolved target
    ASSERT_EQ(carved.mesh.removed_at.size(), d.tets.size());
    EXPECT_EQ(carved.mesh.removed_at[70], -1);
    EXPECT_EQ(carved.mesh.removed_at[0], 0);
    const bool third_removed = j.at("plans")[2].at("status") == "removed";
    EXPECT_EQ(carved.mesh.removed_at[71], third_removed ? 3 : -1);
    expect_valid_mesh_file(out.string());

    const Outcome text = cautery({"remove", in.string(), "--tet", "70"});
    EXPECT_EQ(text.code, 3);
    EXPECT_TRUE(contains(text.out, "target 70 (step 1): UNRESOLVED")) << text.out;
}

TEST(CliRemove, RefusesANonManifoldMesh) {
    const fs::path out = scratch() / "out.vtu";
    const Outcome r =
        cautery({"remove", kMeshes + "6_tetra_bad.msh", "--tet", "0", "-o", out.string()});
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(contains(r.err, "not manifold")) << r.err;
    EXPECT_TRUE(contains(r.err, "vertex 10: ")) << r.err;
    EXPECT_FALSE(fs::exists(out));

    const Outcome arm =
        cautery({"remove", kMeshes + "Armadillo_Tetra_4406.vtu", "--tet", "0", "--json"});
    EXPECT_EQ(arm.code, 1);
    const json j = parse_json(arm.out);
    EXPECT_EQ(j.at("refused"), true);
    EXPECT_FALSE(j.at("manifold").at("bad_vertices").empty());
}

TEST(CliRemove, OutOfRangeIdExitsTwoAndWritesNothing) {
    const fs::path out = scratch() / "out.vtu";
    for (const char* id : {"596", "4000000000"}) {  // -1: NumbersAreParsedStrictly
        const Outcome r = cautery(
            {"remove", kMeshes + "liver.msh", "--tet", "1", "--tet", id, "-o", out.string()});
        EXPECT_EQ(r.code, 2) << id << "\n" << r.out << r.err;
        EXPECT_TRUE(contains(r.err, "out of range")) << r.err;
        EXPECT_FALSE(fs::exists(out)) << id;
        EXPECT_FALSE(contains(r.out, "target 1 ")) << "solved before checking every id:\n" << r.out;
    }
}

TEST(CliRemove, BadInputsExitTwo) {
    const fs::path dir = scratch();
    EXPECT_EQ(cautery({"remove", (dir / "missing.vtu").string(), "--tet", "0"}).code, 2);
    const fs::path garbage = dir / "garbage.vtk";
    std::ofstream(garbage) << "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\n";
    const Outcome g = cautery({"remove", garbage.string(), "--tet", "0"});
    EXPECT_EQ(g.code, 2);
    EXPECT_TRUE(contains(g.err, garbage.string() + ":")) << g.err;
    EXPECT_EQ(cautery({"remove", kMeshes + "liver.msh"}).code, 2);                // no --tet
    EXPECT_EQ(cautery({"remove", kMeshes + "liver.msh", "--tet", "x"}).code, 2);  // not a number
    EXPECT_EQ(cautery({"remove", kMeshes + "liver.msh", "--tet", "1", "--solver", "magic"}).code,
              2);
    EXPECT_EQ(
        cautery({"remove", kMeshes + "liver.msh", "--tet", "1", "-o", (dir / "o.stl").string()})
            .code,
        2);
    EXPECT_FALSE(fs::exists(dir / "o.stl"));
}

TEST(CliRemove, StepsContinueAfterTheFileOnesAndNeverOverflow) {
    const fs::path dir = scratch();
    MeshData d = oriented(testkit::grid_mesh(3, 3, 3));  // 162 tets
    d.removed_at.assign(d.tets.size(), -1);
    d.removed_at[161] = 41;  // a corner tet removed at step 41 by an earlier run
    const fs::path in = dir / "earlier.vtu";
    write_mesh(in.string(), d);
    const Outcome next = cautery({"remove", in.string(), "--tet", "0", "--json"});
    ASSERT_EQ(next.code, 0) << next.err;
    EXPECT_EQ(parse_json(next.out).at("plans")[0].at("step"), 42);

    // The largest stamp removed_at can hold: the next step has no room (it used to crash, and
    // with --json to number the new steps below the old ones).
    for (const char* name : {"full.vtu", "full.vtk"}) {
        d.removed_at[161] = 2147483647;
        const fs::path file = dir / name;
        write_mesh(file.string(), d);
        const std::string before = slurp(file);
        const fs::path out = dir / (std::string("out-") + name);
        const Outcome text = cautery({"remove", file.string(), "--tet", "0", "-o", out.string()});
        EXPECT_EQ(text.code, 2) << name << text.out << text.err;
        EXPECT_TRUE(contains(text.err, "removed_at 2147483647")) << text.err;
        EXPECT_TRUE(contains(text.err, "tet 161")) << text.err;
        EXPECT_FALSE(fs::exists(out));
        const Outcome j = cautery({"remove", file.string(), "--tet", "0", "--json"});
        EXPECT_EQ(j.code, 2);
        const json doc = parse_json(j.out);
        EXPECT_EQ(doc.at("error").at("exit_code"), 2);
        EXPECT_EQ(doc.at("error").at("removed_at"), 2147483647);
        EXPECT_FALSE(doc.contains("plans"));
        EXPECT_EQ(slurp(file), before);
    }
    // One below the limit leaves room for exactly one step.
    d.removed_at[161] = 2147483646;
    write_mesh((dir / "almost.vtu").string(), d);
    const Outcome one = cautery({"remove", (dir / "almost.vtu").string(), "--tet", "0", "--json"});
    ASSERT_EQ(one.code, 0) << one.err;
    EXPECT_EQ(parse_json(one.out).at("plans")[0].at("step"), 2147483647);
    EXPECT_EQ(cautery({"remove", (dir / "almost.vtu").string(), "--tet", "0,1"}).code, 2);
}

TEST(CliRemove, AnOutputNamingTheInputIsRefusedUnlessInPlace) {
    const fs::path dir = scratch();
    const fs::path in = dir / "m.vtu";
    write_mesh(in.string(), oriented(testkit::grid_mesh(2, 2, 2)));
    const std::string before = slurp(in);
    fs::create_hard_link(in, dir / "hard.vtu");
    fs::create_symlink("m.vtu", dir / "link.vtu");
    fs::create_directories(dir / "sub");
    const std::vector<std::pair<std::string, std::string>> same = {
        {in.string(), in.string()},
        {in.string(), (dir / "." / "m.vtu").string()},
        {in.string(), (dir / "sub" / ".." / "m.vtu").string()},
        {in.string(), (dir / "hard.vtu").string()},
        {in.string(), (dir / "link.vtu").string()},
        {(dir / "link.vtu").string(), in.string()},
        {(dir / "hard.vtu").string(), (dir / "link.vtu").string()},
    };
    for (const auto& [input, output] : same) {
        const Outcome r = cautery({"remove", input, "--tet", "0", "-o", output});
        EXPECT_EQ(r.code, 2) << input << " -> " << output << "\n" << r.out << r.err;
        EXPECT_TRUE(contains(r.err, "--in-place")) << r.err;
        EXPECT_FALSE(contains(r.out, "target 0")) << "solved before refusing:\n" << r.out;
        EXPECT_EQ(slurp(in), before) << input << " -> " << output;
    }
    // The TetGen pair: writing x.ele also writes x.node, which is the input.
    write_mesh((dir / "t.node").string(), testkit::grid_mesh(1, 1, 1));
    const std::string node = slurp(dir / "t.node");
    const Outcome pair = cautery(
        {"remove", (dir / "t.node").string(), "--tet", "0", "-o", (dir / "t.ele").string()});
    EXPECT_EQ(pair.code, 2) << pair.err;
    EXPECT_EQ(slurp(dir / "t.node"), node);

    // --in-place allows it; alone it writes the result over the input.
    const Outcome ok =
        cautery({"remove", in.string(), "--tet", "0", "-o", in.string(), "--in-place"});
    ASSERT_EQ(ok.code, 0) << ok.err;
    EXPECT_EQ(read_mesh(in.string()).mesh.removed_at.at(0), 0);
    const Outcome alone = cautery({"remove", in.string(), "--tet", "47", "--in-place"});
    ASSERT_EQ(alone.code, 0) << alone.err;
    EXPECT_EQ(read_mesh(in.string()).mesh.removed_at.at(47), 1);  // after the earlier step 0
    expect_valid_mesh_file(in.string());
}

TEST(CliRemove, AnUnwritableOutputFailsBeforeAnyWork) {
    const fs::path dir = scratch();
    fs::create_directories(dir / "taken.vtu");  // a directory where the file would go
    for (const fs::path& out : {dir / "no" / "such" / "x.vtu", dir / "taken.vtu"}) {
        const Outcome r =
            cautery({"remove", kMeshes + "liver.msh", "--tet", "0", "-o", out.string(), "--json"});
        EXPECT_EQ(r.code, 2) << out;
        EXPECT_TRUE(contains(r.err, "cannot write")) << r.err;
        const json j = parse_json(r.out);
        EXPECT_EQ(j.at("error").at("flag"), "-o");
        EXPECT_FALSE(j.contains("plans")) << "solved before checking the output";
    }
    EXPECT_TRUE(fs::is_directory(dir / "taken.vtu"));
}

TEST(CliRemove, NoVerifySkipsTheAdmissionCheck) {
    // 6_tetra_bad.msh is refused (exit 1) with the check; --no-verify trusts it and carves.
    const std::string bad = kMeshes + "6_tetra_bad.msh";
    EXPECT_EQ(cautery({"remove", bad, "--tet", "0"}).code, 1);
    const Outcome r = cautery({"remove", bad, "--tet", "0", "--no-verify", "--json"});
    EXPECT_EQ(r.code, 0) << r.out << r.err;
    const json j = parse_json(r.out);
    EXPECT_EQ(j.at("verified"), false);
    EXPECT_EQ(j.at("plans")[0].at("status"), "removed");
    const Outcome text = cautery({"remove", bad, "--tet", "0", "--no-verify"});
    EXPECT_TRUE(contains(text.out, "not checked (--no-verify)")) << text.out;
}

TEST(CliRemove, NoVerifyOnAMeshTheBuildRefusesExitsOne) {
    // --no-verify skips the admission check, so TetMesh::build is the first to see a mesh that
    // is not conformal: that is the input's fault (exit 1, as a refused mesh), not a bug of
    // ours (4). Three tets on the face (0, 1, 2), and a tet with a repeated vertex.
    const fs::path dir = scratch();
    MeshData three;
    three.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, -1}, {1, 1, 1}};
    three.tets = {{0, 1, 2, 3}, {0, 2, 1, 4}, {0, 1, 2, 5}};
    MeshData repeated;
    repeated.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    repeated.tets = {{0, 1, 2, 3}, {0, 1, 1, 2}};
    const std::vector<std::pair<MeshData, std::string>> cases = {{three, "shared by 3 tets"},
                                                                 {repeated, "vertex 1 repeated"}};
    for (const auto& [mesh, why] : cases) {
        const fs::path in = dir / "bad.vtu";
        const fs::path out = dir / "out.vtu";
        write_mesh(in.string(), mesh);
        const Outcome r =
            cautery({"remove", in.string(), "--tet", "0", "--no-verify", "-o", out.string()});
        EXPECT_EQ(r.code, 1) << why << "\n" << r.out << r.err;
        EXPECT_TRUE(contains(r.err, "cautery remove: " + in.string() + ": ")) << r.err;
        EXPECT_TRUE(contains(r.err, why)) << r.err;
        EXPECT_FALSE(fs::exists(out));
        const Outcome j = cautery({"remove", in.string(), "--tet", "0", "--no-verify", "--json"});
        EXPECT_EQ(j.code, 1);
        EXPECT_EQ(parse_json(j.out).at("error").at("exit_code"), 1) << j.out;
    }
}

TEST(CliRemove, MaxLinesCapsTheProblemsOfARefusedMesh) {
    // 25 pairs of tets touching at one vertex each: 25 problem lines, one per pinched vertex.
    const fs::path file = write_pinched_pairs(25);
    // The default, 20, then 3, 25 (all of them: no count of the rest) and 0 (only the count).
    const std::vector<std::tuple<std::vector<std::string>, std::size_t, std::string>> cases = {
        {{}, 20, "  ... and 5 more (--json lists them all)"},
        {{"--max-lines", "3"}, 3, "  ... and 22 more (--json lists them all)"},
        {{"--max-lines", "25"}, 25, ""},
        {{"--max-lines", "0"}, 0, "  ... and 25 more (--json lists them all)"},
    };
    for (const auto& [extra, lines, more] : cases) {
        std::vector<std::string> args = {"remove", file.string(), "--tet", "0"};
        args.insert(args.end(), extra.begin(), extra.end());
        const Outcome r = cautery(args);
        SCOPED_TRACE(lines);
        EXPECT_EQ(r.code, 1) << r.err;
        EXPECT_EQ(lines_starting(r.err, "  vertex ").size(), lines) << r.err;
        EXPECT_EQ(lines_starting(r.err, "  ... and ").size(), more.empty() ? 0u : 1u) << r.err;
        if (!more.empty()) {
            EXPECT_TRUE(contains(r.err, more + "\n")) << r.err;
        }
    }
}

TEST(CliRemove, DepthAndBoundAreRangeChecked) {
    // --max-depth takes 1 to 1000 tets, --exact-bound 0 to 64 (remove --help): the ends are
    // accepted, one past them is a usage error naming the option, before anything is solved.
    const std::string liver = kMeshes + "liver.msh";
    for (const char* depth : {"1", "1000"}) {
        const Outcome r = cautery({"remove", liver, "--tet", "0", "--max-depth", depth, "--json"});
        EXPECT_EQ(r.code, 0) << depth << r.err;
        EXPECT_EQ(parse_json(r.out).at("solver").at("max_path_depth"), std::stoi(depth));
    }
    for (const char* bound : {"0", "64"}) {
        const Outcome r =
            cautery({"remove", liver, "--tet", "0", "--exact-bound", bound, "--json"});
        EXPECT_EQ(r.code, 0) << bound << r.err;
        EXPECT_EQ(parse_json(r.out).at("solver").at("exact_bound"), std::stoi(bound));
    }
    const std::vector<std::pair<std::string, std::string>> bad = {
        {"--max-depth", "0"}, {"--max-depth", "1001"}, {"--exact-bound", "65"}};
    for (const auto& [flag, value] : bad) {
        const Outcome r = cautery({"remove", liver, "--tet", "0", flag, value});
        EXPECT_EQ(r.code, 2) << flag << " " << value << "\n" << r.out << r.err;
        EXPECT_TRUE(contains(r.err, flag)) << r.err;
        EXPECT_FALSE(contains(r.out, "target 0")) << "solved before refusing:\n" << r.out;
    }
}

TEST(CliRemove, TheDefaultsAreTheDocumentedOnes) {
    // remove --help: "--solver ... full (default)", minimum number of tets; the depth 10 and
    // the exact bound 6 of core/solver_options.h; candidates share a vertex with the target.
    const Outcome r = cautery({"remove", kMeshes + "liver.msh", "--tet", "0", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const json s = parse_json(r.out).at("solver");
    EXPECT_EQ(s.at("mode"), "full");
    EXPECT_EQ(s.at("criterion"), "cardinality");
    EXPECT_EQ(s.at("max_path_depth"), 10);
    EXPECT_EQ(s.at("exact_bound"), 6);
    EXPECT_EQ(s.at("restrict_to_target_vertices"), true);
}

// ---------------------------------------------------------------------------------------------
// info

TEST(CliInfo, LiverCountsMatchTheReadme) {
    const Outcome r = cautery({"info", kMeshes + "liver.msh", "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const json j = parse_json(r.out);
    EXPECT_EQ(j.at("vertices"), 181);
    EXPECT_EQ(j.at("tets"), 596);
    EXPECT_EQ(j.at("surface_faces"), 276);  // README: the surface has 140 vertices, 276 triangles
    EXPECT_EQ(j.at("surface_vertices"), 140);
    EXPECT_EQ(j.at("components"), 1);
    EXPECT_EQ(j.at("format"), "gmsh-legacy");
    const Outcome text = cautery({"info", kMeshes + "liver.msh"});
    EXPECT_EQ(text.code, 0);
    EXPECT_EQ(lines_starting(text.out, "surface:").size(), 1u) << text.out;
    EXPECT_EQ(lines_starting(text.out, "components:").size(), 1u) << text.out;
    EXPECT_EQ(lines_starting(text.out, "bounding box:").size(), 1u) << text.out;
}

TEST(CliInfo, SixTetraBadHasSixComponents) {
    // By hand: the six tets share no face, so each is its own component with 4 surface faces.
    const json j = parse_json(cautery({"info", kMeshes + "6_tetra_bad.msh", "--json"}).out);
    EXPECT_EQ(j.at("components"), 6);
    EXPECT_EQ(j.at("surface_faces"), 24);
    EXPECT_EQ(j.at("surface_vertices"), 17);
}

TEST(CliInfo, SingleTetraBoundingBox) {
    // single_tetra.msh: points (5,5,0), (0,5,0), (0,0,0), (2.5,3.5,-3).
    const json j = parse_json(cautery({"info", kMeshes + "single_tetra.msh", "--json"}).out);
    EXPECT_EQ(j.at("bounding_box").at("min"), json::array({0.0, 0.0, -3.0}));
    EXPECT_EQ(j.at("bounding_box").at("max"), json::array({5.0, 5.0, 0.0}));
    EXPECT_EQ(j.at("surface_faces"), 4);
}

TEST(CliInfo, SkippedElementsAndRemovedTetsAreCounted) {
    // msh4_cube.msh: 24 tets and 44 other elements (README: 14 vertices / 24 tets).
    const json cube = parse_json(cautery({"info", kMeshes + "msh4_cube.msh", "--json"}).out);
    EXPECT_EQ(cube.at("tets"), 24);
    EXPECT_GT(cube.at("skipped_elements").get<int>(), 0);

    MeshData d = testkit::grid_mesh(1, 1, 1);  // 6 tets
    d.removed_at = {-1, 0, -1, -1, 2, -1};
    const fs::path file = scratch() / "grid.vtu";
    write_mesh(file.string(), d);
    const json j = parse_json(cautery({"info", file.string(), "--json"}).out);
    EXPECT_EQ(j.at("tets"), 6);
    EXPECT_EQ(j.at("alive_tets"), 4);
    EXPECT_EQ(j.at("removed_tets"), 2);
}

TEST(CliInfo, RemovedTetsAreNotComponents) {
    // By hand: tets 0 and 1 share the face (1, 2, 3), one component of 6 surface faces on
    // vertices 0-4; tet 2, far away, was removed (removed_at 0): not a component, not surface,
    // its vertices not used; tet 3 was removed too, beside tet 1 (it shares the face (2, 3, 4)).
    MeshData d;
    d.points = {{0, 0, 0},  {1, 0, 0},  {0, 1, 0},  {0, 0, 1},  {1, 1, 1},
                {10, 0, 0}, {11, 0, 0}, {10, 1, 0}, {10, 0, 1}, {0, 2, 2}};
    d.tets = {{0, 1, 2, 3}, {1, 2, 3, 4}, {5, 6, 7, 8}, {2, 3, 4, 9}};
    d.removed_at = {-1, -1, 0, 1};
    const fs::path file = scratch() / "carved.vtu";
    write_mesh(file.string(), d);
    const Outcome r = cautery({"info", file.string(), "--json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const json j = parse_json(r.out);
    EXPECT_EQ(j.at("components"), 1);
    EXPECT_EQ(j.at("alive_tets"), 2);
    EXPECT_EQ(j.at("removed_tets"), 2);
    EXPECT_EQ(j.at("surface_faces"), 6);
    EXPECT_EQ(j.at("surface_vertices"), 5);
    EXPECT_EQ(j.at("used_vertices"), 5);
    EXPECT_EQ(j.at("vertices"), 10);
    EXPECT_EQ(j.at("bounding_box").at("max"), json::array({1.0, 1.0, 1.0}));
    // The text rows: "name:", spaces to align the values, the value.
    const Outcome text = cautery({"info", file.string()});
    const auto value_of = [&](const std::string& name) {
        const auto rows = lines_starting(text.out, name + ":");
        if (rows.size() != 1) return std::string("(" + std::to_string(rows.size()) + " rows)");
        const std::string& row = rows[0];
        return row.substr(row.find_first_not_of(' ', name.size() + 1));
    };
    EXPECT_EQ(value_of("components"), "1 (tets connected through faces)") << text.out;
    EXPECT_EQ(value_of("tets"), "2 alive, 2 removed (4 in the file)") << text.out;
    EXPECT_EQ(value_of("vertices"), "10 (5 used by alive tets)") << text.out;
    EXPECT_EQ(value_of("surface"), "6 faces, 5 vertices") << text.out;
}

TEST(CliInfo, MissingFileExitsTwo) {
    const Outcome r = cautery({"info", (scratch() / "nope.vtk").string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(contains(r.err, "nope.vtk:0:")) << r.err;
}

// ---------------------------------------------------------------------------------------------
// the command as a whole

TEST(CliCommand, HelpAndVersion) {
    const Outcome help = cautery({"--help"});
    EXPECT_EQ(help.code, 0);
    for (const char* sub : {"check", "gen", "remove", "info", "sim"})
        EXPECT_TRUE(contains(help.out, std::string("  ") + sub + " ")) << sub << "\n" << help.out;
    const Outcome version = cautery({"--version"});
    EXPECT_EQ(version.code, 0);
    EXPECT_EQ(version.out.rfind("cautery ", 0), 0u) << version.out;
    for (const char* sub : {"check", "gen", "remove", "info", "sim"}) {
        const Outcome h = cautery({sub, "--help"});
        EXPECT_EQ(h.code, 0) << sub;
        EXPECT_TRUE(contains(h.out, std::string("cautery ") + sub)) << h.out;
        EXPECT_TRUE(contains(h.out, "Exit status")) << h.out;
    }
}

TEST(CliCommand, NumbersAreParsedStrictly) {
    // A sign, an empty list item or a zero where a count must be positive is a usage error
    // naming the option (CLI11 alone read -1 into an unsigned as 2^64 - 1 and dropped empty
    // items), with an error object under --json; nothing is solved, nothing written.
    const std::string liver = kMeshes + "liver.msh";
    const fs::path out = scratch() / "out.vtu";
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"remove", liver, "--tet", "1,,2"}, "--tet: an empty value"},
        {{"remove", liver, "--tet", ",1"}, "--tet: an empty value"},
        {{"remove", liver, "--tet", "1,"}, "--tet: an empty value"},
        {{"remove", liver, "--tet", "3", "--tet", ""}, "--tet: an empty value"},
        {{"remove", liver, "--tet", "-1"}, "--tet: '-1' is not a whole number"},
        {{"remove", liver, "--tet", "+1"}, "--tet: '+1' is not a whole number"},
        {{"remove", liver, "--tet", "1e2"}, "--tet: '1e2' is not a whole number"},
        {{"remove", liver, "--tet", "99999999999999999999"}, "is too large"},
        {{"remove", liver, "--tet", "1", "--max-lines", "-1"}, "--max-lines: '-1'"},
        {{"check", liver, "--max-lines", "-1"}, "--max-lines: '-1'"},
        {{"gen", "cube", "--tets", "-3", "-o", out.string()}, "--tets: '-3'"},
        {{"gen", "cube", "--seed", "-1", "-o", out.string()}, "--seed: '-1'"},
    };
    for (const auto& [args, message] : cases) {
        std::string joined;
        for (const auto& a : args) joined += a + " ";
        SCOPED_TRACE(joined);
        // One run (binaries are slow to start under the sanitizers): the message on stderr,
        // the error object on stdout.
        std::vector<std::string> with_json = args;
        with_json.push_back("--json");
        const Outcome j = cautery(with_json);
        EXPECT_EQ(j.code, 2);
        EXPECT_TRUE(contains(j.err, message)) << j.err;
        EXPECT_FALSE(contains(j.out, "\"plans\"")) << j.out;
        const json doc = parse_json(j.out);
        EXPECT_EQ(doc.at("error").at("exit_code"), 2);
        EXPECT_TRUE(contains(doc.at("error").at("message").get<std::string>(), message)) << j.out;
    }
    EXPECT_FALSE(fs::exists(out));
    // Lists and repeats still work: 1,2 and 3 are three targets.
    const json ok =
        parse_json(cautery({"remove", liver, "--tet", "1,2", "--tet", "3", "--json"}).out);
    EXPECT_EQ(ok.at("plans").size(), 3u);
}

TEST(CliCommand, UsageErrorsExitTwo) {
    EXPECT_EQ(cautery({}).code, 2);
    EXPECT_EQ(cautery({"carve"}).code, 2);
    EXPECT_EQ(cautery({"check"}).code, 2);
    const Outcome r = cautery({"check", kMeshes + "liver.msh", "--bogus"});
    EXPECT_EQ(r.code, 2);
    EXPECT_FALSE(r.err.empty());
}

}  // namespace
}  // namespace cautery
