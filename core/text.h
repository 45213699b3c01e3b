// Small string helpers for messages, one set for the whole tree: cat("vertex ", v, ": ", why),
// plural(n, "tet"), join(items, ", ", format). Numbers print as they would with <<.
#pragma once

#include <cstddef>
#include <sstream>
#include <string>
#include <string_view>
#include <type_traits>

namespace cautery {

namespace text_detail {

template <class T>
void append(std::string& s, const T& x) {
    if constexpr (std::is_convertible_v<const T&, std::string_view>) {
        s += std::string_view(x);
    } else if constexpr (std::is_same_v<T, char>) {
        s += x;
    } else if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool> &&
                         !std::is_same_v<T, signed char> && !std::is_same_v<T, unsigned char>) {
        s += std::to_string(x);
    } else {
        std::ostringstream out;  // floating point, bool, and anything else with operator<<
        out << x;
        s += out.str();
    }
}

}  // namespace text_detail

//! \brief Concatenates every argument: strings as they are, numbers as << prints them.
template <class... Parts>
[[nodiscard]] std::string cat(const Parts&... parts) {
    std::string s;
    (text_detail::append(s, parts), ...);
    return s;
}

//! \brief "1 tet", "2 tets": n and the noun, with an "s" unless n == 1.
[[nodiscard]] inline std::string plural(std::size_t n, const std::string& noun) {
    return cat(n, " ", noun, n == 1 ? "" : "s");
}

//! \brief "a, b, c": format(item) for each item, separated by `separator`.
template <class Range, class Fn>
[[nodiscard]] std::string join(const Range& items, const char* separator, Fn&& format) {
    std::string s;
    bool first = true;
    for (const auto& item : items) {
        if (!first) s += separator;
        first = false;
        text_detail::append(s, format(item));
    }
    return s;
}

}  // namespace cautery
