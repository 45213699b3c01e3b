// .vtu reader (ascii, inline base64, appended raw/base64; uncompressed) and writer.
#include "io/vtu.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "io/base64.h"
#include "io/binary_codec.h"
#include "io/mesh_fields.h"
#include "io/number_format.h"
#include "io/text_scanner.h"
#include "io/vtk_blocks.h"
#include "io/vtk_types.h"
#include "io/xml_tokenizer.h"

namespace cautery {

namespace {

using io_detail::checked_mul;
using io_detail::quote;
using io_detail::Scanner;
using io_detail::VtkScalarType;
using io_detail::XmlEvent;

using io_detail::kMaxPoints;

struct TextPiece {
    std::string_view text;
    std::size_t line;
};

struct ArrayInfo {
    bool present = false;
    std::string name, type, format;
    std::uint64_t components = 1;
    std::uint64_t offset = 0;
    bool has_offset = false;
    std::size_t line = 0;
    std::vector<TextPiece> text;

    [[nodiscard]] std::string label() const { return "DataArray " + quote(name); }
};

struct PieceInfo {
    std::uint64_t num_points = 0, num_cells = 0;
    std::size_t line = 0;
    ArrayInfo points, connectivity, offsets, types;
    std::deque<ArrayInfo> cell_fields;  // CellData arrays named like a field (io/mesh_fields.h)
};

class VtuReader {
   public:
    VtuReader(std::string_view text, const std::string& name) : x_(text, name) {}

    ReadResult run() {
        parse();
        if (!saw_grid_) x_.fail(x_.line(), "missing <UnstructuredGrid>");
        if (pieces_.empty()) x_.fail(x_.line(), "no <Piece> in <UnstructuredGrid>");
        for (const PieceInfo& p : pieces_) assemble(p);
        fields_.give_to_tets(r_.mesh, tet_cells_);
        r_.format = !any_binary_ ? "vtu-ascii" : blocks_.zlib ? "vtu-zlib" : "vtu-binary";
        return std::move(r_);
    }

   private:
    // --- the XML walk -----------------------------------------------------------------

    void parse() {
        for (;;) {
            XmlEvent ev = x_.next();
            switch (ev.kind) {
                case XmlEvent::Kind::kEof:
                    if (!stack_.empty())
                        x_.fail(ev.line, "unexpected end of file inside <" +
                                             std::string(stack_.back()) + ">");
                    if (!root_done_) x_.fail(ev.line, "not a VTK XML file (no <VTKFile>)");
                    return;
                case XmlEvent::Kind::kText:
                    // Only the DataArray's own text: not that of elements inside it.
                    if (current_ != nullptr && stack_.size() == current_depth_)
                        current_->text.push_back({ev.text, ev.line});
                    break;
                case XmlEvent::Kind::kStart:
                    start(ev);
                    if (have_appended_) return;  // the rest is data, not XML
                    if (!ev.self_closing) {
                        stack_.push_back(ev.name);
                        if (current_ != nullptr && current_depth_ == 0)
                            current_depth_ = stack_.size();  // the DataArray just opened
                    }
                    break;
                case XmlEvent::Kind::kEnd:
                    if (stack_.empty())
                        x_.fail(ev.line, "unexpected </" + std::string(ev.name) + ">");
                    if (stack_.back() != ev.name)
                        x_.fail(ev.line, "mismatched </" + std::string(ev.name) + ">, expected </" +
                                             std::string(stack_.back()) + ">");
                    end_of(ev.name);
                    stack_.pop_back();
                    if (open_piece_ && *open_piece_ == stack_.size()) open_piece_.reset();
                    if (stack_.empty()) root_done_ = true;
                    break;
            }
        }
    }

    void end_of(std::string_view name) {
        if (name == "DataArray" && stack_.size() == current_depth_) {
            current_ = nullptr;
            current_depth_ = 0;
        }
    }

    std::uint64_t count_attribute(const XmlEvent& ev, std::string_view key, bool required,
                                  std::uint64_t fallback) {
        const std::string* v = ev.attribute(key);
        if (v == nullptr) {
            if (required)
                x_.fail(ev.line,
                        "<" + std::string(ev.name) + "> lacks attribute " + std::string(key));
            return fallback;
        }
        std::uint64_t out = 0;
        const auto [ptr, ec] = std::from_chars(v->data(), v->data() + v->size(), out);
        if (ec != std::errc() || ptr != v->data() + v->size() || v->empty())
            x_.fail(ev.line, "bad " + std::string(key) + " " + quote(*v));
        return out;
    }

    void start(const XmlEvent& ev) {
        // VTK 9 writes <InformationKey> elements inside a DataArray; whatever is there, skip it.
        if (current_ != nullptr) return;
        if (stack_.empty()) {
            if (root_done_) x_.fail(ev.line, "content after the root element");
            if (ev.name != "VTKFile")
                x_.fail(ev.line,
                        "not a VTK XML file (root element <" + std::string(ev.name) + ">)");
            vtk_file(ev);
            return;
        }
        const std::string_view parent = stack_.back();
        const bool in_piece_child = open_piece_ && *open_piece_ + 2 == stack_.size();
        if (ev.name == "UnstructuredGrid" && parent == "VTKFile") {
            saw_grid_ = true;
        } else if (ev.name == "Piece" && parent == "UnstructuredGrid") {
            PieceInfo p;
            p.line = ev.line;
            p.num_points = count_attribute(ev, "NumberOfPoints", true, 0);
            p.num_cells = count_attribute(ev, "NumberOfCells", true, 0);
            pieces_.push_back(std::move(p));
            if (!ev.self_closing) open_piece_ = stack_.size();  // its index once pushed
        } else if (ev.name == "DataArray" && in_piece_child) {
            data_array(ev, parent);
        } else if (ev.name == "AppendedData" && parent == "VTKFile") {
            appended(ev);
        }
    }

    void vtk_file(const XmlEvent& ev) {
        const std::string* type = ev.attribute("type");
        if (type == nullptr) x_.fail(ev.line, "<VTKFile> lacks attribute type");
        if (*type != "UnstructuredGrid")
            x_.fail(ev.line,
                    "unsupported VTK XML type " + quote(*type) + " (only UnstructuredGrid)");
        if (const std::string* c = ev.attribute("compressor"); c != nullptr && !c->empty()) {
            if (*c != "vtkZLibDataCompressor")
                x_.fail(ev.line, "unsupported compressor " + quote(*c) +
                                     " (only vtkZLibDataCompressor is read)");
            blocks_.zlib = true;
        }
        if (const std::string* bo = ev.attribute("byte_order")) {
            if (*bo == "BigEndian")
                blocks_.big_endian = true;
            else if (*bo != "LittleEndian")
                x_.fail(ev.line, "bad byte_order " + quote(*bo));
        }
        if (const std::string* ht = ev.attribute("header_type")) {
            if (*ht == "UInt64")
                blocks_.header_bytes = 8;
            else if (*ht != "UInt32")
                x_.fail(ev.line, "unsupported header_type " + quote(*ht));
        }
    }

    void data_array(const XmlEvent& ev, std::string_view parent) {
        PieceInfo& p = pieces_.back();
        const std::string* name_attr = ev.attribute("Name");
        const std::string name = name_attr ? *name_attr : std::string();
        ArrayInfo* slot = nullptr;
        if (parent == "Points") {
            slot = &p.points;
            if (slot->present) return;  // one coordinate array per <Points>; ignore others
        } else if (parent == "Cells") {
            if (name == "connectivity") slot = &p.connectivity;
            if (name == "offsets") slot = &p.offsets;
            if (name == "types") slot = &p.types;
        } else if (parent == "CellData" && io_detail::cell_field_of(name)) {
            for (const ArrayInfo& other : p.cell_fields)
                if (other.name == name)
                    x_.fail(ev.line, "second DataArray " + quote(name) + " in <Piece>");
            slot = &p.cell_fields.emplace_back();
        }
        if (slot == nullptr) return;
        if (slot->present) x_.fail(ev.line, "second DataArray " + quote(name) + " in <Piece>");
        ArrayInfo& a = *slot;
        a.present = true;
        a.line = ev.line;
        a.name = parent == "Points" && name.empty() ? "Points" : name;
        const std::string* type = ev.attribute("type");
        if (type == nullptr) x_.fail(ev.line, a.label() + " lacks attribute type");
        a.type = *type;
        const std::string* format = ev.attribute("format");
        a.format = format ? *format : "ascii";
        a.components = count_attribute(ev, "NumberOfComponents", false, 1);
        a.has_offset = ev.attribute("offset") != nullptr;
        a.offset = count_attribute(ev, "offset", false, 0);
        current_ = ev.self_closing ? nullptr : &a;
    }

    void appended(const XmlEvent& ev) {
        const std::string* enc = ev.attribute("encoding");
        if (enc == nullptr || *enc == "raw")
            appended_base64_ = false;
        else if (*enc == "base64")
            appended_base64_ = true;
        else
            x_.fail(ev.line, "unsupported AppendedData encoding " + quote(*enc));
        const std::string_view text = x_.text();
        const std::size_t mark = text.find('_', x_.position());
        if (mark == std::string_view::npos)
            x_.fail(ev.line, "<AppendedData> without its '_' marker");
        appended_ = text.substr(mark + 1);
        appended_line_ = ev.line;
        have_appended_ = true;
    }

    // --- array payloads ---------------------------------------------------------------

    VtkScalarType type_of(const ArrayInfo& a) {
        const auto t = io_detail::xml_vtk_type(a.type);
        if (!t) x_.fail(a.line, a.label() + " has unsupported type " + quote(a.type));
        return *t;
    }

    // Exactly `count` values of `t` in binary form, from inline base64 or appended data
    // (raw or base64), uncompressed or zlib-compressed.
    std::string_view payload(const ArrayInfo& a, const VtkScalarType& t, std::uint64_t count) {
        const auto want = checked_mul(count, t.size);
        if (!want) x_.fail(a.line, a.label() + " is too large");
        io_detail::DecodedBlock block;
        if (a.format == "binary") {
            buffer_.clear();
            io_detail::Base64Decoder dec;
            for (const TextPiece& piece : a.text) {
                bool bad = false;
                const std::size_t at = dec.feed(piece.text, buffer_, bad);
                if (bad) {
                    const std::string_view before = piece.text.substr(0, at);
                    const std::size_t line = piece.line + static_cast<std::size_t>(std::count(
                                                              before.begin(), before.end(), '\n'));
                    x_.fail(line, "invalid base64 character " + quote(piece.text.substr(at, 1)) +
                                      " in " + a.label());
                }
            }
            if (!dec.finish(buffer_)) x_.fail(a.line, "truncated base64 data in " + a.label());
            block = io_detail::decode_block(
                blocks_, [&](std::uint64_t) { return std::string_view(buffer_); }, *want,
                inflated_);
            if (block.problem.empty() && block.used != buffer_.size())
                block.problem = "holds " + std::to_string(buffer_.size() - block.used) +
                                " bytes after its data";
        } else {
            if (!have_appended_)
                x_.fail(a.line, a.label() +
                                    " refers to appended data, but there is no "
                                    "<AppendedData>");
            if (!a.has_offset) x_.fail(a.line, a.label() + " lacks attribute offset");
            if (a.offset > appended_.size())
                x_.fail(a.line, a.label() + " offset " + std::to_string(a.offset) +
                                    " is beyond the appended data");
            const std::string_view from = appended_.substr(static_cast<std::size_t>(a.offset));
            std::uint64_t used = 0;  // bytes of the appended section this array takes
            if (appended_base64_) {
                buffer_.clear();
                io_detail::Base64Decoder dec;
                std::size_t consumed = 0;
                bool bad = false;
                // Decodes on until `n` bytes are there: headers first, then what they announce.
                const auto more = [&](std::uint64_t n) {
                    if (!bad && buffer_.size() < n && consumed < from.size())
                        consumed += dec.feed(from.substr(consumed), buffer_, bad,
                                             static_cast<std::size_t>(std::min<std::uint64_t>(
                                                 n, std::numeric_limits<std::size_t>::max())));
                    if (bad)
                        x_.fail(appended_line_, "invalid base64 in appended data of " + a.label());
                    return std::string_view(buffer_);
                };
                block = io_detail::decode_block(blocks_, more, *want, inflated_);
                used = consumed;
            } else {
                block = io_detail::decode_block(
                    blocks_, [&](std::uint64_t) { return from; }, *want, inflated_);
                used = block.used;
            }
            if (block.problem.empty()) {
                // Arrays of a valid file do not share bytes; refusing overlap keeps the work and
                // the mesh linear in the size of the file.
                appended_used_ += used;
                if (appended_used_ > appended_.size())
                    x_.fail(a.line, a.label() + ": appended arrays overlap or overrun the data");
            }
        }
        if (!block.problem.empty()) x_.fail(a.line, a.label() + " " + block.problem);
        return block.data;
    }

    // Calls f(index, value, line) for the `count` values of `a`; T is int64 or double.
    template <class T, class F>
    void values(const ArrayInfo& a, std::uint64_t count, F f) {
        constexpr bool kInt = std::is_same_v<T, std::int64_t>;
        const VtkScalarType t = type_of(a);
        if (kInt && t.is_float)
            x_.fail(a.line, a.label() + " must have an integer type, not " + a.type);
        if (a.format == "ascii") {
            std::uint64_t i = 0;
            for (const TextPiece& piece : a.text) {
                Scanner sc(piece.text, x_.name(), false, piece.line);
                while (const auto tok = sc.try_token()) {
                    if (i >= count)
                        sc.fail_here(a.label() + " has more than " + std::to_string(count) +
                                     " values");
                    if constexpr (kInt)
                        f(i, sc.parse_int(*tok, "value"), sc.token_line());
                    else
                        f(i, sc.parse_double(*tok, "value"), sc.token_line());
                    ++i;
                }
            }
            if (i != count)
                x_.fail(a.line, a.label() + " has " + std::to_string(i) + " values, expected " +
                                    std::to_string(count));
            return;
        }
        if (a.format != "binary" && a.format != "appended")
            x_.fail(a.line, a.label() + " has unknown format " + quote(a.format));
        any_binary_ = true;
        const std::string_view data = payload(a, t, count);
        const bool big_endian = blocks_.big_endian;
        for (std::uint64_t i = 0; i < count; ++i) {
            const char* p = data.data() + i * t.size;
            std::int64_t iv = 0;
            if (t.is_float) {
                const double d = io_detail::load_float(p, t.size, big_endian);
                if (!std::isfinite(d)) x_.fail(a.line, "non-finite value in " + a.label());
                if constexpr (!kInt) f(i, d, a.line);
                continue;
            }
            if (!io_detail::load_int(p, t, big_endian, iv))
                x_.fail(a.line, "value out of range in " + a.label());
            f(i, static_cast<T>(iv), a.line);
        }
    }

    // A safe reserve() for `count` items of `per_item` values each: at least one byte of
    // text or data per value.
    std::size_t reserve_cap(const ArrayInfo& a, std::uint64_t count,
                            std::uint64_t per_item = 1) const {
        std::uint64_t bytes = 0;
        for (const TextPiece& piece : a.text) bytes += piece.text.size();
        if (a.format == "appended") bytes = appended_.size();
        return static_cast<std::size_t>(std::min(count, bytes / per_item + 1));
    }

    // --- assembly ---------------------------------------------------------------------

    void assemble(const PieceInfo& p) {
        auto& mesh = r_.mesh;
        const std::uint64_t base = mesh.points.size();
        const std::uint64_t np = p.num_points, nc = p.num_cells;
        if (np > kMaxPoints - base) x_.fail(p.line, "too many points (" + std::to_string(np) + ")");
        if (np > 0 && !p.points.present)
            x_.fail(p.line, "<Piece> with " + std::to_string(np) + " points has no <Points>");
        if (p.points.present) {
            if (p.points.components != 3)
                x_.fail(p.points.line, "Points must have 3 components, not " +
                                           std::to_string(p.points.components));
            mesh.points.reserve(mesh.points.size() + reserve_cap(p.points, np, 3));
            Point3 q;
            values<double>(p.points, 3 * np, [&](std::uint64_t i, double v, std::size_t) {
                (i % 3 == 0 ? q.x : i % 3 == 1 ? q.y : q.z) = v;
                if (i % 3 == 2) mesh.points.push_back(q);
            });
        }
        if (nc == 0) return;
        auto require = [&](const ArrayInfo& a, const char* name) {
            if (!a.present)
                x_.fail(p.line, "<Cells> lacks the DataArray '" + std::string(name) + "'");
        };
        require(p.offsets, "offsets");
        std::vector<std::uint64_t> off;
        off.reserve(reserve_cap(p.offsets, nc));
        values<std::int64_t>(p.offsets, nc, [&](std::uint64_t, std::int64_t v, std::size_t line) {
            const std::int64_t prev = off.empty() ? 0 : static_cast<std::int64_t>(off.back());
            if (v < prev)
                x_.fail(line, "offset " + std::to_string(v) + " is smaller than the one before");
            off.push_back(static_cast<std::uint64_t>(v));
        });
        require(p.connectivity, "connectivity");
        std::vector<std::int64_t> conn;
        conn.reserve(reserve_cap(p.connectivity, off.back()));
        values<std::int64_t>(
            p.connectivity, off.back(), [&](std::uint64_t, std::int64_t v, std::size_t line) {
                if (v < 0 || static_cast<std::uint64_t>(v) >= np)
                    x_.fail(line, "connectivity refers to point " + std::to_string(v) +
                                      ", but the piece has " + std::to_string(np) + " points");
                conn.push_back(v);
            });
        require(p.types, "types");
        values<std::int64_t>(p.types, nc, [&](std::uint64_t i, std::int64_t v, std::size_t line) {
            const std::uint64_t begin = i == 0 ? 0 : off[i - 1];
            const std::span<const std::int64_t> points(conn.data() + begin, off[i] - begin);
            const auto e = io_detail::add_vtk_cell(r_, tet_cells_, cells_ + i, v, points, base, np);
            if (!e.problem.empty()) x_.fail(line, e.problem);
        });
        fields_.begin_piece(cells_);
        cells_ += nc;
        for (const ArrayInfo& a : p.cell_fields) {
            const VtkScalarType t = type_of(a);
            std::string problem;
            if (!fields_.wants(a.name, !t.is_float, a.components, problem)) {
                if (!problem.empty()) x_.fail(a.line, problem);
                continue;
            }
            std::vector<std::int32_t> per_cell;
            per_cell.reserve(reserve_cap(a, nc));
            values<std::int64_t>(a, nc, [&](std::uint64_t i, std::int64_t v, std::size_t line) {
                if (v < std::numeric_limits<std::int32_t>::min() ||
                    v > std::numeric_limits<std::int32_t>::max())
                    x_.fail(line, a.name + " value " + std::to_string(v) + " of cell " +
                                      std::to_string(i) + " does not fit in 32 bits");
                per_cell.push_back(static_cast<std::int32_t>(v));
            });
            fields_.add(a.name, per_cell);
        }
    }

    io_detail::XmlTokenizer x_;
    ReadResult r_;
    std::vector<std::string_view> stack_;
    std::vector<PieceInfo> pieces_;
    ArrayInfo* current_ = nullptr;           // the DataArray whose text is being collected
    std::size_t current_depth_ = 0;          // its depth in stack_ (0 until it is pushed)
    std::optional<std::size_t> open_piece_;  // stack index of the open <Piece>, if any
    bool root_done_ = false, saw_grid_ = false;
    io_detail::BlockFormat blocks_;  // header size, byte order, compression
    bool have_appended_ = false, appended_base64_ = false;
    std::string_view appended_;
    std::size_t appended_line_ = 0;
    std::size_t appended_used_ = 0;  // bytes of appended_ taken by arrays so far
    bool any_binary_ = false;
    std::uint64_t cells_ = 0;               // cells of the pieces assembled so far
    std::vector<std::uint64_t> tet_cells_;  // the cell (across pieces) of each tet
    io_detail::CellFields fields_;          // removed_at, labels, entities per cell
    std::string buffer_;                    // decoded base64
    std::string inflated_;                  // decompressed data
};

// --- writer ---------------------------------------------------------------------------

class VtuWriter {
   public:
    VtuWriter(std::string& out, const VtuWriteOptions& o)
        : out_(out),
          o_(o),
          binary_(o.encoding != VtuWriteOptions::Encoding::kAscii),
          blocks_{o.header64 ? 8u : 4u, o.big_endian, o.zlib} {}

    //! `count` values of `size` bytes will follow (for the binary buffer).
    void begin_array(std::string_view type, std::string_view name, int components,
                     std::size_t count, std::size_t size) {
        out_ += "        <DataArray type=\"";
        out_ += type;
        out_ += "\" Name=\"";
        out_ += name;
        out_ += '"';
        if (components != 1) {
            out_ += " NumberOfComponents=\"";
            io_detail::append_int(out_, components);
            out_ += '"';
        }
        bytes_.clear();
        in_line_ = 0;
        if (!binary_) {
            out_ += " format=\"ascii\">\n";
            return;
        }
        bytes_.reserve(count * size);
        if (appended()) {
            out_ += " format=\"appended\" offset=\"";
            io_detail::append_int(out_, static_cast<std::int64_t>(appended_.size()));
            out_ += "\"/>\n";
        } else {
            out_ += " format=\"binary\">\n";
        }
    }

    // One value; `per_line` values make a line of ascii text.
    void value(double d, int per_line) {
        if (binary_) return io_detail::store_double(bytes_, d, o_.big_endian);
        separator(per_line);
        io_detail::append_double(out_, d);
    }
    void value(std::int64_t v, std::size_t size, int per_line) {
        if (binary_)
            return io_detail::store_uint(bytes_, static_cast<std::uint64_t>(v), size,
                                         o_.big_endian);
        separator(per_line);
        io_detail::append_int(out_, v);
    }

    void end_array() {
        if (!binary_) {
            out_ += "\n        </DataArray>\n";
            return;
        }
        std::string header, body;
        io_detail::encode_block(blocks_, bytes_, o_.block_size, header, body);
        if (o_.encoding == VtuWriteOptions::Encoding::kAppendedRaw) {
            appended_ += header;
            appended_ += body;
            return;
        }
        // base64: the header and the data each on its own, as VTK writes them.
        std::string& out = appended() ? appended_ : out_;
        if (!appended()) out += "          ";
        io_detail::base64_encode(header, out);
        io_detail::base64_encode(body, out);
        if (!appended()) out_ += "\n        </DataArray>\n";
    }

    //! After the last piece: the appended section, if any.
    void finish() {
        if (!appended()) return;
        const bool raw = o_.encoding == VtuWriteOptions::Encoding::kAppendedRaw;
        out_ += raw ? "  <AppendedData encoding=\"raw\">\n   _"
                    : "  <AppendedData encoding=\"base64\">\n   _";
        out_ += appended_;
        out_ += "\n  </AppendedData>\n";
    }

   private:
    [[nodiscard]] bool appended() const {
        return o_.encoding == VtuWriteOptions::Encoding::kAppendedRaw ||
               o_.encoding == VtuWriteOptions::Encoding::kAppendedBase64;
    }

    void separator(int per_line) {
        if (in_line_ == 0) {
            out_ += "          ";
        } else if (in_line_ % per_line == 0) {
            out_ += "\n          ";
        } else {
            out_ += ' ';
        }
        ++in_line_;
    }

    std::string& out_;
    const VtuWriteOptions& o_;
    bool binary_;
    io_detail::BlockFormat blocks_;
    std::string bytes_;     // the current array's values, in binary
    std::string appended_;  // the appended section (raw bytes, or base64 text)
    long long in_line_ = 0;
};

}  // namespace

ReadResult read_vtu(std::string_view text, const std::string& name) {
    return VtuReader(text, name).run();
}

std::string to_vtu(const MeshData& mesh, bool binary) {
    VtuWriteOptions o;
    o.encoding = binary ? VtuWriteOptions::Encoding::kBinary : VtuWriteOptions::Encoding::kAscii;
    return to_vtu(mesh, o);
}

std::string to_vtu(const MeshData& mesh, const VtuWriteOptions& o) {
    io_detail::check_writable(mesh);
    if (o.zlib && o.encoding == VtuWriteOptions::Encoding::kAscii)
        throw std::invalid_argument("zlib compression needs a binary or appended encoding");
    std::string out;
    out.reserve(512 + mesh.points.size() * 64 + mesh.tets.size() * 64);
    out += "<?xml version=\"1.0\"?>\n";
    out += "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"";
    out += o.big_endian ? "BigEndian" : "LittleEndian";
    out += o.header64 ? "\" header_type=\"UInt64\"" : "\" header_type=\"UInt32\"";
    if (o.zlib) out += " compressor=\"vtkZLibDataCompressor\"";
    out += ">\n  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"";
    io_detail::append_int(out, static_cast<std::int64_t>(mesh.points.size()));
    out += "\" NumberOfCells=\"";
    io_detail::append_int(out, static_cast<std::int64_t>(mesh.tets.size()));
    out += "\">\n      <Points>\n";
    VtuWriter w(out, o);
    w.begin_array("Float64", "Points", 3, 3 * mesh.points.size(), 8);
    for (const Point3& p : mesh.points)
        for (const double c : {p.x, p.y, p.z}) w.value(c, 3);
    w.end_array();
    out += "      </Points>\n      <Cells>\n";
    w.begin_array("Int64", "connectivity", 1, 4 * mesh.tets.size(), 8);
    for (const auto& tet : mesh.tets)
        for (const std::uint32_t v : tet) w.value(static_cast<std::int64_t>(v), 8, 4);
    w.end_array();
    w.begin_array("Int64", "offsets", 1, mesh.tets.size(), 8);
    for (std::size_t t = 0; t < mesh.tets.size(); ++t)
        w.value(static_cast<std::int64_t>(4 * (t + 1)), 8, 10);
    w.end_array();
    w.begin_array("UInt8", "types", 1, mesh.tets.size(), 1);
    for (std::size_t t = 0; t < mesh.tets.size(); ++t) w.value(std::int64_t{10}, 1, 20);
    w.end_array();
    out += "      </Cells>\n";
    const auto arrays = io_detail::cell_arrays(mesh);
    if (!arrays.empty()) {
        out += "      <CellData Scalars=\"";
        out += arrays.front().name;
        out += "\">\n";
        for (const io_detail::NamedField& a : arrays) {
            w.begin_array("Int32", a.name, 1, mesh.tets.size(), 4);
            for (const std::int32_t v : *a.values) w.value(std::int64_t{v}, 4, 10);
            w.end_array();
        }
        out += "      </CellData>\n";
    }
    out += "    </Piece>\n  </UnstructuredGrid>\n";
    w.finish();
    out += "</VTKFile>\n";
    return out;
}

}  // namespace cautery
