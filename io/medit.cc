// MEDIT .mesh reader and writer. Free-format: keywords and numbers are tokens, line breaks
// do not matter; vertices are numbered 1..n in file order.
#include "io/medit.h"

#include <array>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "io/mesh_fields.h"
#include "io/number_format.h"
#include "io/text_scanner.h"

namespace cautery {

namespace {

using io_detail::iequals;
using io_detail::quote;
using io_detail::Scanner;

using io_detail::kMaxPoints;

struct Kind {
    std::string_view keyword;
    int values;  // integers per entry (element kinds: vertices + reference)
};

// Element kinds other than tetrahedra: counted as skipped elements.
constexpr std::array<Kind, 10> kElements = {{{"Edges", 3},
                                             {"Triangles", 4},
                                             {"Quadrilaterals", 5},
                                             {"Pyramids", 6},
                                             {"Prisms", 7},
                                             {"Hexahedra", 9},
                                             {"EdgesP2", 4},
                                             {"TrianglesP2", 7},
                                             {"QuadrilateralsQ2", 10},
                                             {"HexahedraQ2", 28}}};

// Lists of integers that are not elements.
constexpr std::array<Kind, 11> kIndexLists = {{{"Corners", 1},
                                               {"RequiredVertices", 1},
                                               {"Ridges", 1},
                                               {"RequiredEdges", 1},
                                               {"RequiredTriangles", 1},
                                               {"RequiredQuadrilaterals", 1},
                                               {"RequiredTetrahedra", 1},
                                               {"NormalAtVertices", 2},
                                               {"TangentAtVertices", 2},
                                               {"NormalAtTriangleVertices", 3},
                                               {"NormalAtQuadrilateralVertices", 3}}};

// Lists of real vectors.
constexpr std::array<Kind, 2> kRealLists = {{{"Normals", 3}, {"Tangents", 3}}};

template <std::size_t N>
const Kind* find_kind(const std::array<Kind, N>& kinds, std::string_view kw) {
    for (const Kind& k : kinds)
        if (iequals(k.keyword, kw)) return &k;
    return nullptr;
}

struct RawTet {
    std::array<std::int64_t, 4> v;
    std::int32_t ref;
    std::size_t line;
};

}  // namespace

ReadResult read_medit(std::string_view text, const std::string& name) {
    Scanner s(text, name, true);
    ReadResult r;
    r.format = "medit";
    bool have_vertices = false, have_tets = false, have_p2_tets = false;
    std::vector<RawTet> raw;
    for (;;) {
        const auto tok = s.try_token();
        if (!tok) s.fail(s.last_line(), "missing End keyword");
        const std::string_view kw = *tok;
        if (iequals(kw, "End")) break;
        if (iequals(kw, "MeshVersionFormatted")) {
            const std::int64_t v = s.int_token("mesh version");
            if (v < 1 || v > 4) s.fail_here("unsupported mesh version " + std::to_string(v));
        } else if (iequals(kw, "Dimension")) {
            const std::int64_t d = s.int_token("dimension");
            if (d != 3)
                s.fail_here("only 3-D meshes are supported (Dimension " + std::to_string(d) + ")");
        } else if (iequals(kw, "Vertices")) {
            if (have_vertices) s.fail_here("second Vertices section");
            have_vertices = true;
            const std::uint64_t n = s.count_token("vertex count");
            if (n > kMaxPoints) s.fail_here("too many vertices (" + std::to_string(n) + ")");
            s.check_fits(n, 8, "vertex");
            r.mesh.points.reserve(s.reserve_cap(n, 8));
            for (std::uint64_t i = 0; i < n; ++i) {
                Point3 p;
                p.x = s.double_token("x coordinate");
                p.y = s.double_token("y coordinate");
                p.z = s.double_token("z coordinate");
                s.int_token("vertex reference");
                r.mesh.points.push_back(p);
            }
        } else if (iequals(kw, "Tetrahedra") || iequals(kw, "TetrahedraP2")) {
            // P2 tets: 4 corners, then 6 edge midpoints, then the reference.
            const bool p2 = iequals(kw, "TetrahedraP2");
            bool& seen = p2 ? have_p2_tets : have_tets;
            if (seen) s.fail_here("second " + std::string(kw) + " section");
            seen = true;
            const std::uint64_t n = s.count_token("tetrahedron count");
            s.check_fits(n, p2 ? 22 : 10, "tetrahedron");
            raw.reserve(raw.size() + s.reserve_cap(n, p2 ? 22 : 10));
            for (std::uint64_t i = 0; i < n; ++i) {
                RawTet t{};
                for (std::size_t k = 0; k < 4; ++k) {
                    t.v[k] = s.int_token("vertex index");
                    if (k == 0) t.line = s.token_line();
                }
                if (p2)
                    for (int k = 0; k < 6; ++k) s.int_token("edge midpoint vertex index");
                t.ref = s.int32_token("tetrahedron reference");
                raw.push_back(t);
            }
            if (p2) r.higher_order_tets += n;
        } else if (const Kind* e = find_kind(kElements, kw)) {
            const std::uint64_t n = s.count_token(std::string(e->keyword) + " count");
            s.check_fits(n, 2 * static_cast<std::size_t>(e->values), e->keyword);
            for (std::uint64_t i = 0; i < n; ++i)
                for (int k = 0; k < e->values; ++k) s.int_token(e->keyword);
            r.skipped_elements += n;
        } else if (const Kind* l = find_kind(kIndexLists, kw)) {
            const std::uint64_t n = s.count_token(std::string(l->keyword) + " count");
            s.check_fits(n, 2 * static_cast<std::size_t>(l->values), l->keyword);
            for (std::uint64_t i = 0; i < n; ++i)
                for (int k = 0; k < l->values; ++k) s.int_token(l->keyword);
        } else if (const Kind* v = find_kind(kRealLists, kw)) {
            const std::uint64_t n = s.count_token(std::string(v->keyword) + " count");
            s.check_fits(n, 2 * static_cast<std::size_t>(v->values), v->keyword);
            for (std::uint64_t i = 0; i < n; ++i)
                for (int k = 0; k < v->values; ++k) s.double_token(v->keyword);
        } else {
            s.fail_here("unknown keyword " + quote(kw));
        }
    }
    if (!have_vertices) s.fail(s.token_line(), "missing Vertices section");
    const std::uint64_t nv = r.mesh.points.size();
    r.mesh.tets.reserve(raw.size());
    r.mesh.labels.reserve(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) {
        std::array<std::uint32_t, 4> tet{};
        for (std::size_t k = 0; k < 4; ++k) {
            const std::int64_t v = raw[i].v[k];
            if (v < 1 || static_cast<std::uint64_t>(v) > nv)
                s.fail(raw[i].line, "tetrahedron " + std::to_string(i + 1) +
                                        " references unknown vertex " + std::to_string(v) +
                                        " (there are " + std::to_string(nv) + ")");
            tet[k] = static_cast<std::uint32_t>(v - 1);
        }
        r.mesh.tets.push_back(tet);
        r.mesh.labels.push_back(raw[i].ref);
    }
    io_detail::none_if_all_zero(r.mesh.labels);
    return r;
}

std::string to_medit(const MeshData& mesh) {
    io_detail::check_writable(mesh);
    const MeshData alive = io_detail::alive_part(mesh);
    const auto& tets = alive.tets;
    std::string out;
    out.reserve(128 + mesh.points.size() * 64 + tets.size() * 48);
    out += "MeshVersionFormatted 2\nDimension 3\nVertices\n";
    io_detail::append_int(out, static_cast<std::int64_t>(mesh.points.size()));
    out += '\n';
    for (const Point3& p : mesh.points) {
        for (const double c : {p.x, p.y, p.z}) {
            io_detail::append_double(out, c);
            out += ' ';
        }
        out += "0\n";
    }
    out += "Tetrahedra\n";
    io_detail::append_int(out, static_cast<std::int64_t>(tets.size()));
    out += '\n';
    for (std::size_t t = 0; t < tets.size(); ++t) {
        for (const std::uint32_t v : tets[t]) {
            io_detail::append_int(out, static_cast<std::int64_t>(v) + 1);
            out += ' ';
        }
        io_detail::append_int(out, io_detail::entry_or(alive.labels, t));
        out += '\n';
    }
    out += "End\n";
    return out;
}

}  // namespace cautery
