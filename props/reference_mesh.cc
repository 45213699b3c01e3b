// Deliberately plain: std::map face pairing, linear scans of small stars. Nothing from TetMesh,
// removability or the solver is used.
#include "props/reference_mesh.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>

namespace cautery::props {

namespace {

std::array<std::uint32_t, 3> face_key(const std::array<std::uint32_t, 4>& tet, int f) {
    std::array<std::uint32_t, 3> k{};
    int n = 0;
    for (int i = 0; i < 4; ++i)
        if (i != f) k[static_cast<std::size_t>(n++)] = tet[static_cast<std::size_t>(i)];
    std::sort(k.begin(), k.end());
    return k;
}

}  // namespace

ReferenceMesh::ReferenceMesh(const MeshData& base) : removed_at_(base.tets.size(), -1) {
    auto topo = std::make_shared<Topology>();
    topo->points = base.points;
    topo->tets = base.tets;
    topo->across.resize(base.tets.size());
    topo->incident.resize(base.points.size());
    std::map<std::array<std::uint32_t, 3>, std::vector<std::pair<std::uint32_t, int>>> faces;
    for (std::uint32_t t = 0; t < num_tets(); ++t) {
        if (!base.removed_at.empty() && base.removed_at[t] >= 0)
            removed_at_[t] = base.removed_at[t];
        for (int f = 0; f < 4; ++f) {
            const std::uint32_t v = topo->tets[t][static_cast<std::size_t>(f)];
            if (v >= topo->incident.size())
                throw std::invalid_argument("ReferenceMesh: tet " + std::to_string(t) +
                                            " has vertex " + std::to_string(v) + " out of range");
            topo->incident[v].push_back(t);
            faces[face_key(topo->tets[t], f)].emplace_back(t, f);
            topo->across[t][static_cast<std::size_t>(f)] = kNone;
        }
    }
    for (const auto& [key, in] : faces) {
        if (in.size() > 2)
            throw std::invalid_argument("ReferenceMesh: a face is in " + std::to_string(in.size()) +
                                        " tets");
        if (in.size() == 2) {
            topo->across[in[0].first][static_cast<std::size_t>(in[0].second)] = in[1].first;
            topo->across[in[1].first][static_cast<std::size_t>(in[1].second)] = in[0].first;
        }
    }
    topo_ = std::move(topo);
    scratch_ = std::make_shared<MeshData>();
    scratch_->tets = base.tets;
}

std::size_t ReferenceMesh::num_alive() const {
    return static_cast<std::size_t>(std::count_if(removed_at_.begin(), removed_at_.end(),
                                                  [](std::int32_t r) { return r < 0; }));
}

std::vector<std::uint32_t> ReferenceMesh::alive_tets() const {
    std::vector<std::uint32_t> out;
    for (std::uint32_t t = 0; t < num_tets(); ++t)
        if (alive(t)) out.push_back(t);
    return out;
}

std::uint32_t ReferenceMesh::alive_across(std::uint32_t t, int f) const {
    const std::uint32_t n = across(t, f);
    return (n != kNone && alive(n)) ? n : kNone;
}

int ReferenceMesh::corner(std::uint32_t t, std::uint32_t v) const {
    for (int i = 0; i < 4; ++i)
        if (tet(t)[static_cast<std::size_t>(i)] == v) return i;
    return -1;
}

bool ReferenceMesh::surface_face(std::uint32_t t, int f) const {
    return alive(t) && alive_across(t, f) == kNone;
}

int ReferenceMesh::surface_faces(std::uint32_t t) const {
    int n = 0;
    for (int f = 0; f < 4; ++f) n += surface_face(t, f) ? 1 : 0;
    return n;
}

std::uint32_t ReferenceMesh::vertex_surface_faces(std::uint32_t v) const {
    std::uint32_t n = 0;
    for (std::uint32_t t : incident(v)) {
        const int iv = corner(t, v);
        for (int f = 0; f < 4; ++f)
            if (f != iv && surface_face(t, f)) ++n;
    }
    return n;
}

bool ReferenceMesh::surface_edge(std::uint32_t a, std::uint32_t b) const {
    for (std::uint32_t t : incident(a)) {
        const int ib = corner(t, b);
        if (ib < 0) continue;
        const int ia = corner(t, a);
        for (int f = 0; f < 4; ++f)
            if (f != ia && f != ib && surface_face(t, f)) return true;
    }
    return false;
}

std::size_t ReferenceMesh::total_surface_faces() const {
    std::size_t n = 0;
    for (std::uint32_t t = 0; t < num_tets(); ++t) n += static_cast<std::size_t>(surface_faces(t));
    return n;
}

ManifoldReport ReferenceMesh::report_after(std::span<const std::uint32_t> changed) const {
    scratch_->removed_at = removed_at_;
    return check_manifold_after(*scratch_, changed);
}

ManifoldReport ReferenceMesh::report_after_removing(std::span<const std::uint32_t> set) const {
    scratch_->removed_at = removed_at_;
    for (std::uint32_t t : set) scratch_->removed_at[t] = 0;
    return check_manifold_after(*scratch_, set);
}

std::vector<std::vector<std::uint32_t>> ReferenceMesh::pieces_around(
    std::uint32_t v, std::span<const std::uint32_t> tets) const {
    std::vector<std::vector<std::uint32_t>> pieces;
    std::vector<char> done(tets.size(), 0);
    auto index = [&](std::uint32_t t) -> std::size_t {
        return static_cast<std::size_t>(std::find(tets.begin(), tets.end(), t) - tets.begin());
    };
    for (std::size_t s = 0; s < tets.size(); ++s) {
        if (done[s]) continue;
        std::vector<std::uint32_t> piece{tets[s]}, todo{tets[s]};
        done[s] = 1;
        while (!todo.empty()) {
            const std::uint32_t t = todo.back();
            todo.pop_back();
            for (int f = 0; f < 4; ++f) {
                if (f == corner(t, v)) continue;
                const std::size_t n = index(across(t, f));
                if (n == tets.size() || done[n]) continue;
                done[n] = 1;
                piece.push_back(tets[n]);
                todo.push_back(tets[n]);
            }
        }
        std::sort(piece.begin(), piece.end());
        pieces.push_back(std::move(piece));
    }
    return pieces;
}

std::vector<std::uint32_t> ReferenceMesh::corners_of(std::span<const std::uint32_t> set) const {
    std::vector<std::uint32_t> vs;
    for (std::uint32_t t : set)
        for (std::uint32_t v : tet(t)) vs.push_back(v);
    std::sort(vs.begin(), vs.end());
    vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
    return vs;
}

bool ReferenceMesh::touches(std::uint32_t t, std::uint32_t u) const {
    for (std::uint32_t v : tet(t))
        if (corner(u, v) >= 0) return true;
    return false;
}

}  // namespace cautery::props
