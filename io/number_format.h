// Internal: shortest round-trip text for doubles and integers (std::to_chars, no locale).
#pragma once

#include <charconv>
#include <cstdint>
#include <string>

namespace cautery::io_detail {

//! \brief Appends the shortest decimal text that reads back as exactly `d`.
inline void append_double(std::string& out, double d) {
    char buf[40];
    const auto r = std::to_chars(buf, buf + sizeof buf, d);
    out.append(buf, r.ptr);
}

inline void append_int(std::string& out, std::int64_t v) {
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
}

}  // namespace cautery::io_detail
