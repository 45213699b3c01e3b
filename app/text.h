// A small string builder for messages: cat("vertex ", v, ": ", why). Streams its arguments, so
// numbers print as they would with <<; avoids chains of operator+ on temporaries.
#pragma once

#include <cstddef>
#include <sstream>
#include <string>

namespace cautery::app {

//! \brief Concatenates the streamed form of every argument.
template <class... Args>
[[nodiscard]] std::string cat(const Args&... args) {
    std::ostringstream out;
    (out << ... << args);
    return out.str();
}

//! \brief "1 tet", "2 tets": n and the noun, with an "s" unless n == 1.
[[nodiscard]] inline std::string plural(std::size_t n, const std::string& noun) {
    return cat(n, " ", noun, n == 1 ? "" : "s");
}

//! \brief "a, b, c": each element streamed, separated by `separator`.
template <class Range, class Fn>
[[nodiscard]] std::string join(const Range& items, const char* separator, Fn&& format) {
    std::ostringstream out;
    bool first = true;
    for (const auto& item : items) {
        if (!first) out << separator;
        first = false;
        out << format(item);
    }
    return out.str();
}

}  // namespace cautery::app
