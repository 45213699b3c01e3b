// Internal: fixed-size scalars to and from raw bytes in a chosen byte order, without
// alignment assumptions (memcpy only), for the binary VTK and VTU paths.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

namespace cautery::io_detail {

//! \brief The unsigned integer of `size` (1, 2, 4 or 8) bytes at `p`, in the given order.
inline std::uint64_t load_uint(const char* p, std::size_t size, bool big_endian) {
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < size; ++i) {
        const std::size_t k = big_endian ? i : size - 1 - i;
        v = (v << 8) | static_cast<unsigned char>(p[k]);
    }
    return v;
}

//! \brief Sign-extends the low `size` bytes of `v`.
inline std::int64_t sign_extend(std::uint64_t v, std::size_t size) {
    if (size >= 8) return static_cast<std::int64_t>(v);
    const unsigned bits = static_cast<unsigned>(size * 8);
    const std::uint64_t sign = std::uint64_t{1} << (bits - 1);
    if (v & sign) v |= ~((std::uint64_t{1} << bits) - 1);
    return static_cast<std::int64_t>(v);
}

//! \brief The float (size 4) or double (size 8) at `p`.
inline double load_float(const char* p, std::size_t size, bool big_endian) {
    const std::uint64_t bits = load_uint(p, size, big_endian);
    if (size == 4)
        return static_cast<double>(std::bit_cast<float>(static_cast<std::uint32_t>(bits)));
    return std::bit_cast<double>(bits);
}

//! \brief Appends the low `size` bytes of `v` in the given order.
inline void store_uint(std::string& out, std::uint64_t v, std::size_t size, bool big_endian) {
    char buf[8];
    for (std::size_t i = 0; i < size; ++i) {
        const std::size_t shift = 8 * (big_endian ? size - 1 - i : i);
        buf[i] = static_cast<char>((v >> shift) & 0xff);
    }
    out.append(buf, size);
}

inline void store_double(std::string& out, double d, bool big_endian) {
    store_uint(out, std::bit_cast<std::uint64_t>(d), 8, big_endian);
}

}  // namespace cautery::io_detail
