#include "props/mesh_pool.h"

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

std::shared_ptr<const MeshData> base_mesh(const MeshSpec& spec) {
    static std::map<std::string, std::shared_ptr<const MeshData>> cache;
    const std::string key = to_code(spec);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
    auto mesh = std::make_shared<const MeshData>(make_mesh(spec));
    if (mesh->tets.empty()) throw std::runtime_error(key + ": no tetrahedra");
    if (const ManifoldReport r = check_manifold(*mesh); !r.ok())
        throw std::runtime_error(key + " is not manifold:\n" + r.summary());
    if (const std::string c = conformal_summary(*mesh); !c.empty())
        throw std::runtime_error(key + " is not conformal:\n" + c);
    cache.emplace(key, mesh);
    return mesh;
}

}  // namespace cautery::props
