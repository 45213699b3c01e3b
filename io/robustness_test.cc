// Every reader on damaged input: each prefix of a valid file and thousands of seeded random
// mutations must either parse or throw ParseError; never another exception, a crash (the
// asan preset checks memory), or an allocation far larger than the input.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <functional>
#include <new>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "io/mesh_io.h"
#include "io/test_helpers.h"

// Records the largest single allocation while g_track is set. (GCC flags free() in a
// replaced operator delete as mismatched once it inlines both; the pairing is correct.)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
namespace {
std::atomic<bool> g_track{false};
std::atomic<std::size_t> g_largest{0};
}  // namespace

void* operator new(std::size_t n) {
    if (g_track.load(std::memory_order_relaxed) && n > g_largest.load(std::memory_order_relaxed))
        g_largest.store(n, std::memory_order_relaxed);
    if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace cautery {
namespace {

using testing::data_path;

using Reader = std::function<void(const std::string&)>;

struct Sample {
    std::string label;
    std::string text;
    Reader read;
};

MeshData small_mesh() {
    MeshData m;
    m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1e-300}};
    m.tets = {{0, 1, 2, 3}, {1, 2, 3, 4}};
    m.removed_at = {-1, 3};
    return m;
}

std::vector<Sample> samples() {
    const Reader gmsh = [](const std::string& t) { read_gmsh(t, "f.msh"); };
    const Reader vtk = [](const std::string& t) { read_vtk(t, "f.vtk"); };
    const Reader vtu = [](const std::string& t) { read_vtu(t, "f.vtu"); };
    const Reader medit = [](const std::string& t) { read_medit(t, "f.mesh"); };
    const MeshData m = small_mesh();
    const TetgenText tg = to_tetgen(m);
    const std::string tg_ele = tg.ele, tg_node = tg.node;
    const Reader tetgen_node = [tg_ele](const std::string& t) {
        read_tetgen(t, tg_ele, "f.node", "f.ele");
    };
    const Reader tetgen_ele = [tg_node](const std::string& t) {
        read_tetgen(tg_node, t, "f.node", "f.ele");
    };
    auto file = [](const std::string& rel) { return read_file(data_path(rel)); };
    return {
        {"gmsh-2.2", to_gmsh(m), gmsh},
        {"gmsh22_mixed", file("io-tests/gmsh22_mixed.msh"), gmsh},
        {"gmsh41", file("io-tests/gmsh41_parametric.msh"), gmsh},
        {"msh4_cube", file("meshes/msh4_cube.msh"), gmsh},
        {"gmsh-legacy", file("meshes/single_tetra.msh"), gmsh},
        {"vtk-ascii", to_vtk(m), vtk},
        {"vtk-binary", to_vtk(m, true), vtk},
        {"vtk-mixed", file("io-tests/mixed_cells.vtk"), vtk},
        {"vtk-binary-mixed", file("io-tests/mixed_cells_binary.vtk"), vtk},
        {"vtk51", file("io-tests/vtk51_offsets.vtk"), vtk},
        {"vtu-ascii", to_vtu(m), vtu},
        {"vtu-binary", to_vtu(m, true), vtu},
        {"vtu-be32", file("io-tests/inline_be_uint32.vtu"), vtu},
        {"vtu-appended-raw", file("io-tests/appended_raw.vtu"), vtu},
        {"vtu-appended-b64", file("io-tests/appended_base64.vtu"), vtu},
        {"medit", to_medit(m), medit},
        {"medit-mixed", file("io-tests/mixed.mesh"), medit},
        {"tetgen-node", tg.node, tetgen_node},
        {"tetgen-ele", tg.ele, tetgen_ele},
        {"tetgen-0based-node", file("io-tests/cube_0based.node"),
         [](const std::string& t) {
             read_tetgen(t, read_file(data_path("io-tests/cube_0based.ele")), "c.node", "c.ele");
         }},
    };
}

// Runs the reader; fails the test on anything but success or ParseError, or on an
// allocation larger than the input could justify.
void expect_contained(const Sample& s, const std::string& input, const char* what) {
    g_largest = 0;
    g_track = true;
    try {
        s.read(input);
    } catch (const ParseError&) {
    } catch (const std::exception& e) {
        g_track = false;
        ADD_FAILURE() << s.label << " (" << what << "): " << typeid(e).name() << ": " << e.what();
        return;
    }
    g_track = false;
    const std::size_t limit = 16 * input.size() + (64 << 10);
    EXPECT_LE(g_largest.load(), limit)
        << s.label << " (" << what << ") allocated " << g_largest.load() << " bytes at once";
}

TEST(Robustness, SamplesAreValid) {
    for (const Sample& s : samples()) EXPECT_NO_THROW(s.read(s.text)) << s.label;
}

TEST(Robustness, EveryPrefix) {
    for (const Sample& s : samples())
        for (std::size_t n = 0; n < s.text.size(); ++n) {
            expect_contained(s, s.text.substr(0, n), "prefix");
            if (::testing::Test::HasFailure()) return;
        }
}

std::string mutate(std::string t, std::mt19937_64& rng) {
    static constexpr std::string_view kTokens[] = {
        " 4294967295 ",
        " -1 ",
        " 99999999999999999999 ",
        " 1e308 ",
        " nan ",
        "\n",
        "\r\n",
        " 0 ",
        "$EndNodes\n",
        "$Elements\n",
        "<",
        ">",
        "\"",
        "=",
        "&#x110000;",
        "AAAA",
        "====",
        "</DataArray>",
        "<DataArray type=\"Int64\" Name=\"offsets\" format=\"binary\">",
        " 18446744073709551615 ",
        " 2147483648 ",
        " 4000000000 ",
        "#",
        "End\n",
        "CELLS 9 9\n",
        std::string_view("\0\0\0\x7f", 4),
        "\xff\xff\xff\xff",
        " 10 ",
        " 4 "};
    const int ops = 1 + static_cast<int>(rng() % 3);
    for (int k = 0; k < ops; ++k) {
        const std::size_t pos = t.empty() ? 0 : rng() % (t.size() + 1);
        switch (rng() % 5) {
            case 0:
                if (!t.empty()) t[pos % t.size()] = static_cast<char>(rng() & 0xff);
                break;
            case 1: t.erase(pos, 1 + rng() % 8); break;
            case 2: t.insert(pos, std::string(kTokens[rng() % std::size(kTokens)])); break;
            case 3: {
                const std::size_t len = rng() % 32;
                t.insert(pos, t.substr(pos, len));
                break;
            }
            default:
                // A digit becomes a larger one: counts and ids grow.
                for (std::size_t i = pos; i < t.size(); ++i)
                    if (t[i] >= '0' && t[i] <= '8') {
                        t[i] = static_cast<char>('9' - static_cast<int>(rng() % 3));
                        break;
                    }
                break;
        }
    }
    return t;
}

TEST(Robustness, SeededMutations) {
    std::mt19937_64 rng(20240611);
    for (const Sample& s : samples())
        for (int i = 0; i < 1500; ++i) {
            expect_contained(s, mutate(s.text, rng), "mutation");
            if (::testing::Test::HasFailure()) return;
        }
}

TEST(Robustness, HugeDeclaredCountsAreCheap) {
    const std::vector<std::pair<Sample, std::string>> cases = {
        {{"gmsh", "", [](const std::string& t) { read_gmsh(t, "h.msh"); }},
         "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n2000000000\n1 0 0 0\n"},
        {{"gmsh4", "", [](const std::string& t) { read_gmsh(t, "h.msh"); }},
         "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 3000000000 1 3000000000\n"
         "0 1 0 3000000000\n1\n"},
        {{"vtk", "", [](const std::string& t) { read_vtk(t, "h.vtk"); }},
         "# vtk DataFile Version 3.0\nt\nBINARY\nDATASET UNSTRUCTURED_GRID\n"
         "POINTS 4000000000 double\n"},
        {{"vtk-cells", "", [](const std::string& t) { read_vtk(t, "h.vtk"); }},
         "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 0 float\n"
         "CELLS 1000000000 1000000000\n1 0\n"},
        {{"vtu", "", [](const std::string& t) { read_vtu(t, "h.vtu"); }},
         "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"0\" "
         "NumberOfCells=\"4000000000\"><Cells><DataArray type=\"Int64\" Name=\"offsets\">4"
         "</DataArray></Cells></Piece></UnstructuredGrid></VTKFile>"},
        {{"medit", "", [](const std::string& t) { read_medit(t, "h.mesh"); }},
         "Vertices 4000000000 0 0 0 0 End"},
        {{"tetgen", "", [](const std::string& t) { read_tetgen(t, "", "h.node", "h.ele"); }},
         "4000000000 3 0 0\n1 0 0 0\n"},
    };
    for (const auto& [s, text] : cases) {
        EXPECT_THROW(s.read(text), ParseError) << s.label;
        expect_contained(s, text, "huge count");
    }
}

}  // namespace
}  // namespace cautery
