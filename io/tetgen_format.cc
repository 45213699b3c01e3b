// TetGen .node/.ele reader and writer. Line-oriented, like TetGen's own files.
#include "io/tetgen_format.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "io/mesh_fields.h"
#include "io/node_id_map.h"
#include "io/number_format.h"
#include "io/text_scanner.h"

namespace cautery {

namespace {

using io_detail::NodeIdMap;
using io_detail::quote;
using io_detail::Scanner;

using io_detail::kMaxPoints;

// Fails if `s` holds anything after the declared records.
void expect_no_more(Scanner& s, std::uint64_t declared, std::string_view items) {
    if (const auto tok = s.try_token())
        s.fail_here("unexpected " + quote(*tok) + " after the " + std::to_string(declared) + " " +
                    std::string(items) + " declared");
}

}  // namespace

ReadResult read_tetgen(std::string_view node_text, std::string_view ele_text,
                       const std::string& node_name, const std::string& ele_name) {
    ReadResult r;
    r.format = "tetgen";
    NodeIdMap ids;
    {
        Scanner s(node_text, node_name, true);
        const std::uint64_t np = s.count_token("point count");
        const std::int64_t dim = s.at_line_end() ? 3 : s.int_field("dimension");
        const std::uint64_t nattr = s.at_line_end() ? 0 : s.count_field("attribute count");
        const std::uint64_t nmark = s.at_line_end() ? 0 : s.count_field("boundary marker flag");
        s.end_line("the .node header");
        if (dim != 3)
            s.fail_here("dimension " + std::to_string(dim) + " is not supported (only 3)");
        if (nmark > 1) s.fail_here("boundary marker flag must be 0 or 1");
        if (np > kMaxPoints) s.fail_here("too many points (" + std::to_string(np) + ")");
        s.check_fits(np, 8, "point");
        r.mesh.points.reserve(s.reserve_cap(np, 8));
        for (std::uint64_t i = 0; i < np; ++i) {
            const std::int64_t id = s.int_token("point index");
            const std::size_t line = s.token_line();
            Point3 p;
            p.x = s.double_field("x coordinate");
            p.y = s.double_field("y coordinate");
            p.z = s.double_field("z coordinate");
            for (std::uint64_t k = 0; k < nattr; ++k) s.double_field("point attribute");
            if (nmark == 1) s.int_field("boundary marker");
            s.end_line("the point");
            if (!ids.add(id)) s.fail(line, "duplicate point index " + std::to_string(id));
            r.mesh.points.push_back(p);
        }
        expect_no_more(s, np, "points");
    }
    Scanner s(ele_text, ele_name, true);
    const std::uint64_t nt = s.count_token("tetrahedron count");
    const std::int64_t corners = s.at_line_end() ? 4 : s.int_field("nodes per tetrahedron");
    const std::uint64_t nattr = s.at_line_end() ? 0 : s.count_field("attribute count");
    s.end_line("the .ele header");
    if (corners != 4 && corners != 10)
        s.fail_here(std::to_string(corners) + " nodes per tetrahedron (expected 4 or 10)");
    s.check_fits(nt, 10, "tetrahedron");
    r.mesh.tets.reserve(s.reserve_cap(nt, 10));
    // The first attribute is TetGen's region attribute (-A): the label, if it is an integer.
    std::vector<double> regions;
    if (nattr > 0) regions.reserve(s.reserve_cap(nt, 10));
    for (std::uint64_t i = 0; i < nt; ++i) {
        const std::int64_t id = s.int_token("tetrahedron index");
        std::array<std::uint32_t, 4> tet{};
        for (std::int64_t k = 0; k < corners; ++k) {
            const std::int64_t node = s.int_field("node index");
            const auto index = ids.find(node);
            if (!index)
                s.fail_here("tetrahedron " + std::to_string(id) + " references unknown node " +
                            std::to_string(node));
            if (k < 4) tet[static_cast<std::size_t>(k)] = *index;
        }
        for (std::uint64_t k = 0; k < nattr; ++k) {
            const double a = s.double_field("tetrahedron attribute");
            if (k == 0) regions.push_back(a);
        }
        s.end_line("the tetrahedron");
        r.mesh.tets.push_back(tet);
    }
    expect_no_more(s, nt, "tetrahedra");
    if (corners == 10) r.higher_order_tets = r.mesh.tets.size();
    const bool integral = std::all_of(regions.begin(), regions.end(), [](double a) {
        return a == std::trunc(a) && a >= std::numeric_limits<std::int32_t>::min() &&
               a <= std::numeric_limits<std::int32_t>::max();
    });
    if (integral) {
        r.mesh.labels.assign(regions.begin(), regions.end());
        io_detail::none_if_all_zero(r.mesh.labels);
    }
    return r;
}

TetgenText to_tetgen(const MeshData& mesh) {
    io_detail::check_writable(mesh);
    TetgenText t;
    t.node.reserve(32 + mesh.points.size() * 64);
    io_detail::append_int(t.node, static_cast<std::int64_t>(mesh.points.size()));
    t.node += " 3 0 0\n";
    for (std::size_t i = 0; i < mesh.points.size(); ++i) {
        io_detail::append_int(t.node, static_cast<std::int64_t>(i + 1));
        for (const double c : {mesh.points[i].x, mesh.points[i].y, mesh.points[i].z}) {
            t.node += ' ';
            io_detail::append_double(t.node, c);
        }
        t.node += '\n';
    }
    const MeshData alive = io_detail::alive_part(mesh);
    const auto& tets = alive.tets;
    const bool labels = !alive.labels.empty();
    t.ele.reserve(32 + tets.size() * 48);
    io_detail::append_int(t.ele, static_cast<std::int64_t>(tets.size()));
    t.ele += labels ? " 4 1\n" : " 4 0\n";
    for (std::size_t i = 0; i < tets.size(); ++i) {
        io_detail::append_int(t.ele, static_cast<std::int64_t>(i + 1));
        for (const std::uint32_t v : tets[i]) {
            t.ele += ' ';
            io_detail::append_int(t.ele, static_cast<std::int64_t>(v) + 1);
        }
        if (labels) {
            t.ele += ' ';
            io_detail::append_int(t.ele, alive.labels[i]);
        }
        t.ele += '\n';
    }
    return t;
}

}  // namespace cautery
