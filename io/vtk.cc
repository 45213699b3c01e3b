// Legacy VTK reader (ASCII and BINARY unstructured grids) and writer.
#include "io/vtk.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <vector>

#include "io/binary_codec.h"
#include "io/mesh_fields.h"
#include "io/number_format.h"
#include "io/text_scanner.h"
#include "io/vtk_types.h"

namespace cautery {

namespace {

using io_detail::checked_mul;
using io_detail::iequals;
using io_detail::quote;
using io_detail::Scanner;
using io_detail::VtkScalarType;

using io_detail::kMaxPoints;
constexpr VtkScalarType kInt32{4, false, true};
constexpr VtkScalarType kUChar{1, false, false};
constexpr VtkScalarType kFloat{4, true, true};

enum class Context { kNone, kPoint, kCell };

class VtkReader {
   public:
    VtkReader(std::string_view text, const std::string& name) : s_(text, name) {}

    ReadResult run() {
        header();
        while (const auto tok = s_.try_token()) keyword(*tok);
        return finish();
    }

   private:
    void header() {
        constexpr std::string_view kMagic = "# vtk DataFile Version";
        const std::string_view first = s_.rest_of_line();
        if (first.size() < kMagic.size() || !iequals(first.substr(0, kMagic.size()), kMagic))
            s_.fail(1, "not a legacy VTK file (line 1 must start with '# vtk DataFile Version')");
        if (s_.remaining() == 0) s_.fail_eof("a title line");
        s_.rest_of_line();  // the title, free text
        const std::string_view kind = s_.token("ASCII or BINARY");
        if (iequals(kind, "ASCII"))
            binary_ = false;
        else if (iequals(kind, "BINARY"))
            binary_ = true;
        else
            s_.fail_here("expected ASCII or BINARY, found " + quote(kind));
        s_.end_line("the file kind");
        const std::string_view dataset = s_.token("DATASET");
        if (!iequals(dataset, "DATASET")) s_.fail_here("expected DATASET, found " + quote(dataset));
        const std::string_view type = s_.field("dataset type");
        if (!iequals(type, "UNSTRUCTURED_GRID"))
            s_.fail_here("unsupported dataset type " + quote(type) +
                         " (only UNSTRUCTURED_GRID is read)");
        s_.end_line("the dataset type");
    }

    void keyword(std::string_view kw) {
        if (iequals(kw, "POINTS")) {
            const std::uint64_t n = s_.count_field("point count");
            const std::string_view type = s_.field("point data type");
            s_.end_line("the point data type");
            points(n, type);
        } else if (iequals(kw, "CELLS")) {
            const std::uint64_t a = s_.count_field("cell count");
            const std::uint64_t b = s_.count_field("cell list size");
            s_.end_line("the cell list size");
            cells(a, b);
        } else if (iequals(kw, "CELL_TYPES")) {
            const std::uint64_t n = s_.count_field("cell type count");
            s_.end_line("the cell type count");
            cell_types(n);
        } else if (iequals(kw, "POINT_DATA") || iequals(kw, "CELL_DATA")) {
            const bool cell = iequals(kw, "CELL_DATA");
            const std::uint64_t n = s_.count_field("data count");
            s_.end_line("the data count");
            if (cell) {
                if (!have_cells_) s_.fail_here("CELL_DATA before CELLS");
                if (n != num_cells_)
                    s_.fail_here("CELL_DATA count " + std::to_string(n) + " does not match the " +
                                 std::to_string(num_cells_) + " cells");
            } else {
                if (!have_points_) s_.fail_here("POINT_DATA before POINTS");
                if (n != r_.mesh.points.size())
                    s_.fail_here("POINT_DATA count " + std::to_string(n) + " does not match the " +
                                 std::to_string(r_.mesh.points.size()) + " points");
            }
            context_ = cell ? Context::kCell : Context::kPoint;
            context_count_ = n;
        } else if (iequals(kw, "FIELD")) {
            field_data();
        } else if (iequals(kw, "METADATA")) {
            skip_metadata();
        } else {
            attribute(kw);
        }
    }

    // --- values -----------------------------------------------------------------------

    VtkScalarType type_of(std::string_view tok) {
        const auto t = io_detail::legacy_vtk_type(tok);
        if (!t) s_.fail_here("unsupported data type " + quote(tok));
        return *t;
    }

    std::uint64_t product(std::uint64_t a, std::uint64_t b, std::string_view what) {
        const auto p = checked_mul(a, b);
        if (!p) s_.fail_here(std::string(what) + " count overflows");
        return *p;
    }

    // The raw bytes of `count` binary values; checked against the input before reading.
    std::string_view binary_block(std::uint64_t count, const VtkScalarType& t,
                                  std::string_view what) {
        const std::uint64_t nbytes =
            t.size == 0 ? count / 8 + (count % 8 != 0) : product(count, t.size, what);
        if (nbytes > s_.remaining())
            s_.fail_here(std::to_string(count) + " " + std::string(what) + " values need " +
                         std::to_string(nbytes) + " bytes, but only " +
                         std::to_string(s_.remaining()) + " remain");
        return s_.bytes(nbytes, what);
    }

    // The next ASCII value token; an upper-case word there means the data ended early.
    std::string_view value_token(std::uint64_t i, std::uint64_t count, std::string_view what) {
        const auto tok = s_.try_token();
        if (!tok)
            s_.fail(s_.last_line(), "unexpected end of file after " + std::to_string(i) + " of " +
                                        std::to_string(count) + " " + std::string(what) +
                                        " values");
        if (!tok->empty() && tok->front() >= 'A' && tok->front() <= 'Z')
            s_.fail_here("expected " + std::to_string(count) + " " + std::string(what) +
                         " values, found " + quote(*tok) + " after " + std::to_string(i));
        return *tok;
    }

    void skip_values(std::uint64_t count, const VtkScalarType& t, std::string_view what) {
        if (binary_) {
            binary_block(count, t, what);
            return;
        }
        s_.check_fits(count, 2, what);
        for (std::uint64_t i = 0; i < count; ++i) value_token(i, count, what);
    }

    // Calls f(index, value) for `count` numbers, converted to double.
    template <class F>
    void each_double(std::uint64_t count, const VtkScalarType& t, std::string_view what, F f) {
        if (binary_) {
            if (t.size == 0) s_.fail_here(std::string(what) + " cannot be of type bit");
            const std::string_view block = binary_block(count, t, what);
            for (std::uint64_t i = 0; i < count; ++i) {
                const char* p = block.data() + i * t.size;
                double v = 0;
                if (t.is_float) {
                    v = io_detail::load_float(p, t.size, true);
                    if (!std::isfinite(v))
                        s_.fail_here("non-finite " + std::string(what) + " (value " +
                                     std::to_string(i) + ")");
                } else {
                    std::int64_t iv = 0;
                    if (!io_detail::load_int(p, t, true, iv))
                        s_.fail_here(std::string(what) + " out of range");
                    v = static_cast<double>(iv);
                }
                f(i, v);
            }
            return;
        }
        s_.check_fits(count, 2, what);
        for (std::uint64_t i = 0; i < count; ++i)
            f(i, s_.parse_double(value_token(i, count, what), what));
    }

    // Calls f(index, value, line) for `count` integers; float types are refused.
    template <class F>
    void each_int(std::uint64_t count, const VtkScalarType& t, std::string_view what, F f) {
        if (t.is_float || t.size == 0)
            s_.fail_here(std::string(what) + " values must have an integer type");
        if (binary_) {
            const std::string_view block = binary_block(count, t, what);
            const std::size_t line = s_.token_line();
            for (std::uint64_t i = 0; i < count; ++i) {
                std::int64_t v = 0;
                if (!io_detail::load_int(block.data() + i * t.size, t, true, v))
                    s_.fail(line, std::string(what) + " out of range");
                f(i, v, line);
            }
            return;
        }
        s_.check_fits(count, 2, what);
        for (std::uint64_t i = 0; i < count; ++i) {
            const std::int64_t v = s_.parse_int(value_token(i, count, what), what);
            f(i, v, s_.token_line());
        }
    }

    // --- sections ---------------------------------------------------------------------

    void points(std::uint64_t n, std::string_view type_tok) {
        if (have_points_) s_.fail_here("second POINTS section");
        have_points_ = true;
        const VtkScalarType t = type_of(type_tok);
        if (t.size == 0) s_.fail_here("point coordinates cannot be of type bit");
        if (n > kMaxPoints) s_.fail_here("too many points (" + std::to_string(n) + ")");
        auto& pts = r_.mesh.points;
        const std::uint64_t count = 3 * n;
        if (binary_) {
            if (count * t.size <= s_.remaining()) pts.reserve(static_cast<std::size_t>(n));
        } else {
            s_.check_fits(count, 2, "point coordinate");
            pts.reserve(s_.reserve_cap(n, 6));
        }
        Point3 p;
        each_double(count, t, "point coordinate", [&](std::uint64_t i, double v) {
            set_coordinate(p, i % 3, v);
            if (i % 3 == 2) pts.push_back(p);
        });
    }

    static void set_coordinate(Point3& p, std::uint64_t k, double v) {
        (k == 0 ? p.x : k == 1 ? p.y : p.z) = v;
    }

    void cells(std::uint64_t a, std::uint64_t b) {
        if (!have_points_) s_.fail_here("CELLS before POINTS");
        if (have_cells_) s_.fail_here("second CELLS section");
        have_cells_ = true;
        const auto m = s_.mark();
        const auto tok = s_.try_token();
        if (tok && iequals(*tok, "OFFSETS")) {
            cells_offsets(a, b);
            return;
        }
        s_.reset(m);
        cells_classic(a, b);
    }

    // "CELLS n size", then per cell: k i1 .. ik.
    void cells_classic(std::uint64_t n, std::uint64_t size) {
        if (n > size)
            s_.fail_here("CELLS declares " + std::to_string(n) + " cells in only " +
                         std::to_string(size) + " values");
        num_cells_ = n;
        std::string_view block;
        if (binary_)
            block = binary_block(size, kInt32, "cell list value");
        else
            s_.check_fits(size, 2, "cell list value");
        const std::size_t block_line = s_.token_line();
        offsets_.reserve(s_.reserve_cap(n, 2) + 1);
        cell_lines_.reserve(s_.reserve_cap(n, 2));
        conn_.reserve(binary_ ? static_cast<std::size_t>(size - n) : s_.reserve_cap(size - n, 2));
        offsets_.push_back(0);
        std::uint64_t used = 0;
        auto next = [&](std::string_view what, std::size_t& line) -> std::int64_t {
            if (used >= size)
                s_.fail_here("CELLS size " + std::to_string(size) + " is too small for its " +
                             std::to_string(n) + " cells");
            if (binary_) {
                line = block_line;
                std::int64_t v = 0;
                io_detail::load_int(block.data() + used * 4, kInt32, true, v);
                ++used;
                return v;
            }
            const std::int64_t v = s_.parse_int(value_token(used, size, what), what);
            line = s_.token_line();
            ++used;
            return v;
        };
        for (std::uint64_t i = 0; i < n; ++i) {
            std::size_t line = 0;
            const std::int64_t k = next("cell", line);
            if (k < 0) s_.fail(line, "cell " + std::to_string(i) + " has a negative point count");
            if (static_cast<std::uint64_t>(k) > size - used)
                s_.fail(line, "cell " + std::to_string(i) + " has " + std::to_string(k) +
                                  " points, more than the CELLS size " + std::to_string(size) +
                                  " leaves room for");
            for (std::int64_t j = 0; j < k; ++j) {
                std::size_t l = 0;
                conn_.push_back(next("cell", l));
            }
            offsets_.push_back(conn_.size());
            cell_lines_.push_back(line);
        }
        if (used != size)
            s_.fail_here("CELLS declares size " + std::to_string(size) + ", but its " +
                         std::to_string(n) + " cells hold " + std::to_string(used) + " values");
    }

    // VTK 5.x: "CELLS noffsets nconnectivity", OFFSETS type ..., CONNECTIVITY type ...
    void cells_offsets(std::uint64_t noff, std::uint64_t nconn) {
        const VtkScalarType ot = type_of(s_.field("offsets data type"));
        s_.end_line("the offsets data type");
        offsets_.reserve(s_.reserve_cap(noff, 2));
        cell_lines_.reserve(s_.reserve_cap(noff, 2));
        std::int64_t previous = 0;
        each_int(noff, ot, "offset", [&](std::uint64_t i, std::int64_t v, std::size_t line) {
            if ((i == 0 && v != 0) || v < previous)
                s_.fail(line, "offset " + std::to_string(v) + " out of order");
            previous = v;
            offsets_.push_back(static_cast<std::uint64_t>(v));
            if (i > 0) cell_lines_.push_back(line);
        });
        const std::string_view tok = s_.token("CONNECTIVITY");
        if (!iequals(tok, "CONNECTIVITY"))
            s_.fail_here("expected CONNECTIVITY, found " + quote(tok));
        const VtkScalarType ct = type_of(s_.field("connectivity data type"));
        s_.end_line("the connectivity data type");
        conn_.reserve(s_.reserve_cap(nconn, 2));
        each_int(nconn, ct, "connectivity",
                 [&](std::uint64_t, std::int64_t v, std::size_t) { conn_.push_back(v); });
        const std::uint64_t last = offsets_.empty() ? 0 : offsets_.back();
        if (last != nconn)
            s_.fail_here("the last offset " + std::to_string(last) + " does not match the " +
                         std::to_string(nconn) + " connectivity values");
        if (offsets_.empty()) offsets_.push_back(0);
        num_cells_ = offsets_.size() - 1;
    }

    void cell_types(std::uint64_t n) {
        if (!have_cells_) s_.fail_here("CELL_TYPES before CELLS");
        if (have_types_) s_.fail_here("second CELL_TYPES section");
        have_types_ = true;
        if (n != num_cells_)
            s_.fail_here("CELL_TYPES count " + std::to_string(n) + " does not match the " +
                         std::to_string(num_cells_) + " cells");
        const std::uint64_t np = r_.mesh.points.size();
        each_int(n, kInt32, "cell type", [&](std::uint64_t i, std::int64_t type, std::size_t line) {
            const std::span<const std::int64_t> points(conn_.data() + offsets_[i],
                                                       offsets_[i + 1] - offsets_[i]);
            const auto e = io_detail::add_vtk_cell(r_, tet_cells_, i, type, points, 0, np);
            if (!e.problem.empty()) s_.fail(e.in_type ? line : cell_lines_[i], e.problem);
        });
    }

    // Whether the cell array `name` fills a field (removed_at, labels, entities); fails for a
    // wrong removed_at or a second array of one name.
    bool cell_field(std::string_view name, const VtkScalarType& t, std::uint64_t ncomp) {
        if (context_ != Context::kCell) return false;
        std::string problem;
        const bool read = fields_.wants(name, !t.is_float && t.size != 0, ncomp, problem);
        if (!problem.empty()) s_.fail_here(problem);
        return read;
    }

    void read_cell_field(std::string_view name, std::uint64_t n, const VtkScalarType& t) {
        std::vector<std::int32_t> values;
        values.reserve(binary_ ? 0 : s_.reserve_cap(n, 2));
        each_int(n, t, name, [&](std::uint64_t i, std::int64_t v, std::size_t line) {
            if (v < std::numeric_limits<std::int32_t>::min() ||
                v > std::numeric_limits<std::int32_t>::max())
                s_.fail(line, std::string(name) + " value " + std::to_string(v) + " of cell " +
                                  std::to_string(i) + " does not fit in 32 bits");
            values.push_back(static_cast<std::int32_t>(v));
        });
        fields_.add(name, values);
    }

    void attribute(std::string_view kw) {
        const bool known = iequals(kw, "SCALARS") || iequals(kw, "COLOR_SCALARS") ||
                           iequals(kw, "LOOKUP_TABLE") || iequals(kw, "VECTORS") ||
                           iequals(kw, "NORMALS") || iequals(kw, "TENSORS") ||
                           iequals(kw, "TENSORS6") || iequals(kw, "TEXTURE_COORDINATES") ||
                           iequals(kw, "GLOBAL_IDS") || iequals(kw, "PEDIGREE_IDS");
        if (!known) s_.fail_here("unknown keyword " + quote(kw));
        if (context_ == Context::kNone)
            s_.fail_here(std::string(kw) + " outside POINT_DATA or CELL_DATA");
        const std::uint64_t n = context_count_;
        const std::string_view name = s_.field("array name");
        if (iequals(kw, "SCALARS")) {
            const VtkScalarType t = type_of(s_.field("data type"));
            const std::uint64_t ncomp = s_.at_line_end() ? 1 : s_.count_field("component count");
            s_.end_line("the component count");
            if (ncomp == 0) s_.fail_here("SCALARS with 0 components");
            const bool field = cell_field(name, t, ncomp);
            const auto m = s_.mark();
            const auto tok = s_.try_token();
            if (tok && iequals(*tok, "LOOKUP_TABLE")) {
                s_.field("lookup table name");
                s_.end_line("the lookup table name");
            } else {
                s_.reset(m);
            }
            if (field)
                read_cell_field(name, n, t);
            else
                skip_values(product(n, ncomp, "scalar"), t, "scalar");
        } else if (iequals(kw, "COLOR_SCALARS")) {
            const std::uint64_t nvalues = s_.count_field("value count");
            s_.end_line("the value count");
            skip_values(product(n, nvalues, "color scalar"), binary_ ? kUChar : kFloat,
                        "color scalar");
        } else if (iequals(kw, "LOOKUP_TABLE")) {
            const std::uint64_t size = s_.count_field("table size");
            s_.end_line("the table size");
            skip_values(product(size, 4, "lookup table"), binary_ ? kUChar : kFloat,
                        "lookup table");
        } else if (iequals(kw, "TEXTURE_COORDINATES")) {
            const std::uint64_t dim = s_.count_field("dimension");
            const VtkScalarType t = type_of(s_.field("data type"));
            s_.end_line("the data type");
            skip_values(product(n, dim, "texture coordinate"), t, "texture coordinate");
        } else {
            const VtkScalarType t = type_of(s_.field("data type"));
            s_.end_line("the data type");
            const std::uint64_t per = iequals(kw, "TENSORS")                               ? 9
                                      : iequals(kw, "TENSORS6")                            ? 6
                                      : (iequals(kw, "VECTORS") || iequals(kw, "NORMALS")) ? 3
                                                                                           : 1;
            skip_values(product(n, per, "attribute"), t, "attribute");
        }
    }

    void field_data() {
        s_.field("field name");
        const std::uint64_t arrays = s_.count_field("array count");
        s_.end_line("the array count");
        s_.check_fits(arrays, 8, "field array");
        for (std::uint64_t i = 0; i < arrays; ++i) {
            const std::string_view name = s_.token("field array name");
            if (iequals(name, "NULL_ARRAY")) {
                s_.end_line("NULL_ARRAY");
                continue;
            }
            const std::uint64_t ncomp = s_.count_field("component count");
            const std::uint64_t ntuples = s_.count_field("tuple count");
            const VtkScalarType t = type_of(s_.field("data type"));
            s_.end_line("the data type");
            if (cell_field(name, t, ncomp)) {
                if (ntuples != context_count_)
                    s_.fail_here(std::string(name) + " has " + std::to_string(ntuples) +
                                 " values for " + std::to_string(context_count_) + " cells");
                read_cell_field(name, ntuples, t);
            } else {
                skip_values(product(ncomp, ntuples, "field"), t, "field");
            }
            const auto m = s_.mark();
            const auto tok = s_.try_token();
            if (tok && iequals(*tok, "METADATA"))
                skip_metadata();
            else
                s_.reset(m);
        }
    }

    // VTK 9 writes "METADATA", information lines, then a blank line.
    void skip_metadata() {
        s_.end_line("METADATA");
        while (s_.remaining() > 0) {
            const std::string_view line = s_.rest_of_line();
            if (line.find_first_not_of(" \t\r\v\f") == std::string_view::npos) break;
        }
    }

    ReadResult finish() {
        if (!have_points_) s_.fail(s_.last_line(), "missing POINTS section");
        if (!have_cells_) s_.fail(s_.last_line(), "missing CELLS section");
        if (!have_types_) s_.fail(s_.last_line(), "missing CELL_TYPES section");
        fields_.give_to_tets(r_.mesh, tet_cells_);
        r_.format = binary_ ? "vtk-binary" : "vtk-ascii";
        return std::move(r_);
    }

    Scanner s_;
    ReadResult r_;
    bool binary_ = false;
    bool have_points_ = false, have_cells_ = false, have_types_ = false;
    Context context_ = Context::kNone;
    std::uint64_t context_count_ = 0;
    std::uint64_t num_cells_ = 0;
    std::vector<std::uint64_t> offsets_;  // num_cells_ + 1 entries into conn_
    std::vector<std::int64_t> conn_;
    std::vector<std::size_t> cell_lines_;   // where each cell was read
    std::vector<std::uint64_t> tet_cells_;  // the cell index of each tet
    io_detail::CellFields fields_;          // removed_at, labels, entities per cell
};

}  // namespace

ReadResult read_vtk(std::string_view text, const std::string& name) {
    return VtkReader(text, name).run();
}

std::string to_vtk(const MeshData& mesh, bool binary) {
    io_detail::check_writable(mesh);
    const std::size_t np = mesh.points.size(), nt = mesh.tets.size();
    if (binary && (np > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())))
        throw std::invalid_argument("too many points for 32-bit binary VTK cells");
    std::string out;
    out.reserve(128 + np * (binary ? 24 : 64) + nt * (binary ? 28 : 48));
    out += "# vtk DataFile Version 3.0\ncautery tetrahedral mesh\n";
    out += binary ? "BINARY\n" : "ASCII\n";
    out += "DATASET UNSTRUCTURED_GRID\nPOINTS ";
    io_detail::append_int(out, static_cast<std::int64_t>(np));
    out += " double\n";
    for (const Point3& p : mesh.points) {
        if (binary) {
            for (const double c : {p.x, p.y, p.z}) io_detail::store_double(out, c, true);
        } else {
            io_detail::append_double(out, p.x);
            out += ' ';
            io_detail::append_double(out, p.y);
            out += ' ';
            io_detail::append_double(out, p.z);
            out += '\n';
        }
    }
    if (binary) out += '\n';
    out += "CELLS ";
    io_detail::append_int(out, static_cast<std::int64_t>(nt));
    out += ' ';
    io_detail::append_int(out, static_cast<std::int64_t>(5 * nt));
    out += '\n';
    for (const auto& tet : mesh.tets) {
        if (binary) {
            io_detail::store_uint(out, 4, 4, true);
            for (const std::uint32_t v : tet) io_detail::store_uint(out, v, 4, true);
        } else {
            out += '4';
            for (const std::uint32_t v : tet) {
                out += ' ';
                io_detail::append_int(out, v);
            }
            out += '\n';
        }
    }
    if (binary) out += '\n';
    out += "CELL_TYPES ";
    io_detail::append_int(out, static_cast<std::int64_t>(nt));
    out += '\n';
    for (std::size_t t = 0; t < nt; ++t) {
        if (binary)
            io_detail::store_uint(out, 10, 4, true);
        else
            out += "10\n";
    }
    if (binary) out += '\n';
    const auto arrays = io_detail::cell_arrays(mesh);
    if (!arrays.empty()) {
        out += "CELL_DATA ";
        io_detail::append_int(out, static_cast<std::int64_t>(nt));
        out += '\n';
    }
    for (const io_detail::NamedField& a : arrays) {
        out += "SCALARS ";
        out += a.name;
        out += " int 1\nLOOKUP_TABLE default\n";
        for (const std::int32_t v : *a.values) {
            if (binary) {
                io_detail::store_uint(out, static_cast<std::uint32_t>(v), 4, true);
            } else {
                io_detail::append_int(out, v);
                out += '\n';
            }
        }
        if (binary) out += '\n';
    }
    return out;
}

}  // namespace cautery
