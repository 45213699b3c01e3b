// Gmsh reader (legacy, 2.x, 4.1 ASCII) and Gmsh 2.2 writer. Line-oriented: every node and
// element is one line, as Gmsh writes them, so a missing or extra field is caught where it is.
#include "io/gmsh.h"

#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <utility>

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
constexpr std::size_t kMinNodeBytes = 8;     // "1 0 0 0\n"
constexpr std::size_t kMinElementBytes = 8;  // "1 15 0 1\n" and the like
constexpr std::size_t kMinTetBytes = 14;     // "1 4 0 1 2 3 4\n"
constexpr int kGmshTet = 4;

// The nodes of a Gmsh tetrahedron element type (4, or a higher-order one whose first 4 nodes
// are its corners), or 0 for any other element.
std::uint64_t tet_nodes(std::int64_t type) {
    switch (type) {
        case kGmshTet: return 4;
        case 11: return 10;
        case 29: return 20;
        case 30: return 35;
        case 31: return 56;
        default: return 0;
    }
}

enum class Version { kNone, kV2, kV41 };

class GmshReader {
   public:
    GmshReader(std::string_view text, const std::string& name) : s_(text, name) {}

    ReadResult run() {
        while (!s_.at_end()) {
            const std::string_view tok = s_.token("section");
            const std::size_t line = s_.token_line();
            if (tok.empty() || tok.front() != '$')
                s_.fail_here("expected a section header like $Nodes, found " + quote(tok));
            s_.end_line(tok);
            if (tok == "$MeshFormat") {
                if (version_ != Version::kNone) s_.fail(line, "second $MeshFormat section");
                mesh_format();
            } else if (tok == "$NOD" || tok == "$Nodes") {
                const bool legacy = tok == "$NOD";
                if (have_nodes_) s_.fail(line, "second node section " + std::string(tok));
                if (!legacy && version_ == Version::kNone)
                    s_.fail(line, "missing $MeshFormat before $Nodes");
                have_nodes_ = true;
                legacy_ = legacy;
                if (version_ == Version::kV41 && !legacy)
                    nodes_v41();
                else
                    nodes_v2(legacy);
            } else if (tok == "$Entities" && version_ == Version::kV41) {
                entities_v41();
            } else if (tok == "$ELM" || tok == "$Elements") {
                const bool legacy = tok == "$ELM";
                if (have_elements_) s_.fail(line, "second element section " + std::string(tok));
                if (!have_nodes_) s_.fail(line, std::string(tok) + " before the node section");
                have_elements_ = true;
                if (version_ == Version::kV41 && !legacy)
                    elements_v41();
                else
                    elements_v2(legacy);
            } else {
                skip_section(tok, line);
            }
        }
        if (!have_nodes_) s_.fail(s_.last_line(), "missing $Nodes section");
        if (!have_elements_)
            s_.fail(s_.last_line(), legacy_ ? "missing $ELM section" : "missing $Elements section");
        io_detail::none_if_all_zero(r_.mesh.labels);
        io_detail::none_if_all_zero(r_.mesh.entities);
        r_.format = legacy_ ? "gmsh-legacy" : version_ == Version::kV41 ? "gmsh-4.1" : "gmsh-2.2";
        return std::move(r_);
    }

   private:
    void mesh_format() {
        const std::string_view vtok = s_.token("format version");
        const double version = s_.parse_double(vtok, "format version");
        const std::int64_t file_type = s_.int_field("file type");
        s_.int_field("data size");
        s_.end_line("data size");
        if (file_type != 0)
            s_.fail_here("binary .msh files are not supported (file type " +
                         std::to_string(file_type) + ")");
        if (version >= 2 && version < 3)
            version_ = Version::kV2;
        else if (version >= 4.1 && version < 5)
            version_ = Version::kV41;
        else
            s_.fail_here("unsupported Gmsh format version " + quote(vtok) +
                         " (supported: legacy, 2.x, 4.1)");
        expect_end("$EndMeshFormat", "the format line");
    }

    // The first token of a record; a '$' there means the section ended too early.
    std::string_view record(std::string_view what, std::uint64_t done, std::uint64_t declared,
                            std::string_view items) {
        const std::string_view tok = s_.token(what);
        if (!tok.empty() && tok.front() == '$')
            s_.fail_here(std::string(tok) + " after " + std::to_string(done) + " " +
                         std::string(items) + ", but " + std::to_string(declared) +
                         " were declared");
        return tok;
    }

    void expect_end(std::string_view end, std::string_view after) {
        const auto tok = s_.try_token();
        if (!tok) s_.fail_eof(end);
        if (*tok != end)
            s_.fail_here("expected " + std::string(end) + " after " + std::string(after) +
                         ", found " + quote(*tok));
        s_.end_line(end);
    }

    void skip_section(std::string_view header, std::size_t line) {
        const std::string end_a = "$End" + std::string(header.substr(1));
        while (true) {
            const auto tok = s_.try_token();
            if (!tok)
                s_.fail(line,
                        "section " + std::string(header) + " is not closed (no " + end_a + ")");
            const bool end = io_detail::iequals(*tok, end_a);
            s_.skip_line();
            if (end) return;
        }
    }

    void add_node(std::int64_t id, std::size_t line) {
        if (id <= 0) s_.fail(line, "node id " + std::to_string(id) + " must be positive");
        if (ids_.size() >= kMaxPoints) s_.fail(line, "too many nodes");
        if (!ids_.add(id)) s_.fail(line, "duplicate node id " + std::to_string(id));
    }

    std::uint32_t node_ref(std::int64_t element_id) {
        const std::int64_t id = s_.int_field("node id");
        const auto index = ids_.find(id);
        if (!index)
            s_.fail_here("element " + std::to_string(element_id) + " references unknown node " +
                         std::to_string(id));
        return *index;
    }

    // The nodes of a tet element of `nodes` nodes (its corners first), with its tags.
    void read_tet(std::int64_t element_id, std::uint64_t nodes, std::int32_t physical,
                  std::int32_t elementary) {
        std::array<std::uint32_t, 4> tet{};
        for (auto& v : tet) v = node_ref(element_id);
        for (std::uint64_t k = 4; k < nodes; ++k) node_ref(element_id);
        r_.mesh.tets.push_back(tet);
        r_.mesh.labels.push_back(physical);
        r_.mesh.entities.push_back(elementary);
        if (nodes > 4) ++r_.higher_order_tets;
    }

    Point3 coordinates(bool first_is_token) {
        Point3 p;
        p.x = first_is_token ? s_.double_token("x coordinate") : s_.double_field("x coordinate");
        p.y = s_.double_field("y coordinate");
        p.z = s_.double_field("z coordinate");
        return p;
    }

    std::uint64_t count_line(std::string_view what) {
        const std::uint64_t n = s_.count_token(what);
        s_.end_line(what);
        return n;
    }

    void nodes_v2(bool legacy) {
        const std::string_view end = legacy ? "$ENDNOD" : "$EndNodes";
        const std::uint64_t count = count_line("node count");
        s_.check_fits(count, kMinNodeBytes, "node");
        r_.mesh.points.reserve(s_.reserve_cap(count, kMinNodeBytes));
        for (std::uint64_t i = 0; i < count; ++i) {
            const std::int64_t id = s_.parse_int(record("node id", i, count, "nodes"), "node id");
            const std::size_t line = s_.token_line();
            const Point3 p = coordinates(false);
            s_.end_line("node coordinates");
            add_node(id, line);
            r_.mesh.points.push_back(p);
        }
        expect_end(end, std::to_string(count) + " nodes");
    }

    void elements_v2(bool legacy) {
        const std::string_view end = legacy ? "$ENDELM" : "$EndElements";
        const std::uint64_t count = count_line("element count");
        s_.check_fits(count, kMinElementBytes, "element");
        r_.mesh.tets.reserve(s_.reserve_cap(count, kMinTetBytes));
        for (std::uint64_t i = 0; i < count; ++i) {
            const std::int64_t id =
                s_.parse_int(record("element id", i, count, "elements"), "element id");
            const std::size_t line = s_.token_line();
            const std::int64_t type = s_.int_field("element type");
            const std::uint64_t tet = tet_nodes(type);
            if (legacy) {
                const std::int32_t physical = s_.int32_field("physical region");
                const std::int32_t elementary = s_.int32_field("elementary region");
                const std::uint64_t nodes = s_.count_field("node count");
                if (tet != 0) {
                    if (nodes != tet)
                        s_.fail(line, "tetrahedron " + std::to_string(id) + " (type " +
                                          std::to_string(type) + ") has " + std::to_string(nodes) +
                                          " nodes, expected " + std::to_string(tet));
                    read_tet(id, tet, physical, elementary);
                } else {
                    for (std::uint64_t k = 0; k < nodes; ++k) s_.int_field("node id");
                    ++r_.skipped_elements;
                }
                s_.end_line("element nodes");
            } else if (tet != 0) {
                // Tags: the physical group, the elementary entity, then partitions.
                const std::uint64_t tags = s_.count_field("tag count");
                std::int32_t physical = 0, elementary = 0;
                for (std::uint64_t k = 0; k < tags; ++k) {
                    const std::int32_t v = s_.int32_field("tag");
                    if (k == 0) physical = v;
                    if (k == 1) elementary = v;
                }
                read_tet(id, tet, physical, elementary);
                s_.end_line("tetrahedron nodes");
            } else {
                s_.skip_line();
                ++r_.skipped_elements;
            }
        }
        expect_end(end, std::to_string(count) + " elements");
    }

    // $Entities: the physical groups of each volume (points, curves and surfaces are skipped).
    void entities_v41() {
        std::uint64_t counts[4];
        counts[0] = s_.count_token("point entity count");
        for (int d = 1; d < 4; ++d) counts[d] = s_.count_field("entity count");
        s_.end_line("entity counts");
        for (int d = 0; d < 4; ++d) {
            s_.check_fits(counts[d], 8, "entity");
            for (std::uint64_t i = 0; i < counts[d]; ++i) {
                const std::int32_t tag =
                    s_.parse_int32(record("entity tag", i, counts[d], "entities"), "entity tag");
                if (d < 3) {
                    s_.skip_line();
                    continue;
                }
                for (int k = 0; k < 6; ++k) s_.double_field("bounding box");
                const std::uint64_t nphys = s_.count_field("physical tag count");
                std::int32_t physical = 0;
                for (std::uint64_t k = 0; k < nphys; ++k) {
                    const std::int32_t v = s_.int32_field("physical tag");
                    if (k == 0) physical = v;
                }
                s_.skip_line();  // the bounding surfaces
                volume_physical_[tag] = physical;
            }
        }
        expect_end("$EndEntities", "the last entity");
    }

    void nodes_v41() {
        const std::uint64_t blocks = s_.count_token("entity block count");
        const std::uint64_t total = s_.count_field("node count");
        s_.int_field("minimum node tag");
        s_.int_field("maximum node tag");
        s_.end_line("node section header");
        s_.check_fits(blocks, kMinNodeBytes, "node entity block");
        s_.check_fits(total, kMinNodeBytes, "node");
        r_.mesh.points.reserve(s_.reserve_cap(total, kMinNodeBytes));
        std::uint64_t got = 0;
        for (std::uint64_t b = 0; b < blocks; ++b) {
            const std::int64_t dim = s_.parse_int(
                record("entity dimension", b, blocks, "entity blocks"), "entity dimension");
            if (dim < 0 || dim > 3) s_.fail_here("bad entity dimension " + std::to_string(dim));
            s_.int_field("entity tag");
            const std::int64_t parametric = s_.int_field("parametric flag");
            if (parametric != 0 && parametric != 1)
                s_.fail_here("bad parametric flag " + std::to_string(parametric));
            const std::uint64_t n = s_.count_field("block node count");
            s_.end_line("node block header");
            if (n > total - got)
                s_.fail_here("node blocks hold more than the " + std::to_string(total) +
                             " nodes declared");
            for (std::uint64_t j = 0; j < n; ++j) {
                const std::int64_t tag =
                    s_.parse_int(record("node tag", j, n, "node tags"), "node tag");
                const std::size_t line = s_.token_line();
                s_.end_line("node tag");
                add_node(tag, line);
            }
            for (std::uint64_t j = 0; j < n; ++j) {
                Point3 p;
                p.x = s_.parse_double(record("x coordinate", j, n, "node coordinates"),
                                      "x coordinate");
                p.y = s_.double_field("y coordinate");
                p.z = s_.double_field("z coordinate");
                if (parametric == 1)
                    for (std::int64_t d = 0; d < dim; ++d) s_.double_field("parametric coordinate");
                s_.end_line("node coordinates");
                r_.mesh.points.push_back(p);
            }
            got += n;
        }
        check_total(got, total, "$EndNodes", "nodes");
    }

    // After the last block: the block sizes must add up to the header's total.
    void check_total(std::uint64_t got, std::uint64_t total, std::string_view end,
                     std::string_view items) {
        const auto tok = s_.try_token();
        if (!tok) s_.fail_eof(end);
        if (*tok != end)
            s_.fail_here("expected " + std::string(end) + " after the last entity block, found " +
                         quote(*tok));
        if (got != total)
            s_.fail_here("entity blocks hold " + std::to_string(got) + " " + std::string(items) +
                         ", but the header declares " + std::to_string(total));
        s_.end_line(end);
    }

    void elements_v41() {
        const std::uint64_t blocks = s_.count_token("entity block count");
        const std::uint64_t total = s_.count_field("element count");
        s_.int_field("minimum element tag");
        s_.int_field("maximum element tag");
        s_.end_line("element section header");
        s_.check_fits(blocks, kMinElementBytes, "element entity block");
        s_.check_fits(total, kMinElementBytes / 2, "element");
        std::uint64_t got = 0;
        for (std::uint64_t b = 0; b < blocks; ++b) {
            const std::int64_t dim = s_.parse_int(
                record("entity dimension", b, blocks, "entity blocks"), "entity dimension");
            if (dim < 0 || dim > 3) s_.fail_here("bad entity dimension " + std::to_string(dim));
            const std::int32_t entity = s_.int32_field("entity tag");
            const std::int64_t type = s_.int_field("element type");
            const std::uint64_t n = s_.count_field("block element count");
            s_.end_line("element block header");
            if (n > total - got)
                s_.fail_here("element blocks hold more than the " + std::to_string(total) +
                             " elements declared");
            const std::uint64_t tet = tet_nodes(type);
            if (tet != 0) r_.mesh.tets.reserve(r_.mesh.tets.size() + s_.reserve_cap(n, 10));
            // A volume's first physical group is the label of its tets (0 for none).
            const auto it = volume_physical_.find(entity);
            const std::int32_t physical = it == volume_physical_.end() ? 0 : it->second;
            for (std::uint64_t j = 0; j < n; ++j) {
                const std::int64_t tag =
                    s_.parse_int(record("element tag", j, n, "elements"), "element tag");
                if (tet != 0) {
                    read_tet(tag, tet, physical, entity);
                    s_.end_line("tetrahedron nodes");
                } else {
                    s_.skip_line();
                    ++r_.skipped_elements;
                }
            }
            got += n;
        }
        check_total(got, total, "$EndElements", "elements");
    }

    Scanner s_;
    ReadResult r_;
    NodeIdMap ids_;
    std::map<std::int32_t, std::int32_t> volume_physical_;  // volume entity -> physical group
    Version version_ = Version::kNone;
    bool have_nodes_ = false;
    bool have_elements_ = false;
    bool legacy_ = false;
};

}  // namespace

std::pair<std::int32_t, std::int32_t> gmsh_tags(const MeshData& mesh, std::size_t t) {
    const std::int32_t physical = io_detail::entry_or(mesh.labels, t);
    // Gmsh ties physical groups to elementary entities: without entities of its own, a label
    // is its own entity, so that Gmsh reading the file keeps the regions apart.
    const std::int32_t elementary = mesh.entities.empty() ? physical : mesh.entities[t];
    return {physical, elementary};
}

ReadResult read_gmsh(std::string_view text, const std::string& name) {
    return GmshReader(text, name).run();
}

std::string to_gmsh(const MeshData& mesh) {
    io_detail::check_writable(mesh);
    const MeshData alive = io_detail::alive_part(mesh);
    const auto& tets = alive.tets;
    std::string out;
    out.reserve(64 + mesh.points.size() * 64 + tets.size() * 48);
    out += "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n";
    io_detail::append_int(out, static_cast<std::int64_t>(mesh.points.size()));
    out += '\n';
    for (std::size_t i = 0; i < mesh.points.size(); ++i) {
        const Point3& p = mesh.points[i];
        io_detail::append_int(out, static_cast<std::int64_t>(i + 1));
        for (const double c : {p.x, p.y, p.z}) {
            out += ' ';
            io_detail::append_double(out, c);
        }
        out += '\n';
    }
    out += "$EndNodes\n$Elements\n";
    io_detail::append_int(out, static_cast<std::int64_t>(tets.size()));
    out += '\n';
    for (std::size_t t = 0; t < tets.size(); ++t) {
        const auto [physical, elementary] = gmsh_tags(alive, t);
        io_detail::append_int(out, static_cast<std::int64_t>(t + 1));
        out += " 4 2 ";
        io_detail::append_int(out, physical);
        out += ' ';
        io_detail::append_int(out, elementary);
        for (const std::uint32_t v : tets[t]) {
            out += ' ';
            io_detail::append_int(out, static_cast<std::int64_t>(v) + 1);
        }
        out += '\n';
    }
    out += "$EndElements\n";
    return out;
}

}  // namespace cautery
