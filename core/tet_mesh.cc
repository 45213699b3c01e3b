#include "core/tet_mesh.h"

#include <algorithm>
#include <memory>
#include <numeric>

namespace cautery {

namespace {

struct FaceRecord {
    std::uint32_t b, c;  // the two larger vertices of the face (the smallest is the bucket)
    std::uint32_t half;  // 4 * tet + local face (build() checks that 4 * num_tets fits)
};

}  // namespace

TetMesh TetMesh::build(const MeshData& data) {
    TetMesh m;
    const std::size_t nv = data.points.size();
    const std::size_t nt = data.tets.size();
    if (nt >= TetId::kInvalidValue / 4 || nv >= VertexId::kInvalidValue)
        throw MeshBuildError("mesh too large for 32-bit ids");
    if (!data.removed_at.empty() && data.removed_at.size() != nt)
        throw MeshBuildError("removed_at has " + std::to_string(data.removed_at.size()) +
                             " entries for " + std::to_string(nt) + " tets");

    m.points_ = data.points;
    m.tet_vertices_.resize(4 * nt);
    m.removed_at_.assign(nt, kAlive);
    for (std::size_t t = 0; t < nt; ++t) {
        const auto& tv = data.tets[t];
        for (int i = 0; i < 4; ++i) {
            if (tv[i] >= nv)
                throw MeshBuildError("tet " + std::to_string(t) + ": vertex index " +
                                     std::to_string(tv[i]) + " out of range (" +
                                     std::to_string(nv) + " vertices)");
            for (int j = 0; j < i; ++j)
                if (tv[j] == tv[i])
                    throw MeshBuildError("tet " + std::to_string(t) + ": vertex " +
                                         std::to_string(tv[i]) + " repeated");
            m.tet_vertices_[4 * t + i] = VertexId(tv[i]);
        }
        if (!data.removed_at.empty() && data.removed_at[t] >= 0)
            m.removed_at_[t] = data.removed_at[t];
    }

    // Vertex -> tet incidence, CSR by counting sort.
    m.incidence_offsets_.assign(nv + 1, 0);
    for (VertexId v : m.tet_vertices_) ++m.incidence_offsets_[v.value() + 1];
    std::partial_sum(m.incidence_offsets_.begin(), m.incidence_offsets_.end(),
                     m.incidence_offsets_.begin());
    m.incidence_.resize(4 * nt);
    {
        std::vector<std::uint32_t> fill(m.incidence_offsets_.begin(),
                                        m.incidence_offsets_.end() - 1);
        for (std::size_t t = 0; t < nt; ++t)
            for (int i = 0; i < 4; ++i)
                m.incidence_[fill[m.tet_vertices_[4 * t + i].value()]++] =
                    TetId(static_cast<std::uint32_t>(t));
    }

    // Face matching: bucket every face by its smallest vertex, then pair equal faces inside
    // each (small) bucket. Linear in the number of faces.
    std::vector<std::uint32_t> bucket_offsets(nv + 1, 0);
    auto sorted_face = [&](std::size_t t, int f) {
        std::array<std::uint32_t, 3> fv{};
        for (int k = 0; k < 3; ++k) fv[k] = m.tet_vertices_[4 * t + kFaceVertices[f][k]].value();
        std::sort(fv.begin(), fv.end());
        return fv;
    };
    for (std::size_t t = 0; t < nt; ++t)
        for (int f = 0; f < 4; ++f) ++bucket_offsets[sorted_face(t, f)[0] + 1];
    std::partial_sum(bucket_offsets.begin(), bucket_offsets.end(), bucket_offsets.begin());
    // Default-initialised, not zeroed: every record is written below, and zeroing 12 bytes a
    // face first was a quarter of a 1M-tet build (a pass over fresh pages).
    const std::unique_ptr<FaceRecord[]> faces(new FaceRecord[4 * nt]);
    {
        std::vector<std::uint32_t> fill(bucket_offsets.begin(), bucket_offsets.end() - 1);
        for (std::size_t t = 0; t < nt; ++t)
            for (int f = 0; f < 4; ++f) {
                const auto fv = sorted_face(t, f);
                faces[fill[fv[0]]++] = {fv[1], fv[2], static_cast<std::uint32_t>(4 * t + f)};
            }
    }
    m.neighbors_.assign(4 * nt, kNoTet);
    for (std::size_t v = 0; v < nv; ++v) {
        FaceRecord* first = faces.get() + bucket_offsets[v];
        FaceRecord* last = faces.get() + bucket_offsets[v + 1];
        std::sort(first, last, [](const FaceRecord& x, const FaceRecord& y) {
            return x.b != y.b ? x.b < y.b : x.c != y.c ? x.c < y.c : x.half < y.half;
        });
        for (auto it = first; it != last;) {
            auto run = it + 1;
            while (run != last && run->b == it->b && run->c == it->c) ++run;
            const auto count = run - it;
            if (count > 2)
                throw MeshBuildError("face (" + std::to_string(v) + ", " + std::to_string(it->b) +
                                     ", " + std::to_string(it->c) + ") is shared by " +
                                     std::to_string(count) + " tets (first: tet " +
                                     std::to_string(it->half / 4) + ")");
            if (count == 2) {
                m.neighbors_[it->half] = TetId(it[1].half / 4);
                m.neighbors_[it[1].half] = TetId(it->half / 4);
            }
            it = run;
        }
    }

    m.vertex_surface_faces_.assign(nv, 0);
    for (std::size_t t = 0; t < nt; ++t) {
        const TetId id(static_cast<std::uint32_t>(t));
        if (!m.alive(id)) continue;
        ++m.alive_count_;
        for (int f = 0; f < 4; ++f)
            if (m.is_surface_face(id, f)) m.add_tet_surface(id, f, +1);
    }
    return m;
}

void TetMesh::add_tet_surface(TetId t, int face, int delta) {
    for (int k = 0; k < 3; ++k)
        vertex_surface_faces_[vertex(t, kFaceVertices[face][k]).value()] +=
            static_cast<std::uint32_t>(delta);
    surface_face_total_ += static_cast<std::size_t>(static_cast<std::ptrdiff_t>(delta));
}

bool TetMesh::is_surface_edge(Edge e) const {
    for (TetId t : incident_tets(e.a)) {
        if (!alive(t)) continue;
        const int ib = local_index(t, e.b);
        if (ib < 0) continue;
        const int ia = local_index(t, e.a);
        // The two faces of t that contain edge (a, b) are those opposite its other corners.
        for (int f = 0; f < 4; ++f)
            if (f != ia && f != ib && is_surface_face(t, f)) return true;
    }
    return false;
}

void TetMesh::remove(TetId t, std::int32_t step) {
    CAUTERY_ASSERT(alive(t), "remove() of a dead tet");
    CAUTERY_ASSERT(step >= 0, "removal step must be non-negative");
    // A face shared with an alive neighbour becomes a surface face of that neighbour; a surface
    // face of t disappears.
    for (int f = 0; f < 4; ++f) add_tet_surface(t, f, neighbor(t, f).valid() ? +1 : -1);
    removed_at_[t.value()] = step;
    --alive_count_;
}

void TetMesh::restore(TetId t) {
    CAUTERY_ASSERT(!alive(t), "restore() of an alive tet");
    for (int f = 0; f < 4; ++f) add_tet_surface(t, f, neighbor(t, f).valid() ? -1 : +1);
    removed_at_[t.value()] = kAlive;
    ++alive_count_;
}

MeshData TetMesh::to_data() const {
    MeshData d;
    d.points = points_;
    d.tets.resize(num_tets());
    for (std::size_t t = 0; t < num_tets(); ++t)
        for (int i = 0; i < 4; ++i) d.tets[t][i] = tet_vertices_[4 * t + i].value();
    d.removed_at = removed_at_;
    return d;
}

MeshData TetMesh::alive_data() const {
    MeshData d;
    std::vector<std::uint32_t> remap(num_vertices(), VertexId::kInvalidValue);
    for (std::size_t t = 0; t < num_tets(); ++t) {
        if (removed_at_[t] != kAlive) continue;
        std::array<std::uint32_t, 4> tv{};
        for (int i = 0; i < 4; ++i) {
            const std::uint32_t v = tet_vertices_[4 * t + i].value();
            if (remap[v] == VertexId::kInvalidValue) {
                remap[v] = static_cast<std::uint32_t>(d.points.size());
                d.points.push_back(points_[v]);
            }
            tv[i] = remap[v];
        }
        d.tets.push_back(tv);
    }
    return d;
}

}  // namespace cautery
