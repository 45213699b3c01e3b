// Internal: base64 (RFC 4648, standard alphabet) for the inline binary arrays of .vtu files.
// The decoder is incremental, skips whitespace, and accepts padded blocks mid-stream (VTK
// may encode a header and its data as two separately padded blocks).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace cautery::io_detail {

//! \brief Appends the base64 text of `bytes` (padded) to `out`.
void base64_encode(std::string_view bytes, std::string& out);

class Base64Decoder {
   public:
    //! \brief Decodes `text`, appending bytes to `out`, stopping early once `out` holds
    //! `max_bytes`. Returns the offset in `text` where it stopped (text.size() when all was
    //! read), or, when `bad` is set, the offset of an invalid character.
    std::size_t feed(std::string_view text, std::string& out, bool& bad,
                     std::size_t max_bytes = static_cast<std::size_t>(-1));
    //! \brief Flushes a final unpadded block; false if one lone character is left over.
    bool finish(std::string& out);

   private:
    std::uint32_t acc_ = 0;
    int have_ = 0;  // characters in the current block
    int pad_ = 0;   // '=' seen in the current block
};

}  // namespace cautery::io_detail
