// Readers take the node numbering of files other writers write: TetGen .node/.ele numbered from
// any first index (TetGen's -z gives 0, its default 1), Gmsh node tags with gaps and in any
// order. The files are written here, from a mesh, in those numberings (our own writers always
// number 1..n, which a reader assuming that would pass); read back, they must give the mesh with
// its points in file order and its tets in the same places.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <string>
#include <vector>

#include "io/gmsh.h"
#include "io/tetgen_format.h"
#include "props/generators.h"
#include "props/prop_runner.h"

namespace cautery::props {
namespace {

struct Numbering {
    std::vector<std::int64_t> id;      //!< the file's number of each point
    std::vector<std::uint32_t> order;  //!< the points in file order
};

//! Numbers from `first`, `step` apart (step > 1 leaves gaps), listed in a shuffled order when
//! `shuffle` (Gmsh allows it; TetGen lists points by number).
Numbering numbering(std::size_t n, std::int64_t first, std::int64_t step, bool shuffle) {
    Numbering out;
    out.id.resize(n);
    for (std::size_t i = 0; i < n; ++i) out.id[i] = first + static_cast<std::int64_t>(i) * step;
    out.order.resize(n);
    std::iota(out.order.begin(), out.order.end(), 0u);
    if (shuffle && n > 1) {
        // A fixed, seeded shuffle drawn by the property.
        for (std::size_t i = n - 1; i > 0; --i)
            std::swap(out.order[i], out.order[*rc::gen::inRange<std::size_t>(0, i + 1)]);
    }
    return out;
}

// Appends the points in file order: "id x y z" lines. (Strings are built by appending: GCC 12
// warns, -Wrestrict, about "literal" + std::string temporaries.)
void append_points(std::string& s, const MeshData& m, const Numbering& num) {
    char buf[96];
    for (std::uint32_t v : num.order) {
        std::snprintf(buf, sizeof buf, " %.17g %.17g %.17g\n", m.points[v].x, m.points[v].y,
                      m.points[v].z);
        s += std::to_string(num.id[v]);
        s += buf;
    }
}

void append_corners(std::string& s, const std::array<std::uint32_t, 4>& tet, const Numbering& num) {
    for (std::uint32_t v : tet) {
        s += ' ';
        s += std::to_string(num.id[v]);
    }
    s += '\n';
}

std::string tetgen_node(const MeshData& m, const Numbering& num) {
    std::string s = std::to_string(m.points.size());
    s += " 3 0 0\n";
    append_points(s, m, num);
    return s;
}

std::string tetgen_ele(const MeshData& m, const Numbering& num, std::int64_t first_tet) {
    std::string s = std::to_string(m.tets.size());
    s += " 4 0\n";
    for (std::size_t t = 0; t < m.tets.size(); ++t) {
        s += std::to_string(first_tet + static_cast<std::int64_t>(t));
        append_corners(s, m.tets[t], num);
    }
    return s;
}

std::string gmsh22(const MeshData& m, const Numbering& num) {
    std::string s = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n";
    s += std::to_string(m.points.size());
    s += '\n';
    append_points(s, m, num);
    s += "$EndNodes\n$Elements\n";
    s += std::to_string(m.tets.size());
    s += '\n';
    for (std::size_t t = 0; t < m.tets.size(); ++t) {
        s += std::to_string(t + 1);
        s += " 4 2 1 1";
        append_corners(s, m.tets[t], num);
    }
    s += "$EndElements\n";
    return s;
}

//! The mesh a reader should give: points in file order, tets renumbered to match.
MeshData in_file_order(const MeshData& m, const Numbering& num) {
    MeshData want;
    std::vector<std::uint32_t> index(m.points.size());
    for (std::uint32_t k = 0; k < num.order.size(); ++k) {
        index[num.order[k]] = k;
        want.points.push_back(m.points[num.order[k]]);
    }
    for (const auto& t : m.tets)
        want.tets.push_back({index[t[0]], index[t[1]], index[t[2]], index[t[3]]});
    return want;
}

CAUTERY_PROP(Readers, AnyNodeNumbering, 40, ()) {
    const MeshSpec spec = *gen_mesh_spec().as("mesh");
    const MeshData& m = *base_mesh(spec);
    const auto first = *rc::gen::element<std::int64_t>(0, 1, 2, 7, 1000000007).as("first id");
    const auto step = *rc::gen::element<std::int64_t>(1, 1, 2, 3).as("id step");
    const bool shuffle = *rc::gen::arbitrary<bool>().as("Gmsh nodes shuffled");
    std::string what = "first ";
    what += std::to_string(first);
    what += ", step ";
    what += std::to_string(step);
    count("numbering", what);

    auto expect = [&](const ReadResult& got, const MeshData& want, const char* format) {
        if (got.mesh.points == want.points && got.mesh.tets == want.tets) return;
        std::string msg = format;
        msg += " of ";
        msg += to_code(spec);
        msg += ", numbered ";
        msg += what;
        msg += ", reads back another mesh (";
        msg += std::to_string(got.mesh.tets.size());
        msg += " tets, ";
        msg += std::to_string(got.mesh.points.size());
        msg += " points)";
        throw CheckFailure(msg);
    };
    const Numbering listed = numbering(m.points.size(), first, step, false);
    expect(read_tetgen(tetgen_node(m, listed), tetgen_ele(m, listed, first), "state.node",
                       "state.ele"),
           in_file_order(m, listed), "TetGen .node/.ele");
    const Numbering tags =
        numbering(m.points.size(), std::max<std::int64_t>(first, 1), step, shuffle);
    expect(read_gmsh(gmsh22(m, tags), "state.msh"), in_file_order(m, tags), "Gmsh 2.2");
}

}  // namespace
}  // namespace cautery::props
