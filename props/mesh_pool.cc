#include "props/mesh_pool.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "core/manifold_validator.h"
#include "gen/generators.h"
#include "geom/conformal_geometry.h"
#include "io/mesh_io.h"
#include "props/small_meshes.h"
#include "testkit/grid_mesh.h"

#ifndef CAUTERY_DATA_DIR
#error "CAUTERY_DATA_DIR must be defined (props/CMakeLists.txt does)"
#endif

namespace cautery::props {

std::string to_code(const MeshSpec& spec) {
    switch (spec.kind) {
        case MeshSpec::Kind::grid:
            return "MeshSpec::grid(" + std::to_string(spec.nx) + ", " + std::to_string(spec.ny) +
                   ", " + std::to_string(spec.nz) + ")";
        case MeshSpec::Kind::shape:
            return "MeshSpec::shape(\"" + spec.name + "\", " + std::to_string(spec.target) + ", " +
                   std::to_string(spec.seed) + ")";
        case MeshSpec::Kind::reference: return "MeshSpec::reference(\"" + spec.name + "\")";
        case MeshSpec::Kind::small: return "MeshSpec::small(\"" + spec.name + "\")";
    }
    return "?";
}

void showValue(const MeshSpec& spec, std::ostream& os) { os << to_code(spec); }

std::string data_mesh_path(const std::string& file) {
    return std::string(CAUTERY_DATA_DIR) + "/meshes/" + file;
}

MeshData make_mesh(const MeshSpec& spec) {
    MeshData m;
    switch (spec.kind) {
        case MeshSpec::Kind::grid: m = testkit::grid_mesh(spec.nx, spec.ny, spec.nz); break;
        case MeshSpec::Kind::shape: m = gen::generate(spec.name, spec.target, spec.seed); break;
        case MeshSpec::Kind::reference: m = read_mesh(data_mesh_path(spec.name)).mesh; break;
        case MeshSpec::Kind::small: m = small_mesh(spec.name).mesh; break;
    }
    // A base mesh has every tet alive.
    m.removed_at.clear();
    return m;
}

namespace {

// CAUTERY_PROPS_MESH_CACHE=DIR keeps the gen/ meshes in DIR from one process to the next:
// scripts/mutation-check sets it, since every mutant's run makes the same base meshes and TetGen
// is most of a smoke pass. A file holds the points and tets as they are in memory, with their
// counts; it is written beside its name and renamed, and one that does not read back whole is
// made again. (Not io/: the readers are among what the mutants break.)
constexpr char kCacheMagic[8] = {'c', 'a', 'u', 't', 'm', 's', 'h', '1'};

std::string cache_path(const MeshSpec& spec) {
    const char* dir = std::getenv("CAUTERY_PROPS_MESH_CACHE");
    if (dir == nullptr || *dir == '\0' || spec.kind != MeshSpec::Kind::shape) return {};
    return std::string(dir) + "/" + spec.name + "-" + std::to_string(spec.target) + "-" +
           std::to_string(spec.seed) + ".bin";
}

bool read_cached(const std::string& path, MeshData& m) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (f == nullptr) return false;
    char magic[8];
    std::uint64_t n[2] = {0, 0};
    bool ok = std::fread(magic, 1, 8, f) == 8 && std::memcmp(magic, kCacheMagic, 8) == 0 &&
              std::fread(n, sizeof n[0], 2, f) == 2 && n[0] < (1u << 24) && n[1] < (1u << 24);
    if (ok) {
        m.points.resize(n[0]);
        m.tets.resize(n[1]);
        ok = std::fread(m.points.data(), sizeof(Point3), n[0], f) == n[0] &&
             std::fread(m.tets.data(), sizeof(m.tets[0]), n[1], f) == n[1] && std::fgetc(f) == EOF;
    }
    std::fclose(f);
    return ok;
}

void write_cached(const std::string& path, const MeshData& m) {
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
    const std::string tmp = path + ".tmp" + std::to_string(::getpid());
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (f == nullptr) return;  // a cache: no file, no harm
    const std::uint64_t n[2] = {m.points.size(), m.tets.size()};
    bool ok = std::fwrite(kCacheMagic, 1, 8, f) == 8 && std::fwrite(n, sizeof n[0], 2, f) == 2 &&
              std::fwrite(m.points.data(), sizeof(Point3), n[0], f) == n[0] &&
              std::fwrite(m.tets.data(), sizeof(m.tets[0]), n[1], f) == n[1];
    ok = std::fclose(f) == 0 && ok;
    if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) std::remove(tmp.c_str());
}

MeshData make_or_read(const MeshSpec& spec) {
    const std::string path = cache_path(spec);
    if (path.empty()) return make_mesh(spec);
    MeshData m;
    if (read_cached(path, m)) return m;
    m = make_mesh(spec);
    write_cached(path, m);
    return m;
}

}  // namespace

std::shared_ptr<const MeshData> base_mesh(const MeshSpec& spec) {
    static std::map<std::string, std::shared_ptr<const MeshData>> cache;
    const std::string key = to_code(spec);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
    auto mesh = std::make_shared<const MeshData>(make_or_read(spec));
    if (mesh->tets.empty()) throw std::runtime_error(key + ": no tetrahedra");
    if (const ManifoldReport r = check_manifold(*mesh); !r.ok())
        throw std::runtime_error(key + " is not manifold:\n" + r.summary());
    if (const std::string c = conformal_summary(*mesh); !c.empty())
        throw std::runtime_error(key + " is not conformal:\n" + c);
    cache.emplace(key, mesh);
    return mesh;
}

}  // namespace cautery::props
