// The fuzz mesh table and its per-process cache.
#include "fuzz/fuzz_meshes.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <utility>

#include "core/invariants.h"
#include "core/manifold_validator.h"
#include "core/split_mix64.h"
#include "fuzz/failure.h"
#include "io/mesh_io.h"
#include "testkit/grid_mesh.h"

#ifdef CAUTERY_FUZZ_HAVE_TETGEN
#include "gen/generators.h"
#endif

namespace cautery::fuzz {

namespace {

namespace fs = std::filesystem;

constexpr std::array<std::size_t, 3> kFamilySizes = {150, 600, 2000};
constexpr std::size_t kFamilySeeds = 2;
constexpr std::size_t kTetgenFamilies = 7;  // the first entries of family_names()
constexpr std::size_t kGridFamily = kTetgenFamilies;
constexpr std::array<std::array<int, 3>, 3> kGridDims = {{{2, 2, 2}, {4, 3, 3}, {8, 8, 5}}};

struct RefFile {
    const char* family;
    const char* file;
};
constexpr std::array<RefFile, 4> kRefFiles = {{{"ref-liver", "liver.msh"},
                                               {"ref-cylinder", "cylinder.msh"},
                                               {"ref-cube_low_res", "cube_low_res.msh"},
                                               {"ref-msh4_cube", "msh4_cube.msh"}}};

std::string& program_dir() {
    static std::string dir;
    return dir;
}

[[noreturn]] void die(const std::string& what) { report_and_abort("mesh table: " + what); }

// Seed 1 of a grid: the same box with its tets in another order and each tet's corners
// rotated by an even permutation (orientation kept), so ids and tie-breaks differ.
MeshData grid_for(const MeshKey& key) {
    const auto& d = kGridDims[key.size];
    MeshData m = testkit::grid_mesh(d[0], d[1], d[2]);
    if (key.seed == 0) return m;
    SplitMix64 rng(0xC0FFEEULL + key.size);
    for (std::size_t i = m.tets.size(); i > 1; --i)
        std::swap(m.tets[i - 1], m.tets[rng.next() % i]);
    constexpr std::array<std::array<int, 4>, 12> kEven = {{{0, 1, 2, 3},
                                                           {0, 2, 3, 1},
                                                           {0, 3, 1, 2},
                                                           {1, 0, 3, 2},
                                                           {1, 2, 0, 3},
                                                           {1, 3, 2, 0},
                                                           {2, 0, 1, 3},
                                                           {2, 1, 3, 0},
                                                           {2, 3, 0, 1},
                                                           {3, 0, 2, 1},
                                                           {3, 1, 0, 2},
                                                           {3, 2, 1, 0}}};
    for (auto& t : m.tets) {
        const auto& p = kEven[rng.next() % kEven.size()];
        t = {t[p[0]], t[p[1]], t[p[2]], t[p[3]]};
    }
    return m;
}

std::vector<std::string> search_dirs(bool reference) {
    std::vector<std::string> dirs;
    if (const char* env = std::getenv("CAUTERY_FUZZ_MESH_DIR"); env != nullptr && *env != '\0')
        dirs.emplace_back(env);
    if (!program_dir().empty()) dirs.push_back(program_dir() + "/cautery_meshes");
#ifdef CAUTERY_FUZZ_CORPUS_MESH_DIR
    dirs.emplace_back(CAUTERY_FUZZ_CORPUS_MESH_DIR);
#endif
#ifdef CAUTERY_DATA_DIR
    if (reference) dirs.push_back(std::string(CAUTERY_DATA_DIR) + "/meshes");
#endif
    (void)reference;
    return dirs;
}

MeshData read_from_dirs(const std::string& file, bool reference) {
    const auto dirs = search_dirs(reference);
    std::string looked;
    for (const auto& dir : dirs) {
        const std::string path = dir + "/" + file;
        std::error_code ec;
        if (!fs::is_regular_file(path, ec)) {
            looked += " " + path;
            continue;
        }
        try {
            return read_mesh(path).mesh;
        } catch (const ParseError& e) {
            die(std::string("cannot read ") + e.what());
        }
    }
    die("cannot find " + file + "; looked at" + looked +
        " (set CAUTERY_FUZZ_MESH_DIR, or run the pre-generation tool, see fuzz/README.md)");
}

bool use_files() {
#ifdef CAUTERY_FUZZ_HAVE_TETGEN
    const char* env = std::getenv("CAUTERY_FUZZ_MESHES");
    return env != nullptr && std::string(env) == "files";
#else
    return true;
#endif
}

MeshData load_data(const MeshKey& key, const std::string& name) {
    if (key.family < kTetgenFamilies)
        return use_files() ? read_from_dirs(name + ".msh", false) : generate_family_mesh(key);
    if (key.family == kGridFamily) return grid_for(key);
    return read_from_dirs(kRefFiles[key.family - kGridFamily - 1].file, true);
}

}  // namespace

std::string MeshKey::name() const {
    const auto& f = family_names()[family];
    if (family < kTetgenFamilies)
        return f + "-" + std::to_string(kFamilySizes[size]) + "-" + std::to_string(seed);
    if (family == kGridFamily) {
        const auto& d = kGridDims[size];
        return f + "-" + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
               std::to_string(d[2]) + "-" + std::to_string(seed);
    }
    return f;
}

const std::vector<std::string>& family_names() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n = {"cube",  "sphere", "cylinder", "sheet",
                                      "torus", "liver",  "points",   "grid"};
        for (const auto& r : kRefFiles) n.emplace_back(r.family);
        return n;
    }();
    return names;
}

bool is_tetgen_family(std::size_t family) { return family < kTetgenFamilies; }

std::size_t num_sizes(std::size_t family) {
    return family <= kGridFamily ? kFamilySizes.size() : 1;
}

std::size_t num_seeds(std::size_t family) { return family <= kGridFamily ? kFamilySeeds : 1; }

MeshKey mesh_key(std::uint8_t family, std::uint8_t size, std::uint8_t seed) {
    MeshKey k;
    k.family = family % family_names().size();
    k.size = size % num_sizes(k.family);
    k.seed = seed % num_seeds(k.family);
    return k;
}

std::vector<MeshKey> all_mesh_keys() {
    std::vector<MeshKey> keys;
    for (std::size_t f = 0; f < family_names().size(); ++f)
        for (std::size_t s = 0; s < num_sizes(f); ++s)
            for (std::size_t d = 0; d < num_seeds(f); ++d) keys.push_back({f, s, d});
    return keys;
}

const FuzzMesh& fuzz_mesh(const MeshKey& key) {
    static std::map<MeshKey, std::unique_ptr<FuzzMesh>> cache;
    auto& slot = cache[key];
    if (!slot) {
        const std::string name = key.name();
        slot = std::make_unique<FuzzMesh>(make_fuzz_mesh(load_data(key, name), name));
        slot->key = key;
    }
    return *slot;
}

FuzzMesh make_fuzz_mesh(MeshData data, std::string name) {
    FuzzMesh fm;
    fm.name = std::move(name);
    fm.data = std::move(data);
    fm.data.removed_at.clear();
    if (fm.data.tets.empty()) die(fm.name + " has no tets");

    // The fuzzers' premise: every input starts from a manifold mesh, judged independently.
    const ManifoldReport report = check_manifold(fm.data);
    if (!report.ok()) die(fm.name + " is not manifold:\n" + report.summary());
    try {
        fm.mesh = TetMesh::build(fm.data);
    } catch (const MeshBuildError& e) {
        die(fm.name + ": TetMesh::build failed: " + e.what());
    }
    if (auto e = check_all_invariants(fm.mesh); !e.empty()) die(fm.name + ": " + e);

    fm.lo = fm.hi = fm.data.points.front();
    for (const Point3& p : fm.data.points) {
        fm.lo = {std::min(fm.lo.x, p.x), std::min(fm.lo.y, p.y), std::min(fm.lo.z, p.z)};
        fm.hi = {std::max(fm.hi.x, p.x), std::max(fm.hi.y, p.y), std::max(fm.hi.z, p.z)};
    }
    fm.near_tip = std::make_unique<NearTipIndex>(fm.data);
    return fm;
}

const char* mesh_source() { return use_files() ? "files" : "tetgen"; }

MeshData generate_family_mesh(const MeshKey& key) {
#ifdef CAUTERY_FUZZ_HAVE_TETGEN
    if (!is_tetgen_family(key.family)) die(key.name() + " is not a TetGen family");
    try {
        return gen::generate(family_names()[key.family], kFamilySizes[key.size], key.seed);
    } catch (const std::exception& e) {
        die(key.name() + ": generation failed: " + e.what());
    }
#else
    die(key.name() + ": this build has no TetGen");
#endif
}

namespace {

void preload(const std::vector<MeshKey>& keys) {
    for (const MeshKey& k : keys) (void)fuzz_mesh(k);
    std::fprintf(stderr, "fuzz mesh table: %zu meshes preloaded (%s)\n", keys.size(),
                 mesh_source());
}

}  // namespace

void set_program_path(const char* argv0) {
    if (argv0 == nullptr) return;
    std::error_code ec;
    const fs::path p = fs::absolute(argv0, ec);
    if (!ec) program_dir() = p.parent_path().string();
}

void init_mesh_table(const int* argc, char*** argv, const std::vector<MeshKey>& keys, bool always) {
    if (argc != nullptr && argv != nullptr && *argc > 0) set_program_path((*argv)[0]);
    const char* env = std::getenv("CAUTERY_FUZZ_PRELOAD");
    if (always || (env != nullptr && *env == '1')) preload(keys);
}

}  // namespace cautery::fuzz
