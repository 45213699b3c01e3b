// Internal: the binary data of one VTK XML DataArray (inline base64 or appended): a header of
// UInt32 or UInt64 integers in the file's byte order, then the data, uncompressed or cut into
// blocks that vtkZLibDataCompressor compressed one by one. Reading checks every size in the
// header against the bytes present and never allocates more than the data really inflates to.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

namespace cautery::io_detail {

struct BlockFormat {
    std::size_t header_bytes = 4;  //!< header_type UInt32 (4) or UInt64 (8)
    bool big_endian = false;
    bool zlib = false;  //!< compressor="vtkZLibDataCompressor"
};

//! \brief Where the encoded bytes come from: `more(n)` returns all the bytes available so far,
//! decoding further (appended base64) until it holds at least `n` or the input ends.
using ByteSource = std::function<std::string_view(std::uint64_t n)>;

//! \brief The result of decoding one array's block.
struct DecodedBlock {
    std::string_view data;   //!< the uncompressed data (in `scratch` when it was inflated)
    std::uint64_t used = 0;  //!< encoded bytes the header and data took
    std::string problem;     //!< empty on success; else what is wrong
};

//! \brief Decodes one block of `want` uncompressed bytes. `scratch` holds inflated data.
DecodedBlock decode_block(const BlockFormat& f, const ByteSource& source, std::uint64_t want,
                          std::string& scratch);

//! \brief Encodes `data` as VTK does: the header into `header`, the (compressed) data into
//! `body`, kept apart because VTK base64-encodes them separately. zlib blocks hold
//! `block_size` uncompressed bytes (the last one the rest). Throws std::invalid_argument when a
//! size does not fit a UInt32 header.
void encode_block(const BlockFormat& f, std::string_view data, std::size_t block_size,
                  std::string& header, std::string& body);

}  // namespace cautery::io_detail
