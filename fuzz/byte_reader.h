// Reads a fuzzer input as a stream of small integers. Past the end every read returns 0, so
// any byte string decodes to some sequence of operations and truncation never fails.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace cautery::fuzz {

//! \brief A cursor over the fuzzer's bytes; reads past the end give zeros.
class ByteReader {
   public:
    ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

    [[nodiscard]] bool empty() const { return pos_ >= size_; }
    [[nodiscard]] std::size_t remaining() const { return empty() ? 0 : size_ - pos_; }
    [[nodiscard]] std::size_t position() const { return pos_; }

    std::uint8_t u8() { return pos_ < size_ ? data_[pos_++] : (pos_++, std::uint8_t{0}); }
    //! Little-endian.
    std::uint16_t u16() {
        const std::uint16_t lo = u8();
        return static_cast<std::uint16_t>(lo | (u8() << 8));
    }
    std::uint32_t u32() {
        const std::uint32_t lo = u16();
        return lo | (std::uint32_t{u16()} << 16);
    }
    //! \brief A value in [0, 1] with 16-bit resolution.
    double unit() { return u16() / 65535.0; }
    //! \brief A value in [0, n) (0 when n == 0), from one byte.
    std::size_t pick(std::size_t n) { return n == 0 ? 0 : u8() % n; }

   private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t pos_ = 0;
};

}  // namespace cautery::fuzz
