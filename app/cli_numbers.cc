// whole_number and positive_whole_number: validators on the option's text.
#include "app/cli_numbers.h"

#include <algorithm>
#include <charconv>
#include <string>

namespace cautery::app {
namespace {

std::string whole_number_error(const std::string& s) {
    if (s.empty()) return "an empty value is not a number (an empty item in a list?)";
    if (!std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return "'" + s + "' is not a whole number of digits (no sign, no exponent)";
    return "";
}

}  // namespace

CLI::Validator whole_number() {
    return {[](std::string& s) { return whole_number_error(s); }, "UINT", "whole number"};
}

CLI::Validator positive_whole_number() {
    return {[](std::string& s) {
                std::string why = whole_number_error(s);
                if (why.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c == '0'; }))
                    why = "must be at least 1";
                return why;
            },
            "UINT>0", "positive whole number"};
}

std::vector<std::int64_t> whole_number_list(const std::vector<std::string>& texts,
                                            const std::string& option) {
    std::vector<std::int64_t> out;
    for (const std::string& text : texts) {
        std::size_t begin = 0;
        while (true) {
            const std::size_t comma = std::min(text.find(',', begin), text.size());
            const std::string item = text.substr(begin, comma - begin);
            std::string why = whole_number_error(item);
            std::int64_t value = 0;
            if (why.empty()) {
                const auto [end, ec] =
                    std::from_chars(item.data(), item.data() + item.size(), value);
                if (ec != std::errc() || end != item.data() + item.size())
                    why = "'" + item + "' is too large";
            }
            if (!why.empty()) throw CLI::ValidationError(option, why + " in '" + text + "'");
            out.push_back(value);
            if (comma == text.size()) break;
            begin = comma + 1;
        }
    }
    return out;
}

}  // namespace cautery::app
