// Gmsh reader (legacy, 2.x and 4.1, ASCII and binary) and writer (2.2 and 4.1, ASCII and
// binary). One code path per section reads both encodings through Values: in ASCII every record
// is one line, as Gmsh writes them, so a missing or extra field is caught where it is; in
// binary every value has its fixed width, and every count is checked against the bytes left
// before anything is reserved.
#include "io/gmsh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "io/binary_codec.h"
#include "io/mesh_fields.h"
#include "io/node_id_map.h"
#include "io/number_format.h"
#include "io/text_scanner.h"

namespace cautery {

namespace {

using io_detail::kMaxPoints;
using io_detail::NodeIdMap;
using io_detail::quote;
using io_detail::Scanner;

constexpr int kGmshTet = 4;

// The nodes of a Gmsh element type (the MSH reference's table), or 0 for a type unknown here.
// Binary element blocks can only be skipped when this is known.
std::uint64_t element_nodes(std::int64_t type) {
    static constexpr std::array<std::pair<int, int>, 64> kNodes = {{
        {1, 2},   {2, 3},    {3, 4},    {4, 4},    {5, 8},    {6, 6},    {7, 5},     {8, 3},
        {9, 6},   {10, 9},   {11, 10},  {12, 27},  {13, 18},  {14, 14},  {15, 1},    {16, 8},
        {17, 20}, {18, 15},  {19, 13},  {20, 9},   {21, 10},  {22, 12},  {23, 15},   {24, 15},
        {25, 21}, {26, 4},   {27, 5},   {28, 6},   {29, 20},  {30, 35},  {31, 56},   {36, 16},
        {37, 25}, {38, 36},  {42, 28},  {43, 36},  {44, 45},  {45, 55},  {46, 66},   {47, 49},
        {48, 64}, {49, 81},  {50, 100}, {51, 121}, {62, 7},   {63, 8},   {64, 9},    {65, 10},
        {66, 11}, {71, 84},  {72, 120}, {73, 165}, {74, 220}, {75, 286}, {90, 40},   {91, 75},
        {92, 64}, {93, 125}, {94, 216}, {95, 343}, {96, 512}, {97, 729}, {98, 1000}, {99, 1},
    }};
    for (const auto& [t, n] : kNodes)
        if (t == type && t != 99) return static_cast<std::uint64_t>(n);
    return 0;
}

// Whether a Gmsh element type is a tetrahedron (linear, or higher-order with its 4 corners
// first: 11, 29, 30, 31, 71-75).
bool is_tet(std::int64_t type) {
    return type == kGmshTet || type == 11 || (type >= 29 && type <= 31) ||
           (type >= 71 && type <= 75);
}

enum class Version { kNone, kV2, kV41 };

// The values of one section, ASCII or binary. ASCII: a record's first value may follow line
// breaks (and a '$' there means the section ended early), the others must be on its line,
// end() closes the line. Binary: int 4 bytes, size_t `size_bytes`, double 8, in the file's order.
class Values {
   public:
    Values(Scanner& s, bool binary, bool big_endian, std::size_t size_bytes)
        : s_(s), binary_(binary), big_endian_(big_endian), size_bytes_(size_bytes) {}

    [[nodiscard]] bool binary() const noexcept { return binary_; }

    //! A record's first value; `done` of `declared` `items` were read before it.
    std::int64_t first_int(std::string_view what, std::uint64_t done, std::uint64_t declared,
                           std::string_view items) {
        if (binary_) return integer(what);
        return s_.parse_int(first_token(what, done, declared, items), what);
    }
    std::uint64_t first_size(std::string_view what, std::uint64_t done, std::uint64_t declared,
                             std::string_view items) {
        if (binary_) return size(what);
        return s_.parse_count(first_token(what, done, declared, items), what);
    }
    double first_real(std::string_view what, std::uint64_t done, std::uint64_t declared,
                      std::string_view items) {
        if (binary_) return real(what);
        return s_.parse_double(first_token(what, done, declared, items), what);
    }

    std::int64_t integer(std::string_view what) {
        if (!binary_) return s_.int_field(what);
        return io_detail::sign_extend(io_detail::load_uint(raw(4, what), 4, big_endian_), 4);
    }
    std::int32_t int32(std::string_view what) {
        if (!binary_) return s_.int32_field(what);
        return static_cast<std::int32_t>(integer(what));
    }
    std::uint64_t size(std::string_view what) {
        if (!binary_) return s_.count_field(what);
        const std::uint64_t v =
            io_detail::load_uint(raw(size_bytes_, what), size_bytes_, big_endian_);
        if (v > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
            fail(std::string(what) + " " + std::to_string(v) + " is out of range");
        return v;
    }
    double real(std::string_view what) {
        if (!binary_) return s_.double_field(what);
        const double d = io_detail::load_float(raw(8, what), 8, big_endian_);
        if (!std::isfinite(d)) fail("non-finite " + std::string(what));
        return d;
    }
    void end(std::string_view after) {
        if (!binary_) s_.end_line(after);
    }
    //! A 2.x element's `count` tags: its physical group and its elementary entity (0 when
    //! absent); the partition tags after them are read past.
    std::pair<std::int32_t, std::int32_t> element_tags(std::uint64_t count) {
        std::int32_t physical = 0, elementary = 0;
        for (std::uint64_t k = 0; k < count; ++k) {
            const std::int32_t t = int32("tag");
            if (k == 0) physical = t;
            if (k == 1) elementary = t;
        }
        return {physical, elementary};
    }

    //! Fails unless `count` records fit in what is left: at least `ascii_bytes` each in ASCII
    //! (separators included), exactly `binary_bytes` each in binary.
    void check_fits(std::uint64_t count, std::size_t ascii_bytes, std::uint64_t binary_bytes,
                    std::string_view what) const {
        if (!binary_) return s_.check_fits(count, ascii_bytes, what);
        const auto need = io_detail::checked_mul(count, binary_bytes);
        if (!need || *need > s_.remaining())
            fail(std::string(what) + " count " + std::to_string(count) + " needs more than the " +
                 std::to_string(s_.remaining()) + " bytes left");
    }
    [[nodiscard]] std::size_t reserve_cap(std::uint64_t count, std::size_t ascii_bytes,
                                          std::uint64_t binary_bytes) const {
        return s_.reserve_cap(count,
                              binary_ ? static_cast<std::size_t>(binary_bytes) : ascii_bytes);
    }
    [[nodiscard]] std::size_t size_bytes() const noexcept { return size_bytes_; }

    //! Fails at the current place: the token's line in ASCII; in binary the line the data is
    //! on and its byte offset.
    [[noreturn]] void fail(const std::string& problem) const {
        if (!binary_) s_.fail_here(problem);
        s_.fail(s_.line(), "byte " + std::to_string(s_.offset()) + ": " + problem);
    }

   private:
    std::string_view first_token(std::string_view what, std::uint64_t done, std::uint64_t declared,
                                 std::string_view items) {
        const std::string_view tok = s_.token(what);
        if (!tok.empty() && tok.front() == '$') {
            if (items.empty())
                s_.fail_here("expected " + std::string(what) + ", found " + quote(tok));
            s_.fail_here(std::string(tok) + " after " + std::to_string(done) + " " +
                         std::string(items) + ", but " + std::to_string(declared) +
                         " were declared");
        }
        return tok;
    }

    const char* raw(std::size_t n, std::string_view what) {
        if (s_.remaining() < n)
            fail("unexpected end of file in binary " + std::string(what) + " (" +
                 std::to_string(n) + " bytes needed, " + std::to_string(s_.remaining()) + " left)");
        return s_.bytes(n, what).data();
    }

    Scanner& s_;
    bool binary_;
    bool big_endian_;
    std::size_t size_bytes_;
};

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
                Values v = values(legacy);
                if (version_ == Version::kV41 && !legacy)
                    nodes_v41(v);
                else
                    nodes_v2(v, legacy);
            } else if (tok == "$Entities" && version_ == Version::kV41) {
                Values v = values(false);
                entities_v41(v);
            } else if (tok == "$ELM" || tok == "$Elements") {
                const bool legacy = tok == "$ELM";
                if (have_elements_) s_.fail(line, "second element section " + std::string(tok));
                if (!have_nodes_) s_.fail(line, std::string(tok) + " before the node section");
                have_elements_ = true;
                Values v = values(legacy);
                if (version_ == Version::kV41 && !legacy)
                    elements_v41(v);
                else if (v.binary())
                    elements_v2_binary(v);
                else
                    elements_v2(v, legacy);
            } else {
                skip_section(tok, line);
            }
        }
        if (!have_nodes_) s_.fail(s_.last_line(), "missing $Nodes section");
        if (!have_elements_)
            s_.fail(s_.last_line(), legacy_ ? "missing $ELM section" : "missing $Elements section");
        io_detail::none_if_all_zero(r_.mesh.labels);
        io_detail::none_if_all_zero(r_.mesh.entities);
        r_.format = legacy_                     ? "gmsh-legacy"
                    : version_ == Version::kV41 ? (binary_ ? "gmsh-4.1-binary" : "gmsh-4.1")
                                                : (binary_ ? "gmsh-2.2-binary" : "gmsh-2.2");
        return std::move(r_);
    }

   private:
    Values values(bool legacy) { return Values(s_, binary_ && !legacy, big_endian_, size_bytes_); }

    void mesh_format() {
        const std::string_view vtok = s_.token("format version");
        const double version = s_.parse_double(vtok, "format version");
        const std::int64_t file_type = s_.int_field("file type");
        const std::int64_t data_size = s_.int_field("data size");
        s_.end_line("data size");
        if (version >= 2 && version < 3)
            version_ = Version::kV2;
        else if (version >= 4.1 && version < 5)
            version_ = Version::kV41;
        else
            s_.fail_here("unsupported Gmsh format version " + quote(vtok) +
                         " (supported: legacy, 2.x, 4.1)");
        if (file_type != 0 && file_type != 1)
            s_.fail_here("bad file type " + std::to_string(file_type) + " (0 ASCII, 1 binary)");
        // data-size: the size of a double (2.x) or of size_t (4.1), 8 on every Gmsh build.
        if (data_size != 8 && !(version_ == Version::kV41 && data_size == 4))
            s_.fail_here("unsupported data size " + std::to_string(data_size));
        size_bytes_ = static_cast<std::size_t>(data_size);
        if (file_type == 1) {
            binary_ = true;
            // The integer 1 in the writer's byte order tells the order of the whole file.
            const std::string_view one = s_.bytes(4, "endianness check");
            if (io_detail::load_uint(one.data(), 4, false) == 1)
                big_endian_ = false;
            else if (io_detail::load_uint(one.data(), 4, true) == 1)
                big_endian_ = true;
            else
                s_.fail(s_.line(), "byte " + std::to_string(s_.offset() - 4) +
                                       ": the binary endianness check is not the integer 1 (" +
                                       quote(one) + ")");
        }
        expect_end("$EndMeshFormat", "the format line");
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
        // Binary sections ($NodeData...) may hold any byte: look for the end marker itself.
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

    void add_node(std::int64_t id, const Values& v) {
        if (id <= 0) v.fail("node id " + std::to_string(id) + " must be positive");
        if (ids_.size() >= kMaxPoints) v.fail("too many nodes");
        if (!ids_.add(id)) v.fail("duplicate node id " + std::to_string(id));
    }

    std::uint32_t node_ref(Values& v, std::int64_t element_id, bool size_t_tags) {
        const std::int64_t id =
            size_t_tags ? static_cast<std::int64_t>(v.size("node tag")) : v.integer("node id");
        const auto index = ids_.find(id);
        if (!index)
            v.fail("element " + std::to_string(element_id) + " references unknown node " +
                   std::to_string(id));
        return *index;
    }

    // The `nodes` nodes of a tet element (its corners first), with its tags.
    void read_tet(Values& v, std::int64_t element_id, std::uint64_t nodes, std::int32_t physical,
                  std::int32_t elementary, bool size_t_tags = false) {
        std::array<std::uint32_t, 4> tet{};
        for (auto& c : tet) c = node_ref(v, element_id, size_t_tags);
        for (std::uint64_t k = 4; k < nodes; ++k) node_ref(v, element_id, size_t_tags);
        r_.mesh.tets.push_back(tet);
        r_.mesh.labels.push_back(physical);
        r_.mesh.entities.push_back(elementary);
        if (nodes > 4) ++r_.higher_order_tets;
    }

    std::uint64_t count_line(std::string_view what) {
        const std::uint64_t n = s_.count_token(what);
        s_.end_line(what);
        return n;
    }

    // 2.x and legacy: "id x y z" per node (binary: int id, 3 doubles).
    void nodes_v2(Values& v, bool legacy) {
        const std::string_view end = legacy ? "$ENDNOD" : "$EndNodes";
        const std::uint64_t count = count_line("node count");
        v.check_fits(count, 8, 28, "node");
        r_.mesh.points.reserve(v.reserve_cap(count, 8, 28));
        for (std::uint64_t i = 0; i < count; ++i) {
            const std::int64_t id = v.first_int("node id", i, count, "nodes");
            Point3 p;
            p.x = v.real("x coordinate");
            p.y = v.real("y coordinate");
            p.z = v.real("z coordinate");
            v.end("node coordinates");
            add_node(id, v);
            r_.mesh.points.push_back(p);
        }
        expect_end(end, std::to_string(count) + " nodes");
    }

    // ASCII 2.x: "id type ntags tags... nodes..." per line; legacy: "id type phys elem n nodes".
    void elements_v2(Values& v, bool legacy) {
        const std::string_view end = legacy ? "$ENDELM" : "$EndElements";
        const std::uint64_t count = count_line("element count");
        s_.check_fits(count, 8, "element");
        r_.mesh.tets.reserve(s_.reserve_cap(count, 14));
        for (std::uint64_t i = 0; i < count; ++i) {
            const std::int64_t id = v.first_int("element id", i, count, "elements");
            const std::size_t line = s_.token_line();
            const std::int64_t type = v.integer("element type");
            const std::uint64_t want = is_tet(type) ? element_nodes(type) : 0;
            if (legacy) {
                const std::int32_t physical = v.int32("physical region");
                const std::int32_t elementary = v.int32("elementary region");
                const std::uint64_t nodes = v.size("node count");
                if (want != 0) {
                    if (nodes != want)
                        s_.fail(line, "tetrahedron " + std::to_string(id) + " (type " +
                                          std::to_string(type) + ") has " + std::to_string(nodes) +
                                          " nodes, expected " + std::to_string(want));
                    read_tet(v, id, want, physical, elementary);
                } else {
                    for (std::uint64_t k = 0; k < nodes; ++k) v.integer("node id");
                    ++r_.skipped_elements;
                }
                v.end("element nodes");
            } else if (want != 0) {
                // Tags: the physical group, the elementary entity, then partitions.
                const auto [physical, elementary] = v.element_tags(v.size("tag count"));
                read_tet(v, id, want, physical, elementary);
                v.end("tetrahedron nodes");
            } else {
                s_.skip_line();
                ++r_.skipped_elements;
            }
        }
        expect_end(end, std::to_string(count) + " elements");
    }

    // Binary 2.x: blocks of "type count ntags" (ints), then per element: id, tags, nodes.
    void elements_v2_binary(Values& v) {
        const std::uint64_t count = count_line("element count");
        v.check_fits(count, 0, 4 * 3, "element");
        r_.mesh.tets.reserve(v.reserve_cap(count, 0, 4 * 6));
        std::uint64_t got = 0;
        while (got < count) {
            const std::int64_t type = v.integer("element type");
            const std::int64_t n = v.integer("element count of the block");
            const std::int64_t tags = v.integer("tag count");
            if (n <= 0 || static_cast<std::uint64_t>(n) > count - got)
                v.fail("element block of " + std::to_string(n) + " elements after " +
                       std::to_string(got) + " of the " + std::to_string(count) + " declared");
            if (tags < 0 || tags > 1000) v.fail("bad tag count " + std::to_string(tags));
            const std::uint64_t nodes = element_nodes(type);
            if (nodes == 0)
                v.fail("unknown element type " + std::to_string(type) +
                       " (its node count is needed to read past it)");
            const std::uint64_t per = 4 * (1 + static_cast<std::uint64_t>(tags) + nodes);
            v.check_fits(static_cast<std::uint64_t>(n), 0, per, "element");
            for (std::int64_t j = 0; j < n; ++j) {
                const std::int64_t id = v.integer("element id");
                const auto [physical, elementary] =
                    v.element_tags(static_cast<std::uint64_t>(tags));
                if (is_tet(type)) {
                    read_tet(v, id, nodes, physical, elementary);
                } else {
                    for (std::uint64_t k = 0; k < nodes; ++k) v.integer("node id");
                    ++r_.skipped_elements;
                }
            }
            got += static_cast<std::uint64_t>(n);
        }
        expect_end("$EndElements", std::to_string(count) + " elements");
    }

    // $Entities: the physical groups of each volume; points, curves and surfaces are read past.
    void entities_v41(Values& v) {
        std::uint64_t counts[4];
        counts[0] = v.first_size("point entity count", 0, 0, "");
        for (int d = 1; d < 4; ++d) counts[d] = v.size("entity count");
        v.end("entity counts");
        for (int d = 0; d < 4; ++d) {
            // A point: tag, 3 doubles, a count; others: tag, 6 doubles, two counts.
            const std::uint64_t min_binary =
                d == 0 ? 4 + 24 + v.size_bytes() : 4 + 48 + 2 * v.size_bytes();
            v.check_fits(counts[d], 8, min_binary, "entity");
            for (std::uint64_t i = 0; i < counts[d]; ++i) {
                const std::int64_t tag = v.first_int("entity tag", i, counts[d], "entities");
                for (int k = 0; k < (d == 0 ? 3 : 6); ++k) v.real("entity coordinate");
                const std::uint64_t nphys = v.size("physical tag count");
                v.check_fits(nphys, 2, 4, "physical tag");
                std::int32_t physical = 0;
                for (std::uint64_t k = 0; k < nphys; ++k) {
                    const std::int32_t p = v.int32("physical tag");
                    if (k == 0) physical = p;
                }
                if (d > 0) {
                    const std::uint64_t nbound = v.size("bounding entity count");
                    v.check_fits(nbound, 2, 4, "bounding entity");
                    for (std::uint64_t k = 0; k < nbound; ++k) v.integer("bounding entity tag");
                }
                v.end("the entity");
                if (d == 3) volume_physical_[static_cast<std::int32_t>(tag)] = physical;
            }
        }
        expect_end("$EndEntities", "the last entity");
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

    // An entity block header: dimension, tag, a third int (parametric flag or element type),
    // and the block's count.
    struct Block {
        std::int32_t tag;
        std::int64_t third;
        std::uint64_t n;
    };
    Block block_header(Values& v, std::uint64_t b, std::uint64_t blocks, std::uint64_t got,
                       std::uint64_t total, std::string_view third, std::string_view items) {
        const std::int64_t dim = v.first_int("entity dimension", b, blocks, "entity blocks");
        if (dim < 0 || dim > 3) v.fail("bad entity dimension " + std::to_string(dim));
        Block k{};
        k.tag = v.int32("entity tag");
        k.third = v.integer(third);
        k.n = v.size("block count");
        v.end("block header");
        if (k.n > total - got)
            v.fail(std::string(items) + " blocks hold more than the " + std::to_string(total) +
                   " " + std::string(items) + "s declared");
        dim_ = dim;
        return k;
    }

    // The section header of $Nodes and $Elements: blocks, total, minimum and maximum tag.
    std::pair<std::uint64_t, std::uint64_t> section_header(Values& v, std::string_view items) {
        const std::uint64_t blocks = v.first_size("entity block count", 0, 0, "");
        const std::uint64_t total = v.size(std::string(items) + " count");
        v.size("minimum tag");
        v.size("maximum tag");
        v.end("section header");
        v.check_fits(blocks, 8, 12 + v.size_bytes(), "entity block");
        return {blocks, total};
    }

    void nodes_v41(Values& v) {
        const auto [blocks, total] = section_header(v, "node");
        v.check_fits(total, 8, v.size_bytes() + 24, "node");
        r_.mesh.points.reserve(v.reserve_cap(total, 8, v.size_bytes() + 24));
        std::uint64_t got = 0;
        for (std::uint64_t b = 0; b < blocks; ++b) {
            const Block k = block_header(v, b, blocks, got, total, "parametric flag", "node");
            if (k.third != 0 && k.third != 1)
                v.fail("bad parametric flag " + std::to_string(k.third));
            for (std::uint64_t j = 0; j < k.n; ++j) {
                const auto tag =
                    static_cast<std::int64_t>(v.first_size("node tag", j, k.n, "node tags"));
                v.end("node tag");
                add_node(tag, v);
            }
            for (std::uint64_t j = 0; j < k.n; ++j) {
                Point3 p;
                p.x = v.first_real("x coordinate", j, k.n, "node coordinates");
                p.y = v.real("y coordinate");
                p.z = v.real("z coordinate");
                if (k.third == 1)
                    for (std::int64_t d = 0; d < dim_; ++d) v.real("parametric coordinate");
                v.end("node coordinates");
                r_.mesh.points.push_back(p);
            }
            got += k.n;
        }
        check_total(got, total, "$EndNodes", "nodes");
    }

    void elements_v41(Values& v) {
        const auto [blocks, total] = section_header(v, "element");
        v.check_fits(total, 4, 2 * v.size_bytes(), "element");
        std::uint64_t got = 0;
        for (std::uint64_t b = 0; b < blocks; ++b) {
            const Block k = block_header(v, b, blocks, got, total, "element type", "element");
            const std::int64_t type = k.third;
            const std::uint64_t nodes = element_nodes(type);
            if (v.binary() && nodes == 0)
                v.fail("unknown element type " + std::to_string(type) +
                       " (its node count is needed to read past it)");
            v.check_fits(k.n, 4, (1 + nodes) * v.size_bytes(), "element");
            const bool tet = is_tet(type);
            if (tet) r_.mesh.tets.reserve(r_.mesh.tets.size() + v.reserve_cap(k.n, 10, 5 * 8));
            // A volume's first physical group is the label of its tets (0 for none).
            const auto it = volume_physical_.find(k.tag);
            const std::int32_t physical = it == volume_physical_.end() ? 0 : it->second;
            for (std::uint64_t j = 0; j < k.n; ++j) {
                const auto tag =
                    static_cast<std::int64_t>(v.first_size("element tag", j, k.n, "elements"));
                if (tet) {
                    read_tet(v, tag, nodes, physical, k.tag, true);
                    v.end("tetrahedron nodes");
                } else if (v.binary()) {
                    for (std::uint64_t m = 0; m < nodes; ++m) v.size("node tag");
                    ++r_.skipped_elements;
                } else {
                    s_.skip_line();
                    ++r_.skipped_elements;
                }
            }
            got += k.n;
        }
        check_total(got, total, "$EndElements", "elements");
    }

    Scanner s_;
    ReadResult r_;
    NodeIdMap ids_;
    std::map<std::int32_t, std::int32_t> volume_physical_;  // volume entity -> physical group
    Version version_ = Version::kNone;
    bool binary_ = false, big_endian_ = false;
    std::size_t size_bytes_ = 8;
    std::int64_t dim_ = 0;  // of the last entity block
    bool have_nodes_ = false;
    bool have_elements_ = false;
    bool legacy_ = false;
};

// --- writer ---------------------------------------------------------------------------

// Writes values as ASCII (separated by spaces, end() ends the line) or binary.
class Out {
   public:
    Out(std::string& out, bool binary, bool big_endian)
        : out_(out), binary_(binary), big_endian_(big_endian) {}
    void integer(std::int64_t v) {
        if (binary_)
            return io_detail::store_uint(out_, static_cast<std::uint64_t>(v), 4, big_endian_);
        separate();
        io_detail::append_int(out_, v);
    }
    void size(std::uint64_t v) {
        if (binary_) return io_detail::store_uint(out_, v, 8, big_endian_);
        separate();
        io_detail::append_int(out_, static_cast<std::int64_t>(v));
    }
    void real(double d) {
        if (binary_) return io_detail::store_double(out_, d, big_endian_);
        separate();
        io_detail::append_double(out_, d);
    }
    void end() {
        if (!binary_) out_ += '\n';
        first_ = true;
    }
    //! Text between sections: "$EndNodes" and the like; in binary preceded by a line break.
    void section(std::string_view text) {
        if (binary_ && !out_.empty() && out_.back() != '\n') out_ += '\n';
        out_ += text;
        first_ = true;
    }

   private:
    void separate() {
        if (!first_) out_ += ' ';
        first_ = false;
    }
    std::string& out_;
    bool binary_, big_endian_;
    bool first_ = true;
};

void write_header(std::string& out, const char* version, const GmshWriteOptions& o) {
    out += "$MeshFormat\n";
    out += version;
    out += o.binary ? " 1 8\n" : " 0 8\n";
    if (o.binary) {
        io_detail::store_uint(out, 1, 4, o.big_endian);
        out += '\n';
    }
    out += "$EndMeshFormat\n";
}

std::string to_gmsh22(const MeshData& alive, const GmshWriteOptions& o) {
    const auto& tets = alive.tets;
    std::string out;
    out.reserve(64 + alive.points.size() * 40 + tets.size() * 48);
    write_header(out, "2.2", o);
    Out w(out, o.binary, o.big_endian);
    out += "$Nodes\n";
    io_detail::append_int(out, static_cast<std::int64_t>(alive.points.size()));
    out += '\n';
    for (std::size_t i = 0; i < alive.points.size(); ++i) {
        const Point3& p = alive.points[i];
        w.integer(static_cast<std::int64_t>(i + 1));
        for (const double c : {p.x, p.y, p.z}) w.real(c);
        w.end();
    }
    w.section("$EndNodes\n$Elements\n");
    io_detail::append_int(out, static_cast<std::int64_t>(tets.size()));
    out += '\n';
    if (o.binary && !tets.empty()) {  // one block: all tets, two tags each
        for (const std::int64_t v :
             {std::int64_t{kGmshTet}, static_cast<std::int64_t>(tets.size()), std::int64_t{2}})
            w.integer(v);
    }
    for (std::size_t t = 0; t < tets.size(); ++t) {
        const auto [physical, elementary] = gmsh_tags(alive, t);
        w.integer(static_cast<std::int64_t>(t + 1));
        if (!o.binary) {
            w.integer(kGmshTet);
            w.integer(2);
        }
        w.integer(physical);
        w.integer(elementary);
        for (const std::uint32_t v : tets[t]) w.integer(static_cast<std::int64_t>(v) + 1);
        w.end();
    }
    w.section("$EndElements\n");
    return out;
}

// 4.1 ties a physical group to an entity, not to an element: each (entity, label) pair of the
// mesh becomes a volume; the first pair of an entity keeps its tag, later ones get new tags.
struct Volumes {
    std::vector<std::int32_t> of_tet;                        // the volume of each tet
    std::vector<std::pair<std::int32_t, std::int32_t>> all;  // (volume, physical), first use order
};

Volumes volumes_of(const MeshData& alive) {
    Volumes v;
    std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> by_pair;
    std::set<std::int64_t> taken;  // entity tags in use
    for (std::size_t t = 0; t < alive.tets.size(); ++t) taken.insert(gmsh_tags(alive, t).second);
    std::set<std::int32_t> claimed;  // entities that have their first pair
    std::int64_t candidate = 1;
    v.of_tet.reserve(alive.tets.size());
    for (std::size_t t = 0; t < alive.tets.size(); ++t) {
        const auto [physical, entity] = gmsh_tags(alive, t);
        auto [it, fresh] = by_pair.try_emplace({entity, physical}, entity);
        if (fresh) {
            if (!claimed.insert(entity).second) {
                while (taken.count(candidate) != 0) ++candidate;  // a tag no tet uses
                taken.insert(candidate);
                it->second = static_cast<std::int32_t>(candidate);
            }
            v.all.push_back({it->second, physical});
        }
        v.of_tet.push_back(it->second);
    }
    return v;
}

std::string to_gmsh41(const MeshData& alive, const GmshWriteOptions& o) {
    const auto& tets = alive.tets;
    const std::size_t np = alive.points.size(), nt = tets.size();
    const Volumes vols = volumes_of(alive);
    std::string out;
    out.reserve(256 + np * 48 + nt * 56);
    write_header(out, "4.1", o);
    Out w(out, o.binary, o.big_endian);
    // Nodes belong to an entity: the first volume, or one declared for them alone.
    auto volumes = vols.all;
    if (volumes.empty() && np > 0) volumes.push_back({1, 0});
    out += "$Entities\n";
    for (const std::uint64_t c : {std::uint64_t{0}, std::uint64_t{0}, std::uint64_t{0},
                                  static_cast<std::uint64_t>(volumes.size())})
        w.size(c);
    w.end();
    for (const auto& [tag, physical] : volumes) {
        w.integer(tag);
        for (int k = 0; k < 6; ++k) w.real(0);  // no bounding box: readers do not need one
        w.size(physical != 0 ? 1 : 0);
        if (physical != 0) w.integer(physical);
        w.size(0);  // no bounding surfaces
        w.end();
    }
    w.section("$EndEntities\n$Nodes\n");
    const std::int32_t node_entity = volumes.empty() ? 1 : volumes.front().first;
    const bool any = np > 0;
    for (const std::uint64_t c : {std::uint64_t{any ? 1u : 0u}, std::uint64_t{np},
                                  std::uint64_t{any ? 1u : 0u}, std::uint64_t{np}})
        w.size(c);
    w.end();
    if (any) {
        w.integer(3);
        w.integer(node_entity);
        w.integer(0);
        w.size(np);
        w.end();
        for (std::size_t i = 0; i < np; ++i) {
            w.size(i + 1);
            w.end();
        }
        for (const Point3& p : alive.points) {
            for (const double c : {p.x, p.y, p.z}) w.real(c);
            w.end();
        }
    }
    w.section("$EndNodes\n$Elements\n");
    // One block per run of consecutive tets in one volume, so that the tets keep their order.
    std::vector<std::pair<std::size_t, std::size_t>> runs;  // [begin, end)
    for (std::size_t t = 0; t < nt; ++t)
        if (t == 0 || vols.of_tet[t] != vols.of_tet[t - 1])
            runs.push_back({t, t + 1});
        else
            runs.back().second = t + 1;
    for (const std::uint64_t c : {std::uint64_t{runs.size()}, std::uint64_t{nt},
                                  std::uint64_t{nt > 0 ? 1u : 0u}, std::uint64_t{nt}})
        w.size(c);
    w.end();
    for (const auto& [begin, end] : runs) {
        w.integer(3);
        w.integer(vols.of_tet[begin]);
        w.integer(kGmshTet);
        w.size(end - begin);
        w.end();
        for (std::size_t t = begin; t < end; ++t) {
            w.size(t + 1);
            for (const std::uint32_t v : tets[t]) w.size(std::uint64_t{v} + 1);
            w.end();
        }
    }
    w.section("$EndElements\n");
    return out;
}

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

std::string to_gmsh(const MeshData& mesh, const GmshWriteOptions& options) {
    io_detail::check_writable(mesh);
    const MeshData alive = io_detail::alive_part(mesh);
    return options.version == GmshWriteOptions::Version::k41 ? to_gmsh41(alive, options)
                                                             : to_gmsh22(alive, options);
}

}  // namespace cautery
