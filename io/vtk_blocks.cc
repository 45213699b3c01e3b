// VTK XML array blocks: the header, and zlib through its streaming API so that output grows
// only as far as the compressed data really goes.
#include "io/vtk_blocks.h"

#include <zlib.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <vector>

#include "io/binary_codec.h"
#include "io/text_scanner.h"

namespace cautery::io_detail {

namespace {

// zlib cannot make more than about 1032 bytes of one byte of deflate data; a header that
// claims more is not a zlib block. (The bound refuses a lie early; it is not a safety net.)
constexpr std::uint64_t kMaxRatio = 1032;

// Inflates one zlib stream of `in` into `out` (appended), which must come to exactly
// `expected` bytes. Returns the problem, or "".
std::string inflate_block(std::string_view in, std::uint64_t expected, std::string& out) {
    z_stream z{};
    if (inflateInit(&z) != Z_OK) return "zlib cannot start";
    const std::size_t start = out.size();
    std::string problem;
    std::size_t fed = 0;
    int rc = Z_OK;
    char chunk[1 << 16];
    while (rc != Z_STREAM_END) {
        if (z.avail_in == 0 && fed < in.size()) {
            const std::size_t n = std::min<std::size_t>(in.size() - fed, 1u << 30);
            z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data() + fed));
            z.avail_in = static_cast<uInt>(n);
            fed += n;
        }
        z.next_out = reinterpret_cast<Bytef*>(chunk);
        z.avail_out = sizeof chunk;
        rc = inflate(&z, Z_NO_FLUSH);
        const std::size_t made = sizeof chunk - z.avail_out;
        if (out.size() - start + made > expected) {
            problem = "a zlib block inflates to more than the " + std::to_string(expected) +
                      " bytes its header gives";
            break;
        }
        out.append(chunk, made);
        if (rc == Z_STREAM_END) break;
        if (rc == Z_BUF_ERROR && z.avail_in == 0 && fed == in.size()) {
            problem = "a zlib block ends before its data does (truncated)";
            break;
        }
        if (rc != Z_OK && rc != Z_BUF_ERROR) {
            problem = std::string("bad zlib data (") + (z.msg != nullptr ? z.msg : "error") + ")";
            break;
        }
    }
    if (problem.empty() && (z.avail_in != 0 || fed != in.size()))
        problem = "bytes after the end of a zlib block";
    if (problem.empty() && out.size() - start != expected)
        problem = "a zlib block inflates to " + std::to_string(out.size() - start) +
                  " bytes, its header gives " + std::to_string(expected);
    inflateEnd(&z);
    return problem;
}

}  // namespace

DecodedBlock decode_block(const BlockFormat& f, const ByteSource& source, std::uint64_t want,
                          std::string& scratch) {
    DecodedBlock r;
    const std::uint64_t hs = f.header_bytes;
    auto header_int = [&](std::string_view bytes, std::uint64_t i) {
        return load_uint(bytes.data() + i * hs, static_cast<std::size_t>(hs), f.big_endian);
    };
    if (!f.zlib) {
        std::string_view bytes = source(hs);
        if (bytes.size() < hs) {
            r.problem = "is shorter than its " + std::to_string(hs) + "-byte header";
            return r;
        }
        const std::uint64_t n = header_int(bytes, 0);
        if (n > std::numeric_limits<std::uint64_t>::max() - hs) {
            r.problem = "header announces " + std::to_string(n) + " bytes";
            return r;
        }
        if (n > bytes.size() - hs) bytes = source(hs + n);
        if (n > bytes.size() - hs) {
            r.problem = "header announces " + std::to_string(n) + " bytes, but " +
                        std::to_string(bytes.size() - hs) + " follow";
            return r;
        }
        if (n != want) {
            r.problem = "holds " + std::to_string(n) + " bytes, expected " + std::to_string(want);
            return r;
        }
        r.data = bytes.substr(static_cast<std::size_t>(hs), static_cast<std::size_t>(n));
        r.used = hs + n;
        return r;
    }
    // [number of blocks][block size][last block's size][compressed size of each block]
    std::string_view bytes = source(3 * hs);
    if (bytes.size() < 3 * hs) {
        r.problem = "is shorter than its " + std::to_string(3 * hs) + "-byte compression header";
        return r;
    }
    const std::uint64_t blocks = header_int(bytes, 0), block_size = header_int(bytes, 1),
                        last = header_int(bytes, 2);
    const auto header_size = checked_mul(blocks + 3, hs);
    if (blocks > std::numeric_limits<std::uint64_t>::max() - 3 || !header_size) {
        r.problem = "compression header declares " + std::to_string(blocks) + " blocks";
        return r;
    }
    bytes = source(*header_size);
    if (bytes.size() < *header_size) {
        r.problem = "compression header declares " + std::to_string(blocks) + " blocks, but only " +
                    std::to_string(bytes.size()) + " bytes are there";
        return r;
    }
    // The uncompressed size: full blocks and a last one of `last` bytes (0: a full one too).
    if (blocks > 0 && (block_size == 0 || last > block_size)) {
        r.problem = "compression header gives block size " + std::to_string(block_size) +
                    " and last block size " + std::to_string(last);
        return r;
    }
    const auto full = checked_mul(blocks == 0 ? 0 : blocks - 1, block_size);
    const std::uint64_t tail = blocks == 0 ? 0 : (last == 0 ? block_size : last);
    if (!full || *full > std::numeric_limits<std::uint64_t>::max() - tail || *full + tail != want) {
        r.problem = "compression header describes " +
                    (full ? std::to_string(*full + tail) : std::string("too many")) +
                    " bytes, expected " + std::to_string(want);
        return r;
    }
    std::vector<std::uint64_t> sizes;
    sizes.reserve(static_cast<std::size_t>(blocks));
    std::uint64_t total = 0;
    for (std::uint64_t b = 0; b < blocks; ++b) {
        const std::uint64_t c = header_int(bytes, 3 + b);
        const std::uint64_t out = b + 1 == blocks ? tail : block_size;
        if (c == 0 || out / kMaxRatio > c) {
            r.problem = "zlib block " + std::to_string(b) + " of " + std::to_string(c) +
                        " bytes cannot inflate to " + std::to_string(out);
            return r;
        }
        if (c > std::numeric_limits<std::uint64_t>::max() - *header_size - total) {
            r.problem = "compressed sizes overflow";
            return r;
        }
        sizes.push_back(c);
        total += c;
    }
    bytes = source(*header_size + total);
    if (bytes.size() - *header_size < total) {
        r.problem = "compressed blocks of " + std::to_string(total) + " bytes, but " +
                    std::to_string(bytes.size() - *header_size) + " follow";
        return r;
    }
    scratch.clear();
    std::uint64_t at = *header_size;
    for (std::uint64_t b = 0; b < blocks; ++b) {
        const std::string_view in =
            bytes.substr(static_cast<std::size_t>(at), static_cast<std::size_t>(sizes[b]));
        const std::string p = inflate_block(in, b + 1 == blocks ? tail : block_size, scratch);
        if (!p.empty()) {
            r.problem = "block " + std::to_string(b) + ": " + p;
            return r;
        }
        at += sizes[b];
    }
    r.data = scratch;
    r.used = at;
    return r;
}

void encode_block(const BlockFormat& f, std::string_view data, std::size_t block_size,
                  std::string& header, std::string& body) {
    const auto put = [&](std::uint64_t v) {
        if (f.header_bytes == 4 && v > std::numeric_limits<std::uint32_t>::max())
            throw std::invalid_argument("array of " + std::to_string(data.size()) +
                                        " bytes is too large for a UInt32 header");
        store_uint(header, v, f.header_bytes, f.big_endian);
    };
    header.clear();
    body.clear();
    if (!f.zlib) {
        put(data.size());
        body.assign(data);
        return;
    }
    if (block_size == 0) throw std::invalid_argument("zlib block size 0");
    const std::size_t blocks = (data.size() + block_size - 1) / block_size;
    put(blocks);
    put(block_size);
    put(blocks == 0 ? 0 : data.size() - (blocks - 1) * block_size);
    std::vector<std::uint64_t> sizes;
    for (std::size_t b = 0; b < blocks; ++b) {
        const std::string_view in = data.substr(b * block_size, block_size);
        uLongf n = compressBound(static_cast<uLong>(in.size()));
        const std::size_t at = body.size();
        body.resize(at + n);
        if (compress2(reinterpret_cast<Bytef*>(body.data() + at), &n,
                      reinterpret_cast<const Bytef*>(in.data()), static_cast<uLong>(in.size()),
                      Z_DEFAULT_COMPRESSION) != Z_OK)
            throw std::invalid_argument("zlib cannot compress a block");
        body.resize(at + n);
        sizes.push_back(n);
    }
    for (const std::uint64_t s : sizes) put(s);
}

}  // namespace cautery::io_detail
