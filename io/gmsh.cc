// Gmsh reader (legacy, 2.x, 4.1 ASCII) and Gmsh 2.2 writer. Line-oriented: every node and
// element is one line, as Gmsh writes them, so a missing or extra field is caught where it is.
#include "io/gmsh.h"

#include <array>
#include <cstdint>
#include <limits>

#include "io/node_id_map.h"
#include "io/number_format.h"
#include "io/text_scanner.h"

namespace cautery {

namespace {

using io_detail::NodeIdMap;
using io_detail::quote;
using io_detail::Scanner;

constexpr std::uint64_t kMaxPoints = std::numeric_limits<std::uint32_t>::max();
constexpr std::size_t kMinNodeBytes = 8;     // "1 0 0 0\n"
constexpr std::size_t kMinElementBytes = 8;  // "1 15 0 1\n" and the like
constexpr std::size_t kMinTetBytes = 14;     // "1 4 0 1 2 3 4\n"
constexpr int kGmshTet = 4;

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

    void read_tet(std::int64_t element_id) {
        std::array<std::uint32_t, 4> tet{};
        for (auto& v : tet) v = node_ref(element_id);
        r_.mesh.tets.push_back(tet);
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
            if (legacy) {
                s_.int_field("physical region");
                s_.int_field("elementary region");
                const std::uint64_t nodes = s_.count_field("node count");
                if (type == kGmshTet) {
                    if (nodes != 4)
                        s_.fail(line, "tetrahedron " + std::to_string(id) + " has " +
                                          std::to_string(nodes) + " nodes, expected 4");
                    read_tet(id);
                } else {
                    for (std::uint64_t k = 0; k < nodes; ++k) s_.int_field("node id");
                    ++r_.skipped_elements;
                }
                s_.end_line("element nodes");
            } else if (type == kGmshTet) {
                const std::uint64_t tags = s_.count_field("tag count");
                for (std::uint64_t k = 0; k < tags; ++k) s_.int_field("tag");
                read_tet(id);
                s_.end_line("tetrahedron nodes");
            } else {
                s_.skip_line();
                ++r_.skipped_elements;
            }
        }
        expect_end(end, std::to_string(count) + " elements");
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
            s_.int_field("entity tag");
            const std::int64_t type = s_.int_field("element type");
            const std::uint64_t n = s_.count_field("block element count");
            s_.end_line("element block header");
            if (n > total - got)
                s_.fail_here("element blocks hold more than the " + std::to_string(total) +
                             " elements declared");
            if (type == kGmshTet) r_.mesh.tets.reserve(r_.mesh.tets.size() + s_.reserve_cap(n, 10));
            for (std::uint64_t j = 0; j < n; ++j) {
                const std::int64_t tag =
                    s_.parse_int(record("element tag", j, n, "elements"), "element tag");
                if (type == kGmshTet) {
                    read_tet(tag);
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
    Version version_ = Version::kNone;
    bool have_nodes_ = false;
    bool have_elements_ = false;
    bool legacy_ = false;
};

}  // namespace

ReadResult read_gmsh(std::string_view text, const std::string& name) {
    return GmshReader(text, name).run();
}

std::string to_gmsh(const MeshData& mesh) {
    io_detail::check_writable(mesh);
    const auto tets = io_detail::alive_tets(mesh);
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
        io_detail::append_int(out, static_cast<std::int64_t>(t + 1));
        out += " 4 2 1 1";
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
